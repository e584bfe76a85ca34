// `pbound simulate` of the paper's Figure 2 set (10 runs of the triple integrator, t up to 400)
// and of the oscillator's default set, in process: certificate excluded, simulation only.
#include <benchmark/benchmark.h>

#include "optimize/certified_loop.h"
#include "optimize/simulate_spec.h"
#include "input/spec.h"

using namespace pbound;

namespace {
void simulate_example(benchmark::State& st, const std::string& name) {
  json spec = load_spec_file(std::string(PBOUND_SOURCE_DIR) + "/examples/" + name + ".json");
  CertifiedLoop c = certified_loop(spec, "", "");
  SimulateRequest req;
  req.t_end = 400;
  std::size_t recorded = 0;
  for (auto _ : st) {
    SimulationResult r = simulate_spec(spec, c, req);
    for (const auto& tr : r.runs) recorded += tr.size();
    benchmark::DoNotOptimize(r);
  }
  st.counters["recorded_per_run_set"] = benchmark::Counter(static_cast<double>(recorded) / st.iterations());
}

void BM_SimulateFigure2Set(benchmark::State& st) { simulate_example(st, "triple_integrator"); }
BENCHMARK(BM_SimulateFigure2Set)->Unit(benchmark::kMillisecond);

void BM_SimulateOscillatorSet(benchmark::State& st) { simulate_example(st, "harmonic_oscillator"); }
BENCHMARK(BM_SimulateOscillatorSet)->Unit(benchmark::kMillisecond);
}  // namespace
