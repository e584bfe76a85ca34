#pragma once
// Bad input: a malformed file, an impossible parameter, a saturation outside S(p)...
// The CLI turns it into exit code 2 and the single line what() (which names the field).
#include <stdexcept>
#include <string>

namespace pbound {

// Raw input (a value, a key, a path) as it may appear inside a one-line message: control
// characters escaped (\n, \t, \xNN), and cut to about `max` bytes with "..." (never inside a
// UTF-8 character) so that a megabyte-long value does not become a megabyte-long message.
inline std::string echo_input(const std::string& raw, std::size_t max = 80) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    unsigned char c = static_cast<unsigned char>(raw[i]);
    if (out.size() >= max && (c & 0xC0) != 0x80) {  // not a UTF-8 continuation byte
      out += "...";
      break;
    }
    if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (c == '\r') out += "\\r";
    else if (c < 0x20 || c == 0x7f) out += std::string("\\x") + hex[c >> 4] + hex[c & 15];
    else out += static_cast<char>(c);
  }
  return out;
}

struct InputError : std::runtime_error {
  // Both parts are kept on one line whatever they contain (long parts are cut).
  InputError(const std::string& field, const std::string& problem)
      : std::runtime_error(echo_input(field, 200) + ": " + echo_input(problem, 1000)), field_(field) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

}  // namespace pbound
