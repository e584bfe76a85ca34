"""pbound: certified bounds on a stabilizing feedback and its successive time derivatives.

The engine of the pbound CLI as a Python library (the same C++ code, no subprocess): give it a
system and bounds R_0..R_p and it returns a feedback law, a certificate that the bounds hold for
every trajectory, and the most aggressive gain that certificate allows.

    >>> import pbound
    >>> spec = pbound.chain(3, 2, [2, 20, 18], mu_max=["1/12", "2/5"])
    >>> pbound.certify(spec).lambda_min_float
    17.8294522095036

Specs: a dict with the structure of a JSON spec file, a path to one, or the builders chain,
skew and lti. Numbers are exact: int, fractions.Fraction, decimal strings ("0.1", "1/12") or
floats, a float being read exactly from its shortest repr (0.1 is 1/10).

Results: objects over the CLI's --json output (to_dict() is that object), exact values as
Fraction, floats beside them (K_float), lists of numbers as numpy arrays.

Errors: bad input raises InputError with the one-line message the CLI prints after
"pbound: error: " (it names the field, or the CLI's option for an option's value); a computation
refused by pbound's exact-arithmetic budget raises BudgetExceeded (an InputError). The CLI's
process-wide --max-seconds and --max-memory are not applied to the library: bound a tight
search with max_boxes and time_limit. The computations release the GIL; Ctrl-C stops a tight
search (KeyboardInterrupt).
"""
from . import _pbound
from ._pbound import BudgetExceeded, InputError
from ._results import Certificate, CheckReport, Measurement, Result, Simulation, Tuning
from ._specs import chain, exact_text, lti, skew, spec_source

import json as _json
import os as _os

import numpy as _np

__version__ = _pbound.__version__
__all__ = ["chain", "skew", "lti", "certify", "tune", "measure", "check", "simulate", "export_c", "feedback",
           "Feedback", "InputError", "BudgetExceeded", "Certificate", "Tuning", "Measurement", "CheckReport",
           "Simulation", "Result", "__version__"]


def _gain_text(gain):
    return "" if gain is None else str(exact_text(gain, "gain"))


def _time_limit(time_limit):
    return 0.0 if time_limit is None else float(time_limit)


def certify(spec, gain=None, tight=False, gap=0.01, proof_log=None, *, max_boxes=4000000, time_limit=None, threads=0,
            paper_min_R=False):
    """Certify the bounds of a spec (`pbound certify SPEC --json`).

    spec: a dict, a path or a builder's result. gain: lambda (chains) or beta (skew systems), an
    exact number; None: the spec's gain, else the best certified one. tight: also prove the
    tight bounds by interval branch-and-bound, stopping at a relative gap `gap`, after
    `max_boxes` boxes or `time_limit` seconds (threads: 0 = all cores). proof_log: also write
    every fact to this file (JSON lines, for check()) and to its .md for a reader (out.jsonl:
    out.md). paper_min_R: chains, every order against min(R_1..R_p) as the paper does. Returns
    a Certificate.
    """
    text, path = spec_source(spec)
    out = _pbound.certify(text, path, _gain_text(gain), bool(tight), float(gap), int(max_boxes), _time_limit(time_limit),
                          int(threads), "" if proof_log is None else _os.fspath(proof_log), bool(paper_min_R))
    return Certificate(_json.loads(out))


def tune(spec, tight=False, gap=0.01, bracket=0.01, *, free_mu_max=False, candidates=12, max_boxes=4000000,
         time_limit=None, threads=0, objective="decay"):
    """The best certified design (`pbound tune SPEC --json`). objective "decay": the largest
    local decay rate (Case 2 lti plants over beta and every invariant form); "gain": the smallest
    lambda (chains) or the largest beta (skew systems) of the exact certificate; with tight, bracketed
    by tight certificates to a relative width `bracket` (gap, max_boxes, time_limit, threads as
    in certify); free_mu_max (with tight, chains) also chooses mu^max among `candidates` designs.
    Returns a Tuning."""
    text, path = spec_source(spec)
    out = _pbound.tune(text, path, bool(tight), float(gap), int(max_boxes), _time_limit(time_limit), int(threads),
                       float(bracket), bool(free_mu_max), int(candidates), str(objective))
    return Tuning(_json.loads(out))


def measure(spec, gain=None, *, seed=1, max_evals=None, time_limit=None, radius=None):
    """Search the actual sup of |U^(j)| (a lower bound) and compare it with the certificate
    (`pbound measure SPEC --json`). gain as in certify; seed: of the random polish starts;
    max_evals: jet evaluations per order (None: the CLI's default); time_limit: seconds for the
    whole search (None: none); radius: search the ball |x| <= radius. Returns a Measurement."""
    text, path = spec_source(spec)
    out = _pbound.measure(text, path, _gain_text(gain), int(seed), 0 if max_evals is None else int(max_evals),
                          _time_limit(time_limit), None if radius is None else float(radius))
    return Measurement(_json.loads(out))


def check(*paths):
    """Re-derive every fact of proof logs with the independent checker (`pbound check LOG...
    --json`). Returns a CheckReport (ok, exit_code and the CLI's --json object)."""
    code, out = _pbound.check([_os.fspath(p) for p in paths])
    return CheckReport(_json.loads(out), code)


def _states_text(x0):
    """Initial states as the CLI's --x0 texts ("a,b,c"), numbers read as in specs."""
    rows = _np.asarray(x0, dtype=object)
    if rows.ndim == 1:
        rows = rows[None, :]
    if rows.ndim != 2:
        raise InputError("x0: must be a state (n,) or states (k, n)")
    return [",".join(str(exact_text(v, "x0")) for v in row) for row in rows]


def simulate(spec, x0=None, t_end=None, *, dt=0.0, gain=None):
    """Closed-loop trajectories with U, U', ..., U^(p) from the jets (`pbound simulate`).

    x0: one state (n,) or several (k, n); None: the spec's simulation.x0, else the documented
    set. t_end: the horizon (None: the spec's simulation.t_end, else chosen from the decay).
    dt > 0 also records t = dt, 2 dt, ... gain as in certify. Returns a Simulation: the CLI's
    --json summary, and runs[k]["t"], ["x"], ["U"] as numpy arrays (the CSV's columns).
    """
    text, path = spec_source(spec)
    states = [] if x0 is None else _states_text(x0)
    summary, arrays = _pbound.simulate(text, path, states, None if t_end is None else float(t_end), float(dt),
                                       _gain_text(gain))
    return Simulation(_json.loads(summary), arrays)


def export_c(spec, name="controller", *, derivatives=False, type="double", gain=None):
    """The certified feedback as a self-contained C99 header (`pbound export --lang c`), as text.
    name: the C identifier of its functions and macros; derivatives: also NAME_derivatives;
    type: "double" or "float"; gain as in certify (None: the spec's, else the best certified)."""
    text, path = spec_source(spec)
    return _pbound.export_c(text, path, name, bool(derivatives), type, _gain_text(gain))


class Feedback:
    """u = nu(x) and U^(j)(x) = (d/dt)^j nu(x(t)) at t = 0 along the closed loop, for many states
    at once, computed in C++ by the engine's jets (the code simulate runs).

    f(X): X of shape (m, n) -> (m, p + 1) with column j = U^(j) (column 0 is u); X of shape (n,)
    -> (p + 1,). f.u(X): nu alone, (m,) or a 0-d array. n, p, gain and formula describe the law.
    """

    def __init__(self, spec, gain=None):
        text, path = spec_source(spec)
        self._f = _pbound.Feedback(text, path, _gain_text(gain))

    @property
    def n(self):
        return self._f.n

    @property
    def p(self):
        return self._f.p

    @property
    def gain(self):
        """"lambda = 13/2" or "beta = 7/20": the gain of the law."""
        return self._f.gain

    @property
    def formula(self):
        return self._f.description

    def __call__(self, X):
        return self._f.evaluate(X, True)

    def u(self, X):
        return self._f.evaluate(X, False)

    def __repr__(self):
        return f"Feedback(n={self.n}, p={self.p}, {self.gain})"


def feedback(spec, gain=None):
    """The spec's certified feedback as a vectorized callable (see Feedback); gain as in certify."""
    return Feedback(spec, gain)
