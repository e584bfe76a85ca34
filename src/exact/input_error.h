#pragma once
// Bad input: a malformed file, an impossible parameter, a saturation outside S(p)...
// The CLI turns it into exit code 2 and the single line what() (which names the field).
#include <stdexcept>
#include <string>

namespace pbound {

struct InputError : std::runtime_error {
  InputError(const std::string& field, const std::string& problem)
      : std::runtime_error(field + ": " + problem), field_(field) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

}  // namespace pbound
