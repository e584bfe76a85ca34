// CLI basics: --version names pbound's and the libraries' versions; a mistyped option, command,
// spec key or type gets a one-line error naming the nearest known one; every subcommand's
// --help lists every option, the budget ones too; the man page and the bash completion are
// built from the help and installed by `cmake --install` (make install).
#include <gtest/gtest.h>
#include <unistd.h>

#include <CGAL/version.h>
#include <IpoptConfig.h>
#include <boost/version.hpp>
#include <fmt/format.h>
#include <gmp.h>
#include <mpfr.h>
#include <nlopt.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "input/nearest_name.h"
#include "test_support.h"

using pbound::testing::run_command;
using pbound::testing::line_count;
using pbound::testing::RunResult;
using pbound::testing::run_pbound;
using pbound::testing::source_path;
using pbound::testing::write_spec_file;
namespace fs = std::filesystem;

namespace {
const std::vector<std::string> kCommands = {"certify", "check", "tune", "measure", "reproduce", "simulate", "report", "export"};

std::string build_dir() { return fs::path(PBOUND_BINARY).parent_path().string(); }

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The long options a help text lists ("  --lambda TEXT  ..." or "  -o,--output TEXT  ...").
std::set<std::string> long_options_in(const std::string& help) {
  std::set<std::string> out;
  std::istringstream in(help);
  const std::regex option("^ +(-[A-Za-z],)?(--[A-Za-z0-9-]+)");
  std::smatch m;
  for (std::string line; std::getline(in, line);)
    if (std::regex_search(line, m, option)) out.insert(m[2]);
  return out;
}

// stdout and stderr of a shell command.
std::string shell_output(const std::string& cmd) { return run_command(cmd + " 2>&1").out; }

// Runs the generated completion for the words typed so far (the last one being completed), as
// bash does on TAB: COMP_WORDS and COMP_CWORD set, then the function complete -p names.
std::set<std::string> completions(const std::string& words) {
  const std::string script = build_dir() + "/pbound.bash";
  const std::string out = shell_output("bash -c 'source " + script + "; COMP_WORDS=(" + words +
                                       "); COMP_CWORD=$((${#COMP_WORDS[@]} - 1)); _pbound; printf \"%s\\n\" \"${COMPREPLY[@]}\"'");
  std::set<std::string> result;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) result.insert(line);
  return result;
}

void expect_one_line_hint(const RunResult& r, const std::string& hint, const std::string& what) {
  EXPECT_EQ(r.exit_code, 2) << what << ": " << r.out;
  EXPECT_EQ(line_count(r.out), 1) << what << ": " << r.out;
  EXPECT_NE(r.out.find("did you mean '" + hint + "'?"), std::string::npos) << what << ": " << r.out;
}
}  // namespace

TEST(CliBasics, VersionNamesPboundAndTheLinkedLibrariesVersions) {
  RunResult r = run_pbound("--version", 30);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("^pbound [0-9]+\\.[0-9]+\\.[0-9]+\n"))) << r.out;
  int major = 0, minor = 0, bugfix = 0;
  nlopt_version(&major, &minor, &bugfix);
  // Each library's version as this test reads it (its own run-time function or macros).
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"CGAL", CGAL_VERSION_STR},
      {"GMP", gmp_version},
      {"MPFR", mpfr_get_version()},
      {"Ipopt", IPOPT_VERSION},
      {"NLopt", fmt::format("{}.{}.{}", major, minor, bugfix)},
      {"Boost", fmt::format("{}.{}.{}", BOOST_VERSION / 100000, BOOST_VERSION / 100 % 1000, BOOST_VERSION % 100)}};
  for (const auto& [name, version] : expected)
    EXPECT_TRUE(std::regex_search(r.out, std::regex("\n  " + name + " +" + std::regex_replace(version, std::regex("\\."), "\\.") + "\\b")))
        << name << " " << version << " not in:\n" << r.out;
}

TEST(CliBasics, EditDistanceCountsSwapsAsOneAndNearestNameNeedsAPlausibleTypo) {
  EXPECT_EQ(pbound::edit_distance("lamda", "lambda"), 1u);
  EXPECT_EQ(pbound::edit_distance("tihgt", "tight"), 1u);
  EXPECT_EQ(pbound::edit_distance("saturaton", "saturation"), 1u);
  EXPECT_EQ(pbound::edit_distance("", "abc"), 3u);
  EXPECT_EQ(pbound::nearest_name("--lamda", {"--beta", "--lambda", "--json"}), "--lambda");
  EXPECT_EQ(pbound::nearest_name("--zzzz", {"--beta", "--lambda", "--json"}), "");
  EXPECT_EQ(pbound::nearest_name("p", {"R", "n"}), "");  // one edit of a one-letter name is no evidence
  EXPECT_EQ(pbound::nearest_name("lambda", {"lambda"}), "");  // a known name is no typo
}

TEST(CliBasics, MistypedOptionsAndCommandsNameTheNearestOneInOneLine) {
  const std::string spec = source_path("examples/triple_integrator.json");
  expect_one_line_hint(run_pbound("certify " + spec + " --lamda 18", 30), "--lambda", "--lamda 18");
  expect_one_line_hint(run_pbound("certify " + spec + " --lamda=18", 30), "--lambda", "--lamda=18");
  expect_one_line_hint(run_pbound("tune " + spec + " --tihgt", 30), "--tight", "--tihgt");
  expect_one_line_hint(run_pbound("simulate " + spec + " --t-edn 5", 30), "--t-end", "--t-edn");
  expect_one_line_hint(run_pbound("certify " + spec + " --max-secnds 5", 30), "--max-seconds", "--max-secnds");
  expect_one_line_hint(run_pbound("certfy " + spec, 30), "certify", "certfy");
  RunResult far = run_pbound("certify " + spec + " --zzzz", 30);
  EXPECT_EQ(far.exit_code, 2);
  EXPECT_EQ(line_count(far.out), 1) << far.out;
  EXPECT_NE(far.out.find("unknown option '--zzzz'"), std::string::npos) << far.out;
  EXPECT_EQ(far.out.find("did you mean"), std::string::npos) << far.out;
}

TEST(CliBasics, MistypedSpecKeysAndTypesNameTheNearestOneInOneLine) {
  const std::string chain = R"({"system": {"type": "integrator_chain", "n": 3}, "p": 2, "R": [2, 20, 18], )";
  expect_one_line_hint(run_pbound("certify " + write_spec_file("saturaton", chain + R"("saturaton": {"type": "paper_quartic"}})"), 30),
                       "saturation", "saturaton");
  expect_one_line_hint(run_pbound("certify " + write_spec_file("hermit", chain + R"("saturation": {"type": "hermit"}})"), 30),
                       "hermite", "hermit");
  expect_one_line_hint(
      run_pbound("certify " + write_spec_file("chian", R"({"system": {"type": "integrator_chian", "n": 3}})"), 30),
      "integrator_chain", "integrator_chian");
  expect_one_line_hint(run_pbound("certify " + write_spec_file("mumax", chain + R"("saturation": {"type": "paper_quartic"},
    "mu_mx": ["1/12", "2/5"]})"), 30), "mu_max", "mu_mx");
}

TEST(CliBasics, EverySubcommandsHelpListsItsOptionsTheBudgetOnesToo) {
  std::set<std::string> from_all = long_options_in(run_pbound("--help-all", 30).out);
  for (const auto& cmd : kCommands) {
    RunResult r = run_pbound(cmd + " --help", 30);
    ASSERT_EQ(r.exit_code, 0) << cmd;
    std::set<std::string> listed = long_options_in(r.out);
    for (const char* o : {"--max-seconds", "--max-memory", "--help"}) EXPECT_TRUE(listed.count(o)) << cmd << " --help lacks " << o;
    // The options completion offers are the options the help lists, and each is accepted.
    std::set<std::string> completed;
    for (const auto& c : completions("pbound " + cmd + " --")) completed.insert(c);
    EXPECT_EQ(completed, listed) << cmd;
  }
  EXPECT_TRUE(from_all.count("--version"));
  // A budget option given after the subcommand is the run's budget.
  RunResult b = run_pbound("certify " + source_path("examples/triple_integrator.json") + " --tight --max-seconds 0.001", 30);
  EXPECT_EQ(b.exit_code, 2) << b.out;
  EXPECT_NE(b.out.find("--max-seconds 0.001"), std::string::npos) << b.out;
}

TEST(CliBasics, TheManPageIsBuiltFromTheHelpWithASectionPerSubcommand) {
  const std::string man = read_file(build_dir() + "/pbound.1");
  ASSERT_FALSE(man.empty()) << "no " << build_dir() << "/pbound.1";
  EXPECT_NE(man.find(".TH PBOUND \"1\""), std::string::npos) << man.substr(0, 300);
  for (const auto& cmd : kCommands) EXPECT_NE(man.find("pbound " + cmd + ":"), std::string::npos) << cmd;
  for (const char* s : {"\\-\\-max\\-seconds", "\\-\\-version", "EXIT STATUS", "EXAMPLES", "_float"})
    EXPECT_NE(man.find(s), std::string::npos) << s;
  // The version in the page is the binary's.
  const std::string first = run_pbound("--version", 30).out.substr(0, run_pbound("--version", 30).out.find('\n'));
  EXPECT_NE(man.find(first), std::string::npos) << first;
}

TEST(CliBasics, TheCompletionScriptCompletesSubcommandsAndOptions) {
  const std::string script = build_dir() + "/pbound.bash";
  const std::string reg = shell_output("bash -c 'source " + script + "; complete -p pbound'");
  EXPECT_NE(reg.find("-F _pbound pbound"), std::string::npos) << reg;
  EXPECT_EQ(completions("pbound cer"), std::set<std::string>({"certify"}));
  EXPECT_EQ(completions("pbound t"), std::set<std::string>({"tune"}));
  EXPECT_EQ(completions("pbound \"\"").size(), kCommands.size());
  EXPECT_EQ(completions("pbound certify x.json --lam"), std::set<std::string>({"--lambda"}));
  EXPECT_EQ(completions("pbound --max-seconds 10 cer"), std::set<std::string>({"certify"}));
  EXPECT_EQ(completions("pbound export x.json --la"), std::set<std::string>({"--lang", "--lambda"}));
  EXPECT_EQ(completions("pbound --ver"), std::set<std::string>({"--version"}));
}

TEST(CliBasics, InstallPutsTheBinaryManPageCompletionAndExamplesUnderThePrefix) {
  const fs::path prefix = fs::path(::testing::TempDir()) / ("pbound_install_" + std::to_string(::getpid()));
  fs::remove_all(prefix);
  const std::string cmd = "cmake --install " + build_dir() + " --prefix " + prefix.string() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  for (const char* f : {"bin/pbound", "share/man/man1/pbound.1", "share/bash-completion/completions/pbound",
                        "share/pbound/examples/triple_integrator.json", "share/pbound/schemas/spec.schema.json"})
    EXPECT_TRUE(fs::exists(prefix / f)) << f;
  const std::string installed = (prefix / "bin/pbound").string();
  const std::string out = shell_output(installed + " certify " + (prefix / "share/pbound/examples/triple_integrator.json").string() + " --json");
  EXPECT_NE(out.find("\"lambda_min_float\""), std::string::npos) << out.substr(0, 300);
  fs::remove_all(prefix);
}
