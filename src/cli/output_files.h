#pragma once
// Writing the files a command produces: all of them or none, never a half-written or clobbered
// file.
//
//   write_files_atomically({{"out.jsonl", log.jsonl(), "--proof-log"},
//                           {"out.md", log.markdown(), "--proof-log"}}, {spec_path});
//
// Each file is written to a temporary file in its target folder (".NAME.tmp-XXXXXX"), every
// write and close is checked, and only when all are complete are they renamed into place, so a
// failure leaves any earlier file at that path intact. Refused before anything is written
// (InputError, exit code 2): an empty path, a path naming a folder, a device or any other
// non-regular file, a folder that does not exist, two outputs naming the same file, or an
// output naming one of `inputs` (the spec would be overwritten). A failed write (a full disk,
// a read-only folder) throws OutputError (exit code 1); the temporary files are removed.
// A run stopped by its budget (run_budget.h) while files are being written leaves no file
// half-written: it waits for the rename, or removes the temporary files.
#include <stdexcept>
#include <string>
#include <vector>

namespace pbound {

struct OutputFile {
  std::string path;
  std::string contents;
  std::string option;  // the option that named the file, for messages ("--proof-log", "--csv")
};

// A write to an output (a file or stdout) failed: one line, exit code 1.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void write_files_atomically(const std::vector<OutputFile>& files, const std::vector<std::string>& inputs = {});

// The checks of write_files_atomically that need no writing, for a command to run before its
// computation (a bad output path is refused at once, not after minutes of work).
void check_output_paths(const std::vector<OutputFile>& files, const std::vector<std::string>& inputs = {});

// Removes the temporary files of a write in progress (after it finished, when called from
// another thread). For the budget guard, right before the process exits.
void abandon_pending_output();

// Flushes and checks stdout: a failed write (e.g. a full disk) throws OutputError.
void finish_stdout();

}  // namespace pbound
