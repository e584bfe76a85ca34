"""Every result of the package is the CLI's --json object, on every example."""
import fractions
import json

import numpy as np
import pytest

import pbound
from conftest import CERTIFIABLE, EXAMPLES, FAILING_FEEDBACKS, SOURCE_DIR, cli_error, cli_json, run_cli, without_times

ids = [e.stem for e in CERTIFIABLE]


@pytest.mark.parametrize("path", CERTIFIABLE, ids=ids)
def test_certify_is_the_cli_json_from_a_path_and_from_a_dict(path):
    expected = cli_json("certify", path)
    assert pbound.certify(path).to_dict() == expected
    assert pbound.certify(json.loads(path.read_text())).to_dict() == expected


@pytest.mark.parametrize("path", CERTIFIABLE, ids=ids)
def test_tune_is_the_cli_json(path):
    assert without_times(pbound.tune(str(path)).to_dict()) == without_times(cli_json("tune", path))


@pytest.mark.parametrize("name", sorted(FAILING_FEEDBACKS))
def test_certify_of_a_failing_feedback_raises_the_cli_message(name):
    path = SOURCE_DIR / "examples" / name
    with pytest.raises(pbound.InputError) as e:
        pbound.certify(path)
    assert str(e.value) == cli_error("certify", path)


@pytest.mark.parametrize("path", EXAMPLES, ids=[e.stem for e in EXAMPLES])
def test_measure_is_the_cli_json(path):
    args = ["--max-evals", "2000"]
    got = pbound.measure(path, max_evals=2000).to_dict()
    assert without_times(got) == without_times(cli_json("measure", path, *args))


def test_exact_values_are_the_cli_exact_strings_as_fractions():
    path = SOURCE_DIR / "examples" / "triple_integrator.json"
    cli = cli_json("certify", path, "--lambda", "18")
    c = pbound.certify(path, gain=18)
    assert c.gain_name == "lambda" and c.gain == fractions.Fraction(18)
    assert c.status == cli["status"] == "CERTIFIED" and c.certified
    assert c.lambda_min == fractions.Fraction(cli["lambda_min"]) and type(c.lambda_min) is fractions.Fraction
    assert c.lambda_min_float == cli["lambda_min_float"] and type(c.lambda_min_float) is float
    root = c.lambda_min_root
    assert root.polynomial == [fractions.Fraction(x) for x in cli["lambda_min_root"]["polynomial"]]
    # lambda_min is rounded up from the root: at or above its isolating interval, and close.
    assert root.isolating_interval[1] <= c.lambda_min <= root.isolating_interval[1] * (1 + fractions.Fraction(1, 10**12))
    for order, b in zip(c.orders[1:], cli["bounds"]):
        assert order.value == fractions.Fraction(b["value"]) and order.holds == b["holds"]
        assert order.coefficients == [fractions.Fraction(x) for x in b["coefficients"]]
        assert isinstance(order.coefficients_float, np.ndarray)
    assert c.feedback.k == [[fractions.Fraction(x) for x in row] for row in cli["feedback"]["k"]]


def test_tight_certify_is_the_cli_json_with_witnesses_as_arrays():
    path = SOURCE_DIR / "examples" / "triple_integrator.json"
    cli = cli_json("certify", path, "--tight", "--threads", "1", "--gap", "0.05", "--quiet")
    c = pbound.certify(path, tight=True, gap=0.05, threads=1)
    assert without_times(c.to_dict()) == without_times(cli)
    assert c.verdict == cli["tight"]["status"] == "CERTIFIED" and c.certified
    witnessed = [b for b in c.bounds if "witness" in b]
    assert witnessed, "a tight order has a witness"
    for b in witnessed:
        assert isinstance(b.witness_float, np.ndarray) and b.witness_float.shape == (3,)
        assert all(type(w) is fractions.Fraction for w in b.witness)
        np.testing.assert_array_equal(b.witness_float, [float(w) for w in b.witness])
        assert b.lower <= b.upper
    np.testing.assert_array_equal(c.witnesses[witnessed[0].order], witnessed[0].witness_float)


def test_tight_tune_is_the_cli_json():
    path = SOURCE_DIR / "examples" / "harmonic_oscillator.json"
    cli = cli_json("tune", path, "--tight", "--threads", "1", "--bracket", "0.05", "--quiet")
    t = pbound.tune(path, tight=True, bracket=0.05, threads=1)
    assert without_times(t.to_dict()) == without_times(cli)
    assert t.gain_name == "beta" and t.gain == fractions.Fraction(cli["beta"])


def test_a_proof_log_written_by_certify_is_checked_as_the_cli_checks_it(tmp_path):
    log = tmp_path / "oscillator.jsonl"
    pbound.certify(SOURCE_DIR / "examples" / "harmonic_oscillator.json", proof_log=log)
    assert log.exists() and (tmp_path / "oscillator.md").exists()
    report = pbound.check(log)
    assert report.ok and report.exit_code == 0
    assert without_times(report.to_dict()) == without_times(cli_json("check", log))


def test_check_of_a_forged_log_fails_as_the_cli_says(tmp_path):
    log = tmp_path / "forged.jsonl"
    pbound.certify(SOURCE_DIR / "examples" / "triple_integrator.json", proof_log=log)
    lines = log.read_text().splitlines()
    forged = [line.replace('"13/2"', '"6"', 1) if '"13/2"' in line else line for line in lines]
    assert forged != lines
    log.write_text("\n".join(forged) + "\n")
    report = pbound.check(log)
    cli = run_cli("check", log, "--json")
    assert report.exit_code == cli.returncode != 0
    assert without_times(report.to_dict()) == without_times(json.loads(cli.stdout))


@pytest.mark.parametrize("name", ["triple_integrator.json", "harmonic_oscillator.json", "lti_cart_motor.json"])
def test_export_c_is_the_cli_header(name, tmp_path):
    path = SOURCE_DIR / "examples" / name
    header = tmp_path / "c.h"
    r = run_cli("export", path, "--lang", "c", "--name", "ctl", "--derivatives", "-o", header)
    assert r.returncode == 0, r.stderr
    assert pbound.export_c(path, "ctl", derivatives=True) == header.read_text()
