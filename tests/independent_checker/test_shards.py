#!/usr/bin/env python3
"""The independent checker against pbound's own on tight shards given together
(docs/proof-format.md, "The order of a log"; docs/tight-bounds.md, "Shards"):
1. honest shard logs of the paper's triple integrator (`pbound certify --tight --shard K/N`,
   N = 2 and 3, a small box budget so that the run stays short), of a variant whose R_2 the
   shards' witnesses violate, and of an LTI plant: both checkers accept the full sets, print the
   same combined lines, and their combined bounds (exact rationals) and statuses are equal;
2. sets that must not combine (a shard missing, a shard twice, shards of different N that tile
   the domain, of another problem or gain, a shard with a whole-domain log of the same problem,
   a recursion log, an LTI shard with its chain alone, slabs edited to overlap or leave a gap, a
   different domain): both exit 1 and say the shards do not combine;
3. edits that make one shard fail at a fact (a relabelled slab, a slab narrower in another
   coordinate, a slab moved without its tree, a bound changed): both exit 1 at the same fact
   of the same log, and neither combines;
4. edits that do not matter (the cut moved consistently, the domain widened in both shards with
   S changed in one, the informational doc, the header's producer, an LTI spec citing one more
   fact), a lone shard, a missing file among shards (exit 2, that error only).
Environment: PBOUND_BINARY, PBOUND_SOURCE_DIR. Exit non-zero on any mismatch, each printed."""
import copy
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from fractions import Fraction

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from form import rational, render  # noqa: E402
from table import RULES  # noqa: E402
from leaf_enclosure import enclose  # noqa: E402
from test_tight import SOURCE, PBOUND, CHECKER, read_facts, write_facts, loop_of, q_text  # noqa: E402

Q = Fraction
# A box budget per order: the shards' trees have a few leaves each, so that both checkers take
# well under a second per log; the combination does not depend on the leaves' number.
CERTIFY = ["--tight", "--max-boxes", "4", "--threads", "1", "--quiet"]

def run_independent(paths):
    r = subprocess.run([sys.executable, CHECKER] + paths, capture_output=True, text=True,
                       timeout=600)
    out = {"code": r.returncode, "stdout": r.stdout, "stderr": r.stderr, "fails": [],
           "combined": None, "not_combined": False, "lines": []}
    exact = []
    for line in r.stdout.splitlines():
        m = re.match(r"(.*): FAILED at (\S+): ", line)
        if line.startswith("FAILED: the shards do not combine"):
            out["not_combined"] = True
        elif m:
            out["fails"].append((m.group(1), m.group(2)))
        elif line.startswith("combined: "):
            out["lines"].append(line)
        elif line.startswith("combined exactly: "):
            m = re.match(r"combined exactly: order (\d+): lower (\S+), upper (\S+), R (\S+)$",
                         line)
            exact.append((int(m.group(1)), Q(m.group(2)), Q(m.group(3))))
    if out["lines"]:
        statuses = [line.split(": ")[2].split(",")[0] for line in out["lines"]]
        out["combined"] = [(j, s, lo, up) for (j, lo, up), s in zip(exact, statuses)]
    return out


def run_pbound(paths):
    r = subprocess.run([PBOUND, "check", "--json"] + paths, capture_output=True, text=True,
                       timeout=600)
    out = {"code": r.returncode, "stdout": r.stdout, "stderr": r.stderr, "fails": [],
           "combined": None, "not_combined": False, "lines": []}
    if r.returncode in (0, 1):
        j = json.loads(r.stdout)
        logs = j.get("logs", [dict(j, file=paths[0])])
        for log in logs:
            if log["status"] != "OK":
                out["fails"].append((log["file"], log["failure"]["id"]))
        c = j.get("combined")
        if isinstance(c, dict):
            out["not_combined"] = True
        elif c is not None:
            out["combined"] = [(x["order"], x["status"], Q(x["lower"]), Q(x["upper"]))
                               for x in c]
            text = subprocess.run([PBOUND, "check"] + paths, capture_output=True, text=True,
                                  timeout=600).stdout
            out["lines"] = [line for line in text.splitlines() if line.startswith("combined: ")]
    return out


def verdict(out):
    """The outcome the two checkers must share."""
    if out["code"] == 2:
        return ("unreadable",)
    if out["fails"]:
        return ("fact", tuple(out["fails"]), out["not_combined"], out["combined"] is not None)
    if out["not_combined"]:
        return ("do not combine",)
    if out["combined"] is not None:
        return ("combined", tuple(out["combined"]))
    return ("each alone",)


# ---- logs ------------------------------------------------------------------------------------

def certify(spec, shard, path):
    cmd = [PBOUND, "certify", spec] + CERTIFY + ["--proof-log", path]
    if shard:
        cmd += ["--shard", shard]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    if not os.path.exists(path):
        raise RuntimeError(f"pbound certify {spec} {shard}: no log (exit {r.returncode}): "
                           f"{r.stderr[:300]}")


def variant(tmp, name, changes):
    with open(os.path.join(SOURCE, "examples", "triple_integrator.json")) as f:
        spec = json.load(f)
    spec.update(changes)
    path = os.path.join(tmp, name + ".json")
    with open(path, "w") as f:
        json.dump(spec, f)
    return path


def rerender(fact):
    fact["statement"] = render(RULES[fact["rule"]][1], fact["data"])


def by_id(facts, fid):
    return next(f for f in facts if f["id"] == fid)


def redo_bound(facts, b):
    """upper, status and statement of a bound after its leaves changed."""
    leaves = {f["id"]: f for f in facts if f["rule"] == "tight.leaf"}
    upper = max(max(abs(rational(x)) for x in leaves[c]["data"]["enclosure"])
                for c in b["cites"] if c in leaves)
    lower, R = rational(b["data"]["lower"]), rational(b["data"]["R"])
    b["data"]["upper"] = q_text(upper)
    b["data"]["status"] = "CERTIFIED" if upper <= R else ("VIOLATED" if lower > R
                                                          else "UNDECIDED")
    rerender(b)


def extend(facts, c, side, edge, domain_too=False):
    """The log's box extended along coordinate c to edge (side "lo" or "hi"): each order's tree
    gets a new root split at the old end, with a strip leaf beyond it whose claim is this
    checker's enclosure of the strip widened by 1/64 of its magnitude plus 1/64 (a true claim,
    which both checkers confirm). domain_too: the domain grows with it."""
    facts = copy.deepcopy(facts)
    loop = loop_of(facts)
    dom = by_id(facts, "tight.domain")
    lo = [rational(x) for x in dom["data"]["lo"]]
    hi = [rational(x) for x in dom["data"]["hi"]]
    old = lo[c] if side == "lo" else hi[c]
    slo, shi = list(lo), list(hi)
    if side == "lo":
        slo[c], shi[c] = edge, old
    else:
        slo[c], shi[c] = old, edge
    for b in [f for f in facts if f["rule"] == "tight.bound"]:
        j = b["data"]["order"]
        e = enclose(loop, j, list(zip(slo, shi)), (-Q(10) ** 12, Q(10) ** 12))
        pad = (max(abs(e.lo), abs(e.hi)) + 1) / 64
        leaf = {"cites": ["tight.spec"], "data": {
            "enclosure": [q_text(e.lo - pad), q_text(e.hi + pad)],
            "hi": [q_text(x) for x in shi], "lo": [q_text(x) for x in slo], "order": j},
            "id": f"tight.leaf[{j},strip{c}{side}]", "rule": "tight.leaf", "statement": ""}
        rerender(leaf)
        facts.insert(facts.index(b), leaf)
        leaf_at = [n for n, x in enumerate(b["cites"]) if x.startswith("tight.leaf")]
        if side == "lo":
            b["data"]["tree"] = [[c, q_text(old)], "L"] + b["data"]["tree"]
            b["cites"].insert(leaf_at[0], leaf["id"])
        else:
            b["data"]["tree"] = [[c, q_text(old)]] + b["data"]["tree"] + ["L"]
            b["cites"].insert(leaf_at[-1] + 1, leaf["id"])
        redo_bound(facts, b)
    dom["data"][side][c] = q_text(edge)
    if domain_too:
        dom["data"]["domain_" + side][c] = q_text(edge)
    rerender(dom)
    return facts


def shrink_lo(facts, edge):
    """The slab's lower end along the first coordinate raised to edge, with the leaves on it
    (each claim still holds on a smaller box); the witnesses must stay inside."""
    facts = copy.deepcopy(facts)
    dom = by_id(facts, "tight.domain")
    old = dom["data"]["lo"][0]
    for f in facts:
        if f["rule"] == "tight.leaf" and f["data"]["lo"][0] == old:
            assert rational(f["data"]["hi"][0]) > edge
            f["data"]["lo"][0] = q_text(edge)
        if f["rule"] == "tight.witness":
            assert rational(f["data"]["w"][0]) >= edge, "a witness left the shrunk slab"
    dom["data"]["lo"][0] = q_text(edge)
    rerender(dom)
    return facts


def edit_domain(facts, change):
    facts = copy.deepcopy(facts)
    dom = by_id(facts, "tight.domain")
    change(dom["data"])
    rerender(dom)
    return facts


def make_logs(tmp):
    ex = os.path.join(SOURCE, "examples")
    triple = os.path.join(ex, "triple_integrator.json")
    logs = {}

    def new(name, spec, shard=None):
        logs[name] = os.path.join(tmp, name + ".jsonl")
        certify(spec, shard, logs[name])

    for n in (2, 3):
        for k in range(1, n + 1):
            new(f"{k}of{n}", triple, f"{k}/{n}")
    new("3of4", triple, "3/4")
    new("4of4", triple, "4/4")
    new("whole", triple)
    lam7 = variant(tmp, "lambda7", {"lambda": "7"})
    new("lambda7_1of2", lam7, "1/2")
    r2 = variant(tmp, "R2_1", {"R": ["2", "20", "1"]})
    new("R2_1_1of2", r2, "1/2")
    new("R2_1_2of2", r2, "2/2")
    cart = os.path.join(ex, "lti_cart_motor.json")
    new("lti_1of2", cart, "1/2")
    new("lti_2of2", cart, "2/2")
    logs["recursion"] = os.path.join(tmp, "recursion.jsonl")
    subprocess.run([PBOUND, "certify", triple, "--proof-log", logs["recursion"]],
                   capture_output=True, timeout=600)

    def forged(name, base, facts, header=None):
        h, _ = read_facts(logs[base])
        logs[name] = os.path.join(tmp, name + ".jsonl")
        write_facts(logs[name], header or h, facts)

    _, one = read_facts(logs["1of2"])
    _, two = read_facts(logs["2of2"])
    d = Q(1, 1024)
    forged("2of2_overlap", "2of2", extend(two, 0, "lo", -d))
    forged("2of2_gap", "2of2", shrink_lo(two, d))
    forged("1of2_to_cut", "1of2", extend(one, 0, "hi", d))
    forged("1of2_as_1of3", "1of2", edit_domain(one, lambda x: x.update(shard={"k": 1, "n": 3})))
    forged("1of2_as_2of2", "1of2", edit_domain(one, lambda x: x.update(shard={"k": 2, "n": 2})))
    forged("2of2_moved_alone", "2of2", edit_domain(two, lambda x: x["lo"].__setitem__(0, "-1/1024")))

    def narrower(x):
        x["hi"][1] = "1023/512"
    narrow = edit_domain(two, narrower)
    for f in narrow:
        if f["rule"] == "tight.leaf" and f["data"]["hi"][1] == "2":
            f["data"]["hi"][1] = "1023/512"
    forged("2of2_narrower_w2", "2of2", narrow)
    wide1 = extend(extend(one, 2, "lo", Q(-3), True), 2, "hi", Q(3), True)
    wide2 = extend(extend(two, 2, "lo", Q(-3), True), 2, "hi", Q(3), True)
    forged("1of2_wide", "1of2", wide1)
    forged("2of2_wide", "2of2", wide2)
    forged("2of2_wide_S3", "2of2",
           edit_domain(wide2, lambda x: x["S"].__setitem__(2, "3")))
    doc = edit_domain(two, lambda x: x.update(doc="another page"))
    h2, _ = read_facts(logs["2of2"])
    forged("2of2_doc_producer", "2of2", doc, header=h2.replace("pbound 0.9.0", "another 1.0"))
    bad = copy.deepcopy(two)
    b = by_id(bad, "tight.bound[1]")
    b["data"]["upper"] = q_text(rational(b["data"]["upper"]) * 2)
    rerender(b)
    forged("2of2_bad_bound", "2of2", bad)
    shutil.copy(logs["1of2"], os.path.join(tmp, "1of2_copy.jsonl"))
    logs["1of2_copy"] = os.path.join(tmp, "1of2_copy.jsonl")
    _, l2 = read_facts(logs["lti_2of2"])
    cite = copy.deepcopy(l2)
    by_id(cite, "tight.spec")["cites"].append("lti_spec")
    forged("lti_2of2_cites_more", "lti_2of2", cite)
    plain = [f for f in copy.deepcopy(l2) if not f["rule"].startswith("lti.")]
    by_id(plain, "tight.spec")["cites"] = []
    forged("lti_2of2_chain_alone", "lti_2of2", plain)
    tz = copy.deepcopy(two)
    by_id(tz, "tight.spec")["data"]["sigma"][0][0]["coefficients"].append("0")
    forged("2of2_trailing_zero", "2of2", tz)
    tz = copy.deepcopy(l2)
    red = by_id(tz, "lti_reduction")
    red["data"]["chi"].append("0")
    rerender(red)
    forged("lti_2of2_trailing_zero", "lti_2of2", tz)
    logs["missing"] = os.path.join(tmp, "no-such-file.jsonl")
    return logs


# (description, logs, expected verdict kind): the kind both checkers must give; "fact" also
# requires the same failing fact of the same log.
CASES = [
    ("honest, N = 2", ["1of2", "2of2"], "combined"),
    ("honest, N = 3, given out of order", ["3of3", "1of3", "2of3"], "combined"),
    ("honest, R_2 = 1: a shard UNDECIDED, the other VIOLATED", ["R2_1_1of2", "R2_1_2of2"],
     "combined"),
    ("honest LTI shards (cart and motor)", ["lti_1of2", "lti_2of2"], "combined"),
    ("a shard missing", ["1of3", "3of3"], "do not combine"),
    ("a shard given twice (the same file)", ["1of2", "1of2", "2of2"], "do not combine"),
    ("a shard given twice (a copy)", ["1of2", "1of2_copy", "2of2"], "do not combine"),
    ("shards of N = 2 and N = 4 that tile the domain", ["1of2", "3of4", "4of4"],
     "do not combine"),
    ("shards of different N", ["1of2", "2of3", "3of3"], "do not combine"),
    ("a shard of another problem (R_2 = 1)", ["R2_1_1of2", "2of2"], "do not combine"),
    ("a shard of another gain (lambda = 7)", ["lambda7_1of2", "2of2"], "do not combine"),
    ("the shards with a whole-domain log of the same problem", ["1of2", "2of2", "whole"],
     "do not combine"),
    ("a shard with a whole-domain log of the same problem", ["whole", "1of2"],
     "do not combine"),
    ("the shards with a recursion log", ["1of2", "2of2", "recursion"], "do not combine"),
    ("an LTI shard with its chain's shard alone", ["lti_1of2", "lti_2of2_chain_alone"],
     "do not combine"),
    ("slab 1 of 2 relabelled 1 of 3: overlaps slab 2 of 3", ["1of2_as_1of3", "2of3", "3of3"],
     "do not combine"),
    ("slab 2 extended below the cut (a strip leaf): overlap", ["1of2", "2of2_overlap"],
     "do not combine"),
    ("slab 2 shrunk above the cut (its edge leaves with it): gap", ["1of2", "2of2_gap"],
     "do not combine"),
    ("a shard over a wider domain (w_3 in [-3, 3])", ["1of2", "2of2_wide"], "do not combine"),
    ("a sigma polynomial with a trailing zero in one shard's spec: the data differ",
     ["1of2", "2of2_trailing_zero"], "do not combine"),
    ("chi with a trailing zero in one LTI shard's lti.reduction: the data differ",
     ["lti_1of2", "lti_2of2_trailing_zero"], "do not combine"),
    ("slab 1 of 2 relabelled 2 of 2 (fails at its domain)", ["1of2_as_2of2", "2of2"], "fact"),
    ("slab 2 moved below the cut, its tree not (fails at its bound)",
     ["1of2", "2of2_moved_alone"], "fact"),
    ("slab 2 narrower in w_2 (fails at its domain)", ["1of2", "2of2_narrower_w2"], "fact"),
    ("a shard with a false bound, and a shard missing", ["2of2_bad_bound", "1of3"], "fact"),
    ("the cut moved to 1/1024, both slabs with it", ["1of2_to_cut", "2of2_gap"], "combined"),
    ("both over a wider domain, S_3 = 3 in one", ["1of2_wide", "2of2_wide_S3"], "combined"),
    ("another doc (informational) and producer", ["1of2", "2of2_doc_producer"], "combined"),
    ("an LTI spec citing one more fact", ["lti_1of2", "lti_2of2_cites_more"], "combined"),
    ("a lone shard", ["2of3"], "each alone"),
    ("two whole-domain logs", ["whole", "recursion"], "each alone"),
    ("a missing file among the shards", ["1of2", "2of2", "missing"], "unreadable"),
]

def main():
    t0 = time.time()
    mismatches = []
    with tempfile.TemporaryDirectory() as tmp:
        logs = make_logs(tmp)
        print(f"{len(logs)} logs made in {time.time() - t0:.1f} s")

        def paths(names):
            return [logs[n] for n in names]

        def short(v):
            text = repr(v)
            return text if len(text) < 300 else text[:300] + "..."

        for what, names, want in CASES:
            mine, theirs = run_independent(paths(names)), run_pbound(paths(names))
            vm, vt = verdict(mine), verdict(theirs)
            ok = mine["code"] == theirs["code"] and vm == vt and vm[0] == want
            if want == "combined" and mine["lines"] != theirs["lines"]:
                ok = False
            if want == "unreadable" and (mine["stdout"] or theirs["stdout"]):
                ok = False  # only that error is printed
            print(f"{'ok ' if ok else 'BAD'} {what}: exit {mine['code']} / {theirs['code']}, "
                  f"{vm[0]}" + ("".join(f" at {os.path.basename(p)}: {fid}" for p, fid in vm[1])
                                if vm[0] == "fact" else ""))
            for line in mine["lines"]:
                print(f"      {line}")
            if not ok:
                mismatches.append(f"{what} ({' '.join(names)}): want {want}\n  independent: "
                                  f"exit {mine['code']} {short(vm)}\n    {mine['stdout'][-600:]}"
                                  f"{mine['stderr'][-300:]}\n  pbound check: exit "
                                  f"{theirs['code']} {short(vt)}\n    "
                                  f"{theirs['stdout'][-600:]}{theirs['stderr'][-300:]}")
    for m in mismatches:
        print("MISMATCH:", m)
    print(f"{len(CASES)} sets: {len(mismatches)} mismatches ({time.time() - t0:.1f} s)")
    return 1 if mismatches else 0


if __name__ == "__main__":
    sys.exit(main())
