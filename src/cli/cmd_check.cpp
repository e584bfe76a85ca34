// pbound check PROOF.jsonl... [--json]: re-derive every fact of proof logs with the independent
// checker (src/check/, the code the separate program pbound-check runs too). Exit 0: every log
// OK; 1: a fact fails; 2: a file is unreadable or malformed.
#include <iostream>
#include <memory>
#include <sstream>

#include "check/check_command.h"
#include "exact/input_error.h"
#include "cli/commands.h"
#include "cli/run_budget.h"
#include "proof/emit/rule_docs.h"

namespace pbound {

void register_check(CLI::App& app, CommandRunner& run) {
  auto o = std::make_shared<check::CheckOptions>();
  auto* cmd = app.add_subcommand("check", "Re-derive every fact of proof logs with the independent checker");
  cmd->add_option("logs", o->paths, "proof logs (JSON lines) written by certify --proof-log");
  cmd->add_flag("--json", o->json, "print the result as JSON");
  auto rules = std::make_shared<bool>(false);
  cmd->add_flag("--rules", *rules, "print the rule section of docs/proof-format.md (Markdown) and exit");
  cmd->add_option("--threads", o->threads, "threads for the leaves of tight logs (default: the machine's cores, at most 8)")
      ->check(CLI::Range(1, 64));
  cmd->callback([&run, o, rules] {
    run = [o, rules] {
      if (*rules) {
        std::cout << rules_markdown();
        return 0;
      }
      std::ostringstream result;  // written only once the time limit can no longer end the run
      const int code = check::run_check_command(*o, result);
      end_run_budget();
      // Exit 1 is the checker's "a fact fails": an output that cannot be written is exit 2, as
      // for pbound-check.
      if (!std::cout.flush() || !write_result(result.str())) throw InputError("stdout", "cannot write the result");
      return code;
    };
  });
}

}  // namespace pbound
