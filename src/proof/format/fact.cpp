#include "proof/format/fact.h"

#include <stdexcept>

namespace pbound {

Fact fact_from_json(const nlohmann::json& j) {
  if (!j.is_object()) throw std::invalid_argument("a fact must be a JSON object");
  auto text = [&](const char* key) {
    if (!j.contains(key) || !j[key].is_string()) throw std::invalid_argument(std::string("\"") + key + "\" must be a string");
    return j[key].get<std::string>();
  };
  Fact f;
  f.id = text("id");
  f.rule = text("rule");
  f.statement = text("statement");
  if (!j.contains("cites") || !j["cites"].is_array()) throw std::invalid_argument("\"cites\" must be a list");
  for (const auto& c : j["cites"]) {
    if (!c.is_string()) throw std::invalid_argument("\"cites\" must hold fact ids (strings)");
    f.cites.push_back(c.get<std::string>());
  }
  if (!j.contains("data") || !j["data"].is_object()) throw std::invalid_argument("\"data\" must be an object");
  f.data = j["data"];
  for (const auto& [key, value] : j.items())
    if (key != "id" && key != "rule" && key != "statement" && key != "cites" && key != "data")
      throw std::invalid_argument("unknown field \"" + key + "\"");
  return f;
}

}  // namespace pbound
