#include "cli/unknown_arguments.h"

#include "exact/input_error.h"
#include "input/nearest_name.h"

namespace pbound {

namespace {
// --long and -s names of the options of `cmd` (positionals have neither).
void add_option_names(const CLI::App& cmd, std::vector<std::string>& out) {
  for (const CLI::Option* o : cmd.get_options()) {
    for (const auto& l : o->get_lnames()) out.push_back("--" + l);
    for (const auto& s : o->get_snames()) out.push_back("-" + s);
  }
}

bool looks_like_option(const std::string& w) {
  return w.size() >= 2 && w[0] == '-' && (std::isalpha(static_cast<unsigned char>(w[1])) || w[1] == '-');
}
}  // namespace

std::string unknown_command_message(CLI::App& app, const std::string& typed) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  return "unknown command '" + echo_input(typed) + "'" + did_you_mean(typed, names) + " (" + list + "; see pbound --help)";
}

std::string unexpected_arguments_message(CLI::App& app, const CLI::ParseError& e) {
  const std::vector<CLI::App*> selected = app.get_subcommands();
  const CLI::App& cmd = selected.empty() ? app : *selected.back();
  const std::string where = selected.empty() ? "pbound" : "pbound " + cmd.get_name();
  for (const std::string& word : app.remaining(true)) {
    if (!looks_like_option(word)) continue;
    const std::string name = word.substr(0, word.find('='));  // --lamda=18
    std::vector<std::string> names;
    add_option_names(cmd, names);
    if (&cmd != &app) add_option_names(app, names);
    const std::string hint = did_you_mean(name, names);
    return "unknown option '" + echo_input(name) + "' for '" + where + "'" +
           (hint.empty() ? " (see " + where + " --help)" : hint);
  }
  return echo_input(e.what(), 1000);
}

}  // namespace pbound
