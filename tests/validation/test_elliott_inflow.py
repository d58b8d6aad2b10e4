"""Elliott et al. inflow measurements: the bundled data and what they can be read as.

Measured: NASA TM-100541/100542 (1988) and Hoad et al. (1989), as transcribed in
LSDOlab/BladeAD (``rotorlab/data/validation/elliott-inflow.csv``, provenance in its header).
"""

import numpy as np

from rotorlab.analyses.validation import ELLIOTT_CASES, elliott_inflow_fit, read_dataset


def test_the_three_cases_cover_the_disk():
    col = read_dataset("elliott-inflow")["columns"]
    assert len(col["case"]) == 468
    for case in ELLIOTT_CASES:
        pick = np.isclose(col["case"], float(case))
        assert pick.sum() > 140
        assert col["r_over_R"][pick].min() == 0.2 and col["r_over_R"][pick].max() >= 0.98
        assert len(np.unique(col["psi_deg"][pick])) >= 10


def test_more_downwash_over_the_rear_of_the_disk():
    """Read as minus the transcribed ratio, the data have k_x > 0 as every skewed-wake theory.

    Johnson, Helicopter Theory, sec. 4.2.1: more downwash over the rear of the disk; a
    sign or an azimuth origin read wrongly would reverse it.
    """
    for case in ELLIOTT_CASES:
        d = elliott_inflow_fit(case)
        assert d["measured"]["l0"] > 0 and d["measured"]["kx"] > 0
        assert abs(d["measured"]["ky"]) < 0.5 * d["measured"]["kx"]

