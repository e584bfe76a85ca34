"""The form of a proof log (docs/proof-format.md): lines, the header, exact values, statements."""
import json
import os
import re
import sys
from fractions import Fraction

sys.set_int_max_str_digits(0)

MAX_DEPTH = 32
MAX_FILE = 2 * 1024 ** 3
MAX_RATIONAL_CHARS = 2 ** 20
INT_LIMIT = 10 ** 6


class NotAProofLog(Exception):
    """Exit 2: the file is not a proof log."""


class FactFails(Exception):
    """Exit 1: a fact (or the end of the log) fails."""


def fail(msg):
    raise FactFails(msg)


def _depth(line):
    depth = best = 0
    in_str = esc = False
    for ch in line:
        if in_str:
            if esc:
                esc = False
            elif ch == "\\":
                esc = True
            elif ch == '"':
                in_str = False
        elif ch == '"':
            in_str = True
        elif ch in "[{":
            depth += 1
            best = max(best, depth)
        elif ch in "]}":
            depth -= 1
    return best


def _no_repeated_keys(pairs):
    keys = [k for k, _ in pairs]
    if len(set(keys)) != len(keys):
        dup = next(k for k in keys if keys.count(k) > 1)
        raise NotAProofLog(f"an object names the key {dup!r} twice")
    return dict(pairs)


def _no_constant(name):
    raise NotAProofLog(f"{name} is not JSON")


def read_lines(path):
    """The JSON values of the file's non-blank lines, with their line numbers."""
    if not os.path.exists(path):
        raise NotAProofLog("no such file")
    if not os.path.isfile(path):
        raise NotAProofLog("not a regular file")
    if os.path.getsize(path) > MAX_FILE:
        raise NotAProofLog("file above 2 GiB")
    with open(path, "rb") as f:
        raw = f.read()
    values = []
    for number, line in enumerate(raw.split(b"\n"), start=1):
        if b"\0" in line:
            raise NotAProofLog(f"line {number} holds a NUL byte")
        try:
            text = line.decode("utf-8")
        except UnicodeDecodeError:
            raise NotAProofLog(f"line {number} is not UTF-8")
        if not text.strip():
            continue
        if _depth(text) > MAX_DEPTH:
            raise NotAProofLog(f"line {number} is nested deeper than {MAX_DEPTH} levels")
        try:
            value = json.loads(text, object_pairs_hook=_no_repeated_keys,
                               parse_constant=_no_constant)
        except json.JSONDecodeError as e:
            raise NotAProofLog(f"line {number} is not JSON: {e.msg}")
        values.append((number, value))
    return values


def check_header(value):
    if not isinstance(value, dict) or set(value) != {"format", "version", "producer"}:
        raise NotAProofLog("the first line is not the header {format, version, producer}")
    if value["format"] != "pbound-proof-log":
        raise NotAProofLog(f"format {value['format']!r} is not pbound-proof-log")
    v = value["version"]
    if isinstance(v, bool) or not isinstance(v, int) or v not in (2, 3):
        raise NotAProofLog(f"version {v!r} is not read by this checker (it reads 2 and 3)")
    if not isinstance(value["producer"], str):
        raise NotAProofLog("producer is not a string")


FACT_KEYS = {"id", "rule", "cites", "data", "statement"}


def check_fact_shape(value, number):
    if not isinstance(value, dict):
        raise NotAProofLog(f"line {number} is not a JSON object")
    # A missing or extra key makes the file no proof log.
    if set(value) != FACT_KEYS:
        extra = sorted(set(value) - FACT_KEYS)
        missing = sorted(FACT_KEYS - set(value))
        raise NotAProofLog(f"line {number}: a fact has exactly the keys id, rule, cites, data, "
                           f"statement (extra {extra}, missing {missing})")
    if not isinstance(value["id"], str) or not isinstance(value["rule"], str) \
            or not isinstance(value["statement"], str) \
            or not isinstance(value["data"], dict) \
            or not isinstance(value["cites"], list) \
            or not all(isinstance(c, str) for c in value["cites"]):
        raise NotAProofLog(f"line {number}: a fact's keys have the wrong JSON kinds")


# ---- exact values ---------------------------------------------------------------------------

_RATIONAL = re.compile(r"(0|-?[1-9][0-9]*)(?:/([1-9][0-9]*))?")


def rational(v, what="a rational"):
    if not isinstance(v, str):
        fail(f"{what} is not a JSON string")
    if len(v) > MAX_RATIONAL_CHARS:
        fail(f"{what} is longer than 2^20 characters")
    m = _RATIONAL.fullmatch(v)
    if not m:
        fail(f"{what} {v[:40]!r} is not an exact rational (0, an integer, or p/q)")
    p = int(m.group(1))
    if m.group(2) is None:
        return Fraction(p)
    q = int(m.group(2))
    if q < 2:
        fail(f"{what} {v!r} has a denominator below 2")
    f = Fraction(p, q)
    if f.denominator != q:
        fail(f"{what} {v!r} is not in lowest terms")
    return f


def integer(v, what="an int"):
    if isinstance(v, bool) or not isinstance(v, int):
        fail(f"{what} is not a JSON integer")
    if not -INT_LIMIT <= v <= INT_LIMIT:
        fail(f"{what} {v} is out of range [-10^6, 10^6]")
    return v


def boolean(v, what="a bool"):
    if not isinstance(v, bool):
        fail(f"{what} is not true or false")
    return v


def string(v, what="a string"):
    if not isinstance(v, str):
        fail(f"{what} is not a string")
    return v


def rational_list(v, what="a list of rationals"):
    if not isinstance(v, list):
        fail(f"{what} is not a list")
    return [rational(x, what) for x in v]


def interval(v, what="an interval"):
    if not isinstance(v, list) or len(v) != 2:
        fail(f"{what} is not [lo, hi]")
    lo, hi = rational(v[0], what), rational(v[1], what)
    if lo > hi:
        fail(f"{what} has lo > hi")
    return (lo, hi)


def matrix(v, what="a matrix"):
    if not isinstance(v, list):
        fail(f"{what} is not a list of rows")
    return [rational_list(r, what) for r in v]


def listv(v, what="a list"):
    if not isinstance(v, list):
        fail(f"{what} is not a list")
    return v


def objectv(v, what="an object"):
    if not isinstance(v, dict):
        fail(f"{what} is not an object")
    return v


def rational_list_or_null(v, what="a list of rationals or null"):
    return None if v is None else rational_list(v, what)


PARSERS = {
    "rational[]|null": rational_list_or_null,
    "int": integer, "bool": boolean, "string": string, "rational": rational,
    "rational[]": rational_list, "poly": rational_list, "interval": interval, "matrix": matrix,
    "list": listv, "object": objectv,
}


def parse_data(data, fields):
    """fields: {name: (type, optional, informational)}. Returns the parsed data."""
    for k in data:
        if k not in fields:
            fail(f"data field {k!r} is not a field of this rule")
    out = {}
    for name, (kind, optional, _info) in fields.items():
        if name not in data:
            if not optional:
                fail(f"data field {name!r} is missing")
            continue
        out[name] = PARSERS[kind](data[name], name)
    return out


# ---- statements -----------------------------------------------------------------------------

def fmt_q(q):
    q = Fraction(q)
    return str(q.numerator) if q.denominator == 1 else f"{q.numerator}/{q.denominator}"


def render_value(v):
    if v is None:
        return "null"
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, list):
        return "[" + ", ".join(render_value(x) for x in v) + "]"
    if isinstance(v, (int, str)):
        return str(v)
    return json.dumps(v, separators=(",", ":"))


def dec(q, direction="nearest"):
    """|q| to 10 significant digits: rounded half up ("nearest"), or so that the printed number
    is <= q ("down") or >= q ("up")."""
    q = Fraction(q)
    if q == 0:
        return "0"
    neg = q < 0
    a = abs(q)
    e = len(str(a.numerator)) - len(str(a.denominator))
    while Fraction(10) ** e > a:
        e -= 1
    while Fraction(10) ** (e + 1) <= a:
        e += 1
    shift = 9 - e
    scaled = a * Fraction(10) ** shift
    digits = int(scaled)
    frac = scaled - digits
    # |q| is rounded; for a negative q, printing >= q means rounding |q| down, and conversely.
    magnitude = {"nearest": "nearest", "down": "up" if neg else "down", "up": "down" if neg else "up"}[direction]
    if (magnitude == "nearest" and frac >= Fraction(1, 2)) or (magnitude == "up" and frac > 0):
        digits += 1
    if digits == 10 ** 10:
        digits //= 10
        shift -= 1
    s = str(digits)
    if shift <= 0:
        text = s + "0" * (-shift)
    else:
        if len(s) <= shift:
            s = "0" * (shift - len(s) + 1) + s
        text = s[:-shift] + "." + s[-shift:]
        text = text.rstrip("0").rstrip(".")
    return ("-" if neg else "") + text


def poly_text(coeffs, var):
    parts = []
    for k, c in enumerate(coeffs):
        c = Fraction(c)
        if c == 0:
            continue
        mono = "" if k == 0 else (var if k == 1 else f"{var}^{k}")
        mag = abs(c)
        body = fmt_q(mag) if k == 0 else (mono if mag == 1 else f"{fmt_q(mag)} {mono}")
        if not parts:
            parts.append(("-" if c < 0 else "") + body)
        else:
            parts.append((" - " if c < 0 else " + ") + body)
    return "".join(parts) if parts else "0"


_PLACEHOLDER = re.compile(r"\$(dec_down|dec_up|dec|poly|dim)\(([A-Za-z0-9_]+)(?:,([A-Za-z0-9_]+))?\)|\$([A-Za-z0-9_]+)")


def render(template, data):
    def sub(m):
        if m.group(1):
            fn, name, var = m.group(1), m.group(2), m.group(3)
            v = data.get(name)
            if fn in ("dec", "dec_down", "dec_up"):
                return dec(rational(v, name), {"dec": "nearest", "dec_down": "down", "dec_up": "up"}[fn])
            if fn == "poly":
                return poly_text(rational_list(v, name), var)
            return str(len(v)) if isinstance(v, list) else "0"
        name = m.group(4)
        return render_value(data.get(name))
    return _PLACEHOLDER.sub(sub, template)
