#include "optimize/form_tune.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <nlopt.hpp>

#include "exact/input_error.h"
#include "optimize/lti_tight.h"
#include "optimize/tight_tune.h"
#include "exact/matrix_algebra.h"
#include "exact/rational_convert.h"

namespace pbound {

SkewProblem framed_skew_problem(const LtiProblem& problem, const std::vector<Rational>& theta, const Rational& beta,
                                LtiReduction* framed) {
  LtiReduction R = problem.reduction;
  use_invariant_form(R, theta);
  SkewProblem s = *problem.skew;
  s.n = R.r;
  s.A = R.F;
  s.b = R.g;
  s.metric.clear();
  for (const auto& d : R.D)
    if (d != 1) s.metric = R.D;  // D = I is the Euclidean problem itself
  s.beta = beta;
  if (framed) *framed = std::move(R);
  return s;
}

namespace {
// The linear stage, in double on the Krylov frame: the loop w' = (A_w - e1 e1'Q_w(gamma)) w,
// gamma from one log-scale per frequency: f(-omega_k^2) = e^(u_k), f(s) = sum_i gamma_i s^i.
struct LinearStage {
  int r = 0, m = 0;
  Eigen::MatrixXd Aw;
  std::vector<Eigen::MatrixXd> basis;  // Q_w(e_i)
  Eigen::MatrixXd vandermonde_inv;     // gamma = V^-1 e^u (empty: u is gamma itself)
  double cap = std::numeric_limits<double>::infinity();

  LinearStage(const LtiReduction& R, double stable_cap) : r(R.r), m(R.frequencies), cap(stable_cap) {
    const RationalMatrix K = kalman_matrix(R.A2, R.B2);
    Aw = to_eigen(multiply(multiply(inverse(K), R.A2), K));
    for (int i = 0; i < m; ++i) {
      std::vector<Rational> e(static_cast<std::size_t>(m));
      e[static_cast<std::size_t>(i)] = 1;
      basis.push_back(to_eigen(krylov_invariant_form(R, e)));
    }
    // The frequencies: |Im| of A_w's eigenvalues, one per conjugate pair (0 for the zero mode).
    Eigen::EigenSolver<Eigen::MatrixXd> es(Aw, false);
    std::vector<double> omega;
    for (int i = 0; i < r; ++i) {
      double w = std::fabs(es.eigenvalues()[i].imag());
      bool seen = false;
      for (double o : omega) seen = seen || std::fabs(o - w) <= 1e-9 * std::max(1.0, w);
      if (!seen) omega.push_back(w);
    }
    if (static_cast<int>(omega.size()) == m) {
      Eigen::MatrixXd V(m, m);
      for (int k = 0; k < m; ++k)
        for (int i = 0; i < m; ++i) V(k, i) = std::pow(-omega[k] * omega[k], i);
      vandermonde_inv = V.inverse();
      if (!vandermonde_inv.allFinite()) vandermonde_inv.resize(0, 0);
    }
  }

  std::vector<double> gamma_of(const std::vector<double>& u) const {
    if (vandermonde_inv.size() == 0) return u;
    Eigen::VectorXd e(m);
    for (int k = 0; k < m; ++k) e(k) = std::exp(u[k]);
    Eigen::VectorXd g = vandermonde_inv * e;
    return std::vector<double>(g.data(), g.data() + m);
  }

  // The capped decay rate at gamma; -inf where Q_w(gamma) is not positive definite.
  double rate(const std::vector<double>& gamma) const {
    Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(r, r);
    for (int i = 0; i < m; ++i) Q += gamma[i] * basis[i];
    Eigen::LLT<Eigen::MatrixXd> llt(Q);
    if (llt.info() != Eigen::Success) return -std::numeric_limits<double>::infinity();
    Eigen::MatrixXd M = Aw;
    M.row(0) -= Q.row(0);  // e1 e1'Q
    return std::min(spectral_decay(M), cap);
  }
  double rate_u(const std::vector<double>& u) const { return rate(gamma_of(u)); }
};

double nlopt_rate(unsigned n, const double* u, double*, void* data) {
  const auto* s = static_cast<const LinearStage*>(data);
  double v = s->rate_u(std::vector<double>(u, u + n));
  return std::isfinite(v) ? v : -1e300;
}

// The best gamma of the family (double): a scan of the common scale, then a local search from
// each of the three best scan points (the rate is not concave in the scales).
std::vector<double> best_gamma(const LinearStage& L, double& best) {
  const int m = L.m;
  std::vector<std::pair<double, double>> scan;  // (rate, common scale)
  for (double s = -60; s <= 60; s += 0.25) scan.emplace_back(L.rate_u(std::vector<double>(static_cast<std::size_t>(m), s)), s);
  std::sort(scan.begin(), scan.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<double> starts;
  for (const auto& [r, s] : scan) {
    bool near = false;
    for (double t : starts) near = near || std::fabs(t - s) < 1;
    if (!near && std::isfinite(r)) starts.push_back(s);
    if (starts.size() == 3) break;
  }
  if (starts.empty()) starts.push_back(0);
  best = -std::numeric_limits<double>::infinity();
  std::vector<double> u(static_cast<std::size_t>(m), starts[0]);
  for (double s0 : starts) {
    const std::vector<double> start(static_cast<std::size_t>(m), s0);
    std::vector<double> x = start;
    nlopt::opt opt(nlopt::LN_NELDERMEAD, static_cast<unsigned>(m));
    opt.set_max_objective(nlopt_rate, const_cast<LinearStage*>(&L));
    opt.set_maxeval(400 * m);
    opt.set_xtol_abs(1e-9);
    opt.set_initial_step(0.2);
    double f = 0;
    try {
      opt.optimize(x, f);
    } catch (const std::exception&) {
      // roundoff or a flat objective: the point reached stands if it is better
    }
    if (L.rate_u(x) < L.rate_u(start)) x = start;
    if (double r = L.rate_u(x); r > best) best = r, u = x;
  }
  std::vector<double> gamma = L.gamma_of(u);
  // When the stable factor's rate binds, many gains reach it: take the smallest along the ray.
  if (std::isfinite(L.cap) && best >= L.cap * (1 - 1e-9)) {
    auto reaches = [&](double t) {
      std::vector<double> g = gamma;
      for (double& x : g) x *= t;
      return L.rate(g) >= L.cap * (1 - 1e-10);
    };
    double lo = 0, hi = 1;
    for (int k = 0; k < 60; ++k) {
      double mid = (lo + hi) / 2;
      (reaches(mid) ? hi : lo) = mid;
    }
    for (double& x : gamma) x *= hi;
  }
  return gamma;
}

struct Judged {
  TightStatus status = TightStatus::Undecided;
  std::vector<Rational> uppers, R;  // per order: a proven upper bound and R_j
  std::vector<TightOrder> orders;
  std::vector<SkewVerdict> verdicts;
  LtiReduction framed;
  SkewProblem skew;
};
}  // namespace

FormTuneResult tune_invariant_form(const LtiProblem& problem, const std::optional<TightRequest>& tight, double bracket) {
  const auto start = std::chrono::steady_clock::now();
  if (!problem.skew || problem.reduction.kind != LtiCase::SkewSymmetric)
    throw InputError("objective", "the invariant-form family is Case 2's (simple imaginary critical eigenvalues)");
  const LtiReduction& R = problem.reduction;
  FormTuneResult out;
  const double stable_cap = R.stable.degree() >= 1 ? polynomial_decay_rate(R.stable) : std::numeric_limits<double>::infinity();

  // 1. The linear stage.
  LinearStage L(R, stable_cap);
  double best = 0;
  std::vector<double> gd = best_gamma(L, best);
  out.family_optimum = best;
  out.capped = std::isfinite(stable_cap) && best >= stable_cap * (1 - 1e-9);
  std::vector<Rational> gamma;
  for (double g : gd) gamma.push_back(round_dyadic(Rational(g), 52, Rounding::Nearest));
  try {
    LtiReduction probe = R;
    use_invariant_form(probe, gamma);
  } catch (const InputError&) {  // rounded across the positive cone's boundary: the canonical form
    gamma.assign(gamma.size(), Rational(0));
    gamma[0] = 1;
  }
  out.gamma = gamma;

  // 2. The scale stage: theta = gamma / beta, the largest certified beta.
  std::optional<TightRequest> req;
  if (tight) req = decision_request(*tight);
  auto out_of_time = [&] { return req && req->bnb.deadline && std::chrono::steady_clock::now() >= *req->bnb.deadline; };
  auto theta_at = [&](const Rational& beta) {
    std::vector<Rational> t;
    for (const auto& g : gamma) t.push_back(g / beta);
    return t;
  };
  auto judge = [&](const Rational& beta) {
    Judged j;
    j.skew = framed_skew_problem(problem, theta_at(beta), beta, &j.framed);
    SkewCertificate cert = skew_certificate(j.skew);
    ++out.designs;
    if (req) {
      j.orders = tight_skew_orders(cert, beta, *req);
      lift_witnesses(j.framed, j.orders);
      j.status = overall(j.orders);
      for (const auto& o : j.orders) j.uppers.push_back(combined_upper(o)), j.R.push_back(o.R);
    } else {
      j.verdicts = cert.verdicts;
      bool all = true;
      for (const auto& v : cert.verdicts) all = all && v.holds, j.uppers.push_back(v.value), j.R.push_back(v.R);
      j.status = all ? TightStatus::Certified : TightStatus::Undecided;
    }
    return j;
  };
  // Where the bounds would meet R_j if they scale like sqrt(beta) (a guess; verdicts decide).
  auto predicted = [&](const Judged& j, const Rational& beta) {
    double f = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < j.uppers.size(); ++i)
      if (j.uppers[i] > 0) f = std::min(f, std::pow(Rational(j.R[i] / j.uppers[i]).get_d(), 2));
    if (!std::isfinite(f) || f <= 0) f = 2;
    return round_dyadic(Rational(beta * Rational(std::clamp(f, 1e-12, 1e12))), 30, Rounding::Nearest);
  };
  std::optional<Judged> lo_j;
  std::optional<Rational> lo, hi;
  std::optional<Judged> hi_j;
  auto take = [&](const Rational& beta, Judged&& j) {
    if (j.status == TightStatus::Certified) {
      if (!lo || beta > *lo) lo = beta, lo_j = std::move(j);
    } else if (!hi || beta < *hi) {
      hi = beta, hi_j = std::move(j);
    }
  };
  const Rational step(1 + bracket / 2);
  Judged first = judge(Rational(1));
  Rational guess = predicted(first, Rational(1));
  take(Rational(1), std::move(first));
  const int kMaxDesigns = 80;
  // Just below the guess, then down until one is certified; above it until one is not. Each
  // step is a factor 4, or where the last design's bounds predict when that is 64 times further
  // (one guess moves by 10^12 at most; an oscillator of frequency 10^12 needs beta near 10^-61).
  const Rational below = round_dyadic(Rational(guess / step), 30, Rounding::Down);
  std::optional<Rational> next;
  auto judge_and_predict = [&](const Rational b, bool down) {  // b by value: it may be *next
    Judged j = judge(b);
    const Rational p = down ? Rational(predicted(j, b) / step) : Rational(predicted(j, b) * step);
    const Rational far = down ? Rational(b / 64) : Rational(b * 64);
    const Rational quarter = down ? Rational(b / 4) : Rational(b * 4);
    next = round_dyadic((down ? p < far : p > far) ? p : quarter, 30, down ? Rounding::Down : Rounding::Up);
    take(b, std::move(j));
  };
  if (!lo || below > *lo) judge_and_predict(below, true);
  while (!lo && out.designs < kMaxDesigns && !out_of_time()) judge_and_predict(*next, true);
  if (lo) next = round_dyadic(Rational(std::max(guess, *lo) * step), 30, Rounding::Up);
  while (lo && !hi && out.designs < kMaxDesigns && !out_of_time()) judge_and_predict(*next, false);
  while (lo && hi && Rational((*hi - *lo) / *lo) > Rational(bracket) && out.designs < kMaxDesigns && !out_of_time()) {
    Rational mid = round_dyadic(Rational((*lo + *hi) / 2), 40, Rounding::Nearest);
    if (!(*lo < mid && mid < *hi)) break;
    take(mid, judge(mid));
  }
  out.stopped_by_budget = out_of_time();
  if (hi) {
    out.refuted = *hi;
    for (const auto& o : hi_j->orders)
      if (o.status == TightStatus::Violated) out.refuting = o;
  }
  if (lo) {
    out.status = TightStatus::Certified;
    out.beta = *lo;
    out.theta = theta_at(*lo);
    out.orders = std::move(lo_j->orders);
    out.verdicts = std::move(lo_j->verdicts);
    DecayEnclosure reduced = decay_rate_enclosure(skew_linearization(lo_j->skew, *lo));
    if (R.stable.degree() >= 1) {
      DecayEnclosure s = polynomial_decay_enclosure(R.stable);
      reduced = {std::min(reduced.lower, s.lower), std::min(reduced.upper, s.upper)};
    }
    out.decay = reduced;
  } else if (hi_j) {
    out.status = hi_j->status == TightStatus::Violated ? TightStatus::Violated : TightStatus::Undecided;
    out.orders = std::move(hi_j->orders);
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace pbound
