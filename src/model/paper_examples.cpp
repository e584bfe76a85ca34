#include "model/paper_examples.h"

namespace pbound {

ChainProblem paper_triple_integrator() {
  ChainProblem pr;
  pr.n = 3;
  pr.p = 2;
  pr.R = {Rational(2), Rational(20), Rational(18)};
  pr.sigma.assign(3, paper_quartic());
  pr.mu_max = {Rational(1, 12), Rational(2, 5)};
  pr.lambda = Rational(13, 2);
  return pr;
}

SkewProblem paper_harmonic_oscillator() {
  SkewProblem pr;
  pr.n = 2;
  pr.p = 1;
  pr.A = {{Rational(0), Rational(5)}, {Rational(-5), Rational(0)}};
  pr.b = {Rational(0), Rational(1)};
  pr.R = {Rational(2), Rational(2)};
  pr.alpha = Rational(1, 2);
  return pr;
}

}  // namespace pbound
