#pragma once
// A proof log: the facts a certificate rests on, in the order they were derived.
// Each fact names its rule (a definition, lemma or assertion of the paper, or an exact
// computation), cites the facts it uses by id, and carries the exact values needed to
// derive it again, so that an independent checker can replay the log entry by entry.
#include <nlohmann/json.hpp>
#include <string>
#include <unordered_set>
#include <vector>

namespace pbound {

struct Fact {
  std::string id;         // unique, e.g. "sigma1.bar2" or "Z[3,1]"
  std::string rule;       // e.g. "Def. 2 (S(p)): C^p at a breakpoint", "Assertion 2: Z_{i,j}"
  std::string statement;  // one human-readable line
  std::vector<std::string> cites;
  nlohmann::json data;    // exact values (rationals as "p/q" strings, polynomials as coefficient lists)
};

class ProofLog {
 public:
  // Records a fact and returns its id. Precondition: the id is new and every cited id exists.
  const std::string& add(Fact fact);
  bool has(const std::string& id) const;
  const std::vector<Fact>& facts() const { return facts_; }

  std::string jsonl() const;     // one JSON object per line
  std::string markdown() const;  // for a reader beside the paper

 private:
  std::vector<Fact> facts_;
  std::unordered_set<std::string> ids_;
};

// "out.jsonl" -> "out.md"; any other name gets ".md" appended.
std::string markdown_path_for(const std::string& jsonl_path);

}  // namespace pbound
