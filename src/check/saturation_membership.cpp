#include "check/saturation_membership.h"

#include "check/checker.h"
#include "check/read_exact.h"

namespace pbound::check {

std::vector<SaturationPieceQ> read_saturation(const nlohmann::json& pieces, const nlohmann::json& infinity, const std::string& what) {
  expect(pieces.is_array() && !pieces.empty(), what + ": a saturation must be a non-empty list of pieces");
  std::vector<SaturationPieceQ> out;
  for (const auto& pc : pieces) {
    expect_keys(pc, {"from", "to", "coefficients"}, what + ": a piece");
    const nlohmann::json& to = field(pc, "to");
    out.push_back({rational(pc, "from"), to == infinity ? Bound() : Bound(rational_of(to, what + ": \"to\"")), poly(pc, "coefficients")});
  }
  return out;
}

SaturationTuple decide_membership(const std::vector<SaturationPieceQ>& P, int p) {
  expect(!P.empty(), "a saturation needs at least one piece");
  expect(P.front().from == 0, "the first piece must start at 0");
  for (std::size_t k = 0; k < P.size(); ++k) {
    bool last = k + 1 == P.size();
    expect(last == !P[k].to.has_value(), "only the last piece may, and must, reach infinity");
    if (!last) expect(*P[k].to > P[k].from && P[k + 1].from == *P[k].to, "the pieces must be contiguous and non-empty");
  }
  const QPoly& first = P.front().poly;
  expect(first.degree() == 1 && first.coefficient(0) == 0 && first.coefficient(1) > 0, "the first piece must be alpha r, alpha > 0");
  const QPoly& tail = P.back().poly;
  expect(tail.degree() == 0 && tail.coefficient(0) > 0, "the last piece must be a positive constant");
  SaturationTuple t;
  t.alpha = first.coefficient(1);
  t.sigma_max = tail.coefficient(0);
  t.saturation_begin = P.size() - 1;
  while (t.linear_end + 1 < P.size() && P[t.linear_end + 1].poly == first) ++t.linear_end;
  while (t.saturation_begin > 0 && P[t.saturation_begin - 1].poly == tail) --t.saturation_begin;
  expect(t.linear_end < t.saturation_begin, "the linear and the constant zones overlap");
  t.L = *P[t.linear_end].to;
  t.S = P[t.saturation_begin].from;
  for (std::size_t k = 0; k + 1 < P.size(); ++k) {
    const Rational& b = *P[k].to;
    for (int o = 0; o <= p; ++o)
      expect(P[k].poly.derivative(o)(b) == P[k + 1].poly.derivative(o)(b),
             "sigma is not C^p at r = " + exact_string(b) + " (order " + std::to_string(o) + ")");
  }
  for (std::size_t k = t.linear_end + 1; k < t.saturation_begin; ++k) {
    expect(positive_on_half_open(P[k].poly, P[k].from, *P[k].to), "sigma is not positive on a transition piece");
    expect(nonnegative_on(QPoly::constant(t.sigma_max) - P[k].poly, P[k].from, P[k].to), "sigma exceeds sigma_max on a transition piece");
  }
  return t;
}

}  // namespace pbound::check
