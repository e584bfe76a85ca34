#include "cli/version.h"

#include <CGAL/version.h>
#include <CLI/Version.hpp>
#include <IpoptConfig.h>
#include <fmt/format.h>
#include <gmp.h>
#include <mpfr.h>
#include <nlopt.h>

#include <Eigen/src/Core/util/Macros.h>
#include <boost/version.hpp>
#include <nlohmann/json.hpp>

#ifndef PBOUND_VERSION
#error "PBOUND_VERSION must be defined (CMakeLists.txt sets it from the project's version)"
#endif

namespace pbound {

namespace {
// The run-time version, with the compile-time one when they differ (a library updated since).
std::string linked(const std::string& runtime, const std::string& compiled) {
  return runtime == compiled ? runtime : runtime + " (built against " + compiled + ")";
}
}  // namespace

std::string version_text() {
  int nlopt_major = 0, nlopt_minor = 0, nlopt_bugfix = 0;
  nlopt_version(&nlopt_major, &nlopt_minor, &nlopt_bugfix);
  const std::string gmp_compiled = fmt::format("{}.{}.{}", __GNU_MP_VERSION, __GNU_MP_VERSION_MINOR, __GNU_MP_VERSION_PATCHLEVEL);
  std::string s = std::string("pbound ") + PBOUND_VERSION + "\n";
  s += "certified bounds on a feedback and its time derivatives (Laporte, Chaillet, Chitour)\n\n";
  s += "libraries:\n";
  s += "  CGAL           " + std::string(CGAL_VERSION_STR) + "\n";
  s += "  GMP            " + linked(gmp_version, gmp_compiled) + "\n";
  s += "  MPFR           " + linked(mpfr_get_version(), MPFR_VERSION_STRING) + "\n";
  s += "  Ipopt          " + std::string(IPOPT_VERSION) + "\n";
  s += "  NLopt          " + fmt::format("{}.{}.{}", nlopt_major, nlopt_minor, nlopt_bugfix) + "\n";
  s += "  Boost          " + fmt::format("{}.{}.{}", BOOST_VERSION / 100000, BOOST_VERSION / 100 % 1000, BOOST_VERSION % 100) + "\n";
  s += "  Eigen          " + fmt::format("{}.{}.{}", EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION) + "\n";
  s += "  nlohmann/json  " +
       fmt::format("{}.{}.{}", NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR, NLOHMANN_JSON_VERSION_PATCH) + "\n";
  s += "  CLI11          " + std::string(CLI11_VERSION) + "\n";
  s += "  fmt            " + fmt::format("{}.{}.{}", FMT_VERSION / 10000, FMT_VERSION / 100 % 100, FMT_VERSION % 100);
  return s;
}

}  // namespace pbound
