#pragma once
// `certify --tight` and `tune --tight`: the options shared by both (validated into a
// TightRequest), and the text / JSON rendering of tight verdicts.
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>

#include "optimize/tight_certify.h"
#include "optimize/tight_tune.h"
#include "proof/emit/proof_log_writer.h"

namespace CLI {
class App;
class Option;
}

namespace pbound {

struct TightCliOptions {
  bool tight = false;
  double gap = 0.01;
  long max_boxes = 4000000;
  double time_limit = 0;
  const CLI::Option* time_limit_option = nullptr;  // set by add_tight_options: was --time-limit given?
  int threads = 0;
  std::string shard;  // "K/N"
  bool quiet = false;  // no progress lines on stderr
};

// Adds --tight, --gap, --max-boxes, --time-limit, --threads, --shard, --quiet to a subcommand.
void add_tight_options(CLI::App* cmd, TightCliOptions& o, bool with_shard);
// Throws InputError on a gap outside (0, 1), non-positive budgets, a malformed shard. The
// request stops its searches shortly before the run's time limit (--max-seconds), so that what
// was found is reported, and prints a progress line to stderr every few seconds unless quiet.
TightRequest tight_request(const TightCliOptions& o);

// `certify --tight --json` for a chain certificate (the orders computed at cert.lambda_used, or
// an lti spec's reduced chain): `base` with each order merged into base["bounds"] and a "tight"
// key (with "note" when not empty).
nlohmann::json chain_tight_json(const ChainCertificate& cert, const std::vector<TightOrder>& orders, const TightRequest& req,
                                nlohmann::json base, const std::string& note);
// Likewise for skew-symmetric certificates (order 0 goes to base["tight"]["amplitude"]).
nlohmann::json skew_tight_json(const SkewCertificate& cert, const std::vector<TightOrder>& orders, const TightRequest& req,
                               nlohmann::json base, const std::string& note);
// The rendering of `certify --tight`: the JSON above, or as text the verdicts, (chains) the
// recursion's bounds, and the note.
void print_chain_tight(const ChainCertificate& cert, const std::vector<TightOrder>& orders, const TightRequest& req,
                       bool as_json, nlohmann::json base, const std::string& note);
void print_skew_tight(const SkewCertificate& cert, const std::vector<TightOrder>& orders, const TightRequest& req,
                      bool as_json, nlohmann::json base, const std::string& note);

// FILE (JSON lines, for `pbound check`) and FILE.md (for a reader), as the other certificates.
void write_proof_log(const std::string& path, const ProofLog& log);
// Throws InputError (--proof-log) unless the hemisphere is |w|^2 + tau^2 = 1 (q = 1): the lti
// path's tight logs do not carry the algebraic witnesses of q > 1 yet (plain skew specs do).
void require_rational_hemisphere(const SkewCertificate& cert);

nlohmann::json tight_order_json(const TightOrder& t);
// One order's line: the verdict from both proven bounds (combined_status), the enclosure, the
// order's own wall time, the witness, and for an UNDECIDED order what would decide it.
void print_tight_order(std::ostream& out, const TightOrder& t);
// For an UNDECIDED order: how far the proven bound is from R_j, the measured progress of the
// refinement (when it ran) or the budget that stopped the search, and whether the witness sits
// at R_j (then no budget can decide it).
std::string undecided_advice(const TightOrder& t);

}  // namespace pbound
