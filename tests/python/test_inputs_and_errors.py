"""Specs from Python values (exact numbers, builders, dicts) and the exceptions of bad input."""
import fractions
import json
import signal
import threading
import os

import numpy as np
import pytest

import pbound
from conftest import SOURCE_DIR, cli_error, cli_json, run_cli

TRIPLE = SOURCE_DIR / "examples" / "triple_integrator.json"


def example(name):
    return json.loads((SOURCE_DIR / "examples" / name).read_text())


def test_chain_builder_with_floats_and_fractions_is_the_example():
    F = fractions.Fraction
    built = pbound.chain(3, 2, [2.0, 20, "18"], mu_max=[F(1, 12), 0.4], gain=6.5,
                         name=example("triple_integrator.json")["name"])
    assert pbound.certify(built).to_dict() == cli_json("certify", TRIPLE)


def test_a_float_is_read_exactly_from_its_shortest_repr():
    spec = example("harmonic_oscillator.json")
    c = pbound.certify(pbound.skew(np.array([[0, 5], [-5, 0]]), [0, 1], 1, [2, 2], alpha=0.5, gain=0.35))
    assert c.beta == fractions.Fraction(7, 20)  # not the double nearest to 0.35
    cli = cli_json("certify", SOURCE_DIR / "examples" / "harmonic_oscillator.json", "--beta", "7/20")
    assert c.to_dict()["bounds"] == cli["bounds"] and c.to_dict()["beta_max"] == cli["beta_max"]
    assert pbound.certify(spec, gain=fractions.Fraction(7, 20)).to_dict() == cli
    assert pbound.exact_text(0.1, "x") == "0.1" and pbound.exact_text(np.float64(1e-3), "x") == "0.001"


def test_skew_builder_is_the_example_certificate():
    spec = example("harmonic_oscillator.json")
    built = pbound.skew([[0, 5], [-5, 0]], [0, 1], 1, ["2", 2], alpha=fractions.Fraction(1, 2), gain="0.35",
                        name=spec["name"], simulation=spec["simulation"])
    assert pbound.certify(built).to_dict() == cli_json("certify", SOURCE_DIR / "examples" / "harmonic_oscillator.json")


def test_lti_builder_is_the_example_certificate():
    spec = example("lti_double_integrator_rotated.json")
    A = np.array([[fractions.Fraction(x) for x in row] for row in spec["system"]["A"]], dtype=object)
    built = pbound.lti(A, spec["system"]["b"], 2, [2, 20, 18], saturation="paper_quartic", mu_max=["1/12", "2/5"],
                       lambda_="13/2", name=spec["name"])
    assert pbound.certify(built).to_dict() == cli_json("certify", SOURCE_DIR / "examples" / "lti_double_integrator_rotated.json")


@pytest.mark.parametrize("change", [
    lambda s: s.update(p=-1),
    lambda s: s.update(R=["2", "20"]),
    lambda s: s.update(saturaton={"type": "paper_quartic"}),
    lambda s: s.update(mu_max=["1/12", "9/10"]),
    lambda s: s["system"].update(n="three"),
], ids=["negative p", "too few bounds", "misspelled key", "mu_max too large", "n not a number"])
def test_bad_input_raises_the_cli_one_line_message(change, tmp_path):
    spec = example("triple_integrator.json")
    change(spec)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(spec))
    expected = cli_error("certify", path)
    with pytest.raises(pbound.InputError) as from_dict:
        pbound.certify(spec)
    with pytest.raises(pbound.InputError) as from_path:
        pbound.certify(path)
    assert str(from_dict.value) == str(from_path.value) == expected


def test_a_malformed_file_and_a_bad_gain_raise_the_cli_message(tmp_path):
    path = tmp_path / "broken.json"
    path.write_text('{"system": ')
    with pytest.raises(pbound.InputError) as e:
        pbound.certify(path)
    assert str(e.value) == cli_error("certify", path)
    with pytest.raises(pbound.InputError) as e:
        pbound.certify(TRIPLE, gain="1/2")
    assert str(e.value) == cli_error("certify", TRIPLE, "--lambda", "1/2")


def test_values_a_spec_cannot_hold_are_refused_before_the_engine():
    with pytest.raises(pbound.InputError, match="R\\[1\\]: must be a finite number"):
        pbound.chain(3, 2, [2, float("nan"), 18])
    with pytest.raises(pbound.InputError, match="spec: must be a dict"):
        pbound.certify(42)


def test_exceptions_form_a_hierarchy():
    assert issubclass(pbound.BudgetExceeded, pbound.InputError)
    assert issubclass(pbound.InputError, ValueError)


def test_version_is_the_cli_version():
    first = run_cli("--version").stdout.splitlines()[0]
    assert first == "pbound " + pbound.__version__


def test_every_public_function_has_a_docstring_naming_its_parameters():
    import inspect
    for name in ["certify", "tune", "measure", "check", "simulate", "export_c", "feedback", "chain", "skew", "lti"]:
        fn = getattr(pbound, name)
        doc = inspect.getdoc(fn)
        assert doc, name
        for p in inspect.signature(fn).parameters:
            if p not in ("spec", "paths"):
                assert p.rstrip("_") in doc, f"{name}: {p} is not documented"


def test_ctrl_c_interrupts_a_tight_search():
    # A search that would run for minutes (a tiny gap, a large box budget): SIGINT stops it.
    timer = threading.Timer(1.0, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            pbound.certify(SOURCE_DIR / "examples" / "skew_two_frequencies.json", tight=True, gap=1e-6,
                           max_boxes=10**9, time_limit=300, threads=1)
    finally:
        timer.cancel()


def test_check_of_a_missing_log_raises_the_cli_message(tmp_path):
    missing = tmp_path / "missing.jsonl"
    with pytest.raises(pbound.InputError) as e:
        pbound.check(missing)
    assert str(e.value) == cli_error("check", missing)


def test_a_design_tuned_by_decay_rate_certifies_again_through_the_lti_builder(tmp_path):
    path = SOURCE_DIR / "examples" / "lti_oscillator_stable_mode_rotated.json"
    spec = example("lti_oscillator_stable_mode_rotated.json")
    tuned = pbound.tune(path).to_dict()
    assert tuned["objective"] == "decay_rate" and tuned["status"] == "CERTIFIED"
    built = pbound.lti(spec["system"]["A"], spec["system"]["b"], spec["p"], spec["R"], alpha=spec["alpha"],
                       invariant_form=tuned["invariant_form"], beta=tuned["beta"])
    cert = pbound.certify(built).to_dict()
    written = tmp_path / "design.json"
    written.write_text(json.dumps(built))
    assert cert == cli_json("certify", written)
    assert cert["status"] == "CERTIFIED"
    gain = pbound.tune(path, objective="gain").to_dict()
    assert gain == cli_json("tune", path, "--objective", "gain")
    with pytest.raises(pbound.InputError) as e:
        pbound.tune(path, objective="fastest")
    assert "objective" in str(e.value)
