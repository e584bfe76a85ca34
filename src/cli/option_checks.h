#pragma once
// Checks shared by the options of several commands.
#include <CLI/CLI.hpp>

namespace pbound {

// An option given with an empty value (--lambda "") is an error, not the option left out.
inline CLI::Validator non_empty_value() {
  return CLI::Validator([](std::string& v) { return v.empty() ? std::string("must not be empty") : std::string(); },
                        "NONEMPTY");
}

// A count or seed: digits only (CLI11 would turn "-1" into a huge unsigned value).
inline CLI::Validator non_negative_integer() {
  return CLI::Validator(
      [](std::string& v) {
        if (v.empty() || v.size() > 18 || v.find_first_not_of("0123456789") != std::string::npos)
          return std::string("must be an integer from 0 to 10^18 - 1");
        return std::string();
      },
      "UINT");
}

}  // namespace pbound
