#pragma once
// A proof log: the facts a certificate rests on, in the order they were derived (fact.h).
// Producers add facts; the checker reads logs back with read_proof_log().
#include <istream>
#include <ostream>
#include <string>
#include <unordered_set>
#include <vector>

#include "proof/format/fact.h"

namespace pbound {

class ProofLog {
 public:
  // Records a fact, with its statement rendered from its data (statement.h), and returns its
  // id. Precondition (std::logic_error otherwise): the id is new, the rule is in the rule
  // table, every cited id is an earlier fact and the data hold every field the template shows.
  const std::string& add(Fact fact);
  bool has(const std::string& id) const;
  const std::vector<Fact>& facts() const { return facts_; }

  std::string jsonl() const;     // one JSON object per line
  std::string markdown() const;  // for a reader beside the paper

 private:
  std::vector<Fact> facts_;
  std::unordered_set<std::string> ids_;
};

// The format's first line, which every log carries and the checker requires:
//   {"format": "pbound-proof-log", "version": 1, "producer": "pbound X.Y.Z"}
// A checker reads the versions it knows and refuses the others (docs/proof-format.md).
constexpr const char* kProofLogFormat = "pbound-proof-log";
constexpr int kProofLogVersion = 1;
std::string proof_log_header();  // the line, without its newline

// The log as written: the header line, then one fact per line.
void write_proof_log(std::ostream& out, const std::vector<Fact>& facts);

// Reads a JSON-lines proof log: the header line first (std::invalid_argument when it is
// missing, of another format or of a version this reader does not know), then the facts. Throws std::invalid_argument("line K: ...") on a line that is
// not a fact (malformed JSON, missing or mistyped fields, brackets nested deeper than
// kMaxFactNesting, checked before parsing); blank lines are skipped.
constexpr std::size_t kMaxFactNesting = 32;
std::vector<Fact> read_proof_log(std::istream& in);

// "out.jsonl" -> "out.md"; any other name gets ".md" appended.
std::string markdown_path_for(const std::string& jsonl_path);

}  // namespace pbound
