"""Rules lti.*: the reduction of a general single-input LTI plant (docs/lti.md), re-derived."""
from fractions import Fraction as Q
from form import fail
import exact as X


def _shape(m, rows, cols, what):
    if len(m) != rows or any(len(r) != cols for r in m):
        fail(f"{what} is not {rows} x {cols}")


def check_spec(ctx, fact):
    A, b = fact.data["A"], fact.data["b"]
    n = len(b)
    if n < 1:
        fail("b must have n >= 1 entries")
    _shape(A, n, n, "A")
    ctx.lti_spec = fact.data


def imaginary_axis_roots(critical):
    """critical(s) = s^k h(s^2) (up to sign) with every root of h real and <= 0, with
    multiplicity."""
    c = X.norm(critical)
    k = 0
    while k < len(c) and c[k] == 0:
        k += 1
    rest = c[k:]
    if any(rest[i] != 0 for i in range(1, len(rest), 2)):
        return False
    h = X.norm(rest[0::2])
    if len(h) <= 1:
        return True
    for _, f in X.squarefree_factors(h).items():
        if X.count_roots_closed(f, -_cauchy(f), 0) != len(f) - 1:
            return False
    return True


def _cauchy(f):
    """A bound on the absolute value of every root of f."""
    lead = abs(f[-1])
    return 1 + max(abs(c) / lead for c in f[:-1])


def check_reduction(ctx, fact):
    d = fact.data
    spec = ctx.cited(fact, "lti_spec", "lti.spec").data
    A, b = spec["A"], spec["b"]
    n = len(b)
    chi = X.charpoly(A)
    if X.norm(d["chi"]) != chi:
        fail("chi is not det(sI - A)")
    crit, stab = X.norm(d["critical"]), X.norm(d["stable"])
    if X.mul(crit, stab) != chi:
        fail("critical * stable is not chi")
    if not X.hurwitz(stab):
        fail("stable is not Hurwitz")
    if not imaginary_axis_roots(crit):
        fail("critical has a root off the imaginary axis")
    r = len(crit) - 1
    if not 1 <= r <= n:
        fail("deg critical is not in 1..n")
    Pi, A2, B2, T, M, F, g = d["Pi"], d["A2"], d["B2"], d["T"], d["M"], d["F"], d["g"]
    _shape(Pi, r, n, "Pi")
    _shape(A2, r, r, "A2")
    _shape(T, r, r, "T")
    _shape(M, r, n, "M")
    _shape(F, r, r, "F")
    if len(B2) != r or len(g) != r:
        fail("B2 and g must have r entries")
    if X.mat_mul(Pi, A) != X.mat_mul(A2, Pi):
        fail("Pi A != A2 Pi")
    if X.mat_vec(Pi, b) != B2:
        fail("Pi b != B2")
    if X.rank(Pi) != r:
        fail("rank Pi != r")
    if X.charpoly(A2) != X.monic(crit):
        fail("chi_A2 is not critical")
    if X.rank(X.kalman(A2, B2)) != r:
        fail("(A2, B2) is not controllable")
    if X.rank(T) != r:
        fail("rank T != r")
    if X.mat_mul(T, Pi) != M:
        fail("M != T Pi")
    if X.mat_mul(F, T) != X.mat_mul(T, A2):
        fail("F T != T A2")
    if X.mat_vec(T, B2) != g:
        fail("T B2 != g")
    case = d["case"]
    if case == "integrator_chain":
        J = [[Q(int(j == i + 1)) for j in range(r)] for i in range(r)]
        if F != J or g != [Q(int(i == r - 1)) for i in range(r)]:
            fail("case integrator_chain needs F = J_r and g = e_r")
        if "D" in d:
            fail("case integrator_chain takes no D")
    elif case == "skew_symmetric":
        D = d.get("D")
        if D is None or len(D) != r or any(x <= 0 for x in D):
            fail("case skew_symmetric needs D > 0 of r entries")
        for i in range(r):
            for j in range(r):
                if D[i] * F[i][j] != -D[j] * F[j][i]:
                    fail(f"D_i F_ij != -D_j F_ji at ({i + 1}, {j + 1})")
        if len(X.gcd(crit, X.deriv(crit))) > 1:
            fail("critical is not square-free")
    else:
        fail(f"unknown case {case!r}")
    d["r"] = r
    ctx.reduction = d


def check_link(ctx, fact):
    red = ctx.cited(fact, "lti_reduction", "lti.reduction").data
    spec_id = {"tight": "tight.spec", "tight.skew": "tight.skew.spec"}.get(ctx.family, "spec")
    spec = ctx.cited(fact, spec_id, ("chain.spec", "skew.spec", "tight.spec", "tight.skew.spec"))
    if red["case"] == "integrator_chain":
        if spec.rule not in ("chain.spec", "tight.spec") or spec.data["n"] != red["r"]:
            fail("case integrator_chain needs a chain spec of length r")
    else:
        s = spec.data
        if spec.rule not in ("skew.spec", "tight.skew.spec") or s["A"] != red["F"] or s["b"] != red["g"] \
                or s["D"] != red["D"]:
            fail("case skew_symmetric needs the skew spec (F, g) in the metric D")


def chain_gains(ctx):
    """Theorem 1's k_i (rows) and a_i at the recursion's lambda, from the checked facts."""
    import rules_chain
    spec = ctx.spec
    n = spec["n"]
    lam = rules_chain.lambda_used(ctx)
    if lam is None:
        fail("the chain log has no lambda (neither the spec's nor lambda_min's)")
    sig = {}
    for i in range(1, n + 1):
        f = ctx.facts.get(f"sigma{i}")
        if f is None or f.rule != "chain.saturation":
            fail(f"the chain log has no sigma{i}")
        sig[i] = f.data
    return rules_chain.theorem1_gains(n, lam, spec["R"][0], spec["mu_max"], sig)


def check_feedback(ctx, fact):
    d = fact.data
    red = ctx.cited(fact, "lti_reduction", "lti.reduction").data
    ctx.cited(fact, "lti_link", "lti.link")
    if d["case"] != red["case"]:
        fail("case is not the reduction's")
    M = red["M"]
    if red["case"] == "integrator_chain":
        if set(d) != {"case", "k", "a"}:
            fail("case integrator_chain has exactly the fields case, k, a")
        # A tight spec states its gains, checked against Theorem 1's at tight.spec.
        k, a = (ctx.spec["k"], ctx.spec["a"]) if ctx.family == "tight" else chain_gains(ctx)
        mine = X.mat_mul(k, M)
        if d["k"] != mine:
            fail("k is not the chain's gains times M")
        if d["a"] != a:
            fail("a is not the chain's")
    else:
        if set(d) != {"case", "beta", "alpha", "form"}:
            fail("case skew_symmetric has exactly the fields case, beta, alpha, form")
        import rules_skew
        beta = rules_skew.beta_used(ctx)
        if d["beta"] != beta:
            fail("beta is not the spec's (else beta_max's lower)")
        if d["alpha"] != ctx.spec["alpha"]:
            fail("alpha is not the spec's")
        Dg = [Di * gi for Di, gi in zip(red["D"], red["g"])]
        if d["form"] != X.mat_vec(X.transpose(M), Dg):
            fail("form is not M' D g")


def end_of_log(ctx):
    if not ctx.by_rule("lti.link"):
        fail("an LTI log holds an lti.link")
    if not ctx.by_rule("lti.feedback"):
        fail("an LTI log holds an lti.feedback")


CHECKS = {"lti.spec": check_spec, "lti.reduction": check_reduction, "lti.link": check_link,
          "lti.feedback": check_feedback}
