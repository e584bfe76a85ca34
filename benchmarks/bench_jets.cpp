// Jet evaluations per second (n = 3, p = 2, the paper's triple integrator) and the time to find
// the paper triple integrator's sups of |U'| and |U''| with `pbound measure`'s default budget.
#include <benchmark/benchmark.h>

#include "catalog/examples.h"
#include "certify/chain_certificate.h"
#include "numeric/jets.h"
#include "input/spec.h"
#include "optimize/sup_search.h"

using namespace pbound;

namespace {
ChainCertificate paper_certificate() { return chain_certificate(paper_triple_integrator()); }

void BM_ChainJetDouble_n3_p2(benchmark::State& st) {
  ChainCertificate cert = paper_certificate();
  JetEvaluator<double> jet(chain_closed_loop(cert.feedback, 2), 2);
  double D[3];
  double x[3] = {3.1, -1.2, 0.4};
  for (auto _ : st) {
    x[0] += 1e-9;  // keep the compiler from hoisting the evaluation
    jet.derivatives(x, D);
    benchmark::DoNotOptimize(D);
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_ChainJetDouble_n3_p2);

void BM_ChainJetInterval_n3_p2(benchmark::State& st) {
  ChainCertificate cert = paper_certificate();
  JetEvaluator<Interval> jet(chain_closed_loop(cert.feedback, 2), 2);
  Interval D[3];
  Interval x[3] = {Interval(3.1), Interval(-1.2), Interval(0.4)};
  for (auto _ : st) {
    jet.derivatives(x, D);
    benchmark::DoNotOptimize(D);
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_ChainJetInterval_n3_p2);

void BM_SkewJetDouble_n2_p2(benchmark::State& st) {
  SkewProblem pr = paper_harmonic_oscillator();
  pr.p = 2;
  pr.R.push_back(Rational(2));
  JetEvaluator<double> jet(skew_closed_loop(pr, Rational(7, 20)), 2);
  double D[3], x[2] = {2.0, -2.0};
  for (auto _ : st) {
    x[0] += 1e-9;
    jet.derivatives(x, D);
    benchmark::DoNotOptimize(D);
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_SkewJetDouble_n2_p2);

void BM_PaperTripleIntegratorSups(benchmark::State& st) {
  ChainCertificate cert = paper_certificate();
  ClosedLoop loop = chain_closed_loop(cert.feedback, 2);
  std::vector<Rational> S;
  for (const auto& sp : cert.constants.sigma) S.push_back(sp.S);
  ChainBox box(cert.feedback, S);
  SearchOptions o;  // measure's defaults
  for (auto _ : st) {
    SearchReport r = search_sup(loop, box, o);
    st.counters["sup_U1"] = r.orders[0].sup_found;
    st.counters["sup_U2"] = r.orders[1].sup_found;
  }
}
BENCHMARK(BM_PaperTripleIntegratorSups)->Unit(benchmark::kMillisecond)->Iterations(3);
}  // namespace


