#include "check/tight_cover.h"

#include <map>

#include "check/checker.h"
#include "check/read_exact.h"
#include "check/tight_tree.h"

namespace pbound::check {

namespace {
using nlohmann::json;

const Fact& find(const std::vector<Fact>& log, const std::string& id) {
  for (const auto& f : log)
    if (f.id == id) return f;
  throw Mismatch("shards: a log has no fact '" + id + "'");
}
Rational rat(const json& v) { return rational_of(v, "shards"); }

// The problem statement: the first fact, or the third after an LTI reduction (whose two facts
// then must be the same in every shard: the bound is of that plant).
const std::string& problem_rule(const std::vector<Fact>& log) {
  static const std::string none;
  const std::size_t at = !log.empty() && log.front().rule == "lti.spec" ? 2 : 0;
  return at < log.size() ? log[at].rule : none;
}
}  // namespace


std::vector<CombinedBound> combine_tight_shards(const std::vector<std::vector<Fact>>& logs) {
  if (logs.empty()) throw Mismatch("shards: no logs");
  const TightRules* rules = tight_rules_for_spec(problem_rule(logs[0]));
  if (!rules) throw Mismatch("shards: not a tight log");
  const bool lti = logs[0].front().rule == "lti.spec";
  for (const auto& log : logs) {
    if (problem_rule(log) != rules->spec || (log.front().rule == "lti.spec") != lti)
      throw Mismatch("shards: the logs are of different kinds of system");
    if (lti && (find(log, "lti_spec").data != find(logs[0], "lti_spec").data ||
                find(log, "lti_reduction").data != find(logs[0], "lti_reduction").data))
      throw Mismatch("shards: the logs reduce different LTI systems");
  }
  const json spec = find(logs[0], rules->spec).data;
  const json& dom0 = find(logs[0], rules->domain).data;
  std::map<int, const json*> slabs;  // k -> domain data
  int N = 0;
  for (const auto& log : logs) {
    if (find(log, rules->spec).data != spec) throw Mismatch("shards: the logs certify different closed loops");
    const json& d = find(log, rules->domain).data;
    if (d.at("domain_lo") != dom0.at("domain_lo") || d.at("domain_hi") != dom0.at("domain_hi"))
      throw Mismatch("shards: the logs have different domains");
    int k = 1, n = 1;
    if (d.contains("shard")) k = integer_of(d["shard"].at("k"), "shards: k"), n = integer_of(d["shard"].at("n"), "shards: n");
    if (N == 0) N = n;
    if (n != N) throw Mismatch("shards: the logs split the domain into different numbers of shards");
    if (!slabs.emplace(k, &d).second) throw Mismatch("shards: shard " + std::to_string(k) + " appears twice");
  }
  if (static_cast<int>(slabs.size()) != N) throw Mismatch("shards: " + std::to_string(slabs.size()) + " of " + std::to_string(N) + " shards given");
  // Every log passed check_log, so (check_slab, tight_claims, check_tight_bound): the keys, N of
  // them in 1..N, are 1..N; each slab is whole in the other coordinates, and only slab N ends
  // where the domain does; every log bounds orders first..p once each against the spec's R_j,
  // with lower <= upper. What is left to decide: consecutive slabs meet.
  Rational edge = rat(dom0.at("domain_lo")[0]);
  for (const auto& [k, d] : slabs) {
    if (rat(d->at("lo")[0]) != edge) throw Mismatch("shards: shard " + std::to_string(k) + " does not start where the previous ends");
    edge = rat(d->at("hi")[0]);
  }
  // Per order: the combined upper is the max of the shards' uppers, the combined lower the best
  // witness's.
  std::map<int, CombinedBound> by_order;
  for (const auto& log : logs)
    for (const auto& f : log) {
      if (f.rule != rules->bound) continue;
      const int j = integer_of(f.data.at("order"), "shards: an order");
      const Rational upper = rat(f.data.at("upper")), lower = rat(f.data.at("lower"));
      auto [it, first] = by_order.emplace(j, CombinedBound{j, upper, lower, rat(f.data.at("R")), ""});
      it->second.upper = std::max(it->second.upper, upper);
      it->second.lower = std::max(it->second.lower, lower);
    }
  std::vector<CombinedBound> out;
  for (auto& [j, b] : by_order) {
    b.status = b.upper <= b.R ? "CERTIFIED" : b.lower > b.R ? "VIOLATED" : "UNDECIDED";
    out.push_back(b);
  }
  return out;
}

}  // namespace pbound::check
