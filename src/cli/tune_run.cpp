#include "cli/tune_run.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "certify/skew_certificate.h"
#include "cli/tight_report.h"
#include "json/exact_field.h"
#include "optimize/decay_rate.h"
#include "optimize/lti_tight.h"
#include "input/spec.h"
#include "exact/rational_convert.h"

namespace pbound {

void Tuned::take(const TightTuneResult& r) {
  certified = r.status == TightStatus::Certified;
  gain = r.gain;
  refuted = r.refuted;
  refuting = r.refuting;
}

void check_tune_settings(const TuneSettings& s) {
  if (!(s.bracket > 0 && s.bracket < 1)) throw InputError("--bracket", fmt::format("must be in (0, 1), got {}", s.bracket));
  if (s.candidates < 1 || s.candidates > 1000) throw InputError("--candidates", "must be in [1, 1000]");
}

namespace {
nlohmann::json refuted_json(const TightTuneResult& r, const std::string& gain) {
  if (!r.refuted) return nullptr;
  nlohmann::json j = tight_order_json(*r.refuting);
  put_exact(j, gain, *r.refuted);
  return j;
}

// The side on which a gain's float stays certified: lambda above lambda_min, beta below beta_max.
Rounding safe_side(const std::string& gain) { return gain == "lambda" ? Rounding::Up : Rounding::Down; }

nlohmann::json tight_tuned_json(const TuneOutcome& t, double bracket) {
  const TightTuneResult& r = *t.tight;
  const std::string& gain = t.tuned.gain_name;
  nlohmann::json j = {{"status", status_name(r.status)},
                      {"method", "tight"},
                      {"at_floor", r.at_floor},
                      {"bracket", bracket},
                      {"bracket_reached", r.bracket_reached},
                      {"stopped_by_budget", r.stopped_by_budget},
                      {"refuted", refuted_json(r, gain)},
                      {"steps", r.steps},
                      {"seconds", r.seconds},
                      {"decay_rate", t.decay_rate},
                      {t.certificate_name + "_decay_rate", t.other_decay_rate}};
  put_exact(j, gain, r.gain, safe_side(gain));
  put_exact(j, t.certificate_name, t.certificate_gain, safe_side(gain));
  j["orders"] = nlohmann::json::array();
  for (const auto& o : r.orders) j["orders"].push_back(tight_order_json(o));
  return j;
}

nlohmann::json mu_tuned_json(const TuneOutcome& t) {
  const MuTuneResult& r = *t.mu;
  // A lambda is shown only where it is certified (null otherwise, as its float).
  auto put_lambda = [](nlohmann::json& j, const std::string& key, const TightTuneResult& x) {
    if (x.status == TightStatus::Certified) {
      put_exact(j, key, x.gain, Rounding::Up);
    } else {
      j[key] = nullptr;
      j[key + kFloatSuffix] = nullptr;
    }
  };
  nlohmann::json j = {{"status", status_name(r.best.status)},
                      {"candidates", r.candidates},
                      {"refuted", refuted_json(r.best, "lambda")},
                      {"decay_rate", t.decay_rate},
                      {"spec_decay_rate", t.other_decay_rate}};
  put_lambda(j, "lambda", r.best);
  put_lambda(j, "spec_lambda", r.at_spec);
  put_exact(j, "mu_max", r.mu);
  put_exact(j, "spec_mu_max", r.spec_mu);
  j["orders"] = nlohmann::json::array();
  for (const auto& o : r.best.orders) j["orders"].push_back(tight_order_json(o));
  return j;
}

// The exact certificate's result (what tune reports without tight settings): its gain,
// certified, found by `method`. Tight tuning then replaces the tuned gain.
TuneOutcome exact_outcome(const std::string& gain_name, const std::string& method, const Rational& gain) {
  TuneOutcome out;
  out.tuned.gain_name = gain_name;
  out.tuned.certified = true;
  out.tuned.gain = gain;
  out.certificate_name = method + "_" + gain_name;
  out.certificate_gain = gain;
  out.report = {{"status", "CERTIFIED"}, {"method", method}};
  put_exact(out.report, gain_name, gain, safe_side(gain_name));
  return out;
}

// An LTI spec's reduction (docs/lti.md), when the problem came from one: tuned witnesses are
// mapped to original states, and the decay rate is capped by the stable factor's (a cascade).
struct Reduced {
  const LtiReduction* reduction = nullptr;
  double cap(double rate) const { return reduction ? std::min(rate, polynomial_decay_rate(reduction->stable)) : rate; }
  TightTuneResult lift(TightTuneResult r) const {
    if (reduction) lift_witnesses(*reduction, r);
    return r;
  }
  MuTuneResult lift(MuTuneResult r) const {
    if (reduction) {
      lift_witnesses(*reduction, r.best);
      lift_witnesses(*reduction, r.at_spec);
    }
    return r;
  }
};

TuneOutcome tune_chain(ChainProblem pr, const TuneSettings& s, const Reduced& red) {
  pr.lambda.reset();  // tuning chooses lambda
  ChainCertificate cert = chain_certificate(pr);
  TuneOutcome out = exact_outcome("lambda", "recursion", cert.lambda_min.upper);
  auto decay_mu = [&](const std::vector<Rational>& mu, const Rational& lambda) {
    return red.cap(chain_decay_rate(chain_feedback(pr.sigma, cert.constants.sigma, mu, pr.R[0], lambda)));
  };
  if (s.free_mu_max) {
    // Each design's lambda: tight tuning, or the recursion's lambda_min (Assertion 2).
    const MuJudge judge = [&](const ChainProblem& p) {
      if (s.tight) return tune_chain_tight(chain_certificate(p), *s.tight, s.bracket);
      TightTuneResult r;
      r.status = TightStatus::Certified;
      r.gain = chain_certificate(p).lambda_min.upper;
      r.steps = 1;
      return r;
    };
    const MuScore score = [&](const ChainProblem& p, const TightTuneResult& r) {
      return s.objective == TuneObjective::DecayRate ? decay_mu(p.mu_max, r.gain) : -r.gain.get_d();
    };
    out.mu = red.lift(tune_mu(pr, judge, score, s.candidates));
    out.tuned.take(out.mu->best);
    out.tuned.mu_max = out.mu->mu;
    out.decay_rate = decay_mu(out.mu->mu, out.mu->best.gain);
    out.other_decay_rate = decay_mu(out.mu->spec_mu, out.mu->at_spec.gain);
    out.report = mu_tuned_json(out);
    out.report["method"] = s.tight ? "tight" : "recursion";
    out.report["objective"] = s.objective == TuneObjective::DecayRate ? "decay_rate" : "gain";
    return out;
  }
  if (!s.tight) return out;
  out.tight = red.lift(tune_chain_tight(cert, *s.tight, s.bracket));
  out.tuned.take(*out.tight);
  out.decay_rate = decay_mu(pr.mu_max, out.tight->gain);
  out.other_decay_rate = decay_mu(pr.mu_max, cert.lambda_min.upper);
  out.report = tight_tuned_json(out, s.bracket);
  return out;
}

// The decay objective on a fixed form: past critical damping a larger beta makes the loop
// slower, so the best beta in (0, gain] (a scan in log beta, then golden section) when it is
// below gain, rounded down. The caller decides whether a certificate holds there.
std::optional<Rational> decay_optimal_below(const SkewProblem& pr, const Rational& gain) {
  const double g = gain.get_d();
  auto rate = [&](double lb) { return skew_decay_rate(pr, round_dyadic(Rational(g * std::exp2(lb)), 40, Rounding::Down)); };
  double best_lb = 0, best = rate(0);
  for (double lb = -30; lb < 0; lb += 0.25)
    if (double r = rate(lb); r > best * (1 + 1e-12)) best = r, best_lb = lb;
  if (best_lb == 0) return std::nullopt;
  double a = best_lb - 0.25, b = std::min(0.0, best_lb + 0.25);
  const double phi = (std::sqrt(5.0) - 1) / 2;
  for (int k = 0; k < 60; ++k) {
    double c = b - phi * (b - a), d = a + phi * (b - a);
    (rate(c) > rate(d) ? b : a) = rate(c) > rate(d) ? d : c;
  }
  const double lb = (a + b) / 2;
  if (lb >= -1e-9) return std::nullopt;
  return round_dyadic(Rational(g * std::exp2(lb)), 40, Rounding::Down);
}

TuneOutcome tune_skew(SkewProblem pr, const TuneSettings& s, const Reduced& red) {
  if (s.free_mu_max) throw InputError("--free", "mu_max applies to integrator_chain systems");
  pr.beta.reset();
  SkewCertificate cert = skew_certificate(pr);
  const bool by_decay = s.objective == TuneObjective::DecayRate;
  TuneOutcome out = exact_outcome("beta", "hemisphere", cert.beta_max.lower);
  if (!s.tight) {
    // Every beta <= beta_max is certified: M_j has nonnegative coefficients, c0 beta grows.
    if (auto b = by_decay ? decay_optimal_below(pr, cert.beta_max.lower) : std::nullopt) {
      out.tuned.gain = *b;
      put_exact(out.report, "beta", *b, Rounding::Down);
      out.report["decay_optimal"] = true;
    }
    return out;
  }
  out.tight = red.lift(tune_skew_tight(cert, *s.tight, s.bracket));
  if (auto b = by_decay && out.tight->status == TightStatus::Certified ? decay_optimal_below(pr, out.tight->gain) : std::nullopt) {
    // The certified set need not be an interval: the decay-optimal beta is judged on its own.
    std::vector<TightOrder> orders = tight_skew_orders(cert, *b, decision_request(*s.tight));
    if (overall(orders) == TightStatus::Certified) {
      if (red.reduction) lift_witnesses(*red.reduction, orders);
      out.tight->gain = *b;
      out.tight->orders = std::move(orders);
    }
  }
  out.tuned.take(*out.tight);
  out.decay_rate = red.cap(skew_decay_rate(pr, out.tight->gain));
  out.other_decay_rate = red.cap(skew_decay_rate(pr, cert.beta_max.lower));
  out.report = tight_tuned_json(out, s.bracket);
  return out;
}

// A Case 2 plant by decay rate: the invariant form and beta (optimize/form_tune.h).
nlohmann::json decay_json(const DecayEnclosure& d) {
  nlohmann::json j;
  put_exact(j, "lower", d.lower, Rounding::Down);
  put_exact(j, "upper", d.upper, Rounding::Up);
  return j;
}

TuneOutcome tune_form(const LtiProblem& pr, const TuneSettings& s) {
  if (s.free_mu_max) throw InputError("--free", "mu_max applies to integrator chains");
  TuneOutcome out;
  out.form = tune_invariant_form(pr, s.tight, s.bracket);
  const FormTuneResult& f = *out.form;
  out.tuned.gain_name = "beta";
  out.tuned.certified = f.status == TightStatus::Certified;
  out.tuned.gain = f.beta;
  out.tuned.invariant_form = f.theta;
  out.tuned.refuted = f.refuted;
  out.tuned.refuting = f.refuting;
  out.certificate_name = s.tight ? "tight" : "hemisphere";
  out.decay_rate = f.decay.lower.get_d();
  nlohmann::json j = {{"status", status_name(f.status)},
                      {"objective", "decay_rate"},
                      {"method", out.certificate_name},
                      {"family_decay_rate", f.family_optimum},
                      {"capped_by_stable_part", f.capped},
                      {"designs", f.designs},
                      {"stopped_by_budget", f.stopped_by_budget},
                      {"seconds", f.seconds}};
  put_exact(j, "gamma", f.gamma);
  if (f.status == TightStatus::Certified) {
    put_exact(j, "beta", f.beta, Rounding::Down);
    put_exact(j, "invariant_form", f.theta);
    j["decay_rate"] = decay_json(f.decay);
  }
  nlohmann::json refuted = nullptr;
  if (f.refuted) {
    refuted = f.refuting ? tight_order_json(*f.refuting) : nlohmann::json::object();
    put_exact(refuted, "beta", *f.refuted, Rounding::Down);
    refuted["violated"] = f.refuting.has_value();
  }
  j["not_certified"] = refuted;
  j["orders"] = nlohmann::json::array();
  for (const auto& o : f.orders) j["orders"].push_back(tight_order_json(o));
  for (const auto& v : f.verdicts) {
    nlohmann::json o = {{"order", v.order}, {"holds", v.holds}};
    put_exact(o, "bound", v.value, Rounding::Up);
    put_exact(o, "R", v.R);
    j["orders"].push_back(o);
  }
  out.report = j;
  return out;
}
}  // namespace

TuneOutcome tune_spec(const nlohmann::json& spec, const TuneSettings& s) {
  std::string type = system_type(spec);
  if (type == "integrator_chain") return tune_chain(parse_chain_problem(spec), s, {});
  if (type == "skew_symmetric") return tune_skew(parse_skew_problem(spec), s, {});
  if (type == "lti") {
    // An lti spec tunes its reduced system: the gain and the bounds are the original system's
    // (docs/lti.md), the witnesses are mapped back to original states.
    LtiProblem pr = parse_lti_problem(spec);
    if (pr.skew && s.objective == TuneObjective::DecayRate) return tune_form(pr, s);
    const Reduced red{&pr.reduction};
    return pr.chain ? tune_chain(*pr.chain, s, red) : tune_skew(*pr.skew, s, red);
  }
  throw InputError("system.type", "'" + type + "' has no certificate to tune (integrator_chain, skew_symmetric, lti)");
}

}  // namespace pbound
