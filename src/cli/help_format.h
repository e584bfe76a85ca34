#pragma once
// The layout of `pbound --help-all`, from which the man page is made (help2man): the list of
// subcommands, then each subcommand under its own heading line "pbound NAME:", which help2man
// turns into a section of the man page, with its description, usage and options (help2man's
// option entries). Plain --help is CLI11's own layout.
#include <CLI/CLI.hpp>
#include <string>

namespace pbound {

class HelpFormatter : public CLI::Formatter {
 public:
  std::string make_subcommands(const CLI::App* app, CLI::AppFormatMode mode) const override;
  std::string make_expanded(const CLI::App* sub) const override;
};

}  // namespace pbound
