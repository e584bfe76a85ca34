#pragma once
// A proof log: the facts a certificate rests on, in the order they were derived (fact.h).
// Producers add facts; the checker reads logs back with read_proof_log().
#include <istream>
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

// Reads a JSON-lines proof log. Throws std::invalid_argument("line K: ...") on a line that is
// not a fact (malformed JSON, missing or mistyped fields); blank lines are skipped.
std::vector<Fact> read_proof_log(std::istream& in);

// "out.jsonl" -> "out.md"; any other name gets ".md" appended.
std::string markdown_path_for(const std::string& jsonl_path);

}  // namespace pbound
