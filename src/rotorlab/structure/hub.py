"""Hub and root terms of the blade: hinge frames, root springs and dampers, pitch link, delta3.

What the root adds to the beam of :mod:`rotorlab.structure.beam` (``docs/structure.md``,
"Hubs and roots"):

- where each bending set starts: a flap hinge at ``e_f`` and a lag hinge at
  ``e_l >= e_f``; the lag functions vanish inboard of the lag hinge (the blade between
  the hinges is rigid in lag), the rigid lag rotation is ``(r - e_l) / (R - e_l)``;
- the hinge springs ``1/2 K_beta w'(e_f)^2 + 1/2 K_zeta v'(e_l)^2`` (the elastomeric
  damper's storage stiffness ``K'`` in parallel with ``K_zeta``);
- the lag damper, the Rayleigh dissipation ``1/2 C_zeta v_dot'(e_l)^2`` with
  ``C_zeta`` the viscous damper plus the elastomer's ``K'' / omega_ref`` (exact at
  ``omega_ref`` only);
- the pitch link: a rigid root-pitch function ``phi = 1`` along the blade with the
  spring ``1/2 K_pl phi(root)^2`` (``K_pl -> infinity`` is the clamped torsion);
- the kinematic pitch-flap coupling: the root pitch ``theta_c - tan(delta_3) beta``,
  ``beta = w'(e_f)`` the flap hinge rotation, as a nodal input of the beam (so its
  linearization and the airloads see it) whose virtual work ``-tan(delta_3) delta beta``
  times the blade's pitching moment enters the flap equations.

All functions are pure; the beam keeps their results as fields.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..definition import HingeRoot, RotorDefinition
from .shapes import bending_basis


@dataclass(frozen=True)
class RootRestraint:
    """Root springs, dampers and couplings of one blade in SI units.

    Attributes
    ----------
    lag_spring : float
        ``K_zeta`` (N m/rad) on the lag hinge rotation ``v'(e_l)``, the elastomer's
        storage stiffness included.
    flap_spring : float
        ``K_beta`` (N m/rad) on the flap hinge rotation ``w'(e_f)``.
    lag_damping : float
        ``C_zeta`` (N m s/rad) on ``v_dot'(e_l)``: viscous damper plus ``K'' / omega_ref``.
    pitch_link_stiffness : float or None
        ``K_pl`` (N m/rad) on the root pitch ``phi(root)``; None: rigid control system.
    delta3 : float
        ``delta_3`` (rad), root pitch ``-tan(delta_3) beta``.
    """

    lag_spring: float = 0.0
    flap_spring: float = 0.0
    lag_damping: float = 0.0
    pitch_link_stiffness: float | None = None
    delta3: float = 0.0


def root_restraint(rotor: RotorDefinition) -> RootRestraint:
    """Collect the root springs, dampers, pitch link and delta3 of ``rotor``."""
    root = rotor.rotor.root
    if not isinstance(root, HingeRoot):
        return RootRestraint(pitch_link_stiffness=root.pitch_link_stiffness)
    k_lag, c_lag = root.lag_spring, root.lag_damper
    if root.elastomeric_damper is not None:
        k_lag += root.elastomeric_damper.storage_stiffness
        c_lag += root.elastomeric_damper.viscous_equivalent(rotor.rotor.rotor_speed)
    return RootRestraint(
        lag_spring=k_lag,
        flap_spring=root.flap_spring,
        lag_damping=c_lag,
        pitch_link_stiffness=root.pitch_link_stiffness,
        delta3=math.radians(root.delta3_deg),
    )


def bending_frames(rotor: RotorDefinition) -> dict:
    """Where each bending set starts, and whether it has a rigid hinge rotation.

    Returns
    -------
    dict
        ``{"v": (start, rigid), "w": (start, rigid)}``: lag and flap functions start at
        ``start`` (m from the axis: the lag hinge, the flap hinge or the clamp) and
        vanish inboard of it; ``rigid`` prepends the hinge rotation.
    """
    hinged = isinstance(rotor.rotor.root, HingeRoot)
    return {"v": (rotor.lag_hinge_offset_m, hinged), "w": (rotor.root_offset_m, hinged)}


def hub_bending_basis(n_modes, r, frame, tip, root, attachments=()):
    """Bending functions of one set (values, slopes 1/m, curvatures 1/m^2) at radii ``r`` (m).

    The functions of :func:`~rotorlab.structure.shapes.bending_basis` on
    ``[start, tip]`` in the distance ``r - start``, zero inboard of ``start``.
    ``attachments`` are distances from the blade root ``root`` (m), as the beam keeps them.
    """
    start, rigid = frame
    r = np.asarray(r, dtype=float)
    shift = start - root
    attach = tuple((a - shift, b - shift) for a, b in attachments)
    p = bending_basis(n_modes, np.maximum(r - start, 0.0), tip - start, rigid, attach)
    if shift == 0.0:
        return p
    outboard = r >= start
    return tuple(np.where(outboard, x, 0.0) for x in p)


def with_root_pitch(values, derivative: int, restraint: RootRestraint):
    """Prepend the rigid root-pitch function ``phi = 1`` when a pitch link is flexible.

    ``values`` are the torsion functions' ``derivative``-th derivatives (n_functions, n).
    """
    if restraint.pitch_link_stiffness is None:
        return values
    row = np.full((1, values.shape[-1]), 1.0 if derivative == 0 else 0.0)
    return np.concatenate([row, values])


def pitch_flap_function(w1_root, n_nodes: int, restraint: RootRestraint):
    """``d(root pitch)/dW`` at every node, ``-tan(delta_3) w_j'(e_f)`` (rad/m), or None.

    The same array is the nodal input's derivative (root pitch from the flap
    coordinates) and the test function of the pitching moment in the flap equations
    (its virtual work through ``delta theta = -tan(delta_3) delta beta``).
    """
    if restraint.delta3 == 0.0:
        return None
    return -math.tan(restraint.delta3) * np.outer(w1_root, np.ones(n_nodes))


def root_matrices(restraint: RootRestraint, basis: dict, slices: dict, n_dof: int):
    """Root stiffness and damping in modal coordinates, ``(K, C)``; each None when absent.

    ``K = K_zeta a_v a_v^T + K_beta a_w a_w^T + K_pl a_t a_t^T`` and
    ``C = C_zeta a_v a_v^T`` with ``a`` the hinge slopes and root twist of the functions.
    """
    K = np.zeros((n_dof, n_dof))
    C = np.zeros((n_dof, n_dof))
    lag, flap, tors = slices["lag"], slices["flap"], slices["torsion"]
    K[lag, lag] = restraint.lag_spring * np.outer(basis["v1_root"], basis["v1_root"])
    K[flap, flap] = restraint.flap_spring * np.outer(basis["w1_root"], basis["w1_root"])
    if restraint.pitch_link_stiffness is not None:
        t_root = basis["t0_root"]
        K[tors, tors] = restraint.pitch_link_stiffness * np.outer(t_root, t_root)
    C[lag, lag] = restraint.lag_damping * np.outer(basis["v1_root"], basis["v1_root"])
    return (K if np.any(K) else None), (C if np.any(C) else None)
