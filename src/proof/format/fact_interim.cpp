// INTERIM (branch h2-tight): the lead's proof/format writes the real fact.cpp; delete this
// file when merging. Minimal definitions of fact.h so that the tight proof logs can be written
// and read on this branch.
#include "proof/format/fact.h"

#include <stdexcept>

namespace pbound {

nlohmann::json fact_to_json(const Fact& f) {
  return {{"id", f.id}, {"rule", f.rule}, {"statement", f.statement}, {"cites", f.cites}, {"data", f.data}};
}

Fact fact_from_json(const nlohmann::json& j) {
  if (!j.is_object()) throw std::invalid_argument("fact: not a JSON object");
  for (const char* k : {"id", "rule"})
    if (!j.contains(k) || !j[k].is_string()) throw std::invalid_argument(std::string("fact: missing string '") + k + "'");
  Fact f;
  f.id = j["id"];
  f.rule = j["rule"];
  if (j.contains("statement") && j["statement"].is_string()) f.statement = j["statement"];
  if (j.contains("cites")) {
    if (!j["cites"].is_array()) throw std::invalid_argument("fact: 'cites' is not a list");
    for (const auto& c : j["cites"]) {
      if (!c.is_string()) throw std::invalid_argument("fact: a citation is not a string");
      f.cites.push_back(c);
    }
  }
  if (j.contains("data")) f.data = j["data"];
  return f;
}

}  // namespace pbound
