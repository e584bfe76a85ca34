// Every field a rule lists as part of the claim is read by the checker: for one fact of each
// rule in genuine logs of every family, each such field is changed (and the statement
// restated, as a forger would) and the log must be rejected. A field whose change goes
// unnoticed is either informational (and must say so in the rule table, rules.h) or an
// unchecked premise. The few changes that only weaken a true claim are listed with the reason.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "certify/chain_certificate.h"
#include "certify/lti_certificate.h"
#include "certify/skew_certificate.h"
#include "check/checker.h"
#include "optimize/tight_certify.h"
#include "proof/emit/chain_facts.h"
#include "proof/emit/lti_facts.h"
#include "proof/emit/skew_facts.h"
#include "proof/emit/tight_facts.h"
#include "catalog/examples.h"
#include "input/spec.h"
#include "forge.h"
#include "test_support.h"
#include "exact/rational_convert.h"

namespace pbound {
namespace {
using namespace pbound::testing;
using nlohmann::json;

// A different value of the same JSON kind: rationals r -> r + by, integers + by, booleans
// flipped, strings extended, the first element (or member) of a list (or object) changed.
json changed(const json& v, int by) {
  if (v.is_boolean()) return !v.get<bool>();
  if (v.is_number_integer()) return v.get<long>() + by;
  if (v.is_string()) {
    try {
      return exact_string(Rational(parse_rational(v.get<std::string>()) + by));
    } catch (const std::exception&) {
      return v.get<std::string>() + "x";
    }
  }
  if (v.is_array() && !v.empty()) {
    json w = v;
    w[0] = changed(v[0], by);
    return w;
  }
  if (v.is_object() && !v.empty()) {
    json w = v;
    w[v.begin().key()] = changed(v.begin().value(), by);
    return w;
  }
  if (v.is_null()) return "0";
  return json::array({"1"});
}

// (rule, field) pairs whose change by changed() leaves a weaker claim that is still true.
const std::set<std::pair<std::string, std::string>>& weaker_but_true() {
  static const std::set<std::pair<std::string, std::string>> s = {
      // "exact: false" only says the sup was rounded up; the checker confirms c0 <= c0_upper either way.
      {"skew.amplitude", "exact"},
      // A wider interval that still isolates the same root names the same number (the checker
      // requires it to isolate exactly one root of the order's polynomial).
      {"skew.beta_root", "isolating_interval"},
  };
  return s;
}

std::vector<Fact> chain_recursion() { return chain_proof_log(chain_certificate(paper_triple_integrator())).facts(); }
std::vector<Fact> skew_recursion() {
  SkewProblem pr = paper_harmonic_oscillator();
  pr.beta = Rational(7, 20);
  return skew_proof_log(skew_certificate(pr)).facts();
}
std::vector<Fact> lti_recursion(const std::string& example) {
  return lti_proof_log(lti_certificate(parse_lti_problem(load_example(example)))).facts();
}
TightRequest coarse() {
  TightRequest req;
  req.bnb.gap = 0.5;
  req.bnb.max_boxes = 400;
  req.bnb.keep_cover = true;
  req.bnb.threads = 1;
  req.seed_evals = 200;
  return req;
}
std::vector<Fact> chain_tight() {
  ChainCertificate c = chain_certificate(paper_triple_integrator());
  return tight_chain_log(c, c.feedback, coarse(), tight_chain_orders(c, c.feedback, coarse())).facts();
}
std::vector<Fact> skew_tight(const std::string& example) {
  SkewProblem pr = parse_skew_problem(load_example(example));
  if (!pr.beta) pr.beta = Rational(7, 20);
  SkewCertificate c = skew_certificate(pr);
  return tight_skew_log(c, *pr.beta, coarse(), tight_skew_orders(c, *pr.beta, coarse())).facts();
}

// Changes each listed, non-informational field of the first fact of each rule in `log`.
void expect_every_field_checked(const std::vector<Fact>& log, const std::string& what, std::set<std::string>& rules_seen) {
  ASSERT_TRUE(check::check_log(log).ok) << what;
  std::set<std::string> done;
  for (std::size_t i = 0; i < log.size(); ++i) {
    const Fact& f = log[i];
    if (!done.insert(f.rule).second) continue;
    rules_seen.insert(f.rule);
    for (const FieldInfo& field : find_rule(f.rule)->fields) {
      if (field.informational || !f.data.contains(field.name) || weaker_but_true().count({f.rule, field.name})) continue;
      for (int by : {1, -1}) {  // both ways: a change that weakens the claim in one direction is caught too
        std::vector<Fact> forged = log;
        forged[i].data[field.name] = changed(f.data[field.name], by);
        restate(forged);
        EXPECT_FALSE(check::check_log(forged).ok) << what << ": changing " << f.rule << "." << field.name << " of " << f.id
                                                  << " by " << by << " went unnoticed";
      }
    }
  }
}

TEST(CheckedFields, EveryClaimedFieldOfEveryRuleIsReadByTheChecker) {
  std::set<std::string> seen;
  expect_every_field_checked(chain_recursion(), "chain recursion", seen);
  expect_every_field_checked(skew_recursion(), "skew recursion", seen);
  expect_every_field_checked(lti_recursion("lti_double_integrator_rotated"), "lti chain", seen);
  expect_every_field_checked(lti_recursion("lti_oscillator_rotated"), "lti skew", seen);
  expect_every_field_checked(chain_tight(), "tight chain", seen);
  expect_every_field_checked(skew_tight("harmonic_oscillator"), "tight skew", seen);
  expect_every_field_checked(skew_tight("harmonic_oscillator_alpha_three_quarters"), "tight skew q = 2", seen);
  // Every rule of the table was exercised by some genuine log.
  for (const auto& r : rule_table()) EXPECT_TRUE(seen.count(r.id)) << r.id << " appears in no genuine log of this test";
}

// The paths (as JSON pointers) of every object nested inside `v`, `v` itself excluded.
void nested_objects(const json& v, const json::json_pointer& at, std::vector<json::json_pointer>& out) {
  if (v.is_object()) {
    for (const auto& [k, x] : v.items()) {
      if (x.is_object()) out.push_back(at / k);
      nested_objects(x, at / k, out);
    }
  } else if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (v[i].is_object()) out.push_back(at / i);
      nested_objects(v[i], at / i, out);
    }
  }
}

// What a rule does not read, a log may not carry: for the first fact of each rule, a key added
// to any object nested in its data (a saturation piece, a witness, a term...) and any required
// field removed (informational ones too) must each make the log fail.
void expect_every_object_strict(const std::vector<Fact>& log, const std::string& what) {
  ASSERT_TRUE(check::check_log(log).ok) << what;
  std::set<std::string> done;
  for (std::size_t i = 0; i < log.size(); ++i) {
    const Fact& f = log[i];
    if (!done.insert(f.rule).second) continue;
    std::vector<json::json_pointer> objects;
    nested_objects(f.data, json::json_pointer(), objects);
    for (const auto& at : objects) {
      std::vector<Fact> forged = log;
      forged[i].data[at]["extra"] = "1";
      restate(forged);
      EXPECT_FALSE(check::check_log(forged).ok) << what << ": a key added at " << at.to_string() << " of " << f.id << " went unnoticed";
    }
    for (const FieldInfo& field : find_rule(f.rule)->fields) {
      if (field.optional || !f.data.contains(field.name)) continue;
      std::vector<Fact> forged = log;
      forged[i].data.erase(field.name);
      try {
        restate(forged);
      } catch (const std::exception&) {
        continue;  // the statement cannot be rendered without it: the fact fails its form anyway
      }
      EXPECT_FALSE(check::check_log(forged).ok) << what << ": " << f.id << " without its field " << field.name << " went unnoticed";
    }
  }
}

TEST(CheckedFields, NoNestedObjectCarriesAnUnreadKeyAndNoRequiredFieldMayBeMissing) {
  expect_every_object_strict(chain_recursion(), "chain recursion");
  expect_every_object_strict(skew_recursion(), "skew recursion");
  expect_every_object_strict(lti_recursion("lti_double_integrator_rotated"), "lti chain");
  expect_every_object_strict(lti_recursion("lti_oscillator_rotated"), "lti skew");
  expect_every_object_strict(chain_tight(), "tight chain");
  expect_every_object_strict(skew_tight("harmonic_oscillator"), "tight skew");
  expect_every_object_strict(skew_tight("harmonic_oscillator_alpha_three_quarters"), "tight skew q = 2");
}

}  // namespace
}  // namespace pbound
