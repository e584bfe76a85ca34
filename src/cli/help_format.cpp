#include "cli/help_format.h"

#include <sstream>

namespace pbound {

namespace {
// CLI11's group text without its "Options:" / "Positionals:" heading lines: under a
// subcommand's section those would become sections of their own in the man page.
std::string without_headings(const std::string& text) {
  std::istringstream in(text);
  std::string out, line;
  while (std::getline(in, line))
    if (!line.empty() && line[0] == ' ') out += line + "\n";
  return out;
}
}  // namespace

std::string HelpFormatter::make_subcommands(const CLI::App* app, CLI::AppFormatMode mode) const {
  if (mode != CLI::AppFormatMode::All) return CLI::Formatter::make_subcommands(app, mode);
  // The list first (a section of its own), then each subcommand in full.
  std::ostringstream out;
  out << "\nSubcommands:\n";
  for (const CLI::App* sub : app->get_subcommands({})) out << make_subcommand(sub);
  for (const CLI::App* sub : app->get_subcommands({})) out << "\n" << make_expanded(sub);
  return out.str();
}

// Paragraphs separated by blank lines: help2man formats a paragraph that starts with an
// option as option entries, and any other as text.
std::string HelpFormatter::make_expanded(const CLI::App* sub) const {
  std::ostringstream out;
  out << "pbound " << sub->get_name() << ":\n";
  out << "  " << sub->get_description() << "\n\n";
  out << "  " << CLI::detail::trim_copy(make_usage(sub, "pbound " + sub->get_name())) << "\n\n";
  const std::string positionals = without_headings(make_positionals(sub));
  if (!positionals.empty()) out << positionals << "\n";
  out << without_headings(make_groups(sub, CLI::AppFormatMode::Sub));
  return out.str();
}

}  // namespace pbound
