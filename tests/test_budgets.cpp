// Bounded time and memory for every input: each reproducer family ends within its
// budget with exit code 2 and one line (or a correct result), never a hang, an abort or
// megabytes of stderr. Every child process runs under a wall-clock and a memory cap.
#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/run_budget.h"
#include "exact/budget_error.h"
#include "exact/isolation_budget.h"
#include "exact/real_roots.h"
#include "test_support.h"

using namespace pbound;
using pbound::testing::line_count;
using pbound::testing::q;
using pbound::testing::RunResult;
using pbound::testing::run_pbound;
using pbound::testing::write_spec_file;

namespace {
constexpr int kTimeout = 120;           // s, far above any budget used below: a hang fails
constexpr long kMemoryKb = 6L << 20;    // 6 GiB around the child

void expect_refused_in_one_line(const RunResult& r, const std::string& what, const std::string& must_contain = "") {
  EXPECT_EQ(r.exit_code, 2) << what << ": " << r.out.substr(0, 400);
  EXPECT_EQ(line_count(r.out), 1) << what << ": " << r.out.substr(0, 400);
  EXPECT_EQ(r.out.find("primes"), std::string::npos) << what;
  if (!must_contain.empty()) {
    EXPECT_NE(r.out.find(must_contain), std::string::npos) << what << ": " << r.out.substr(0, 400);
  }
}

std::string hermite_chain(int n, int chain_p, int hermite_p, const std::string& sigma_max, const std::string& L,
                          const std::string& S) {
  std::string R;
  for (int j = 0; j <= chain_p; ++j) R += std::string(j ? ", " : "") + "\"" + std::to_string(1 << j) + "\"";
  return R"({"system": {"type": "integrator_chain", "n": )" + std::to_string(n) + R"(}, "p": )" + std::to_string(chain_p) +
         R"(, "R": [)" + R + R"(], "saturation": {"type": "hermite", "p": )" + std::to_string(hermite_p) +
         R"(, "sigma_max": ")" + sigma_max + R"(", "L": ")" + L + R"(", "S": ")" + S + R"(", "alpha": "1"}})";
}

std::string skew_spec(const std::string& A, const std::string& b, int p, const std::string& alpha) {
  std::string R;
  for (int j = 0; j <= p; ++j) R += std::string(j ? ", " : "") + "\"1\"";
  return R"({"system": {"type": "skew_symmetric", "A": )" + A + R"(, "b": )" + b + R"(}, "p": )" + std::to_string(p) +
         R"(, "R": [)" + R + R"(], "alpha": ")" + alpha + R"("})";
}
const std::string kTwoFrequencies = R"([["0","1","0","0"],["-1","0","0","0"],["0","0","0","2"],["0","0","-2","0"]])";
}  // namespace

// Reproducer 1: a hermite transition with a repeated root of multiplicity p + 1 at L = 1e-297
// made CGAL's modular gcd run out of primes and print forever. Refused before any isolation,
// naming the saturation; variants: other orders, other extreme ranges, other dimensions.
TEST(Budgets, HermiteSaturationWithExtremeRangeIsRefusedInOneLineNamingTheSaturation) {
  struct Case { int n, p, hp; const char *smax, *L, *S; };
  for (const Case& c : {Case{1, 1, 30, "1e300", "1e-297", "1e297"}, Case{4, 3, 30, "1e300", "1e-297", "1e297"},
                        Case{2, 2, 20, "1e250", "1e-250", "1e200"}, Case{3, 1, 12, "7/3", "1/1e290", "1e299"}}) {
    std::string what = "n = " + std::to_string(c.n) + ", hermite p = " + std::to_string(c.hp) + ", L = " + c.L;
    std::string spec = write_spec_file("budget_hermite", hermite_chain(c.n, c.p, c.hp, c.smax, c.L, c.S));
    for (const char* cmd : {"certify ", "measure --max-evals 100 "})
      expect_refused_in_one_line(run_pbound(cmd + spec, kTimeout, kMemoryKb), std::string(cmd) + what, "saturation");
  }
}

// Reproducer 2: the same saturation at a lower order passes the isolation budget but its
// constants make the Assertion-2 expansion grow to gigabytes (4.2 GB, then SIGABRT under a
// 4 GB cap). Under a memory budget it stops with one line, not "GNU MP: Cannot allocate".
TEST(Budgets, ExpansionThatOutgrowsTheMemoryBudgetStopsWithOneLine) {
  std::string spec = write_spec_file("budget_memory", hermite_chain(4, 3, 6, "1e300", "1e-297", "1e297"));
  RunResult r = run_pbound("certify " + spec + " --max-memory 300", kTimeout, kMemoryKb);
  expect_refused_in_one_line(r, "hermite p = 6, --max-memory 300", "budget");
}

// The same input under the time budget instead (the default budget stops it at 60 s).
TEST(Budgets, ExpansionThatOutgrowsTheTimeBudgetStopsWithOneLine) {
  std::string spec = write_spec_file("budget_time", hermite_chain(4, 3, 6, "1e300", "1e-297", "1e297"));
  RunResult r = run_pbound("certify " + spec + " --max-seconds 2", kTimeout, kMemoryKb);
  expect_refused_in_one_line(r, "hermite p = 6, --max-seconds 2", "--max-seconds 2");
}

// Reproducer 3: skew systems with a fractional alpha (2 alpha - 1 = 127/128) ran for minutes.
// Variants: another dimension, another order, another fraction. Each run ends (answer or
// refusal) well within ten times its 3 s budget: the budget is enforced on this path.
TEST(Budgets, SkewSystemWithFractionalAlphaEndsWithinItsTimeBudget) {
  struct Case { std::string A, b; int p; const char* alpha; };
  int k = 0;
  for (const Case& c : {Case{kTwoFrequencies, R"(["0","1","0","1"])", 12, "255/256"},
                        Case{R"([["0","5"],["-5","0"]])", R"(["0","1"])", 8, "255/256"},
                        Case{R"([["0","5"],["-5","0"]])", R"(["0","1"])", 12, "383/256"}}) {
    std::string spec = write_spec_file("budget_skew", skew_spec(c.A, c.b, c.p, c.alpha));
    const std::string log = ::testing::TempDir() + "/pbound_budget_skew_" + std::to_string(::getpid()) + "_" + std::to_string(k++) + ".jsonl";
    std::remove(log.c_str());
    const auto start = std::chrono::steady_clock::now();
    RunResult r = run_pbound("certify " + spec + " --max-seconds 3 --proof-log " + log, kTimeout, kMemoryKb);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::string what = "skew p = " + std::to_string(c.p) + ", alpha = " + c.alpha;
    EXPECT_LT(seconds, 30.0) << what << ": the 3 s budget did not stop the run";
    if (r.exit_code == 0) {  // an answer within the budget: its proof log must pass the checker
      RunResult k = run_pbound("check " + log, kTimeout, kMemoryKb);
      EXPECT_EQ(k.exit_code, 0) << what << ": " << k.out.substr(0, 400);
      continue;
    }
    expect_refused_in_one_line(r, what, "budget");
  }
}

// Reproducer 3, dense: a 32-dimensional skew A with 900-bit entries took 85 s in the exact rank
// of the Kalman matrix; full rank is now proved modulo a prime.
TEST(Budgets, DenseHighDimensionalSkewSystemIsDecidedWithinTheDefaultBudget) {
  const int n = 32;
  std::mt19937 rng(5);
  std::vector<std::vector<std::string>> A(n, std::vector<std::string>(n, "0"));
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      Integer v = 1;
      for (int k = 0; k < 30; ++k) v = v * 1073741824 + static_cast<unsigned long>(rng() % 1073741824);  // ~900 bits
      A[i][j] = v.get_str();
      A[j][i] = "-" + v.get_str();
    }
  std::string rows = "[", b = "[";
  for (int i = 0; i < n; ++i) {
    rows += std::string(i ? "," : "") + "[";
    for (int j = 0; j < n; ++j) rows += std::string(j ? "," : "") + "\"" + A[i][j] + "\"";
    rows += "]";
    b += std::string(i ? "," : "") + "\"" + std::to_string(i + 1) + "\"";
  }
  std::string spec = write_spec_file("budget_dense", skew_spec(rows + "]", b + "]", 0, "1/2"));
  const std::string log = ::testing::TempDir() + "/pbound_budget_dense.jsonl";
  RunResult r = run_pbound("certify " + spec + " --proof-log " + log, kTimeout, kMemoryKb);
  ASSERT_EQ(r.exit_code, 0) << r.out.substr(0, 400);  // decided within the default budget, as the name says
  RunResult k = run_pbound("check " + log, kTimeout, kMemoryKb);  // and the answer re-derived by the checker
  EXPECT_EQ(k.exit_code, 0) << k.out.substr(0, 400);
}

// High orders of steep saturations: the double enclosures of U^(j) over the first boxes are
// infinite. The search must keep bisecting (an infinite upper bound is no gap reached) and, if
// no finite bound is found in time, end with the budget's line, not a floating-point trap.
TEST(Budgets, TightSearchWhoseEnclosuresOverflowTheDoublesEndsWithTheBudgetLineNotACrash) {
  using namespace pbound::testing;
  std::string R = "[\"1\"";
  for (int j = 1; j <= 16; ++j) R += ", \"1000000\"";
  R += "]";
  const std::string spec = write_spec_file("overflowing_tight", R"({"system": {"type": "integrator_chain", "n": 2}, "p": 16, "R": )" + R +
                                                                    R"(, "saturation": {"type": "hermite", "p": 16, "sigma_max": "3/2", "L": "1", "S": "2", "alpha": "1"}, "lambda": "3"})");
  // stderr only (the progress lines and the error line); a trap would give no exit code.
  const RunResult r = run_command("timeout 60 " + std::string(PBOUND_BINARY) + " certify " + spec + " --tight --max-seconds 6 2>&1 >/dev/null");
  const std::string tail = r.out.substr(r.out.size() > 400 ? r.out.size() - 400 : 0);
  EXPECT_EQ(r.exit_code, 2) << tail;
  EXPECT_NE(r.out.find("pbound: error: budget: the tight search ended"), std::string::npos) << tail;
}

// Near its memory limit the checker may fail to start a worker thread: the leaves that thread
// would have checked are then checked by the others, so each run ends with its verdict or with
// the budget's one line, never an abort. Several limits, because where the limit falls (a thread
// stack, a GMP number) varies from run to run.
TEST(Budgets, TheCheckerNearItsMemoryLimitEndsWithItsVerdictOrTheBudgetLineNeverACrash) {
  using namespace pbound::testing;
  const std::string log =
      shared_proof_log("tight_triple_integrator_coarse", source_path("examples/triple_integrator.json") + " --tight --gap 0.5 --max-boxes 600");
  // The lowest limits leave no room for the time limit's own thread: the budget line, not an abort.
  for (long kb : {12000L, 16000L, 24000L, 40000L, 120000L, 150000L, 180000L, 210000L, 240000L}) {
    const RunResult r = run_command("ulimit -v " + std::to_string(kb) + "; " + std::string(PBOUND_CHECK_BINARY) + " --threads 8 " + log + " 2>&1");
    if (r.exit_code == 127 && r.out.find("error while loading shared libraries") != std::string::npos) continue;  // before main
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 2) << "ulimit -v " << kb << ": exit " << r.exit_code << ": " << r.out.substr(0, 300);
    if (r.exit_code == 0) {
      EXPECT_NE(r.out.find(": OK: "), std::string::npos) << r.out.substr(0, 300);
    }
    if (r.exit_code == 2) {
      EXPECT_NE(r.out.find("budget:"), std::string::npos) << "ulimit -v " << kb << ": " << r.out.substr(0, 300);
    }
  }
}

// The branch-and-bound's worker threads and the time limit's thread may not fit a small memory
// limit (--max-memory, or one the process was started with): a worker that cannot start leaves
// its boxes to this thread, the missing watchdog ends the run with the budget line; never an
// abort. Each run ends CERTIFIED (the paper's triple integrator) or with exit 2 and one line.
TEST(Budgets, TheTightSearchNearItsMemoryLimitEndsWithItsResultOrTheBudgetLineNeverACrash) {
  const std::string spec = pbound::testing::source_path("examples/triple_integrator.json");
  auto expect_result_or_budget_line = [](const RunResult& r, const std::string& what) {
    if (r.exit_code == 127 && r.out.find("error while loading shared libraries") != std::string::npos) return;  // before main
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 2) << what << ": exit " << r.exit_code << ": " << r.out.substr(0, 300);
    if (r.exit_code == 0) {
      EXPECT_NE(r.out.find("status: CERTIFIED"), std::string::npos) << what << ": " << r.out.substr(0, 300);
    }
    if (r.exit_code == 2) {
      EXPECT_EQ(line_count(r.out), 1) << what << ": " << r.out.substr(0, 300);
      EXPECT_NE(r.out.find("budget:"), std::string::npos) << what << ": " << r.out.substr(0, 300);
    }
  };
  for (int mib : {80, 100, 150}) {
    const std::string args = "certify " + spec + " --tight --quiet --threads 8 --max-memory " + std::to_string(mib);
    expect_result_or_budget_line(run_pbound(args, kTimeout), args);
  }
  for (long kb : {40000L, 60000L, 100000L}) {
    const std::string args = "certify " + spec + " --tight --quiet --threads 8";
    expect_result_or_budget_line(run_pbound(args, kTimeout, kb), "ulimit -v " + std::to_string(kb) + ": " + args);
  }
}

// Many logs in one run, stopped by the time limit part-way: the run ends with the budget line,
// exit 2 and nothing on stdout (no verdict of the logs checked before the limit, which a reader
// could take for the run's answer); without a limit every log is OK. Both programs.
TEST(Budgets, ACheckStoppedByItsTimeLimitPrintsNoVerdictAndAFinishedOneKeepsItsExitCode) {
  using namespace pbound::testing;
  std::string logs;
  for (int i = 0; i < 600; ++i) logs += " " + source_path("tests/data/golden/accepted/skew_oscillator.jsonl");
  const std::string err = ::testing::TempDir() + "/pbound_budget_stderr_" + std::to_string(::getpid());
  for (const std::string& program : {std::string(PBOUND_CHECK_BINARY), std::string(PBOUND_BINARY) + " check"}) {
    const auto start = std::chrono::steady_clock::now();
    const RunResult whole = run_command(program + " --threads 1" + logs + " 2>/dev/null");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_EQ(whole.exit_code, 0) << program;
    ASSERT_EQ(line_count(whole.out), 600) << program;
    // 0.02 last, only when none of the others was stopped (a machine that got much faster
    // between the runs): some run must be stopped, or the limit is not enforced.
    int stopped = 0;
    for (double part : {0.3, 0.5, 0.7, 0.02}) {
      if (part == 0.02 && stopped > 0) break;
      const std::string limit = std::to_string(seconds * part);
      // One run: its stdout, and its stderr in a file.
      const RunResult out = run_command(program + " --threads 1 --max-seconds " + limit + logs + " 2>" + err);
      const RunResult r = run_command("cat " + err);
      ASSERT_TRUE(out.exit_code == 0 || out.exit_code == 2) << program << " --max-seconds " << limit << ": exit " << out.exit_code;
      if (out.exit_code == 2) {
        ++stopped;
        EXPECT_EQ(out.out, "") << program << " --max-seconds " << limit << ": exit 2 after printing " << line_count(out.out) << " lines";
        EXPECT_NE(r.out.find("budget:"), std::string::npos) << r.out;
      } else {
        EXPECT_EQ(line_count(out.out), 600) << program;
      }
    }
    EXPECT_GT(stopped, 0) << program << ": no run was stopped by a limit below the whole check's " << seconds << " s";
  }
}

// A complete result that stdout does not take (its reader holds the pipe open and never reads):
// the run still ends, with exit 2 and the budget's one line once the writing allowance has
// passed without stdout taking a byte, not before it. A reader that reads slowly, taking less
// than a pipe's page for longer than the allowance, gets all of it and exit 0. The output (400 logs'
// JSON, about 190 KB) is larger than a pipe's buffer, so the writes block.
TEST(Budgets, AStalledReaderEndsTheRunAfterTheWritingAllowanceAndASlowOneGetsTheWholeResult) {
  using namespace pbound::testing;
  std::string logs;
  for (int i = 0; i < 400; ++i) logs += " " + source_path("tests/data/golden/accepted/skew_oscillator.jsonl");
  const std::string dir = scratch_dir("stalled_reader");
  const std::string fifo = dir + "/out", err = dir + "/err";
  ASSERT_EQ(run_command("rm -f " + fifo + " && mkfifo " + fifo).exit_code, 0);
  for (const std::string& program : {std::string(PBOUND_CHECK_BINARY), std::string(PBOUND_BINARY) + " check"}) {
    const std::string command = program + " --json --threads 1 --max-seconds 2" + logs;
    const RunResult whole = run_command(command + " 2>/dev/null");
    ASSERT_EQ(whole.exit_code, 0) << program;
    ASSERT_GT(whole.out.size(), 150000u) << program;
    auto start = std::chrono::steady_clock::now();
    // fd 3 opens the fifo for reading and writing, so the program's open does not wait for a
    // reader, and nobody reads; timeout turns a hang into exit 124.
    const RunResult stalled = run_command("exec 3<>" + fifo + "; timeout 60 " + command + " >" + fifo + " 2>" + err + "; echo $?");
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string message = read_text_file(err);
    EXPECT_EQ(stalled.out, "2\n") << program << ": " << message;
    EXPECT_NE(message.find("budget: the result was complete, but stdout took none of it for 5 s"), std::string::npos)
        << program << ": " << message;
    EXPECT_EQ(line_count(message), 1) << program << ": " << message;
    EXPECT_GE(seconds, pbound::kMinWritingSeconds) << program;
    // stderr the same stalled pipe (2>&1): the line cannot be written, the run ends all the same.
    const RunResult both = run_command("exec 3<>" + fifo + "; timeout 60 " + command + " >" + fifo + " 2>&1; echo $?");
    EXPECT_EQ(both.out, "2\n") << program << " with 2>&1 into the stalled pipe";
    // 100 bytes every 0.5 s for 8 s, then the rest at once: in the slow part no write returns
    // (the pipe is full and no page of it is emptied), only the bytes the reader takes show
    // that it reads.
    start = std::chrono::steady_clock::now();
    const RunResult slow = run_command("{ timeout 60 " + command + " 2>" + err + "; echo $? > " + dir + "/code; } | " +
                                       "{ n=0; i=0; while [ $i -lt 16 ]; do c=$(dd bs=100 count=1 2>/dev/null | wc -c); n=$((n + c)); "
                                       "sleep 0.5; i=$((i + 1)); done; c=$(wc -c); echo $((n + c)); }");
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(read_text_file(dir + "/code"), "0\n") << program << ": " << read_text_file(err);
    EXPECT_EQ(slow.out, std::to_string(whole.out.size()) + "\n") << program;
    EXPECT_GT(seconds, pbound::kMinWritingSeconds) << program << ": the slow reader was not slower than the allowance";
  }
}

// The isolation budget itself: a repeated root with huge coefficients is refused before CGAL
// (whose modular gcd would not end); the same shape with small coefficients is isolated, with
// the multiplicity; a square-free polynomial with large coefficients is within budget.
TEST(IsolationBudget, RepeatedRootWithHugeCoefficientsIsRefusedBeforeCgal) {
  Integer big;
  mpz_ui_pow_ui(big.get_mpz_t(), 2, 1000);
  QPoly lin({Rational(-1) / Rational(big + 1), Rational(1)});  // r - 1/(2^1000 + 1)
  QPoly P = QPoly::constant(Rational(1));
  for (int i = 0; i < 53; ++i) P *= lin;  // a gcd(P, P') of about 52 000 bits
  P *= QPoly({Rational(-2), Rational(0), Rational(1)});
  ASSERT_TRUE(isolation_over_budget(P).has_value());
  EXPECT_THROW(isolate_all_roots(P), BudgetExceeded);
  EXPECT_THROW(count_roots(P, Rational(0), Rational(2)), BudgetExceeded);
}

TEST(IsolationBudget, RepeatedRootWithSmallCoefficientsIsIsolatedWithItsMultiplicity) {
  QPoly P = QPoly({q(-1), q(1)}) * QPoly({q(-1), q(1)}) * QPoly({q(-2), q(1)});  // (r - 1)^2 (r - 2)
  EXPECT_FALSE(isolation_over_budget(P).has_value());
  auto roots = isolate_all_roots(P);
  ASSERT_EQ(roots.size(), 2u);
  EXPECT_EQ(roots[0].lo, q(1));
  EXPECT_EQ(roots[0].multiplicity, 2);
  EXPECT_EQ(roots[1].lo, q(2));
}

TEST(IsolationBudget, SquareFreePolynomialWithLargeCoefficientsIsWithinBudget) {
  Integer big;
  mpz_ui_pow_ui(big.get_mpz_t(), 3, 20000);  // about 31 700 bits
  QPoly P({Rational(-big), q(0), q(1)});     // r^2 - 3^20000: roots +-3^10000
  EXPECT_FALSE(isolation_over_budget(P).has_value());
  auto roots = isolate_all_roots(P);
  ASSERT_EQ(roots.size(), 2u);
  Integer r;
  mpz_ui_pow_ui(r.get_mpz_t(), 3, 10000);
  EXPECT_EQ(roots[1].lo, Rational(r));
}

TEST(IsolationBudget, DegreeSquaredTimesBitsAboveTheBudgetIsRefused) {
  std::vector<Integer> c(1001, Integer(1));
  mpz_ui_pow_ui(c.back().get_mpz_t(), 2, 3000);  // 1000^2 x 3001 > 2e9
  EXPECT_TRUE(isolation_over_budget(c).has_value());
  EXPECT_THROW(require_isolation_budget(c), BudgetExceeded);
}
