"""Rules skew.*: Theorem 2 made constructive (docs/skew-certificate.md), re-derived."""
from fractions import Fraction as Q
from math import gcd
from form import fail, rational, rational_list, integer, boolean
import exact as X


# ---- polynomials in (w_1..w_n, tau) with coefficients in Q[beta] ----------------------------
# A dict {exponent tuple: beta polynomial (normalized, nonzero)}.

def m_add(a, b):
    out = dict(a)
    for e, c in b.items():
        s = X.add(out.get(e, []), c)
        if s:
            out[e] = s
        else:
            out.pop(e, None)
    return out


def m_mul(a, b):
    out = {}
    for ea, ca in a.items():
        for eb, cb in b.items():
            e = tuple(x + y for x, y in zip(ea, eb))
            s = X.add(out.get(e, []), X.mul(ca, cb))
            if s:
                out[e] = s
            else:
                out.pop(e, None)
    return out


def m_scale(a, c):
    return {e: X.mul(v, c) for e, v in a.items() if X.mul(v, c)}


def m_diff(a, k):
    out = {}
    for e, c in a.items():
        if e[k]:
            e2 = list(e)
            e2[k] -= 1
            out = m_add(out, {tuple(e2): X.scale(c, Q(e[k]))})
    return out


def m_var(nv, k, power=1):
    e = [0] * nv
    e[k] = power
    return {tuple(e): [Q(1)]}


def m_const(nv, c):
    return {tuple([0] * nv): c} if X.norm(c) else {}


def parse_terms(v, nv, what):
    if not isinstance(v, list):
        fail(f"{what} is not a list of terms")
    out = {}
    for t in v:
        if not isinstance(t, dict) or set(t) != {"exponents", "beta_coefficients"}:
            fail(f"{what}: a term is not {{exponents, beta_coefficients}}")
        e = t["exponents"]
        if not isinstance(e, list) or len(e) != nv:
            fail(f"{what}: a term's exponents are not {nv} integers")
        e = tuple(integer(x, "exponent") for x in e)
        if any(x < 0 for x in e):
            fail(f"{what}: a negative exponent")
        c = X.norm(rational_list(t["beta_coefficients"], "beta_coefficients"))
        if not c:
            fail(f"{what}: a zero coefficient")
        if e in out:
            fail(f"{what}: the monomial {list(e)} appears twice")
        out[e] = c
    return out


def field_of(spec, q, m):
    """u and the field (w_1'..w_n', tau') of docs/skew-certificate.md, in the metric D."""
    n = spec["n"]
    nv = n + 1
    A, b, D = spec["A"], spec["b"], spec["D"]
    beta = [Q(0), Q(1)]
    bdw = {}
    for i in range(n):
        bdw = m_add(bdw, m_scale(m_var(nv, i), [b[i] * D[i]]))
    u = m_mul(m_scale(bdw, [Q(0), Q(-1)]), m_var(nv, n, m))
    field = []
    tq_u = m_mul(m_var(nv, n, q), u)
    for i in range(n):
        lin = {}
        for j in range(n):
            lin = m_add(lin, m_scale(m_var(nv, j), [A[i][j]]))
        inner = m_add(m_const(nv, [b[i]]), m_scale(m_mul(m_var(nv, i), bdw), [Q(-1)]))
        field.append(m_add(lin, m_mul(tq_u, inner)))
    field.append(m_mul(m_scale(m_mul(bdw, bdw), X.scale(beta, Q(1, q))),
                       m_var(nv, n, q + 1 + m)))
    return u, field


def lie(P, field):
    out = {}
    for k, fk in enumerate(field):
        out = m_add(out, m_mul(m_diff(P, k), fk))
    return out


# ---- rules ----------------------------------------------------------------------------------

def check_spec(ctx, fact):
    d = fact.data
    # In an LTI log the spec cites lti_reduction (the golden logs do), but pbound check accepts
    # a spec that does not, so this checker does not require it either.
    n, p = d["n"], d["p"]
    if n < 1 or p < 0:
        fail("n >= 1 and p >= 0 are required")
    if len(d["A"]) != n or any(len(r) != n for r in d["A"]) or len(d["b"]) != n:
        fail("A must be n x n and b of n entries")
    if len(d["R"]) != p + 1 or any(r <= 0 for r in d["R"]):
        fail("R must have p + 1 entries, all > 0")
    if d["alpha"] < Q(1, 2):
        fail("alpha must be >= 1/2")
    if "beta" in d and d["beta"] <= 0:
        fail("beta must be > 0")
    if "metric" in d and (len(d["metric"]) != n or any(x <= 0 for x in d["metric"])):
        fail("the metric must have n positive entries")
    check_metric_from_reduction(ctx, d)
    d["D"] = d.get("metric", [Q(1)] * n)
    ctx.spec = d


def check_metric_from_reduction(ctx, d):
    """A metric only after an LTI prefix: the reduction (lti_reduction) that fixes it."""
    reduced = ctx.facts.get("lti_reduction")
    if "metric" in d and (reduced is None or reduced.rule != "lti.reduction"):
        fail("a metric is given only after an LTI prefix (lti_reduction)")


def spec_of(ctx, fact):
    return ctx.cited(fact, "spec", "skew.spec").data


def check_skew_symmetry(ctx, fact):
    s = spec_of(ctx, fact)
    A, D, n = s["A"], s["D"], s["n"]
    for i in range(n):
        for j in range(n):
            if D[i] * A[i][j] + D[j] * A[j][i] != 0:
                fail(f"A'D + DA is not 0 at ({i + 1}, {j + 1})")


def check_controllability(ctx, fact):
    s = spec_of(ctx, fact)
    r = X.rank(X.kalman(s["A"], s["b"]))
    if r != s["n"] or fact.data["rank"] != s["n"]:
        fail(f"the Kalman matrix has rank {r}, the log says {fact.data['rank']}, n = {s['n']}")


def check_exponents(alpha, q, m):
    """2 alpha - 1 = m/q in lowest terms, within the format's range."""
    gamma = 2 * alpha - 1
    if q < 1 or m < 0 or gcd(q, m) != 1 or Q(m, q) != gamma:
        fail(f"2 alpha - 1 = {gamma} is not m/q = {m}/{q} in lowest terms")
    if gamma > 64 or q > 1024:
        fail("m/q <= 64 and q <= 1024 are required")


def check_field(ctx, fact):
    d = fact.data
    s = spec_of(ctx, fact)
    ctx.cited(fact, "skew_symmetry", "skew.skew_symmetry")
    q, m = d["q"], d["m"]
    check_exponents(s["alpha"], q, m)
    nv = s["n"] + 1
    u, field = field_of(s, q, m)
    if parse_terms(d["u"], nv, "u") != u:
        fail("u is not -beta (b'Dw) tau^m")
    fl = d["field"]
    if not isinstance(fl, list) or len(fl) != nv:
        fail("the field does not have n + 1 components")
    for k in range(nv):
        if parse_terms(fl[k], nv, f"field[{k}]") != field[k]:
            fail(f"field component {k + 1} differs from the checker's")
    d["q_m"] = (q, m)
    d["u_poly"], d["field_poly"] = u, field


def check_lie(ctx, fact):
    d = fact.data
    hf = ctx.cited(fact, "hemisphere_field", "skew.field").data
    order = d["order"]
    if not 0 <= order <= ctx.spec["p"]:
        fail("order is not in 0..p")
    nv = ctx.spec["n"] + 1
    terms = parse_terms(d["terms"], nv, "terms")
    if order == 0:
        mine = hf["u_poly"]
    else:
        prev = ctx.cited(fact, f"U[{order - 1}]", "skew.lie").data
        if prev["order"] != order - 1:
            fail("the cited U is of another order")
        mine = lie(prev["poly"], hf["field_poly"])
    if terms != mine:
        fail(f"terms differ from the checker's {'u' if order == 0 else 'Lie derivative'}")
    d["poly"] = mine


def _weighted_degree(e, q):
    return q * sum(e[:-1]) + e[-1]


def lift(P, q, D):
    """P (rational coefficients, {exponents: Fraction}) lifted by |w|_D^2 + tau^(2q) = 1 to its
    top weighted degree in each class mod 2q."""
    nv = len(D) + 1
    sphere = {}
    for i in range(nv - 1):
        e = [0] * nv
        e[i] = 2
        sphere[tuple(e)] = [D[i]]
    e = [0] * nv
    e[-1] = 2 * q
    sphere = m_add(sphere, {tuple(e): [Q(1)]})
    top = {}
    for e in P:
        dg = _weighted_degree(e, q)
        top[dg % (2 * q)] = max(top.get(dg % (2 * q), dg), dg)
    out = {}
    for e, c in P.items():
        dg = _weighted_degree(e, q)
        r = (top[dg % (2 * q)] - dg) // (2 * q)
        term = {e: [c]}
        for _ in range(r):
            term = m_mul(term, sphere)
        out = m_add(out, term)
    return {e: c[0] for e, c in out.items()}


def monomial_sup_power(e, q, D):
    a, c = e[:-1], e[-1]
    N = q * sum(a) + c
    if N == 0:
        return Q(1)
    v = Q(1)
    for ai, Di in zip(a, D):
        if ai:
            v *= Q(q * ai, N) ** (q * ai) * Di ** (-q * ai)
    if c:
        v *= Q(c, N) ** c
    return v


def check_m(ctx, fact):
    d = fact.data
    order = d["order"]
    if not 1 <= order <= ctx.spec["p"]:
        fail("order is not in 1..p")
    U = ctx.cited(fact, f"U[{order}]", "skew.lie").data
    hf = ctx.cited(fact, "hemisphere_field", "skew.field").data
    if U["order"] != order:
        fail("the cited U is of another order")
    q = hf["q_m"][0]
    D = ctx.spec["D"]
    parts = {}
    for e, c in U["poly"].items():
        for k, ck in enumerate(c):
            if ck:
                parts.setdefault(k, {})[e] = ck
    entries = d["per_beta_power"]
    if not isinstance(entries, list):
        fail("per_beta_power is not a list")
    seen = {}
    for ent in entries:
        if not isinstance(ent, dict) or set(ent) != {"beta_power", "bound", "method", "terms"}:
            fail("a per_beta_power entry is not {beta_power, bound, method, terms}")
        k = integer(ent["beta_power"], "beta_power")
        if k in seen:
            fail(f"beta^{k} appears twice")
        if k not in parts:
            fail(f"U^({order}) has no beta^{k} part")
        method = ent["method"]
        if method == "monomial":
            poly = parts[k]
        elif method == "homogenized":
            poly = lift(parts[k], q, D)
        else:
            fail(f"unknown method {method!r}")
        if not isinstance(ent["terms"], list):
            fail("terms is not a list")
        got = {}
        order_seen = []
        total = Q(0)
        for t in ent["terms"]:
            keys = {"coefficient", "exact", "exponents", "root", "sup_power", "sup_upper"}
            if not isinstance(t, dict) or set(t) != keys:
                fail("a monomial term is not {coefficient, exact, exponents, root, sup_power, sup_upper}")
            e = t["exponents"]
            if not isinstance(e, list) or len(e) != len(D) + 1:
                fail("a monomial's exponents have the wrong length")
            e = tuple(integer(x, "exponent") for x in e)
            if any(x < 0 for x in e) or e in got:
                fail("a monomial's exponents are negative or repeated")
            coef = rational(t["coefficient"], "coefficient")
            got[e] = coef
            order_seen.append(e)
            if integer(t["root"], "root") != 2 * q:
                fail("root is not 2q")
            sp = rational(t["sup_power"], "sup_power")
            if sp != monomial_sup_power(e, q, D):
                fail(f"sup_power of {list(e)} is {sp}, the weighted AM-GM gives "
                     f"{monomial_sup_power(e, q, D)}")
            su = rational(t["sup_upper"], "sup_upper")
            ex = boolean(t["exact"], "exact")
            if su < 0 or su ** (2 * q) < sp or (ex and su ** (2 * q) != sp):
                fail(f"sup_upper of {list(e)} is not an upper 2q-th root of sup_power")
            total += abs(coef) * su
        if got != {e: c for e, c in poly.items() if c}:
            fail(f"the terms of beta^{k} are not the {method} polynomial")
        # pbound check wants the monomials in increasing lexicographic order of exponents
        # (found by experiment; the document does not say).
        if order_seen != sorted(order_seen):
            fail(f"the monomials of beta^{k} are not in increasing order of exponents")
        if rational(ent["bound"], "bound") != total:
            fail(f"bound of beta^{k} is not sum |coefficient| sup_upper")
        seen[k] = total
    if set(seen) != set(parts):
        fail("not every power of beta is present")
    mine = [Q(0)] * (max(seen) + 1 if seen else 0)
    for k, v in seen.items():
        mine[k] = v
    if X.norm(d["beta_coefficients"]) != X.norm(mine):
        fail("beta_coefficients are not the bounds")
    d["M"] = X.norm(mine)


def check_amplitude(ctx, fact):
    d = fact.data
    s = spec_of(ctx, fact)
    hf = ctx.cited(fact, "hemisphere_field", "skew.field").data
    q, m = hf["q_m"]
    gamma = Q(m, q)
    bD2 = sum((Di * bi * bi for Di, bi in zip(s["D"], s["b"])), Q(0))
    power = bD2 ** q * gamma ** m / (1 + gamma) ** (q + m)
    if d["c0_power"] != power:
        fail(f"c0_power = {d['c0_power']} where |b|_D^(2q) gamma^m / (1 + gamma)^(q+m) = {power}")
    if d["root"] != 2 * q:
        fail("root is not 2q")
    up = d["c0_upper"]
    if up < 0 or up ** (2 * q) < power or (d["exact"] and up ** (2 * q) != power):
        fail("c0_upper is not an upper 2q-th root of c0_power")
    d["q"] = q


def order_polynomial(ctx, fact, j):
    """M_j(beta) - R_j, or c0^(2q) beta^(2q) - R_0^(2q) for j = 0; and the fact it uses."""
    R = ctx.spec["R"][j]
    if j == 0:
        a = ctx.cited(fact, "amplitude", "skew.amplitude").data
        q = a["q"]
        return X.norm([-R ** (2 * q)] + [Q(0)] * (2 * q - 1) + [a["c0_power"]]), a
    Mj = ctx.cited(fact, f"M[{j}]", "skew.M").data
    return X.sub(Mj["M"], [R]), Mj


def holds_at(ctx, fact, j, beta):
    g, _ = order_polynomial(ctx, fact, j)
    return X.ev(g, beta) <= 0


def check_beta_root(ctx, fact):
    d = fact.data
    spec_of(ctx, fact)
    j = d["order"]
    if not 0 <= j <= ctx.spec["p"]:
        fail("order is not in 0..p")
    g, _ = order_polynomial(ctx, fact, j)
    if X.norm(d["polynomial"]) != g:
        fail("polynomial is not M_j(beta) - R_j (or c0^(2q) beta^(2q) - R_0^(2q))")
    if not g or g[0] >= 0 or any(c < 0 for c in g[1:]):
        fail("the polynomial is not negative at 0 with nonnegative coefficients above")
    lo, hi = d["isolating_interval"]
    if lo <= 0 or not X.isolates_one_root(g, lo, hi):
        fail("the interval is not positive or does not isolate one root")


def check_beta_max(ctx, fact):
    d = fact.data
    spec_of(ctx, fact)
    p = ctx.spec["p"]
    roots = {}
    for j in range(p + 1):
        br = ctx.cited(fact, f"beta_root[{j}]", "skew.beta_root").data
        if br["order"] != j:
            fail("a cited beta_root is of another order")
        order_polynomial(ctx, fact, j)
        roots[j] = (X.norm(br["polynomial"]), br["isolating_interval"])
    b = d["binding_order"]
    if not 0 <= b <= p:
        fail("binding_order is not in 0..p")
    g, (lo, hi) = roots[b]
    if X.norm(d["polynomial"]) != g or d["isolating_interval"] != (lo, hi):
        fail("polynomial and interval are not beta_root[binding_order]'s")
    low = d["lower"]
    if low <= 0:
        fail("lower is not > 0")
    for j in range(p + 1):
        if not holds_at(ctx, fact, j, low):
            fail(f"order {j} does not hold at beta = lower")
    for j in range(p + 1):
        if j == b:
            continue
        # M_j - R_j increases in beta: its root is above b's iff it is negative at b's root.
        s = X.sign_at_root(roots[j][0], g, lo, hi)
        if s > 0 or (s == 0 and j < b):
            fail(f"order {j}'s root is not above the binding one (or equal with a larger order)")
    if hi - low > Q(1, 10 ** 12) * low:
        fail("lower is not within 10^-12 of the root")


def check_verdict(ctx, fact):
    d = fact.data
    s = spec_of(ctx, fact)
    j = d["order"]
    if not 0 <= j <= s["p"]:
        fail("order is not in 0..p")
    beta = d["beta"]
    if beta <= 0:
        fail("beta is not > 0")
    if j == 0:
        a = ctx.cited(fact, "amplitude", "skew.amplitude").data
        v = a["c0_upper"] * beta
        holds = a["c0_power"] * beta ** (2 * a["q"]) <= s["R"][0] ** (2 * a["q"])
    else:
        Mj = ctx.cited(fact, f"M[{j}]", "skew.M").data
        v = X.ev(Mj["M"], beta)
        holds = v <= d["R"]
    if d["value"] != v:
        fail(f"value = {d['value']} where it is {v}")
    if d["R"] != s["R"][j]:
        fail("R is not R_order")
    if d["holds"] != holds:
        fail("holds is not the exact decision")


def beta_used(ctx):
    if "beta" in ctx.spec:
        return ctx.spec["beta"]
    bm = ctx.by_rule("skew.beta_max")
    return bm[0].data["lower"] if bm else None


def end_of_log(ctx):
    if not ctx.by_rule("skew.controllability"):
        fail("a skew log holds a skew.controllability fact")
    if len(ctx.by_rule("skew.beta_max")) != 1:
        fail("a skew log holds exactly one skew.beta_max")
    beta = beta_used(ctx)
    verdicts = ctx.by_rule("skew.verdict")
    for j in range(ctx.spec["p"] + 1):
        mine = [v for v in verdicts if v.data["order"] == j]
        if len(mine) != 1 or mine[0].data["beta"] != beta:
            fail(f"not exactly one skew.verdict of order {j}, at the beta used ({beta})")


CHECKS = {
    "skew.spec": check_spec, "skew.skew_symmetry": check_skew_symmetry,
    "skew.controllability": check_controllability, "skew.field": check_field,
    "skew.lie": check_lie, "skew.M": check_m, "skew.amplitude": check_amplitude,
    "skew.beta_root": check_beta_root, "skew.beta_max": check_beta_max,
    "skew.verdict": check_verdict,
}
