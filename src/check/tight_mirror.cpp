#include "check/tight_mirror.h"

#include "check/chain_jets.h"
#include "check/tight_tree.h"

namespace pbound::check {

namespace {
// sigma is odd on the whole line as the checker composes it: for every piece P on [a, b] with
// a >= 0 there is a piece -P(-r) on [-b, -a] (coefficient k times (-1)^(k+1)), and sigma(0) = 0.
void require_odd(const CheckChain& c) {
  for (int i = 0; i < c.n; ++i) {
    const std::string what = "tight.spec sigma_" + std::to_string(i + 1);
    const auto& pos = c.sigma_pos[i];
    const auto& line = c.sigma[i];
    if (line.size() != 2 * pos.size()) throw Mismatch(what + ": not the odd extension of its pieces on r >= 0");
    for (std::size_t t = 0; t < pos.size(); ++t) {
      const CheckPiece& m = line[pos.size() - 1 - t];  // the mirror of pos[t]
      const bool ends = m.from_inf == pos[t].to_inf && (pos[t].to_inf || m.from == -pos[t].to) && m.to == -pos[t].from;
      bool coefficients = m.c.size() == pos[t].c.size();
      for (std::size_t k = 0; coefficients && k < m.c.size(); ++k) coefficients = m.c[k] == (k % 2 == 0 ? Rational(-pos[t].c[k]) : pos[t].c[k]);
      if (!ends || !coefficients) throw Mismatch(what + ": a piece on r < 0 is not the mirror of its piece on r > 0");
    }
    if (pos[0].from != 0 || pos[0].c[0] != 0) throw Mismatch(what + ": sigma(0) != 0, not odd");
  }
}
}  // namespace

void check_chain_mirror(const Earlier& e, const std::vector<Rational>& lo, const std::vector<Rational>& hi, int k) {
  const CheckChain& c = parsed_once<CheckChain>(named_fact(e, "tight.spec").data, chain_from_spec);
  if (static_cast<int>(lo.size()) != c.n || k < 0 || k >= c.n) throw Mismatch("mirror leaf: no such coordinate");
  for (int i = 0; i < c.n; ++i)
    if (lo[i] != -hi[i]) throw Mismatch("mirror leaf: the box is not symmetric about 0");
  if (!(lo[k] < 0)) throw Mismatch("mirror leaf: the box has no lower half");
  require_odd(c);
}

}  // namespace pbound::check
