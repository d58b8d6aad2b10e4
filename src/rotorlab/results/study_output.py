"""A study's output folder: checked before any case runs, replaced whole or not at all.

Every output is written into a staging folder beside the destination (same filesystem),
then swapped in with two renames: the old folder is renamed aside, the staging folder is
renamed in, the old one is removed.  A kill at any moment leaves the complete old output
or the complete new one at the destination, except in the instant between the two
renames, where the destination is missing and the old output sits complete in its aside
folder; the next run on the same destination renames it back first (:func:`recover`).

A folder is recognised as a previous study output by its marker file :data:`MARKER`; a
non-empty folder without it is refused unless ``overwrite`` is given.
"""

from __future__ import annotations

import contextlib
import json
import os
import shutil
from collections.abc import Callable
from pathlib import Path

MARKER = ".rotorlab-study"
_NEW = ".rotorlab-new-"  # staging folders: .<name>.rotorlab-new-<pid>
_OLD = ".rotorlab-old-"  # the old output during the swap: .<name>.rotorlab-old-<pid>


class OutputError(Exception):
    """The study's output folder cannot be used or written; it names the path."""


def _sibling(dest: Path, tag: str, pid: int | None = None) -> Path:
    return dest.parent / f".{dest.name}{tag}{os.getpid() if pid is None else pid}"


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # someone else's process
        return True
    return True


def _leftovers(dest: Path, tag: str) -> list[tuple[Path, int]]:
    """Staging or aside folders of ``dest`` left by earlier runs, with their run's pid."""
    found = []
    prefix = f".{dest.name}{tag}"
    with contextlib.suppress(OSError):
        for p in dest.parent.iterdir():
            if p.name.startswith(prefix) and p.name[len(prefix) :].isdigit():
                if p.is_dir() and not p.is_symlink():
                    found.append((p, int(p.name[len(prefix) :])))
    return found


def recover(dest: Path) -> None:
    """Clean up after a run on ``dest`` that was killed while writing.

    A missing destination with an aside folder (killed between the swap's two renames)
    gets its old output back; staging folders of dead runs are removed, and so are aside
    folders once the destination is in place.
    """
    for path, pid in _leftovers(dest, _OLD):
        if _alive(pid) and pid != os.getpid():
            continue
        if not os.path.lexists(dest) and (path / MARKER).is_file():
            os.rename(path, dest)
        else:
            shutil.rmtree(path, ignore_errors=True)
    for path, pid in _leftovers(dest, _NEW):
        if not _alive(pid) or pid == os.getpid():
            shutil.rmtree(path, ignore_errors=True)


def is_study_output(folder: Path) -> bool:
    """Return whether ``folder`` holds a previous study output (its marker file)."""
    return (folder / MARKER).is_file()


def check_destination(dest: str | Path, overwrite: bool = False, report_only: bool = False):
    """Refuse an output folder that cannot take a study's outputs; return it as a Path.

    Checked before anything runs: a symlink, an existing file, a place that cannot be
    written, and (unless ``overwrite``) a non-empty folder that is not a study output.
    With ``report_only`` the folder must exist with its ``results.json``.

    Raises
    ------
    OutputError
        Naming the path, what it is and what is allowed.
    """
    dest = Path(dest)
    if os.path.islink(dest):  # never follow a link: its target is someone else's
        raise OutputError(f"output folder {dest} is a symbolic link (to {os.readlink(dest)}); "
                          "give the real folder or a new path")  # fmt: skip
    if dest.exists() and not dest.is_dir():
        raise OutputError(f"output folder {dest} exists and is not a folder; "
                          "give a folder or a path that does not exist")  # fmt: skip
    full = Path(os.path.abspath(dest))
    if not report_only and (full.parent == full or Path.cwd().is_relative_to(full)):
        raise OutputError(f"output folder {dest} is the current folder or holds it; it is "
                          "replaced whole, so give a folder below it (e.g. -o results)")  # fmt: skip
    if report_only:
        if not (dest / "results.json").is_file():
            raise OutputError(f"--report-only needs {dest / 'results.json'}, which does not exist")
        if not os.access(dest, os.W_OK | os.X_OK):
            raise OutputError(f"output folder {dest} is not writable")
        return dest
    with contextlib.suppress(OSError):
        recover(full)
    parent = full.parent
    while not parent.exists() and parent != parent.parent:
        parent = parent.parent
    if not parent.is_dir():
        raise OutputError(f"output folder {dest}: {parent} is not a folder")
    # The staging folder is made beside the destination: try it, os.access does not
    # see read-only mounts and says yes to root.
    probe = _sibling(full, ".rotorlab-probe-")
    try:
        if full.parent.exists():
            probe.mkdir()
            probe.rmdir()
        elif not os.access(parent, os.W_OK | os.X_OK):
            raise PermissionError(f"{parent} is not writable")
    except OSError as exc:
        raise OutputError(f"output folder {dest} cannot be written "
                          f"({exc.strerror or exc}); give a writable place") from None  # fmt: skip
    if dest.is_dir():
        if not os.access(dest, os.W_OK | os.X_OK):
            raise OutputError(f"output folder {dest} is not writable")
        if not overwrite and any(dest.iterdir()) and not is_study_output(dest):
            raise OutputError(f"output folder {dest} is not empty and holds no study output "
                              f"(no {MARKER} file); give an empty or new folder, or pass "
                              "--overwrite to replace everything in it")  # fmt: skip
    return dest


def _fsync_tree(folder: Path) -> None:
    """Flush every file of ``folder`` to disk, so that the swap never shows an empty one."""
    for root, _, files in os.walk(folder):
        for name in files:
            fd = os.open(os.path.join(root, name), os.O_RDONLY)
            try:
                os.fsync(fd)
            finally:
                os.close(fd)


def _fsync_dir(folder: Path) -> None:
    with contextlib.suppress(OSError):  # not every filesystem lets a folder be synced
        fd = os.open(folder, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)


def write_marker(folder: Path, results: dict) -> None:
    """Write the marker file that makes ``folder`` a study output."""
    info = {"study": results.get("study"), "interrupted": bool(results.get("interrupted"))}
    (folder / MARKER).write_text(json.dumps(info) + "\n", encoding="utf-8")


def write_atomically(results: dict, dest: str | Path, writer: Callable[[dict, Path], dict]):
    """Write a study's outputs with ``writer`` into a staging folder, then swap it in.

    Parameters
    ----------
    writer : callable
        ``writer(results, folder)`` writes every output into ``folder`` and returns what
        it wrote (paths inside ``folder``; they are returned moved to ``dest``).

    Raises
    ------
    OutputError
        When writing fails (a full disk, a lost permission); ``dest`` is then unchanged.
    """
    shown, dest = dest, Path(os.path.abspath(dest))  # "out/." and "a/../out" have a parent
    stage = _sibling(dest, _NEW)
    aside = _sibling(dest, _OLD)
    shutil.rmtree(stage, ignore_errors=True)
    try:
        dest.parent.mkdir(parents=True, exist_ok=True)
        stage.mkdir()
        written = writer(results, stage)
        write_marker(stage, results)
        _fsync_tree(stage)
    except BaseException as exc:  # a kill or Ctrl-C too: leave no half-written folder
        shutil.rmtree(stage, ignore_errors=True)
        if isinstance(exc, OSError):
            raise OutputError(f"could not write the study output to {shown} ({exc}); "
                              f"{shown} is unchanged") from exc  # fmt: skip
        raise
    try:
        if os.path.lexists(dest):
            os.rename(dest, aside)
        # Killed here: dest is missing, the old output is whole in aside (recover()).
        os.rename(stage, dest)
    except OSError as exc:
        if not os.path.lexists(dest) and aside.exists():
            os.rename(aside, dest)
        shutil.rmtree(stage, ignore_errors=True)
        raise OutputError(f"could not move the new study output into {shown} ({exc}); "
                          f"{shown} is unchanged") from exc  # fmt: skip
    _fsync_dir(dest.parent)
    shutil.rmtree(aside, ignore_errors=True)
    return _moved(written, stage, Path(shown))


def _moved(x, stage: Path, dest: Path):
    if isinstance(x, dict):
        return {k: _moved(v, stage, dest) for k, v in x.items()}
    if isinstance(x, list):
        return [_moved(v, stage, dest) for v in x]
    if isinstance(x, Path) and x.is_relative_to(stage):
        return dest / x.relative_to(stage)
    return x


def rewrite_report(results: dict, dest: str | Path, writer: Callable[[dict, Path], dict]):
    """Rebuild the tables, figures and report of ``dest`` from its ``results``.

    Each file is written in a staging folder and renamed over its old version, so every
    file is whole at any moment; ``results.json`` is left as it is, and so are the
    folder's other files.
    """
    dest = Path(dest)
    stage = _sibling(Path(os.path.abspath(dest)), _NEW)
    shutil.rmtree(stage, ignore_errors=True)
    try:
        stage.mkdir()
        written = writer(results, stage)
        _fsync_tree(stage)
        files = sorted(p for p in stage.rglob("*") if p.is_file() and p.name != "results.json")
        # the report last: it is what a reader opens, the rest is what it shows
        files.sort(key=lambda p: p.name == "report.html")
        for p in files:
            target = dest / p.relative_to(stage)
            target.parent.mkdir(parents=True, exist_ok=True)
            if os.path.islink(target) or target.is_dir():
                raise OutputError(f"{target} is a symbolic link or a folder; "
                                  "--report-only writes only plain files")  # fmt: skip
            os.replace(p, target)
    except OSError as exc:
        raise OutputError(f"could not rewrite the report in {dest} ({exc})") from exc
    finally:
        shutil.rmtree(stage, ignore_errors=True)
    written = _moved(written, stage, dest)
    written["results"] = dest / "results.json"
    return written
