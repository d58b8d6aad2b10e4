"""The sweep store: keyed on the definition, one run at a time, clear errors, nothing lost."""

from __future__ import annotations

import json
import os
import shutil
import sqlite3
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from rotorlab.analyses.sweep import (
    SweepError,
    SweepStore,
    definition_key,
    run_sweep,
    store_lock,
)
from rotorlab.cli import main
from rotorlab.definition.sweep import load_sweep

DATA = Path(__file__).parents[1] / "data"
# Two cheap cases of the 12-case sweep (trim only, 5 harmonics).
TWO = (
    (DATA / "sweep-12.toml").read_text()
    .replace("values = [0.2, 0.6, 1.0]", "values = [0.2, 0.6]")
    .replace("values = [0.0, 0.01]", "values = [0.0]")
    .replace("values = [0.1, 0.2]", "values = [0.1]")
)  # fmt: skip
QUIET = {"progress": lambda m: None}


def _write(folder: Path, text: str, name: str = "two.toml") -> Path:
    path = folder / name
    path.write_text(text)
    return path


def _rows(store: Path) -> list[tuple]:
    db = sqlite3.connect(store)
    try:
        return db.execute("SELECT case_id, metrics FROM cases ORDER BY rowid").fetchall()
    finally:
        db.close()


@pytest.fixture(scope="module")
def client():
    from distributed import Client, LocalCluster

    with LocalCluster(n_workers=1, threads_per_worker=1, dashboard_address=None) as cluster:
        with Client(cluster) as c:
            yield c


@pytest.fixture(scope="module")
def done(client, tmp_path_factory):
    """Return a completed store of the two-case sweep: (folder, sweep file, store)."""
    folder = tmp_path_factory.mktemp("store")
    path = _write(folder, TWO)
    sweep, base = load_sweep(path)
    store = folder / "two.sqlite"
    summary = run_sweep(sweep, base, store, client=client, **QUIET)
    assert summary["computed"] == 2 and summary["failed"] == 0
    return folder, path, store


def _copy(done, tmp_path) -> tuple[Path, Path]:
    _, path, store = done
    shutil.copy(store, tmp_path / "s.sqlite")
    return _write(tmp_path, path.read_text()), tmp_path / "s.sqlite"


def _metrics(store, sweep, base):
    db = SweepStore(store, definition_key(sweep, base))
    try:
        return {json.dumps(r["params"], sort_keys=True):
                {k: v for k, v in r["metrics"].items() if k != "wall_time_s"}
                for r in db.records()}  # fmt: skip
    finally:
        db.close()


# --- what a case is keyed on -------------------------------------------------------------


@pytest.mark.parametrize(
    ("old", "new", "changes"),
    [
        ("harmonics = 5", "harmonics = 6", True),
        ('analyses = ["trim"]', 'analyses = ["trim"]\nmetrics = ["theta0_deg"]', True),
        ('analyses = ["trim"]', 'analyses = ["trim"]\nhover_thrust = 20000.0', True),
        ('analyses = ["trim"]', 'analyses = ["trim"]\nmax_frequency_per_rev = 5.0', True),
        ("harmonics = 5", "harmonics = 5\nflight = { advance_ratio = 0.2, shaft_tilt_deg = 3.0 }",
         True),
        ("harmonics = 5", "harmonics = 5\ntarget = { thrust = 24000.0, roll_moment = 10.0, "
         "pitch_moment = 10.0 }", True),
        ('values = [0.0]', "values = [0.0]\nscale = true", True),
        ('name = "test-12"', 'name = "renamed"\ndescription = "other words"', False),
        ("values = [0.2, 0.6]", "values = [0.2, 0.6, 0.8]", False),  # a grid extended
        ("harmonics = 5", "harmonics = 5\nlimits = { max_vertical_4rev_N = 5.1 }", False),
        ('design = "grid"', 'design = "grid"\nseed = 7', False),
    ],
)
def test_definition_hash_covers_what_determines_a_result(tmp_path, old, new, changes):
    """Every result-determining field changes the key; names, limits and values do not."""
    assert old in TWO
    a = definition_key(*load_sweep(_write(tmp_path, TWO, "a.toml")))
    b = definition_key(*load_sweep(_write(tmp_path, TWO.replace(old, new, 1), "b.toml")))
    assert (a[1] != b[1]) is changes


def test_rotor_file_contents_are_in_the_key(tmp_path):
    """A local rotor file (extends resolved) is keyed on its contents, not its name."""
    rotor = tmp_path / "r.toml"
    rotor.write_text('extends = "bo105-smart"\n')
    path = _write(tmp_path, TWO.replace('rotor = "bo105-smart"', 'rotor = "r.toml"'))
    same = definition_key(*load_sweep(path))
    assert same[1] == definition_key(*load_sweep(_write(tmp_path, TWO, "b.toml")))[1]
    rotor.write_text('extends = "bo105-smart"\n[rotor]\nprecone_deg = 1.0\n')
    edited = definition_key(*load_sweep(path))
    assert edited[1] != same[1] and edited[0]["rotor"] != same[0]["rotor"]


def test_edited_definition_is_refused_then_computed_beside_with_reuse(done, client, tmp_path):
    path, store = _copy(done, tmp_path)
    old_sweep, base = load_sweep(path)
    old = _metrics(store, old_sweep, base)
    edited = _write(tmp_path, path.read_text().replace("harmonics = 5", "harmonics = 6"), "h.toml")
    sweep, base = load_sweep(edited)
    with pytest.raises(SweepError, match=r"differs in: harmonics.*--reuse"):
        run_sweep(sweep, base, store, client=client, **QUIET)
    assert len(_rows(store)) == 2  # nothing computed, nothing written
    summary = run_sweep(sweep, base, store, client=client, reuse=True, **QUIET)
    assert summary["computed"] == 2 and summary["already"] == 0
    new = _metrics(store, sweep, base)
    assert new.keys() == old.keys() and new != old  # the new definition's own results
    assert len(_rows(store)) == 4  # the old cases are kept
    unbound = SweepStore(store)  # reads the definition the store was last run for
    assert len(unbound.records()) == 2 and unbound.definition_hash == definition_key(sweep, base)[1]
    unbound.close()
    # and the old definition finds its cases again, computing nothing
    again = run_sweep(old_sweep, base, store, client=client, reuse=True, **QUIET)
    assert again["computed"] == 0 and _metrics(store, old_sweep, base) == old


def test_same_definition_resumes_and_limits_are_judged_on_stored_metrics(done, capsys):
    """A new limit re-ranks the stored cases; nothing is recomputed."""
    _, path, store = done
    before = _rows(store)
    assert main(["sweep", str(path), "--store", str(store), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["computed"] == 0 and out["already"] == 2 and len(out["best"]) == 2
    # a bound between the two stored cases' 4/rev vertical forces admits one of them
    bound = sum(b["metrics"]["vertical_4rev_N"] for b in out["best"]) / 2
    limited = _write(path.parent, path.read_text() + f"\n[limits]\nmax_vertical_4rev_N = "
                     f"{bound!r}\n", "limited.toml")  # fmt: skip
    assert main(["sweep", str(limited), "--store", str(store), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["computed"] == 0 and len(out["best"]) == 1
    assert out["best"][0]["metrics"]["vertical_4rev_N"] <= bound
    assert _rows(store) == before


def test_best_lines_show_only_the_metrics_a_case_has(done, capsys):
    _, path, store = done
    assert main(["sweep", str(path), "--store", str(store)]) == 0
    out = capsys.readouterr().out
    assert "4/rev vertical" in out and "nan" not in out and "Delta theta" not in out


def test_store_without_meta_is_another_definition(done, client, tmp_path):
    """A store written before the meta table: refused, or kept beside with --reuse."""
    path, _ = _copy(done, tmp_path)
    store = tmp_path / "old.sqlite"
    db = sqlite3.connect(store)
    db.execute("CREATE TABLE cases (case_id TEXT PRIMARY KEY, sweep TEXT, params TEXT, "
               "status TEXT, metrics TEXT, error TEXT, finished_at REAL)")  # fmt: skip
    db.execute("INSERT INTO cases VALUES ('abc', 'test-12', '{}', 'ok', '{}', NULL, 0)")
    db.commit()
    db.close()
    sweep, base = load_sweep(path)
    with pytest.raises(SweepError, match="records no definition"):
        run_sweep(sweep, base, store, client=client, **QUIET)
    summary = run_sweep(sweep, base, store, client=client, reuse=True, **QUIET)
    assert summary["computed"] == 2 and len(_rows(store)) == 3


# --- one run at a time ---------------------------------------------------------------------


def test_second_run_on_a_locked_store_exits_2(done, capsys):
    _, path, store = done
    with store_lock(store):
        assert main(["sweep", str(path), "--store", str(store)]) == 2
    captured = capsys.readouterr()
    assert captured.out == "" and "in use by another rotorlab sweep" in captured.err
    assert "--wait" in captured.err and "Traceback" not in captured.err


def test_wait_waits_for_the_holder(done, capsys):
    _, path, store = done
    held = threading.Event()

    def hold():
        with store_lock(store):
            held.set()
            time.sleep(1.5)

    t = threading.Thread(target=hold)
    t.start()
    held.wait()
    t0 = time.perf_counter()
    assert main(["sweep", str(path), "--store", str(store), "--wait"]) == 0
    assert time.perf_counter() - t0 >= 1.0
    t.join()


def test_a_killed_holder_never_blocks(tmp_path):
    store = tmp_path / "k.sqlite"
    code = ("import sys, time; from rotorlab.analyses.sweep import store_lock\n"
            f"with store_lock({str(store)!r}):\n    print('held', flush=True); time.sleep(60)\n")  # fmt: skip
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).parents[2] / "src")}
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True,
                            env=env)  # fmt: skip
    try:
        assert proc.stdout.readline().strip() == "held"
        with pytest.raises(SweepError, match=f"process {proc.pid}"):
            with store_lock(store):
                pass
    finally:
        proc.kill()
        proc.wait()
    with store_lock(store):  # released by the operating system
        pass


# --- store problems: a clear error, never a traceback --------------------------------------


def _fails(capsys, argv, *needles):
    assert main(argv) == 2
    captured = capsys.readouterr()
    assert captured.out == "" and "Traceback" not in captured.err
    for needle in needles:
        assert needle in captured.err, captured.err
    return captured.err


def test_garbage_file_is_not_a_store(done, tmp_path, capsys):
    store = tmp_path / "g.sqlite"
    store.write_bytes(os.urandom(3000))
    _fails(capsys, ["sweep", str(done[1]), "--store", str(store)], str(store), "not a sweep store")
    assert store.stat().st_size == 3000


def test_truncated_store_is_reported(done, tmp_path, capsys):
    path, store = _copy(done, tmp_path)
    with open(store, "r+b") as f:
        f.truncate(store.stat().st_size // 2)
    _fails(capsys, ["sweep", str(path), "--store", str(store)], str(store), "damaged or truncated")


def _make_read_only(folder: Path) -> str:
    """Make ``folder`` and its files unwritable, even for root (immutable); return how."""
    if os.geteuid() != 0:
        for p in [*folder.iterdir(), folder]:
            p.chmod(0o555 if p.is_dir() else 0o444)
        return "chmod"
    files = [str(p) for p in folder.iterdir()]
    if subprocess.run(["chattr", "+i", *files, str(folder)], capture_output=True).returncode:
        pytest.skip("root without chattr: cannot make a read-only folder")
    return "chattr"


def _undo_read_only(folder: Path, how: str) -> None:
    if how == "chmod":
        for p in [folder, *folder.iterdir()]:
            p.chmod(0o755 if p.is_dir() else 0o644)
    else:
        subprocess.run(["chattr", "-i", str(folder), *map(str, folder.iterdir())], check=True)


def test_read_only_store_and_folder(done, tmp_path, capsys):
    ro = tmp_path / "ro"
    ro.mkdir()
    shutil.copy(done[2], ro / "s.sqlite")
    how = _make_read_only(ro)
    try:
        _fails(capsys, ["sweep", str(done[1]), "--store", str(ro / "s.sqlite")], "cannot be written")
    finally:
        _undo_read_only(ro, how)


class _FullDisk:
    """A connection whose case inserts fail as on a full disk."""

    def __init__(self, db):
        self._db = db

    def execute(self, sql, *args):
        if sql.startswith("INSERT") and "INTO cases" in sql:
            raise sqlite3.OperationalError("database or disk is full")
        return self._db.execute(sql, *args)

    def __getattr__(self, name):
        return getattr(self._db, name)

    def __enter__(self):
        return self._db.__enter__()

    def __exit__(self, *exc):
        return self._db.__exit__(*exc)


def test_full_disk_says_so_and_keeps_the_store(done, client, tmp_path, monkeypatch, capsys):
    path = _write(tmp_path, done[1].read_text())
    store = tmp_path / "full.sqlite"
    real = sqlite3.connect
    monkeypatch.setattr(sqlite3, "connect", lambda *a, **k: _FullDisk(real(*a, **k)))
    address = client.scheduler.address
    _fails(capsys, ["sweep", str(path), "--store", str(store), "--scheduler", address],
           str(store), "the disk is full", "resume")  # fmt: skip
    monkeypatch.undo()
    assert _rows(store) == []  # readable, and nothing half-written
    assert client.submit(sum, [1, 2]).result() == 3  # the user's cluster left as it was


def test_damaged_row_is_skipped_with_a_warning_and_recomputed(done, client, tmp_path):
    path, store = _copy(done, tmp_path)
    sweep, base = load_sweep(path)
    good = _metrics(store, sweep, base)
    bad_id = _rows(store)[0][0]
    db = sqlite3.connect(store)
    db.execute("UPDATE cases SET metrics = '{\"theta0_deg\": 1.' WHERE case_id = ?", (bad_id,))
    db.commit()
    db.close()
    said = []
    summary = run_sweep(sweep, base, store, client=client, progress=said.append)
    assert summary["computed"] == 1 and summary["already"] == 1
    assert any(f"case {bad_id} is damaged" in m for m in said)
    assert _metrics(store, sweep, base) == good and len(_rows(store)) == 2


def test_unreachable_scheduler_fails_fast_naming_it(done, tmp_path, capsys):
    path = _write(tmp_path, done[1].read_text())
    t0 = time.perf_counter()
    _fails(capsys, ["sweep", str(path), "--store", str(tmp_path / "u.sqlite"), "--scheduler",
                    "tcp://127.0.0.1:9"], "tcp://127.0.0.1:9", "cannot reach")  # fmt: skip
    assert time.perf_counter() - t0 < 15


# --- --optimize is checked before anything runs --------------------------------------------


@pytest.mark.parametrize(
    ("old", "new", "n", "message"),
    [
        (None, None, "3", "no parameter with a range"),
        ("values = [0.2, 0.6]", "range = [0.2, 0.6]", "3", "needs ['morph', 'trim', 'stability']"),
        ("values = [0.2, 0.6]", "range = [0.2, 0.6]", "0", "--optimize"),
    ],
)
def test_optimize_is_validated_before_the_sweep(tmp_path, capsys, old, new, n, message):
    text = TWO if old is None else TWO.replace(old, new)
    if n == "0":
        text = text.replace('analyses = ["trim"]', 'analyses = ["morph", "trim", "stability"]')
    path = _write(tmp_path, text)
    store = tmp_path / "o.sqlite"
    if n == "0":  # refused by the option's type, before the command runs
        with pytest.raises(SystemExit) as exc:
            main(["sweep", str(path), "--store", str(store), "--optimize", n])
        assert exc.value.code == 2 and "--optimize" in capsys.readouterr().err
    else:
        _fails(capsys, ["sweep", str(path), "--store", str(store), "--optimize", n], message)
    assert not store.exists()  # nothing computed


def test_someone_elses_sqlite_file_is_left_alone(done, tmp_path, capsys):
    store = tmp_path / "other.sqlite"
    db = sqlite3.connect(store)
    db.execute("CREATE TABLE photos (name TEXT)")
    db.commit()
    db.close()
    before = store.read_bytes()
    _fails(capsys, ["sweep", str(done[1]), "--store", str(store)], "not a sweep store", "photos")
    assert store.read_bytes() == before


def test_plot_to_a_file_is_refused_first(done, tmp_path, capsys):
    (tmp_path / "f").write_text("")
    _fails(capsys, ["sweep", str(done[1]), "--store", str(tmp_path / "p.sqlite"), "--plot",
                    str(tmp_path / "f")], "--plot", "must be a folder")  # fmt: skip
    assert not (tmp_path / "p.sqlite").exists()
