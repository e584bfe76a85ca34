#pragma once
// Design files (input/design_spec.h): writing them (`tune -o`, `certify -o`) and choosing the
// certificate a command shows (`simulate`, `report`, `export`).
//
// A design file is a spec (every command takes it) whose gain is the designed one, plus the
// "design" block recording the certificate that held it. Using one never trusts the record:
// the exact certificate is recomputed from the spec, and a tight one is proven again by
// branch-and-bound with the recorded options (deterministic: the same bounds), then compared
// with the record; a named proof log is checked against its SHA-256.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cli/tight_report.h"
#include "optimize/certified_loop.h"

namespace pbound {

struct CertificateRequest {
  std::string lambda, beta;  // --lambda / --beta (empty: the spec's or design's gain)
  TightCliOptions tight;     // --tight computes the tight certificate at the gain
  // Compute the tight certificate also when the exact one does not prove every order at the
  // gain (export: a controller must carry the certificate that holds, if one does).
  bool tight_when_needed = false;
};

// The certified loop with the strongest certificate available: --tight's, a design file's
// (proven again), else the exact one (with tight_when_needed, the tight one where the exact does
// not hold). c.certificate names it, c.certificate_note says how it was obtained.
CertifiedLoop certified_for_use(const nlohmann::json& spec, const std::string& spec_path, const CertificateRequest& req);

// What a design file records beyond the certified loop.
struct DesignExtras {
  std::string written_by;           // "pbound tune --tight"
  std::vector<Rational> mu_max;     // tuned mu_1^max..mu_{n-1}^max (empty: the spec's)
  std::optional<Rational> refuted;  // tune --tight: the refuted neighbour of the gain
  std::optional<TightOrder> refuting;
  std::string proof_log;            // the proof log written with it (empty: none)
  TightRequest tight;               // the options of the tight bounds
  double decay_rate = 0;            // the loop's local decay rate (informational)
};

// The design file's JSON: `spec` (its own keys kept) with the gain set to c's, mu_max when
// tuned, and the "design" block. Proof log paths are written relative to design_path's folder.
nlohmann::json design_json(const nlohmann::json& spec, const CertifiedLoop& c, const DesignExtras& extras,
                           const std::string& design_path);

// Writes it (atomically; refuses to overwrite the inputs).
void write_design_file(const std::string& path, const nlohmann::json& design, const std::vector<std::string>& inputs);

// One line: which certificate the bounds come from and how it was obtained.
std::string certificate_line(const CertifiedLoop& c);

}  // namespace pbound
