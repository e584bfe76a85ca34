#pragma once
// One-line errors for command-line words pbound does not know, naming the nearest known one
// by edit distance: a mistyped subcommand (certfy -> certify) or option (--lamda -> --lambda).
#include <CLI/CLI.hpp>
#include <string>

namespace pbound {

// "unknown command 'certfy' (did you mean 'certify'?) (certify, check, ...; see pbound --help)"
std::string unknown_command_message(CLI::App& app, const std::string& typed);

// For CLI11's ExtrasError after app.parse: an unknown option named with the nearest option of
// the selected subcommand (or of pbound itself); other unexpected arguments as CLI11 says them.
std::string unexpected_arguments_message(CLI::App& app, const CLI::ParseError& e);

}  // namespace pbound
