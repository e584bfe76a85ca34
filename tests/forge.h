#pragma once
// Forging proof logs, for the tests that check that `pbound check` rejects false claims. A
// forger who changes a fact's data also rewrites its statement (the format renders it from the
// data, proof/format/statement.h), so restate() keeps a forged log consistent in every field
// the format fixes: it then fails only where its mathematics is false.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "check/checker.h"
#include "exact/rational.h"
#include "proof/emit/proof_log_writer.h"
#include "proof/format/rules.h"
#include "proof/format/statement.h"
#include "exact/rational_convert.h"

namespace pbound::testing {

inline void restate(Fact& f) {
  if (const RuleInfo* r = find_rule(f.rule)) {
    try {
      f.statement = render_statement(*r, f.data);
    } catch (const std::invalid_argument&) {  // data the template cannot show: the checker says so
    }
  }
}
inline void restate(std::vector<Fact>& facts) {
  for (auto& f : facts) restate(f);
}

inline std::vector<Fact> read_log_file(const std::string& path) {
  std::ifstream in(path);
  return read_proof_log(in);
}

inline void write_log_file(const std::string& path, const std::vector<Fact>& facts) {
  std::ofstream out(path);
  write_proof_log(out, facts);
}

// An LTI log without its LTI prefix and link (the facts of rules lti.*, and every cite of one):
// the certificate of the reduced system alone, restated.
inline std::vector<Fact> without_lti_prefix(std::vector<Fact> log) {
  std::vector<Fact> out;
  for (auto& f : log) {
    if (f.rule.rfind("lti.", 0) == 0) continue;
    std::vector<std::string> cites;
    for (const auto& c : f.cites)
      if (c.rfind("lti_", 0) != 0) cites.push_back(c);
    f.cites = cites;
    out.push_back(f);
  }
  restate(out);
  return out;
}

// The index of the nth fact of `rule` that satisfies `pick` (a test failure, and 0, when none).
inline std::size_t nth_fact_index(const std::vector<Fact>& log, const std::string& rule, int nth = 0,
                                  const std::function<bool(const Fact&)>& pick = [](const Fact&) { return true; }) {
  for (std::size_t i = 0; i < log.size(); ++i)
    if (log[i].rule == rule && pick(log[i]) && nth-- == 0) return i;
  ADD_FAILURE() << "no such fact: " << rule;
  return 0;
}

// The forged log restated, then checked: the id of the first failing fact and what the checker
// says, or ("", "") when it passes.
inline std::pair<std::string, std::string> rejection(std::vector<Fact> log) {
  restate(log);
  check::CheckResult r = check::check_log(log);
  if (r.ok) return {"", ""};
  return {r.failure->id, r.failure->what};
}

// A skew leaf that claims its box misses the hemisphere.
inline bool claimed_empty(const Fact& f) { return f.data.value("empty", false); }

// A leaf's claimed enclosure [lo, hi] cut to its lower half [lo, (lo + hi) / 2]: a claim that
// leaves out values the leaf's box reaches.
inline void shrink_enclosure_to_lower_half(Fact& leaf) {
  const Rational lo = parse_rational(leaf.data["enclosure"][0]), hi = parse_rational(leaf.data["enclosure"][1]);
  leaf.data["enclosure"][1] = exact_string(Rational(lo + (hi - lo) / 2));
}

// Skew logs: the first leaf of the witness's order whose box holds the witness's point (w, tau),
// a point of the hemisphere; its claim raised above the witness's exact value, so that it is false
// at that point whatever the checker's method. Returns the leaf's index.
inline std::size_t shrink_a_leaf_below_the_witness(std::vector<Fact>& log) {
  const Fact* witness = nullptr;
  for (const Fact& f : log)
    if (f.rule == "tight.skew.witness" && f.data["point"].is_array()) witness = witness ? witness : &f;
  if (!witness) throw std::logic_error("no witness with a rational point");
  const int order = witness->data["order"].get<int>();
  const Rational v = parse_rational(witness->data["value"]);
  for (std::size_t i = 0; i < log.size(); ++i) {
    Fact& f = log[i];
    if (f.rule != "tight.skew.leaf" || f.data["order"].get<int>() != order) continue;
    bool holds = true;
    for (std::size_t k = 0; k < f.data["lo"].size(); ++k) {
      const Rational x = parse_rational(witness->data["point"][k]);
      holds = holds && parse_rational(f.data["lo"][k]) <= x && x <= parse_rational(f.data["hi"][k]);
    }
    if (!holds) continue;
    const Rational up = parse_rational(f.data["enclosure"][1]);
    f.data["enclosure"] = {exact_string(Rational(v + abs_q(v) / 1000 + Rational(1, 1L << 40))), exact_string(Rational(abs_q(up) + abs_q(v) + 1))};
    restate(f);
    return i;
  }
  throw std::logic_error("no leaf holds the witness");
}

// A leaf's box [lo, hi] from its data, its two halves split at the midpoint of the widest side
// (the split the checker's bisection makes), and its centre.
struct LeafBox {
  std::vector<Rational> lo, hi;
};
inline LeafBox leaf_box(const Fact& f) {
  LeafBox b;
  for (const auto& v : f.data["lo"]) b.lo.push_back(parse_rational(v));
  for (const auto& v : f.data["hi"]) b.hi.push_back(parse_rational(v));
  return b;
}
inline std::pair<LeafBox, LeafBox> halves(const LeafBox& b) {
  std::size_t k = 0;
  for (std::size_t d = 1; d < b.lo.size(); ++d)
    if (b.hi[d] - b.lo[d] > b.hi[k] - b.lo[k]) k = d;
  LeafBox left = b, right = b;
  left.hi[k] = right.lo[k] = (b.lo[k] + b.hi[k]) / 2;
  return {left, right};
}
inline std::vector<Rational> centre(const LeafBox& b) {
  std::vector<Rational> c(b.lo.size());
  for (std::size_t d = 0; d < c.size(); ++d) c[d] = (b.lo[d] + b.hi[d]) / 2;
  return c;
}

}  // namespace pbound::testing
