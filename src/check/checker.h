#pragma once
// The independent proof checker (`pbound check`). It re-derives every fact of a proof log
// from the facts it cites, under the fact's rule, with its own exact arithmetic: it links
// exact/ (rationals, polynomials) and proof/format/ only, never the certificate code, and it
// decides signs and roots with its own Sturm sequences, not CGAL.
//
// Contract: check_log() returns OK only if every fact's data equal what its rule re-derives
// from earlier, cited facts, every sign claim is decided again exactly, and every citation
// names an earlier fact. A rule the checker does not know is a failure, never a skip.
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "check/chain_gains.h"
#include "proof/format/fact.h"

namespace pbound::check {

// Thrown by a rule checker: `what` says in one line what differs.
struct Mismatch : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The facts seen so far, by id (a rule checker reads only the facts its fact cites).
class Earlier {
 public:
  // The cited fact `id` of `f`. Throws Mismatch if f does not cite it or it is not earlier.
  const Fact& cited(const Fact& f, const std::string& id) const;
  // The same, whose rule must be `rule` (an id alone could name a fact checked for something else).
  const Fact& cited(const Fact& f, const std::string& id, const std::string& rule) const;
  // The earlier fact `id`, cited or not (for rules whose premises are implicit, e.g. the spec).
  const Fact& get(const std::string& id) const;
  bool has(const std::string& id) const { return by_id_.count(id) > 0; }
  void add(const Fact& f) { by_id_.emplace(f.id, &f); }

 private:
  std::unordered_map<std::string, const Fact*> by_id_;
};

// Re-derives one fact; throws Mismatch when it does not follow.
using RuleChecker = std::function<void(const Fact&, const Earlier&)>;
using RuleCheckers = std::map<std::string, RuleChecker>;

// Each family of rules registers its checkers (check/chain_rules.cpp, skew_rules.cpp, ...).
RuleCheckers chain_rule_checkers();
RuleCheckers skew_rule_checkers();
RuleCheckers tight_rule_checkers();
RuleCheckers tight_skew_rule_checkers();
RuleCheckers lti_rule_checkers();

// After every fact passed: the final claims a log of that family must make (each order's
// verdict, the threshold), confirmed and returned as JSON; throws Mismatch when one is missing.
using FinalClaims = std::function<nlohmann::json(const std::vector<Fact>&, const Earlier&)>;
nlohmann::json chain_final_claims(const std::vector<Fact>& facts, const Earlier& earlier);
nlohmann::json skew_final_claims(const std::vector<Fact>& facts, const Earlier& earlier);
nlohmann::json tight_final_claims(const std::vector<Fact>& facts, const Earlier& earlier);
nlohmann::json tight_skew_final_claims(const std::vector<Fact>& facts, const Earlier& earlier);

// Theorem 1's gains (check/chain_gains.h) at the lambda a recursion chain log uses: its spec's
// lambda, else its lambda_min's upper. From the log's spec and saturation facts, both checked
// before; throws Mismatch.
ChainGains recursion_chain_gains(const Earlier& earlier);

struct Failure {
  std::size_t index = 0;  // 1-based position of the fact in the log
  std::string id, rule, what;
};

struct CheckResult {
  bool ok = false;
  std::size_t facts = 0;           // facts re-derived (all of them when ok)
  std::optional<Failure> failure;  // the first failing fact
  nlohmann::json claims;           // the final claims confirmed (verdicts, lambda_min or beta_max, bounds)
};

// Checks a whole log, facts in order.
// threads: for the runs of leaf facts (0: the machine's cores, at most 8); the result is the
// same for every count (a thread the system cannot start leaves its share to the caller). Each
// thread keeps its own parsed spec, so the memory used grows with the count, and a run near the
// memory budget may reach it (exit 2, no verdict) with more threads and not with fewer.
CheckResult check_log(const std::vector<Fact>& facts, int threads = 0);

}  // namespace pbound::check
