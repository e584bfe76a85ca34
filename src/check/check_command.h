#pragma once
// The check command, shared by `pbound check` and the separate program `pbound-check`: reads
// proof logs (a regular file below 2 GiB, the format's header, one fact a line:
// docs/proof-format.md), checks each with check_log(), combines tight shards, and prints the
// verdicts. Returns the exit code: 0 every log OK (and the shards combine), 1 a fact fails (or
// the shards do not combine). A file that is not a proof log throws InputError (exit 2) before
// any verdict is printed.
#include <ostream>
#include <string>
#include <vector>

namespace pbound::check {

struct CheckOptions {
  std::vector<std::string> paths;  // (in) the logs
  bool json = false;               // (in) print one JSON object instead of text
  int threads = 0;                 // (in) threads for the leaves (0: the machine's cores, at most 8)
};

int run_check_command(const CheckOptions& options, std::ostream& out);

}  // namespace pbound::check
