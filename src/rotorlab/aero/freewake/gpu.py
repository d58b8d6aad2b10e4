"""Optional GPU Biot-Savart kernel (numba CUDA), the same formula as the CPU kernel.

One thread per target; the segments are staged through shared memory in tiles of
``TILE`` (one per thread of the block), so each segment is read from global memory once
per block instead of once per target.  The arithmetic is the CPU kernel's own function,
``rotorlab.aero.freewake.biot_savart.segment_velocity`` (Katz & Plotkin eq. 2.68 with a
regularized core) compiled as a CUDA device function, fp64, without data-dependent
branches in the segment loop: a target on a segment, on its extension or at an end point
gets zero, never NaN.

Nothing needs a GPU: :func:`gpu_available` is False without one (and under numba's CUDA
simulator, which runs the kernel on the CPU only for testing), and the wake solver then
uses the CPU kernel.  Install the CUDA target with ``pip install rotorlab[gpu]``.
"""

from __future__ import annotations

import functools
import math

import numba
import numpy as np

from .biot_savart import _coordinates, _core_code, _flat_groups, segment_velocity

try:  # the CUDA target is optional; the kernel refers to this module-level name
    from numba import cuda
except Exception:  # pragma: no cover - numba without a CUDA target
    cuda = None

#: Threads per block, and segments per shared-memory tile.
TILE = 128
#: Interactions per call below which ``kernel="auto"`` stays on the CPU: a kernel launch
#: plus the transfers cost tens of microseconds, as much as the CPU kernel spends on
#: about 1e6 interactions.
AUTO_MIN_INTERACTIONS = 1_000_000

_KERNELS: dict = {}


def simulated() -> bool:
    """Return whether numba's CUDA simulator (``NUMBA_ENABLE_CUDASIM=1``) stands in for a GPU."""
    from numba.core import config

    return bool(config.ENABLE_CUDASIM)


@functools.cache
def gpu_available() -> bool:
    """Return whether a CUDA GPU is usable (the simulator does not count; asked once)."""
    if cuda is None or simulated():
        return False
    try:
        return bool(cuda.is_available())
    except Exception:  # pragma: no cover - a broken driver is no GPU
        return False


def _make_kernel(code: int):
    # The CPU kernel's arithmetic, compiled as a device function with the kernel's flags.
    segment = cuda.jit(device=True, fastmath=code > 0)(segment_velocity)

    @cuda.jit(fastmath=code > 0)
    def kernel(tx, ty, tz, ax, ay, az, bx, by, bz, gamma, rc2, per_group, out):  # pragma: no cover
        # Grid (target blocks of a group, groups): a block's targets share one group.
        sh = cuda.shared.array((8, TILE), dtype=numba.float64)
        group = cuda.blockIdx.y
        n_groups = cuda.gridDim.y
        lane = cuda.threadIdx.x
        local = cuda.blockIdx.x * TILE + lane
        n_s = ax.size // n_groups
        lo = group * n_s
        t = group * per_group + local
        tt = group * per_group + min(local, per_group - 1)  # idle threads meet the barriers
        px, py, pz = tx[tt], ty[tt], tz[tt]
        vx = 0.0
        vy = 0.0
        vz = 0.0
        for base in range(0, n_s, TILE):
            j = lo + base + lane
            if base + lane < n_s:
                sh[0, lane] = ax[j]
                sh[1, lane] = ay[j]
                sh[2, lane] = az[j]
                sh[3, lane] = bx[j]
                sh[4, lane] = by[j]
                sh[5, lane] = bz[j]
                sh[6, lane] = gamma[j]
                sh[7, lane] = rc2[j]
            cuda.syncthreads()
            for s in range(min(TILE, n_s - base)):
                wx, wy, wz = segment(
                    px, py, pz, sh[0, s], sh[1, s], sh[2, s], sh[3, s], sh[4, s], sh[5, s],
                    sh[6, s], sh[7, s], code
                )  # fmt: skip
                vx += wx
                vy += wy
                vz += wz
            cuda.syncthreads()
        if local < per_group:
            inv4pi = 1.0 / (4.0 * math.pi)
            out[t, 0] = vx * inv4pi
            out[t, 1] = vy * inv4pi
            out[t, 2] = vz * inv4pi

    return kernel


def induced_velocity_gpu(targets, start, end, gamma, core_radius, core=None):
    """Velocity (T, 3) at ``targets`` from the segments, on the GPU.

    Same contract as :func:`rotorlab.aero.freewake.biot_savart.induced_velocity`.

    Raises
    ------
    RuntimeError
        When numba has no usable CUDA target (no GPU and no simulator).
    """
    if cuda is None or not (simulated() or gpu_available()):
        raise RuntimeError(
            "induced_velocity_gpu: no CUDA GPU is available (install rotorlab[gpu] on a "
            "machine with an NVIDIA GPU, or use the CPU kernel)"
        )
    targets, start, end, gamma, core_radius, shape = _flat_groups(
        targets, start, end, gamma, core_radius
    )
    n_t, per_group = targets.shape[0], shape[-2]
    out = np.zeros((n_t, 3))
    if n_t == 0 or start.shape[0] == 0:
        return out.reshape(shape)
    code = _core_code(core)
    if code not in _KERNELS:
        _KERNELS[code] = _make_kernel(code)
    cols = _coordinates(targets, start, end)
    args = [cuda.to_device(c) for c in (*cols, gamma, core_radius * core_radius)]
    d_out = cuda.to_device(out)
    blocks = ((per_group + TILE - 1) // TILE, n_t // per_group)
    _KERNELS[code][blocks, TILE](*args, per_group, d_out)
    return d_out.copy_to_host().reshape(shape)


def choose_kernel(kernel: str, interactions: int):
    """Return the velocity function for a ``FreeWakeSettings.kernel`` choice and call size.

    ``"cpu"``: the numba CPU kernel; ``"gpu"``: the GPU kernel (an error without a GPU);
    ``"auto"``: the GPU kernel when a GPU is present and the call has at least
    ``AUTO_MIN_INTERACTIONS`` target-segment pairs, the CPU kernel otherwise.
    """
    from .biot_savart import induced_velocity

    if kernel == "gpu" or (
        kernel == "auto" and interactions >= AUTO_MIN_INTERACTIONS and gpu_available()
    ):
        return induced_velocity_gpu
    return induced_velocity
