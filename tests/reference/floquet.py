"""The RK4 transition matrix integrated one column at a time.

The naive way the batched ``rotorlab.solvers.floquet.transition_matrix`` (all ``2n``
columns in one matrix trajectory) replaced: ``bench_floquet.py`` times the two and checks
they agree to round-off.
"""

from __future__ import annotations

import numpy as np

from rotorlab.solvers.floquet import transition_matrix


def transition_matrix_by_columns(A_samples, period: float) -> np.ndarray:
    """Integrate each column of the identity as its own trajectory and stack the results.

    ``A_samples`` and ``period`` as for ``transition_matrix``.
    """
    m = A_samples.shape[-1]
    columns = [transition_matrix(A_samples, period, np.eye(m)[:, j]) for j in range(m)]
    return np.stack(columns, axis=1)
