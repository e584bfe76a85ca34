#include "optimize/tight_mu_tune.h"
#include "exact/rational_convert.h"

#include <algorithm>
#include <nlopt.hpp>

namespace pbound {

namespace {
std::vector<Rational> mu_of(const std::vector<double>& t, const std::vector<SaturationParams>& sp) {
  const int n = static_cast<int>(sp.size());
  std::vector<Rational> mu(n - 1);
  for (int i = n - 2; i >= 0; --i) {
    Rational ti = round_dyadic(Rational(std::min(std::max(t[i], 0.02), 0.98)), 16, Rounding::Nearest);
    Rational limit = i == n - 2 ? Rational(1, 2) : scaled_linear_zone(mu[i + 1], sp[i + 1]) / 2;
    mu[i] = ti * limit;
  }
  return mu;
}

std::vector<double> t_of(const std::vector<Rational>& mu, const std::vector<SaturationParams>& sp) {
  const int n = static_cast<int>(sp.size());
  std::vector<double> t(n - 1);
  for (int i = n - 2; i >= 0; --i) {
    Rational limit = i == n - 2 ? Rational(1, 2) : scaled_linear_zone(mu[i + 1], sp[i + 1]) / 2;
    t[i] = Rational(mu[i] / limit).get_d();
  }
  return t;
}

struct Search {
  const ChainProblem& problem;
  const std::vector<SaturationParams>& sp;
  const MuJudge& tune;
  const MuScore& score;
  MuTuneResult& out;
  bool have_best = false;
  double best_score = 0;

  // Minus the score of the design t (a large value when nothing was certified).
  double judge(const std::vector<double>& t) {
    ++out.candidates;
    ChainProblem pr = problem;
    pr.mu_max = mu_of(t, sp);
    pr.mu_max_defaulted = false;
    pr.lambda.reset();
    TightTuneResult r = tune(pr);
    if (r.status != TightStatus::Certified) return 1e30;
    const double v = score(pr, r);
    if (!have_best || v > best_score) {
      out.best = r;
      out.mu = pr.mu_max;
      best_score = v;
      have_best = true;
    }
    return -v;
  }
};

double objective(unsigned n, const double* t, double*, void* data) {
  auto* s = static_cast<Search*>(data);
  return s->judge(std::vector<double>(t, t + n));
}
}  // namespace

MuTuneResult tune_mu(const ChainProblem& problem, const MuJudge& judge, const MuScore& score, int max_candidates) {
  MuTuneResult out;
  ChainCertificate base = chain_certificate(problem);
  const std::vector<SaturationParams>& sp = base.constants.sigma;
  out.spec_mu = problem.mu_max;
  ChainProblem at_spec = problem;
  at_spec.lambda.reset();
  out.at_spec = judge(at_spec);
  out.candidates = 1;
  out.best = out.at_spec;
  out.mu = out.spec_mu;
  const int dim = static_cast<int>(sp.size()) - 1;
  if (dim < 1) return out;
  const bool certified = out.at_spec.status == TightStatus::Certified;
  Search s{problem, sp, judge, score, out, certified, certified ? score(at_spec, out.at_spec) : 0.0};
  nlopt::opt opt(nlopt::LN_COBYLA, static_cast<unsigned>(dim));
  opt.set_lower_bounds(std::vector<double>(dim, 0.02));
  opt.set_upper_bounds(std::vector<double>(dim, 0.98));
  opt.set_min_objective(objective, &s);
  opt.set_maxeval(std::max(1, max_candidates - 1));
  opt.set_xtol_rel(1e-3);
  opt.set_initial_step(0.15);
  std::vector<double> t = t_of(problem.mu_max, sp);
  for (double& x : t) x = std::min(std::max(x, 0.02), 0.98);
  double best = 0;
  try {
    opt.optimize(t, best);
  } catch (const nlopt::roundoff_limited&) {
    // the search stopped on its own tolerance: what it found stands
  }
  return out;
}

MuTuneResult tune_mu_tight(const ChainProblem& problem, const TightRequest& req, double bracket, int max_candidates) {
  return tune_mu(
      problem, [&](const ChainProblem& pr) { return tune_chain_tight(chain_certificate(pr), req, bracket); },
      [](const ChainProblem&, const TightTuneResult& r) { return -r.gain.get_d(); }, max_candidates);
}

}  // namespace pbound
