#pragma once
// What `pbound measure` computes for a spec, shared by cmd_measure.cpp and reproduce_measure.cpp:
// the closed loop, where its sup lives, the search result per order, and the certified bound
// when a certificate exists.
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "exact/rational.h"
#include "optimize/certified_loop.h"
#include "optimize/sup_search.h"

namespace pbound {

struct MeasureRequest {
  std::string lambda, beta;     // exact text, empty: the spec's (or the certificate's) value
  std::optional<double> radius; // search the ball |x| <= radius instead of the compact domain
  SearchOptions search;
};

struct MeasuredOrder {
  OrderResult found;
  std::optional<double> radius;
  double verified_lower = 0;        // |U^(j)| at the witness, lower end of an interval jet
  std::optional<Rational> certified;  // an upper bound from a certificate (never from measuring), exact
};

struct Measurement {
  std::string system_type, feedback, gain_name, gain_value, domain;
  std::vector<MeasuredOrder> orders;
};

// Runs the whole measurement. Throws InputError on bad specs or options.
Measurement measure_spec(const nlohmann::json& spec, const MeasureRequest& req);
// The search part alone, for a loop already certified (req.lambda / req.beta are not used).
Measurement measure_certified(const CertifiedLoop& c, const MeasureRequest& req);

nlohmann::json measurement_json(const Measurement& m);
void print_measurement(std::ostream& out, const Measurement& m);
std::string decimal(double v, int digits = 10);
// Directed decimal text for bounds: a proven lower bound is printed rounded down, a certified
// upper bound rounded up, so that the text itself is still a bound.
std::string decimal_down(double v, int digits = 10);
std::string decimal_up(const Rational& v, int digits = 10);
// certified / found, for display.
std::string ratio_text(const Rational& certified, double found, int digits);

}  // namespace pbound
