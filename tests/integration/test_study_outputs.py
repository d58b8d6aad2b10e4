"""`rotorlab study`'s outputs and worker processes: nothing silently wrong, nothing lost.

The destination is checked before any case runs; outputs are swapped in whole (a kill at
any moment leaves the complete old or the complete new output); workers die with the
study; Ctrl-C writes the finished cases as a partial study.
"""

from __future__ import annotations

import json
import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from rotorlab.cli import main
from rotorlab.results import study_output
from rotorlab.results.study_report import write_outputs

SRC = str(Path(__file__).resolve().parents[2] / "src")

TINY = """name = "tiny"
kind = "forward-flight"
rotors = {rotors}
inflows = ["linear"]
{flights}
[target]
thrust = 25000.0
roll_moment = 10.0
pitch_moment = 10.0

[numerics]
harmonics = 5
"""


def tiny_study(folder: Path, n_flights: int = 1, rotors=("bo105-baseline",)) -> Path:
    """Write a forward-flight study of ``n_flights`` flights, linear inflow, 5 harmonics."""
    flights = "".join(
        f"\n[[flights]]\nadvance_ratio = {0.1 + 0.02 * i:.2f}\nshaft_tilt_deg = 2.0\n"
        for i in range(n_flights)
    )
    path = folder / "tiny.toml"
    path.write_text(TINY.format(rotors=json.dumps(list(rotors)), flights=flights))
    return path


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    """Run the tiny study once, in this process; return its file and results."""
    from rotorlab.analyses.study import run_study
    from rotorlab.definition.study import load_study

    folder = tmp_path_factory.mktemp("tiny")
    path = tiny_study(folder)
    study, base = load_study(path)
    return path, run_study(study, base, workers=1)


@pytest.fixture
def no_run(monkeypatch):
    """Make running a study fail the test: the destination must be refused first."""
    import rotorlab.analyses.study as mod

    def refuse(*args, **kwargs):
        raise AssertionError("a case ran before the destination was checked")

    monkeypatch.setattr(mod, "run_study", refuse)


@pytest.fixture
def cached_run(monkeypatch, tiny):
    """``run_study`` returns the tiny study's stored results at once."""
    import rotorlab.analyses.study as mod

    monkeypatch.setattr(mod, "run_study", lambda *a, **k: json.loads(json.dumps(tiny[1])))
    return tiny[0]


def snapshot(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in folder.rglob("*") if p.is_file()}


def complete(folder: Path) -> bool:
    """Whether ``folder`` holds a whole study output (every file whole)."""
    files = snapshot(folder)
    if study_output.MARKER not in files or "report.html" not in files:
        return False
    json.loads(files["results.json"])
    return files["report.html"].rstrip().endswith(b"</html>") and all(
        v.endswith(b"IEND\xaeB`\x82") for k, v in files.items() if k.endswith(".png")
    )


# --- the destination, checked before anything runs --------------------------------------
def test_a_file_as_destination_fails_before_any_case(tmp_path, tiny, no_run, capsys):
    dest = tmp_path / "out"
    dest.write_text("keep me")
    assert main(["study", str(tiny[0]), "-o", str(dest)]) == 2
    err = capsys.readouterr().err
    assert str(dest) in err and "not a folder" in err and "Traceback" not in err
    assert dest.read_text() == "keep me"


def test_a_symlink_destination_is_refused(tmp_path, tiny, no_run, capsys):
    target = tmp_path / "elsewhere"
    target.mkdir()
    (tmp_path / "out").symlink_to(target)
    assert main(["study", str(tiny[0]), "-o", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert str(tmp_path / "out") in err and "symbolic link" in err
    assert list(target.iterdir()) == []


@pytest.mark.parametrize("where", [".", "..", "sub/.."])
def test_the_current_folder_is_refused(tmp_path, tiny, no_run, capsys, monkeypatch, where):
    (tmp_path / "sub").mkdir()
    monkeypatch.chdir(tmp_path / "sub")
    assert main(["study", str(tiny[0]), "-o", where]) == 2
    assert "current folder" in capsys.readouterr().err


def _read_only_place(tmp_path):
    if os.geteuid() != 0:
        ro = tmp_path / "ro"
        ro.mkdir()
        ro.chmod(0o555)
        return ro / "out"
    if sys.platform.startswith("linux"):  # root writes anywhere but in /proc
        return Path("/proc/rotorlab-study-out")
    pytest.skip("no read-only place for root here")


def test_a_read_only_destination_fails_before_any_case(tmp_path, tiny, no_run, capsys):
    dest = _read_only_place(tmp_path)
    try:
        assert main(["study", str(tiny[0]), "-o", str(dest)]) == 2
    finally:
        if dest.parent != Path("/proc"):
            dest.parent.chmod(0o755)
    err = capsys.readouterr().err
    assert str(dest) in err and "cannot be written" in err


def test_a_foreign_folder_is_refused_and_overwrite_replaces_it(tmp_path, cached_run, capsys):
    dest = tmp_path / "out"
    dest.mkdir()
    (dest / "thesis.tex").write_text("years of work")
    assert main(["study", str(cached_run), "-o", str(dest)]) == 2
    err = capsys.readouterr().err
    assert str(dest) in err and "--overwrite" in err and study_output.MARKER in err
    assert snapshot(dest) == {"thesis.tex": b"years of work"}
    assert main(["study", str(cached_run), "-o", str(dest), "--overwrite"]) == 0
    assert complete(dest) and not (dest / "thesis.tex").exists()


def test_a_previous_output_is_replaced_whole(tmp_path, cached_run):
    """A study output is replaced without --overwrite; the old run's stale files go."""
    dest = tmp_path / "out"
    assert main(["study", str(cached_run), "-o", str(dest)]) == 0
    (dest / "failed_cases.csv").write_text("stale")
    assert main(["study", str(cached_run), "-o", str(dest)]) == 0
    assert complete(dest) and not (dest / "failed_cases.csv").exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]  # no staging left


# --- writing: the complete old or the complete new output -------------------------------
def test_a_writer_failing_midway_leaves_the_old_output(tmp_path, tiny, monkeypatch):
    from rotorlab.results import study_report

    dest = tmp_path / "out"
    study_output.write_atomically(tiny[1], dest, write_outputs)
    old = snapshot(dest)

    def full_disk(*args, **kwargs):  # after results.json, the tables and the figures
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(study_report, "render_html", full_disk)
    new = {**tiny[1], "description": "the new run"}
    with pytest.raises(study_output.OutputError, match=f"{dest}.*No space left.*unchanged"):
        study_output.write_atomically(new, dest, write_outputs)
    assert snapshot(dest) == old
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def test_report_only_failing_midway_leaves_the_old_report(tmp_path, cached_run, monkeypatch,
                                                          capsys):  # fmt: skip
    from rotorlab.results import study_report

    dest = tmp_path / "out"
    assert main(["study", str(cached_run), "-o", str(dest)]) == 0
    old = snapshot(dest)
    def broken(*args):
        raise RuntimeError("midway")  # a defect, not a numerical failure: it propagates

    monkeypatch.setattr(study_report, "render_html", broken)
    with pytest.raises(RuntimeError):
        main(["study", str(cached_run), "-o", str(dest), "--report-only"])
    assert snapshot(dest) == old
    monkeypatch.undo()
    (dest / "results.json").write_text("{not json")
    assert main(["study", str(cached_run), "-o", str(dest), "--report-only"]) == 2
    assert "cannot read" in capsys.readouterr().err


KILLED_WRITER = """
import json, sys
from rotorlab.results import study_output
from rotorlab.results.study_report import write_outputs
import matplotlib.pyplot  # noqa: F401  (loaded before the clock starts)
results = json.load(open(sys.argv[1]))
results["description"] = sys.argv[3]
print("writing", flush=True)
study_output.write_atomically(results, sys.argv[2], write_outputs)
print("done", flush=True)
"""


def test_sigkill_while_writing_leaves_old_or_new_output(tmp_path, tiny):
    """Kill the writer at random moments; each time the folder is whole, old or new."""
    dest = tmp_path / "out"
    study_output.write_atomically(tiny[1], dest, write_outputs)
    stored = tmp_path / "results-in.json"
    stored.write_text(json.dumps(tiny[1]))
    env = {**os.environ, "PYTHONPATH": SRC, "OPENBLAS_NUM_THREADS": "1", "MPLBACKEND": "Agg"}

    def writer(description):
        proc = subprocess.Popen([sys.executable, "-c", KILLED_WRITER, str(stored), str(dest),
                                 description],
                                stdout=subprocess.PIPE, env=env, text=True)  # fmt: skip
        assert proc.stdout.readline() == "writing\n"
        return proc

    proc, t = writer("run 0"), time.monotonic()  # once to the end: how long the write phase lasts
    assert proc.stdout.readline() == "done\n"
    span = time.monotonic() - t
    proc.wait()
    rng = random.Random()
    killed, before = 0, "run 0"
    for quarter in range(4):  # a random moment in each quarter of the write phase
        proc = writer(f"run {quarter + 1}")
        time.sleep(span * (quarter + rng.random()) / 4)
        proc.kill()
        killed += proc.wait() == -signal.SIGKILL
        study_output.check_destination(dest)  # the next run's recovery
        assert complete(dest)
        found = json.loads((dest / "results.json").read_text())["description"]
        assert found in (before, f"run {quarter + 1}")  # the old output or the new one
        before = found
        assert sorted(p.name for p in tmp_path.iterdir()) == ["out", "results-in.json"]
    assert killed >= 2  # the kills landed while writing


def test_a_failing_swap_puts_the_old_output_back(tmp_path, tiny, monkeypatch):
    dest = tmp_path / "out"
    study_output.write_atomically(tiny[1], dest, write_outputs)
    old = snapshot(dest)
    rename = os.rename

    def second_fails(src, dst):
        if ".rotorlab-new-" in str(src):  # the new folder moving in
            raise OSError(18, "Invalid cross-device link")
        rename(src, dst)

    monkeypatch.setattr(study_output.os, "rename", second_fails)
    with pytest.raises(study_output.OutputError, match="unchanged"):
        study_output.write_atomically({**tiny[1], "description": "new"}, dest, write_outputs)
    assert snapshot(dest) == old
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def test_killed_between_the_renames_the_old_output_comes_back(tmp_path, tiny):
    dest = tmp_path / "out"
    study_output.write_atomically(tiny[1], dest, write_outputs)
    old = snapshot(dest)
    aside = tmp_path / ".out.rotorlab-old-999999999"  # a run that is long dead
    dest.rename(aside)
    stage = tmp_path / ".out.rotorlab-new-999999999"
    stage.mkdir()
    study_output.check_destination(dest)
    assert snapshot(dest) == old
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


# --- worker processes -------------------------------------------------------------------
def children(pid: int) -> list[int]:
    """Live (not zombie) processes whose parent is ``pid``."""
    found = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid and fields[0] not in "ZX":
            found.append(int(stat.parent.name))
    return found


def cmdline(pid: int) -> bytes:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes()
    except OSError:
        return b""


def alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state not in "ZX"


def gone_within(pids: list[int], seconds: float) -> dict[int, str]:
    """Wait for ``pids`` to end; kill and return (with their command lines) those left."""
    end = time.monotonic() + seconds
    while any(alive(p) for p in pids) and time.monotonic() < end:
        time.sleep(0.1)
    left = {}
    for pid in pids:
        if alive(pid):
            try:
                left[pid] = Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ")[:90]
                os.kill(pid, signal.SIGKILL)  # a failing test leaves nothing (~250 MB each)
            except OSError:
                pass
    return left


def start_study(tmp_path, n_flights):
    path = tiny_study(tmp_path, n_flights, rotors=("bo105-baseline", "bo105-smart"))
    env = {**os.environ, "PYTHONPATH": SRC, "OPENBLAS_NUM_THREADS": "1", "MPLBACKEND": "Agg"}
    cmd = [sys.executable, "-m", "rotorlab.cli", "study", str(path), "-o",
           str(tmp_path / "out"), "--workers", "2"]  # fmt: skip
    return subprocess.Popen(cmd, stderr=subprocess.PIPE, stdout=subprocess.PIPE, env=env,
                            text=True)  # fmt: skip


def wait_for(proc, text: str, limit: float = 60.0) -> None:
    end = time.monotonic() + limit
    while time.monotonic() < end:
        line = proc.stderr.readline()
        if text in line:
            return
        if not line and proc.poll() is not None:
            break
    proc.kill()
    pytest.fail(f"the study never printed {text!r}")


pytestmark_linux = pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs /proc")


@pytestmark_linux
@pytest.mark.parametrize("sig", [signal.SIGKILL, signal.SIGTERM], ids=["SIGKILL", "SIGTERM"])
def test_workers_die_with_the_study(tmp_path, sig):
    proc = start_study(tmp_path, n_flights=6)
    wait_for(proc, "trimming")  # the workers are up and running cases
    workers = children(proc.pid)
    assert len(workers) >= 2
    proc.send_signal(sig)
    proc.wait(10)
    left = gone_within(workers, 5.0)
    assert not left, f"workers outlived the study ({sig.name}): {left}"
    assert proc.returncode == (-sig if sig == signal.SIGKILL else 128 + sig)


@pytestmark_linux
def test_ctrl_c_stops_promptly_and_keeps_the_finished_cases(tmp_path):
    proc = start_study(tmp_path, n_flights=8)
    wait_for(proc, "1/16 tasks finished")
    workers = children(proc.pid)
    t = time.monotonic()
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=20)
    assert time.monotonic() - t < 5.0, "Ctrl-C waited for the running tasks"
    assert proc.returncode == 130 and "Traceback" not in err, err
    assert "INTERRUPTED (SIGINT)" in err
    left = gone_within(workers, 5.0)
    assert not left, f"workers outlived the study: {left}"
    res = json.loads((tmp_path / "out" / "results.json").read_text())
    assert res["interrupted"] is True and res["interrupted_by"] == "SIGINT"
    assert 1 <= res["tasks_finished"] < res["tasks_total"] == 16
    assert len(res["cases"]) == res["tasks_finished"]
    assert "Interrupted" in (tmp_path / "out" / "report.html").read_text()


@pytestmark_linux
def test_a_dead_worker_loses_no_finished_case(tmp_path):
    """A worker killed (out of memory, by hand): the finished cases are written, exit 1."""
    proc = start_study(tmp_path, n_flights=8)
    wait_for(proc, "1/16 tasks finished")
    workers = [w for w in children(proc.pid) if b"spawn_main" in cmdline(w)]
    os.kill(workers[0], signal.SIGKILL)
    _, err = proc.communicate(timeout=30)
    assert proc.returncode == 1 and "Traceback" not in err, err
    assert "INTERRUPTED (a worker process died" in err
    left = gone_within(workers, 5.0)
    assert not left, f"workers outlived the study: {left}"
    res = json.loads((tmp_path / "out" / "results.json").read_text())
    assert res["interrupted"] is True and res["interrupted_signal"] is None
    assert 1 <= res["tasks_finished"] == len(res["cases"]) < 16


WATCHED = """
import os, sys, time
import rotorlab.analyses.study as s
s.sys = type("fake", (), {"platform": "other"})  # no prctl: the watchdog alone
s._die_with_parent(os.getppid())
print("watching", flush=True)
time.sleep(60)
"""

PARENT = """
import subprocess, sys
child = subprocess.Popen([sys.executable, "-c", sys.argv[1]], stdout=subprocess.PIPE, text=True)
child.stdout.readline()
print(child.pid, flush=True)
sys.stdin.read()
"""


@pytestmark_linux
def test_the_watchdog_alone_ends_an_orphaned_worker(tmp_path):
    """Without PR_SET_PDEATHSIG (not Linux), the watchdog thread ends the orphan."""
    env = {**os.environ, "PYTHONPATH": SRC, "OPENBLAS_NUM_THREADS": "1"}
    parent = subprocess.Popen([sys.executable, "-c", PARENT, WATCHED], stdin=subprocess.PIPE,
                              stdout=subprocess.PIPE, env=env, text=True)  # fmt: skip
    child = int(parent.stdout.readline())
    assert alive(child)
    parent.kill()
    parent.wait()
    end = time.monotonic() + 5.0
    while alive(child) and time.monotonic() < end:
        time.sleep(0.1)
    assert not alive(child)
