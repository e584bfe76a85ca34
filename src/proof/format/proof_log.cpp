#include "proof/format/proof_log.h"

#include "proof/format/rules.h"
#include "proof/format/statement.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>


namespace pbound {

const std::string& ProofLog::add(Fact fact) {
  if (has(fact.id)) throw std::logic_error("proof log: duplicate fact id " + fact.id);
  const RuleInfo* rule = find_rule(fact.rule);
  if (!rule) throw std::logic_error("proof log: fact " + fact.id + " has unknown rule " + fact.rule);
  try {
    fact.statement = render_statement(*rule, fact.data);
  } catch (const std::invalid_argument& e) {
    throw std::logic_error("proof log: fact " + fact.id + ": " + e.what());
  }
  for (const auto& c : fact.cites)
    if (!has(c)) throw std::logic_error("proof log: fact " + fact.id + " cites unknown " + c);
  ids_.insert(fact.id);
  facts_.push_back(std::move(fact));
  return facts_.back().id;
}

bool ProofLog::has(const std::string& id) const { return ids_.count(id) > 0; }

std::string proof_log_header() {
  return nlohmann::json{{"format", kProofLogFormat}, {"version", kProofLogVersion}, {"producer", std::string("pbound ") + PBOUND_VERSION}}
      .dump();
}

void write_proof_log(std::ostream& out, const std::vector<Fact>& facts) {
  out << proof_log_header() << "\n";
  for (const auto& f : facts) out << fact_to_json(f).dump() << "\n";
}

std::string ProofLog::jsonl() const {
  std::ostringstream out;
  write_proof_log(out, facts_);
  return out.str();
}

std::string ProofLog::markdown() const {
  std::ostringstream out;
  out << "# pbound proof log\n\n"
      << "Each fact below is derived from the facts it cites by the rule it names. Section and\n"
      << "equation names refer to Laporte, Chaillet, Chitour, *Global stabilization of classes of\n"
      << "linear control systems with bounds on the feedback and its successive derivatives*.\n"
      << "Exact data for every fact is in the JSON-lines file next to this one.\n\n";
  std::string section;
  for (const auto& f : facts_) {
    std::string head = f.id.substr(0, f.id.find_first_of(".[:"));
    if (head != section) {
      section = head;
      out << "\n## " << section << "\n\n";
    }
    out << "- **" << f.id << "** (`" << f.rule << "`, " << find_rule(f.rule)->reference << "): " << f.statement;
    if (!f.cites.empty()) {
      out << "  \n  *from* ";
      for (std::size_t i = 0; i < f.cites.size(); ++i) out << (i ? ", " : "") << "`" << f.cites[i] << "`";
    }
    out << "\n";
  }
  return out.str();
}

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
  if (j["version"] != kProofLogVersion)
    throw std::invalid_argument("format version " + j["version"].dump() + " is not one this checker reads (it reads version " +
                                std::to_string(kProofLogVersion) + ")");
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
      nlohmann::json j;
      try {
        j = nlohmann::json::parse(line);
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

std::string markdown_path_for(const std::string& p) {
  const std::string ext = ".jsonl";
  if (p.size() > ext.size() && p.compare(p.size() - ext.size(), ext.size(), ext) == 0)
    return p.substr(0, p.size() - ext.size()) + ".md";
  return p + ".md";
}

}  // namespace pbound
