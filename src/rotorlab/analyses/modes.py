"""Rotating natural frequencies and mode shapes of a blade.

The blade residual (:mod:`rotorlab.structure.beam`) is linearized about the undeformed
blade or its nonlinear static equilibrium under centrifugal loads, giving
``M q'' + C q' + K q = 0``; its eigenvalues are the rotating modes.  Each mode is
labelled flap, lag or torsion by the largest share of its kinetic energy
``x_g^H M_gg x_g`` among the coordinate groups.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import linear_sum_assignment

from ..definition import RotorDefinition
from ..errors import _MISSING, DefinitionError, Problem
from ..reprs import brief_repr
from ..solvers.eigen import quadratic_eigen
from ..solvers.newton import newton
from ..structure.beam import BeamModel, StructureSettings, build_beam
from ..threads import single_blas_thread

GROUPS = ("lag", "flap", "torsion")


@dataclass(frozen=True)
class Mode:
    """One rotating mode.

    Attributes
    ----------
    label : {"flap", "lag", "torsion"}
        Dominant kinetic-energy group.
    order : int
        1 for the first mode of that label, 2 for the second, ...
    frequency_rad_s : float
        Damped natural frequency ``omega`` (rad/s).
    frequency_hz : float
        ``omega / 2 pi`` (Hz).
    frequency_per_rev : float
        ``omega / Omega`` (-).
    decay_rate_per_s : float
        Real part of the eigenvalue (1/s); zero for the conservative blade.
    energy_fractions : dict
        Kinetic-energy share of lag, flap and torsion (sum 1).
    """

    label: str
    order: int
    frequency_rad_s: float
    frequency_hz: float
    frequency_per_rev: float
    decay_rate_per_s: float
    energy_fractions: dict


@dataclass(frozen=True)
class ModesResult:
    """Rotating modes of a blade at one rotor speed.

    Attributes
    ----------
    rotor_name : str
    omega_rad_s : float
        Rotor speed ``Omega`` (rad/s).
    modes : list of Mode
        Sorted by frequency.
    vectors : (n_dof, n_modes) complex array
        Mass-normalized eigenvectors in modal coordinates.
    static_q : (n_dof,) array
        State linearized about (zeros: undeformed blade).
    settings : StructureSettings
    """

    __repr__ = brief_repr

    rotor_name: str
    omega_rad_s: float
    modes: list
    vectors: np.ndarray
    static_q: np.ndarray
    settings: StructureSettings = field(repr=False)
    beam: BeamModel | None = field(default=None, repr=False)

    def shape(self, k: int, s) -> dict:
        """Mode ``k``'s shape at distances ``s`` (m) from the root: lag, flap (m) and twist (rad).

        Real parts, scaled so that the largest of the three displacement components
        (twist times the chord at 0.75 R) is 1.
        """
        if self.beam is None:
            raise ValueError("this result carries no beam model to evaluate shapes with")
        x = self.vectors[:, k]
        x = x * np.exp(-1j * np.angle(x[np.argmax(np.abs(x))]))  # real-valued phase
        d = {g: np.real(val) for g, val in self.beam.deflections(x, s).items()}
        chord = float(self.beam.rotor.blade.chord[-1])
        scale = max(
            np.abs(d["lag"]).max(), np.abs(d["flap"]).max(), chord * np.abs(d["torsion"]).max()
        )
        return {g: val / scale for g, val in d.items()}

    def frequencies_per_rev(self, label: str | None = None) -> np.ndarray:
        """Frequencies (per rev) of all modes, or of one label, in ascending order."""
        return np.array([m.frequency_per_rev for m in self.modes if label in (None, m.label)])

    def warnings(self) -> list[str]:
        """Return where the static equilibrium leaves the moderate-deflection range."""
        from .validity import deflection_warnings

        if not np.any(self.static_q) or self.beam is None:
            return []
        return deflection_warnings(self.beam, self.static_q, "static equilibrium")

    def to_dict(self) -> dict:
        """JSON-ready summary (units in the names)."""
        return {
            "rotor": self.rotor_name,
            "omega_rad_s": self.omega_rad_s,
            "linearized_about": "static equilibrium"
            if np.any(self.static_q)
            else "undeformed blade",
            "settings": {
                "n_flap": self.settings.n_flap,
                "n_lag": self.settings.n_lag,
                "n_torsion": self.settings.n_torsion,
                "shape_functions": self.settings.shape_functions,
            },
            "warnings": self.warnings(),
            "modes": [
                {
                    "label": m.label,
                    "order": m.order,
                    "frequency_rad_s": m.frequency_rad_s,
                    "frequency_hz": m.frequency_hz,
                    "frequency_per_rev": m.frequency_per_rev,
                    "energy_fractions": m.energy_fractions,
                }
                for m in self.modes
            ],
        }


#: Largest condition number of the assembled mass or stiffness matrix.  The bundled rotors
#: stay below 1e6; past 1e10 the lowest eigenvalues keep fewer than about six of double
#: precision's sixteen digits, and in practice such a matrix comes from a property many
#: orders of magnitude out of proportion (a 1e9 kg point mass gives 3e11, a flap
#: stiffness 1e6 times too large 8e9, a 1e30 N m/rad hinge spring 3e25).
MAX_CONDITION = 1e10


def check_matrices(M, K, omega: float, source: str = "<memory>") -> None:
    """Refuse mass and stiffness matrices that are non-finite or too ill-conditioned.

    The stiffness is checked as ``K + omega^2 M`` (``omega`` the nominal speed): a free
    hinge leaves ``K`` singular at zero speed, as it should, and the shift keeps that
    rigid mode from counting as ill-conditioning.

    Raises
    ------
    DefinitionError
        Naming the matrix, its condition number and the bound ``MAX_CONDITION``.
    """
    problems = []
    M, K = np.asarray(M, float), np.asarray(K, float)
    for name, A in (("mass", M), ("stiffness", K + omega**2 * M)):
        if not np.all(np.isfinite(A)):
            problems.append(Problem(f"blade ({name} matrix)", _MISSING,
                                    "has non-finite entries: a property overflows", source))  # fmt: skip
            continue
        w = np.abs(np.linalg.eigvalsh(0.5 * (A + A.T)))
        cond = w.max() / w.min() if w.min() > 0 else np.inf
        if not cond <= MAX_CONDITION:
            problems.append(
                Problem(
                    f"blade ({name} matrix)",
                    float(cond),
                    f"condition number above {MAX_CONDITION:.0e}: a blade property, point "
                    "mass or root spring is out of proportion to the rest by many orders of "
                    "magnitude, and the frequencies would be meaningless",
                    source,
                )
            )
    if problems:
        raise DefinitionError(problems)


def linear_matrices(beam: BeamModel, q0=None, theta_c=0.0, omega=None):
    """``M, C, K`` of the blade linearized about ``q0`` (default: undeformed)."""
    q0 = np.zeros(beam.n_dof) if q0 is None else np.asarray(q0, float)
    zero = np.zeros(beam.n_dof)
    J = beam.jacobians(q0, zero, zero, theta_c=theta_c, omega=omega)
    return J["qdd"], J["qd"], J["q"]


def static_equilibrium(beam: BeamModel, theta_c=0.0, omega=None, load=None, tol=1e-11):
    """Nonlinear static deflection ``R(q, 0, 0) = load`` under centrifugal (+ given) loads.

    Returns
    -------
    NewtonResult
        ``x`` is the static ``q``.
    """
    zero = np.zeros(beam.n_dof)
    load = zero if load is None else np.asarray(load, float)

    def fun(q):
        return beam.residual(q, zero, zero, theta_c=theta_c, omega=omega) - load

    def jac(q):
        return beam.jacobians(q, zero, zero, theta_c=theta_c, omega=omega)["q"]

    scale = float(np.linalg.norm(jac(zero).diagonal())) * 1e-3
    return newton(fun, jac, zero, tol=tol, scale=scale)


def rotating_modes(
    rotor: RotorDefinition | BeamModel,
    omega: float | None = None,
    settings: StructureSettings | None = None,
    theta_c: float = 0.0,
    about_static: bool = False,
    n_modes: int | None = None,
) -> ModesResult:
    """Rotating natural frequencies of the blade.

    Parameters
    ----------
    rotor : RotorDefinition or BeamModel
        The rotor (its blade is built with ``settings``) or a prebuilt beam.
    omega : float, optional
        Rotor speed (rad/s); default the rotor's nominal speed.
    settings : StructureSettings, optional
        Number of shape functions etc.
    theta_c : float
        Collective pitch (rad) at which to linearize.
    about_static : bool
        Linearize about the nonlinear static equilibrium instead of the undeformed blade.
    n_modes : int, optional
        Keep only the lowest ``n_modes``.

    Raises
    ------
    DefinitionError
        The assembled matrices are non-finite or ill-conditioned (:func:`check_matrices`).
    """
    beam = rotor if isinstance(rotor, BeamModel) else build_beam(rotor, settings)
    om = beam.omega if omega is None else float(omega)
    q0 = static_equilibrium(beam, theta_c, om).x if about_static else np.zeros(beam.n_dof)
    M, C, K = linear_matrices(beam, q0, theta_c, om)
    check_matrices(M, K, beam.omega, beam.rotor.name)
    with single_blas_thread():  # a few dozen dofs: threads only contend
        eig = quadratic_eigen(M, C, K)
    lam, vec = eig.eigenvalues, eig.vectors
    if not np.all(np.isfinite(lam)):
        raise DefinitionError(
            [Problem("blade (eigenvalues)", _MISSING, "non-finite frequencies: the blade "
                     "matrices are singular or overflow", beam.rotor.name)]
        )  # fmt: skip
    if n_modes is not None:
        lam, vec = lam[:n_modes], vec[:, :n_modes]
    fractions = energy_fractions(beam, M, vec)
    counts = dict.fromkeys(GROUPS, 0)
    modes = []
    for k, lam_k in enumerate(lam):
        frac = {g: float(fractions[g][k]) for g in GROUPS}
        label = max(frac, key=frac.get)
        counts[label] += 1
        freq = float(abs(lam_k.imag)) if abs(lam_k.imag) > 0 else float(abs(lam_k))
        modes.append(
            Mode(
                label=label,
                order=counts[label],
                frequency_rad_s=freq,
                frequency_hz=freq / (2 * np.pi),
                frequency_per_rev=freq / om if om > 0 else float("nan"),
                decay_rate_per_s=float(lam_k.real),
                energy_fractions=frac,
            )
        )
    return ModesResult(beam.rotor.name, om, modes, vec, q0, beam.settings, beam)


def energy_fractions(beam: BeamModel, M, vectors) -> dict:
    """Kinetic-energy share of each coordinate group for each mode (columns of ``vectors``)."""
    parts = {}
    for g in GROUPS:
        s = beam.slices[g]
        x = vectors[s]
        parts[g] = np.abs(np.einsum("ik,ij,jk->k", x.conj(), M[s, s], x))
    total = sum(parts.values())
    return {g: parts[g] / total for g in GROUPS}


@dataclass(frozen=True)
class FanResult:
    """Modes tracked across rotor speed (a fan / Southwell / Campbell diagram).

    Attributes
    ----------
    rotor_name : str
    nominal_omega_rad_s : float
    omega_rad_s : (n_speeds,) array
        Rotor speeds (rad/s), increasing.
    frequency_rad_s : (n_speeds, n_modes) array
        Mode ``j`` followed by eigenvector continuity (MAC) across speeds.
    labels : list of str
        ``"flap 1"``, ``"lag 1"``, ... as labelled at the nominal speed.
    character : (n_speeds, n_modes) array of str
        Dominant energy group of each tracked mode at each speed: branches that veer
        (flap-lag coupling through twist and Coriolis forces) change character.
    """

    __repr__ = brief_repr

    rotor_name: str
    nominal_omega_rad_s: float
    omega_rad_s: np.ndarray
    frequency_rad_s: np.ndarray
    labels: list
    character: np.ndarray

    def to_dict(self) -> dict:
        """JSON-ready tables (rad/s and per nominal rev)."""
        return {
            "rotor": self.rotor_name,
            "nominal_omega_rad_s": self.nominal_omega_rad_s,
            "omega_rad_s": self.omega_rad_s.tolist(),
            "modes": [
                {
                    "label": lab,
                    "frequency_rad_s": self.frequency_rad_s[:, j].tolist(),
                    "character": self.character[:, j].tolist(),
                }
                for j, lab in enumerate(self.labels)
            ],
        }


def fan_diagram(
    rotor: RotorDefinition,
    fractions=None,
    settings: StructureSettings | None = None,
    n_modes: int = 8,
    progress=None,
) -> FanResult:
    """Track the lowest ``n_modes`` from 0 to 120 % of the nominal rotor speed.

    Modes are matched between neighbouring speeds by the modal assurance criterion
    ``MAC = |x_a^H M x_b|^2`` (mass-normalized vectors) with an optimal assignment, so
    crossing modes keep their identity.
    """
    beam = build_beam(rotor, settings)
    fractions = np.linspace(0.0, 1.2, 25) if fractions is None else np.asarray(fractions, float)
    nominal = beam.omega
    speeds = fractions * nominal
    n_track = n_modes + 4  # spare modes so that one rising above the band can be swapped in
    freqs = np.zeros((speeds.size, n_modes))
    character = np.empty((speeds.size, n_modes), dtype=object)
    prev = None
    labels = None
    for i, om in enumerate(speeds):
        res = rotating_modes(beam, omega=om, n_modes=n_track)
        M = linear_matrices(beam, omega=om)[0]
        vec = res.vectors
        f = np.array([m.frequency_rad_s for m in res.modes])
        if prev is None:
            idx = np.arange(n_modes)
        else:
            mac = np.abs(prev.conj().T @ M @ vec) ** 2
            _, idx = linear_sum_assignment(-mac)
        freqs[i] = f[idx]
        character[i] = [res.modes[j].label for j in idx]
        prev = vec[:, idx]
        if progress:
            progress(i + 1, speeds.size)
        if abs(om - nominal) <= 1e-12 * nominal or (labels is None and i == speeds.size - 1):
            labels = [f"{res.modes[j].label} {res.modes[j].order}" for j in idx]
    if labels is None:
        at_nominal = rotating_modes(beam, n_modes=n_modes)
        labels = [f"{m.label} {m.order}" for m in at_nominal.modes]
    return FanResult(rotor.name, nominal, speeds, freqs, labels, character.astype(str))
