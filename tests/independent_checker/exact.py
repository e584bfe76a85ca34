"""Exact arithmetic for the independent checker: univariate polynomials over Q (lists of
Fractions, constant first), Sturm sequences, sign decisions at algebraic numbers, matrices."""
from fractions import Fraction

Q = Fraction


def norm(p):
    p = [Q(c) for c in p]
    while p and p[-1] == 0:
        p.pop()
    return p


def add(p, r):
    n = max(len(p), len(r))
    return norm([(p[i] if i < len(p) else 0) + (r[i] if i < len(r) else 0) for i in range(n)])


def sub(p, r):
    return add(p, [-c for c in r])


def scale(p, c):
    return norm([c * x for x in p])


def mul(p, r):
    if not p or not r:
        return []
    out = [Q(0)] * (len(p) + len(r) - 1)
    for i, a in enumerate(p):
        if a:
            for j, b in enumerate(r):
                out[i + j] += a * b
    return norm(out)


def power(p, k):
    out = [Q(1)]
    for _ in range(k):
        out = mul(out, p)
    return out


def deriv(p, k=1):
    p = norm(p)
    for _ in range(k):
        p = norm([i * p[i] for i in range(1, len(p))])
    return p


def ev(p, x):
    acc = Q(0)
    for c in reversed(p):
        acc = acc * x + c
    return acc


def sgn(x):
    return (x > 0) - (x < 0)


def divmod_poly(a, b):
    a = norm(a)
    b = norm(b)
    if not b:
        raise ZeroDivisionError("polynomial division by zero")
    quo = [Q(0)] * max(len(a) - len(b) + 1, 0)
    rem = list(a)
    while len(rem) >= len(b) and rem:
        k = len(rem) - len(b)
        c = rem[-1] / b[-1]
        quo[k] = c
        for i, bc in enumerate(b):
            rem[i + k] -= c * bc
        rem = norm(rem)
    return norm(quo), rem


def monic(p):
    p = norm(p)
    return [c / p[-1] for c in p] if p else p


def gcd(a, b):
    a, b = norm(a), norm(b)
    while b:
        a, b = b, divmod_poly(a, b)[1]
    return monic(a)


def squarefree_factors(p):
    """Yun: p = c * prod_k f_k^k with each f_k square-free; returns {k: f_k} (nonconstant)."""
    p = monic(p)
    out = {}
    if len(p) <= 1:
        return out
    a = gcd(p, deriv(p))
    b = divmod_poly(p, a)[0]
    c = divmod_poly(deriv(p), a)[0]
    d = sub(c, deriv(b))
    k = 1
    while len(b) > 1:
        f = gcd(b, d)
        if len(f) > 1:
            out[k] = f
        b = divmod_poly(b, f)[0]
        c = divmod_poly(d, f)[0]
        d = sub(c, deriv(b))
        k += 1
    return out


def squarefree_part(p):
    p = norm(p)
    if len(p) <= 1:
        return p
    return monic(divmod_poly(p, gcd(p, deriv(p)))[0])


def sturm(p):
    seq = [norm(p), deriv(p)]
    while seq[-1]:
        r = divmod_poly(seq[-2], seq[-1])[1]
        seq.append([-c for c in r])
    return seq[:-1]


def _variations(signs):
    signs = [s for s in signs if s != 0]
    return sum(1 for i in range(1, len(signs)) if signs[i] != signs[i - 1])


def _signs_at(seq, x):
    if x == "+inf":
        return [sgn(s[-1]) for s in seq]
    if x == "-inf":
        return [sgn(s[-1]) * (-1 if (len(s) - 1) % 2 else 1) for s in seq]
    return [sgn(ev(s, x)) for s in seq]


def count_roots_half_open(p, a, b):
    """Distinct real roots of p in (a, b]; a may be "-inf", b may be "+inf"."""
    p = norm(p)
    if not p:
        raise ValueError("the zero polynomial has every number as a root")
    if len(p) == 1:
        return 0
    seq = sturm(squarefree_part(p))
    return _variations(_signs_at(seq, a)) - _variations(_signs_at(seq, b))


def count_roots_closed(p, a, b):
    """Distinct real roots in [a, b] (b may be "+inf")."""
    return count_roots_half_open(p, a, b) + (1 if ev(p, a) == 0 else 0)


def count_roots_open(p, a, b):
    n = count_roots_half_open(p, a, b)
    if b != "+inf" and ev(p, b) == 0:
        n -= 1
    return n


def _interior_points(a, b):
    if b is None:
        k = 1
        while True:
            yield a + k
            k += 1
    else:
        k = 2
        while True:
            for i in range(1, k):
                yield a + (b - a) * Q(i, k)
            k += 1


def nonneg_on(p, a, b):
    """p >= 0 on [a, b] (b None: [a, inf))."""
    p = norm(p)
    if not p:
        return True
    if b is not None and a == b:
        return ev(p, a) >= 0
    if len(p) == 1:
        return p[0] >= 0
    odd = [Q(1)]
    for k, f in squarefree_factors(p).items():
        if k % 2 == 1:
            odd = mul(odd, f)
    if len(odd) > 1 and count_roots_open(odd, a, "+inf" if b is None else b) > 0:
        return False
    for t in _interior_points(a, b):
        v = ev(p, t)
        if v != 0:
            return v > 0


def positive_on(p, a, b):
    """p > 0 on [a, b] (b None: [a, inf))."""
    p = norm(p)
    if not p:
        return False
    if len(p) > 1 and count_roots_closed(p, a, "+inf" if b is None else b) > 0:
        return False
    return ev(p, a) > 0


def isolates_one_root(g, lo, hi):
    g = norm(g)
    if len(g) <= 1 or lo > hi:
        return False
    return count_roots_closed(g, lo, hi) == 1


def sign_at_root(h, g, lo, hi, max_steps=100000):
    """The sign of h at the one root of g in [lo, hi] (the caller checked that it isolates it)."""
    h = norm(h)
    if not h:
        return 0
    if lo == hi:
        return sgn(ev(h, lo))
    gs = squarefree_part(g)
    d = gcd(gs, h)
    if len(d) > 1 and count_roots_closed(d, lo, hi) > 0:
        return 0
    for _ in range(max_steps):
        if ev(gs, lo) == 0:
            return sgn(ev(h, lo))
        if ev(gs, hi) == 0:
            return sgn(ev(h, hi))
        if len(h) == 1 or count_roots_closed(h, lo, hi) == 0:
            return sgn(ev(h, (lo + hi) / 2))
        mid = (lo + hi) / 2
        if ev(gs, mid) == 0:
            return sgn(ev(h, mid))
        if sgn(ev(gs, lo)) != sgn(ev(gs, mid)):
            hi = mid
        else:
            lo = mid
    raise RuntimeError("sign decision at an algebraic number did not terminate")


# ---- matrices -------------------------------------------------------------------------------

def mat_mul(a, b):
    return [[sum((a[i][k] * b[k][j] for k in range(len(b))), Q(0)) for j in range(len(b[0]))]
            for i in range(len(a))]


def mat_vec(a, v):
    return [sum((row[k] * v[k] for k in range(len(v))), Q(0)) for row in a]


def transpose(a):
    return [list(r) for r in zip(*a)]


def rank(a):
    m = [list(r) for r in a]
    if not m:
        return 0
    rows, cols = len(m), len(m[0])
    r = 0
    for c in range(cols):
        piv = next((i for i in range(r, rows) if m[i][c] != 0), None)
        if piv is None:
            continue
        m[r], m[piv] = m[piv], m[r]
        for i in range(rows):
            if i != r and m[i][c] != 0:
                f = m[i][c] / m[r][c]
                m[i] = [x - f * y for x, y in zip(m[i], m[r])]
        r += 1
        if r == rows:
            break
    return r


def kalman(a, b):
    n = len(b)
    cols = [list(b)]
    for _ in range(n - 1):
        cols.append(mat_vec(a, cols[-1]))
    return transpose(cols)


def charpoly(a):
    """det(sI - A) by Faddeev-LeVerrier, constant first."""
    n = len(a)
    ident = [[Q(int(i == j)) for j in range(n)] for i in range(n)]
    coeffs = [Q(0)] * (n + 1)
    coeffs[n] = Q(1)
    mk = [[Q(0)] * n for _ in range(n)]
    for k in range(1, n + 1):
        am = mat_mul(a, mk) if k > 1 else [[Q(0)] * n for _ in range(n)]
        mk = [[am[i][j] + coeffs[n - k + 1] * ident[i][j] for j in range(n)] for i in range(n)]
        amk = mat_mul(a, mk)
        coeffs[n - k] = -sum(amk[i][i] for i in range(n)) / k
    return norm(coeffs)


def hurwitz(p):
    """Routh array: every root of p has negative real part."""
    p = norm(p)
    if not p:
        return False
    if p[-1] < 0:
        p = [-c for c in p]
    d = len(p) - 1
    if d == 0:
        return True
    hi_first = list(reversed(p))
    r0 = hi_first[0::2]
    r1 = hi_first[1::2]
    rows = [r0, r1]
    for _ in range(d - 1):
        a, b = rows[-2], rows[-1]
        if not b or b[0] <= 0:
            return False
        nxt = []
        for k in range(len(a) - 1):
            bk = b[k + 1] if k + 1 < len(b) else Q(0)
            nxt.append((b[0] * a[k + 1] - a[0] * bk) / b[0])
        rows.append(nxt)
    return all(r and r[0] > 0 for r in rows[:d + 1])


def bell(n, k, xs, mulf, addf, one, zero):
    """Partial Bell polynomial B_{n,k}(x_1, ..., x_{n-k+1}) summed over the tuples of eq. (bell)
    of the paper: delta_1 + ... = k, delta_1 + 2 delta_2 + ... = n,
    c_delta = n! / prod(delta_l! (l!)^delta_l)."""
    from math import factorial
    total = zero
    m = n - k + 1

    def rec(l, left_k, left_n, delta):
        nonlocal total
        if l > m:
            if left_k == 0 and left_n == 0:
                c = factorial(n)
                den = 1
                term = one
                for idx, dl in enumerate(delta, start=1):
                    den *= factorial(dl) * factorial(idx) ** dl
                    for _ in range(dl):
                        term = mulf(term, xs[idx - 1])
                total = addf(total, mulf([Q(c, den)], term))
            return
        for dl in range(0, min(left_k, left_n // l) + 1):
            rec(l + 1, left_k - dl, left_n - l * dl, delta + [dl])

    rec(1, k, n, [])
    return total
