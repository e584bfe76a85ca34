#pragma once
// The rule table of proof logs: every fact names one of these rules by id; the checker has
// one re-derivation per id (src/check/) and rejects a fact whose rule is not in the table.
// `reference` points into the paper (Laporte, Chaillet, Chitour) or to docs/; `data` lists
// the exact values a fact of that rule carries. The README reproduces this table.
#include <string>
#include <vector>

namespace pbound {

struct RuleInfo {
  std::string id;         // "chain.Z"
  std::string reference;  // "Assertion 2 with Lemma 2"
  std::string claim;      // what a fact of this rule asserts
  std::string data;       // the fields of its data
};

const std::vector<RuleInfo>& rule_table();

// The rule with this id, or nullptr.
const RuleInfo* find_rule(const std::string& id);

}  // namespace pbound
