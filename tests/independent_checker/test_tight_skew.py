#!/usr/bin/env python3
"""The independent checker against pbound's own on tight logs of skew-symmetric systems
(rules tight.skew.*, docs/tight-bounds.md):
1. fresh honest logs (`pbound certify SPEC --tight --proof-log`): the paper's oscillator (q = 1),
   its alpha = 3/4 variant (q = 2: witnesses with an irrational tau) and an LTI plant reduced
   in a metric D = (3, 3/4), plus the oscillator in 3 shards, are accepted by both, every leaf
   confirmed; the pieces the worst leaf took are printed, and the shards' combined bounds must
   be the same exact numbers (a chain shard given with them: both refuse to combine); with a
   time budget too small for the oscillator's log this checker ends with one line and exit 2;
2. a leaf's claim set just beyond U^(j) at a rational point of the hemisphere inside its box (the
   bound's witness, a point near the leaf's centre, a point at infinity tau = 0) is provably
   false: both checkers reject the log at that leaf;
3. a leaf's claim widened (the bound unchanged) still holds, and a witness moved to a rational
   point at infinity (tau = 0, x null) with the bound's lower end updated: both accept; a true
   claim narrower than this checker's whole-box enclosure is confirmed by its bisection;
4. single-value mutations of the spec, domain, leaf, witness and bound facts (statements
   re-rendered, so that only the named defect remains) are rejected by both at the same fact.
Environment: PBOUND_BINARY, PBOUND_SOURCE_DIR. Exit non-zero on any mismatch, each printed."""
import json
import math
import os
import subprocess
import sys
import tempfile
import time
import types
from fractions import Fraction

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from form import parse_data, render  # noqa: E402
from table import RULES  # noqa: E402
import rules_tight_skew  # noqa: E402
from test_tight import SOURCE, PBOUND, CHECKER, q_text, just_below, read_facts, write_facts  # noqa: E402

Q = Fraction

# (name, spec, certify options). --threads 1: the machine is shared (the log does not depend
# on it).
HONEST = [
    ("oscillator", "harmonic_oscillator.json", []),
    ("alpha_3_4", "harmonic_oscillator_alpha_three_quarters.json", ["--gap", "0.02"]),
    ("lti_metric", "lti_oscillator_rotated.json", ["--gap", "0.02"]),
]
SHARDS = ("harmonic_oscillator.json", 3)


def run_independent(*paths):
    t = time.time()
    r = subprocess.run([sys.executable, CHECKER] + list(paths), capture_output=True, text=True,
                       timeout=1800)
    out = (r.stdout + r.stderr).strip()
    fid = ""
    if r.returncode in (1, 4):
        line = next((x for x in out.splitlines() if " at " in x and ("FAILED" in x or
                                                                      "UNDECIDED" in x)), "")
        fid = line.split(" at ", 1)[1].split(": ", 1)[0] if line else "(shards)"
    return r.returncode, fid, out, time.time() - t


def run_pbound_check(*paths):
    t = time.time()
    r = subprocess.run([PBOUND, "check", "--json"] + list(paths), capture_output=True,
                       text=True, timeout=600)
    fid = ""
    if r.returncode == 1 and len(paths) == 1:
        fid = json.loads(r.stdout)["failure"]["id"]
    return r.returncode, fid, (r.stdout + r.stderr).strip(), time.time() - t


def certify(spec, options, dst):
    r = subprocess.run([PBOUND, "certify", os.path.join(SOURCE, "examples", spec), "--tight",
                        "--threads", "1", "--quiet", "--proof-log", dst] + options,
                       capture_output=True, text=True, timeout=600)
    return os.path.exists(dst), r.stdout + r.stderr


class _Ctx:
    spec = None


def problem_of(facts):
    """The parsed tight.skew.spec with the checker's own P_j (the same code the checker runs:
    the test only needs exact values of U^(j) at points it picks)."""
    raw = next(f for f in facts if f["rule"] == "tight.skew.spec")
    ctx = _Ctx()
    ctx.facts = {f["id"]: types.SimpleNamespace(rule=f["rule"]) for f in facts}  # for the metric's LTI prefix

    class F:
        data = parse_data(raw["data"], RULES["tight.skew.spec"][0])
    rules_tight_skew.check_spec(ctx, F)
    return ctx.spec


def value_at(spec, order, point):
    return sum((c * math.prod(x ** k for x, k in zip(point, e)) for e, c in
                spec["P"][order].items()), Q(0))


def on_hemisphere(spec, point):
    n, q, D = spec["n"], spec["q"], spec["D"]
    return point[n] >= 0 and sum(D[i] * point[i] ** 2 for i in range(n)) + point[n] ** (2 * q) == 1


def box_of(leaf):
    return [(Q(a), Q(b)) for a, b in zip(leaf["data"]["lo"], leaf["data"]["hi"])]


def inside(box, point):
    return all(lo <= x <= hi for (lo, hi), x in zip(box, point))


def stereographic(spec, target, bits=40):
    """q = 1: a rational point of |w|_D^2 + tau^2 = 1 near the (float) point target of it: the
    line through (0, -1) and target meets the quadric again at a rational point when its
    parameter y = w / (1 + tau) is rational (rounded here to a multiple of 2^-bits)."""
    n, D = spec["n"], spec["D"]
    y = [Q(round(target[i] / (1 + target[n]) * 2 ** bits), 2 ** bits) for i in range(n)]
    s = sum(D[i] * y[i] ** 2 for i in range(n))
    return [2 * yi / (1 + s) for yi in y] + [(1 - s) / (1 + s)]


def rational_points_q2(spec, bmax=32):
    """q = 2, n = 2, D = I: rational points (x/b^2, y/b^2, a/b) of w1^2 + w2^2 + tau^4 = 1, from
    x^2 + y^2 = b^4 - a^4 (the doc: they exist for n >= 2 but need a construction)."""
    assert spec["n"] == 2 and spec["q"] == 2 and spec["D"] == [1, 1]
    out = set()
    for b in range(1, bmax + 1):
        for a in range(0, b + 1):
            N = b ** 4 - a ** 4
            for x in range(0, math.isqrt(N) + 1):
                y = math.isqrt(N - x * x)
                if y * y == N - x * x and math.gcd(math.gcd(a, b), math.gcd(x, y)) >= 1:
                    for sx in (1, -1):
                        for sy in (1, -1):
                            out.add((Q(sx * x, b * b), Q(sy * y, b * b), Q(a, b)))
    return sorted(out)


def leaves_of(facts, order):
    return [i for i, f in enumerate(facts) if f["rule"] == "tight.skew.leaf"
            and f["data"]["order"] == order]


def beyond(f, v):
    """The leaf's enclosure with the end on v's side moved just inside v (so |U^(j)| at the point
    exceeds the claim), or None when that empties the interval."""
    lo, hi = (Q(x) for x in f["data"]["enclosure"])
    if v >= 0:
        new = just_below(v)
        return None if new < lo else [q_text(lo), q_text(new)]
    new = -just_below(-v)
    return None if new > hi else [q_text(new), q_text(hi)]


def false_claims(facts, spec):
    """(description, leaf index, new enclosure, point): claims provably false at a rational point
    of the hemisphere in the leaf's box."""
    out = []
    n, q = spec["n"], spec["q"]

    def add(what, i, point):
        assert on_hemisphere(spec, point) and inside(box_of(facts[i]), point)
        enc = beyond(facts[i], value_at(spec, facts[i]["data"]["order"], point))
        if enc is not None:
            out.append((what, i, enc, point))
            return True
        return False

    def leaf_at(order, point):
        return next((i for i in leaves_of(facts, order) if inside(box_of(facts[i]), point)), None)

    if q == 1:
        # The bound's witness of order 1 (a rational point, where |U'| is largest) ...
        wit = next(f for f in facts if f["rule"] == "tight.skew.witness"
                   and f["data"]["order"] == 1)
        point = [Q(x) for x in wit["data"]["point"]]
        i = leaf_at(1, point)
        if i is not None:
            add("the order-1 witness (|U'| at its max)", i, point)
        # ... a rational point near the centre of a leaf of order 0 that meets the hemisphere ...
        def near_centre(order):
            for i in leaves_of(facts, order):
                f = facts[i]
                if f["data"].get("empty"):
                    continue
                c = [float((a + b) / 2) for a, b in box_of(f)]
                norm = math.sqrt(sum(float(spec["D"][k]) * c[k] ** 2 for k in range(n))
                                 + c[n] ** 2)
                point = stereographic(spec, [x / norm for x in c])
                if inside(box_of(f), point) and add(f"a point near the centre of a leaf of "
                                                    f"order {order}", i, point):
                    return

        near_centre(0)
        # ... and a point at infinity (tau = 0) where one is rational (D = I; in the metric
        # (3, 3/4) there is none: 3 a^2 + 3/4 b^2 = 1 has no rational solution), else a point
        # near the centre of a leaf of order 1.
        if spec["D"] == [1] * n and n == 2:
            for point in ([Q(3, 5), Q(4, 5), Q(0)], [Q(-4, 5), Q(3, 5), Q(0)]):
                i = leaf_at(1, point)
                if i is not None and add("a point at infinity (tau = 0)", i, point):
                    break
        else:
            near_centre(1)
    else:
        points = [list(p) for p in rational_points_q2(spec)]
        for order in (1, 0):
            best = max(points, key=lambda p: abs(value_at(spec, order, p)))
            i = leaf_at(order, best)
            if i is not None:
                add(f"the rational point with the largest |U^({order})|", i, best)
        inner = [p for p in points if 0 < p[2] < 1 and p[0] and p[1]]
        p = inner[len(inner) // 2]
        i = leaf_at(0, p)
        if i is not None:
            add("an interior rational point", i, p)
    return out


def widened_claim(facts):
    upper = {f["data"]["order"]: Q(f["data"]["upper"]) for f in facts
             if f["rule"] == "tight.skew.bound"}
    for i, f in enumerate(facts):
        if f["rule"] != "tight.skew.leaf" or f["data"].get("empty"):
            continue
        lo, hi = (Q(x) for x in f["data"]["enclosure"])
        room = upper[f["data"]["order"]] - max(abs(lo), abs(hi))
        if room > 0:
            return i, [q_text(lo - room / 2), q_text(hi + room / 2)]
    return None


def _bump(q):
    f = Q(q) + Q(1, 7)
    return q_text(f)


def _restate(fact):
    fact["statement"] = render(RULES[fact["rule"]][1], fact["data"])


def mutations(name, facts):
    """(description, fact index, change): each must be rejected by both at that fact."""
    def find(rule, pred=lambda f: True):
        return next(i for i, f in enumerate(facts) if f["rule"] == rule and pred(f))

    spec, dom = find("tight.skew.spec"), find("tight.skew.domain")
    wit1 = find("tight.skew.witness", lambda f: f["data"]["order"] == 1)
    bound0 = find("tight.skew.bound", lambda f: f["data"]["order"] == 0)
    bound1 = find("tight.skew.bound", lambda f: f["data"]["order"] == 1)
    nonempty = [i for i, f in enumerate(facts) if f["rule"] == "tight.skew.leaf"
                and not f["data"].get("empty")]

    def set_field(key, value, restate=False):
        def change(f):
            f["data"][key] = value
            if restate:
                _restate(f)
        return change

    def spec_not_skew(f):
        f["data"]["A"][0][1] = _bump(f["data"]["A"][0][1])

    def spec_metric(f):
        f["data"]["metric"] = ["2", "1"]

    def domain_asymmetric(f):
        f["data"]["domain_hi"][0] = _bump(f["data"]["domain_hi"][0])

    def domain_tau(f):
        f["data"]["domain_hi"][-1] = "2"
        f["data"]["domain_lo"][-1] = "0"

    def claim_empty(f):
        f["data"]["empty"] = True
        f["data"]["enclosure"] = ["0", "0"]

    def value_bump(f):
        f["data"]["value"] = _bump(f["data"]["value"])

    def point_moved(f):
        f["data"]["point"][0] = _bump(f["data"]["point"][0])

    def lower_above(f):
        # Above |U'| at the state: not provable (the value itself is about 1.086).
        f["data"]["lower"] = q_text(Q(f["data"]["lower"]) * (1 + Q(1, 10 ** 6)))

    def tau_misses(f):
        f["data"]["tau"] = [f["data"]["tau"][0], f["data"]["tau"][0]]

    def status_flip(f):
        f["data"]["status"] = "UNDECIDED"
        _restate(f)

    def upper_bump(f):
        f["data"]["upper"] = _bump(f["data"]["upper"])
        _restate(f)

    def lower_bump(f):
        f["data"]["lower"] = q_text(Q(f["data"]["lower"]) / 2)
        _restate(f)

    def r_bump(f):
        f["data"]["R"] = _bump(f["data"]["R"])
        _restate(f)

    def tree_moved(f):
        t = f["data"]["tree"]
        k = next(k for k, node in enumerate(t) if isinstance(node, list))
        d, a = t[k]
        t[k] = [d, q_text(Q(a) + Q(1, 2 ** 20))]

    cases = [
        ("the spec's A not skew-symmetric", spec, spec_not_skew),
        ("the spec's q (alpha = 1/2 or 3/4 needs q = 1 or 2)", spec,
         set_field("q", 3)),
        ("a metric in which A is not skew-symmetric", spec, spec_metric),
        ("the domain not symmetric in w_1", dom, domain_asymmetric),
        ("the domain's q", dom, set_field("q", 5)),
        ("a box that meets the hemisphere claimed empty", nonempty[len(nonempty) // 2],
         claim_empty),
        ("the bound's status", bound0, status_flip),
        ("the bound's upper end", bound1, upper_bump),
        ("the bound's lower end", bound1, lower_bump),
        ("the bound's R", bound0, r_bump),
        ("a split point of the tree", bound1, tree_moved),
    ]
    if name == "lti_metric":
        cases[1] = ("the domain's tau range", dom, domain_tau)
    if facts[wit1]["data"]["point"] is not None:
        cases += [("the witness's value", wit1, value_bump),
                  ("the witness's point off the hemisphere", wit1, point_moved)]
    else:
        cases += [("the witness's lower bound above |U'|", wit1, lower_above),
                  ("the witness's tau interval missing the root", wit1, tau_misses)]
    return cases


def at_infinity(tmp, header, facts, spec, mismatches):
    """The order-1 witness moved to the rational point (-1, 0, 0) at infinity (tau = 0, x null,
    U' tends to -7/4 along the ray), the bound's lower end updated: both accept."""
    mutated = json.loads(json.dumps(facts))
    wit = next(f for f in mutated if f["rule"] == "tight.skew.witness" and f["data"]["order"] == 1)
    bound = next(f for f in mutated if f["rule"] == "tight.skew.bound" and f["data"]["order"] == 1)
    point = [Q(-1), Q(0), Q(0)]
    v = value_at(spec, 1, point)
    wit["data"].update({"point": [q_text(x) for x in point], "x": None, "value": q_text(v)})
    bound["data"]["lower"] = q_text(abs(v))
    _restate(bound)
    dst = os.path.join(tmp, "at_infinity.jsonl")
    write_facts(dst, header, mutated)
    mine, theirs = run_independent(dst), run_pbound_check(dst)
    print(f"oscillator: witness at infinity (-1, 0, 0), U' -> {v}: independent exit {mine[0]}, "
          f"pbound check exit {theirs[0]}")
    if mine[0] != 0 or theirs[0] != 0:
        mismatches.append(f"witness at infinity: both must accept\n  mine: {mine[2][-400:]}\n"
                          f"  pbound: {theirs[2][:400]}")


def narrower_true_claim(tmp, header, facts, spec, mismatches):
    """A true claim narrower than this checker's enclosure of the whole box: the hull of its
    enclosures of the 2^(n+1) halves-in-every-coordinate of the box (all of them, none dropped
    for missing H, so the claim holds on the whole box), widened by 2^-40 of its magnitude, on
    the leaf where that narrows the most. This checker must confirm it by bisection (more than
    one piece); pbound check's outcome is printed (it bisects the widest side, up to 64 pieces)."""
    import itertools
    from skew_enclosure import enclose
    far = (Q(10 ** 9), Q(-10 ** 9))  # a claim no end fits in: both ends refined
    best = None
    for i, f in enumerate(facts):
        if f["rule"] != "tight.skew.leaf" or f["data"].get("empty"):
            continue
        box, P = box_of(f), spec["P"][f["data"]["order"]]
        lo, hi, _ = enclose(P, box, far)
        parts = []
        for sel in itertools.product((0, 1), repeat=len(box)):
            half = [(a, (a + c) / 2) if t == 0 else ((a + c) / 2, c) for (a, c), t in zip(box, sel)]
            parts.append(enclose(P, half, far)[:2])
        L, H = min(x[0] for x in parts), max(x[1] for x in parts)
        if hi > lo and (best is None or (H - L) / (hi - lo) < best[0]):
            best = ((H - L) / (hi - lo), i, L, H)
    _, i, L, H = best
    eps = max(abs(L), abs(H)) / 2 ** 40
    mutated = json.loads(json.dumps(facts))
    mutated[i]["data"]["enclosure"] = [q_text(L - eps), q_text(H + eps)]
    dst = os.path.join(tmp, "narrower_true.jsonl")
    write_facts(dst, header, mutated)
    mine, theirs = run_independent(dst), run_pbound_check(dst)
    last = mine[2].splitlines()[-1]
    pieces = int(last.split("pieces per leaf: max ")[1].split(",")[0]) if "max " in last else 0
    print(f"true claim {float(best[0]):.2f} of the whole-box enclosure's width "
          f"({facts[i]['id']}): independent exit {mine[0]} ({pieces} pieces), pbound check exit "
          f"{theirs[0]}")
    if mine[0] != 0 or pieces < 2:
        mismatches.append(f"narrower true claim ({facts[i]['id']}): this checker must confirm "
                          f"it by bisection\n  mine: {mine[2][-400:]}")


def unmarked_empty_leaf(tmp, header, facts, mismatches):
    """A leaf whose box misses the hemisphere, its "empty" mark removed (claim [0, 0]): the claim
    is about the box's points of H, of which there are none, so both checkers accept it."""
    mutated = json.loads(json.dumps(facts))
    leaf = next(f for f in mutated if f["rule"] == "tight.skew.leaf" and f["data"].get("empty"))
    del leaf["data"]["empty"]
    dst = os.path.join(tmp, "empty_unmarked.jsonl")
    write_facts(dst, header, mutated)
    mine, theirs = run_independent(dst), run_pbound_check(dst)
    print(f"{leaf['id']} misses H, not marked empty, claim [0, 0]: independent exit {mine[0]}, "
          f"pbound check exit {theirs[0]}")
    if mine[0] != 0 or theirs[0] != 0:
        mismatches.append(f"unmarked empty leaf {leaf['id']}: both must accept\n  mine: "
                          f"{mine[2][-300:]}\n  pbound: {theirs[2][:300]}")


def mixed_families(tmp, skew_paths, mismatches):
    """A tight chain shard given with tight skew shards: both say they do not combine."""
    chain = os.path.join(tmp, "chain_shard.jsonl")
    ok, err = certify("triple_integrator.json", ["--shard", "1/3", "--max-boxes", "4"], chain)
    if not ok:
        mismatches.append(f"chain shard: pbound certify wrote no log: {err}")
        return
    paths = [chain] + skew_paths[1:]
    mine, theirs = run_independent(*paths), run_pbound_check(*paths)
    print(f"a chain shard with skew shards: independent exit {mine[0]} "
          f"({[x for x in mine[2].splitlines() if 'combine' in x][:1]}), pbound check exit "
          f"{theirs[0]}")
    if mine[0] != 1 or theirs[0] != 1 or "do not combine" not in mine[2]:
        mismatches.append(f"mixed families: both must refuse to combine\n  mine: "
                          f"{mine[2][-400:]}\n  pbound: {theirs[2][:400]}")


def main():
    t0 = time.time()
    mismatches = []
    worst = []
    with tempfile.TemporaryDirectory() as tmp:
        honest = {}
        for name, spec, options in HONEST:
            path = os.path.join(tmp, name + ".jsonl")
            ok, err = certify(spec, options, path)
            if not ok:
                mismatches.append(f"{spec}: pbound certify --tight wrote no log: {err}")
                continue
            mine, theirs = run_independent(path), run_pbound_check(path)
            last = mine[2].splitlines()[-1]
            print(f"honest {name} ({spec} {' '.join(options)}): independent exit {mine[0]} "
                  f"({mine[3]:.1f} s): {last}; pbound check exit {theirs[0]} ({theirs[3]:.1f} s)")
            if mine[0] != 0 or theirs[0] != 0:
                mismatches.append(f"honest {name}: independent exit {mine[0]} at {mine[1]!r}, "
                                  f"pbound check exit {theirs[0]}\n  {mine[2][:400]}")
            if "pieces per leaf: max " in last:
                worst.append(int(last.split("pieces per leaf: max ")[1].split(",")[0]))
            honest[name] = path

        # The time budget: too small a one ends the check with one line and exit 2 (no
        # verdict), an ample one changes nothing.
        if "oscillator" in honest:
            for seconds, want in (("0.001", 2), ("600", 0)):
                code, _, out, _ = run_independent("--max-seconds", seconds, honest["oscillator"])
                lines = out.splitlines()
                ok = code == want and (want == 0 or (len(lines) == 1 and "time budget" in out))
                print(f"--max-seconds {seconds}: exit {code}: {lines[-1] if lines else ''}")
                if not ok:
                    mismatches.append(f"--max-seconds {seconds}: exit {code}, want {want}\n  {out[:400]}")

        # Shards: each accepted, and the combination printed alike.
        spec, n = SHARDS
        paths = [os.path.join(tmp, f"shard{k}.jsonl") for k in range(1, n + 1)]
        if all(certify(spec, ["--shard", f"{k}/{n}"], p)[0] for k, p in enumerate(paths, 1)):
            mine, theirs = run_independent(*paths), run_pbound_check(*paths)
            mine_c = [x for x in mine[2].splitlines() if x.startswith("combined: ")]
            theirs_c = [f"combined: order {c['order']}: {c['status']}" for c in
                        json.loads(theirs[2]).get("combined", [])] if theirs[0] == 0 else []
            same = [x.split(",")[0] for x in mine_c] == theirs_c
            print(f"shards {spec} x{n}: independent exit {mine[0]}, pbound check exit "
                  f"{theirs[0]}; combined: {'; '.join(mine_c)}")
            theirs_exact = {c["order"]: (c["lower"], c["upper"]) for c in
                            json.loads(theirs[2]).get("combined", [])} if theirs[0] == 0 else {}
            mine_exact = {}
            for x in mine[2].splitlines():
                if x.startswith("combined exactly: order "):
                    j = int(x.split("order ")[1].split(":")[0])
                    lo = x.split("lower ")[1].split(",")[0]
                    up = x.split("upper ")[1].split(",")[0]
                    mine_exact[j] = (lo, up)
            if mine[0] != 0 or theirs[0] != 0 or not same or mine_exact != theirs_exact:
                mismatches.append(f"shards: independent exit {mine[0]}, pbound check exit "
                                  f"{theirs[0]}, combined {mine_exact} vs {theirs_exact}\n"
                                  f"  {mine[2][:400]}\n  {theirs[2][:400]}")
            mixed_families(tmp, paths, mismatches)
        else:
            mismatches.append("pbound certify --shard wrote no log")

        for name, path in honest.items():
            header, facts = read_facts(path)
            spec = problem_of(facts)
            cases = false_claims(facts, spec)
            want = 3
            if len(cases) < want:
                mismatches.append(f"{name}: only {len(cases)} of {want} false claims could be "
                                  f"built")
            for k, (what, i, enc, point) in enumerate(cases):
                mutated = json.loads(json.dumps(facts))
                mutated[i]["data"]["enclosure"] = enc
                dst = os.path.join(tmp, f"{name}_false{k}.jsonl")
                write_facts(dst, header, mutated)
                mine, theirs = run_independent(dst), run_pbound_check(dst)
                fid = facts[i]["id"]
                ok = mine[0] == 1 and theirs[0] == 1 and mine[1] == theirs[1] == fid
                print(f"{name}: false claim at {what} ({fid}): independent exit {mine[0]} at "
                      f"{mine[1]!r} ({mine[3]:.1f} s), pbound check exit {theirs[0]} at "
                      f"{theirs[1]!r}")
                if not ok:
                    mismatches.append(f"{name}: false claim at {what} ({fid}, point "
                                      f"{[q_text(x) for x in point]}): both must reject there"
                                      f"\n  mine: {mine[2][-400:]}\n  pbound: {theirs[2][:400]}")
            wide = widened_claim(facts)
            if wide is None:
                mismatches.append(f"{name}: no leaf claim could be widened below its bound")
            else:
                i, enc = wide
                mutated = json.loads(json.dumps(facts))
                mutated[i]["data"]["enclosure"] = enc
                dst = os.path.join(tmp, f"{name}_widened.jsonl")
                write_facts(dst, header, mutated)
                mine, theirs = run_independent(dst), run_pbound_check(dst)
                print(f"{name}: widened claim ({facts[i]['id']}): independent exit {mine[0]}, "
                      f"pbound check exit {theirs[0]}")
                if mine[0] != 0 or theirs[0] != 0:
                    mismatches.append(f"{name}: widened claim ({facts[i]['id']}): both must "
                                      f"accept\n  mine: {mine[2][-400:]}\n  pbound: "
                                      f"{theirs[2][:400]}")
            if name == "oscillator":
                at_infinity(tmp, header, facts, spec, mismatches)
                narrower_true_claim(tmp, header, facts, spec, mismatches)
                unmarked_empty_leaf(tmp, header, facts, mismatches)
            for k, (what, i, change) in enumerate(mutations(name, facts)):
                mutated = json.loads(json.dumps(facts))
                change(mutated[i])
                dst = os.path.join(tmp, f"{name}_mut{k}.jsonl")
                write_facts(dst, header, mutated)
                mine, theirs = run_independent(dst), run_pbound_check(dst)
                fid = facts[i]["id"]
                ok = mine[0] == 1 and theirs[0] == 1 and mine[1] == theirs[1] == fid
                print(f"{name}: mutation of {what}: independent exit {mine[0]} at {mine[1]!r}, "
                      f"pbound check exit {theirs[0]} at {theirs[1]!r}")
                if not ok:
                    mismatches.append(f"{name}: mutation of {what} ({fid}): both must reject "
                                      f"there\n  mine: {mine[2][-400:]}\n  pbound: "
                                      f"{theirs[2][:400]}")
    for m in mismatches:
        print("MISMATCH:", m)
    print(f"max pieces a leaf of an honest log needed: {max(worst, default=0)}; "
          f"{time.time() - t0:.1f} s; {len(mismatches)} mismatches")
    return 1 if mismatches else 0


if __name__ == "__main__":
    sys.exit(main())
