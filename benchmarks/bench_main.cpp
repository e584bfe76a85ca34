// pbound_bench: Google Benchmark cases (all bench_*.cpp files) and, with --certify-table, the
// time and peak memory of the chain certificate for the README's grid, one child process each.
#include <benchmark/benchmark.h>

#include <cstring>

int certify_table();  // bench_certify.cpp
int tight_check_time(int argc, char** argv);  // bench_tight_check.cpp

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--certify-table") == 0) return certify_table();
  if (argc > 2 && std::strcmp(argv[1], "--tight-check") == 0) return tight_check_time(argc, argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
