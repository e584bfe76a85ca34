// Reading proof logs (the checker's side); writing them is proof/emit/proof_log_writer.cpp.
#include "proof/format/proof_log.h"

#include <set>
#include <stdexcept>

#include "exact/input_error.h"

namespace pbound {

namespace {
// The deepest nesting of [ and { in a JSON text, outside strings, without parsing it: a line
// of nested brackets is refused before the parser builds (and frees) a tree that deep.
std::size_t nesting_depth(const std::string& text) {
  std::size_t depth = 0, deepest = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return deepest;
}
}  // namespace

namespace {
// The header line: this format, a version this reader knows, and who wrote it.
void read_header(const nlohmann::json& j) {
  if (!j.is_object() || !j.contains("format"))
    throw std::invalid_argument("the first line is not the format header {\"format\": \"" + std::string(kProofLogFormat) +
                                "\", \"version\": " + std::to_string(kProofLogVersion) + ", ...}");
  if (j["format"] != kProofLogFormat) throw std::invalid_argument("the format is not " + std::string(kProofLogFormat));
  if (!j.contains("version") || !j["version"].is_number_integer())
    throw std::invalid_argument("the header has no integer version");
  const bool known = j["version"].is_number_unsigned() && j["version"].get<unsigned long long>() >= kOldestProofLogVersion &&
                     j["version"].get<unsigned long long>() <= kProofLogVersion;
  if (!known)
    throw std::invalid_argument("format version " + j["version"].dump() + " is not one this checker reads (it reads versions " +
                                std::to_string(kOldestProofLogVersion) + " to " + std::to_string(kProofLogVersion) + ")");
  if (!j.contains("producer") || !j["producer"].is_string()) throw std::invalid_argument("the header does not name its producer");
  for (const auto& [key, value] : j.items())
    if (key != "format" && key != "version" && key != "producer") throw std::invalid_argument("the header has an unknown field \"" + key + "\"");
}
}  // namespace

std::vector<Fact> read_proof_log(std::istream& in) {
  std::vector<Fact> facts;
  std::string line;
  bool header = false;
  for (long k = 1; std::getline(in, line); ++k) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      if (nesting_depth(line) > kMaxFactNesting)
        throw std::invalid_argument("nested deeper than " + std::to_string(kMaxFactNesting) + " levels, which no fact is");
      // One reading only: a NUL would end the text early, and of a key given twice one reader
      // keeps the first value, another the last.
      if (line.find('\0') != std::string::npos) throw std::invalid_argument("the line holds a NUL byte");
      // A byte-order mark is not JSON; some readers skip it at the start of a text, others refuse it.
      if (line.rfind("\xEF\xBB\xBF", 0) == 0) throw std::invalid_argument("the line starts with a byte-order mark, which is not JSON");
      std::vector<std::set<std::string>> keys;  // of each object open at this point of the parse
      auto no_repeated_key = [&](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
        using E = nlohmann::json::parse_event_t;
        if (event == E::object_start) keys.emplace_back();
        if (event == E::object_end) keys.pop_back();
        if (event == E::key && !keys.back().insert(parsed.get<std::string>()).second)
          throw std::invalid_argument("the key \"" + echo_input(parsed.get<std::string>(), 40) + "\" appears twice in one object");
        return true;
      };
      nlohmann::json j;
      try {
        j = nlohmann::json::parse(line, no_repeated_key);
      } catch (const nlohmann::json::parse_error& e) {
        throw std::invalid_argument("not JSON (syntax error at column " + std::to_string(e.byte) + ")");
      }
      if (!header) {
        read_header(j);
        header = true;
        continue;
      }
      facts.push_back(fact_from_json(j));
    } catch (const std::exception& e) {
      throw std::invalid_argument("line " + std::to_string(k) + ": " + e.what());
    }
  }
  return facts;
}

}  // namespace pbound
