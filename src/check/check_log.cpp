#include <algorithm>
#include <optional>
#include <system_error>
#include <thread>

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

const Fact& Earlier::cited(const Fact& f, const std::string& id, const std::string& rule) const {
  const Fact& c = cited(f, id);
  if (c.rule != rule) throw Mismatch("cites " + id + " as a " + rule + " fact, but its rule is " + c.rule);
  return c;
}

namespace {
// An informational field has the JSON kind of its declared type (no decision reads it, so
// this is all that is checked; every other field is read by its rule's strict readers).
bool of_declared_kind(const nlohmann::json& v, const std::string& type) {
  if (type == "bool") return v.is_boolean();
  if (type == "string") return v.is_string();
  if (type == "list") return v.is_array();
  return false;  // a type no informational field has: refuse rather than guess
}

// What the format fixes for every fact, before its rule re-derives anything: the data carry
// only the fields the rule defines (rules.h), informational ones of their declared kind, and
// the statement is the rule's template rendered from the data, so the line a person reads says
// what the checked data say.
void check_form(const Fact& f) {
  const RuleInfo* rule = find_rule(f.rule);
  if (!rule) throw Mismatch("unknown rule");
  for (const auto& fi : rule->fields)
    if (!fi.optional && !f.data.contains(fi.name)) throw Mismatch("lacks the field \"" + fi.name + "\", which rule " + f.rule + " requires");
  for (const auto& [key, value] : f.data.items()) {
    const FieldInfo* field = nullptr;
    for (const auto& fi : rule->fields)
      if (fi.name == key) field = &fi;
    if (!field) throw Mismatch("carries the field \"" + key + "\", which rule " + f.rule + " does not define");
    if (field->informational && !of_declared_kind(value, field->type))
      throw Mismatch("the informational field \"" + key + "\" is not a " + field->type);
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

// A fact's own check (its form, then its rule); the failure text, if any.
std::optional<std::string> check_fact(const Fact& f, const Earlier& earlier) {
  auto it = all_checkers().find(f.rule);
  if (it == all_checkers().end()) return std::string("unknown rule");
  try {
    check_form(f);
    it->second(f, earlier);
  } catch (const Mismatch& m) {
    return std::string(m.what());
  } catch (const std::exception& e) {  // arithmetic on damaged data (division by zero, ...)
    return std::string("cannot be re-derived: ") + e.what();
  }
  return std::nullopt;
}

// Leaves rest on the problem statement only (no leaf reads another), so a run of them is
// checked by several threads; the failure reported is the first in the log, as sequentially.
bool is_leaf(const Fact& f) { return f.rule == "tight.leaf" || f.rule == "tight.skew.leaf"; }

std::optional<std::pair<std::size_t, std::string>> check_leaves(const std::vector<Fact>& facts,
                                                                 const std::vector<std::size_t>& leaves,
                                                                 const Earlier& earlier, int threads) {
  const std::size_t k = std::max<std::size_t>(1, std::min<std::size_t>(static_cast<std::size_t>(threads), leaves.size()));
  std::vector<std::optional<std::pair<std::size_t, std::string>>> first(k);
  auto work = [&](std::size_t t) {
    for (std::size_t i = t; i < leaves.size(); i += k) {
      if (first[t]) return;  // later leaves of this thread cannot fail earlier in the log
      if (auto what = check_fact(facts[leaves[i]], earlier)) first[t] = {{leaves[i], *what}};
    }
  };
  // A thread the system cannot start (no memory left for its stack) leaves its share to this one.
  std::vector<std::thread> pool;
  pool.reserve(k);
  std::vector<std::size_t> not_started;
  for (std::size_t t = 1; t < k; ++t) {
    try {
      pool.emplace_back(work, t);
    } catch (const std::system_error&) {
      not_started.push_back(t);
    }
  }
  work(0);
  for (std::size_t t : not_started) work(t);
  for (auto& th : pool) th.join();
  std::optional<std::pair<std::size_t, std::string>> out;
  for (const auto& f : first)
    if (f && (!out || f->first < out->first)) out = f;
  return out;
}
}  // namespace

CheckResult check_log(const std::vector<Fact>& facts, int threads) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::min(8u, std::thread::hardware_concurrency())));
  CheckResult result;
  Earlier earlier;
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

  // Leaves wait in `pending` until the next other fact or the end, then are checked together;
  // until then only their ids are known (what they claim is read by no fact before the flush).
  std::vector<std::size_t> pending;
  auto flush = [&]() -> std::optional<CheckResult> {
    if (pending.empty()) return std::nullopt;
    if (auto bad = check_leaves(facts, pending, earlier, threads)) {
      result.facts = bad->first;  // every leaf before it was re-derived
      return fail(bad->first + 1, &facts[bad->first], bad->second);
    }
    result.facts = pending.back() + 1;
    pending.clear();
    return std::nullopt;
  };
  // What the format fixes about a fact's place in the log, before its rule is run.
  auto misplaced = [&](std::size_t i, const Fact& f) -> std::optional<std::string> {
    if (earlier.has(f.id)) return std::string("duplicate fact id");  // every fact before passed and is in earlier
    for (const auto& c : f.cites)
      if (!earlier.has(c)) return "cites " + c + ", which is not an earlier fact";
    if (i != spec_at && (f.rule == "chain.spec" || f.rule == "skew.spec" || f.rule == "tight.spec" || f.rule == "tight.skew.spec"))
      return std::string("a second problem statement");
    if (i > 0 && f.rule == "lti.spec") return std::string("a second LTI system");
    if (all_checkers().find(f.rule) == all_checkers().end()) return std::string("unknown rule");
    return std::nullopt;
  };
  for (std::size_t i = 0; i < facts.size(); ++i) {
    const Fact& f = facts[i];
    if (!is_leaf(f))
      if (auto bad = flush()) return *bad;
    if (auto what = misplaced(i, f)) {
      if (auto bad = flush()) return *bad;  // an earlier leaf's failure comes first
      return fail(i + 1, &f, *what);
    }
    if (is_leaf(f)) {
      pending.push_back(i);
    } else {
      if (auto what = check_fact(f, earlier)) return fail(i + 1, &f, *what);
      result.facts = i + 1;
    }
    earlier.add(f);
  }
  if (auto bad = flush()) return *bad;
  try {
    result.claims = final_claims(facts, earlier);
    if (lti) {
      bool linked = earlier.has("lti_link") && earlier.get("lti_link").rule == "lti.link";
      if (!linked) throw Mismatch("the log does not link the certificate to the LTI reduction");
      const bool fed = earlier.has("lti_feedback") && earlier.get("lti_feedback").rule == "lti.feedback";
      if (!fed) throw Mismatch("the log does not give the feedback in the LTI system's coordinates (lti.feedback)");
      result.claims["reduced_from"] = "lti";
      // A tight skew witness is a state of the certified system, z = M x, not of the plant.
      if (result.claims.contains("orders"))
        for (auto& o : result.claims["orders"])
          if (o.contains("witness_state")) {
            o["witness_reduced_state"] = o["witness_state"];
            o.erase("witness_state");
          }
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
