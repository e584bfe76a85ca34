// Output files: written completely or not at all, never over an input, every write
// checked; a failed write is exit code 1 (2 for an unusable path) with one line, and leaves an
// earlier file at that path intact. The same for stdout.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <cstdlib>
#include <dirent.h>
#include <fstream>
#include <sstream>
#include <string>

#include "cli/output_files.h"
#include "exact/input_error.h"
#include "test_support.h"

using namespace pbound;
using pbound::testing::line_count;
using pbound::testing::RunResult;
using pbound::testing::run_pbound;
using pbound::testing::source_path;

namespace {
std::string fresh_dir(const std::string& name) {
  std::string d = ::testing::TempDir() + "/pbound_out_" + std::to_string(::getpid()) + "_" + name;
  std::string cmd = "rm -rf '" + d + "' && mkdir -p '" + d + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  return d;
}
std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
int entries(const std::string& dir) {  // files in dir, temporary ones included
  int n = 0;
  if (DIR* d = ::opendir(dir.c_str())) {
    while (dirent* e = ::readdir(d))
      if (std::string(e->d_name) != "." && std::string(e->d_name) != "..") ++n;
    ::closedir(d);
  }
  return n;
}
// Runs a shell command line; stdout and stderr as the command redirects them.
RunResult run_shell(const std::string& cmd) { return pbound::testing::run_command("timeout 60 bash -c '" + cmd + "'"); }
// In a child process: a file size limit of 4 KiB, then a 100 kB write: exit 0 when it threw
// OutputError with a one-line message.
[[noreturn]] void write_beyond_the_file_size_limit(const std::string& d) {
  ::signal(SIGXFSZ, SIG_IGN);
  rlimit rl{};
  rl.rlim_cur = rl.rlim_max = 4096;
  ::setrlimit(RLIMIT_FSIZE, &rl);
  bool threw = false;
  try {
    write_files_atomically({{d + "/log.jsonl", std::string(100000, 'x'), "--proof-log"},
                            {d + "/log.md", "new md", "--proof-log"}});
  } catch (const OutputError& e) {
    threw = std::string(e.what()).find('\n') == std::string::npos;
  }
  std::exit(threw ? 0 : 3);
}
}  // namespace

TEST(OutputFiles, AllFilesAreWrittenWithTheirExactContents) {
  std::string d = fresh_dir("all");
  write_files_atomically({{d + "/a.jsonl", "line 1\nline 2\n", "--proof-log"}, {d + "/a.md", "# md\n", "--proof-log"}});
  EXPECT_EQ(slurp(d + "/a.jsonl"), "line 1\nline 2\n");
  EXPECT_EQ(slurp(d + "/a.md"), "# md\n");
  EXPECT_EQ(entries(d), 2);  // no temporary file left
}

TEST(OutputFiles, AnOutputNamingAnInputIsRefusedAndTheInputIsUnchanged) {
  std::string d = fresh_dir("input");
  write_files_atomically({{d + "/spec.json", "{}", "x"}});
  EXPECT_THROW(write_files_atomically({{d + "/spec.json", "clobbered", "--proof-log"}}, {d + "/spec.json"}), InputError);
  EXPECT_THROW(write_files_atomically({{d + "/./spec.json", "clobbered", "--proof-log"}}, {d + "/spec.json"}), InputError);
  EXPECT_EQ(slurp(d + "/spec.json"), "{}");
}

TEST(OutputFiles, UnusablePathsAreRefusedBeforeAnythingIsWritten) {
  std::string d = fresh_dir("unusable");
  for (const std::string& p : {std::string(""), d, d + "/", d + "/missing/x.jsonl", std::string("/dev/full"),
                               std::string("/dev/null")}) {
    EXPECT_THROW(write_files_atomically({{d + "/ok.jsonl", "a", "--proof-log"}, {p, "b", "--proof-log"}}), InputError) << p;
  }
  EXPECT_THROW(write_files_atomically({{d + "/same", "a", "o"}, {d + "/same", "b", "o"}}), InputError);
  EXPECT_EQ(entries(d), 0);  // the first, valid file was not written either
}

// A name the file system cannot create (longer than a name may be, or in /proc, which root may
// "write" by its permissions) is refused before the computation, and the probe leaves no file.
TEST(OutputFiles, ANameTheFileSystemCannotCreateIsRefusedBeforeTheComputation) {
  const std::string d = fresh_dir("uncreatable");
  const std::string spec = source_path("examples/triple_integrator.json");
  for (const std::string& log : {d + "/" + std::string(300, 'a') + ".jsonl", std::string("/proc/pbound_x.jsonl")}) {
    const RunResult r = run_pbound("certify " + spec + " --proof-log " + log, 60);
    EXPECT_EQ(r.exit_code, 2) << log.substr(0, 80) << ": " << r.out.substr(0, 300);
    EXPECT_EQ(line_count(r.out), 1) << r.out.substr(0, 300);
    const bool named = r.out.find("no file can be created there") != std::string::npos || r.out.find("is not writable") != std::string::npos;
    EXPECT_TRUE(named) << r.out.substr(0, 300);  // "not writable" for /proc when not run as root
  }
  EXPECT_EQ(entries(d), 0);
  ASSERT_EQ(run_pbound("certify " + spec + " --proof-log " + d + "/log.jsonl", 60).exit_code, 0);
  EXPECT_EQ(entries(d), 2);  // the log and its .md, no probe left
}

// A write that fails halfway (here: the file size limit, as a full disk would) throws
// OutputError, removes its temporary files and leaves the earlier files untouched.
TEST(OutputFiles, AFailedWriteLeavesTheEarlierFilesIntactAndNoTemporaryFile) {
  std::string d = fresh_dir("failed");
  write_files_atomically({{d + "/log.jsonl", "old log", "x"}, {d + "/log.md", "old md", "x"}});
  EXPECT_EXIT(write_beyond_the_file_size_limit(d), ::testing::ExitedWithCode(0), "");
  EXPECT_EQ(slurp(d + "/log.jsonl"), "old log");
  EXPECT_EQ(slurp(d + "/log.md"), "old md");
  EXPECT_EQ(entries(d), 2);
}

// The reproducers of these properties through the command line.
TEST(OutputFiles, ProofLogToADeviceOrOverTheSpecIsExitCodeTwoWithOneLine) {
  std::string d = fresh_dir("cli");
  std::string spec = d + "/spec.json";
  std::string original = slurp(source_path("examples/triple_integrator.json"));
  std::ofstream(spec) << original;
  for (const std::string& log : {std::string("/dev/full"), spec, d, std::string("''")}) {
    RunResult r = run_pbound("certify " + spec + " --proof-log " + log, 60);
    EXPECT_EQ(r.exit_code, 2) << log << ": " << r.out.substr(0, 300);
    EXPECT_EQ(line_count(r.out), 1) << log << ": " << r.out.substr(0, 300);
  }
  EXPECT_EQ(slurp(spec), original);
}

TEST(OutputFiles, ProofLogThatCannotBeWrittenIsExitCodeOneAndKeepsTheEarlierLog) {
  std::string d = fresh_dir("cli_fsize");
  std::string spec = source_path("examples/triple_integrator.json");
  ASSERT_EQ(run_pbound("certify " + spec + " --proof-log " + d + "/log.jsonl", 60).exit_code, 0);
  std::string before = slurp(d + "/log.jsonl"), before_md = slurp(d + "/log.md");
  ASSERT_GT(before.size(), 4096u);
  RunResult r = run_shell("trap \"\" XFSZ; ulimit -f 4; " + std::string(PBOUND_BINARY) + " certify " + spec +
                          " --proof-log " + d + "/log.jsonl --lambda 20 2>&1 >/dev/null");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_EQ(line_count(r.out), 1) << r.out;
  EXPECT_EQ(slurp(d + "/log.jsonl"), before);
  EXPECT_EQ(slurp(d + "/log.md"), before_md);
  EXPECT_EQ(entries(d), 2);
}

TEST(OutputFiles, StdoutThatCannotBeWrittenIsExitCodeOneWithOneLine) {
  RunResult r = run_shell(std::string(PBOUND_BINARY) + " certify " + source_path("examples/triple_integrator.json") +
                          " 2>&1 >/dev/full");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_EQ(line_count(r.out), 1) << r.out;
}
