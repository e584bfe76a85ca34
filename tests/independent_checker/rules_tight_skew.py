"""Rules tight.skew.* (skew-symmetric systems, Theorem 2's feedback at a given beta): the sup of
|U^(j)| over all states is the max of |P_j| over the closed hemisphere
H = {|w|_D^2 + tau^(2q) = 1, 0 <= tau <= 1}, bounded by a bisection tree of boxes of (w, tau)
whose leaves claim enclosures of P_j (docs/tight-bounds.md, docs/proof-format.md). No polynomial
is read from the log: the field and P_j = L^j u come from the spec (rules_skew.field_of, lie),
and every leaf is re-enclosed with this checker's own exact method (skew_enclosure.py)."""
from fractions import Fraction as Q

from form import fail, integer
import exact as X
import rules_skew
import rules_tight
from skew_enclosure import confirm_leaf, misses, univariate_range, CAP

WITNESS_HALVINGS = 512


def check_spec(ctx, fact):
    d = fact.data
    if d["system"] != "skew_symmetric":
        fail(f"system {d['system']!r} is not skew_symmetric")
    n, p = d["n"], d["p"]
    if n < 1 or p < 0:
        fail("n >= 1 and p >= 0 are required")
    A, b = d["A"], d["b"]
    if len(A) != n or any(len(r) != n for r in A) or len(b) != n:
        fail("A must be n x n and b of n entries")
    if len(d["R"]) != p + 1 or any(r <= 0 for r in d["R"]):
        fail("R must have p + 1 entries (orders 0..p), all > 0")
    if d["alpha"] < Q(1, 2):
        fail("alpha must be >= 1/2")
    if d["beta"] <= 0:
        fail("beta must be > 0")
    if "metric" in d and (len(d["metric"]) != n or any(x <= 0 for x in d["metric"])):
        fail("the metric must have n positive entries")
    rules_skew.check_metric_from_reduction(ctx, d)
    D = d.get("metric", [Q(1)] * n)
    for i in range(n):
        for j in range(n):
            if D[i] * A[i][j] != -D[j] * A[j][i]:
                fail(f"A is not skew-symmetric in the metric: D_i A_ij != -D_j A_ji at "
                     f"({i + 1}, {j + 1})")
    if X.rank(X.kalman(A, b)) != n:
        fail("(A, b) is not controllable: the Kalman matrix has rank below n")
    q, m = d["q"], d["m"]
    rules_skew.check_exponents(d["alpha"], q, m)
    d["D"] = D
    # The hemisphere field and U^(0..p) as polynomials in (w, tau) over Q[beta], then at beta.
    u, field = rules_skew.field_of(d, q, m)
    polys = [u]
    for _ in range(p):
        polys.append(rules_skew.lie(polys[-1], field))
    beta = d["beta"]
    d["P"] = [{e: X.ev(c, beta) for e, c in P.items() if X.ev(c, beta)} for P in polys]
    ctx.spec = d


def _spec(ctx, fact):
    return ctx.cited(fact, "tight.skew.spec", "tight.skew.spec").data


def check_domain(ctx, fact):
    d = fact.data
    spec = _spec(ctx, fact)
    n = spec["n"]
    if d["reduction"] != "skew.hemisphere":
        fail(f"reduction {d['reduction']!r} is not skew.hemisphere")
    if d["q"] != spec["q"]:
        fail(f"q = {d['q']} where the spec's is {spec['q']}")
    dlo, dhi, lo, hi = (rules_tight.vector(d, f, n + 1) for f in ("domain_lo", "domain_hi", "lo", "hi"))
    for i in range(n):
        c = dhi[i]
        if dlo[i] != -c or c <= 0:
            fail(f"the domain is not [-c, c] with c > 0 in w_{i + 1}")
        if c * c * spec["D"][i] < 1:
            fail(f"c_{i + 1}^2 D_{i + 1} < 1: the domain misses points of the hemisphere")
    if dlo[n] != 0 or dhi[n] != 1:
        fail("the domain is not [0, 1] in tau")
    for i in range(n + 1):
        if not (dlo[i] <= lo[i] < hi[i] <= dhi[i]):
            fail(f"coordinate {i}: domain_lo <= lo < hi <= domain_hi fails")
    rules_tight.check_slab(d, lo, hi, dlo, dhi)
    ctx.domain = d


def check_leaf(ctx, fact):
    d = fact.data
    spec = _spec(ctx, fact)
    n = spec["n"]
    order = d["order"]
    if not 0 <= order <= spec["p"]:
        fail("order is not in 0..p")
    lo, hi = rules_tight.vector(d, "lo", n + 1), rules_tight.vector(d, "hi", n + 1)
    if any(a > b for a, b in zip(lo, hi)):
        fail("lo > hi in some coordinate")
    box = list(zip(lo, hi))
    D, q = spec["D"], spec["q"]
    if d.get("empty"):
        # The rule: a leaf claimed empty misses H (exact test) and records no narrowed box.
        if "narrowed_lo" in d or "narrowed_hi" in d:
            fail("a leaf claimed empty records no narrowed box")
        if not misses(box, D, q):
            fail("claimed empty, but the box meets the hemisphere")
        ctx.leaf_pieces[fact.id] = 1
        return
    if "narrowed_lo" in d or "narrowed_hi" in d:
        # The claim is judged on the narrower box the leaf records, once each slab that box cuts
        # off the leaf's box is shown to hold no point of H (exact test on the closed slab).
        if "narrowed_lo" not in d or "narrowed_hi" not in d:
            fail("narrowed_lo and narrowed_hi come together")
        a, b = rules_tight.vector(d, "narrowed_lo", n + 1), rules_tight.vector(d, "narrowed_hi", n + 1)
        for i in range(n + 1):
            if not lo[i] <= a[i] <= b[i] <= hi[i]:
                fail(f"coordinate {i}: the narrowed box is not inside the leaf's box")
            below = [box[k] if k != i else (lo[i], a[i]) for k in range(n + 1)]
            above = [box[k] if k != i else (b[i], hi[i]) for k in range(n + 1)]
            if a[i] != lo[i] and not misses(below, D, q):
                fail(f"coordinate {i}: the part of the box below the narrowed box meets the hemisphere")
            if b[i] != hi[i] and not misses(above, D, q):
                fail(f"coordinate {i}: the part of the box above the narrowed box meets the hemisphere")
        box = list(zip(a, b))
    # The claim must hold at every point of H in the box (pieces that miss H are confirmed by
    # the same exact test).
    result = confirm_leaf(spec["P"][order], box, d["enclosure"], D, q)
    if result[0] == "refuted":
        _, point, (vlo, vhi) = result
        fail(f"U^({order}) at the point {point} of the hemisphere in the box is in "
             f"[{vlo}, {vhi}] ~ {float(vlo):.17g}, outside the claimed enclosure")
    ctx.leaf_pieces[fact.id] = result[1]
    if result[0] == "undecided":
        ctx.undecided.append(fact.id)


def _witness_poly(P, x, q):
    """Q(t) = P(x t^q, t) as {power of t: coefficient}."""
    out = {}
    for e, c in P.items():
        v = c
        for xi, a in zip(x, e[:-1]):
            if a:
                v *= xi ** a
        if v:
            k = q * sum(e[:-1]) + e[-1]
            out[k] = out.get(k, 0) + v
    return {k: v for k, v in out.items() if v}


def check_witness(ctx, fact):
    d = fact.data
    spec = _spec(ctx, fact)
    n, q, D = spec["n"], spec["q"], spec["D"]
    order = d["order"]
    if not 0 <= order <= spec["p"]:
        fail("order is not in 0..p")
    P = spec["P"][order]
    if d["point"] is not None:
        if "tau" in d or "lower" in d:
            fail("a witness at a rational point has no tau and no lower")
        if "value" not in d:
            fail("a witness at a rational point states its value")
        pt = rules_tight.vector(d, "point", n + 1)
        w, tau = pt[:n], pt[n]
        if not 0 <= tau <= 1:
            fail("tau is not in [0, 1]")
        if sum((Di * wi * wi for Di, wi in zip(D, w)), Q(0)) + tau ** (2 * q) != 1:
            fail("the point is not on the hemisphere |w|_D^2 + tau^(2q) = 1")
        v = sum((c * _monomial(pt, e) for e, c in P.items()), Q(0))
        if d["value"] != v:
            fail(f"value = {d['value']} where U^({order}) at the point is {v}")
        if tau == 0:
            if d["x"] is not None:
                fail("x must be null at tau = 0 (a point at infinity)")
        else:
            if d["x"] is None or d["x"] != [wi / tau ** q for wi in w]:
                fail("x is not w / tau^q")
        d["abs"] = abs(v)
        d["span"] = (pt, pt)
        return
    if "value" in d:
        fail("a witness without a point states no value (it states a lower bound)")
    if d["x"] is None or "tau" not in d or "lower" not in d:
        fail("a witness without a point states its state x, an interval tau and a lower bound")
    x = rules_tight.vector(d, "x", n)
    tl, th = d["tau"]
    low = d["lower"]
    G = 1 + sum((Di * xi * xi for Di, xi in zip(D, x)), Q(0))
    if not (0 < tl <= th <= 1):
        fail("0 < t_lo <= t_hi <= 1 fails")
    if not (G * tl ** (2 * q) - 1 <= 0 <= G * th ** (2 * q) - 1):
        fail("the tau interval does not hold the root of (1 + |x|_D^2) t^(2q) - 1")
    if low < 0:
        fail("lower is negative")
    W = _witness_poly(P, x, q)
    a, b = tl, th
    proven = low == 0
    for _ in range(WITNESS_HALVINGS + 1):
        if proven:
            break
        lo, hi = univariate_range(W, a, b)
        if lo >= low or hi <= -low:
            proven = True
            break
        mid = (a + b) / 2
        s = G * mid ** (2 * q) - 1
        if s == 0:
            v = univariate_range(W, mid, mid)[0]
            proven = abs(v) >= low
            break
        if s < 0:
            a = mid
        else:
            b = mid
    if not proven:
        fail(f"|U^({order})| >= lower = {low} at the state x is not proven by "
             f"{WITNESS_HALVINGS} halvings of the tau interval")
    d["abs"] = low
    d["span"] = ([xi * tl ** q for xi in x] + [tl], [xi * th ** q for xi in x] + [th])


def _monomial(pt, e):
    v = Q(1)
    for x, k in zip(pt, e):
        if k:
            v *= x ** k
    return v


def check_bound(ctx, fact):
    d = fact.data
    spec = ctx.spec
    dom = ctx.cited(fact, "tight.skew.domain", "tight.skew.domain").data
    order = d["order"]
    if not 0 <= order <= spec["p"]:
        fail("order is not in 0..p")
    boxes, mirror = rules_tight._replay(d["tree"], dom["lo"], dom["hi"])
    if mirror:
        fail('a skew log has no mirror leaf "M"')
    upper = rules_tight.leaves_upper(ctx, fact, "tight.skew.leaf", order, boxes)
    wit = [rules_tight.the_witness(ctx, fact, "tight.skew.witness", order)]
    # The witness bounds the max over this log's box from below only if it lies in it (for a
    # tau interval: the box spanned by (x t^q, t) at its two ends).
    s0, s1 = wit[0].data["span"]
    for a, u, v, b in zip(dom["lo"], s0, s1, dom["hi"]):
        if not (a <= min(u, v) and max(u, v) <= b):
            fail("the witness lies outside the log's box")
    rules_tight.verdict(d, upper, wit[0].data["abs"], spec["R"][order], order)


def end_of_log(ctx):
    bounds = ctx.by_rule("tight.skew.bound")
    for j in range(ctx.spec["p"] + 1):
        if sum(1 for b in bounds if b.data["order"] == j) != 1:
            fail(f"not exactly one tight.skew.bound of order {j}")


CHECKS = {"tight.skew.spec": check_spec, "tight.skew.domain": check_domain,
          "tight.skew.leaf": check_leaf, "tight.skew.witness": check_witness,
          "tight.skew.bound": check_bound}
