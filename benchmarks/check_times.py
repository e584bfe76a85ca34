#!/usr/bin/env python3
"""Check time beside certify time, whole processes, best of N runs: for each case, the
facts of its recursion proof log, `pbound certify --proof-log` wall time and `pbound-check`
wall time on that log. Prints one Markdown row per case.
Usage: benchmarks/check_times.py [build dir] [runs]"""
import json, os, subprocess, sys, tempfile, time

build = sys.argv[1] if len(sys.argv) > 1 else "build"
runs = int(sys.argv[2]) if len(sys.argv) > 2 else 9
root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
pbound, checker = os.path.join(build, "pbound"), os.path.join(build, "pbound-check")
tmp = tempfile.mkdtemp()

def example(name):
    return os.path.join(root, "examples", name)

# n = 10, p = 5: hermite C^5 saturations, R_j = 1, default mu^max, the smallest lambda.
long_chain = os.path.join(tmp, "chain_10_5.json")
with open(long_chain, "w") as f:
    json.dump({"system": {"type": "integrator_chain", "n": 10}, "p": 5, "R": ["1"] * 6,
               "saturation": {"type": "hermite", "p": 5, "sigma_max": "2", "L": "1", "S": "2", "alpha": "1"}}, f)

cases = [("the paper's triple integrator", example("triple_integrator.json")),
         ("the 4-d two-frequency skew example", example("skew_two_frequencies.json")),
         ("the paper's oscillator", example("harmonic_oscillator.json")),
         ("a rotated double integrator (lti)", example("lti_double_integrator_rotated.json")),
         ("a cart with a motor (lti)", example("lti_cart_motor.json")),
         ("n = 10, p = 5, hermite C^5 saturations, R_j = 1", long_chain)]

def best(cmd):
    t = float("inf")
    for _ in range(runs):
        a = time.perf_counter()
        r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        t = min(t, time.perf_counter() - a)
        if r.returncode != 0:
            sys.exit(f"{' '.join(cmd)}: exit {r.returncode}: {r.stderr.decode()[:300]}")
    return t

def ms(t):
    return f"{t * 1000:.1f} ms" if t < 1 else f"{t:.2f} s"

print(f"best of {runs}, load average before: {os.getloadavg()[0]:.2f}")
print("| case | facts | certify --proof-log | pbound-check |")
print("|---|---|---|---|")
for title, spec in cases:
    log = os.path.join(tmp, "log.jsonl")
    certify = best([pbound, "certify", spec, "--proof-log", log])
    with open(log) as f:
        facts = sum(1 for line in f if line.strip()) - 1  # the header line is not a fact
    check = best([checker, log])
    print(f"| {title} | {facts} | {ms(certify)} | {ms(check)} |")
print(f"load average after: {os.getloadavg()[0]:.2f}")
