"""Rules chain.*: Theorem 1 and Assertion 2 of the paper (Section 3.1), re-derived."""
from fractions import Fraction as Q
from form import fail, rational, rational_list, interval, objectv
import exact as X


# ---- saturations ----------------------------------------------------------------------------

def parse_pieces(v, what, unbounded="inf"):
    """A saturation's pieces on r >= 0 as (from, to, coefficients); `unbounded` is how the last
    piece's end is written: "inf" in chain.spec, None (JSON null) in tight.spec."""
    if not isinstance(v, list) or not v:
        fail(f"{what} is not a nonempty list of pieces")
    pieces = []
    for i, piece in enumerate(v):
        if not isinstance(piece, dict) or set(piece) != {"from", "to", "coefficients"}:
            fail(f"{what} piece {i} is not {{from, to, coefficients}}")
        lo = rational(piece["from"], f"{what} piece {i} from")
        hi = None if piece["to"] == unbounded else rational(piece["to"], f"{what} piece {i} to")
        pieces.append((lo, hi, X.norm(rational_list(piece["coefficients"], f"{what} piece {i}"))))
    return pieces


def check_chain_spec(ctx, fact):
    d = fact.data
    # In an LTI log the spec cites lti_reduction (the golden logs do), but pbound check accepts
    # a spec that does not, so this checker does not require it either.
    n, p = d["n"], d["p"]
    if n < 1 or p < 0:
        fail("n >= 1 and p >= 0 are required")
    if len(d["R"]) != p + 1 or any(r <= 0 for r in d["R"]):
        fail("R must have p + 1 entries, all > 0")
    if len(d["mu_max"]) != n - 1:
        fail("mu_max must have n - 1 entries")
    if "lambda" in d and d["lambda"] < 1:
        fail("lambda must be >= 1")
    sats = d["saturations"]
    if len(sats) != n:
        fail("saturations must hold n lists of pieces")
    d["pieces"] = [parse_pieces(s, f"saturations[{i}]") for i, s in enumerate(sats)]
    ctx.spec = d


def membership(pieces, p):
    """Decides that the pieces (on r >= 0) are a saturation in S(p); returns its 4-tuple, its
    breakpoints with sigma^(0..p) there, and the transition pieces."""
    if any(hi is None for _, hi, _ in pieces[:-1]) or pieces[-1][1] is not None:
        fail("only the last piece may, and must, reach infinity")
    if pieces[0][0] != 0:
        fail("the first piece does not start at 0")
    for i in range(len(pieces) - 1):
        if pieces[i][1] <= pieces[i][0]:
            fail(f"piece {i} is empty or reversed")
        if pieces[i][1] != pieces[i + 1][0]:
            fail(f"pieces {i} and {i + 1} are not contiguous")
    first = pieces[0][2]
    if len(first) != 2 or first[0] != 0 or first[1] <= 0:
        fail("the first piece is not alpha r with alpha > 0")
    alpha = first[1]
    last = pieces[-1][2]
    if len(last) != 1 or last[0] <= 0:
        fail("the last piece is not a positive constant")
    smax = last[0]
    breakpoints = []
    for i in range(len(pieces) - 1):
        r = pieces[i][1]
        left = [X.ev(X.deriv(pieces[i][2], k), r) for k in range(p + 1)]
        right = [X.ev(X.deriv(pieces[i + 1][2], k), r) for k in range(p + 1)]
        if left != right:
            fail(f"sigma is not C^{p} at the breakpoint {r}")
        breakpoints.append((r, left))
    lin_end = 0
    while lin_end < len(pieces) and pieces[lin_end][2] == [0, alpha]:
        lin_end += 1
    const_start = len(pieces) - 1
    while const_start > 0 and pieces[const_start - 1][2] == [smax]:
        const_start -= 1
    L = pieces[lin_end - 1][1]
    S = pieces[const_start][0]
    transition = pieces[lin_end:const_start]
    for lo, hi, c in transition:
        if not X.positive_on(c, lo, hi):
            fail(f"sigma is not > 0 on the piece [{lo}, {hi}]")
        if not X.nonneg_on(X.sub([smax], c), lo, hi):
            fail(f"sigma exceeds sigma_max on the piece [{lo}, {hi}]")
    return {"sigma_max": smax, "L": L, "S": S, "alpha": alpha, "breakpoints": breakpoints,
            "transition": transition}


def check_saturation(ctx, fact):
    d = fact.data
    spec = ctx.cited(fact, "spec", "chain.spec").data
    level, p = d["level"], spec["p"]
    if not 1 <= level <= spec["n"]:
        fail(f"level {level} is not in 1..n")
    pieces = spec["pieces"][level - 1]
    m = membership(pieces, p)
    smax, L, S, alpha = m["sigma_max"], m["L"], m["S"], m["alpha"]
    breakpoints, transition = m["breakpoints"], m["transition"]
    for name, mine in (("sigma_max", smax), ("L", L), ("S", S), ("alpha", alpha)):
        if d[name] != mine:
            fail(f"{name} = {d[name]} where the saturation's is {mine}")
    bps = d["breakpoints"]
    if len(bps) != len(breakpoints):
        fail("breakpoints do not list every breakpoint")
    for b, (r, ders) in zip(bps, breakpoints):
        if not isinstance(b, dict) or set(b) != {"r", "derivatives"}:
            fail("a breakpoint is not {r, derivatives}")
        if rational(b["r"], "breakpoint r") != r or \
                rational_list(b["derivatives"], "breakpoint derivatives") != ders:
            fail(f"breakpoint {r} or its derivatives 0..p differ")
    tps = d["transition_pieces"]
    if len(tps) != len(transition):
        fail("transition_pieces do not list the pieces in between")
    for t, (lo, hi, _) in zip(tps, transition):
        if not isinstance(t, dict) or set(t) != {"from", "to"}:
            fail("a transition piece is not {from, to}")
        if rational(t["from"], "from") != lo or rational(t["to"], "to") != hi:
            fail("transition_pieces differ from the pieces in between")
    d["pieces"] = pieces
    d["smax"] = smax


# ---- extrema: both sides --------------------------------------------------------------------

def clip(pieces, T):
    out = []
    for lo, hi, c in pieces:
        if lo > T:
            break
        out.append((lo, T if hi is None or hi > T else hi, c))
    return out


def parse_witness(w):
    w = objectv(w, "witness")
    kind = w.get("kind")
    if kind == "rational" and set(w) == {"kind", "r"}:
        return ("rational", rational(w["r"], "witness r"))
    if kind == "algebraic" and set(w) == {"kind", "polynomial", "isolating_interval"}:
        g = X.norm(rational_list(w["polynomial"], "witness polynomial"))
        lo, hi = interval(w["isolating_interval"], "witness isolating_interval")
        if not X.isolates_one_root(g, lo, hi):
            fail("the witness interval does not isolate one root of its polynomial")
        return ("algebraic", g, lo, hi)
    if kind == "infinity" and set(w) == {"kind"}:
        return ("infinity",)
    fail("the witness is not {kind: rational | algebraic | infinity} with its fields")


def locate(witness, pieces):
    """The piece holding the witness point, and the point refined so that its interval sits in
    that piece: returns (piece_poly, point) with point ("rational", r) or ("algebraic", g, lo, hi)."""
    if witness[0] == "rational":
        r = witness[1]
        for lo, hi, c in pieces:
            if lo <= r and (hi is None or r <= hi):
                return c, witness
        fail(f"the witness {r} is outside the domain")
    _, g, lo, hi = witness
    gs = X.squarefree_part(g)
    cuts = sorted({b for lo_, hi_, _ in pieces for b in (lo_, hi_) if b is not None})
    for _ in range(10000):
        inner = [b for b in cuts if lo < b < hi]
        if not inner:
            break
        b = inner[0]
        if X.ev(gs, b) == 0:
            return locate(("rational", b), pieces)
        if X.sgn(X.ev(gs, lo)) != X.sgn(X.ev(gs, b)) and X.ev(gs, lo) != 0:
            hi = b
        elif X.ev(gs, lo) == 0:
            return locate(("rational", lo), pieces)
        else:
            lo = b
    for plo, phi, c in pieces:
        if plo <= lo and (phi is None or hi <= phi):
            return c, ("algebraic", gs, lo, hi)
    fail("the witness root is outside the domain")


def sign_at(h, point):
    if point[0] == "rational":
        return X.sgn(X.ev(h, point[1]))
    _, g, lo, hi = point
    return X.sign_at_root(h, g, lo, hi)


def check_scaled(d, scale):
    if d["scale"] != scale:
        fail(f"scale = {d['scale']} where it is {scale}")
    if d["value"] != scale * d["extremum"]:
        fail("value is not scale times extremum")
    lo, hi = d["extremum_enclosure"]
    if d["enclosure"] != (scale * lo, scale * hi):
        fail("enclosure is not scale times extremum_enclosure")
    return lo, hi


def check_abs_max(d, pieces, fn, scale):
    """max |fn(piece)| over the pieces: both sides, with fn mapping a piece's polynomial."""
    lo, hi = check_scaled(d, scale)
    for plo, phi, c in pieces:
        f = fn(c)
        if not X.nonneg_on(X.sub([hi], f), plo, phi) or not X.nonneg_on(X.add([hi], f), plo, phi):
            fail(f"the function exceeds {hi} in absolute value on [{plo}, {phi}]")
    if d["extremum"] < hi:
        fail("value is below the enclosure's upper end")
    w = parse_witness(d["witness"])
    if w[0] == "infinity":
        c = pieces[-1][2]
        if pieces[-1][1] is not None or len(c) > 1:
            fail("a witness at infinity needs an unbounded constant last piece")
        limit = abs(X.ev(fn(c), 0))
        if limit < lo:
            fail("the witness does not reach the enclosure's lower end")
        return
    c, point = locate(w, pieces)
    f = fn(c)
    if not (sign_at(X.sub(f, [lo]), point) >= 0 or sign_at(X.add(f, [lo]), point) <= 0):
        fail("the witness does not reach the enclosure's lower end")


def check_sigma_bar(ctx, fact):
    d = fact.data
    sat = ctx.cited(fact, f"sigma{d['level']}", "chain.saturation").data
    if sat["level"] != d["level"]:
        fail("the cited saturation is of another level")
    order = d["order"]
    if not 1 <= order <= ctx.spec["p"]:
        fail(f"order {order} is not in 1..p")
    check_abs_max(d, sat["pieces"], lambda c: X.deriv(c, order), Q(1))


def check_mu_params(ctx, fact):
    d = fact.data
    spec = ctx.cited(fact, "spec", "chain.spec").data
    level, n = d["level"], spec["n"]
    if not 1 <= level <= n - 1:
        fail(f"level {level} is not in 1..n-1")
    sat = ctx.cited(fact, f"sigma{level}", "chain.saturation").data
    if d["mu_max"] != spec["mu_max"][level - 1] or d["mu_max"] <= 0:
        fail("mu_max is not the spec's mu_level^max > 0")
    L = d["mu_max"] * sat["L"] * sat["alpha"] / sat["sigma_max"]
    if d["L"] != L:
        fail(f"L = {d['L']} where mu_max L_i alpha_i / sigma_max_i = {L}")
    if d["S"] != sat["S"] * L / sat["L"]:
        fail("S is not S_i L / L_i")
    if level == n - 1:
        if not d["mu_max"] < Q(1, 2):
            fail("mu_{n-1}^max < 1/2 fails")
    else:
        nxt = ctx.cited(fact, f"mu{level + 1}", "chain.mu_params").data
        if not d["mu_max"] < nxt["L"] / 2:
            fail("mu_i^max < L_mu_{i+1} / 2 fails")


def check_mu_bar(ctx, fact):
    d = fact.data
    level, order = d["level"], d["order"]
    mu = ctx.cited(fact, f"mu{level}", "chain.mu_params").data
    sat = ctx.cited(fact, f"sigma{level}", "chain.saturation").data
    sb = ctx.cited(fact, f"sigma{level}.bar{order}", "chain.sigma_bar").data
    if sb["level"] != level or sb["order"] != order:
        fail("the cited sigma-bar is of another level or order")
    v = mu["mu_max"] / sat["sigma_max"] * (sat["L"] / mu["L"]) ** order * sb["value"]
    if d["value"] != v:
        fail(f"value = {d['value']} where it is {v}")


def check_b_mu(ctx, fact):
    d = fact.data
    level = d["level"]
    mu = ctx.cited(fact, f"mu{level}", "chain.mu_params").data
    sat = ctx.cited(fact, f"sigma{level}", "chain.saturation").data
    prev = ctx.cited(fact, f"mu{level - 1}", "chain.mu_params").data["mu_max"] if level > 1 else Q(0)
    T = (mu["S"] + 2 * prev) * sat["L"] / mu["L"]
    if d["T"] != T:
        fail(f"T = {d['T']} where it is {T}")
    alpha = sat["alpha"]
    check_abs_max(d, clip(sat["pieces"], T), lambda c: X.sub([0, alpha], c),
                  mu["mu_max"] / sat["sigma_max"])


def sigma_n(ctx, fact):
    n = ctx.spec["n"]
    return ctx.cited(fact, f"sigma{n}", "chain.saturation").data


def check_alpha_tilde(ctx, fact):
    spec = ctx.cited(fact, "spec", "chain.spec").data
    s = sigma_n(ctx, fact)
    v = spec["R"][0] * s["L"] * s["alpha"] / s["sigma_max"]
    if fact.data["value"] != v:
        fail(f"value = {fact.data['value']} where it is {v}")


def check_mu_tilde(ctx, fact):
    d = fact.data
    spec = ctx.cited(fact, "spec", "chain.spec").data
    s = sigma_n(ctx, fact)
    sb = ctx.cited(fact, f"sigma{spec['n']}.bar{d['order']}", "chain.sigma_bar").data
    if sb["order"] != d["order"]:
        fail("the cited sigma-bar is of another order")
    v = spec["R"][0] * sb["value"] * s["L"] ** d["order"] / s["sigma_max"]
    if d["value"] != v:
        fail(f"value = {d['value']} where it is {v}")


def _ratio_witness(d, pieces, alpha, domain_hi, compare):
    """The witness of a min or max of sigma(r)/r: compare(sigma - bound r) must hold at it."""
    w = parse_witness(d["witness"])
    lo, hi = d["extremum_enclosure"]
    bound = hi if compare == "le" else lo
    if w[0] == "infinity":
        if domain_hi is not None or not (compare == "ge" and 0 >= bound):
            fail("the witness at infinity does not reach the enclosure")
        return
    if w[0] == "rational" and w[1] == 0:
        ok = alpha <= bound if compare == "le" else alpha >= bound
        if not ok:
            fail("the witness r = 0 (sigma'(0)) does not reach the enclosure")
        return
    if w[0] == "rational" and w[1] < 0:
        fail("the witness is negative")
    if w[0] == "algebraic" and w[2] < 0:
        fail("the witness interval is not in r >= 0")
    c, point = locate(w, pieces if domain_hi is None else clip(pieces, domain_hi))
    s = sign_at(X.sub(c, [0, bound]), point)
    if (compare == "le" and s > 0) or (compare == "ge" and s < 0):
        fail("the witness does not reach the enclosure")


def check_b_under(ctx, fact):
    d = fact.data
    spec = ctx.cited(fact, "spec", "chain.spec").data
    if spec["n"] < 2:
        fail("b_under needs n >= 2")
    s = sigma_n(ctx, fact)
    T = s["S"] + 2 * spec["mu_max"][-1] * s["L"]
    if d["T"] != T:
        fail(f"T = {d['T']} where it is {T}")
    lo, hi = check_scaled(d, Q(1))
    for plo, phi, c in clip(s["pieces"], T):
        if not X.nonneg_on(X.sub(c, [0, lo]), plo, phi):
            fail(f"sigma_n(r) < {lo} r on [{plo}, {phi}]")
    if d["value"] > lo:
        fail("value is above the enclosure's lower end")
    _ratio_witness(d, s["pieces"], s["alpha"], T, "le")


def check_b_over(ctx, fact):
    d = fact.data
    if ctx.spec["n"] < 2:
        fail("b_over needs n >= 2")
    s = sigma_n(ctx, fact)
    lo, hi = check_scaled(d, Q(1))
    for plo, phi, c in s["pieces"]:
        if not X.nonneg_on(X.sub([0, hi], c), plo, phi):
            fail(f"sigma_n(r) > {hi} r on [{plo}, {phi}]")
    if d["value"] < hi:
        fail("value is below the enclosure's upper end")
    _ratio_witness(d, s["pieces"], s["alpha"], None, "ge")


def check_delta(ctx, fact):
    bu = ctx.cited(fact, "b_under", "chain.b_under").data["value"]
    bo = ctx.cited(fact, "b_over", "chain.b_over").data["value"]
    spec = ctx.cited(fact, "spec", "chain.spec").data
    s = sigma_n(ctx, fact)
    v = (bo - bu) * s["L"] * spec["R"][0] / s["sigma_max"]
    if fact.data["value"] != v:
        fail(f"value = {fact.data['value']} where it is {v}")


def _same_poly(d, mine, what):
    if X.norm(d["s_coefficients"]) != X.norm(mine):
        fail(f"{what}: s_coefficients {[str(c) for c in d['s_coefficients']]} where the checker "
             f"derives {[str(c) for c in mine]}")


def check_y(ctx, fact):
    d = fact.data
    n, p = ctx.spec["n"], ctx.spec["p"]
    i, j = d["level"], d["order"]
    if not (1 <= i <= n and 1 <= j <= p):
        fail("level or order out of range")
    if j == 1:
        spec = ctx.cited(fact, "spec", "chain.spec").data
        if i == n:
            mine = [spec["R"][0]]
        else:
            delta = ctx.cited(fact, "Delta", "chain.Delta").data["value"]
            at = ctx.cited(fact, "alpha_tilde", "chain.alpha_tilde").data["value"]
            s = sigma_n(ctx, fact)
            mun1 = ctx.cited(fact, f"mu{n - 1}", "chain.mu_params").data["mu_max"]
            bsum = sum((ctx.cited(fact, f"b_mu{l}", "chain.b_mu").data["value"]
                        for l in range(i + 1, n)), Q(0))
            mine = [delta * s["S"] / s["L"],
                    2 * delta * mun1 + at * (spec["mu_max"][i - 1] + bsum)]
    else:
        at = ctx.cited(fact, "alpha_tilde", "chain.alpha_tilde").data["value"]
        acc = []
        for b in range(i + 1, n + 1):
            acc = X.add(acc, ctx.cited(fact, f"Y[{b},{j - 1}]", "chain.Y").data["s_coefficients"])
        P = ctx.cited(fact, f"P[{j - 1}]", "chain.P").data["s_coefficients"]
        mine = X.add(X.mul([0, at], acc), P)
    _same_poly(d, mine, f"Y[{i},{j}]")


def check_z(ctx, fact):
    d = fact.data
    i, j = d["level"], d["order"]
    if not (1 <= i <= ctx.spec["n"] and 1 <= j <= ctx.spec["p"]):
        fail("level or order out of range")
    y = ctx.cited(fact, f"Y[{i},{j}]", "chain.Y").data["s_coefficients"]
    mine = X.norm(y)
    if i >= 2:
        zs = [X.norm(ctx.cited(fact, f"Z[{i - 1},{a}]", "chain.Z").data["s_coefficients"])
              for a in range(1, j + 1)]
        for a in range(1, j + 1):
            mb = ctx.cited(fact, f"mu{i - 1}.bar{a}", "chain.mu_bar").data["value"]
            B = X.bell(j, a, zs, X.mul, X.add, [Q(1)], [])
            mine = X.add(mine, X.scale(B, mb))
    _same_poly(d, mine, f"Z[{i},{j}]")


def check_g(ctx, fact):
    d = fact.data
    n = ctx.spec["n"]
    q, j = d["q"], d["order"]
    if not (1 <= j <= ctx.spec["p"] and 1 <= q <= j):
        fail("q or order out of range")
    zs = [X.norm(ctx.cited(fact, f"Z[{n},{k}]", "chain.Z").data["s_coefficients"])
          for k in range(1, j - q + 2)]
    _same_poly(d, X.bell(j, q, zs, X.mul, X.add, [Q(1)], []), f"G[{q},{j}]")


def check_p(ctx, fact):
    d = fact.data
    j = d["order"]
    if not 1 <= j <= ctx.spec["p"]:
        fail("order out of range")
    mine = []
    for q in range(1, j + 1):
        G = ctx.cited(fact, f"G[{q},{j}]", "chain.G").data["s_coefficients"]
        mt = ctx.cited(fact, f"mu_tilde{q}", "chain.mu_tilde").data["value"]
        mine = X.add(mine, X.mul(X.scale(G, mt), [0] * q + [1]))
    _same_poly(d, mine, f"P[{j}]")


def check_amplitude(ctx, fact):
    spec = ctx.cited(fact, "spec", "chain.spec").data
    sigma_n(ctx, fact)
    if fact.data["R0"] != spec["R"][0]:
        fail("R0 is not the spec's R_0")


def bound_of(spec, j):
    return min(spec["R"][1:]) if spec["against_min_R"] else spec["R"][j]


def lambda_poly(P, R):
    """lambda^d (P(1/lambda) - R), d = deg P."""
    P = X.norm(P)
    d = max(len(P) - 1, 0)
    coeffs = [Q(0)] * (d + 1)
    for i, c in enumerate(P):
        coeffs[d - i] += c
    coeffs[d] -= R
    return X.norm(coeffs)


def check_lambda_min(ctx, fact):
    d = fact.data
    spec = ctx.cited(fact, "spec", "chain.spec").data
    p = spec["p"]
    Ps = {}
    for j in range(1, p + 1):
        P = X.norm(ctx.cited(fact, f"P[{j}]", "chain.P").data["s_coefficients"])
        if (P and P[0] != 0) or any(c < 0 for c in P):
            fail(f"P_{j} does not have P(0) = 0 and nonnegative coefficients")
        Ps[j] = P
    up = d["upper"]
    if up < 1:
        fail("upper < 1")
    for j in range(1, p + 1):
        if X.ev(Ps[j], 1 / up) > bound_of(spec, j):
            fail(f"order {j} does not hold at lambda = upper")
    b = d["binding_order"]
    if d["is_one"]:
        if b != 0 or up != 1:
            fail("is_one needs binding order 0 and upper = 1")
        if "polynomial_in_lambda" in d or "isolating_interval" in d:
            fail("is_one takes no polynomial or interval")
        return
    if not 1 <= b <= p:
        fail("binding_order is not in 1..p")
    if "polynomial_in_lambda" not in d or "isolating_interval" not in d:
        fail("a binding order >= 1 needs polynomial_in_lambda and isolating_interval")
    g = lambda_poly(Ps[b], bound_of(spec, b))
    if X.norm(d["polynomial_in_lambda"]) != g:
        fail("polynomial_in_lambda is not lambda^d (P_b(1/lambda) - R_b)")
    lo, hi = d["isolating_interval"]
    if lo < 1 or not X.isolates_one_root(g, lo, hi):
        fail("isolating_interval is not within [1, inf) isolating one root")
    if up - lo > Q(1, 10 ** 12) * up:
        fail("upper is not within 10^-12 of the root")
    for j in range(1, p + 1):
        if j == b or not Ps[j]:
            continue
        # P_j(1/lambda) - R_j decreases in lambda: its root is below the binding one iff it is
        # negative there.
        s = X.sign_at_root(lambda_poly(Ps[j], bound_of(spec, j)), g, lo, hi)
        if s > 0 or (s == 0 and j < b):
            fail(f"order {j}'s threshold is not below the binding root (or equal with a larger order)")


def check_verdict(ctx, fact):
    d = fact.data
    spec = ctx.cited(fact, "spec", "chain.spec").data
    j = d["order"]
    if not 1 <= j <= spec["p"]:
        fail("order out of range")
    P = ctx.cited(fact, f"P[{j}]", "chain.P").data["s_coefficients"]
    if d["lambda"] < 1:
        fail("lambda < 1")
    v = X.ev(X.norm(P), 1 / d["lambda"])
    if d["value"] != v:
        fail(f"value = {d['value']} where P_{j}(1/lambda) = {v}")
    if d["R"] != bound_of(spec, j):
        fail("R is not R_order")
    if d["holds"] != (v <= d["R"]):
        fail("holds is not (value <= R)")


def theorem1_gains(n, lam, R0, mu_max, sig):
    """Theorem 1's k_i (rows) and a_i at lambda, from R_0, mu^max and the saturations'
    4-tuples sig[i] (i = 1..n, dicts with sigma_max, L, alpha)."""
    Lmu = {n: lam}
    for i in range(1, n):
        Lmu[i] = mu_max[i - 1] * sig[i]["L"] * sig[i]["alpha"] / sig[i]["sigma_max"]
    at = R0 * sig[n]["L"] * sig[n]["alpha"] / sig[n]["sigma_max"]
    c = at / lam
    # Rows of H from eq. (S1): h_n = e_n; h_i'J = c sum_{l>i} h_l'; h_i'e_n = 1.
    h = {n: [Q(int(k == n - 1)) for k in range(n)]}
    for i in range(n - 1, 0, -1):
        acc = [sum((h[l][k] for l in range(i + 1, n + 1)), Q(0)) for k in range(n)]
        if c * acc[0] != 0:
            fail("eq. (S1) has no solution for H")
        h[i] = [c * acc[k + 1] for k in range(n - 1)] + [Q(1)]
    k = [[sig[i]["L"] / Lmu[i] * x for x in h[i]] for i in range(1, n + 1)]
    a = [sig[i + 1]["L"] * mu_max[i - 1] / (Lmu[i + 1] * sig[i]["sigma_max"])
         for i in range(1, n)] + [R0 / sig[n]["sigma_max"]]
    return k, a


def lambda_used(ctx):
    if "lambda" in ctx.spec:
        return ctx.spec["lambda"]
    lm = ctx.by_rule("chain.lambda_min")
    return lm[0].data["upper"] if lm else None


def end_of_log(ctx):
    # Theorem 1's hypotheses, whether or not a bound cites them (with p = 0 no bound cites mu_i).
    n = ctx.spec["n"]
    for rule, name, last in (("chain.saturation", "sigma", n), ("chain.mu_params", "mu", n - 1)):
        for i in range(1, last + 1):
            f = ctx.facts.get(f"{name}{i}")
            if f is None or f.rule != rule or f.data["level"] != i:
                fail(f"a chain log holds a {rule} fact {name}{i} of level {i}")
    if len(ctx.by_rule("chain.lambda_min")) != 1:
        fail("a chain log holds exactly one chain.lambda_min")
    if not ctx.by_rule("chain.amplitude"):
        fail("a chain log holds a chain.amplitude")
    lam = lambda_used(ctx)
    verdicts = ctx.by_rule("chain.verdict")
    for j in range(1, ctx.spec["p"] + 1):
        mine = [v for v in verdicts if v.data["order"] == j]
        if len(mine) != 1 or mine[0].data["lambda"] != lam:
            fail(f"not exactly one chain.verdict of order {j}, at the lambda used ({lam})")


CHECKS = {
    "chain.spec": check_chain_spec, "chain.saturation": check_saturation,
    "chain.sigma_bar": check_sigma_bar, "chain.mu_params": check_mu_params,
    "chain.mu_bar": check_mu_bar, "chain.b_mu": check_b_mu,
    "chain.alpha_tilde": check_alpha_tilde, "chain.mu_tilde": check_mu_tilde,
    "chain.b_under": check_b_under, "chain.b_over": check_b_over, "chain.Delta": check_delta,
    "chain.Y": check_y, "chain.Z": check_z, "chain.G": check_g, "chain.P": check_p,
    "chain.amplitude": check_amplitude, "chain.lambda_min": check_lambda_min,
    "chain.verdict": check_verdict,
}
