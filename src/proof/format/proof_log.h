#pragma once
// A proof log: the facts a certificate rests on, in the order they were derived (fact.h), after
// a header line. This is the reading side the checker uses; producers write logs with
// proof/emit/proof_log_writer.h.
#include <istream>
#include <string>
#include <vector>

#include "proof/format/fact.h"

namespace pbound {

// The format's first line, which every log carries and the checker requires:
//   {"format": "pbound-proof-log", "version": 3, "producer": "pbound X.Y.Z"}
// A checker reads the versions it knows and refuses the others (docs/proof-format.md): this one
// writes kProofLogVersion and reads kOldestProofLogVersion..kProofLogVersion (version 2 is
// version 3 without the fields version 3 added, so it is read by the same rules).
constexpr const char* kProofLogFormat = "pbound-proof-log";
constexpr int kProofLogVersion = 3;
constexpr int kOldestProofLogVersion = 2;

// Reads a JSON-lines proof log: the header line first (std::invalid_argument when it is
// missing, of another format or of a version this reader does not know), then the facts.
// Throws std::invalid_argument("line K: ...") on a line that is not a fact (malformed JSON, missing or mistyped fields, brackets nested deeper than
// kMaxFactNesting, checked before parsing); blank lines are skipped.
constexpr std::size_t kMaxFactNesting = 32;
std::vector<Fact> read_proof_log(std::istream& in);

}  // namespace pbound
