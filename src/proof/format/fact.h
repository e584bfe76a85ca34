#pragma once
// One fact of a proof log: what it claims (its exact data), under which rule, from which
// earlier facts. The log is the ordered list of facts; its JSON-lines form is one fact a line:
//   {"id": "Z[3,2]", "rule": "chain.Z", "cites": ["Y[3,2]", "mu2.bar1", ...],
//    "data": {...}, "statement": "|z_3''| <= ... on I_3"}
// Rationals are strings "p/q", polynomials lists of coefficient strings (constant first).
// The rule ids, the paper's reference for each and the data each carries are in rules.h.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace pbound {

struct Fact {
  Fact() = default;
  Fact(std::string id, std::string rule, std::vector<std::string> cites, nlohmann::json data)
      : id(std::move(id)), rule(std::move(rule)), cites(std::move(cites)), data(std::move(data)) {}
  std::string id;    // unique within a log
  std::string rule;  // a rule id of rules.h ("chain.Z", "skew.beta_max", ...)
  std::vector<std::string> cites;
  nlohmann::json data;  // the exact values the rule re-derives or decides
  // One line for a human, rendered from the data by the rule's template (statement.h); the
  // checker renders it again and rejects a fact whose statement differs.
  std::string statement;
};

// Throws std::invalid_argument naming what is missing or of the wrong type.
Fact fact_from_json(const nlohmann::json& j);

}  // namespace pbound
