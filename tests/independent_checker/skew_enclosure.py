"""This checker's own enclosure of a polynomial P(w, tau) (U^(j) in hemisphere coordinates, beta
substituted) over a box, and the bisection that confirms a tight.skew.leaf claim, proves it
false at an exact point of the hemisphere, or gives up at a cap (docs/tight-bounds.md).

All arithmetic is exact (Fractions). The enclosure of P over a box B with centre c and half
widths r (P over the whole box, which holds the box's points of the hemisphere):
* a Taylor form at the centre: P(c + r t) = sum_e b_e t^e expanded exactly, t in [-1, 1]^(n+1);
  the constant b_0 = P(c) is exact, and each other term lies in [-|b_e|, |b_e|], or between 0
  and b_e when every exponent of e is even;
* intersected with the natural extension (each monomial's exact range over the box, summed);
* for an end that does not fit in the claim: the coordinates whose derivative (bounded from the
  same expansion) excludes 0 are pinned to the face where that end is reached, and the form is
  recomputed there, until none pins (an exact value at a vertex when every coordinate is pinned).

The claim is about the box's points of the hemisphere H = {|w|_D^2 + tau^(2q) = 1, tau >= 0}: a
piece of the box whose exact range of |w|_D^2 + tau^(2q) misses 1 holds none and is confirmed as
it stands. A piece that does not fit is tested at one exact point of H inside it (every
coordinate the piece's centre but one, that one solved from the equation of H: a rational or a
real algebraic number, decided by exact bisection of its isolating interval); a value there
outside the claim proves the claim false."""
import heapq
import itertools
from fractions import Fraction
from math import comb

Q = Fraction
CAP = 2 ** 12          # pieces per leaf beyond which a leaf is left undecided
ROOT_HALVINGS = 400    # halvings of an algebraic coordinate's interval before giving up on it


def _pow_range(lo, hi, k):
    if k == 0:
        return Q(1), Q(1)
    a, b = lo ** k, hi ** k
    if k % 2 == 0:
        if lo <= 0 <= hi:
            return Q(0), max(a, b)
        return min(a, b), max(a, b)
    return a, b


def _mul_range(x, y):
    ps = (x[0] * y[0], x[0] * y[1], x[1] * y[0], x[1] * y[1])
    return min(ps), max(ps)


def natural(P, box):
    """The natural extension: each monomial's exact range over the box, summed."""
    lo = hi = Q(0)
    cache = {}
    for e, c in P.items():
        r = (Q(1), Q(1))
        for i, k in enumerate(e):
            if k:
                key = (i, k)
                if key not in cache:
                    cache[key] = _pow_range(box[i][0], box[i][1], k)
                r = _mul_range(r, cache[key])
        if c > 0:
            lo += c * r[0]
            hi += c * r[1]
        else:
            lo += c * r[1]
            hi += c * r[0]
    return lo, hi


def shift(P, box):
    """The coefficients b_e of P(c + r t), c the box's centre and r its half widths."""
    cur = dict(P)
    for k, (lo, hi) in enumerate(box):
        c, r = (lo + hi) / 2, (hi - lo) / 2
        out = {}
        cp, rp = {}, {}
        for e, coef in cur.items():
            ek = e[k]
            if ek == 0:
                out[e] = out.get(e, 0) + coef
                continue
            if ek not in cp:
                cp[ek] = [c ** i for i in range(ek + 1)]
                rp[ek] = [r ** i for i in range(ek + 1)]
            cpw, rpw = cp[ek], rp[ek]
            top = ek if r else 0
            for j in range(top + 1):
                v = coef * comb(ek, j) * cpw[ek - j] * rpw[j]
                if v:
                    e2 = e[:k] + (j,) + e[k + 1:]
                    out[e2] = out.get(e2, 0) + v
        cur = {e: v for e, v in out.items() if v}
    return cur


def _term_range(e, b):
    """The range of b t^e over [-1, 1]^n."""
    if not any(e):
        return b, b
    if all(k % 2 == 0 for k in e):
        return (min(Q(0), b), max(Q(0), b))
    a = abs(b)
    return -a, a


def taylor_bound(B):
    lo = hi = Q(0)
    for e, b in B.items():
        a, c = _term_range(e, b)
        lo += a
        hi += c
    return lo, hi


def gradient(B, nv):
    """Per coordinate, an interval holding dP/dt_i over [-1, 1]^n (the sign of dP/dv_i)."""
    out = [[Q(0), Q(0)] for _ in range(nv)]
    for e, b in B.items():
        for i, k in enumerate(e):
            if k:
                e2 = e[:i] + (k - 1,) + e[i + 1:]
                a, c = _term_range(e2, k * b)
                out[i][0] += a
                out[i][1] += c
    return out


def _form(P, box):
    B = shift(P, box)
    tl, th = taylor_bound(B)
    nl, nh = natural(P, box)
    return max(tl, nl), min(th, nh), B


def _face_end(P, box, B, upper):
    face = list(box)
    best = None
    nv = len(box)
    for _ in range(nv + 1):
        g = gradient(B, nv)
        pinned = False
        for i, (lo, hi) in enumerate(face):
            if lo == hi or g[i][0] <= 0 <= g[i][1]:
                continue
            end = hi if (g[i][0] > 0) == upper else lo
            face[i] = (end, end)
            pinned = True
        if not pinned:
            break
        lo, hi, B = _form(P, face)
        e = hi if upper else lo
        best = e if best is None else (min(best, e) if upper else max(best, e))
        if all(a == b for a, b in face):
            break
    return best


def enclose(P, box, claim):
    """(lo, hi, B): an interval holding P over the box (ends that fit in the claim are not
    refined), and the centred expansion B."""
    lo, hi, B = _form(P, box)
    if hi > claim[1]:
        e = _face_end(P, box, B, True)
        if e is not None:
            hi = min(hi, e)
    if lo < claim[0]:
        e = _face_end(P, box, B, False)
        if e is not None:
            lo = max(lo, e)
    return lo, hi, B


# ---- the hemisphere -------------------------------------------------------------------------

def sphere_range(box, D, q):
    """The exact range of sum D_i w_i^2 + tau^(2q) over the box (w_1..w_n, tau)."""
    lo = hi = Q(0)
    for i, (a, b) in enumerate(box):
        k = 2 if i < len(D) else 2 * q
        s, t = _pow_range(a, b, k)
        d = D[i] if i < len(D) else 1
        lo += d * s
        hi += d * t
    return lo, hi


def misses(box, D, q):
    lo, hi = sphere_range(box, D, q)
    return hi < 1 or lo > 1


def _iroot(n, k):
    """The integer k-th root of n >= 0 when n is a k-th power, else None."""
    if n < 2:
        return n
    x = int(round(n ** (1.0 / k))) if n < 2 ** 1000 else 1 << ((n.bit_length() + k - 1) // k)
    # Newton's method from above.
    x = max(x, 1)
    while True:
        y = ((k - 1) * x + n // x ** (k - 1)) // k
        if y >= x:
            break
        x = y
    for z in (x - 1, x, x + 1):
        if z >= 0 and z ** k == n:
            return z
    return None


class Root:
    """rho >= 0 with rho^d = T (T >= 0 rational): exact when T is a d-th power of a rational,
    else an isolating interval [a, b] refined by bisection on the exact sign of rho^d - T."""

    def __init__(self, T, d):
        self.T, self.d = T, d
        n, m = _iroot(T.numerator, d), _iroot(T.denominator, d)
        if n is not None and m is not None:
            self.a = self.b = Q(n, m)
            return
        f = float(T) ** (1.0 / d) if T < 2 ** 1000 else None
        a, b = Q(0), max(Q(1), T)
        if f:
            fa, fb = Q(f * (1 - 1e-12)), Q(f * (1 + 1e-12))
            if fa ** d <= T <= fb ** d:
                a, b = fa, fb
        self.a, self.b = a, b

    def exact(self):
        return self.a == self.b

    def halve(self):
        mid = (self.a + self.b) / 2
        s = mid ** self.d - self.T
        if s == 0:
            self.a = self.b = mid
        elif s < 0:
            self.a = mid
        else:
            self.b = mid

    def between(self, lo, hi):
        """Whether lo <= rho <= hi (exact: rho^d against lo^d and hi^d)."""
        if hi < 0:
            return False
        if lo > 0 and lo ** self.d > self.T:
            return False
        return self.T <= hi ** self.d


def candidate(box, D, q):
    """An exact point of the hemisphere in the box, or None: the box's centre in every coordinate
    but one (tau first, then the w_i from the widest), that one solved from the equation of H.
    Returned as (coordinates with None at k, k, sign, Root)."""
    nv = len(box)
    c = [(a + b) / 2 for a, b in box]
    weights = list(D) + [Q(1)]
    degree = [2] * (nv - 1) + [2 * q]
    order = [nv - 1] + sorted(range(nv - 1), key=lambda i: box[i][0] - box[i][1])
    for k in order:
        if k != nv - 1 and c[nv - 1] < 0:
            continue  # tau >= 0 on H
        rest = sum(weights[i] * c[i] ** degree[i] for i in range(nv) if i != k)
        T = (1 - rest) / weights[k]
        if T < 0:
            continue
        root = Root(T, degree[k])
        lo, hi = box[k]
        signs = (1,) if k == nv - 1 else ((1, -1) if c[k] >= 0 else (-1, 1))
        for s in signs:
            # s rho in [lo, hi]  <=>  rho in [lo, hi] (s = 1) or [-hi, -lo] (s = -1)
            if root.between(*((lo, hi) if s == 1 else (-hi, -lo))):
                return c, k, s, root
    return None


def _univariate(P, c, k, s):
    """P with every coordinate but k at c, and coordinate k = s rho: coefficients in rho."""
    out = {}
    for e, coef in P.items():
        v = coef
        for i, ei in enumerate(e):
            if i != k and ei:
                v *= c[i] ** ei
        if v:
            ek = e[k]
            if s < 0 and ek % 2:
                v = -v
            out[ek] = out.get(ek, 0) + v
    return out


def univariate_range(coeffs, a, b):
    """The exact range of sum coeffs[k] rho^k over [a, b], 0 <= a <= b, enclosed by splitting
    the positive and negative terms (each monotone on rho >= 0)."""
    lo = hi = Q(0)
    for k, v in coeffs.items():
        pa, pb = a ** k, b ** k
        if v > 0:
            lo += v * pa
            hi += v * pb
        else:
            lo += v * pb
            hi += v * pa
    return lo, hi


def compare_at(P, point, claim):
    """At the exact point of H: "above" / "below" the claim when P there is provably outside it,
    "inside" when provably inside, None when undecided within ROOT_HALVINGS. Also returns the
    final enclosure of P there."""
    c, k, s, root = point
    uni = _univariate(P, c, k, s)
    for _ in range(ROOT_HALVINGS + 1):
        lo, hi = univariate_range(uni, root.a, root.b)
        if lo > claim[1]:
            return "above", (lo, hi)
        if hi < claim[0]:
            return "below", (lo, hi)
        if claim[0] <= lo and hi <= claim[1]:
            return "inside", (lo, hi)
        if root.exact():
            return "inside", (lo, hi)  # lo = hi: a value in the claim at an end of it
        root.halve()
    return None, (lo, hi)


def describe(point):
    c, k, s, root = point
    coords = []
    for i, x in enumerate(c):
        if i != k:
            coords.append(str(x))
        elif root.exact():
            coords.append(str(s * root.a))
        else:
            coords.append(f"{'-' if s < 0 else ''}({root.T})^(1/{root.d}) in "
                          f"[{float(root.a):.17g}, {float(root.b):.17g}]")
    return "(" + ", ".join(coords) + ")"


# ---- hunting for a point of H where the claim fails ------------------------------------------
# A claim just beyond |P| near its max over the box's points of H fails only in a small cap of H,
# which bisection of the box (whose enclosures are over the box, off H too) reaches slowly. The
# hunt looks for it in floating point (a compass search in a chart of H: every coordinate free
# but one, that one solved from the equation of H), then decides the point it ends at exactly:
# floating point only chooses where to look, never what is proven.

def _chart_point(x, k, s, weights, degree):
    t = 1.0 - sum(weights[i] * x[i] ** degree[i] for i in range(len(x)) if i != k)
    t /= weights[k]
    if t < 0:
        return None
    y = list(x)
    y[k] = s * t ** (1.0 / degree[k])
    return y


def hunt(P, box, claim, D, q, evaluations=4000):
    """An exact point of H in the box where P lies outside the claim, as compare_at's point, or
    None."""
    nv = len(box)
    weights = [float(d) for d in D] + [1.0]
    degree = [2] * (nv - 1) + [2 * q]
    terms = [(float(c), e) for e, c in P.items()]
    flo, fhi = float(claim[0]), float(claim[1])
    blo = [float(a) for a, _ in box]
    bhi = [float(b) for _, b in box]

    def score(y):
        if y is None or any(not (blo[i] <= y[i] <= bhi[i]) for i in range(nv)):
            return None
        v = 0.0
        for c, e in terms:
            m = c
            for yi, ei in zip(y, e):
                if ei:
                    m *= yi ** ei
            v += m
        return max(v - fhi, flo - v)

    starts = []
    grid = [0.0, 0.125, 0.375, 0.5, 0.625, 0.875, 1.0]
    for g in itertools.product(grid, repeat=nv):
        x = [blo[i] + (bhi[i] - blo[i]) * g[i] for i in range(nv)]
        for k in range(nv):
            for s in ((1.0,) if k == nv - 1 else (1.0, -1.0)):
                y = _chart_point(x, k, s, weights, degree)
                sc = score(y)
                if sc is not None:
                    starts.append((sc, k, s, y))
    starts.sort(key=lambda t: -t[0])
    tried = 0
    for sc, k, s, y in starts[:4]:
        step = [(bhi[i] - blo[i]) / 8 for i in range(nv)]
        floor = [max(bhi[i] - blo[i], 1e-300) * 2.0 ** -48 for i in range(nv)]
        best, x = sc, y
        while tried < evaluations:
            improved = False
            for i in range(nv):
                if i == k:
                    continue
                for sign in (1.0, -1.0):
                    z = list(x)
                    z[i] = min(bhi[i], max(blo[i], z[i] + sign * step[i]))
                    z = _chart_point(z, k, s, weights, degree)
                    tried += 1
                    v = score(z)
                    if v is not None and v > best:
                        best, x, improved = v, z, True
            if not improved:
                step = [st / 2 for st in step]
                if all(step[i] < floor[i] for i in range(nv) if i != k):
                    break
        point = _exact_chart_point(x, k, s, D, q, box)
        if point is not None:
            verdict, _ = compare_at(P, point, claim)
            if verdict in ("above", "below"):
                return point
    return None


def _exact_chart_point(x, k, s, D, q, box):
    """The float point x's free coordinates as exact dyadics, coordinate k solved exactly; None
    when that point is not in the box."""
    nv = len(box)
    c = [Q(v) for v in x]
    weights = list(D) + [Q(1)]
    degree = [2] * (nv - 1) + [2 * q]
    for i in range(nv):
        if i != k and not box[i][0] <= c[i] <= box[i][1]:
            return None
    if k != nv - 1 and c[nv - 1] < 0:
        return None  # tau >= 0 on H
    rest = sum(weights[i] * c[i] ** degree[i] for i in range(nv) if i != k)
    T = (1 - rest) / weights[k]
    if T < 0:
        return None
    root = Root(T, degree[k])
    lo, hi = box[k]
    si = 1 if s > 0 else -1
    if not root.between(*((lo, hi) if si == 1 else (-hi, -lo))):
        return None
    return c, k, si, root


# ---- confirming a leaf ----------------------------------------------------------------------

def _split_coordinate(box, B):
    nv = len(box)
    g = gradient(B, nv)
    smear = [max(-g[i][0], g[i][1]) for i in range(nv)]
    k = max(range(nv), key=lambda i: smear[i])
    wide = max(range(nv), key=lambda i: box[i][1] - box[i][0])
    if box[wide][1] - box[wide][0] > 4 * (box[k][1] - box[k][0]) or box[k][0] == box[k][1]:
        k = wide
    return k


HUNT_AFTER = 64  # pieces after which the leaf's box is hunted for a point where the claim fails


def confirm_leaf(P, box, claim, D, q, cap=CAP):
    """("ok", pieces): every piece of a partition of the box either misses H (exact test) or has
    its enclosure inside the claim; ("refuted", point text, value enclosure): P at an exact point
    of H in the box lies outside the claim; ("undecided", pieces) at the cap. The box is hunted
    (hunt) once past HUNT_AFTER pieces, and the worst piece once more at the cap."""
    heap = [(Q(0), 0, tuple(box))]
    count = 1
    accepted = 0
    hunted = False
    while heap:
        _, _, b = heapq.heappop(heap)
        if misses(b, D, q):
            accepted += 1
            continue
        lo, hi, B = enclose(P, b, claim)
        if claim[0] <= lo and hi <= claim[1]:
            accepted += 1
            continue
        pt = candidate(b, D, q)
        if pt is not None:
            verdict, value = compare_at(P, pt, claim)
            if verdict in ("above", "below"):
                return ("refuted", describe(pt), value)
        pieces = accepted + len(heap) + 1
        at_cap = pieces + 1 > cap or all(x == y for x, y in b)
        if (pieces > HUNT_AFTER and not hunted) or at_cap:
            found = hunt(P, box if not hunted else list(b), claim, D, q)
            hunted = True
            if found is not None:
                verdict, value = compare_at(P, found, claim)
                return ("refuted", describe(found), value)
        if at_cap:
            return ("undecided", pieces)
        excess = max(hi - claim[1], claim[0] - lo)
        k = _split_coordinate(b, B)
        a, z = b[k]
        mid = (a + z) / 2
        for part in ((a, mid), (mid, z)):
            child = list(b)
            child[k] = part
            heapq.heappush(heap, (-excess, count, tuple(child)))
            count += 1
    return ("ok", accepted)
