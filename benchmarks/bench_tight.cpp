// Speed of the tight certificates (target: the paper's triple integrator at
// lambda = 6.5, both orders to a 1% gap, in under 10 s on this 2-core machine), with the
// boxes per second as a counter; and the oscillator's tight bounds at the paper's beta.
#include <benchmark/benchmark.h>

#include "certify/chain_certificate.h"
#include "certify/skew_certificate.h"
#include "optimize/tight_certify.h"
#include "catalog/examples.h"

using namespace pbound;

namespace {
long total_boxes(const std::vector<TightOrder>& orders) {
  long boxes = 0;
  for (const auto& o : orders) boxes += o.bnb.boxes;
  return boxes;
}

void BM_TightPaperTripleIntegratorAtLambda6_5(benchmark::State& st) {
  ChainProblem pr = paper_triple_integrator();  // lambda = 13/2
  ChainCertificate cert = chain_certificate(pr);
  TightRequest req;
  req.bnb.threads = static_cast<int>(st.range(0));
  long boxes = 0;
  for (auto _ : st) {
    std::vector<TightOrder> orders = tight_chain_orders(cert, cert.feedback, req);
    if (overall(orders) != TightStatus::Certified) st.SkipWithError("not CERTIFIED");
    boxes += total_boxes(orders);
  }
  st.counters["boxes_per_second"] = benchmark::Counter(static_cast<double>(boxes), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TightPaperTripleIntegratorAtLambda6_5)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

void BM_TightPaperOscillator(benchmark::State& st) {
  SkewCertificate cert = skew_certificate(paper_harmonic_oscillator());
  TightRequest req;
  long boxes = 0;
  for (auto _ : st) {
    std::vector<TightOrder> orders = tight_skew_orders(cert, cert.beta_used, req);
    boxes += total_boxes(orders);
  }
  st.counters["boxes_per_second"] = benchmark::Counter(static_cast<double>(boxes), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TightPaperOscillator)->Unit(benchmark::kMillisecond)->UseRealTime();
}  // namespace
