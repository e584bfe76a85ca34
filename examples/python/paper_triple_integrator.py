#!/usr/bin/env python3
"""The paper's triple integrator (Section 4.1) from Python: certify, tune, simulate ten runs and
draw the paper's Figure 2 (the states, and U, U', U'' against their bounds (2, 20, 18)).

    PYTHONPATH=build/python python3 examples/python/paper_triple_integrator.py [figure.png]
"""
import sys
from fractions import Fraction
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import pbound  # noqa: E402

out = Path(sys.argv[1] if len(sys.argv) > 1 else "paper_triple_integrator.png")

# The paper's example: x1' = x2, x2' = x3, x3' = u, |u| <= 2, |u'| <= 20, |u''| <= 18.
spec = pbound.chain(3, 2, R=[2, 20, 18], saturation="paper_quartic", mu_max=[Fraction(1, 12), Fraction(2, 5)],
                    gain=Fraction(13, 2))

exact = pbound.certify(spec)  # the recursion (Assertion 2) at the paper's lambda = 13/2
print(f"recursion at lambda = {exact.gain}: {exact.status}; it certifies lambda >= {exact.lambda_min_float:.12g}")
cert = pbound.certify(spec, tight=True)  # branch-and-bound at the same gain
print(f"certify --tight at lambda = {cert.gain}: {cert.verdict}")
for b in cert.bounds:
    print(f"  |U^({b.order})| <= {b.upper_float:.6g} (R = {b.R}, witnessed {b.lower_float:.6g})")

tuned = pbound.tune(spec, tight=True)  # bracketed by tight certificates
print(f"tuned on tight certificates: lambda = {tuned.lambda_float:.6g}"
      + (f" (refuted: {tuned.refuted.lambda_float:.6g})" if tuned.refuted is not None else ""))

# Ten runs at the paper's gain: the paper's initial state and 9/10 ... 1/10 of it.
x0 = np.array([446.7937, -69.875, 11.05])
states = [x0 * k / 10 for k in range(10, 0, -1)]
sim = pbound.simulate(spec, x0=states, t_end=100, dt=0.05)
print(f"{len(sim.runs)} runs, within the certified bounds: {sim.within_certified_bounds}")

fig, axes = plt.subplots(2, 3, figsize=(13, 7), sharex=True)
names = ["$x_1$", "$x_2$", "$x_3$", "$U$", "$\\dot U$", "$\\ddot U$"]
for k, run in reversed(list(enumerate(sim.runs))):  # the highlighted run last, on top
    style = dict(color="black", lw=1.6) if k == 0 else dict(color="0.65", lw=0.8)
    for i in range(3):
        axes[0, i].plot(run["t"], run["x"][:, i], **style)
        axes[1, i].plot(run["t"], run["U"][:, i], **style)
for i, ax in enumerate(axes.flat):
    ax.set_title(names[i])
    ax.grid(alpha=0.3)
for j, R in enumerate(cert.R_float):
    for sign in (-1, 1):
        axes[1, j].axhline(sign * R, color="tab:red", ls="--", lw=1)
for ax in axes[1]:
    ax.set_xlabel("t")
fig.suptitle(f"Triple integrator, lambda = {cert.gain}: ten runs (bold: x0 = (446.7937, -69.875, 11.05)), "
             f"bounds R = (2, 20, 18) dashed")
fig.tight_layout()
fig.savefig(out, dpi=100)
print(f"figure written to {out}")
