#pragma once
// Shared helpers for the tests: canonical rationals, random exact numbers, running the binary.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "exact/rational.h"

namespace pbound::testing {

inline Rational q(long a, long b = 1) {
  Rational r(a, b);
  r.canonicalize();
  return r;
}

// A random rational a/b with |a| <= num_max, 1 <= b <= den_max.
inline Rational random_rational(std::mt19937& rng, long num_max, long den_max) {
  std::uniform_int_distribution<long> num(-num_max, num_max), den(1, den_max);
  return q(num(rng), den(rng));
}

struct RunResult {
  int exit_code;
  std::string out;  // stdout and stderr, merged
};

// Runs a shell command line: its exit code (-1 when it did not exit normally) and its stdout
// (stderr too where the command redirects it), keeping at most max_output bytes.
inline RunResult run_command(const std::string& cmd, std::size_t max_output = std::string::npos) {
  RunResult r{-1, ""};
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0)
    if (r.out.size() < max_output) r.out.append(buf.data(), n);
  int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// Runs the pbound binary with the given arguments (a shell-quoted string). With a timeout, the
// run is stopped after that many seconds (exit code 124: a hang fails the test instead of
// blocking the suite); with a memory cap (KiB), allocation beyond it fails.
inline RunResult run_pbound(const std::string& args, int timeout_seconds = 0, long memory_kb = 0) {
  std::string cmd;
  if (memory_kb > 0) cmd += "ulimit -v " + std::to_string(memory_kb) + "; ";
  if (timeout_seconds > 0) cmd += "timeout " + std::to_string(timeout_seconds) + " ";
  cmd += std::string(PBOUND_BINARY) + " " + args + " 2>&1";
  return run_command(cmd, 65536);
}

// Writes a spec file into the test temporary directory and returns its path.
inline std::string write_spec_file(const std::string& name, const std::string& text) {
  std::string path = ::testing::TempDir() + "/pbound_" + std::to_string(::getpid()) + "_" + name + ".json";
  std::ofstream(path) << text;
  return path;
}

// A point or a box's ends written out for a failure message: exact rationals as p/q, doubles
// to 17 significant digits (both read back exactly).
inline std::string element_text(const Rational& x) { return x.get_str(); }
inline std::string element_text(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}
template <class Vector>
std::string text_of(const Vector& v) {
  std::string s = "(";
  bool first = true;
  for (const auto& x : v) {
    s += (first ? "" : ", ") + element_text(x);
    first = false;
  }
  return s + ")";
}

inline int line_count(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

inline std::string source_path(const std::string& rel) { return std::string(PBOUND_SOURCE_DIR) + "/" + rel; }

// "Exit code 2 with one line, or a correct answer in reasonable time": never 1 (internal
// error), 124 (hang) or a signal; and an answer is checked: certify writes its proof log, which
// the independent checker must accept. options: more arguments of certify.
inline void expect_checked_answer_or_refusal(const std::string& spec, const std::string& what, int timeout, long memory_kb,
                                             const std::string& options = "") {
  const std::string log = ::testing::TempDir() + "/pbound_answer_" + std::to_string(::getpid()) + ".jsonl";
  std::remove(log.c_str());
  RunResult r = run_pbound("certify " + spec + " " + options + " --proof-log " + log, timeout, memory_kb);
  if (r.exit_code == 2) {
    EXPECT_EQ(line_count(r.out), 1) << what << ": a refusal is one line\n" << r.out.substr(0, 400);
    return;
  }
  ASSERT_EQ(r.exit_code, 0) << what << ": exit code " << r.exit_code << " (124 = still running after the time limit)\n"
                            << r.out.substr(0, 400);
  RunResult c = run_pbound("check " + log, timeout, memory_kb);
  EXPECT_EQ(c.exit_code, 0) << what << ": the answer's proof log fails the independent checker\n" << c.out.substr(0, 400);
}

// A proof log several tests read, written once for the whole test run rather than once per
// test process: `pbound certify ARGS --proof-log FILE` into the build tree's fixture folder
// (emptied whenever pbound is rebuilt), written to a temporary name and renamed, so that tests
// running in parallel see either no file or the whole one. Returns FILE. Fails the calling test
// when the run does.
inline std::string shared_proof_log(const std::string& name, const std::string& certify_args) {
  const std::string dir = std::string(PBOUND_FIXTURE_DIR), path = dir + "/" + name + ".jsonl";
  if (std::ifstream(path).good()) return path;
  std::string mk = "mkdir -p '" + dir + "'";
  EXPECT_EQ(std::system(mk.c_str()), 0);
  const std::string tmp = path + "." + std::to_string(::getpid()) + ".tmp";
  RunResult r = run_pbound("certify " + certify_args + " --proof-log " + tmp, 300);
  EXPECT_EQ(r.exit_code, 0) << certify_args << ": " << r.out;
  std::rename(tmp.c_str(), path.c_str());
  std::rename((tmp + ".md").c_str(), (dir + "/" + name + ".md").c_str());  // its markdown twin, beside it
  return path;
}

inline std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// An empty folder of the test temporary directory, unique to this process.
inline std::string scratch_dir(const std::string& name) {
  std::string dir = ::testing::TempDir() + "/pbound_" + name + "_" + std::to_string(::getpid());
  std::system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str());
  return dir;
}

// Random states at several scales (10^-3 .. 10^3 per coordinate, random signs), so that the
// saturations are met in their linear zone, their transitions and their saturated zone.
// With float_exact, every entry is a float (the same state for float and double code).
inline std::vector<std::vector<double>> random_states(int n, std::size_t count, unsigned seed, bool float_exact = false) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), decade(-3.0, 3.0);
  std::vector<std::vector<double>> xs;
  for (std::size_t k = 0; k < count; ++k) {
    double scale = std::pow(10.0, decade(rng));
    std::vector<double> x(n);
    for (double& v : x) v = float_exact ? static_cast<float>(scale * unit(rng)) : scale * unit(rng);
    xs.push_back(x);
  }
  return xs;
}

// `pbound check --json LOGS` where every log holds alone but the shards do not combine: exit 1,
// each log OK, and the combination refused (its "error" names why), not a failed fact.
inline void expect_each_log_ok_and_no_combination(const std::string& logs, const std::string& why = "") {
  RunResult r = run_pbound("check " + logs + " --json", 120);
  EXPECT_EQ(r.exit_code, 1) << logs << "\n" << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << r.out;
  ASSERT_TRUE(j.contains("logs") && !j["logs"].empty()) << r.out;
  for (const auto& l : j["logs"]) EXPECT_EQ(l["status"], "OK") << l.dump();
  ASSERT_TRUE(j.contains("combined") && j["combined"].contains("error")) << r.out;
  EXPECT_NE(j["combined"]["error"].get<std::string>().find(why), std::string::npos) << r.out;
}

}  // namespace pbound::testing
