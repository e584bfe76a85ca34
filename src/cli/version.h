#pragma once
// `pbound --version`: pbound's version and the versions of the libraries it was built with,
// read from each library's own run-time function where it has one (GMP, MPFR, NLopt), else
// from its version macros (CGAL, Ipopt, Boost, Eigen, nlohmann/json, CLI11, fmt).
#include <string>

namespace pbound {

// First line "pbound VERSION" (the form help2man reads), then one line per library.
std::string version_text();

}  // namespace pbound
