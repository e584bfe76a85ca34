#pragma once
// Forging proof logs, for the tests that check that `pbound check` rejects false claims. A
// forger who changes a fact's data also rewrites its statement (the format renders it from the
// data, proof/format/statement.h), so restate() keeps a forged log consistent in every field
// the format fixes: it then fails only where its mathematics is false.
#include <fstream>
#include <string>
#include <vector>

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

}  // namespace pbound::testing
