"""Biot-Savart kernel throughput: numba on 1 and 2 threads vs the numpy reference.

Interactions per second = targets x segments / time (best of ``repeat``), fp64, Vatistas
n = 2 core, random segments (a wake-like mix of distances).  All paths give the same
velocities (checked to 1e-12).  With a CUDA GPU the GPU kernel is timed too (transfers
included), against the CPU kernel in the same run.
"""

from __future__ import annotations

import _record
import numba
import numpy as np

from rotorlab.aero.freewake.biot_savart import induced_velocity, induced_velocity_reference
from rotorlab.aero.freewake.gpu import gpu_available, induced_velocity_gpu


def run(n_targets=4000, n_segments=4000, repeat=3, numpy_targets=400):
    """Return interactions/s for each path and the ratios."""
    rng = np.random.default_rng(0)
    targets = rng.normal(size=(n_targets, 3))
    a = rng.normal(size=(n_segments, 3))
    b = a + 0.1 * rng.normal(size=(n_segments, 3))
    gamma = rng.normal(size=n_segments)
    rc = np.full(n_segments, 0.02)
    induced_velocity(targets[:8], a, b, gamma, rc)  # compile outside the timing
    threads = numba.get_num_threads()
    out = {}
    for n in sorted({1, min(2, numba.config.NUMBA_NUM_THREADS)}):
        numba.set_num_threads(n)
        t, v = _record.best(lambda: induced_velocity(targets, a, b, gamma, rc), repeat)
        out[f"numba_{n}_thread_per_s"] = n_targets * n_segments / t
    numba.set_num_threads(threads)
    sub = targets[:numpy_targets]
    t, r = _record.best(lambda: induced_velocity_reference(sub, a, b, gamma, rc), repeat)
    out["numpy_per_s"] = numpy_targets * n_segments / t
    np.testing.assert_allclose(v[:numpy_targets], r, rtol=0, atol=1e-12 * np.abs(r).max())
    if gpu_available():
        induced_velocity_gpu(targets[:8], a, b, gamma, rc)  # compile outside the timing
        t, g = _record.best(lambda: induced_velocity_gpu(targets, a, b, gamma, rc), repeat)
        np.testing.assert_allclose(g, v, rtol=0, atol=1e-12 * np.abs(v).max())
        out["gpu_per_s"] = n_targets * n_segments / t
        out["gpu_over_best_numba"] = out["gpu_per_s"] / max(
            out[k] for k in out if k.startswith("numba_")
        )
    out["speedup_numba_1_thread_over_numpy"] = out["numba_1_thread_per_s"] / out["numpy_per_s"]
    if "numba_2_thread_per_s" in out:
        out["second_thread_gain"] = out["numba_2_thread_per_s"] / out["numba_1_thread_per_s"]
    return out


def main():
    p = _record.parser(__doc__, smoke="small size, as CI runs it")
    args = p.parse_args()
    res = run(800, 800, 2, 200) if args.smoke else run()
    _record.emit(res, args.json)


if __name__ == "__main__":
    main()
