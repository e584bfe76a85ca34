#pragma once
// The rule table of proof logs, as far as the checker reads it: every fact names one of these
// rules by id; the checker has one re-derivation per id (src/check/) and rejects a fact whose
// rule is not in the table.
//
// Each rule lists the fields its data may carry. A field is either part of the claim (the
// checker re-derives or decides it) or informational (a pointer for readers, never used by
// any decision); a fact carrying a field its rule does not list is rejected. The statement of
// a fact (the line a person reads) is not free text: it is `statement` rendered from the
// fact's data (statement.h), and the checker compares the two. What each rule claims, cites
// and recomputes, in words, is its documentation (proof/emit/rule_docs.h), which no decision
// reads and the checker does not link.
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
  std::string id;  // "chain.Z"
  std::vector<FieldInfo> fields;
  std::string statement;  // the template of the human line (statement.h)
};

const std::vector<RuleInfo>& rule_table();

// The rule with this id, or nullptr.
const RuleInfo* find_rule(const std::string& id);

}  // namespace pbound
