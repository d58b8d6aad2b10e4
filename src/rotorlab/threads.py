"""BLAS thread limits for small dense problems.

A dense solve of a few hundred unknowns gains nothing from BLAS threads, and on a loaded
machine their spin-waiting costs tens of times the solve (a 150-dof generalized eigenproblem
took 1.3 s with OpenBLAS threads against 17 ms on one, on two busy cores).
"""

from __future__ import annotations

from functools import cache

from threadpoolctl import ThreadpoolController


@cache
def _controller() -> ThreadpoolController:
    # Inspecting the loaded libraries costs ~1 ms; do it once per process.
    return ThreadpoolController()


def single_blas_thread():
    """Context manager: BLAS on one thread inside the block."""
    return _controller().limit(limits=1, user_api="blas")
