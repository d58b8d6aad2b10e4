"""Where numba's threads start to pay in the Biot-Savart kernel: serial vs parallel by size.

For calls of ``n`` targets x ``n`` segments (1e3 to 1.7e7 interactions; the free wake's
calls are 5e4-1e5), the serial kernel and the parallel one on all of numba's threads are
timed interleaved, best of ``repeat`` (each sample loops the call for at least ``min_s``),
and the ratio serial / parallel is printed: above 1 the threads pay.  The crossover is
the smallest size from which the threads pay at that size and every larger one; it is
what ``PARALLEL_MIN_INTERACTIONS`` in ``rotorlab.aero.freewake.biot_savart`` is set from.
The machine's load (other jobs) moves it a lot: the load average is printed with it.
Both kernels give the same velocities (checked to 1e-12).

    python benchmarks/bench_biot_savart_threads.py [--smoke] [--json PATH]
"""

from __future__ import annotations

import os

import _record
import numba
import numpy as np

from rotorlab.aero.freewake.biot_savart import PARALLEL_MIN_INTERACTIONS, induced_velocity

SIZES = (32, 64, 128, 256, 362, 512, 724, 1024, 1448, 2048, 2896, 4096)


def run(sizes=SIZES, repeat=5, min_s=0.02, threads=None) -> dict:
    """Best time per call (s) of each kernel by size, their ratio and the crossover."""
    threads = threads or numba.config.NUMBA_NUM_THREADS
    saved = numba.get_num_threads()
    numba.set_num_threads(threads)
    rng = np.random.default_rng(0)
    rows = []
    try:
        for n in sizes:
            targets = rng.normal(size=(n, 3))
            a = rng.normal(size=(n, 3))
            b = a + 0.1 * rng.normal(size=(n, 3))
            gamma = rng.normal(size=n)
            rc = np.full(n, 0.02)
            args = (targets, a, b, gamma, rc)
            calls = {p: (lambda p=p, args=args: induced_velocity(*args, parallel=p))
                     for p in (False, True)}  # fmt: skip
            vs, vp = calls[False](), calls[True]()  # compiled (or loaded) outside the timing
            np.testing.assert_allclose(vp, vs, rtol=0, atol=1e-12 * np.abs(vs).max())
            best = {False: np.inf, True: np.inf}
            for _ in range(repeat):
                for p in (False, True):
                    best[p] = min(best[p], _record.per_call(calls[p], min_s))
            rows.append({"interactions": n * n, "serial_s": best[False],
                         "parallel_s": best[True],
                         "serial_over_parallel": best[False] / best[True]})  # fmt: skip
    finally:
        numba.set_num_threads(saved)
    crossover = None
    for row in reversed(rows):
        if row["serial_over_parallel"] <= 1.0:
            break
        crossover = row["interactions"]
    return {
        "threads": threads,
        "load_average_1min": os.getloadavg()[0],
        "rows": rows,
        "crossover_interactions": crossover,
        "parallel_min_interactions_in_code": PARALLEL_MIN_INTERACTIONS,
    }


def main():
    p = _record.parser(__doc__, smoke="three small sizes, one repeat")
    p.add_argument("--repeat", type=int, default=5)
    args = p.parse_args()
    res = run((32, 128, 512), 1, 0.005) if args.smoke else run(repeat=args.repeat)
    print(f"numba threads {res['threads']}, load average {res['load_average_1min']:.2f}")
    print(f"{'interactions':>13s} {'serial ms':>10s} {'parallel ms':>12s} {'serial/parallel':>16s}")
    for r in res["rows"]:
        print(f"{r['interactions']:13d} {1e3 * r['serial_s']:10.3f} {1e3 * r['parallel_s']:12.3f} "
              f"{r['serial_over_parallel']:16.2f}")  # fmt: skip
    print(f"threads pay from {res['crossover_interactions'] or 'no measured size'} interactions "
          f"(PARALLEL_MIN_INTERACTIONS = {res['parallel_min_interactions_in_code']})")  # fmt: skip
    _record.write(res, args.json)


if __name__ == "__main__":
    main()
