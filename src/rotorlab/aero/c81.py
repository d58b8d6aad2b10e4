"""C81 airfoil tables: reader and bilinear interpolation.

The C81 format (the rotorcraft industry's airfoil table; e.g. the CAMRAD and RCAS input
manuals): a header line with the airfoil name (columns 1-30) and six 2-digit counts
``ML NL MD ND MM NM`` (Mach numbers and angles of attack of the lift, drag and moment
tables); then each table: a row of Mach numbers (first field blank), then one row per
angle of attack (deg) followed by the coefficient at every Mach number.  Fields are
7 characters wide, at most 9 values after the first field on a line; longer rows continue
on the next line after 7 blanks.  Angles outside the table are clamped to its ends.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np


@dataclass(frozen=True)
class C81Block:
    """One coefficient table: ``values[i_alpha, i_mach]``, angles in rad."""

    alpha: np.ndarray
    mach: np.ndarray
    values: np.ndarray

    def __call__(self, alpha, mach):
        """Bilinear interpolation (clamped at the table edges); complex-safe in ``alpha``."""
        ar = np.real(alpha)
        i = np.clip(np.searchsorted(self.alpha, ar) - 1, 0, self.alpha.size - 2)
        a0, a1 = self.alpha[i], self.alpha[i + 1]
        t = (alpha - a0) / (a1 - a0)
        t = np.where((ar >= a0) & (ar <= a1), t, np.clip(np.real(t), 0, 1))
        mr = (
            np.real(np.asarray(mach, dtype=complex))
            if np.iscomplexobj(mach)
            else np.asarray(mach, float)
        )
        if self.mach.size == 1:
            j = np.zeros_like(i)
            s = np.zeros_like(np.real(t))
        else:
            j = np.clip(np.searchsorted(self.mach, mr) - 1, 0, self.mach.size - 2)
            s = np.clip((mr - self.mach[j]) / (self.mach[j + 1] - self.mach[j]), 0, 1)
        jj = np.minimum(j + 1, self.mach.size - 1)
        v = self.values
        low = v[i, j] + t * (v[i + 1, j] - v[i, j])
        high = v[i, jj] + t * (v[i + 1, jj] - v[i, jj])
        return low + s * (high - low)


@dataclass(frozen=True)
class C81Table:
    """A whole C81 airfoil: name and lift, drag and moment blocks."""

    name: str
    lift: C81Block
    drag: C81Block
    moment: C81Block


class C81Error(ValueError):
    """A C81 file is malformed; the message names the file, line and column."""


MAX_BYTES = 10 << 20


def _fields(line: str) -> list[str]:
    return [line[k : k + 7] for k in range(0, len(line.rstrip("\n")), 7)]


def read_c81(path: str | Path, max_bytes: int = MAX_BYTES) -> C81Table:
    """Read a C81 file, checking every count, number and grid.

    Parameters
    ----------
    path : str or Path
        The file.
    max_bytes : int
        Refuse larger files (a C81 table of 99 x 99 points is well under 1 MiB).

    Raises
    ------
    C81Error
        A ``ValueError`` naming the file, line and column of the problem: the header
        counts, a field that is not a finite number, angles or Mach numbers that do
        not increase, a table cut short, or text after the last table.
    """
    path = Path(path)
    try:
        size = path.stat().st_size
        if size > max_bytes:
            raise C81Error(f"{path}: {size} bytes; the limit is {max_bytes} bytes")
        lines = path.read_text(encoding="utf-8", errors="replace").splitlines()
    except OSError as exc:
        raise C81Error(f"{path}: cannot read: {exc}") from None
    if not any(line.strip() for line in lines):
        raise C81Error(f"{path}: empty C81 file")
    head = lines[0]
    counts = []
    for k in range(6):
        text = head[30 + 2 * k : 32 + 2 * k]
        if not text.strip().isdigit():
            raise C81Error(
                f"{path}:1:{31 + 2 * k}: header count {k + 1} of 6 is {text!r}; the header "
                "holds the name (columns 1-30) and six 2-digit counts ML NL MD ND MM NM"
            )
        counts.append(int(text))
    pos = 1

    def number(text: str, line_no: int, col: int) -> float:
        try:
            value = float(text)
        except ValueError:
            value = float("nan")
        if not np.isfinite(value):
            raise C81Error(f"{path}:{line_no}:{col}: {text.strip()!r} is not a finite number")
        return value

    def read_row(n_values: int, first_blank: bool, what: str):
        nonlocal pos
        values = []
        lead = None
        first = True
        while len(values) < n_values:
            if pos >= len(lines):
                raise C81Error(f"{path}:{pos + 1}: file ends inside {what} "
                               f"({len(values)} of {n_values} values read)")  # fmt: skip
            line_no = pos + 1
            f = _fields(lines[pos])
            pos += 1
            if first:
                lead = None if first_blank else number(f[0] if f else "", line_no, 1)
                first = False
            for i, x in enumerate(f[1:], start=1):
                if x.strip():
                    values.append(number(x, line_no, 7 * i + 1))
        if len(values) > n_values:
            raise C81Error(f"{path}:{pos}: {what} has {len(values)} values; the header says "
                           f"{n_values}")  # fmt: skip
        return lead, values

    blocks = []
    for k, table in enumerate(("lift", "drag", "moment")):
        n_mach, n_alpha = counts[2 * k], counts[2 * k + 1]
        if n_mach < 1 or n_alpha < 2:
            raise C81Error(f"{path}:1:{31 + 4 * k}: the {table} table has {n_mach} Mach numbers "
                           f"and {n_alpha} angles; it needs at least 1 and 2")  # fmt: skip
        mach_line = pos + 1
        _, mach = read_row(n_mach, True, f"the {table} table's Mach row")
        if np.any(np.diff(mach) <= 0):
            raise C81Error(f"{path}:{mach_line}: the {table} table's Mach numbers must "
                           f"increase, got {mach}")  # fmt: skip
        rows, row_lines = [], []
        for i in range(n_alpha):
            row_lines.append(pos + 1)
            rows.append(read_row(n_mach, False, f"the {table} table's angle row {i + 1}"))
        alpha_deg = np.array([r[0] for r in rows])
        bad = np.flatnonzero(np.diff(alpha_deg) <= 0)
        if bad.size:
            i = bad[0] + 1
            raise C81Error(f"{path}:{row_lines[i]}:1: the {table} table's angles of attack "
                           f"must increase: {alpha_deg[i]} after {alpha_deg[i - 1]}")  # fmt: skip
        blocks.append(C81Block(np.radians(alpha_deg), np.array(mach),
                               np.array([r[1] for r in rows])))  # fmt: skip
    extra = [i for i in range(pos, len(lines)) if lines[i].strip()]
    if extra:
        raise C81Error(f"{path}:{extra[0] + 1}: text after the moment table (the header's "
                       "counts may be too small)")  # fmt: skip
    return C81Table(head[:30].strip(), *blocks)


def write_c81(path: str | Path, name: str, alpha_deg, mach, cl, cd, cm) -> Path:
    """Write a C81 file (same grid for the three tables); ``cl[i_alpha, i_mach]``."""
    alpha_deg, mach = np.asarray(alpha_deg, float), np.asarray(mach, float)
    if not (1 <= mach.size <= 99 and 2 <= alpha_deg.size <= 99):
        raise ValueError(
            f"C81 counts are two-digit fields: 1-99 Mach numbers and 2-99 angles, got {mach.size} and {alpha_deg.size}"
        )

    def row(first: str, values) -> list[str]:
        out, chunk = [], list(values)
        text = first
        for k, v in enumerate(chunk):
            if k and k % 9 == 0:
                out.append(text)
                text = " " * 7
            text += f"{v:7.4f}"[:7]
        out.append(text)
        return out

    lines = [f"{name:<30}" + "".join(f"{n:2d}" for n in [mach.size, alpha_deg.size] * 3)]
    for table in (cl, cd, cm):
        lines += row(" " * 7, mach)
        for i, a in enumerate(alpha_deg):
            lines += row(f"{a:7.2f}"[:7], np.asarray(table)[i])
    Path(path).write_text("\n".join(lines) + "\n", encoding="utf-8")
    return Path(path)
