"""This checker's own enclosure of U^(j) over a box of saturation arguments, and the bisection
that confirms a leaf's claim, proves it false, or gives up at a cap.

The enclosure over a box B (all arithmetic exact, Fraction ends):
* the natural extension N: the jets run on intervals;
* the mean-value form at the midpoint c, U(c) + sum_i G_i (B_i - c_i), U(c) exact and G the
  gradient enclosure from the jets on forward-mode gradients (which also give N);
* for an end that does not fit in the claim: coordinates whose G_i excludes 0 are pinned to the
  face where that end is reached (U is monotone in them over the box), the gradient recomputed
  over the face, until no more pin; the end is then the mean-value form's over that face (the
  exact value at a vertex when every coordinate is pinned).
Every U(c) computed is an exact value at a point of the box: one outside the claim refutes it."""
import heapq
from fractions import Fraction

from interval import Iv, Grad

Q = Fraction
CAP = 2 ** 12  # pieces per leaf beyond which a leaf is left undecided


class Refuted(Exception):
    def __init__(self, point, value):
        super().__init__(f"U^(j) = {float(value):.17g} at the point {[str(x) for x in point]} "
                         f"of the box, outside the claim")
        self.point, self.value = point, value


def _grad_over(loop, j, box):
    n = len(box)
    seeds = [Grad(Iv(lo, hi), [Iv(Q(int(i == m))) for m in range(n)])
             for i, (lo, hi) in enumerate(box)]
    return loop.U(seeds, j)


def _mean_value(loop, j, box, g, claim):
    c = [(lo + hi) / 2 for lo, hi in box]
    fc = loop.U(c, j)
    if not claim[0] <= fc <= claim[1]:
        raise Refuted(c, fc)
    acc = Iv(fc)
    for (lo, hi), gi, ci in zip(box, g.d, c):
        if lo != hi:
            acc = acc + gi * Iv(lo - ci, hi - ci)
    return Iv(max(acc.lo, g.v.lo), min(acc.hi, g.v.hi))


def _face_end(loop, j, box, g, upper, claim):
    """The upper (or lower) end of U over the box from its monotone faces."""
    face = list(box)
    best = None
    for _ in range(len(box) + 1):
        pinned = False
        for i, ((lo, hi), gi) in enumerate(zip(face, g.d)):
            if lo == hi or gi.contains_zero():
                continue
            up = gi.lo > 0
            end = hi if up == upper else lo
            face[i] = (end, end)
            pinned = True
        if not pinned:
            break
        g = _grad_over(loop, j, face)
        e = _mean_value(loop, j, face, g, claim)
        best = e.hi if upper else e.lo
        if all(lo == hi for lo, hi in face):
            break
    return best


def enclose(loop, j, box, claim):
    """An interval holding U^(j) over the box; ends that fit in the claim are not refined."""
    g = _grad_over(loop, j, box)
    enc = _mean_value(loop, j, box, g, claim)
    lo, hi = enc.lo, enc.hi
    if hi > claim[1]:
        e = _face_end(loop, j, box, g, True, claim)
        if e is not None:
            hi = min(hi, e)
    if lo < claim[0]:
        e = _face_end(loop, j, box, g, False, claim)
        if e is not None:
            lo = max(lo, e)
    return Iv(lo, hi)


def _widest(loop, j, b):
    return max(range(len(b)), key=lambda i: b[i][1] - b[i][0])


def _largest_smear(loop, j, b):
    """The coordinate with the largest |dU/dw_i| width_i over the box (its share of the
    mean-value form's width)."""
    g = _grad_over(loop, j, b)
    return max(range(len(b)), key=lambda i: max(-g.d[i].lo, g.d[i].hi) * (b[i][1] - b[i][0]))


SPLITS = {"widest": _widest, "smear": _largest_smear}


def confirm_leaf(loop, j, box, claim, cap=CAP, split="widest"):
    """("ok", pieces) when the enclosures of a partition of the box into pieces (bisected at the
    midpoint of the side the split rule picks, the worst-fitting piece first) all lie in the
    claim; ("refuted", point, value) when an exact value at a point of the box lies outside it;
    ("undecided", pieces) at the cap."""
    choose = SPLITS[split]
    heap = [(Q(0), 0, tuple(box))]
    count = 1
    accepted = 0
    while heap:
        _, _, b = heapq.heappop(heap)
        try:
            enc = enclose(loop, j, b, claim)
        except Refuted as r:
            return ("refuted", r.point, r.value)
        if claim[0] <= enc.lo and enc.hi <= claim[1]:
            accepted += 1
            continue
        if accepted + len(heap) + 2 > cap:
            return ("undecided", accepted + len(heap) + 1)
        excess = max(enc.hi - claim[1], claim[0] - enc.lo)
        k = choose(loop, j, b)
        lo, hi = b[k]
        if lo == hi:
            return ("undecided", accepted + len(heap) + 1)
        mid = (lo + hi) / 2
        for part in ((lo, mid), (mid, hi)):
            child = list(b)
            child[k] = part
            heapq.heappush(heap, (-excess, count, tuple(child)))
            count += 1
    return ("ok", accepted)
