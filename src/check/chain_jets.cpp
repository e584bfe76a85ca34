#include "check/chain_jets.h"

#include <array>
#include <functional>
#include <optional>

#include "check/checker.h"
#include "check/exact_data.h"

namespace pbound::check {

namespace {
using nlohmann::json;

Rational rat(const json& v, const std::string& what) { return rational_of(v, what); }
std::vector<Rational> rats(const json& v, std::size_t n, const std::string& what) { return rationals_of(v, n, what); }

Rational eval_derivative(const std::vector<Rational>& c, int order, const Rational& x) {
  Rational s = 0;
  for (int k = static_cast<int>(c.size()) - 1; k >= order; --k) {
    Rational f = 1;
    for (int t = 0; t < order; ++t) f *= k - t;
    s = s * x + f * c[k];
  }
  return s;
}

std::vector<std::vector<Rational>> inverse(std::vector<std::vector<Rational>> M) {
  const int n = static_cast<int>(M.size());
  std::vector<std::vector<Rational>> I(n, std::vector<Rational>(n, Rational(0)));
  for (int i = 0; i < n; ++i) I[i][i] = 1;
  for (int c = 0; c < n; ++c) {
    int piv = c;
    while (piv < n && M[piv][c] == 0) ++piv;
    if (piv == n) throw Mismatch("tight.spec: the gain matrix K is singular");
    std::swap(M[c], M[piv]);
    std::swap(I[c], I[piv]);
    Rational d = M[c][c];
    for (int t = 0; t < n; ++t) M[c][t] /= d, I[c][t] /= d;
    for (int r = 0; r < n; ++r)
      if (r != c && M[r][c] != 0) {
        Rational f = M[r][c];
        for (int t = 0; t < n; ++t) M[r][t] -= f * M[c][t], I[r][t] -= f * I[c][t];
      }
  }
  return I;
}

// A dyadic interval with a gradient (forward mode) of at most 8 components.
struct DG {
  DInterval v;
  std::array<DInterval, 8> g{};
  int dim = 0;
};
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

template <class S>
S konst(const Rational& q);
template <>
DG konst<DG>(const Rational& q) {
  DG d;
  d.v = DInterval::from(q);
  return d;
}
template <>
Rational konst<Rational>(const Rational& q) {
  return q;
}

// A constant given exactly and as a dyadic enclosure (the scalar picks what it uses).
template <class S>
S konst(const Rational& q, const DInterval& d);
template <>
DG konst<DG>(const Rational&, const DInterval& d) {
  DG r;
  r.v = d;
  return r;
}
template <>
Rational konst<Rational>(const Rational& q, const DInterval&) {
  return q;
}

template <class S>
std::vector<S> series_mul(const std::vector<S>& a, const std::vector<S>& b, int len) {
  std::vector<S> out(len);
  for (int t = 0; t < len; ++t) {
    S s = a[0] * b[t];
    for (int m = 1; m <= t; ++m) s = s + a[m] * b[t - m];
    out[t] = s;
  }
  return out;
}

template <class S>
std::vector<S> horner(const std::vector<S>& c, const std::vector<S>& g, int len) {
  std::vector<S> out(len, konst<S>(0));
  out[0] = c.back();
  for (int i = static_cast<int>(c.size()) - 2; i >= 0; --i) {
    out = series_mul(out, g, len);
    out[0] = out[0] + c[i];
  }
  return out;
}

// sigma composed with the series f (len terms), exactly: the piece holding f_0 (the left one at
// a breakpoint, where the C^p pieces agree up to order p).
std::vector<Rational> compose(const std::vector<CheckPiece>& pieces, const std::vector<Rational>& f, int len) {
  for (const auto& pc : pieces)
    if (pc.to_inf || f[0] <= pc.to) return horner(pc.c, f, len);
  throw Mismatch("checker: no saturation piece holds the argument");
}

// sigma composed with f (len terms) on dyadic intervals: every piece that f_0's range meets,
// with f_0 restricted to it and the piece re-expanded at the midpoint m of that part; joined.
std::vector<DG> compose(const std::vector<CheckPiece>& pieces, const std::vector<DG>& f, int len) {
  std::optional<std::vector<DG>> out;
  for (const auto& pc : pieces) {
    DInterval dom = f[0].v, part;
    if (!pc.from_inf) dom.lo = pc.from_d;
    if (!pc.to_inf) dom.hi = pc.to_d;
    if (!intersect(f[0].v, dom, part)) continue;
    Dyadic mid = add(part.lo, part.hi, Dir::Down);
    if (mid.m != 0) mid.e -= 1;  // exact halving
    DInterval m = DInterval::point(mid);
    std::vector<DInterval> cs = pc.cd;
    const int deg = static_cast<int>(cs.size()) - 1;
    for (int i = 0; i < deg; ++i)
      for (int k = deg - 1; k >= i; --k) cs[k] = cs[k] + m * cs[k + 1];
    std::vector<DG> c(cs.size()), g = f;
    for (std::size_t k = 0; k < cs.size(); ++k) c[k].v = cs[k];
    g[0].v = part - m;
    std::vector<DG> r = horner(c, g, len);
    if (out)
      for (int t = 0; t < len; ++t) (*out)[t] = hull((*out)[t], r[t]);
    else
      out = r;
  }
  if (!out) throw Mismatch("checker: no saturation piece meets the argument range");
  return *out;
}

// F_j at w (any scalar), in the coordinates r = K x; xr receives r.
template <class S>
S jet(const CheckChain& c, int j, const std::vector<S>& w, std::vector<S>& r) {
  const int n = c.n;
  r.assign(n, konst<S>(0));
  for (int i = 0; i < n; ++i) {
    r[i] = w[i];
    if (i > 0) r[i] = r[i] - konst<S>(c.a[i - 1], c.a_d[i - 1]) * compose(c.sigma[i - 1], std::vector<S>{w[i - 1]}, 1)[0];
  }
  std::vector<std::vector<S>> X(j + 1, std::vector<S>(n, konst<S>(0)));
  X[0] = r;
  S U = konst<S>(0);
  for (int k = 0; k <= j; ++k) {
    const int len = k + 1;
    std::vector<S> inner(len, konst<S>(0)), arg(len, konst<S>(0));
    for (int i = 0; i < n; ++i) {
      for (int t = 0; t < len; ++t) arg[t] = X[t][i] + inner[t];
      std::vector<S> s = compose(c.sigma[i], arg, len);
      for (int t = 0; t < len; ++t) inner[t] = konst<S>(c.a[i], c.a_d[i]) * s[t];
    }
    U = -inner[k];
    if (k == j) break;
    S inv = konst<S>(Rational(1, k + 1));
    for (int i = 0; i < n; ++i) {
      S acc = konst<S>(c.br[i], c.br_d[i]) * U;
      for (int col = 0; col < n; ++col)
        if (c.Ar[i][col] != 0) acc = acc + konst<S>(c.Ar[i][col], c.Ar_d[i][col]) * X[k][col];
      X[k + 1][i] = acc * inv;
    }
  }
  Rational fact = 1;
  for (int t = 2; t <= j; ++t) fact *= t;
  return konst<S>(fact) * U;
}
}  // namespace

CheckChain chain_from_spec(const json& d) {
  CheckChain c;
  if (!d.is_object() || d.value("system", "") != "integrator_chain") throw Mismatch("tight.spec: not an integrator_chain");
  if (!d.contains("n") || !d["n"].is_number_integer() || !d.contains("p") || !d["p"].is_number_integer())
    throw Mismatch("tight.spec: n and p must be integers");
  c.n = d["n"];
  c.p = d["p"];
  if (c.n < 1 || c.n > 8 || c.p < 0 || c.p > 16) throw Mismatch("tight.spec: n or p out of range");
  if (!d.contains("k") || !d["k"].is_array() || d["k"].size() != static_cast<std::size_t>(c.n))
    throw Mismatch("tight.spec: k must have n rows");
  for (const auto& row : d["k"]) c.k.push_back(rats(row, c.n, "tight.spec k"));
  c.a = rats(d.at("a"), c.n, "tight.spec a");
  c.Kinv = inverse(c.k);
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
    if (!sig[i].is_array() || sig[i].empty()) throw Mismatch(what + ": no pieces");
    for (const auto& pj : sig[i]) {
      CheckPiece pc;
      pc.from = rat(pj.at("from"), what);
      pc.to_inf = pj.at("to").is_null();
      if (!pc.to_inf) pc.to = rat(pj.at("to"), what);
      if (!pj.at("coefficients").is_array() || pj.at("coefficients").empty()) throw Mismatch(what + ": empty polynomial");
      for (const auto& x : pj.at("coefficients")) pc.c.push_back(rat(x, what));
      pos.push_back(pc);
    }
    // Contiguous from 0 to infinity, constant on the last piece, C^p at every breakpoint, and
    // odd and C^p at 0 (the even derivatives of order <= p vanish there).
    if (pos[0].from != 0) throw Mismatch(what + ": the first piece must start at 0");
    for (std::size_t t = 0; t < pos.size(); ++t) {
      bool last = t + 1 == pos.size();
      if (pos[t].to_inf != last) throw Mismatch(what + ": only the last piece may reach infinity");
      if (!last && !(pos[t].from < pos[t].to && pos[t].to == pos[t + 1].from)) throw Mismatch(what + ": pieces not contiguous");
      if (!last)
        for (int o = 0; o <= c.p; ++o)
          if (eval_derivative(pos[t].c, o, pos[t].to) != eval_derivative(pos[t + 1].c, o, pos[t].to))
            throw Mismatch(what + ": not C^p at a breakpoint");
    }
    for (std::size_t k = 1; k < pos.back().c.size(); ++k)
      if (pos.back().c[k] != 0) throw Mismatch(what + ": the last piece is not constant");
    for (int o = 0; o <= c.p; o += 2)
      if (eval_derivative(pos[0].c, o, Rational(0)) != 0) throw Mismatch(what + ": not odd and C^p at 0");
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
std::vector<DG> variables(const std::vector<DInterval>& box) {
  const int n = static_cast<int>(box.size());
  std::vector<DG> w(n);
  for (int i = 0; i < n; ++i) {
    w[i].v = box[i];
    w[i].dim = n;
    for (int t = 0; t < n; ++t) w[i].g[t] = DInterval::point(Dyadic::from(Rational(t == i ? 1 : 0), Dir::Down));
  }
  return w;
}

// F(center) + sum_i G_i (box_i - center_i), G = grad F over the box.
DInterval mean_value(const CheckChain& c, int j, const DG& F, const std::vector<DInterval>& box, const std::vector<Dyadic>& center) {
  const int n = c.n;
  std::vector<DG> wc(n), rc;
  for (int i = 0; i < n; ++i) wc[i].v = DInterval::point(center[i]);
  DInterval mv = jet(c, j, wc, rc).v;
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
  std::vector<DG> r;
  DG G = pinned ? jet(c, j, variables(face), r) : F;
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
  std::vector<DG> r;
  DG F = jet(c, j, variables(box), r);
  DInterval ends{face_form(c, j, F, box, false).lo, face_form(c, j, F, box, true).hi};
  DInterval out = F.v;
  for (const DInterval& form : {mean_value(c, j, F, box, mid), ends}) {
    DInterval both;
    if (!intersect(out, form, both)) both = hull(out, form);  // all contain the range; disjoint would be a bug: stay safe
    out = both;
  }
  return out;
}

Rational exact_chain(const CheckChain& c, int j, const std::vector<Rational>& w, std::vector<Rational>& x) {
  std::vector<Rational> r;
  Rational F = jet(c, j, w, r);
  x.assign(c.n, Rational(0));
  for (int i = 0; i < c.n; ++i)
    for (int t = 0; t < c.n; ++t) x[i] += c.Kinv[i][t] * r[t];
  return F;
}

}  // namespace pbound::check
