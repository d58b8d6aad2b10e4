"""Sweeps on dask.distributed: complete, resumable, exactly once, failures recorded."""

from __future__ import annotations

import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from rotorlab.analyses.sweep import (
    SweepStore,
    apply_parameters,
    case_id,
    definition_key,
    expand_cases,
    expand_tied,
    run_sweep,
)
from rotorlab.definition.sweep import load_sweep
from rotorlab.errors import DefinitionError

DATA = Path(__file__).parents[1] / "data"
SWEEP = DATA / "sweep-12.toml"


def _metrics(store):
    db = SweepStore(store)
    recs = db.records()
    db.close()
    ids = [r["case_id"] for r in recs]
    assert len(ids) == len(set(ids))
    return {
        r["case_id"]: (r["status"], {k: v for k, v in r["metrics"].items() if k != "wall_time_s"})
        for r in recs
    }


@pytest.fixture(scope="module")
def uninterrupted(tmp_path_factory):
    sweep, base = load_sweep(SWEEP)
    store = tmp_path_factory.mktemp("sweep") / "a.sqlite"
    summary = run_sweep(sweep, base, store, workers=2, progress=lambda m: None)
    assert summary["total"] == 12 and summary["computed"] == 12 and summary["failed"] == 0
    return _metrics(store)


def test_twelve_cases_complete_exactly_once(uninterrupted):
    sweep, base = load_sweep(SWEEP)
    digest = definition_key(sweep, base)[1]
    assert set(uninterrupted) == {case_id(expand_tied(sweep, c), digest)
                                  for c in expand_cases(sweep)}  # fmt: skip
    assert all(status == "ok" for status, _ in uninterrupted.values())


def test_killed_worker_loses_nothing(uninterrupted, tmp_path):
    """A worker killed after the third case: all 12 cases, once, as uninterrupted.

    SIGKILL of one of the two workers; Dask reschedules the lost worker's tasks.
    """
    from distributed import Client, LocalCluster

    sweep, base = load_sweep(SWEEP)
    store = tmp_path / "b.sqlite"
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None)
    client = Client(cluster)
    pids = list(client.run(os.getpid).values())
    seen = []

    def progress(message):
        seen.append(message)
        if len(seen) == 4:  # the first line is the plan; then three finished cases
            os.kill(pids[0], signal.SIGKILL)

    try:
        run_sweep(sweep, base, store, client=client, progress=progress)
        assert pids[0] not in set(client.run(os.getpid).values())  # it was killed
    finally:
        client.close()
        cluster.close()
    assert _metrics(store) == uninterrupted


def test_killed_client_resumes_without_recomputing(uninterrupted, tmp_path):
    """A killed `rotorlab sweep` resumes: only the missing cases are computed.

    The command and its local cluster are killed mid-run; the same command then ends
    with a store equal to the uninterrupted run.
    """
    store = tmp_path / "c.sqlite"
    cmd = [sys.executable, "-m", "rotorlab.cli", "sweep", str(SWEEP), "--store", str(store),
           "--workers", "2"]  # fmt: skip
    proc = subprocess.Popen(cmd, start_new_session=True, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)  # fmt: skip
    deadline = time.time() + 120
    n = 0
    while time.time() < deadline:
        if store.exists():
            try:
                n = sqlite3.connect(store).execute("SELECT COUNT(*) FROM cases").fetchone()[0]
            except sqlite3.OperationalError:
                n = 0
        if n >= 4:
            break
        time.sleep(0.2)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    partial = len(_metrics(store))
    assert 4 <= partial < 12
    done = subprocess.run([*cmd, "--json"], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    import json

    summary = json.loads(done.stdout)
    assert summary["computed"] == 12 - partial and summary["already"] == partial
    assert _metrics(store) == uninterrupted


def test_failed_case_is_recorded_with_its_error(tmp_path):
    text = SWEEP.read_text().replace("values = [0.2, 0.6, 1.0]", "values = [0.6, -1.0]")
    text = text.replace("values = [0.0, 0.01]", "values = [0.0]").replace(
        "values = [0.1, 0.2]", "values = [0.1]"
    )
    path = tmp_path / "bad.toml"
    path.write_text(text)
    sweep, base = load_sweep(path)
    summary = run_sweep(sweep, base, tmp_path / "d.sqlite", workers=1, progress=lambda m: None)
    assert summary["total"] == 2 and summary["failed"] == 1
    db = SweepStore(tmp_path / "d.sqlite")
    bad = [r for r in db.records() if r["status"] == "failed"]
    db.close()
    assert "mass" in bad[0]["error"] and bad[0]["params"]["point_masses.M.mass"] == -1.0
    # a re-run does not retry it: it is a result
    again = run_sweep(sweep, base, tmp_path / "d.sqlite", workers=1, progress=lambda m: None)
    assert again["computed"] == 0


def test_parameter_paths():
    rotor = {"point_masses": [{"name": "M", "mass": 0.4, "vertical_offset": 0.01}],
             "blade": {"chord": [0.27, 0.27]}}  # fmt: skip
    r, f = apply_parameters(rotor, {"advance_ratio": 0.1},
                            {"point_masses.M.vertical_offset": 0.02, "blade.chord": 0.3,
                             "flight.advance_ratio": 0.2})  # fmt: skip
    assert r["point_masses"][0]["vertical_offset"] == 0.02 and r["blade"]["chord"] == [0.3, 0.3]
    assert f["advance_ratio"] == 0.2 and rotor["blade"]["chord"] == [0.27, 0.27]
    r, _ = apply_parameters(rotor, {}, {"point_masses.M.mass": 0.0,
                                        "point_masses.M.vertical_offset": 0.02})  # fmt: skip
    assert r["point_masses"] == []
    with pytest.raises(ValueError, match="no item named 'X'"):
        apply_parameters(rotor, {}, {"point_masses.X.mass": 1.0})


def test_bad_sweep_file_names_the_field(tmp_path):
    path = tmp_path / "s.toml"
    path.write_text('name = "x"\nrotor = "bo105-smart"\n[[parameters]]\npath = "a.b"\n')
    with pytest.raises(DefinitionError, match="exactly one of values or range"):
        load_sweep(path)


def test_latin_hypercube_is_seeded_and_in_range(tmp_path):
    text = ('name = "lhs"\nrotor = "bo105-smart"\ndesign = "latin-hypercube"\nsamples = 10\n'
            'seed = 3\n[[parameters]]\npath = "point_masses.M.mass"\nrange = [0.1, 1.5]\n')  # fmt: skip
    path = tmp_path / "lhs.toml"
    path.write_text(text)
    sweep, _ = load_sweep(path)
    a, b = expand_cases(sweep), expand_cases(sweep)
    values = sorted(c["point_masses.M.mass"] for c in a)
    assert a == b and len(a) == 10 and 0.1 <= values[0] and values[-1] <= 1.5
    # one sample in each tenth of the range (the hypercube's stratification)
    bins = sorted(int((v - 0.1) / 0.14) for v in values)
    assert bins == list(range(10))


def test_optimizer_improves_on_its_start_within_the_limits(tmp_path):
    """COBYLA through a Dask client ends no worse than its start, inside the bounds.

    Every evaluation is stored.
    """
    from distributed import Client, LocalCluster

    from rotorlab.analyses.sweep import optimize

    text = (
        'name = "opt"\nrotor = "bo105-smart"\nanalyses = ["morph", "trim", "stability"]\n'
        "harmonics = 5\n"
        '[[parameters]]\npath = "point_masses.M.vertical_offset"\nrange = [0.0, 0.03]\n'
        "[limits]\nmax_least_damping_per_s = -0.05\nmax_vertical_4rev_N = 200.0\nmax_delta_theta_deg = 0.0\n"
    )
    path = tmp_path / "opt.toml"
    path.write_text(text)
    sweep, base = load_sweep(path)
    store = tmp_path / "opt.sqlite"
    with LocalCluster(n_workers=1, threads_per_worker=1, dashboard_address=None) as cluster:
        with Client(cluster) as client:
            said = []
            res = optimize(sweep, base, client, max_evaluations=5, store=store,
                           progress=said.append)  # fmt: skip
    # one progress line per evaluation, with what it found
    assert len(said) == res["evaluations"] and all("Delta theta" in m for m in said)
    start = res["history"][0]["metrics"]["delta_theta_deg"]
    assert res["metrics"]["delta_theta_deg"] <= start
    assert 0.0 <= res["params"]["point_masses.M.vertical_offset"] <= 0.03
    assert res["feasible"]
    assert len(_metrics(store)) == res["evaluations"] <= 7


def test_metrics_keeps_a_subset(tmp_path):
    from rotorlab.analyses.sweep import evaluate_case

    text = SWEEP.read_text().replace('analyses = ["trim"]', 'analyses = ["trim", "hub_loads"]\n'
                                     'metrics = ["vertical_4rev_N"]')  # fmt: skip
    path = tmp_path / "m.toml"
    path.write_text(text)
    sweep, base = load_sweep(path)
    out = evaluate_case(sweep.model_dump_json(), str(base), expand_cases(sweep)[0])
    assert set(out) == {"vertical_4rev_N", "wall_time_s"} and out["vertical_4rev_N"] > 0


def test_existing_scheduler_is_used_unchanged(tmp_path):
    """With --scheduler ADDRESS the sweep runs on that cluster and leaves it as it was."""
    from distributed import Client, LocalCluster

    text = SWEEP.read_text().replace("values = [0.2, 0.6, 1.0]", "values = [0.2, 0.6]")
    text = text.replace("values = [0.0, 0.01]", "values = [0.0]").replace(
        "values = [0.1, 0.2]", "values = [0.1]"
    )
    path = tmp_path / "two.toml"
    path.write_text(text)
    sweep, base = load_sweep(path)
    with LocalCluster(n_workers=1, threads_per_worker=1, dashboard_address=None) as cluster:
        with Client(cluster) as watcher:
            before = set(watcher.scheduler_info()["workers"])
            summary = run_sweep(sweep, base, tmp_path / "e.sqlite",
                                scheduler=cluster.scheduler_address, progress=lambda m: None)  # fmt: skip
            assert summary["computed"] == 2 and summary["failed"] == 0
            assert set(watcher.scheduler_info()["workers"]) == before


TIED = """name = "pairs"
rotor = "bo105-smart"
analyses = ["trim"]
metrics = ["theta0_deg"]
harmonics = 4
[[parameters]]
path = "flight.advance_ratio"
values = [0.15, 0.25]
tied = { "flight.shaft_tilt_deg" = [2.0, 4.0] }
"""


def test_tied_flight_pairs_set_each_advance_ratio_with_its_shaft_tilt(tmp_path):
    """A tied path takes its own value at the same index (the seed's mu/shaft-tilt pairs)."""
    import math

    from rotorlab.analyses.sweep import evaluate_case, expand_tied
    from rotorlab.analyses.trim import TrimSettings, flight_condition, trim
    from rotorlab.definition import load_rotor

    path = tmp_path / "pairs.toml"
    path.write_text(TIED)
    sweep, base = load_sweep(path)
    cases = expand_cases(sweep)
    tilts = [expand_tied(sweep, c)["flight.shaft_tilt_deg"] for c in cases]
    assert [c["flight.advance_ratio"] for c in cases] == [0.15, 0.25] and tilts == [2.0, 4.0]
    from rotorlab.results.sweep_plots import write_table

    rows = [{"case_id": case_id(c), "params": c, "status": "ok", "metrics": {}, "error": None}
            for c in cases]  # fmt: skip
    table = write_table(rows, tmp_path / "cases.csv", sweep).read_text().splitlines()
    assert "flight.shaft_tilt_deg" in table[0] and table[2].split(",")[1:3] == ["0.25", "4.0"]
    got = evaluate_case(sweep.model_dump_json(), str(base), cases[1])["theta0_deg"]
    direct = trim(load_rotor("bo105-smart"), flight_condition(0.25, 4.0), sweep.target,
                  settings=TrimSettings(harmonics=4))  # fmt: skip
    assert got == pytest.approx(math.degrees(direct.controls["theta0"]), abs=1e-9)


@pytest.mark.parametrize(
    ("line", "message"),
    [
        ('tied = { "flight.shaft_tilt_deg" = [2.0] }', "has 1 values, must have 2"),
        ('tied = { "flight.advance_ratio" = [2.0, 4.0] }', "listed twice"),
    ],
)
def test_bad_tied_parameters_name_the_problem(tmp_path, line, message):
    path = tmp_path / "bad.toml"
    path.write_text(TIED.replace('tied = { "flight.shaft_tilt_deg" = [2.0, 4.0] }', line))
    with pytest.raises(DefinitionError, match=message):
        load_sweep(path)


def test_tied_needs_values_not_a_range(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text(TIED.replace("values = [0.15, 0.25]", "range = [0.15, 0.25]"))
    with pytest.raises(DefinitionError, match="tied needs values"):
        load_sweep(path)


def test_claims_case_reproduces_the_studys_claims(smoke_study):
    """A ``seed_claims`` case at the bundled inputs judges what the study judges.

    Two paths to the same numbers: the sweep's case (its own trims, in this process) and
    the smoke study's ``results.json`` (worker processes, the study's records); every
    claim the study's linear-inflow cases measure must agree to round-off.  A blade factor
    of exactly 1 on both rotors exercises the shared-parameter path without changing them.
    """
    import json

    from rotorlab.analyses.sweep import evaluate_case
    from rotorlab.definition.sweep import SweepDefinition

    sweep = SweepDefinition(
        name="claims-check", rotor="bo105-smart", reference_rotor="bo105-baseline",
        analyses=["seed_claims"], harmonics=5,
        parameters=[{"path": "blade.mass_per_length", "values": [1.0], "scale": True,
                     "applies_to": "both"}],
    )  # fmt: skip
    m = evaluate_case(sweep.model_dump_json(), str(DATA), {"blade.mass_per_length": 1.0})
    ours = {c["key"]: c for c in m["claims"]}
    study = {
        c["key"]: c for c in json.loads((smoke_study / "results.json").read_text())["seed_claims"]
    }
    compared = 0
    for key, c in study.items():
        lin = {k: v for k, v in c["values"].items() if k.endswith("linear")}
        if not lin:
            continue  # linear against free wake: the sweep runs linear inflow only
        np.testing.assert_allclose(np.ravel(list(ours[key]["values"].values())),
                                   np.ravel(list(lin.values())), rtol=1e-7, atol=1e-9)  # fmt: skip
        compared += 1
    assert compared == 9
    assert m["claims_measured"] == 9  # the free-wake claim needs free-wake cases
    assert m["claims_misfit"] == pytest.approx(
        sum(c["distance"] for c in m["claims"] if c["distance"] is not None)
    )


def test_bundled_sweeps_load_and_expand():
    """Every bundled sweep is valid; the claims search is the stated hypercube."""
    from importlib import resources

    names = sorted(f.name[:-5] for f in (resources.files("rotorlab.data") / "sweeps").iterdir()
                   if f.name.endswith(".toml"))  # fmt: skip
    assert {"seed-claims-search", "seed-section2-gaps"} <= set(names)
    for name in names:
        sweep, _ = load_sweep(name)
        assert expand_cases(sweep)
    sweep, _ = load_sweep("seed-claims-search")
    cases = expand_cases(sweep)
    assert len(cases) == 400 and sweep.reference_rotor == "bo105-baseline"
    for p in sweep.parameters:  # a hypercube fills each range, within it
        v = [c[p.path] for c in cases]
        assert p.range[0] <= min(v) < p.range[0] + 0.01 * (p.range[1] - p.range[0])
        assert p.range[1] - 0.01 * (p.range[1] - p.range[0]) < max(v) <= p.range[1]
    assert len(expand_cases(load_sweep("seed-section2-gaps")[0])) == 60


def test_claims_maps_draw_the_search(tmp_path):
    """The claims search's figures: misfit against each parameter and the two-parameter map."""
    from rotorlab.analyses.sweep import best_designs
    from rotorlab.results.sweep_plots import feasibility_maps

    sweep, _ = load_sweep("seed-claims-search")
    cases = expand_cases(sweep)[:30]
    recs = [{"case_id": case_id(c), "params": c, "status": "ok", "error": None,
             "metrics": {"claims_agreeing": i % 7, "claims_measured": 9,
                         "claims_misfit": 10.0 - i % 7 + 0.01 * i}}
            for i, c in enumerate(cases)]  # fmt: skip
    best = best_designs(sweep, recs, 2)
    assert [r["metrics"]["claims_agreeing"] for r in best] == [6, 6]
    assert best[0]["metrics"]["claims_misfit"] < best[1]["metrics"]["claims_misfit"]
    paths = feasibility_maps(sweep, recs, tmp_path)
    assert [p.name for p in paths] == ["claims_search.png", "claims_map.png"]
    assert all(p.stat().st_size > 10_000 for p in paths)
