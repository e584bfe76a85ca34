#pragma once
// Writing proof logs: producers add facts one by one (each checked against the rule table and
// given its statement) and write the log with its header line (proof/format/proof_log.h).
#include <ostream>
#include <string>
#include <unordered_set>
#include <vector>

#include "proof/format/proof_log.h"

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

// The header line of proof/format/proof_log.h naming this build of pbound, without its newline.
std::string proof_log_header();

// The log as written: the header line, then one fact per line.
void write_proof_log(std::ostream& out, const std::vector<Fact>& facts);

// "out.jsonl" -> "out.md"; any other name gets ".md" appended.
std::string markdown_path_for(const std::string& jsonl_path);

}  // namespace pbound
