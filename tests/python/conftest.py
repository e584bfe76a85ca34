"""Shared helpers of the Python tests: the CLI (PBOUND_BINARY) run side by side with the package."""
import json
import os
import subprocess
from pathlib import Path

import pytest

SOURCE_DIR = Path(os.environ.get("PBOUND_SOURCE_DIR", Path(__file__).resolve().parents[2]))
BINARY = os.environ.get("PBOUND_BINARY", str(SOURCE_DIR / "build" / "pbound"))
EXAMPLES = sorted((SOURCE_DIR / "examples").glob("*.json"))
# The paper's two feedbacks that are not p-bounded have no certificate (certify refuses them).
FAILING_FEEDBACKS = {"ssy_double_integrator.json", "oscillator_saturated.json"}
CERTIFIABLE = [e for e in EXAMPLES if e.name not in FAILING_FEEDBACKS]
ERROR_PREFIX = "pbound: error: "


def run_cli(*args):
    return subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True, timeout=600)


def cli_json(*args):
    """The CLI's --json output for these arguments (asserting exit code 0)."""
    r = run_cli(*args, "--json")
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def cli_error(*args):
    """The CLI's one error line without its prefix (asserting exit code 2)."""
    r = run_cli(*args)
    assert r.returncode == 2, (r.stdout, r.stderr)
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(ERROR_PREFIX), r.stderr
    return lines[0][len(ERROR_PREFIX):]


def without_times(v):
    """A --json object without its wall-clock fields (seconds), which differ between two runs."""
    if isinstance(v, dict):
        return {k: without_times(x) for k, x in v.items() if k != "seconds"}
    if isinstance(v, list):
        return [without_times(x) for x in v]
    return v


@pytest.fixture
def example():
    return lambda name: SOURCE_DIR / "examples" / name
