#include "check/chain_jets.h"

#include <array>
#include <functional>
#include <optional>

#include "check/chain_series.h"
#include "check/checker.h"
#include "check/read_exact.h"
#include "check/saturation_membership.h"
#include "exact/linear_algebra.h"
#include "exact/poly.h"

namespace pbound::check {

using nlohmann::json;

DG operator+(const DG& a, const DG& b) {
  DG r = a.dim >= b.dim ? a : b;
  const DG& o = a.dim >= b.dim ? b : a;
  r.v = a.v + b.v;
  for (int i = 0; i < o.dim; ++i) r.g[i] = a.g[i] + b.g[i];
  return r;
}
DG operator-(const DG& a) {
  DG r = a;
  r.v = -a.v;
  for (int i = 0; i < a.dim; ++i) r.g[i] = -a.g[i];
  return r;
}
DG operator-(const DG& a, const DG& b) { return a + (-b); }
DG operator*(const DG& a, const DG& b) {
  DG r;
  r.dim = a.dim > b.dim ? a.dim : b.dim;
  r.v = a.v * b.v;
  for (int i = 0; i < r.dim; ++i) {
    if (i < a.dim && i < b.dim) r.g[i] = a.g[i] * b.v + a.v * b.g[i];
    else if (i < a.dim) r.g[i] = a.g[i] * b.v;
    else r.g[i] = a.v * b.g[i];
  }
  return r;
}
DG hull(const DG& a, const DG& b) {
  DG r = a.dim >= b.dim ? a : b;
  r.v = hull(a.v, b.v);
  for (int i = 0; i < r.dim; ++i) {
    DInterval z = DInterval::point(Dyadic{});
    r.g[i] = hull(i < a.dim ? a.g[i] : z, i < b.dim ? b.g[i] : z);
  }
  return r;
}

std::vector<DG> variables(const std::vector<DInterval>& box) {
  const int n = static_cast<int>(box.size());
  std::vector<DG> w(n);
  for (int i = 0; i < n; ++i) {
    w[i].v = box[i];
    w[i].dim = n;
    for (int t = 0; t < n; ++t) w[i].g[t] = DInterval::point(Dyadic::from(std::int64_t{t == i ? 1 : 0}, Dir::Down));
  }
  return w;
}

namespace {
// C(k, t) as a dyadic interval: in 64-bit integers while they suffice (C(k + 1, t) =
// C(k, t) (k + 1) / (k + 1 - t) divides exactly), else in rationals.
class Binomials {
 public:
  explicit Binomials(int t) : t_(t) {}
  DInterval value() const { return exact_ ? DInterval::from(small_) : DInterval::from(big_); }
  void next(int k) {  // C(k, t) -> C(k + 1, t)
    std::int64_t up = 0;
    if (exact_ && !__builtin_mul_overflow(small_, static_cast<std::int64_t>(k + 1), &up)) {
      small_ = up / (k + 1 - t_);
      return;
    }
    if (exact_) big_ = Rational(static_cast<long>(small_));
    exact_ = false;
    big_ = big_ * (k + 1) / (k + 1 - t_);
  }

 private:
  int t_;
  bool exact_ = true;
  std::int64_t small_ = 1;
  Rational big_;
};

// The piece's dyadic coefficients expanded at the point m (a Taylor shift).
std::vector<DInterval> shifted(const CheckPiece& pc, const DInterval& m) {
  std::vector<DInterval> cs = pc.cd;
  const int deg = static_cast<int>(cs.size()) - 1;
  for (int i = 0; i < deg; ++i)
    for (int k = deg - 1; k >= i; --k) cs[k] = cs[k] + m * cs[k + 1];
  return cs;
}

// d[t] = sum_k C(k, t) e_k u^(k - t), t < count: the Taylor coefficients at m + u of the
// polynomial whose coefficients at m are e.
template <class S>
std::vector<S> expand(const std::vector<DInterval>& e, const S& u, int count) {
  const int deg = static_cast<int>(e.size()) - 1;
  std::vector<S> pw(deg + 1, one<S>());
  for (int k = 1; k <= deg; ++k) pw[k] = pw[k - 1] * u;
  std::vector<S> d(count, zero<S>());
  for (int t = 0; t < count; ++t) {
    S s = zero<S>();
    Binomials binom(t);  // C(k, t)
    for (int k = t; k <= deg; ++k) {
      s = s + konst<S>(zero<Rational>(), binom.value() * e[k]) * pw[k - t];
      binom.next(k);
    }
    d[t] = s;
  }
  return d;
}

DInterval exact_half(const Dyadic& lo, const Dyadic& hi) {  // a dyadic at (or just below) (lo + hi) / 2
  Dyadic mid = add(lo, hi, Dir::Down);
  if (mid.m != 0) mid.e -= 1;  // exact halving
  return DInterval::point(mid);
}
}  // namespace

std::vector<Rational> taylor_exact(const std::vector<CheckPiece>& pieces, const Rational& w, int count) {
  for (const auto& pc : pieces)
    if (pc.to_inf || w <= pc.to) {
      std::vector<Rational> c = pc.c;  // exact Taylor shift to w
      const int deg = static_cast<int>(c.size()) - 1;
      for (int i = 0; i < deg; ++i)
        for (int k = deg - 1; k >= i; --k) c[k] += w * c[k + 1];
      c.resize(count, Rational(0));
      return c;
    }
  throw Mismatch("checker: no saturation piece holds the argument");
}

std::vector<DG> taylor_interval(const std::vector<CheckPiece>& pieces, const DG& w, int count) {
  std::optional<std::vector<DG>> out;
  const bool open = compare(w.v.lo, w.v.hi) < 0;
  const Rational lo = w.v.lo.exact(), hi = w.v.hi.exact();
  for (const auto& pc : pieces) {
    DInterval dom = w.v, part;
    if (!pc.from_inf) dom.lo = pc.from_d;
    if (!pc.to_inf) dom.hi = pc.to_d;
    if (!intersect(w.v, dom, part)) continue;
    if (open && ((!pc.to_inf && lo >= pc.to) || (!pc.from_inf && hi <= pc.from))) continue;  // misses (lo, hi)
    const DInterval m = exact_half(part.lo, part.hi);
    DG u = w;
    u.v = part - m;
    std::vector<DG> r = expand(shifted(pc, m), u, count);
    if (out)
      for (int t = 0; t < count; ++t) (*out)[t] = hull((*out)[t], r[t]);
    else
      out = r;
  }
  if (!out) throw Mismatch("checker: no saturation piece meets the argument range");
  return *out;
}

std::vector<DTaylor> taylor_model(const CheckPiece& piece, int index, int n, const Dyadic& center, const Dyadic& half, int count) {
  // sigma^(t)(center + half s) / t! = sum_k C(k, t) e_k (half s)^(k - t), e the coefficients at center.
  const std::vector<DInterval> e = shifted(piece, DInterval::point(center));
  const int deg = static_cast<int>(e.size()) - 1;
  std::vector<DTaylor> d;
  d.reserve(static_cast<std::size_t>(count));
  for (int t = 0; t < count; ++t) {
    std::vector<DInterval> q;
    q.reserve(static_cast<std::size_t>(deg + 1));
    Binomials binom(t);  // C(k, t)
    for (int k = t; k <= deg; ++k) {
      q.push_back(binom.value() * e[k]);
      binom.next(k);
    }
    d.push_back(DTaylor::univariate(index, n, DInterval::point(half), q, deg - t));
  }
  return d;
}

CheckChain chain_from_spec(const json& d) {
  CheckChain c;
  if (!d.is_object() || d.value("system", "") != "integrator_chain") throw Mismatch("tight.spec: not an integrator_chain");
  c.n = integer(d, "n");
  c.p = integer(d, "p");
  if (c.n < 1 || c.n > 8 || c.p < 0 || c.p > 16) throw Mismatch("tight.spec: n or p out of range");
  c.k = matrix(d, "k", static_cast<std::size_t>(c.n), static_cast<std::size_t>(c.n));
  c.a = rationals_of(d.at("a"), c.n, "tight.spec a");
  try {
    c.Kinv = inverse(c.k);
  } catch (const std::domain_error&) {
    throw Mismatch("tight.spec: the gain matrix K is singular");
  }
  // A is the chain's shift (x_i' = x_{i+1}), b = e_n: (K A)[i][col] = K[i][col - 1], K b = column n of K.
  c.Ar.assign(c.n, std::vector<Rational>(c.n, Rational(0)));
  for (int i = 0; i < c.n; ++i)
    for (int col = 0; col < c.n; ++col)
      for (int m = 1; m < c.n; ++m) c.Ar[i][col] += c.k[i][m - 1] * c.Kinv[m][col];
  for (int i = 0; i < c.n; ++i) c.br.push_back(c.k[i][c.n - 1]);
  for (int i = 0; i < c.n; ++i) {
    c.a_d.push_back(DInterval::from(c.a[i]));
    c.br_d.push_back(DInterval::from(c.br[i]));
    c.Ar_d.emplace_back();
    for (const auto& q : c.Ar[i]) c.Ar_d.back().push_back(DInterval::from(q));
  }
  const json& sig = d.at("sigma");
  if (!sig.is_array() || sig.size() != static_cast<std::size_t>(c.n)) throw Mismatch("tight.spec: sigma must have n entries");
  for (int i = 0; i < c.n; ++i) {
    std::vector<CheckPiece> pos;
    const std::string what = "tight.spec sigma_" + std::to_string(i + 1);
    for (const SaturationPieceQ& q : read_saturation(sig[i], nullptr, what)) {
      CheckPiece pc;
      pc.from = q.from;
      pc.to_inf = !q.to;
      if (q.to) pc.to = *q.to;
      pc.c = q.poly.coefficients();
      pos.push_back(pc);
    }
    // That the pieces make a saturation of S(p) (contiguous from 0, only the last one
    // unbounded and constant, C^p, alpha r first) is decided by tight.spec's check
    // (check/saturation_membership.h), which every later fact's use of these pieces follows.
    std::vector<CheckPiece> line;
    for (std::size_t t = pos.size(); t-- > 0;) {  // r < 0: -P(-r) on [-to, -from]
      CheckPiece m;
      m.from_inf = pos[t].to_inf;
      if (!pos[t].to_inf) m.from = -pos[t].to;
      m.to = -pos[t].from;
      for (std::size_t k = 0; k < pos[t].c.size(); ++k) m.c.push_back(k % 2 == 0 ? Rational(-pos[t].c[k]) : pos[t].c[k]);
      line.push_back(m);
    }
    for (const auto& pc : pos) line.push_back(pc);
    for (auto& pc : line) {
      for (const auto& q : pc.c) pc.cd.push_back(DInterval::from(q));
      if (!pc.from_inf) pc.from_d = Dyadic::from(pc.from, Dir::Down);
      if (!pc.to_inf) pc.to_d = Dyadic::from(pc.to, Dir::Up);
    }
    c.sigma.push_back(line);
    c.sigma_pos.push_back(pos);
  }
  return c;
}

namespace {
// Baumann's optimal center of the mean-value form's lower end in one coordinate (box [a, b],
// gradient range [gl, gu]; pass the box mirrored, [b, a], for the upper end): a where the
// gradient is >= 0, b where it is <= 0, else (gu a - gl b) / (gu - gl), which equalizes the
// term's two candidate ends. Computed here in exact rationals from the checker's own gradient
// and rounded to a dyadic of the box; soundness needs only that the center lies in the box.
Dyadic baumann_center(const Dyadic& a, const Dyadic& b, const DInterval& g) {
  const Dyadic zero{};
  if (compare(g.lo, zero) >= 0) return a;
  if (compare(g.hi, zero) <= 0) return b;
  Rational gl = g.lo.exact(), gu = g.hi.exact();
  Dyadic c = Dyadic::from(Rational((gu * a.exact() - gl * b.exact()) / (gu - gl)), Dir::Down);
  const bool mirrored = compare(b, a) < 0;
  const Dyadic& lo = mirrored ? b : a;
  const Dyadic& hi = mirrored ? a : b;
  if (compare(c, lo) < 0) return lo;
  if (compare(c, hi) > 0) return hi;
  return c;
}
}  // namespace

// Every enclosure below contains F_j over the box: for any point c of a box, the mean-value
// theorem along the segment from c puts F(w) in F(c) + sum_i G_i (w_i - c_i), G the gradient's
// range over the box (F_j is continuous and piecewise C^1, the pieces' gradients are joined).
// And where G_i excludes 0 over the box, F is monotone in w_i there: its max over the box is on
// the face w_i = hi_i (G_i > 0) or lo_i (G_i < 0), its min on the opposite face; pinning every
// such coordinate at once is valid (move them one by one). So the upper end is the upper end
// of the form over the upper face (its gradient recomputed over the face, Baumann's center for
// the upper end), the lower end likewise over the lower face. The checker decides the
// monotone coordinates from its own gradient (strictly away from 0); the producer pins one
// only with a relative margin, so whatever it pins the checker pins too, and pinning more only
// tightens. The result is intersected with the midpoint form over the box and the natural
// extension F(box).
namespace {
DG jet_over(const CheckChain& c, int j, const std::vector<DG>& w) {
  std::vector<DG> r;
  SigmaTaylor<DG> at = [&c](int i, const DG& x, int count) { return taylor_interval(c.sigma[i], x, count); };
  return chain_jet<DG>(c, j, w, at, r);
}

// F(center) + sum_i G_i (box_i - center_i), G = grad F over the box.
DInterval mean_value(const CheckChain& c, int j, const DG& F, const std::vector<DInterval>& box, const std::vector<Dyadic>& center) {
  const int n = c.n;
  std::vector<DG> wc(n);
  for (int i = 0; i < n; ++i) wc[i].v = DInterval::point(center[i]);
  DInterval mv = jet_over(c, j, wc).v;
  for (int i = 0; i < n; ++i) mv = mv + F.g[i] * (box[i] - DInterval::point(center[i]));
  return mv;
}

// The form over the face where F is largest (upper) or smallest: contains F over that face,
// so its upper (lower) end bounds F over the whole box. F: the jet over the whole box.
DInterval face_form(const CheckChain& c, int j, const DG& F, const std::vector<DInterval>& box, bool upper) {
  const int n = c.n;
  const Dyadic zero{};
  std::vector<DInterval> face = box;
  bool pinned = false;
  for (int i = 0; i < n; ++i) {
    const bool rising = compare(F.g[i].lo, zero) > 0, falling = compare(F.g[i].hi, zero) < 0;
    if (!rising && !falling) continue;
    face[i] = DInterval::point(rising == upper ? box[i].hi : box[i].lo);
    pinned = true;
  }
  DG G = pinned ? jet_over(c, j, variables(face)) : F;
  std::vector<Dyadic> center(n);
  for (int i = 0; i < n; ++i)
    center[i] = upper ? baumann_center(face[i].hi, face[i].lo, G.g[i]) : baumann_center(face[i].lo, face[i].hi, G.g[i]);
  DInterval mv = mean_value(c, j, G, face, center), out;
  if (!intersect(mv, G.v, out)) out = hull(mv, G.v);  // both contain F over the face
  return out;
}
}  // namespace

DInterval enclose_chain(const CheckChain& c, int j, const std::vector<Rational>& lo, const std::vector<Rational>& hi) {
  const int n = c.n;
  std::vector<DInterval> box(n);
  std::vector<Dyadic> mid(n);
  for (int i = 0; i < n; ++i) {
    box[i] = {Dyadic::from(lo[i], Dir::Down), Dyadic::from(hi[i], Dir::Up)};
    mid[i] = Dyadic::from(Rational((lo[i] + hi[i]) / 2), Dir::Down);  // any point of the box serves
    if (compare(mid[i], box[i].lo) < 0) mid[i] = box[i].lo;
  }
  DG F = jet_over(c, j, variables(box));
  DInterval ends{face_form(c, j, F, box, false).lo, face_form(c, j, F, box, true).hi};
  DInterval out = F.v;
  for (const DInterval& form : {mean_value(c, j, F, box, mid), ends}) {
    DInterval both;
    if (!intersect(out, form, both)) both = hull(out, form);  // all contain the range; disjoint would be a bug: stay safe
    out = both;
  }
  return out;
}

std::optional<std::vector<int>> single_pieces(const CheckChain& c, const std::vector<Rational>& lo, const std::vector<Rational>& hi) {
  std::vector<int> out(c.n);
  for (int i = 0; i < c.n; ++i) {
    const auto& P = c.sigma[i];
    int found = -1;
    for (std::size_t t = 0; t < P.size() && found < 0; ++t)
      if ((P[t].from_inf || P[t].from <= lo[i]) && (P[t].to_inf || hi[i] <= P[t].to)) found = static_cast<int>(t);
    if (found < 0) return std::nullopt;
    out[i] = found;
  }
  return out;
}

// On a box where every level's argument stays in one piece (single_pieces), F_j is one
// composition of polynomials (at a breakpoint on the box's boundary the pieces agree to order
// p, and F_j reads no more), so a Taylor model of it over the box contains F_j there.
DInterval enclose_chain_taylor(const CheckChain& c, int j, const std::vector<Rational>& lo, const std::vector<Rational>& hi,
                               const std::vector<int>& pieces) {
  const int n = c.n;
  std::vector<DTaylor> w(n);
  std::vector<Dyadic> center(n), half(n);
  for (int i = 0; i < n; ++i) {
    const Dyadic a = Dyadic::from(lo[i], Dir::Down), b = Dyadic::from(hi[i], Dir::Up);
    center[i] = Dyadic::from(Rational((lo[i] + hi[i]) / 2), Dir::Down);
    // half >= max(b - center, center - a): the model's box [center - half, center + half] holds the leaf
    Dyadic up = add(b, neg(center[i]), Dir::Up), down = add(center[i], neg(a), Dir::Up);
    half[i] = compare(up, down) >= 0 ? up : down;
    w[i] = DTaylor::variable(center[i], half[i], i, n);
  }
  std::vector<DTaylor> r;
  SigmaTaylor<DTaylor> at = [&](int i, const DTaylor&, int count) {
    return taylor_model(c.sigma[i][pieces[i]], i, n, center[i], half[i], count);
  };
  return range(chain_jet<DTaylor>(c, j, w, at, r));
}

Rational exact_chain(const CheckChain& c, int j, const std::vector<Rational>& w, std::vector<Rational>& x) {
  std::vector<Rational> r;
  SigmaTaylor<Rational> at = [&c](int i, const Rational& v, int count) { return taylor_exact(c.sigma[i], v, count); };
  Rational F = chain_jet<Rational>(c, j, w, at, r);
  x.assign(c.n, Rational(0));
  for (int i = 0; i < c.n; ++i)
    for (int t = 0; t < c.n; ++t) x[i] += c.Kinv[i][t] * r[t];
  return F;
}

}  // namespace pbound::check
