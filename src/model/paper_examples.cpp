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

}  // namespace pbound
