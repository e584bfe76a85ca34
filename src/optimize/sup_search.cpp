#include "optimize/sup_search.h"

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpTNLP.hpp>

#include <chrono>
#include <cmath>
#include <nlopt.hpp>
#include <random>
#include <sstream>

#include "numeric/jets.h"

namespace pbound {

namespace {
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// |U^(j)(x(v))| with evaluation counting, the best point seen, and its exact gradient.
class Objective {
 public:
  Objective(const ClosedLoop& loop, const SearchDomain& dom, int j)
      : dom_(dom), j_(j), n_(loop.n), jd_(loop, j), jt_(loop, j), x_(n_), D_(j + 1), vt_(n_), xt_(n_), Dt_(j + 1) {}

  double value(const double* v) {
    std::visit([&](const auto& d) { d.to_state(v, x_.data()); }, dom_);
    jd_.derivatives(x_.data(), D_.data());
    ++evals;
    double f = std::fabs(D_[j_]);
    bool finite_state = true;
    for (double xi : x_) finite_state = finite_state && std::isfinite(xi);
    if (!std::isfinite(f) || !finite_state) {  // a state that overflowed is no witness
      ++nonfinite;
      return 0;
    }
    if (f > best) {
      best = f;
      best_signed = D_[j_];
      best_v.assign(v, v + n_);
      best_x = x_;
    }
    return f;
  }
  // Gradient of |U^(j)| in the search variables (n tangent passes); returns the value.
  double gradient(const double* v, double* g) {
    double f = value(v);
    for (int k = 0; k < n_; ++k) {
      for (int i = 0; i < n_; ++i) vt_[i] = Tangent(v[i], i == k ? 1.0 : 0.0);
      std::visit([&](const auto& d) { d.to_state(vt_.data(), xt_.data()); }, dom_);
      jt_.derivatives(xt_.data(), Dt_.data());
      double gk = (Dt_[j_].v < 0 ? -1.0 : 1.0) * Dt_[j_].d;
      g[k] = std::isfinite(gk) ? gk : 0.0;
    }
    evals += n_;
    return f;
  }

  long evals = 0, nonfinite = 0;
  double best = -1, best_signed = 0;
  std::vector<double> best_v, best_x;

 private:
  const SearchDomain& dom_;
  int j_, n_;
  JetEvaluator<double> jd_;
  JetEvaluator<Tangent> jt_;
  std::vector<double> x_, D_;
  std::vector<Tangent> vt_, xt_, Dt_;
};

// Ipopt sees: minimize -|U^(j)(x(v))| over the box. It stops itself when the budget or the
// deadline is reached (intermediate_callback).
class PolishNLP : public Ipopt::TNLP {
 public:
  PolishNLP(Objective& obj, std::vector<double> lo, std::vector<double> hi, std::vector<double> start, long eval_cap,
            Clock::time_point deadline, bool has_deadline)
      : obj_(obj), lo_(std::move(lo)), hi_(std::move(hi)), start_(std::move(start)), cap_(eval_cap),
        deadline_(deadline), has_deadline_(has_deadline) {}
  bool stopped_by_budget = false, stopped_by_time = false;

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = static_cast<Ipopt::Index>(lo_.size());
    m = 0;
    nnz_jac = 0;
    nnz_h = 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index, Ipopt::Number*,
                       Ipopt::Number*) override {
    for (Ipopt::Index i = 0; i < n; ++i) {
      xl[i] = lo_[i];
      xu[i] = hi_[i];
    }
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool, Ipopt::Number* x, bool, Ipopt::Number*, Ipopt::Number*, Ipopt::Index,
                          bool, Ipopt::Number*) override {
    for (Ipopt::Index i = 0; i < n; ++i) x[i] = start_[i];
    return true;
  }
  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    f = -obj_.value(x);
    return true;
  }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* g) override {
    obj_.gradient(x, g);
    for (Ipopt::Index i = 0; i < n; ++i) g[i] = -g[i];
    return true;
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Number*) override { return true; }
  bool eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index, Ipopt::Index*, Ipopt::Index*,
                  Ipopt::Number*) override {
    return true;
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Index,
                             const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    if (obj_.evals >= cap_) stopped_by_budget = true;
    if (has_deadline_ && Clock::now() >= deadline_) stopped_by_time = true;
    return !(stopped_by_budget || stopped_by_time);
  }
  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {}

 private:
  Objective& obj_;
  std::vector<double> lo_, hi_, start_;
  long cap_;
  Clock::time_point deadline_;
  bool has_deadline_;
};

double norm2(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v * v;
  return std::sqrt(s);
}

OrderResult search_order(const ClosedLoop& loop, const SearchDomain& dom, int j, const SearchOptions& o,
                         Clock::time_point deadline, bool has_deadline) {
  Clock::time_point t0 = Clock::now();
  Objective obj(loop, dom, j);
  std::vector<double> lo = domain_lower(dom), hi = domain_upper(dom);
  const int n = loop.n;
  OrderResult r;
  r.order = j;

  // Global phase: DIRECT-L (Gablonsky's locally biased DIRECT), deterministic.
  long global_cap = std::max<long>(1, static_cast<long>(o.max_evals * o.global_share));
  nlopt::opt direct(nlopt::GN_DIRECT_L, static_cast<unsigned>(n));
  direct.set_lower_bounds(lo);
  direct.set_upper_bounds(hi);
  direct.set_maxeval(static_cast<int>(global_cap));
  if (has_deadline) {
    double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    direct.set_maxtime(std::max(1e-3, left * o.global_share));
  }
  direct.set_max_objective(
      [](unsigned, const double* v, double*, void* data) { return static_cast<Objective*>(data)->value(v); }, &obj);
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i) v[i] = 0.5 * (lo[i] + hi[i]);
  double fv = 0;
  try {
    direct.optimize(v, fv);
  } catch (const std::exception&) {
    // roundoff-limited or forced stop: the best point seen is kept by obj either way
  }
  r.global_evals = obj.evals;

  // Polish: Ipopt from the DIRECT-L best and seeded random points of the box.
  std::mt19937_64 rng(o.seed * 1000003ULL + static_cast<unsigned long>(j));
  std::vector<std::vector<double>> starts;
  if (!obj.best_v.empty()) starts.push_back(obj.best_v);
  while (static_cast<int>(starts.size()) < o.starts) {
    std::vector<double> s(n);
    for (int i = 0; i < n; ++i) s[i] = std::uniform_real_distribution<double>(lo[i], hi[i])(rng);
    starts.push_back(s);
  }
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetIntegerValue("max_iter", 150);
  app->Options()->SetNumericValue("tol", 1e-12);
  app->Options()->SetNumericValue("bound_relax_factor", 0.0);
  app->Options()->SetStringValue("honor_original_bounds", "yes");
  app->Options()->SetNumericValue("bound_push", 1e-6);
  app->Options()->SetNumericValue("bound_frac", 1e-6);
  bool ok = app->Initialize() == Ipopt::Solve_Succeeded;
  for (const auto& s : starts) {
    if (!ok) break;
    if (obj.evals >= o.max_evals) {
      r.budget_hit = true;
      break;
    }
    if (has_deadline && Clock::now() >= deadline) {
      r.time_hit = true;
      break;
    }
    Ipopt::SmartPtr<PolishNLP> nlp = new PolishNLP(obj, lo, hi, s, o.max_evals, deadline, has_deadline);
    app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
    r.budget_hit = r.budget_hit || nlp->stopped_by_budget;
    r.time_hit = r.time_hit || nlp->stopped_by_time;
  }
  r.polish_evals = obj.evals - r.global_evals;
  r.evals = obj.evals;
  r.nonfinite = obj.nonfinite;
  r.sup_found = std::max(0.0, obj.best);
  r.value_at_witness = obj.best_signed;
  r.witness = obj.best_x;
  r.witness_norm = norm2(r.witness);
  if (const auto* c = std::get_if<Compactified>(&dom)) r.at_infinity_cap = r.witness_norm >= 0.5 / std::sqrt(c->floor);
  r.seconds = seconds_since(t0);
  return r;
}
}  // namespace

SearchReport search_sup(const ClosedLoop& loop, const SearchDomain& domain, const SearchOptions& o) {
  SearchReport rep;
  rep.domain = describe(domain);
  Clock::time_point t0 = Clock::now();
  bool has_deadline = o.time_limit > 0;
  for (int j = 1; j <= loop.p; ++j) {
    // Each order gets an equal share of the remaining time.
    // A limit beyond 1e9 s (about 30 years) is no limit; it would also overflow the clock's
    // integer ticks.
    double secs = o.time_limit * j / loop.p;
    bool order_deadline = has_deadline && secs < 1e9;
    Clock::time_point deadline = t0;
    if (order_deadline) deadline = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(secs));
    rep.orders.push_back(search_order(loop, domain, j, o, deadline, order_deadline));
  }
  return rep;
}

std::string describe(const SearchDomain& d) {
  std::ostringstream s;
  if (const auto* b = std::get_if<ChainBox>(&d)) {
    s << "the box |w_i| <= S_sigma_i of the saturation arguments (|z_i| <= S_mu_i), S_sigma = (";
    for (std::size_t i = 0; i < b->S().size(); ++i) s << (i ? ", " : "") << exact_string(b->S()[i]);
    s << "); every state has a point of this box with the same U^(j)";
  } else if (const auto* r = std::get_if<Ball>(&d)) {
    s << "the ball |x| <= " << r->R;
  } else {
    const auto& c = std::get<Compactified>(d);
    s << "R^n compactified to the unit ball, x = w / sqrt(1 - |w|^2), |x| capped at " << 1 / std::sqrt(c.floor);
  }
  return s.str();
}

}  // namespace pbound
