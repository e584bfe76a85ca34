// Rules of tight (branch-and-bound) certificates: none on this layer yet, so a log that uses
// one fails as an unknown rule.
#include "check/checker.h"

namespace pbound::check {

RuleCheckers tight_rule_checkers() { return {}; }

}  // namespace pbound::check
