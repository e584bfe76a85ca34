// pbound-check, the checker as a program of its own: its sources read no header of CGAL, MPFR,
// Boost, Eigen, NLopt, Ipopt or CLI11 (the compiler lists every header each one includes), the
// binary links none of those libraries, and it gives every golden log the outcome stored with
// it, as `pbound check` does.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "test_support.h"

namespace {
using namespace pbound::testing;

std::string output_of(const std::string& command) { return run_command(command + " 2>&1").out; }

const char* kForbidden[] = {"CGAL", "boost", "mpfr", "eigen3", "nlopt", "coin", "CLI/"};

TEST(TrustedBase, NoSourceOfPboundCheckReadsAHeaderOfTheProducersLibraries) {
  const std::string files = output_of(source_path("scripts/trusted-base.sh") + " --files");
  std::istringstream in(files);
  std::string f, sources;
  int count = 0;
  while (std::getline(in, f))
    if (f.size() > 4 && f.substr(f.size() - 4) == ".cpp") sources += " " + f, ++count;
  ASSERT_GE(count, 20) << files;
  // One make rule per source ("check_log.o: src/check/check_log.cpp ..."), every header listed.
  const std::string deps = output_of("cd " + source_path("") + " && c++ -std=c++17 -M -Isrc -DPBOUND_VERSION='\"\"'" + sources);
  std::istringstream rules(deps);
  std::string line, target;
  int rules_seen = 0;
  while (std::getline(rules, line)) {
    if (!line.empty() && line[0] != ' ') {
      target = line.substr(0, line.find(':'));
      ++rules_seen;
    }
    for (const char* lib : kForbidden) EXPECT_EQ(line.find(lib), std::string::npos) << target << " reads a header of " << lib << ": " << line;
  }
  EXPECT_EQ(rules_seen, count) << deps.substr(0, 500);
}

TEST(TrustedBase, PboundCheckLinksGmpAndTheStandardLibraryOnly) {
  const std::string libs = output_of("ldd " + std::string(PBOUND_CHECK_BINARY));
  ASSERT_NE(libs.find("libgmp"), std::string::npos) << libs;
  for (const char* lib : {"mpfr", "CGAL", "boost", "ipopt", "nlopt", "fmt"}) EXPECT_EQ(libs.find(lib), std::string::npos) << libs;
}

TEST(TrustedBase, PboundCheckGivesEveryGoldenLogItsStoredOutcome) {
  std::ifstream in(source_path("tests/data/golden/expected.json"));
  const nlohmann::json expected = nlohmann::json::parse(in);
  ASSERT_GE(expected.size(), 30u);
  for (const auto& [name, want] : expected.items()) {
    const std::string path = source_path("tests/data/golden/" + name + ".jsonl");
    const RunResult r = run_command(std::string(PBOUND_CHECK_BINARY) + " --json " + path + " 2>&1");
    const std::string& out = r.out;
    EXPECT_EQ(r.exit_code, want["exit_code"].get<int>()) << name << ": " << out;
    if (want["exit_code"] == 1) {
      EXPECT_EQ(nlohmann::json::parse(out)["failure"]["id"], want["fails_at"]) << name;
    }
    if (want["exit_code"] == 2) {
      EXPECT_EQ(line_count(out), 1) << name << ": " << out;
    }
  }
}

}  // namespace

namespace {
// 5997 -> "5 997", as the README writes numbers.
std::string grouped(long v) {
  std::string s = std::to_string(v);
  for (int i = static_cast<int>(s.size()) - 3; i > 0; i -= 3) s.insert(static_cast<std::size_t>(i), " ");
  return s;
}
}  // namespace

TEST(TrustedBase, TheReadmeStatesTheSizeTheScriptMeasures) {
  std::istringstream table(output_of(source_path("scripts/trusted-base.sh")));
  std::string row;
  long files = -1, lines = -1, code = -1, check_code = -1;
  while (std::getline(table, row)) {
    std::vector<std::string> cells;
    std::istringstream cs(row);
    for (std::string c; std::getline(cs, c, '|');) {
      c.erase(0, c.find_first_not_of(' '));
      c.erase(c.find_last_not_of(' ') + 1);
      cells.push_back(c);
    }
    if (cells.size() < 5) continue;
    if (cells[1] == "total") files = std::stol(cells[2]), lines = std::stol(cells[3]), code = std::stol(cells[4]);
    if (cells[1] == "src/check") check_code = std::stol(cells[4]);
  }
  ASSERT_GT(code, 0) << "no total row from scripts/trusted-base.sh";
  std::ifstream in(source_path("README.md"));
  std::stringstream readme;
  readme << in.rdbuf();
  std::string text = readme.str();
  for (auto& c : text)
    if (c == '\n') c = ' ';
  const std::string want = std::to_string(files) + " files, " + grouped(lines) + " lines, " + grouped(code) + " of code (" +
                           grouped(check_code) + " of them in `src/check/`)";
  EXPECT_NE(text.find(want), std::string::npos) << "README.md should say: " << want << " (run scripts/trusted-base.sh)";
}
