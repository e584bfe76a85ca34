#include "proof/emit/proof_log_writer.h"

#include <sstream>
#include <stdexcept>

#include "proof/emit/rule_docs.h"
#include "proof/format/rules.h"
#include "proof/format/statement.h"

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
  for (const auto& f : facts) {
    const nlohmann::json line = {{"id", f.id}, {"rule", f.rule}, {"statement", f.statement}, {"cites", f.cites}, {"data", f.data}};
    out << line.dump() << "\n";
  }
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
    out << "- **" << f.id << "** (`" << f.rule << "`, " << rule_doc(f.rule).reference << "): " << f.statement;
    if (!f.cites.empty()) {
      out << "  \n  *from* ";
      for (std::size_t i = 0; i < f.cites.size(); ++i) out << (i ? ", " : "") << "`" << f.cites[i] << "`";
    }
    out << "\n";
  }
  return out.str();
}

std::string markdown_path_for(const std::string& p) {
  const std::string ext = ".jsonl";
  if (p.size() > ext.size() && p.compare(p.size() - ext.size(), ext.size(), ext) == 0)
    return p.substr(0, p.size() - ext.size()) + ".md";
  return p + ".md";
}

}  // namespace pbound
