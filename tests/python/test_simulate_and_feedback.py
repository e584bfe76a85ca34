"""Simulations as numpy arrays, and the vectorized feedback, against the CLI's simulate CSV."""
import json
import threading

import numpy as np
import pytest

import pbound
from conftest import SOURCE_DIR, cli_json, run_cli

TRIPLE = SOURCE_DIR / "examples" / "triple_integrator.json"
OSCILLATOR = SOURCE_DIR / "examples" / "harmonic_oscillator.json"


def cli_runs(path, tmp_path, *args):
    """The CLI's simulate CSV, split by run: (t, x, U) arrays per run."""
    csv = tmp_path / "run.csv"
    r = run_cli("simulate", path, "--csv", csv, *args)
    assert r.returncode == 0, r.stderr
    header = csv.read_text().splitlines()[0].split(",")
    data = np.loadtxt(csv, delimiter=",", skiprows=1, ndmin=2)
    n = sum(1 for h in header if h.startswith("x"))
    runs = []
    for k in np.unique(data[:, 0]):
        rows = data[data[:, 0] == k]
        runs.append((rows[:, 1], rows[:, 2:2 + n], rows[:, 2 + n:]))
    return runs


@pytest.mark.parametrize("path,x0,t_end", [(TRIPLE, [[446.7937, -69.875, 11.05], [-100, 20, -3]], 60),
                                           (OSCILLATOR, [[2, -2]], 30)], ids=["triple_integrator", "oscillator"])
def test_simulate_arrays_are_the_cli_csv_and_the_summary_its_json(path, x0, t_end, tmp_path):
    x0_args = [a for row in x0 for a in ("--x0", ",".join(map(repr, row)))]
    sim = pbound.simulate(path, x0=x0, t_end=t_end)
    expected = cli_runs(path, tmp_path, *x0_args, "--t-end", t_end)
    assert len(sim.runs) == len(expected) == len(x0)
    for run, (t, x, U) in zip(sim.runs, expected):
        np.testing.assert_array_equal(run["t"], t)
        np.testing.assert_array_equal(run["x"], x)
        np.testing.assert_array_equal(run["U"], U)
        np.testing.assert_array_equal(run["max_abs"], np.abs(U).max(axis=0))
    assert sim.to_dict() == cli_json("simulate", path, *x0_args, "--t-end", t_end)


def test_simulate_without_x0_runs_the_spec_state_and_its_tenths_to_the_spec_horizon():
    sim = pbound.simulate(TRIPLE)
    x0 = np.array([446.7937, -69.875, 11.05])
    assert len(sim.runs) == 10
    for k, run in enumerate(sim.runs):
        np.testing.assert_array_equal(run["x0"], x0 if k == 0 else x0 * ((10 - k) / 10.0))
        assert run["t"][-1] == sim.t_end == 100


def test_feedback_gives_the_jets_the_simulation_recorded(tmp_path):
    sim = pbound.simulate(TRIPLE, x0=[446.7937, -69.875, 11.05], t_end=40)
    f = pbound.feedback(TRIPLE)
    assert (f.n, f.p, f.gain) == (3, 2, "lambda = 13/2")
    run = sim.runs[0]
    D = f(run["x"])
    assert D.shape == run["U"].shape
    np.testing.assert_allclose(D, run["U"], rtol=1e-12, atol=1e-300)
    np.testing.assert_array_equal(f.u(run["x"]), D[:, 0])
    np.testing.assert_array_equal(f(run["x"][5]), D[5])


def test_feedback_rejects_states_of_the_wrong_dimension():
    f = pbound.feedback(OSCILLATOR)
    with pytest.raises(pbound.InputError, match=r"shape \(m, 2\)"):
        f(np.zeros((4, 3)))


def test_feedback_releases_the_gil_while_it_evaluates():
    f = pbound.feedback(TRIPLE)
    X = np.random.default_rng(1).normal(scale=50, size=(3_000_000, 3))
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(1)
            stop.wait(0.001)

    started = threading.Event()
    t = threading.Thread(target=lambda: (started.set(), count()))
    t.start()
    started.wait()
    before = len(ticks)
    f(X)
    during = len(ticks) - before
    stop.set()
    t.join()
    assert during >= 10, f"the other thread ran {during} times during the call"
