#pragma once
// `tune` as a computation, shared by the CLI and the Python module: the most aggressive
// certified gain of a spec (chains: the smallest lambda; skew systems: the largest beta), from
// the exact certificate or, with tight settings, bracketed by tight certificates; and the
// object `tune --json` prints.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "optimize/form_tune.h"
#include "optimize/tight_mu_tune.h"
#include "optimize/tight_tune.h"

namespace pbound {

// What tune maximizes: the closed loop's local decay rate (Case 2 lti plants: over beta and the
// whole invariant-form family), or the gain itself (the paper's: smallest lambda, largest beta).
enum class TuneObjective { DecayRate, Gain };

struct TuneSettings {
  TuneObjective objective = TuneObjective::DecayRate;
  std::optional<TightRequest> tight;  // bracket the gain by tight certificates
  double bracket = 0.01;              // with tight: the relative width of [refuted, certified]
  bool free_mu_max = false;           // chains: also choose mu_1^max..mu_{n-1}^max (by the objective)
  int candidates = 12;                // with free_mu_max: the designs judged at most
};

// Throws InputError (naming the CLI's options) on a bracket outside (0, 1), candidates outside [1, 1000].
void check_tune_settings(const TuneSettings& s);

// What was tuned, for a design file.
struct Tuned {
  bool certified = false;
  std::string gain_name;  // "lambda" (chains) or "beta" (skew systems)
  Rational gain;
  std::vector<Rational> mu_max;  // free_mu_max
  std::vector<Rational> invariant_form;  // Case 2 by decay rate: the design's theta
  std::optional<Rational> refuted;
  std::optional<TightOrder> refuting;
  void take(const TightTuneResult& r);
};

struct TuneOutcome {
  Tuned tuned;
  std::string certificate_name;  // tight: "recursion_lambda" or "hemisphere_beta"
  Rational certificate_gain;     // the exact certificate's gain (lambda_min, beta_max)
  std::optional<TightTuneResult> tight;
  std::optional<MuTuneResult> mu;  // free_mu_max
  std::optional<FormTuneResult> form;  // Case 2 lti plants by decay rate
  // Local decay rates (optimize/decay_rate.h): tight, at the tuned gain and at the exact
  // certificate's; free_mu_max, at the best design and at the spec's mu^max.
  double decay_rate = 0, other_decay_rate = 0;
  nlohmann::json report;  // what `tune --json` prints
};

// Throws InputError on bad input and for specs without a certificate to tune.
TuneOutcome tune_spec(const nlohmann::json& spec, const TuneSettings& s);

}  // namespace pbound
