#!/usr/bin/env python3
"""The independent checker (its own exact enclosures, written from docs/proof-format.md and
docs/tight-bounds.md alone) against pbound's own on tight chain logs:
1. fresh honest tight logs (`pbound certify SPEC --tight --proof-log`: chains, and an LTI plant
   reduced to one) are accepted by both, every leaf confirmed (exit 0); the pieces the worst
   leaf took are printed;
2. a leaf's claimed upper end set just below U^(j) at a rational point of its box (the box's
   centre, a vertex, the mirror image of the bound's witness) is provably false: both checkers
   reject the log at that leaf;
3. a leaf's claim widened (the bound unchanged) still holds: both accept.
Environment: PBOUND_BINARY, PBOUND_SOURCE_DIR. Exit non-zero on any mismatch, each printed."""
import itertools
import json
import os
import subprocess
import sys
import tempfile
import time
from fractions import Fraction

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
SOURCE = os.environ.get("PBOUND_SOURCE_DIR", os.path.abspath(os.path.join(HERE, "..", "..")))
PBOUND = os.environ.get("PBOUND_BINARY", os.path.join(SOURCE, "build", "pbound"))
CHECKER = os.path.join(HERE, "check_recursion.py")

from form import rational  # noqa: E402
from rules_tight import _parse_sigma  # noqa: E402
from chain_loop import ChainLoop  # noqa: E402
from test_golden import run_pbound_check  # noqa: E402

# (spec, certify options): the paper's triple integrator at the default gap, the piecewise
# chain (a different sigma per level) at a coarser gap to keep the run short, and an LTI plant
# reduced to a chain (its log starts with lti.spec and lti.reduction).
HONEST = [
    ("triple_integrator.json", []),
    ("piecewise_chain.json", ["--gap", "0.05"]),
    ("lti_cart_motor.json", []),
]


def q_text(q):
    q = Fraction(q)
    return str(q.numerator) if q.denominator == 1 else f"{q.numerator}/{q.denominator}"


def just_below(v):
    """The largest multiple of 2^-64 strictly below v."""
    k = 2 ** 64
    m = -((-v.numerator * k) // v.denominator)  # ceil(v k)
    return Fraction(m - 1, k)


def run_independent(path):
    t = time.time()
    r = subprocess.run([sys.executable, CHECKER, path], capture_output=True, text=True,
                       timeout=1800)
    out = (r.stdout + r.stderr).strip()
    fid = ""
    if r.returncode in (1, 4):
        fid = out.splitlines()[-1].split(" at ", 1)[1].split(": ", 1)[0]
    return r.returncode, fid, out, time.time() - t


def read_facts(path):
    with open(path) as f:
        lines = [line for line in f.read().split("\n") if line.strip()]
    return lines[0], [json.loads(line) for line in lines[1:]]


def write_facts(path, header, facts):
    with open(path, "w") as f:
        f.write(header + "\n")
        for fact in facts:
            f.write(json.dumps(fact, separators=(",", ":")) + "\n")


def loop_of(facts):
    d = facts[0]["data"]
    pieces = [_parse_sigma(s, "sigma") for s in d["sigma"]]
    k = [[rational(x) for x in row] for row in d["k"]]
    return ChainLoop(d["n"], d["p"], k, [rational(x) for x in d["a"]], pieces)


def box_of(leaf):
    return [(rational(a), rational(b)) for a, b in zip(leaf["data"]["lo"], leaf["data"]["hi"])]


def inside(box, w):
    return all(lo <= x <= hi for (lo, hi), x in zip(box, w))


def false_claims(facts, loop):
    """(description, leaf index, new upper end): claims provably false, each below U^(j) at a
    rational point of the leaf's box, and not below the claim's lower end."""
    leaves = [i for i, f in enumerate(facts) if f["rule"] == "tight.leaf"]
    out = []

    def add(what, i, point):
        f = facts[i]
        v = loop.U(point, f["data"]["order"])
        lo = rational(f["data"]["enclosure"][0])
        new = just_below(v)
        if new >= lo:
            out.append((what, i, new))
            return True
        return False

    first = leaves[0]
    add("centre of the first leaf", first, [(a + b) / 2 for a, b in box_of(facts[first])])
    # The vertex of a later leaf where U^(j) is largest.
    mid = leaves[len(leaves) // 3]
    vertices = list(itertools.product(*box_of(facts[mid])))
    best = max(vertices, key=lambda w: loop.U(list(w), facts[mid]["data"]["order"]))
    add("largest vertex of a leaf", mid, list(best))
    # The bound's witness of order 1 (or its mirror image): where the sup is attained.
    wit = next(f for f in facts if f["rule"] == "tight.witness" and f["data"]["order"] == 1)
    w = [rational(x) for x in wit["data"]["w"]]
    for point in (w, [-x for x in w]):
        hit = [i for i in leaves if facts[i]["data"]["order"] == 1 and inside(box_of(facts[i]),
                                                                                point)]
        if hit and add("the order-1 witness's point (U at its max)", hit[0], point):
            break
    return out


def widened_claim(facts):
    """(leaf index, new enclosure): a leaf's claim widened on both sides, |claim| still below
    its bound's upper end (so the bound is unchanged)."""
    upper = {f["data"]["order"]: rational(f["data"]["upper"]) for f in facts
             if f["rule"] == "tight.bound"}
    for i, f in enumerate(facts):
        if f["rule"] != "tight.leaf":
            continue
        lo, hi = (rational(x) for x in f["data"]["enclosure"])
        top = max(abs(lo), abs(hi))
        room = upper[f["data"]["order"]] - top
        if room > 0:
            return i, (lo - room / 2, hi + room / 2)
    return None


def main():
    mismatches = []
    with tempfile.TemporaryDirectory() as tmp:
        honest = {}
        for spec, options in HONEST:
            path = os.path.join(tmp, spec.replace(".json", ".jsonl"))
            r = subprocess.run([PBOUND, "certify", os.path.join(SOURCE, "examples", spec),
                                "--tight", "--proof-log", path] + options,
                               capture_output=True, text=True, timeout=600)
            if not os.path.exists(path):
                mismatches.append(f"{spec}: pbound certify --tight wrote no log: {r.stderr}")
                continue
            mine = run_independent(path)
            theirs = run_pbound_check(path)
            print(f"honest {spec} {' '.join(options)}: independent exit {mine[0]} "
                  f"({mine[3]:.1f} s): {mine[2].splitlines()[-1]}; pbound check exit {theirs[0]}")
            if mine[0] != 0 or theirs[0] != 0:
                mismatches.append(f"honest {spec}: independent exit {mine[0]} at {mine[1]!r}, "
                                  f"pbound check exit {theirs[0]}\n  {mine[2][:400]}")
            honest[spec] = path

        path = honest.get("triple_integrator.json")
        if path is not None:
            header, facts = read_facts(path)
            loop = loop_of(facts)
            cases = false_claims(facts, loop)
            if len(cases) != 3:
                mismatches.append(f"only {len(cases)} of 3 false claims could be built")
            for n, (what, i, new) in enumerate(cases):
                mutated = json.loads(json.dumps(facts))
                mutated[i]["data"]["enclosure"][1] = q_text(new)
                dst = os.path.join(tmp, f"false{n}.jsonl")
                write_facts(dst, header, mutated)
                mine, theirs = run_independent(dst), run_pbound_check(dst)
                fid = facts[i]["id"]
                ok = mine[0] == 1 and theirs[0] == 1 and mine[1] == theirs[1] == fid
                print(f"false claim at {what} ({fid}): independent exit {mine[0]} at "
                      f"{mine[1]!r} ({mine[3]:.1f} s), pbound check exit {theirs[0]} at "
                      f"{theirs[1]!r}")
                if not ok:
                    mismatches.append(f"false claim at {what} ({fid}): both must reject there"
                                      f"\n  mine: {mine[2][-400:]}\n  pbound: {theirs[2][:400]}")
            wide = widened_claim(facts)
            if wide is None:
                mismatches.append("no leaf claim could be widened below its bound")
            else:
                i, (lo, hi) = wide
                mutated = json.loads(json.dumps(facts))
                mutated[i]["data"]["enclosure"] = [q_text(lo), q_text(hi)]
                dst = os.path.join(tmp, "widened.jsonl")
                write_facts(dst, header, mutated)
                mine, theirs = run_independent(dst), run_pbound_check(dst)
                print(f"widened claim ({facts[i]['id']}): independent exit {mine[0]} "
                      f"({mine[3]:.1f} s), pbound check exit {theirs[0]}")
                if mine[0] != 0 or theirs[0] != 0:
                    mismatches.append(f"widened claim ({facts[i]['id']}): both must accept\n"
                                      f"  mine: {mine[2][-400:]}\n  pbound: {theirs[2][:400]}")
    for m in mismatches:
        print("MISMATCH:", m)
    print(f"{len(mismatches)} mismatches")
    return 1 if mismatches else 0


if __name__ == "__main__":
    sys.exit(main())
