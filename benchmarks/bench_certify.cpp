// Speed and memory of the exact chain certificate (issue: paper example < 50 ms as a whole
// process, n = 10 and p = 5 < 2 s, and a table for n in {2,3,5,10,20}, p in {1,2,3,5,8}).
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <vector>

#include "certify/chain_certificate.h"
#include "catalog/examples.h"

using namespace pbound;

namespace {
ChainProblem grid_problem(int n, int p) {
  ChainProblem pr;
  pr.n = n;
  pr.p = p;
  pr.R.assign(static_cast<std::size_t>(p) + 1, Rational(1));
  Saturation s = hermite_saturation(p, Rational(2), Rational(1), Rational(2), Rational(1), "saturation");
  pr.sigma.assign(static_cast<std::size_t>(n), s);
  std::vector<SaturationParams> sp(static_cast<std::size_t>(n), check_membership(s, p, "saturation").params);
  pr.mu_max = default_mu_max(sp);
  return pr;
}


void BM_PaperTripleIntegrator(benchmark::State& st) {
  ChainProblem pr = paper_triple_integrator();
  for (auto _ : st) benchmark::DoNotOptimize(chain_certificate(pr).lambda_min.upper);
}
BENCHMARK(BM_PaperTripleIntegrator)->Unit(benchmark::kMillisecond);

void BM_ChainGrid(benchmark::State& st) {
  ChainProblem pr = grid_problem(static_cast<int>(st.range(0)), static_cast<int>(st.range(1)));
  for (auto _ : st) benchmark::DoNotOptimize(chain_certificate(pr).lambda_min.upper);
}
BENCHMARK(BM_ChainGrid)->Args({3, 2})->Args({5, 3})->Args({10, 5})->Unit(benchmark::kMillisecond);

// Runs f in a child process; returns (seconds measured in the child, peak RSS in KiB).
template <class F>
std::pair<double, long> in_child(F f) {
  int fd[2];
  if (pipe(fd) != 0) return {-1, -1};
  pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    double secs = f();
    if (write(fd[1], &secs, sizeof secs) != sizeof secs) _exit(1);
    _exit(0);
  }
  close(fd[1]);
  double secs = -1;
  if (read(fd[0], &secs, sizeof secs) != sizeof secs) secs = -1;
  close(fd[0]);
  int status = 0;
  rusage ru{};
  wait4(pid, &status, 0, &ru);
  return {secs, ru.ru_maxrss};
}

double whole_process_seconds(const char* binary, const char* spec) {
  auto t0 = std::chrono::steady_clock::now();
  pid_t pid = fork();
  if (pid == 0) {
    freopen("/dev/null", "w", stdout);
    execl(binary, binary, "certify", spec, static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

int certify_table() {
  double best = 1e9;
  for (int k = 0; k < 20; ++k)
    best = std::min(best, whole_process_seconds(PBOUND_BINARY, PBOUND_SOURCE_DIR "/examples/triple_integrator.json"));
  std::printf("paper triple integrator, whole process (pbound certify), best of 20: %.1f ms\n\n", best * 1e3);
  std::printf("| n \\ p | 1 | 2 | 3 | 5 | 8 |\n|---|---|---|---|---|---|\n");
  for (int n : {2, 3, 5, 10, 20}) {
    std::printf("| %d |", n);
    for (int p : {1, 2, 3, 5, 8}) {
      auto [secs, kib] = in_child([&]() {
        ChainProblem pr = grid_problem(n, p);
        auto t0 = std::chrono::steady_clock::now();
        ChainCertificate c = chain_certificate(pr);
        benchmark::DoNotOptimize(c.lambda_min.upper);
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      });
      std::printf(" %.3g s, %.1f MiB |", secs, kib / 1024.0);
      std::fflush(stdout);
    }
    std::printf("\n");
  }
  return 0;
}
