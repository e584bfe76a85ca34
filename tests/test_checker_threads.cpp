// The checker's answer does not depend on how many threads re-derive the leaves: on an honest
// tight log and on forged ones, every thread count gives the same OK or the same first failing
// fact, with the same message, as one thread.
#include <gtest/gtest.h>

#include "check/checker.h"
#include "forge.h"
#include "test_support.h"

using namespace pbound;
using namespace pbound::testing;

namespace {
const std::vector<Fact>& tight_log() {
  static const std::vector<Fact> log = read_log_file(
      shared_proof_log("tight_triple_integrator_coarse", source_path("examples/triple_integrator.json") + " --tight --gap 0.5 --max-boxes 600"));
  return log;
}

std::string outcome(const check::CheckResult& r) {
  if (r.ok) return "OK, " + std::to_string(r.facts) + " facts";
  return "fact " + std::to_string(r.failure->index) + " (" + r.failure->id + "): " + r.failure->what + " after " +
         std::to_string(r.facts) + " facts";
}

// The leaf's enclosure squeezed to its lower end: a false claim wherever U^(j) is not constant.
void forge_leaf(Fact& f) {
  f.data["enclosure"][1] = f.data["enclosure"][0];
  restate(f);
}
}  // namespace

TEST(CheckerThreads, EveryThreadCountGivesTheSameVerdictAndTheSameFirstFailure) {
  const std::vector<Fact>& honest = tight_log();
  std::vector<std::size_t> leaves;
  for (std::size_t i = 0; i < honest.size(); ++i)
    if (honest[i].rule == "tight.leaf") leaves.push_back(i);
  ASSERT_GT(leaves.size(), 20u);
  struct Case {
    std::vector<Fact> log;
    std::string expected_id;  // empty: the log is honest
  };
  std::vector<Case> cases = {{honest, ""}};
  for (std::size_t k : {std::size_t(1), leaves.size() / 2, leaves.size() - 1}) {
    Case c{honest, honest[leaves[k]].id};
    forge_leaf(c.log[leaves[k]]);
    cases.push_back(c);
  }
  // Two forged leaves, far apart: the earlier one is the failure, whichever thread meets it.
  Case two{honest, honest[leaves[3]].id};
  forge_leaf(two.log[leaves[3]]);
  forge_leaf(two.log[leaves[leaves.size() - 2]]);
  cases.push_back(two);
  for (const Case& c : cases) {
    const check::CheckResult one = check::check_log(c.log, 1);
    if (c.expected_id.empty()) {
      EXPECT_TRUE(one.ok) << outcome(one);
    } else {
      ASSERT_FALSE(one.ok);
      EXPECT_EQ(one.failure->id, c.expected_id) << outcome(one);
    }
    for (int threads : {2, 3, 8}) EXPECT_EQ(outcome(check::check_log(c.log, threads)), outcome(one)) << threads << " threads";
  }
}

// A spec field of the wrong JSON type ("n": 3.0 where the format requires an integer) is
// refused at the spec fact, also right after an honest log whose spec has the same values
// (nlohmann's json equality holds between 3 and 3.0), for every thread count.
TEST(CheckerThreads, AWrongTypeInTheSpecIsRefusedAfterALogWithTheSameValues) {
  const std::vector<Fact> skew =
      read_log_file(shared_proof_log("tight_oscillator_5pct", source_path("examples/harmonic_oscillator.json") + " --tight --gap 0.05"));
  struct Family {
    const std::vector<Fact>* honest;
    std::string spec_rule, field;
  };
  for (const Family& fam : {Family{&tight_log(), "tight.spec", "n"}, Family{&skew, "tight.skew.spec", "q"}}) {
    std::vector<Fact> forged = *fam.honest;
    std::size_t at = forged.size();
    for (std::size_t i = 0; i < forged.size(); ++i)
      if (forged[i].rule == fam.spec_rule) at = i;
    ASSERT_LT(at, forged.size()) << fam.spec_rule;
    nlohmann::json& v = forged[at].data[fam.field];
    ASSERT_TRUE(v.is_number_integer()) << fam.spec_rule << " " << fam.field;
    v = static_cast<double>(v.get<long long>());
    ASSERT_EQ(forged[at].data, fam.honest->at(at).data) << "nlohmann equality no longer holds between 3 and 3.0";
    restate(forged[at]);
    for (int threads : {1, 2}) {
      ASSERT_TRUE(check::check_log(*fam.honest, threads).ok) << fam.spec_rule;
      const check::CheckResult r = check::check_log(forged, threads);
      ASSERT_FALSE(r.ok) << fam.spec_rule << ", " << threads << " threads: " << outcome(r);
      EXPECT_EQ(r.failure->id, forged[at].id) << outcome(r);
      EXPECT_NE(r.failure->what.find("not an integer"), std::string::npos) << outcome(r);
    }
  }
}
