"""A harmonic-balance Newton step's dense solve on BLAS's default threads vs on one thread.

The coupled trim of bo105-smart (8 harmonics) solves a 361 x 361 Jacobian a Newton step;
``rotorlab.solvers.harmonic_balance`` does it inside ``single_blas_thread()``.  Times
``numpy.linalg.solve`` of a random well-conditioned matrix of that size (``--n``) both
ways, interleaved, best of ``repeat`` (each sample loops for at least ``min_s``), and
prints the ratio; on a loaded machine the default threads wait for each other.

    python benchmarks/bench_blas_threads.py [--n 361] [--json PATH]
"""

from __future__ import annotations

import os

import _record
import numpy as np
from threadpoolctl import threadpool_info

from rotorlab.threads import single_blas_thread


def run(n=361, repeat=7, min_s=0.05) -> dict:
    """Best time per solve (s) on the default BLAS threads and on one, and their ratio."""
    rng = np.random.default_rng(0)
    A = rng.normal(size=(n, n)) + n * np.eye(n)
    b = rng.normal(size=n)

    def one_thread():
        with single_blas_thread():
            return np.linalg.solve(A, b)

    np.testing.assert_allclose(one_thread(), np.linalg.solve(A, b), rtol=1e-12)
    best = {"default_threads": np.inf, "one_thread": np.inf}
    for _ in range(repeat):
        best["default_threads"] = min(
            best["default_threads"], _record.per_call(lambda: np.linalg.solve(A, b), min_s)
        )
        best["one_thread"] = min(best["one_thread"], _record.per_call(one_thread, min_s))
    blas = [lib for lib in threadpool_info() if lib["user_api"] == "blas"]
    return {
        "n": n,
        "default_blas_threads": max((lib["num_threads"] for lib in blas), default=None),
        "load_average_1min": os.getloadavg()[0],
        "best_s": best,
        "speedup_one_thread": best["default_threads"] / best["one_thread"],
    }


def main():
    p = _record.parser(__doc__)
    p.add_argument("--n", type=int, default=361)
    args = p.parse_args()
    res = run(args.n)
    b = res["best_s"]
    print(f"{res['n']} x {res['n']} solve, load average {res['load_average_1min']:.2f}: "
          f"{res['default_blas_threads']} BLAS threads {1e3 * b['default_threads']:.3f} ms, "
          f"one {1e3 * b['one_thread']:.3f} ms, ratio {res['speedup_one_thread']:.2f}")  # fmt: skip
    _record.write(res, args.json)


if __name__ == "__main__":
    main()
