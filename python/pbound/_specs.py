"""Specs from Python values: exact numbers, dicts, paths and the builders chain, skew, lti.

A spec reaches the engine as the JSON text of the CLI's spec files (docs/output-format.md,
"Numbers in specs"), so it means exactly what the same file would mean. Numbers:

- int, numpy integer: the integer;
- fractions.Fraction: the fraction, written "p/q";
- str: the decimal or fraction it holds ("0.1" is 1/10, "1/12");
- decimal.Decimal: its decimal text;
- float, numpy floating: the decimal of its shortest repr, read exactly: 0.1 is 1/10, not the
  double nearest to 0.1 (which is 0.1000000000000000055511151231257827...). repr(x) is the
  shortest decimal that rounds to x, so the number is the one the user typed.
"""
import decimal
import fractions
import json
import numbers
import os

from ._pbound import InputError


def exact_text(value, field):
    """The spec text of one exact number (see the module's docstring); InputError otherwise."""
    if isinstance(value, bool):
        raise InputError(f"{field}: must be a number, got a bool")
    if isinstance(value, numbers.Integral):
        return int(value)
    if isinstance(value, fractions.Fraction):
        return str(value)
    if isinstance(value, str):
        return value
    if isinstance(value, decimal.Decimal):
        if not value.is_finite():
            raise InputError(f"{field}: must be a finite number, got {value}")
        return str(value)
    if isinstance(value, numbers.Real):
        x = float(value)
        if x != x or x in (float("inf"), float("-inf")):
            raise InputError(f"{field}: must be a finite number, got {x!r}")
        return repr(x)
    raise InputError(f"{field}: must be a number (int, Fraction, decimal string or float), got {type(value).__name__}")


def exact_list(values, field):
    """A vector or matrix (list, tuple or numpy array) of exact numbers, entry by entry."""
    if hasattr(values, "tolist") and not isinstance(values, (str, bytes)):
        values = values.tolist()  # numpy arrays and scalars
    if isinstance(values, (list, tuple)):
        return [exact_list(v, f"{field}[{i}]") for i, v in enumerate(values)]
    return exact_text(values, field)


def _plain(value, field="spec"):
    """A dict spec with every Fraction, Decimal, numpy value and array made plain JSON."""
    if isinstance(value, dict):
        return {str(k): _plain(v, f"{field}.{k}" if field != "spec" else str(k)) for k, v in value.items()}
    if hasattr(value, "tolist") and not isinstance(value, (str, bytes)):
        return _plain(value.tolist(), field)
    if isinstance(value, (list, tuple)):
        return [_plain(v, f"{field}[{i}]") for i, v in enumerate(value)]
    if value is None or isinstance(value, (bool, str)):
        return value
    if isinstance(value, (numbers.Real, decimal.Decimal)):
        return exact_text(value, field)
    raise InputError(f"{field}: a spec holds numbers, strings, lists and dicts, got {type(value).__name__}")


def spec_source(spec):
    """(JSON text, path) for the engine: text for a dict, the path for a file (text empty)."""
    if isinstance(spec, (str, os.PathLike)):
        return "", os.fspath(spec)
    if isinstance(spec, dict):
        return json.dumps(_plain(spec)), ""
    raise InputError(f"spec: must be a dict (a spec's JSON structure) or a path, got {type(spec).__name__}")


def _saturation(saturation):
    if isinstance(saturation, str):
        return {"type": saturation}
    if isinstance(saturation, (list, tuple)):
        return [_saturation(s) for s in saturation]
    return _plain(saturation, "saturation")


def _common(spec, p, R, gain_key, gain, name, simulation):
    spec["p"] = p
    spec["R"] = exact_list(R, "R")
    if gain is not None:
        spec[gain_key] = exact_text(gain, gain_key)
    if name is not None:
        spec["name"] = name
    if simulation is not None:
        spec["simulation"] = _plain(simulation, "simulation")
    return spec


def chain(n, p, R, saturation="paper_quartic", mu_max=None, gain=None, *, name=None, simulation=None):
    """The integrator chain x_i' = x_{i+1}, x_n' = u (Theorem 1) as a spec dict.

    n, p: the dimension and the highest order bounded; R: the bounds R_0..R_p (exact numbers);
    saturation: a saturation's type ("paper_quartic"), a saturation dict ({"type": "hermite",
    "p": 2, "sigma_max": 2, "L": 1, "S": 3, "alpha": 1}), or a list of n of them (level 1
    first); mu_max: mu_1^max..mu_{n-1}^max (default: the README's); gain: lambda (default: the
    smallest certified); name: the spec's name; simulation: its simulation block ({"x0": [...],
    "t_end": ...}). Numbers: int, Fraction, decimal string, or float (read exactly from its
    shortest repr).
    """
    spec = {"system": {"type": "integrator_chain", "n": n}, "saturation": _saturation(saturation)}
    if mu_max is not None:
        spec["mu_max"] = exact_list(mu_max, "mu_max")
    return _common(spec, p, R, "lambda", gain, name, simulation)


def skew(A, b, p, R, alpha="1/2", gain=None, *, name=None, simulation=None):
    """x' = A x + b u with A' = -A (Theorem 2) as a spec dict: nu(x) = -beta b'x/(1+|x|^2)^alpha.

    A: n x n, b: n (exact numbers, lists or numpy arrays); p, R: as in chain; alpha >= 1/2;
    gain: beta (default: the largest certified); name, simulation as in chain.
    """
    spec = {"system": {"type": "skew_symmetric", "A": exact_list(A, "system.A"), "b": exact_list(b, "system.b")},
            "alpha": exact_text(alpha, "alpha")}
    return _common(spec, p, R, "beta", gain, name, simulation)


def lti(A, b, p, R, saturation=None, mu_max=None, alpha=None, *, lambda_=None, beta=None, metric_scale=None,
        invariant_form=None, name=None, simulation=None):
    """Any single-input x' = A x + b u the paper covers (docs/lti.md) as a spec dict.

    A: n x n, b: n (exact numbers, lists or numpy arrays); p, R: as in chain. The engine reduces
    it to its critical part: an integrator chain (then saturation, mu_max and
    the gain lambda_ apply) or a skew-symmetric system in a metric (alpha, metric_scale or
    invariant_form, the coordinate-free form tune chooses, and the gain beta apply); name,
    simulation as in chain.
    """
    spec = {"system": {"type": "lti", "A": exact_list(A, "system.A"), "b": exact_list(b, "system.b")}}
    if saturation is not None:
        spec["saturation"] = _saturation(saturation)
    if mu_max is not None:
        spec["mu_max"] = exact_list(mu_max, "mu_max")
    if alpha is not None:
        spec["alpha"] = exact_text(alpha, "alpha")
    if metric_scale is not None:
        spec["metric_scale"] = exact_text(metric_scale, "metric_scale")
    if invariant_form is not None:
        spec["invariant_form"] = exact_list(invariant_form, "invariant_form")
    if beta is not None:
        spec["beta"] = exact_text(beta, "beta")
    return _common(spec, p, R, "lambda", lambda_, name, simulation)
