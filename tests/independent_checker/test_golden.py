#!/usr/bin/env python3
"""The independent checker (written from docs/proof-format.md alone) against pbound's own:
1. every golden log gets its stored outcome (exit code and first failing fact);
2. every fresh recursion log pbound certify writes for the examples is accepted;
3. single-value mutations of fresh logs are rejected by both checkers, at the same fact.
Environment: PBOUND_BINARY (the pbound executable), PBOUND_SOURCE_DIR (the source tree).
Exit non-zero on any mismatch, each mismatch printed."""
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.environ.get("PBOUND_SOURCE_DIR", os.path.abspath(os.path.join(HERE, "..", "..")))
PBOUND = os.environ.get("PBOUND_BINARY", os.path.join(SOURCE, "build", "pbound"))
GOLDEN = os.path.join(SOURCE, "tests", "data", "golden")
CHECKER = os.path.join(HERE, "check_recursion.py")

# The example specs whose `pbound certify` is a recursion certificate (chains, skew systems,
# LTI plants in both cases), and the certify options each is run with.
EXAMPLES = [
    ("triple_integrator.json", []),
    ("piecewise_chain.json", []),
    ("hermite_chain.json", []),
    ("harmonic_oscillator.json", []),
    ("harmonic_oscillator_alpha_three_quarters.json", []),
    ("skew_two_frequencies.json", []),
    ("lti_double_integrator_rotated.json", []),
    ("lti_oscillator_rotated.json", []),
    ("lti_oscillator_stable_mode.json", []),
    ("lti_oscillator_stable_mode_rotated.json", []),
    ("lti_cart_motor.json", []),
]


# Variants of the example specs that reach the corners of the recursion rules: n = 1, p = 0 (also
# with n = 2),
# lambda_min = 1, against_min_R, no lambda or beta in the spec, alpha with q = 1 (m > 0) and q > 1.
def _variants():
    chain = ("triple_integrator.json", {})
    osc = ("harmonic_oscillator.json", {})
    return [
        ("chain_against_min_R", chain, {"against_min_R": True, "R": ["2", "5", "18"]}),
        ("chain_lambda_min_one", chain, {"R": ["2", "100000", "1000000"], "lambda": None}),
        ("chain_p0", chain, {"p": 0, "R": ["2"]}),
        ("chain_n2_p0", chain, {"system": {"type": "integrator_chain", "n": 2}, "mu_max": ["2/5"],
                                "p": 0, "R": ["2"], "simulation": None}),
        ("chain_n1", chain, {"system": {"type": "integrator_chain", "n": 1}, "mu_max": []}),
        ("chain_no_lambda", chain, {"R": ["2", "20", "5"], "lambda": None}),
        ("skew_alpha_1", osc, {"alpha": "1", "beta": None}),
        ("skew_alpha_3_2", osc, {"alpha": "3/2", "beta": None}),
        ("skew_alpha_5_6", osc, {"alpha": "5/6", "beta": None}),
        ("skew_p0", osc, {"p": 0, "R": ["2"]}),
        ("skew_p3", osc, {"p": 3, "R": ["2", "2", "3", "5"]}),
        ("skew_n1", osc, {"system": {"type": "skew_symmetric", "A": [["0"]], "b": ["1"]}}),
    ]


def write_variants(tmp):
    specs = []
    for name, (base, _), changes in _variants():
        with open(os.path.join(SOURCE, "examples", base)) as f:
            spec = json.load(f)
        for k, v in changes.items():
            if v is None:
                spec.pop(k, None)
            else:
                spec[k] = v
        path = os.path.join(tmp, name + ".json")
        with open(path, "w") as f:
            json.dump(spec, f)
        specs.append(path)
    return specs


def run_independent(path):
    r = subprocess.run([sys.executable, CHECKER, path], capture_output=True, text=True,
                       timeout=600)
    fid = ""
    if r.returncode == 1:
        line = r.stdout.strip().splitlines()[-1]
        fid = line.split(": FAILED at ", 1)[1].split(": ", 1)[0]
    return r.returncode, fid, (r.stdout + r.stderr).strip()


def run_pbound_check(path):
    r = subprocess.run([PBOUND, "check", path, "--json"], capture_output=True, text=True,
                       timeout=600)
    fid = ""
    if r.returncode == 1:
        fid = json.loads(r.stdout)["failure"]["id"]
    return r.returncode, fid, (r.stdout + r.stderr).strip()


def golden(mismatches):
    with open(os.path.join(GOLDEN, "expected.json")) as f:
        expected = json.load(f)
    for name, want in sorted(expected.items()):
        code, fid, out = run_independent(os.path.join(GOLDEN, name + ".jsonl"))
        if code != want["exit_code"] or fid != want["fails_at"]:
            mismatches.append(f"golden {name}: expected exit {want['exit_code']} at "
                              f"{want['fails_at']!r}, got exit {code} at {fid!r}\n  {out[:400]}")
    return len(expected)


def fresh_logs(tmp, mismatches):
    logs = []
    specs = [(os.path.join(SOURCE, "examples", spec), options) for spec, options in EXAMPLES]
    specs += [(path, []) for path in write_variants(tmp)]
    for spec_path, options in specs:
        spec = os.path.basename(spec_path)
        path = os.path.join(tmp, spec.replace(".json", ".jsonl"))
        r = subprocess.run([PBOUND, "certify", spec_path, "--proof-log", path] + options,
                           capture_output=True, text=True, timeout=600)
        if not os.path.exists(path):
            mismatches.append(f"fresh {spec}: pbound certify wrote no proof log "
                              f"(exit {r.returncode}): {r.stderr.strip()[:300]}")
            continue
        code, fid, out = run_independent(path)
        theirs = run_pbound_check(path)
        if code != 0 or theirs[0] != 0:
            mismatches.append(f"fresh {spec}: expected exit 0 from both checkers, got {code} "
                              f"at {fid!r} (pbound check: {theirs[0]})\n  {out[:400]}")
        logs.append(path)
    return logs


def _fact_lines(path):
    with open(path) as f:
        return f.read().split("\n")


def _write(path, lines):
    with open(path, "w") as f:
        f.write("\n".join(lines))


DROP = "drop"


def _mutate(src, dst, fact_id, change):
    """Apply change(data) to the fact fact_id; the statement is re-rendered by the caller's
    change when it names the field (so that only the named defect remains). When change
    returns DROP, the fact is dropped with every fact that rests on it (cites it, or a dropped
    one), so that only the end of the log can notice."""
    lines = _fact_lines(src)
    for i, line in enumerate(lines):
        if not line.strip() or i == 0:
            continue
        fact = json.loads(line)
        if fact["id"] == fact_id:
            if change(fact) == DROP:
                dropped, kept = {fact_id}, lines[:1]
                for other in lines[1:]:
                    f = json.loads(other) if other.strip() else None
                    if f is not None and (f["id"] in dropped or dropped & set(f["cites"])):
                        dropped.add(f["id"])
                    else:
                        kept.append(other)
                lines = kept
            else:
                lines[i] = json.dumps(fact, separators=(",", ":"))
            _write(dst, lines)
            return True
    return False


def _bump(q):
    """A rational a little different from q, in canonical form."""
    from fractions import Fraction
    f = Fraction(q) + Fraction(1, 7)
    return str(f.numerator) if f.denominator == 1 else f"{f.numerator}/{f.denominator}"


def _set_statement(fact):
    sys.path.insert(0, HERE)
    from form import render
    from table import RULES
    fact["statement"] = render(RULES[fact["rule"]][1], fact["data"])


def mutations(tmp, logs, mismatches):
    """(log, fact id, description, change): each must be rejected by both checkers, at the same
    fact, with exit 1."""
    def coeff(k):
        def change(f):
            f["data"]["s_coefficients"][k] = _bump(f["data"]["s_coefficients"][k])
            _set_statement(f)
        return change

    def field(name):
        def change(f):
            f["data"][name] = _bump(f["data"][name])
            _set_statement(f)
        return change

    def flip(f):
        f["data"]["holds"] = not f["data"]["holds"]
        _set_statement(f)

    def sat_constant(f):
        last = f["data"]["saturations"][0][-1]
        last["coefficients"][0] = _bump(last["coefficients"][0])

    def beta_coeff(k):
        def change(f):
            f["data"]["beta_coefficients"][k] = _bump(f["data"]["beta_coefficients"][k])
            _set_statement(f)
        return change

    def term_coeff(f):
        t = f["data"]["terms"][0]
        t["beta_coefficients"][-1] = _bump(t["beta_coefficients"][-1])

    def matrix_entry(name):
        def change(f):
            f["data"][name][0][0] = _bump(f["data"][name][0][0])
        return change

    cases = [
        ("triple_integrator.jsonl", "P[1]", "a P coefficient", coeff(1)),
        ("triple_integrator.jsonl", "Z[2,1]", "a Z coefficient", coeff(0)),
        ("triple_integrator.jsonl", "Y[1,1]", "a Y coefficient", coeff(1)),
        ("triple_integrator.jsonl", "spec", "a saturation constant", sat_constant),
        ("triple_integrator.jsonl", "verdict[1]", "a verdict", flip),
        ("triple_integrator.jsonl", "b_over", "b_over's value", field("value")),
        ("hermite_chain.jsonl", "mu1.bar2", "a mu-bar", field("value")),
        ("piecewise_chain.jsonl", "Delta", "Delta", field("value")),
        ("harmonic_oscillator.jsonl", "M[1]", "an M coefficient", beta_coeff(2)),
        ("harmonic_oscillator.jsonl", "U[1]", "a Lie derivative term", term_coeff),
        ("harmonic_oscillator.jsonl", "verdict[1]", "a skew verdict", flip),
        ("skew_two_frequencies.jsonl", "amplitude", "c0_power", field("c0_power")),
        ("lti_double_integrator_rotated.jsonl", "lti_reduction", "an entry of M",
         matrix_entry("M")),
        ("lti_oscillator_rotated.jsonl", "lti_feedback", "beta of the feedback", field("beta")),
        ("chain_no_lambda.jsonl", "lambda_min", "lambda_min's upper", field("upper")),
        ("skew_alpha_5_6.jsonl", "beta_max", "beta_max's lower", field("lower")),
        ("chain_n1.jsonl", "verdict[2]", "a verdict of a chain of length 1", flip),
        # With n = 2 and p = 0 no bound rests on mu_1: only the end of the log requires Theorem 1's
        # hypothesis.
        ("chain_n2_p0.jsonl", "mu1", "the mu1 fact and what rests on it", lambda f: DROP),
    ]
    by_name = {os.path.basename(p): p for p in logs}
    count = 0
    for name, fid, what, change in cases:
        if name not in by_name:
            mismatches.append(f"mutation {name}/{fid}: no fresh log {name}")
            continue
        dst = os.path.join(tmp, f"mut{count}_{name}")
        count += 1
        if not _mutate(by_name[name], dst, fid, change):
            mismatches.append(f"mutation {name}/{fid}: no fact {fid}")
            continue
        mine = run_independent(dst)
        theirs = run_pbound_check(dst)
        if mine[0] != 1 or theirs[0] != 1 or mine[1] != theirs[1]:
            mismatches.append(f"mutation of {what} ({name}, fact {fid}): independent checker "
                              f"exit {mine[0]} at {mine[1]!r}, pbound check exit {theirs[0]} at "
                              f"{theirs[1]!r}\n  mine: {mine[2][:300]}\n  pbound: "
                              f"{theirs[2][:300]}")
        else:
            print(f"mutation of {what} ({name}): both reject at {mine[1]}")
    return count


def main():
    mismatches = []
    n_golden = golden(mismatches)
    with tempfile.TemporaryDirectory() as tmp:
        logs = fresh_logs(tmp, mismatches)
        n_mut = mutations(tmp, logs, mismatches)
    for m in mismatches:
        print("MISMATCH:", m)
    print(f"{n_golden} golden logs, {len(logs)} fresh logs, {n_mut} mutations: "
          f"{len(mismatches)} mismatches")
    return 1 if mismatches else 0


if __name__ == "__main__":
    sys.exit(main())
