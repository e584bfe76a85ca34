// The work of one `certify` call of a front end, without the front end: read the paper's spec,
// certify it (cli/certify_run.h) and write the --json text. benchmarks/python_bench.py runs this
// beside pbound.certify on the same spec to measure the Python module's call overhead.
#include <benchmark/benchmark.h>

#include "cli/certify_run.h"
#include "input/spec.h"

using namespace pbound;

namespace {
void BM_CertifySpecJsonTripleIntegrator(benchmark::State& st) {
  const std::string path = std::string(PBOUND_SOURCE_DIR) + "/examples/triple_integrator.json";
  for (auto _ : st) {
    nlohmann::json spec = load_spec_file(path);
    benchmark::DoNotOptimize(certify_spec(spec, CertifySettings{}).report.dump());
  }
}
BENCHMARK(BM_CertifySpecJsonTripleIntegrator)->Unit(benchmark::kMillisecond);
}  // namespace
