#include "cli/report_html.h"

#include <fmt/format.h>
#include <sstream>

#include "cli/chain_report.h"
#include "cli/design_file.h"
#include "cli/lti_report.h"
#include "cli/simulation_text.h"
#include "cli/skew_report.h"
#include "exact/rational_convert.h"

namespace pbound {

std::string html_escape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += ch;
    }
  }
  return out;
}

namespace {
const char* kStyle = R"(body{font-family:"DejaVu Sans",sans-serif;max-width:1150px;margin:2em auto;padding:0 1em;color:#222}
h1{font-size:1.6em}h2{border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:2em}
pre{background:#f6f6f6;padding:.7em;font-size:.85em;white-space:pre-wrap;overflow-wrap:anywhere}
table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #ccc;padding:.25em .6em;text-align:right}
th{background:#f0f0f0}td.l,th.l{text-align:left}img{max-width:100%;border:1px solid #ddd}
.note{color:#555;font-size:.9em})";

std::string pre(const std::string& s) { return "<pre>" + html_escape(s) + "</pre>\n"; }

std::string certificate_text(const CertifiedLoop& c) {
  std::ostringstream out;
  if (c.lti) print_lti_report(out, *c.lti);
  else if (c.chain) print_chain_report(out, *c.chain);
  else if (c.skew) print_skew_report(out, *c.skew);
  return out.str();
}

// The certificate in brief: which theorem, the gain, the best certified gain, the bound
// polynomials and the verdict per order; the full text of `pbound certify` follows, folded.
std::string certificate_summary(const CertifiedLoop& c) {
  std::string h = "<table>\n";
  auto row = [&](const std::string& k, const std::string& v) {
    h += "<tr><th class=l>" + k + "</th><td class=l>" + html_escape(v) + "</td></tr>\n";
  };
  if (c.chain) {
    row("certificate", "Theorem 1 (nested saturations; Assertion 2 expanded exactly)");
    row("lambda used", c.gain_value + (c.chain->problem.lambda ? " (the spec's or the given one)" : " (the smallest certified)"));
    const LambdaMin& lm = c.chain->lambda_min;
    row("smallest certified lambda", lm.is_one ? "1" : "~ " + readable_decimal(lm.upper, 15, Rounding::Up) +
                                                            " (order " + std::to_string(lm.binding_order) + " binds)");
    for (std::size_t j = 0; j < c.chain->bounds.P.size(); ++j)
      row(fmt::format("P_{}(s), s = 1/lambda", j + 1), poly_decimal(c.chain->bounds.P[j], "s"));
  } else {
    row("certificate", "Theorem 2 (skew-symmetric A; exact bounds on the hemisphere)");
    row("beta used", c.gain_value + (c.skew->problem.beta ? " (the spec's or the given one)" : " (the largest certified)"));
    row("largest certified beta", "~ " + readable_decimal(c.skew->beta_max.lower, 15, Rounding::Down));
    row("sup |U| &le; c0 beta, c0 &le;", readable_decimal(c.skew->amplitude.c0_upper, 12, Rounding::Up));
    for (std::size_t j = 0; j < c.skew->M.size(); ++j)
      row(fmt::format("M_{}(beta)", j + 1), poly_decimal(c.skew->M[j], "beta"));
  }
  if (c.lti)
    row("system", "lti: the plant's n = " + std::to_string(c.loop.n) + " states, reduced exactly to dimension " +
                      std::to_string(c.lti->problem.reduction.r) + " (docs/lti.md); the feedback reads the plant's states");
  row("bounds from", certificate_line(c));
  for (std::size_t j = 0; j < c.orders.size(); ++j) {
    const OrderBound& o = c.orders[j];
    row(fmt::format("order {}: certified &le; R_{}", j, j),
        decimal_up(o.upper, 10) + (o.upper <= c.R[j] ? " <= " : " > ") + exact_string(c.R[j]) + " (" + o.source + ")" +
            (o.holds ? "  holds" : o.status == TightStatus::Violated ? "  VIOLATED (a witness exceeds R_j)" : "  not proven at this gain"));
  }
  return h + "</table>\n";
}

// Certified against measured, order by order: R_j, the certificate's bound, the sup found by
// the search (a lower bound on the true sup), the largest |U^(j)| along the simulated runs.
std::string conservativeness_table(const ReportSection& s) {
  const CertifiedLoop& c = s.certified;
  std::string h = "<table>\n<tr><th class=l>signal</th>";
  if (!c.R.empty()) h += "<th>R_j</th><th>certified &le;</th>";
  h += "<th>measured &ge; (search)</th><th>max along the runs</th>";
  if (!c.bound.empty()) h += "<th>certified / measured</th>";
  h += "</tr>\n";
  for (int j = 0; j <= c.loop.p; ++j) {
    double along = 0;
    for (const auto& tr : s.simulation.runs) along = std::max(along, tr.max_abs[j]);
    const MeasuredOrder* m = nullptr;
    for (const auto& o : s.measured.orders)
      if (o.found.order == j && (!m || o.found.sup_found > m->found.sup_found)) m = &o;
    const std::string unit = s.units.signal(j);
    h += "<tr><td class=l>" + html_escape(signal_name(j) + (unit.empty() ? "" : " " + unit)) + "</td>";
    if (!c.R.empty()) h += "<td>" + exact_string(c.R[j]) + "</td><td>" + decimal_up(c.bound[j], 8) + "</td>";
    std::string where = m && m->radius ? " (|x| &le; " + decimal(*m->radius, 6) + ")" : "";
    h += "<td>" + (m ? decimal_down(m->verified_lower, 8) + where : std::string("-")) + "</td>";
    h += "<td>" + decimal(along, 8) + "</td>";
    if (!c.bound.empty()) {
      double best = std::max(along, m ? m->verified_lower : 0.0);
      h += "<td>" + ratio_text(c.bound[j], best, 4) + "</td>";
    }
    h += "</tr>\n";
  }
  h += "</table>\n";
  h += "<p class=note>certified: the certificate's upper bound on sup<sub>t</sub> |U<sup>(j)</sup>(t)| over every "
       "trajectory (for U of a chain, R<sub>0</sub> by construction), printed rounded up. measured: the largest "
       "|U<sup>(j)</sup>| found by <code>pbound measure</code>'s search, re-evaluated in interval arithmetic at its "
       "witness state (a proven lower bound, printed rounded down; the search of U is not run, shown as -). max along "
       "the runs: over the recorded times of the simulations below (numerical). The ratio uses the larger of the two "
       "measured values.</p>\n";
  return h;
}

std::string runs_table(const ReportSection& s) {
  const auto& sim = s.simulation;
  std::string h = "<table>\n<tr><th class=l>run</th><th class=l>x0</th><th>steps</th>";
  for (int j = 0; j <= s.certified.loop.p; ++j) h += "<th>max |" + html_escape(signal_name(j)) + "|</th>";
  h += "<th>|x(t_end)|</th></tr>\n";
  for (std::size_t k = 0; k < sim.runs.size(); ++k) {
    const Trajectory& tr = sim.runs[k];
    std::string x0;
    for (std::size_t i = 0; i < tr.x0.size(); ++i) x0 += (i ? ", " : "(") + decimal(tr.x0[i], 7);
    x0 += ")";
    bool black = k == 0 && sim.first_is_highlight;
    h += fmt::format("<tr><td class=l>{}{}</td><td class=l>{}</td><td>{}</td>", k + 1, black ? " (black)" : "", x0,
                     tr.steps);
    for (double m : tr.max_abs) h += "<td>" + decimal(m, 6) + "</td>";
    h += "<td>" + (tr.finite ? decimal(tr.final_distance, 3) : std::string("overflow")) + "</td></tr>\n";
  }
  return h + "</table>\n";
}

// The tight bounds (interval branch-and-bound) at the gain used, and the tuned gain's bracket.
std::string tight_html(const ReportSection& s) {
  std::string h = "<h3>Tight bounds (branch-and-bound, docs/tight-bounds.md)</h3>\n";
  if (s.tight.empty()) return h + "<p>" + html_escape(s.tight_note) + "</p>\n";
  h += "<table><tr><th>order</th><th>status</th><th>witnessed &ge;</th><th>proven &le;</th><th>R<sub>j</sub></th><th>boxes</th></tr>\n";
  for (const auto& t : s.tight)
    h += fmt::format("<tr><td>U<sup>({})</sup></td><td class=l>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n", t.order,
                     status_name(t.status), readable_decimal(t.bnb.lower, 8, Rounding::Down), readable_decimal(t.bnb.upper, 8, Rounding::Up),
                     t.order == 0 && t.R == 0 ? std::string("-") : exact_string(t.R), t.bnb.boxes);
  h += "</table>\n";
  if (s.tuned) {
    const TightTuneResult& r = *s.tuned;
    const bool lambda = s.certified.chain.has_value();
    const std::string name = lambda ? "lambda" : "beta";
    if (r.status == TightStatus::Certified) {
      h += "<p>Tuned on tight certificates: " + name + " = " + readable_decimal(r.gain, 10, lambda ? Rounding::Up : Rounding::Down) +
           " is certified at every order";
      if (r.refuted) h += ", and " + readable_decimal(*r.refuted, 10) + " is refuted by an exact witness";
      else if (r.at_floor) h += " (the floor lambda = 1 of Theorem 1's construction)";
      h += ".</p>\n";
    } else {
      h += "<p>Tuning found no certified " + name + " within the budget.</p>\n";
    }
  }
  return h;
}

std::string section_html(const ReportSection& s, std::size_t index) {
  const CertifiedLoop& c = s.certified;
  std::string h = fmt::format("<h2 id=s{}>{}</h2>\n", index, html_escape(s.name));
  h += "<h3>Spec</h3>\n<p><code>" + html_escape(s.spec_path) + "</code></p>\n" + pre(s.spec_text);
  h += "<h3>Feedback law</h3>\n" + pre(c.loop.description);
  if (!c.gain_name.empty()) h += "<p>" + c.gain_name + " = " + html_escape(c.gain_value) + "</p>\n";
  h += "<h3>Certificate</h3>\n";
  if (c.chain || c.skew)
    h += certificate_summary(c) + "<details><summary>the whole certificate (pbound certify)</summary>\n" +
         pre(certificate_text(c)) + "</details>\n";
  else
    h += "<p>None: the paper shows this feedback is not p-bounded for p &ge; 1 (Remark 1, Section 2.3); the "
         "measured values below grow with the searched radius.</p>\n";
  if (!s.tight.empty() || !s.tight_note.empty()) h += tight_html(s);
  h += "<h3>Conservativeness: certified against measured</h3>\n" + conservativeness_table(s);
  h += fmt::format("<h3>Simulation</h3>\n<p>{} runs on [0, {:g}], Dormand-Prince 5(4) with tolerances 1e-10, "
                   "U<sup>(j)</sup> from the jets at the recorded states. ",
                   s.simulation.runs.size(), s.simulation.t_end);
  h += s.simulation.first_is_highlight ? "The first run (the spec's x0) is drawn in black, the others in grey. "
                                       : "Every run is drawn in grey. ";
  h += s.simulation.horizon_chosen ? "The horizon was chosen from the loop's decay. " : "";
  h += "Each signal's axis follows the signal; the band &plusmn;R<sub>j</sub> is drawn where it is on that scale.</p>\n";
  if (!s.simulation.converged)
    h += "<p><b>" + html_escape(convergence_note(s.simulation)) +
         ".</b> The figure does not show the whole transient: what it shows says nothing about later times "
         "(give a longer <code>simulation.t_end</code>).</p>\n";
  else if (!c.bound.empty())
    h += "<p>Every run converged (|x(t_end)| &le; 10<sup>-3</sup> |x0|); " + html_escape(bounds_verdict_text(s.simulation, c)) + ".</p>\n";
  h += "<p><img src=\"" + s.figures.svg + "\" alt=\"trajectories of " + html_escape(s.name) + "\"></p>\n";
  h += "<p class=note>Also as <a href=\"" + s.figures.png + "\">PNG</a>; data <a href=\"" + s.figures.data +
       "\">" + s.figures.data + "</a>, gnuplot script <a href=\"" + s.figures.script + "\">" + s.figures.script +
       "</a>.</p>\n";
  h += runs_table(s);
  return h;
}
}  // namespace

std::string report_html(const std::vector<ReportSection>& sections) {
  std::string h = "<!DOCTYPE html>\n<html lang=en>\n<head>\n<meta charset=utf-8>\n<title>pbound report</title>\n";
  h += std::string("<style>") + kStyle + "</style>\n</head>\n<body>\n<h1>pbound report</h1>\n<ul>\n";
  for (std::size_t i = 0; i < sections.size(); ++i)
    h += fmt::format("<li><a href=\"#s{}\">{}</a></li>\n", i, html_escape(sections[i].name));
  h += "</ul>\n";
  for (std::size_t i = 0; i < sections.size(); ++i) h += section_html(sections[i], i);
  return h + "</body>\n</html>\n";
}

}  // namespace pbound
