#pragma once
// The subcommands of the pbound CLI, each registered by its own file.
// A command's callback returns the process exit code; InputError escaping a callback
// becomes exit code 2 with one line on stderr (see main.cpp).
#include <CLI/CLI.hpp>
#include <functional>

namespace pbound {

using CommandRunner = std::function<int()>;

// Each adds its subcommand to `app` and stores in `run` what to do when it is selected.
void register_certify(CLI::App& app, CommandRunner& run);
void register_reproduce(CLI::App& app, CommandRunner& run);
void register_measure(CLI::App& app, CommandRunner& run);
void register_check(CLI::App& app, CommandRunner& run);
void register_simulate(CLI::App& app, CommandRunner& run);
void register_report(CLI::App& app, CommandRunner& run);
void register_export(CLI::App& app, CommandRunner& run);
void register_tune(CLI::App& app, CommandRunner& run);

}  // namespace pbound
