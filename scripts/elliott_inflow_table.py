"""The Elliott et al. measured inflow against momentum theory and the linear models.

Prints, as Markdown, per case (``rotorlab.analyses.validation.elliott_inflow_fit``): the
measured inflow over the disk fitted by ``l_0 + x (l_1c cos psi + l_1s sin psi)`` and its
``k_x = l_1c / l_0``, ``k_y = l_1s / l_0``, the RMS of the data about the fit, and beside
them momentum theory's mean induced inflow and the linear models' ``k_x, k_y`` at the
case's advance ratio and thrust (docs/validation.md).

    python3 scripts/elliott_inflow_table.py
"""

from __future__ import annotations

from rotorlab.analyses.validation import ELLIOTT_CASES, elliott_inflow_fit


def main() -> None:
    """Print the table."""
    print("| mu | points | measured l_0 | momentum lambda_i | free stream mu tan(-alpha) | "
          "measured k_x, k_y | Drees k_x, k_y | Pitt-Peters k_x | Coleman k_x | RMS about the fit |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|---|---|")
    for case in ELLIOTT_CASES:
        d = elliott_inflow_fit(case)
        m, k = d["measured"], d["models"]
        print(f"| {d['advance_ratio']:.3f} | {d['points']} | {m['l0']:.4f} | "
              f"{d['momentum_lambda_i']:.4f} | {d['free_stream_inflow']:.4f} | "
              f"{m['kx']:.2f}, {m['ky']:+.2f} | {k['drees']['kx']:.2f}, {k['drees']['ky']:+.2f} | "
              f"{k['pitt-peters']['kx']:.2f} | {k['coleman']['kx']:.2f} | "
              f"{m['rms_about_fit']:.4f} |")  # fmt: skip


if __name__ == "__main__":
    main()
