"""Results as Python objects over the CLI's --json objects (docs/output-format.md).

The naming rule of the --json output makes the conversion mechanical: a key K with a key
K_float beside it holds an exact value, read here as fractions.Fraction (entry by entry for
lists and matrices); K_float stays a float (or a numpy array for lists). Other lists of numbers
(witnesses, initial states, sups found) are numpy arrays, nested objects are Result objects.
to_dict() returns the --json object itself.
"""
import copy
import fractions
import numbers

import numpy as np

FLOAT_SUFFIX = "_float"


def _fraction(v):
    if isinstance(v, list):
        return [_fraction(x) for x in v]
    if v is None:
        return None
    return fractions.Fraction(v)


def _numbers_only(v):
    return all(isinstance(x, numbers.Real) and not isinstance(x, bool) or x is None for x in v)


def _convert(parent, key):
    v = parent[key]
    if isinstance(parent, dict) and isinstance(key, str) and not key.endswith(FLOAT_SUFFIX) and key + FLOAT_SUFFIX in parent:
        return _fraction(v)
    return _plain_value(v)


def _plain_value(v):
    if isinstance(v, dict):
        return Result(v)
    if isinstance(v, list):
        if v and _numbers_only(v):
            return np.array([np.nan if x is None else x for x in v], dtype=float)
        if v and all(isinstance(x, list) and x and _numbers_only(x) for x in v) and len({len(x) for x in v}) == 1:
            return np.array(v, dtype=float)
        return [_plain_value(x) for x in v]
    return v


class Result:
    """One result of the engine: attribute (or item) access to the fields of the CLI's --json
    object, exact values as Fraction; to_dict() is that object."""

    def __init__(self, data):
        object.__setattr__(self, "_data", data)

    def to_dict(self):
        """The CLI's --json object for this result (a deep copy)."""
        return copy.deepcopy(self._data)

    def keys(self):
        return self._data.keys()

    def __contains__(self, key):
        return key in self._data

    def __getitem__(self, key):
        return _convert(self._data, key)

    def __getattr__(self, name):
        if name.startswith("__") or name not in self._data:
            raise AttributeError(name)
        return _convert(self._data, name)

    def __setattr__(self, name, value):
        raise AttributeError("results are read-only")

    def __dir__(self):
        return sorted(set(super().__dir__()) | set(self._data.keys()))

    def __eq__(self, other):
        return isinstance(other, Result) and self._data == other._data

    def __repr__(self):
        shown = {k: self._data[k] for k in ("status", "method", "system") if k in self._data}
        return f"{type(self).__name__}({shown})"


class _Gained(Result):
    """A result about one gain: lambda (chains) or beta (skew systems)."""

    @property
    def gain_name(self):
        return "lambda" if "lambda" in self._data else "beta"

    @property
    def gain(self):
        return self[self.gain_name]


class Certificate(_Gained):
    """`pbound certify --json` as an object.

    gain_name is "lambda" or "beta", gain its exact value (Fraction), status the exact
    certificate's verdict at that gain ("CERTIFIED" when every order holds), verdict the
    tight one's when tight bounds were computed (else status); orders lists the amplitude and each bound; for
    chains lambda_min (the smallest certified lambda, Fraction rounded up) and lambda_min_root
    (the exact algebraic number); for skew systems beta_max and beta_max_root.
    """

    @property
    def verdict(self):
        """The verdict at the gain: the tight certificate's (tight["status"], combined with the
        exact one order by order) when it was computed, else the exact certificate's status."""
        return self._data["tight"]["status"] if "tight" in self._data else self._data["status"]

    @property
    def certified(self):
        """True when every order is proven at the gain (by verdict)."""
        return self.verdict == "CERTIFIED"

    @property
    def orders(self):
        """[amplitude, bound of order 1, ..., bound of order p] as Result objects."""
        return [self["amplitude"]] + list(self["bounds"])

    @property
    def witnesses(self):
        """Tight certificates: {order j: the state (numpy array) where |U^(j)| reaches the witnessed
        lower bound}, for the orders that have one."""
        return {b["order"]: np.array(b["witness_float"], dtype=float) for b in self._data.get("bounds", []) if "witness_float" in b}


class Tuning(_Gained):
    """`pbound tune --json` as an object: gain (lambda or beta, Fraction on the safe side)."""


class Measurement(Result):
    """`pbound measure --json` as an object (sups found by search: lower bounds)."""


class CheckReport(Result):
    """`pbound check --json` as an object; exit_code is the CLI's (0: every fact re-derived, 1: a
    fact fails, 2: a log unreadable or malformed)."""

    def __init__(self, data, exit_code):
        super().__init__(data)
        object.__setattr__(self, "exit_code", exit_code)

    @property
    def ok(self):
        return self.exit_code == 0


class Simulation(Result):
    """`pbound simulate --json` (the summary) with each run's trajectories: runs[k] has, beside
    the summary's fields, t (k,), x (k, n) and U (k, p + 1), U[:, j] = U^(j) at the recorded
    times (the CSV's columns)."""

    def __init__(self, data, arrays):
        super().__init__(data)
        runs = []
        for summary, a in zip(data["runs"], arrays):
            run = {k: _plain_value(v) for k, v in summary.items()}
            run.update(a)
            runs.append(run)
        object.__setattr__(self, "_runs", runs)

    @property
    def runs(self):
        return self._runs
