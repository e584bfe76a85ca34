#include "optimize/measure_run.h"

#include <cmath>
#include <fmt/format.h>

#include "json/exact_field.h"
#include "numeric/jets.h"
#include "optimize/certified_loop.h"
#include "input/spec.h"
#include "exact/rational_convert.h"

namespace pbound {

std::string decimal(double v, int digits) { return fmt::format("{:.{}g}", v, digits); }
std::string decimal_down(double v, int digits) {
  return std::isfinite(v) ? readable_decimal(Rational(v), digits, Rounding::Down) : decimal(v, digits);
}
std::string decimal_up(const Rational& v, int digits) { return readable_decimal(v, digits, Rounding::Up); }
std::string ratio_text(const Rational& certified, double found, int digits) {
  return found > 0 ? decimal(certified.get_d() / found, digits) : "-";
}

namespace {
// |U^(j)| at the witness in rigorous interval arithmetic: its lower end is a proven lower
// bound on the sup (the witness is a state, given exactly by its doubles).
double verified_lower(const ClosedLoop& loop, const OrderResult& r) {
  if (r.witness.empty()) return 0;
  JetEvaluator<Interval> jet(loop, r.order);
  std::vector<Interval> x(r.witness.begin(), r.witness.end());
  Interval d = abs(jet.derivatives(x)[r.order]);
  return d.lo();
}

// Searches `search` (the certified coordinates) and re-evaluates each witness, lifted to the
// spec's coordinates, on the spec's own loop `full`.
void add_orders(Measurement& m, const CertifiedLoop& c, const SearchDomain& dom, const MeasureRequest& req,
                std::optional<double> radius) {
  SearchReport rep = search_sup(c.certified_coordinates, dom, req.search);
  m.domain = m.domain.empty() ? rep.domain : m.domain + "; " + rep.domain;
  for (auto o : rep.orders) {
    if (!c.lift.empty() && !o.witness.empty()) {
      o.witness = lift_state(c, o.witness);
      double s = 0;
      for (double v : o.witness) s += v * v;
      o.witness_norm = std::sqrt(s);
    }
    MeasuredOrder mo{o, radius, verified_lower(c.loop, o), std::nullopt};
    if (c.certified()) mo.certified = c.bound[o.order];
    m.orders.push_back(mo);
  }
}

SearchDomain domain_or_ball(SearchDomain compact, int n, const MeasureRequest& req) {
  if (req.radius) return Ball{n, *req.radius};
  return compact;
}
}  // namespace

Measurement measure_spec(const json& spec, const MeasureRequest& req) {
  if (req.search.max_evals < 100 || req.search.max_evals > 100000000)
    throw InputError("--max-evals", "must be in [100, 1e8]");
  if (req.search.time_limit < 0 || !std::isfinite(req.search.time_limit))
    throw InputError("--time-limit", "must be a finite number of seconds >= 0");
  if (req.radius && !(*req.radius > 0 && *req.radius <= 1e100))
    throw InputError("--radius", "must be a positive number <= 1e100");
  return measure_certified(certified_loop(spec, req.lambda, req.beta), req);
}

// For lti specs the search runs on the certified coordinates z = M x, where the sup lives (the
// chain's box or the compactified R^r): U^(j) depends on the state only through z. Each witness
// z is lifted to the state x = E z of the original system (M E = I), and the proven lower bound
// is evaluated on the original closed loop (A, b, nu(x) = nu_c(M x)) at that x.
Measurement measure_certified(const CertifiedLoop& c, const MeasureRequest& req) {
  Measurement m;
  m.system_type = c.system_type;
  m.feedback = c.loop.description;
  m.gain_name = c.gain_name;
  m.gain_value = c.gain_value;
  if (c.compact) {
    add_orders(m, c, domain_or_ball(*c.compact, c.certified_coordinates.n, req), req, req.radius);
    if (c.lti)
      m.domain = "certified coordinates z = M x (dimension " + std::to_string(c.certified_coordinates.n) + "): " + m.domain +
                 "; witnesses lifted to x = E z, verified on the original (A, b)";
  } else {
    // The failing feedbacks have no compact domain: search balls of growing radius.
    std::vector<double> radii = req.radius ? std::vector<double>{*req.radius} : std::vector<double>{10, 100, 1000};
    for (double R : radii) add_orders(m, c, Ball{c.loop.n, R}, req, R);
  }
  return m;
}

json measurement_json(const Measurement& m) {
  json j;
  j["system"] = m.system_type;
  j["feedback"] = m.feedback;
  if (!m.gain_name.empty()) put_exact(j, m.gain_name, parse_rational(m.gain_value));
  j["domain"] = m.domain;
  j["note"] =
      "sup_found is the largest |U^(j)| found by the search at a state (the witness): a LOWER bound on the true "
      "sup, not a certificate. verified_lower is that value re-evaluated in interval arithmetic (a proven lower "
      "bound). certified is an upper bound from the exact certificate.";
  // Search results are doubles (JSON numbers; null where not finite); the certificate's bound
  // is exact (docs/output-format.md).
  auto number = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  j["derivatives"] = json::array();
  for (const auto& o : m.orders) {
    const OrderResult& r = o.found;
    json d;
    d["order"] = r.order;
    if (o.radius) d["radius"] = *o.radius;
    d["sup_found"] = number(r.sup_found);
    d["verified_lower"] = number(o.verified_lower);
    d["value_at_witness"] = number(r.value_at_witness);
    d["witness"] = r.witness;
    d["witness_norm"] = number(r.witness_norm);
    d["evaluations"] = r.evals;
    d["global_evaluations"] = r.global_evals;
    d["polish_evaluations"] = r.polish_evals;
    d["seconds"] = r.seconds;
    d["budget_hit"] = r.budget_hit;
    d["time_limit_hit"] = r.time_hit;
    if (r.nonfinite) d["nonfinite_evaluations"] = r.nonfinite;
    if (r.at_infinity_cap) d["approached_at_infinity"] = true;
    if (o.certified) {
      put_exact(d, "certified", *o.certified, Rounding::Up);
      if (r.sup_found > 0) d["ratio"] = number(o.certified->get_d() / r.sup_found);
    }
    j["derivatives"].push_back(d);
  }
  return j;
}

void print_measurement(std::ostream& out, const Measurement& m) {
  out << "system:   " << m.system_type << "\n";
  out << "feedback: " << m.feedback << "\n";
  if (!m.gain_name.empty()) out << m.gain_name << " = " << m.gain_value << "\n";
  out << "searched: " << m.domain << "\n";
  out << "sup found = max |U^(j)| at a state found by DIRECT-L + Ipopt: a LOWER bound on the true sup.\n\n";
  out << fmt::format("{:>6} {:>5} {:>14} {:>14} {:>14} {:>9} {:>8} {:>7}  {}\n", "radius", "order", "sup found",
                     "verified >=", "certified <=", "ratio", "evals", "time s", "witness x");
  for (const auto& o : m.orders) {
    const OrderResult& r = o.found;
    std::string w = r.witness.empty() ? "(none: no evaluation was finite)" : "";
    for (std::size_t i = 0; i < r.witness.size(); ++i)
      w += (i ? ", " : "(") + decimal(r.witness[i], 8) + (i + 1 == r.witness.size() ? ")" : "");
    out << fmt::format("{:>6} {:>5} {:>14} {:>14} {:>14} {:>9} {:>8} {:>7.3f}  {}\n",
                       o.radius ? decimal(*o.radius, 6) : "-", r.order, decimal(r.sup_found, 8),
                       decimal_down(o.verified_lower, 8), o.certified ? decimal_up(*o.certified, 8) : "-",
                       o.certified ? ratio_text(*o.certified, r.sup_found, 4) : "-", r.evals,
                       r.seconds, w);
    if (r.budget_hit) out << "        order " << r.order << ": --max-evals reached before the polish finished\n";
    if (r.time_hit) out << "        order " << r.order << ": --time-limit reached; the result may depend on timing\n";
    if (r.at_infinity_cap)
      out << "        order " << r.order << ": witness at the |x| cap of the compactification: the sup may be "
             "approached only as |x| -> infinity\n";
    if (r.nonfinite) out << "        order " << r.order << ": " << r.nonfinite << " non-finite evaluations ignored\n";
  }
}

}  // namespace pbound
