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
  const json& dlo = dom0.at("domain_lo");
  const json& dhi = dom0.at("domain_hi");
  Rational edge = rat(dlo[0]);
  int expect = 1;
  for (const auto& [k, d] : slabs) {
    if (k != expect++) throw Mismatch("shards: shard " + std::to_string(expect - 1) + " is missing");
    const json& lo = d->at("lo");
    const json& hi = d->at("hi");
    if (rat(lo[0]) != edge) throw Mismatch("shards: shard " + std::to_string(k) + " does not start where the previous ends");
    for (std::size_t i = 1; i < lo.size(); ++i)
      if (rat(lo[i]) != rat(dlo[i]) || rat(hi[i]) != rat(dhi[i]))
        throw Mismatch("shards: shard " + std::to_string(k) + " is not the whole domain in coordinate " + std::to_string(i + 1));
    edge = rat(hi[0]);
  }
  if (edge != rat(dhi[0])) throw Mismatch("shards: the last shard does not end at the domain's end");
  // Per order: every log bounds it exactly once (check_log's claims already demand that of
  // each log: orders first..p, once each); the combined upper is the max of the shards' uppers,
  // the combined lower the best witness's, and the two must not contradict each other.
  std::map<int, CombinedBound> by_order;
  for (std::size_t k = 0; k < logs.size(); ++k) {
    std::map<int, const Fact*> mine;
    for (const auto& f : logs[k])
      if (f.rule == rules->bound && !mine.emplace(integer_of(f.data.at("order"), "shards: an order"), &f).second)
        throw Mismatch("shards: a log bounds order " + f.data.at("order").dump() + " twice");
    if (k == 0)
      for (const auto& [j, f] : mine) by_order[j] = CombinedBound{j, rat(f->data.at("upper")), rat(f->data.at("lower")), rat(f->data.at("R")), ""};
    if (mine.size() != by_order.size()) throw Mismatch("shards: the logs do not bound the same orders");
    for (const auto& [j, f] : mine) {
      auto it = by_order.find(j);
      if (it == by_order.end()) throw Mismatch("shards: order " + std::to_string(j) + " is not bounded in every shard");
      CombinedBound& b = it->second;
      if (rat(f->data.at("R")) != b.R) throw Mismatch("shards: the logs bound order " + std::to_string(j) + " against different R_j");
      b.upper = std::max(b.upper, rat(f->data.at("upper")));
      b.lower = std::max(b.lower, rat(f->data.at("lower")));
    }
  }
  std::vector<CombinedBound> out;
  for (auto& [j, b] : by_order) {
    if (b.lower > b.upper)
      throw Mismatch("shards: order " + std::to_string(j) + ": a shard's witness exceeds the combined upper bound, so a shard's leaves are false");
    b.status = b.upper <= b.R ? "CERTIFIED" : b.lower > b.R ? "VIOLATED" : "UNDECIDED";
    out.push_back(b);
  }
  return out;
}

}  // namespace pbound::check
