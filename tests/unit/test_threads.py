"""Thread limits of worker processes (study, sweep)."""

import multiprocessing
from concurrent.futures import ProcessPoolExecutor

import numba
import pytest
import threadpoolctl

from rotorlab.analyses.study import _init_worker
from rotorlab.threads import threads_per_worker


def test_threads_per_worker_fit_the_cores():
    assert threads_per_worker(2, cores=2) == 1
    assert threads_per_worker(4, cores=16) == 4
    assert threads_per_worker(1, cores=16) == 16
    assert threads_per_worker(3, cores=2) == 1  # never zero


@pytest.mark.parametrize("numba_threads", [1, 2])
def test_study_worker_runs_blas_on_one_thread_and_numba_on_its_share(numba_threads):
    ctx = multiprocessing.get_context("spawn")  # as run_study starts its workers
    with ProcessPoolExecutor(
        1, mp_context=ctx, initializer=_init_worker, initargs=(numba_threads,)
    ) as pool:
        info = pool.submit(threadpoolctl.threadpool_info).result()
        threads = pool.submit(numba.get_num_threads).result()
    blas = [lib for lib in info if lib["user_api"] == "blas"]
    # numpy's and scipy's OpenBLAS (scipy's loads only with scipy.linalg): both limited
    assert len(blas) >= 2, info
    assert all(lib["num_threads"] == 1 for lib in blas), blas
    assert threads == min(numba_threads, numba.config.NUMBA_NUM_THREADS)
