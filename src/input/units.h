#pragma once
// Physical units a spec may name, for figures, tables and exported headers (they change nothing
// in a certificate):
//   "units": {"x": ["m", "m/s", "m/s^2"], "u": "N", "t": "s"}
// every field optional; "x" has one entry per state of the spec's system (the plant's states
// for lti specs). A unit is 1 to 24 characters among letters, digits, space and . / * ^ ( ) % _ -
// (no quote or backslash: units go into gnuplot strings, HTML and C comments verbatim).
#include <string>
#include <vector>

#include "input/spec.h"

namespace pbound {

struct Units {
  std::vector<std::string> x;  // per state; empty: none given
  std::string u, t;            // the input's and time's; empty: none given

  // "[m/s]" for state i (0-based), or "" without a unit.
  std::string state(int i) const;
  // The unit of U^(j): u for j = 0, u/t^j with both given ("N/s", "N/s^2"), else "".
  std::string signal(int j) const;
};

// Reads spec["units"] for a system of n states. Throws InputError naming the field.
Units parse_units(const json& spec, int n);

}  // namespace pbound
