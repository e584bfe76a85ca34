#pragma once
// The rule table of proof logs: every fact names one of these rules by id; the checker has
// one re-derivation per id (src/check/) and rejects a fact whose rule is not in the table.
// `reference` points into the paper (Laporte, Chaillet, Chitour) or to docs/.
//
// Each rule lists the fields its data may carry. A field is either part of the claim (the
// checker re-derives or decides it) or informational (a pointer for readers, never used by
// any decision); a fact carrying a field its rule does not list is rejected. The statement of
// a fact (the line a person reads) is not free text: it is `statement` rendered from the
// fact's data (statement.h), and the checker compares the two.
#include <string>
#include <vector>

namespace pbound {

struct FieldInfo {
  std::string name;
  std::string type;  // "int", "bool", "string", "rational", "rational[]", "poly", "interval", "matrix", "list", "object"
  bool optional = false;
  bool informational = false;  // never read by a decision; documented as such
};

struct RuleInfo {
  std::string id;         // "chain.Z"
  std::string reference;  // "Assertion 2 with Lemma 2"
  std::string claim;      // what a fact of this rule asserts
  std::vector<FieldInfo> fields;
  std::string statement;  // the template of the human line (statement.h)
  std::string premises;   // the facts a fact of this rule cites (ids), and what they must be
  std::string checks;     // what the checker recomputes or decides; the fact is accepted iff all hold
};

// The checks made at the end of a log of each family (a claim the whole log must make).
struct LogClaimInfo {
  std::string family;  // the first fact's rule (after an LTI prefix): "chain.spec", ...
  std::string checks;
};
const std::vector<LogClaimInfo>& log_claim_table();

const std::vector<RuleInfo>& rule_table();

// The rule with this id, or nullptr.
const RuleInfo* find_rule(const std::string& id);

// The fields as one line: "level: int, value: rational, doc: string (informational)".
std::string fields_text(const RuleInfo& r);

// Every rule and every end-of-log claim as Markdown: the generated part of
// docs/proof-format.md (a test keeps the two equal) and what `pbound check --rules` prints.
std::string rules_markdown();

}  // namespace pbound
