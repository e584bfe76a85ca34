#include <set>

#include "check/checker.h"
#include "proof/format/rules.h"
#include "proof/format/statement.h"

namespace pbound::check {

const Fact& Earlier::get(const std::string& id) const {
  auto it = by_id_.find(id);
  if (it == by_id_.end()) throw Mismatch("needs fact " + id + ", which is not an earlier fact");
  return *it->second;
}

const Fact& Earlier::cited(const Fact& f, const std::string& id) const {
  bool cites = false;
  for (const auto& c : f.cites) cites = cites || c == id;
  if (!cites) throw Mismatch("rests on fact " + id + " but does not cite it");
  return get(id);
}

namespace {
// What the format fixes for every fact, before its rule re-derives anything: the data carry
// only the fields the rule defines (rules.h), and the statement is the rule's template
// rendered from the data, so the line a person reads says what the checked data say.
void check_form(const Fact& f) {
  const RuleInfo* rule = find_rule(f.rule);
  if (!rule) throw Mismatch("unknown rule");
  for (const auto& [key, value] : f.data.items()) {
    bool known = false;
    for (const auto& field : rule->fields) known = known || field.name == key;
    if (!known) throw Mismatch("carries the field \"" + key + "\", which rule " + f.rule + " does not define");
  }
  std::string said;
  try {
    said = render_statement(*rule, f.data);
  } catch (const std::invalid_argument& e) {
    throw Mismatch(e.what());
  }
  if (f.statement != said) throw Mismatch("the statement does not say what the data say; from the data: \"" + said + "\"");
}

const RuleCheckers& all_checkers() {
  static const RuleCheckers all = [] {
    RuleCheckers r;
    for (const auto& family : {chain_rule_checkers(), skew_rule_checkers(), lti_rule_checkers(), tight_rule_checkers(),
                          tight_skew_rule_checkers()})
      r.insert(family.begin(), family.end());
    return r;
  }();
  return all;
}
}  // namespace

CheckResult check_log(const std::vector<Fact>& facts) {
  CheckResult result;
  Earlier earlier;
  std::set<std::string> seen;
  auto fail = [&](std::size_t index, const Fact* f, const std::string& what) {
    result.failure = Failure{index, f ? f->id : "(end of log)", f ? f->rule : "", what};
    return result;
  };
  if (facts.empty()) return fail(0, nullptr, "the log has no facts");
  // The problem statement: first, or right after an LTI reduction (lti.spec, lti.reduction).
  const bool lti = facts.front().rule == "lti.spec";
  const std::size_t spec_at = lti ? 2 : 0;
  if (spec_at >= facts.size()) return fail(facts.size(), &facts.back(), "the log ends before the problem statement");
  FinalClaims final_claims;
  if (facts[spec_at].rule == "chain.spec") final_claims = chain_final_claims;
  else if (facts[spec_at].rule == "skew.spec") final_claims = skew_final_claims;
  else if (facts[spec_at].rule == "tight.spec") final_claims = tight_final_claims;
  else if (facts[spec_at].rule == "tight.skew.spec") final_claims = tight_skew_final_claims;
  else return fail(spec_at + 1, &facts[spec_at], "must state the problem (chain.spec, skew.spec, tight.spec or tight.skew.spec)");

  for (std::size_t i = 0; i < facts.size(); ++i) {
    const Fact& f = facts[i];
    if (!seen.insert(f.id).second) return fail(i + 1, &f, "duplicate fact id");
    for (const auto& c : f.cites)
      if (!earlier.has(c)) return fail(i + 1, &f, "cites " + c + ", which is not an earlier fact");
    if (i != spec_at && (f.rule == "chain.spec" || f.rule == "skew.spec" || f.rule == "tight.spec" || f.rule == "tight.skew.spec"))
      return fail(i + 1, &f, "a second problem statement");
    if (i > 0 && f.rule == "lti.spec") return fail(i + 1, &f, "a second LTI system");
    auto it = all_checkers().find(f.rule);
    if (it == all_checkers().end()) return fail(i + 1, &f, "unknown rule");
    try {
      check_form(f);
      it->second(f, earlier);
    } catch (const Mismatch& m) {
      return fail(i + 1, &f, m.what());
    } catch (const std::exception& e) {  // arithmetic on damaged data (division by zero, ...)
      return fail(i + 1, &f, std::string("cannot be re-derived: ") + e.what());
    }
    earlier.add(f);
    result.facts = i + 1;
  }
  try {
    result.claims = final_claims(facts, earlier);
    if (lti) {
      bool linked = earlier.has("lti_link") && earlier.get("lti_link").rule == "lti.link";
      if (!linked) throw Mismatch("the log does not link the certificate to the LTI reduction");
      const bool fed = earlier.has("lti_feedback") && earlier.get("lti_feedback").rule == "lti.feedback";
      if (!fed) throw Mismatch("the log does not give the feedback in the LTI system's coordinates (lti.feedback)");
      result.claims["reduced_from"] = "lti";
      // The controller as checked: the feedback fact's data, with the reduction's M (and D)
      // that its formula reads.
      nlohmann::json fb = earlier.get("lti_feedback").data;
      const nlohmann::json& red = earlier.get("lti_reduction").data;
      fb["M"] = red.at("M");
      if (red.contains("D")) fb["D"] = red.at("D");
      result.claims["feedback"] = fb;
    }
  } catch (const std::exception& e) {
    return fail(facts.size() + 1, nullptr, e.what());
  }
  result.ok = true;
  return result;
}

}  // namespace pbound::check
