// pbound-check: the independent checker as a program of its own, built from src/check/, the
// proof format and the exact core only (GMP, nlohmann-json; no CGAL, no MPFR, no Boost, no
// certificate code). It runs the code `pbound check` runs.
//   pbound-check [--json] [--threads N] [--max-seconds S] [--max-memory MiB] LOG.jsonl...
//   pbound-check --version | --help
// Exit 0: every log OK; 1: a fact fails (or shards do not combine); 2: bad input, one line.
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

#include "check/check_command.h"
#include "cli/run_budget.h"
#include "exact/input_error.h"
#include "proof/format/proof_log.h"

namespace {

const char* kUsage =
    "usage: pbound-check [--json] [--threads N] [--max-seconds S] [--max-memory MiB] LOG.jsonl...\n"
    "       pbound-check --version | --help\n"
    "Re-derives every fact of pbound proof logs (docs/proof-format.md; pbound check --rules prints\n"
    "its rule section). Exit 0: every log OK;\n"
    "1: a fact fails, or tight shards do not combine; 2: a file is not a proof log, or bad options.\n";

[[noreturn]] void refuse(const std::string& what) {
  std::cerr << "pbound-check: error: " << what << "\n";
  std::exit(2);
}

double number_after(int& i, int argc, char** argv, const std::string& option, double lo, double hi) {
  if (++i >= argc) refuse(option + ": needs a value");
  char* end = nullptr;
  const double v = std::strtod(argv[i], &end);
  if (end == argv[i] || *end != '\0' || !(v >= lo && v <= hi))
    refuse(option + ": must be a number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  pbound::check::CheckOptions options;
  pbound::RunBudget budget;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    }
    if (a == "--version") {
      std::cout << "pbound-check " << PBOUND_VERSION << " (reads " << pbound::kProofLogFormat << " versions "
                << pbound::kOldestProofLogVersion << " to " << pbound::kProofLogVersion << ")\n";
      return 0;
    }
    if (a == "--json") options.json = true;
    else if (a == "--threads") options.threads = static_cast<int>(number_after(i, argc, argv, a, 1, 64));
    else if (a == "--max-seconds") budget.max_seconds = number_after(i, argc, argv, a, 0.001, 1e6);
    else if (a == "--max-memory") budget.max_memory_mib = static_cast<long>(number_after(i, argc, argv, a, 64, 1 << 30));
    else if (!a.empty() && a[0] == '-') refuse("unknown option " + a + " (see pbound-check --help)");
    else options.paths.push_back(a);
  }
  if (options.paths.empty()) refuse("give one or more proof logs");
  pbound::enforce_run_budget(budget, "pbound-check");
  try {
    std::ostringstream result;  // written only once the time limit can no longer end the run
    const int code = pbound::check::run_check_command(options, result);
    pbound::end_run_budget();
    if (!std::cout.flush() || !pbound::write_result(result.str())) refuse("cannot write the result");
    pbound::end_output_budget();
    return code;
  } catch (const pbound::InputError& e) {
    std::cerr << "pbound-check: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "pbound-check: internal error: " << e.what() << "\n";
    return 1;
  }
}
