// `pbound reproduce --tight`: the paper's two examples tuned on tight certificates, beside the
// paper's gain and the recursion's, and for the triple integrator the mu^max-tuned design
// (tune --tight --free mu_max with kMuDesigns designs, the spec's included).
#include <cmath>
#include <fmt/format.h>

#include "certify/chain_certificate.h"
#include "certify/skew_certificate.h"
#include "cli/reproduce.h"
#include "exact/nth_root.h"
#include "exact/rational_convert.h"
#include "optimize/decay_rate.h"
#include "optimize/tight_mu_tune.h"
#include "optimize/tight_tune.h"
#include "catalog/examples.h"

namespace pbound {

namespace {
constexpr int kMuDesigns = 8;  // COBYLA's first steps: most of the improvement (README)

std::string mu_text(const std::vector<Rational>& mu) {
  std::string s = "(";
  for (std::size_t i = 0; i < mu.size(); ++i) s += (i ? ", " : "") + readable_decimal(mu[i], 7);
  return s + ")";
}

void bracket_line(std::ostream& out, const std::string& label, const TightTuneResult& r, bool smaller_is_aggressive,
                  double decay) {
  if (r.status != TightStatus::Certified) {
    out << "    " << label << ": not certified within the budget\n";
    return;
  }
  out << fmt::format("    {:<23}", label + ":") << readable_decimal(r.gain, 10, smaller_is_aggressive ? Rounding::Up : Rounding::Down)
      << " certified" << fmt::format(" (local decay rate {:.4g})", decay);
  if (r.refuted)
    out << ", " << readable_decimal(*r.refuted, 10) << " refuted by an exact witness ("
        << fmt::format("{:.2g}", std::fabs(Rational((r.gain - *r.refuted) / r.gain).get_d()) * 100) << "% bracket)";
  else if (r.at_floor)
    out << " (the floor lambda = 1)";
  out << "\n";
}
}  // namespace

void reproduce_tight(std::ostream& out) {
  TightRequest req;
  req.bnb.gap = 0.01;
  out << "\nTight certificates (interval branch-and-bound) and tuning on them\n";
  {
    ChainProblem pr = paper_triple_integrator();
    pr.lambda.reset();
    ChainCertificate c = chain_certificate(pr);
    auto decay = [&](const Rational& l) { return chain_decay_rate(chain_feedback(pr.sigma, c.constants.sigma, pr.mu_max, pr.R[0], l)); };
    out << "  Triple integrator, R = (2, 20, 18), mu^max = (1/12, 2/5):\n";
    out << "    paper's lambda:        6.5 (not certified by the recursion with the paper's constants)"
        << fmt::format(" (local decay rate {:.4g})\n", decay(Rational(13, 2)));
    out << "    recursion's lambda:    " << readable_decimal(c.lambda_min.upper, 10, Rounding::Up)
        << fmt::format(" (local decay rate {:.4g})\n", decay(c.lambda_min.upper));
    TightTuneResult r = tune_chain_tight(c, req, 0.01);
    bracket_line(out, "tight tuned lambda", r, true, decay(r.gain));
    MuTuneResult m = tune_mu_tight(pr, req, 0.01, kMuDesigns);
    out << fmt::format("    mu^max tuned too ({} designs, NLopt COBYLA): mu^max = ", m.candidates) << mu_text(m.mu) << ",\n";
    auto decay_mu = [&](const Rational& l) { return chain_decay_rate(chain_feedback(pr.sigma, c.constants.sigma, m.mu, pr.R[0], l)); };
    bracket_line(out, "  and its lambda", m.best, true, decay_mu(m.best.gain));
  }
  {
    SkewProblem pr = paper_harmonic_oscillator();
    SkewCertificate c = skew_certificate(pr);
    out << "  Harmonic oscillator, R = (2, 2):\n";
    Rational paper_up = (root_upper(Rational(41), 2, 80) - 5) / 4;
    out << "    paper's beta:          " << readable_decimal(paper_up, 10) << fmt::format(" (local decay rate {:.4g})\n", skew_decay_rate(pr, paper_up));
    out << "    hemisphere beta_max:   " << readable_decimal(c.beta_max.lower, 10, Rounding::Down)
        << fmt::format(" (local decay rate {:.4g})\n", skew_decay_rate(pr, c.beta_max.lower));
    TightTuneResult r = tune_skew_tight(c, req, 0.01);
    bracket_line(out, "tight tuned beta", r, false, skew_decay_rate(pr, r.gain));
  }
}

}  // namespace pbound
