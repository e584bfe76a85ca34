#!/usr/bin/env python3
"""Benchmarks of the Python package (not tests: numbers for the README).

1. Call overhead of pbound.certify on the paper's triple integrator: the median time of the
   Python call beside the median time of the same work in C++ (pbound_bench's
   BM_CertifySpecJsonTripleIntegrator: read the spec, certify, write the --json text),
   alternated three times.
2. pbound.feedback on 10^6 states of the paper's example: u alone and (U, U', U''), beside a
   pure-NumPy evaluation of the same nested saturation (u alone), with the ratio and the
   largest relative difference of the two u's.

    PYTHONPATH=build/python python3 benchmarks/python_bench.py [build/pbound_bench]
"""
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

import pbound

ROOT = Path(__file__).resolve().parents[1]
SPEC = ROOT / "examples" / "triple_integrator.json"
BENCH = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "build" / "pbound_bench"


def median_seconds(f, repeats):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def cpp_certify_ms():
    out = subprocess.run([str(BENCH), "--benchmark_filter=BM_CertifySpecJsonTripleIntegrator",
                          "--benchmark_repetitions=5", "--benchmark_format=json"], capture_output=True, text=True, check=True)
    runs = json.loads(out.stdout)["benchmarks"]
    return next(b["real_time"] for b in runs if b.get("aggregate_name") == "median")


def paper_quartic(r):
    """The paper's sigma (Section 4.1), odd, in NumPy."""
    a = np.abs(r)
    s = np.where(a <= 1, a,
                 np.where(a <= 1.5, -4 + a * (15 + a * (-18 + a * (10 - 2 * a))),
                          np.where(a <= 2, 50 + a * (-120 + a * (108 + a * (-42 + 6 * a))), 2.0)))
    return np.sign(r) * s


def nested_saturation_numpy(X, k, a):
    """nu(x) = -a_n sigma(k_n'x + a_{n-1} sigma(... + a_1 sigma(k_1'x))), Theorem 1."""
    inner = np.zeros(X.shape[0])
    for i in range(len(a)):
        inner = paper_quartic(X @ k[i] + inner) * a[i]
    return -inner


def main():
    load = os.getloadavg()
    print(f"load average at start: {load[0]:.2f} {load[1]:.2f} {load[2]:.2f} ({os.cpu_count()} cores)")
    pbound.certify(SPEC)  # warm up
    rounds = []
    for _ in range(3):  # alternated, so that both see the same load
        rounds.append((1000 * median_seconds(lambda: pbound.certify(SPEC), 31), cpp_certify_ms()))
    for py_ms, cpp_ms in rounds:
        print(f"certify (triple integrator): Python {py_ms:.3f} ms, C++ {cpp_ms:.3f} ms (medians), difference {py_ms - cpp_ms:+.3f} ms")

    f = pbound.feedback(SPEC)
    cert = pbound.certify(SPEC)
    k = np.array(cert.feedback.k_float, dtype=float)
    a = np.array(cert.feedback.a_float, dtype=float)
    X = np.random.default_rng(1).normal(scale=[200, 30, 5], size=(1_000_000, 3))
    f.u(X[:1000])
    u_s = median_seconds(lambda: f.u(X), 5)
    d_s = median_seconds(lambda: f(X), 5)
    np_s = median_seconds(lambda: nested_saturation_numpy(X, k, a), 5)
    u_c, u_np = f.u(X), nested_saturation_numpy(X, k, a)
    rel = np.max(np.abs(u_c - u_np) / np.maximum(np.abs(u_c), 1e-300))
    m = X.shape[0]
    print(f"feedback u on {m} states: {u_s * 1000:.1f} ms ({m / u_s / 1e6:.2f}e6 states/s)")
    print(f"feedback (U, U', U'') on {m} states: {d_s * 1000:.1f} ms ({m / d_s / 1e6:.2f}e6 states/s)")
    print(f"pure NumPy u on {m} states: {np_s * 1000:.1f} ms ({m / np_s / 1e6:.2f}e6 states/s); "
          f"NumPy / pbound (u) = {np_s / u_s:.2f}; largest relative difference {rel:.2g}")
    load = os.getloadavg()
    print(f"load average at end: {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}")


if __name__ == "__main__":
    main()
