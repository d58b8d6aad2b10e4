"""The Biot-Savart kernels' on-disk cache: variants apart, read-only installs."""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[2] / "src"


_KERNEL_RUN = """
import json, numpy as np
from rotorlab.aero.freewake import biot_savart as bs
x = np.random.default_rng(0).normal(size=(20, 3))
out = {}
for parallel in (False, True):
    v = bs.induced_velocity(x, x, x + 0.1, np.ones(20), np.full(20, 0.05), parallel=parallel)
    stats = bs._KERNELS[(2, parallel)].stats
    out[str(parallel)] = [sum(stats.cache_hits.values()), sum(stats.cache_misses.values()),
                          float(np.abs(v).sum()), stats.cache_path]
print(json.dumps(out))
"""


def _run_kernels(env):
    p = subprocess.run([sys.executable, "-c", _KERNEL_RUN], env=env, capture_output=True,
                       text=True, check=True)  # fmt: skip
    return json.loads(p.stdout.strip().splitlines()[-1])


def _env(tmp_path, **extra):
    env = {k: v for k, v in os.environ.items() if not k.startswith("NUMBA_CACHE")}
    return env | {"PYTHONPATH": str(SRC), "HOME": str(tmp_path / "home")} | extra


def test_kernels_cached_on_disk_serial_and_parallel_apart(tmp_path):
    env = _env(tmp_path, NUMBA_CACHE_DIR=str(tmp_path / "cache"))
    first = _run_kernels(env)
    # a fresh cache: both variants compiled (had they shared a cache key, the second
    # would have been "found" as the first)
    assert first["False"][:2] == [0, 1] and first["True"][:2] == [0, 1], first
    second = _run_kernels(env)  # a new process loads both from disk
    assert second["False"][:2] == [1, 0] and second["True"][:2] == [1, 0], second
    assert second["False"][2] == pytest.approx(second["True"][2], rel=1e-12)


def _read_only_install(tmp_path):
    src = tmp_path / "src"
    shutil.copytree(SRC / "rotorlab", src / "rotorlab",
                    ignore=shutil.ignore_patterns("__pycache__"))  # fmt: skip
    # a file where the cache folder would go makes it unwritable, even for root
    (src / "rotorlab" / "aero" / "freewake" / "__pycache__").write_text("")
    return src


def test_kernels_cached_in_the_user_folder_from_a_read_only_install(tmp_path):
    src = _read_only_install(tmp_path)
    env = _env(tmp_path, XDG_CACHE_HOME=str(tmp_path / "user-cache")) | {"PYTHONPATH": str(src)}
    _run_kernels(env)
    out = _run_kernels(env)
    assert out["True"][3].startswith(str(tmp_path / "user-cache")), out
    assert out["False"][:2] == [1, 0] and out["True"][:2] == [1, 0], out  # loaded from there


def test_kernels_run_where_no_cache_folder_is_writable(tmp_path):
    """No writable folder for numba's cache: the kernel is compiled per process, no error."""
    src = _read_only_install(tmp_path)
    (tmp_path / "home").write_text("")  # and no user cache folder either
    env = _env(tmp_path, XDG_CACHE_HOME=str(tmp_path / "home" / "cache")) | {"PYTHONPATH": str(src)}
    out = _run_kernels(env)
    assert out["False"][3] is None and out["True"][3] is None, out  # compiled, not cached
    assert out["False"][2] == pytest.approx(out["True"][2], rel=1e-12)
