"""The closed loop of Theorem 1 in the saturation arguments w, and the Taylor jets of U along it.

w_i = k_i'x + a_{i-1} sigma_{i-1}(w_{i-1}) and r = K x, so r_i = w_i - a_{i-1} sigma_{i-1}(w_{i-1})
and, along x' = J x + e_n u, r' = M r + g u with M = K J K^-1, g = K e_n, u = -a_n sigma_n(w_n).
The jets are the Taylor coefficients in t of w(t), r(t), u(t) at a state; U^(j) = j! u_j. Every
step is +, -, * on the scalars given, so exact points (Fractions), intervals and gradients run
through the same code."""
from fractions import Fraction
from math import factorial

import exact as X
from interval import Iv, Grad

Q = Fraction
INV_FACT = [Q(1, factorial(m)) for m in range(20)]
INV = [None] + [Q(1, m) for m in range(1, 20)]


class Saturation:
    """sigma on the whole line: the pieces on r >= 0 and their mirrors (sigma odd), each with its
    derivative polynomials up to order dmax."""

    def __init__(self, pieces, dmax):
        # pieces: [(from, to or None, poly)] on r >= 0, contiguous from 0.
        full = []
        for lo, hi, c in reversed(pieces):
            mirror = X.norm([(-1) ** (k + 1) * x for k, x in enumerate(c)])  # -c(-r)
            full.append((None if hi is None else -hi, -lo, mirror))
        full.extend(pieces)
        self.pieces = [(lo, hi, [X.deriv(c, m) for m in range(dmax + 1)]) for lo, hi, c in full]
        self.dmax = dmax
        self._cache = {}

    def at_point(self, r, mmax):
        """[sigma^(m)(r) / m!] for m = 0..mmax (sigma C^mmax at r, or r inside a piece)."""
        for lo, hi, ders in self.pieces:
            if (lo is None or lo <= r) and (hi is None or r <= hi):
                return [X.ev(ders[m], r) / factorial(m) for m in range(mmax + 1)]
        raise AssertionError("the pieces cover the line")

    def ranges(self, a, b, mmax):
        """Intervals enclosing sigma^(m) over [a, b], m = 0..mmax: the hull over the pieces that
        meet [a, b] in more than a point (or hold the point a = b)."""
        key = (a, b, mmax)
        hit = self._cache.get(key)
        if hit is not None:
            return hit
        out = None
        for lo, hi, ders in self.pieces:
            plo = a if lo is None else max(a, lo)
            phi = b if hi is None else min(b, hi)
            if plo > phi or (plo == phi and a != b):
                continue
            rs = [poly_range(ders, m, plo, phi) for m in range(mmax + 1)]
            out = rs if out is None else [x.hull(y) for x, y in zip(out, rs)]
        self._cache[key] = out
        return out


def poly_range(ders, m, a, b):
    """An interval holding ders[m] over [a, b]: exact where ders[m] is monotone there (decided
    by the enclosure of ders[m + 1]), else its mean-value form at the midpoint."""
    p = ders[m]
    if a == b or len(p) <= 1:
        v = X.ev(p, a)
        return Iv(v, v)
    va, vb = X.ev(p, a), X.ev(p, b)
    if m + 1 < len(ders):
        d = poly_range(ders, m + 1, a, b)
        if d.lo >= 0:
            return Iv(va, vb)
        if d.hi <= 0:
            return Iv(vb, va)
        c = (a + b) / 2
        return X.ev(p, c) + d * Iv(a - c, b - c)
    # No derivative at hand: Horner on the interval.
    acc = Iv(Q(0))
    x = Iv(a, b)
    for c in reversed(p):
        acc = acc * x + c
    return acc


class ChainLoop:
    """The closed loop in w: n, the a_i, M, g, and the saturations."""

    def __init__(self, n, p, k, a, pieces):
        self.n, self.p, self.a = n, p, a
        Kinv = X_inverse(k)
        J = [[Q(int(j == i + 1)) for j in range(n)] for i in range(n)]
        self.M = X.mat_mul(X.mat_mul(k, J), Kinv)
        self.g = [row[n - 1] for row in k]
        self.K = k
        # p + 1 derivatives: the gradient of U^(p) takes sigma^(p+1).
        self.sat = [Saturation(pc, p + 1) for pc in pieces]

    def strictly_upper(self):
        return all(self.M[i][j] == 0 for i in range(self.n) for j in range(i + 1))

    def state_of(self, w):
        """x with saturation arguments w (exact): K x = r."""
        r = [w[0]] + [w[i] - self.a[i - 1] * self.sat[i - 1].at_point(w[i - 1], 0)[0]
                      for i in range(1, self.n)]
        return solve(self.K, r)

    # -- the scalar-specific part: sigma^(m)(w0) / m! as the scalar type --
    def _coeffs(self, i, w0, mmax):
        if isinstance(w0, Fraction):
            return self.sat[i].at_point(w0, mmax)
        if isinstance(w0, Iv):
            rs = self.sat[i].ranges(w0.lo, w0.hi, mmax)
            return [rs[m] * INV_FACT[m] for m in range(mmax + 1)]
        rs = self.sat[i].ranges(w0.v.lo, w0.v.hi, mmax + 1)
        return [Grad(rs[m] * INV_FACT[m], [x * (rs[m + 1] * INV_FACT[m]) for x in w0.d])
                for m in range(mmax + 1)]

    def jets(self, w0, order):
        """u_0..u_order, the Taylor coefficients of U(t) at the state with arguments w0."""
        n, a, M, g = self.n, self.a, self.M, self.g
        d = [self._coeffs(i, w0[i], order) for i in range(n)]
        W = [[w0[i]] for i in range(n)]
        PW = [{} for _ in range(n)]  # PW[i][(m, k)]: coefficient k of (w_i(t) - w_i(0))^m

        def comp(i, k):  # coefficient k of sigma_i(w_i(t))
            if k == 0:
                return d[i][0]
            acc = d[i][1] * PW[i][(1, k)]
            for m in range(2, k + 1):
                acc = acc + d[i][m] * PW[i][(m, k)]
            return acc

        def extend_powers(i, k):  # once w_i's coefficient k is known
            PW[i][(1, k)] = W[i][k]
            for m in range(2, k + 1):
                acc = W[i][1] * PW[i][(m - 1, k - 1)]
                for s in range(2, k - m + 2):
                    acc = acc + W[i][s] * PW[i][(m - 1, k - s)]
                PW[i][(m, k)] = acc

        R = [[w0[0]]] + [[w0[i] - a[i - 1] * d[i - 1][0]] for i in range(1, n)]
        u = [-a[n - 1] * d[n - 1][0]]
        for k in range(order):
            for i in range(n):
                acc = u[k] * g[i] if g[i] else None
                for j in range(i + 1, n):
                    if M[i][j]:
                        t = R[j][k] * M[i][j]
                        acc = t if acc is None else acc + t
                if acc is None:
                    acc = R[i][k] * 0
                R[i].append(acc * INV[k + 1])
            for i in range(n):
                wi = R[i][k + 1] if i == 0 else R[i][k + 1] + comp(i - 1, k + 1) * a[i - 1]
                W[i].append(wi)
                extend_powers(i, k + 1)
            u.append(comp(n - 1, k + 1) * (-a[n - 1]))
        return u

    def U(self, w0, order):
        """U^(order) at w0 (of the scalar type of w0)."""
        return self.jets(w0, order)[order] * factorial(order)


def solve(A, b):
    """x with A x = b, exactly (A invertible)."""
    n = len(b)
    m = [list(A[i]) + [b[i]] for i in range(n)]
    for c in range(n):
        piv = next(i for i in range(c, n) if m[i][c] != 0)
        m[c], m[piv] = m[piv], m[c]
        for i in range(n):
            if i != c and m[i][c] != 0:
                f = m[i][c] / m[c][c]
                m[i] = [x - f * y for x, y in zip(m[i], m[c])]
    return [m[i][n] / m[i][i] for i in range(n)]


def X_inverse(A):
    n = len(A)
    cols = [solve(A, [Q(int(i == j)) for i in range(n)]) for j in range(n)]
    return [[cols[j][i] for j in range(n)] for i in range(n)]
