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
#include "proof/format/proof_log.h"
#include "proof/format/rules.h"
#include "proof/format/statement.h"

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

}  // namespace pbound::testing
