"""Exact interval arithmetic: closed intervals with Fraction ends (no rounding anywhere), and
forward-mode gradients over them (a value interval and one interval partial per variable).
Both types support +, -, * with each other and with Fractions/ints, so the same jet code runs
on exact points (Fractions), intervals (the natural extension) and gradients (the mean-value
form)."""
from fractions import Fraction
from math import gcd

Q = Fraction


class Iv:
    """[a/d, b/d] with integers a <= b and d > 0, reduced so that gcd(a, b, d) = 1: one shared
    denominator makes ends cheap to compare and add (Fractions would reduce every end apart)."""
    __slots__ = ("a", "b", "d")

    def __init__(self, lo, hi=None):
        lo = Q(lo)
        hi = lo if hi is None else Q(hi)
        d = lo.denominator * hi.denominator // gcd(lo.denominator, hi.denominator)
        self.a = lo.numerator * (d // lo.denominator)
        self.b = hi.numerator * (d // hi.denominator)
        self.d = d

    @property
    def lo(self):
        return Q(self.a, self.d)

    @property
    def hi(self):
        return Q(self.b, self.d)

    def __add__(self, o):
        if isinstance(o, Iv):
            if self.d == o.d:
                return _mk(self.a + o.a, self.b + o.b, self.d)
            return _mk(self.a * o.d + o.a * self.d, self.b * o.d + o.b * self.d, self.d * o.d)
        p, q = o.numerator, o.denominator
        return _mk(self.a * q + p * self.d, self.b * q + p * self.d, self.d * q)

    __radd__ = __add__

    def __neg__(self):
        return _mk(-self.b, -self.a, self.d)

    def __sub__(self, o):
        return self + (-o)

    def __rsub__(self, o):
        return (-self) + o

    def __mul__(self, o):
        if isinstance(o, Iv):
            a, b, c, e = self.a, self.b, o.a, o.b
            if a >= 0 and c >= 0:
                lo, hi = a * c, b * e
            elif b <= 0 and e <= 0:
                lo, hi = b * e, a * c
            elif a >= 0 and e <= 0:
                lo, hi = b * c, a * e
            elif b <= 0 and c >= 0:
                lo, hi = a * e, b * c
            else:
                ps = (a * c, a * e, b * c, b * e)
                lo, hi = min(ps), max(ps)
            return _mk(lo, hi, self.d * o.d)
        if not o:
            return _mk(0, 0, 1)
        p, q = o.numerator, o.denominator
        if p > 0:
            return _mk(self.a * p, self.b * p, self.d * q)
        return _mk(self.b * p, self.a * p, self.d * q)

    __rmul__ = __mul__

    def hull(self, o):
        return Iv(min(self.lo, o.lo), max(self.hi, o.hi))

    def contains_zero(self):
        return self.a <= 0 <= self.b

    def __repr__(self):
        return f"[{float(self.lo):.17g}, {float(self.hi):.17g}]"


def _mk(a, b, d):
    g = gcd(a, b, d)
    x = Iv.__new__(Iv)
    if g > 1:
        a //= g
        b //= g
        d //= g
    x.a, x.b, x.d = a, b, d
    return x


def iv(x):
    return x if isinstance(x, Iv) else Iv(Q(x))


class Grad:
    """f over a box: v encloses f, d[i] encloses df/dw_i (both over the box)."""
    __slots__ = ("v", "d")

    def __init__(self, v, d):
        self.v = v
        self.d = d

    def __add__(self, o):
        if isinstance(o, Grad):
            return Grad(self.v + o.v, [x + y for x, y in zip(self.d, o.d)])
        return Grad(self.v + o, self.d)

    __radd__ = __add__

    def __neg__(self):
        return Grad(-self.v, [-x for x in self.d])

    def __sub__(self, o):
        if isinstance(o, Grad):
            return Grad(self.v - o.v, [x - y for x, y in zip(self.d, o.d)])
        return Grad(self.v - o, self.d)

    def __rsub__(self, o):
        return Grad(o - self.v, [-x for x in self.d])

    def __mul__(self, o):
        if isinstance(o, Grad):
            return Grad(self.v * o.v, [self.v * y + o.v * x for x, y in zip(self.d, o.d)])
        if not o:
            zero = Iv(Q(0))
            return Grad(zero, [zero] * len(self.d))
        return Grad(self.v * o, [x * o for x in self.d])

    __rmul__ = __mul__
