// pbound_bench --tight-check LOG...: the checker's time on tight proof logs (every leaf
// re-enclosed with the checker's own arithmetic), beside the producer's time in the README.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include "check/checker.h"
#include "check/tight_cover.h"

int tight_check_time(int argc, char** argv) {
  using namespace pbound;
  std::vector<std::vector<Fact>> logs;
  for (int a = 2; a < argc; ++a) {
    std::vector<Fact> log;
    std::ifstream in(argv[a]);
    std::string line;
    while (std::getline(in, line))
      if (!line.empty()) log.push_back(fact_from_json(nlohmann::json::parse(line)));
    auto start = std::chrono::steady_clock::now();
    auto rules = check::tight_rule_checkers();
    for (auto& kv : check::tight_skew_rule_checkers()) rules.insert(kv);  // skew-symmetric logs too
    check::Earlier earlier;
    std::size_t leaves = 0;
    for (const Fact& f : log) {
      try {
        rules.at(f.rule)(f, earlier);
      } catch (const std::exception& e) {
        std::printf("%s: %s fails: %s\n", argv[a], f.id.c_str(), e.what());
        return 1;
      }
      earlier.add(f);
      leaves += f.rule == "tight.leaf" || f.rule == "tight.skew.leaf";
    }
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%s: %zu facts, %zu leaves checked in %.2f s (%.0f leaves/s)\n", argv[a], log.size(), leaves, s, leaves / s);
    logs.push_back(std::move(log));
  }
  if (logs.size() > 1)
    for (const auto& b : check::combine_tight_shards(logs))
      std::printf("combined order %d: upper %s, lower %s, %s\n", b.order, decimal_string(b.upper, 10, Rounding::Up).c_str(),
                  decimal_string(b.lower, 10, Rounding::Down).c_str(), b.status.c_str());
  return 0;
}
