#pragma once
// The proof format's one grammar for exact numbers (docs/proof-format.md): an integer "0", "7",
// "-12", or a fraction "p/q" in lowest terms with q >= 2 and the sign on p; no decimals, no
// exponents, no "+", no leading zeros, no "-0". A value written another way is not read as the
// number it might mean. The checker and the statement renderer both read numbers with it.
#include <string>

#include "exact/rational.h"

namespace pbound {

constexpr std::size_t kMaxExactNumberChars = 1 << 20;

// The rational `text` denotes. Throws std::invalid_argument saying why `text` is not in the
// form (quoting at most its first 40 characters).
Rational read_exact_number(const std::string& text);

}  // namespace pbound
