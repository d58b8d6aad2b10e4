"""The optional GPU Biot-Savart kernel against the numpy reference.

Without a GPU the CUDA kernel runs on numba's CUDA simulator, in a subprocess (the
simulator is chosen when numba is imported): same kernel source, thread indexing, shared
memory tiles and barriers, on the CPU.  With a GPU the same comparison runs on it at a
size that exercises many blocks.  Reference: Katz & Plotkin eq. 2.68 with the core
factors, as for the CPU kernel (test_biot_savart.py).
"""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from rotorlab.aero.freewake.biot_savart import induced_velocity, induced_velocity_reference
from rotorlab.aero.freewake.cores import LambOseenCore, VatistasCore
from rotorlab.aero.freewake.gpu import choose_kernel, gpu_available, induced_velocity_gpu
from rotorlab.aero.freewake.wake import FreeWakeSettings

CASE = """
import numpy as np
rng = np.random.default_rng(1)
T = rng.normal(size=({n_t}, 3))
a = rng.normal(size=({n_s}, 3))
b = a + 0.1 * rng.normal(size=({n_s}, 3))
g = rng.normal(size={n_s})
rc = rng.uniform(0.01, 0.05, size={n_s})
# targets on segments: a start point, an end point, a mid-segment point, an extension
T[0], T[1], T[2], T[3] = a[0], b[3], 0.5 * (a[5] + b[5]), a[7] + 2 * (b[7] - a[7])
# and one segment alone with the targets on it (each must get exactly zero)
on = np.stack([a[0], b[0], 0.5 * (a[0] + b[0]), a[0] + 3 * (b[0] - a[0])])
"""


def _simulated(script: str) -> str:
    # the repository root on the path: a script may import the tests' own helpers
    root = str(Path(__file__).resolve().parents[2])
    path = os.pathsep.join(p for p in (root, os.environ.get("PYTHONPATH")) if p)
    env = dict(os.environ, NUMBA_ENABLE_CUDASIM="1", PYTHONPATH=path)
    out = subprocess.run(
        [sys.executable, "-c", textwrap.dedent(script)],
        env=env, capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert out.returncode == 0, out.stderr[-3000:]
    return out.stdout


def test_gpu_kernel_equals_reference_on_the_cuda_simulator():
    # 150 targets: two blocks, the second mostly idle threads; 300 segments: two full
    # shared-memory tiles and a partial one.
    script = (
        CASE.format(n_t=150, n_s=300)
        + """
from rotorlab.aero.freewake.biot_savart import induced_velocity_reference
from rotorlab.aero.freewake.cores import LambOseenCore, VatistasCore
from rotorlab.aero.freewake.gpu import induced_velocity_gpu, simulated, gpu_available
assert simulated() and not gpu_available()
for core in (VatistasCore(2), VatistasCore(1), LambOseenCore()):
    v = induced_velocity_gpu(T, a, b, g, rc, core)
    r = induced_velocity_reference(T, a, b, g, rc, core)
    assert np.all(np.isfinite(v)), core
    assert np.all(induced_velocity_gpu(on, a[:1], b[:1], g[:1], rc[:1], core) == 0.0), core
    err = np.abs(v - r).max() / np.abs(r).max()
    assert err < 1e-12, (core, err)
    print(core, err)
"""
    )
    out = _simulated(script)
    assert out.count("Core") == 3


def test_grouped_gpu_call_equals_reference_on_the_cuda_simulator():
    # 3 groups of 150 targets (two blocks each, the second mostly idle) and 300 segments
    # (two full tiles and a partial one): a block's targets see only their group.
    script = """
import numpy as np
from rotorlab.aero.freewake.biot_savart import induced_velocity_reference
from rotorlab.aero.freewake.gpu import induced_velocity_gpu
from tests.verification.test_biot_savart import random_segments
G, T, S = 3, 150, 300
t, a, b, g, rc = random_segments(2, (G, T), (G, S), spread=0.1, core_radii=(0.01, 0.05))
v = induced_velocity_gpu(t, a, b, g, rc)
assert v.shape == (G, T, 3)
for k in range(G):
    r = induced_velocity_reference(t[k], a[k], b[k], g[k], rc[k])
    err = np.abs(v[k] - r).max() / np.abs(r).max()
    assert err < 1e-12, (k, err)
print("grouped ok")
"""
    assert "grouped ok" in _simulated(script)


def test_free_wake_on_the_gpu_kernel_matches_the_cpu_kernel_on_the_simulator():
    """The wake solver's GPU path (kernel="gpu") gives the CPU path's wake, two sweeps."""
    script = """
import dataclasses
import numpy as np
from rotorlab.aero.freewake.wake import FreeWakeSettings, sample_blade, solve_free_wake
from rotorlab.aero.inflow import UniformInflow
from rotorlab.analyses.trim import flight_condition, trim
from rotorlab.definition import load_rotor
from rotorlab.definition.flight import WindTunnelTrim
tr = trim(load_rotor("bo105-baseline"), flight_condition(0.0, 0.0),
          WindTunnelTrim(thrust=25000.0, roll_moment=0.0, pitch_moment=0.0),
          inflow=UniformInflow())
st = FreeWakeSettings(azimuth_step_deg=15.0, free_turns=1.0, max_iter=2, kernel="cpu")
smp = sample_blade(tr, st.azimuths(4), st)
cpu = solve_free_wake(smp, st)
gpu = solve_free_wake(smp, dataclasses.replace(st, kernel="gpu"))
dg = np.abs(gpu.geometry - cpu.geometry).max() / cpu.radius
di = np.abs(gpu.blade_inflow - cpu.blade_inflow).max() / np.abs(cpu.blade_inflow).max()
assert dg < 1e-12 and di < 1e-12, (dg, di)
print("same", dg, di)
"""
    assert "same" in _simulated(script)


@pytest.mark.skipif(not gpu_available(), reason="needs a CUDA GPU (the simulator test covers it)")
@pytest.mark.parametrize("core", [VatistasCore(2), VatistasCore(1), LambOseenCore()])
def test_gpu_kernel_equals_reference_on_a_gpu(core):
    ns: dict = {}
    exec(CASE.format(n_t=3000, n_s=1000), ns)  # many blocks, 8 tiles
    T, a, b, g, rc = (ns[k] for k in ("T", "a", "b", "g", "rc"))
    v = induced_velocity_gpu(T, a, b, g, rc, core)
    r = induced_velocity_reference(T, a, b, g, rc, core)
    assert np.abs(v - r).max() < 1e-12 * np.abs(r).max()


@pytest.mark.skipif(gpu_available(), reason="checks the behaviour without a GPU")
def test_without_a_gpu_auto_uses_the_cpu_kernel_and_gpu_is_refused():
    assert choose_kernel("auto", 10**9) is induced_velocity
    with pytest.raises(RuntimeError, match="no CUDA GPU"):
        induced_velocity_gpu(np.zeros((1, 3)), np.zeros((1, 3)), np.ones((1, 3)),
                             np.ones(1), np.ones(1))  # fmt: skip


def test_kernel_choice_is_validated():
    with pytest.raises(ValueError, match=r"FreeWakeSettings.kernel = 'tpu'.*'auto', 'cpu'"):
        FreeWakeSettings(kernel="tpu")
