// pbound reproduce, conservativeness section: the certified bounds of Section 4 beside the
// sups measured by `pbound measure`, and the growth with R of the two failing feedbacks.
#include <fmt/format.h>

#include "optimize/measure_run.h"
#include "cli/reproduce.h"

namespace pbound {

namespace {
// The paper's specs (the same data as examples/triple_integrator.json and
// examples/harmonic_oscillator.json), inline so that reproduce runs from any directory.
const char* kTriple = R"({"system": {"type": "integrator_chain", "n": 3}, "p": 2, "R": ["2", "20", "18"],
  "saturation": {"type": "paper_quartic"}, "mu_max": ["1/12", "2/5"], "lambda": "13/2"})";
// beta = 17539/50000 = 0.35078 just below the paper's (-5 + sqrt 41)/4 = 0.3507810...
const char* kOscillator = R"({"system": {"type": "skew_symmetric", "A": [["0", "5"], ["-5", "0"]], "b": ["0", "1"]},
  "p": 1, "R": ["2", "2"], "alpha": "1/2", "beta": "0.35078"})";
const char* kSSY = R"({"system": {"type": "ssy_double_integrator"}, "p": 1, "a": "1", "b": "1", "c": "1", "d": "1",
  "saturation": {"type": "paper_quartic"}})";
const char* kOscSat = R"({"system": {"type": "oscillator_saturated"}, "p": 1, "omega": "1",
  "saturation": {"type": "paper_quartic"}})";

MeasureRequest quick(long evals) {
  MeasureRequest r;
  r.search.max_evals = evals;
  r.search.starts = 3;
  return r;
}

void table(std::ostream& out, const Measurement& m) {
  out << fmt::format("  {:>5} {:>14} {:>14} {:>14} {:>9}\n", "order", "measured >=", "verified >=", "certified <=",
                     "ratio");
  for (const auto& o : m.orders)
    out << fmt::format("  {:>5} {:>14} {:>14} {:>14} {:>9}\n", o.found.order, decimal(o.found.sup_found, 7),
                       decimal_down(o.verified_lower, 7), o.certified ? decimal_up(*o.certified, 7) : "-",
                       o.certified ? ratio_text(*o.certified, o.found.sup_found, 4) : "-");
}

void growth(std::ostream& out, const char* title, const char* spec) {
  Measurement m = measure_spec(nlohmann::json::parse(spec), quick(3000));
  out << "  " << title << "\n    " << m.feedback << "\n";
  for (const auto& o : m.orders)
    out << fmt::format("    |x| <= {:>6}: sup |U'| found >= {:>12}  (witness |x| = {})\n", decimal(*o.radius, 6),
                       decimal_down(o.verified_lower, 7), decimal(o.found.witness_norm, 6));
}
}  // namespace

void reproduce_conservativeness(std::ostream& out) {
  out << "\n== Conservativeness: certified bounds vs sups measured by search (pbound measure)\n"
      << "  measured = max |U^(j)| found by DIRECT-L + Ipopt over the compact domain where the sup lives\n"
      << "  (a lower bound on the true sup); verified = the same value re-evaluated in interval arithmetic.\n";
  Measurement tri = measure_spec(nlohmann::json::parse(kTriple), quick(10000));
  out << "\n  Section 4.1, triple integrator, lambda = 13/2:\n";
  table(out, tri);
  double u2 = tri.orders.size() > 1 ? tri.orders[1].found.sup_found : 0;
  out << "  The paper remarks that |U''| never exceeds 2 in its simulations although 18 was allowed:\n"
      << "  the search finds sup |U''| >= " << decimal(u2, 5) << (u2 < 2 ? ", below 2, as the paper observed.\n"
                                                                    : ", which is NOT below 2.\n");
  Measurement osc = measure_spec(nlohmann::json::parse(kOscillator), quick(10000));
  out << "\n  Section 4.2, harmonic oscillator, beta = 0.35078 (just below (-5 + sqrt 41)/4):\n";
  table(out, osc);
  if (!osc.orders.empty() && osc.orders[0].found.at_infinity_cap)
    out << "  The sup of |U'| is approached only as |x| -> infinity (witness at the |x| = 1e6 cap).\n";
  out << "\n  Failing feedbacks (paper, Remark 1 and Section 2.3): sup |U'| over |x| <= R grows with R\n";
  growth(out, "SSY linear combination of saturations, double integrator (Remark 1):", kSSY);
  growth(out, "-sigma(x2) on the harmonic oscillator x1' = x2, x2' = -x1 + u (Section 2.3):", kOscSat);
}

}  // namespace pbound
