"""Thread limits: BLAS for small dense problems, BLAS and numba in worker processes.

A dense solve of a few hundred unknowns gains nothing from BLAS threads, and on a loaded
machine their spin-waiting costs tens of times the solve (a 150-dof generalized eigenproblem
took 1.3 s with OpenBLAS threads against 17 ms on one, on two busy cores).

Worker processes that run side by side (``rotorlab study``, ``rotorlab sweep``) call
:func:`limit_worker_threads` first, so that workers x threads stays within the cores:
each worker's BLAS on one thread and its numba kernels on ``cores // workers`` threads (on
2 cores, the seed study with two workers took 20.9 s instead of 29.3 s with BLAS on one
thread; docs/study.md).  numpy and scipy each load their own OpenBLAS, scipy's only with
``scipy.linalg``, and a limit reaches only the libraries already loaded: both helpers load
scipy's before setting it.
"""

from __future__ import annotations

import os
from functools import cache

# What BLAS builds read when they are loaded after the limit was set.
_BLAS_ENV = ("OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "BLIS_NUM_THREADS")


@cache
def _controller():
    # Inspecting the loaded libraries costs ~1 ms; do it once per process, after scipy's
    # BLAS is loaded (numpy's is loaded with numpy).
    import scipy.linalg  # noqa: F401
    from threadpoolctl import ThreadpoolController

    return ThreadpoolController()


def single_blas_thread():
    """Context manager: BLAS on one thread inside the block."""
    return _controller().limit(limits=1, user_api="blas")


def threads_per_worker(workers: int, cores: int | None = None) -> int:
    """Threads each of ``workers`` processes may use so that they fit the cores (>= 1)."""
    cores = cores or os.cpu_count() or 1
    return max(1, cores // max(1, workers))


def limit_worker_threads(numba_threads: int = 1) -> None:
    """Limit this process's threads for good: BLAS to one, numba to ``numba_threads``.

    For a worker process among others (a process-pool initializer, a Dask task); not for
    a user's interactive process, whose limits it would change for the rest of its life.

    Parameters
    ----------
    numba_threads : int
        Threads for numba's parallel kernels, at most numba's ``NUMBA_NUM_THREADS``.
    """
    import numba

    for name in _BLAS_ENV:
        os.environ[name] = "1"
    _controller().limit(limits=1, user_api="blas")  # not used as a context: it stays set
    numba.set_num_threads(max(1, min(int(numba_threads), numba.config.NUMBA_NUM_THREADS)))
