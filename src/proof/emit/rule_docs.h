#pragma once
// The documentation of every rule of the proof format, in words: what a fact of the rule
// claims, where in the paper, what it cites and what the checker recomputes. It is the source
// of the generated rule section of docs/proof-format.md (`pbound check --rules`) and of the
// references in rendered logs. No decision reads it: the checker links only the rule table
// (proof/format/rules.h), and a test keeps one documentation entry per rule, in its order.
#include <string>
#include <vector>

#include "proof/format/rules.h"

namespace pbound {

struct RuleDoc {
  std::string id;         // "chain.Z", as in rule_table()
  std::string reference;  // "Assertion 2 with Lemma 2"
  std::string claim;      // what a fact of this rule asserts
  std::string premises;   // the facts a fact of this rule cites (ids), and what they must be
  std::string checks;     // what the checker recomputes or decides; the fact is accepted iff all hold
};
const std::vector<RuleDoc>& rule_docs();

// The documentation of rule `id`; throws std::logic_error when it has none.
const RuleDoc& rule_doc(const std::string& id);

// The checks made at the end of a log of each family (a claim the whole log must make).
struct LogClaimInfo {
  std::string family;  // the first fact's rule (after an LTI prefix): "chain.spec", ...
  std::string checks;
};
const std::vector<LogClaimInfo>& log_claim_table();

// The fields as one line: "level: int, value: rational, doc: string (informational)".
std::string fields_text(const RuleInfo& r);

// Every rule and every end-of-log claim as Markdown: the generated part of
// docs/proof-format.md (a test keeps the two equal) and what `pbound check --rules` prints.
std::string rules_markdown();

}  // namespace pbound
