"""Exact interval arithmetic: closed intervals with Fraction ends (no rounding anywhere), and
forward-mode gradients over them (a value interval and one interval partial per variable).
Both types support +, -, * with each other and with Fractions/ints, so the same jet code runs
on exact points (Fractions), intervals (the natural extension) and gradients (the mean-value
form)."""
from fractions import Fraction

Q = Fraction


class Iv:
    __slots__ = ("lo", "hi")

    def __init__(self, lo, hi=None):
        self.lo = lo
        self.hi = lo if hi is None else hi

    def __add__(self, o):
        if isinstance(o, Iv):
            return Iv(self.lo + o.lo, self.hi + o.hi)
        return Iv(self.lo + o, self.hi + o)

    __radd__ = __add__

    def __neg__(self):
        return Iv(-self.hi, -self.lo)

    def __sub__(self, o):
        if isinstance(o, Iv):
            return Iv(self.lo - o.hi, self.hi - o.lo)
        return Iv(self.lo - o, self.hi - o)

    def __rsub__(self, o):
        return Iv(o - self.hi, o - self.lo)

    def __mul__(self, o):
        if isinstance(o, Iv):
            a, b, c, d = self.lo, self.hi, o.lo, o.hi
            if a >= 0 and c >= 0:
                return Iv(a * c, b * d)
            if b <= 0 and d <= 0:
                return Iv(b * d, a * c)
            if a >= 0 and d <= 0:
                return Iv(b * c, a * d)
            if b <= 0 and c >= 0:
                return Iv(a * d, b * c)
            ps = (a * c, a * d, b * c, b * d)
            return Iv(min(ps), max(ps))
        if not o:
            return Iv(Q(0))
        if o > 0:
            return Iv(self.lo * o, self.hi * o)
        return Iv(self.hi * o, self.lo * o)

    __rmul__ = __mul__

    def hull(self, o):
        return Iv(min(self.lo, o.lo), max(self.hi, o.hi))

    def contains_zero(self):
        return self.lo <= 0 <= self.hi

    def __repr__(self):
        return f"[{float(self.lo):.17g}, {float(self.hi):.17g}]"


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
