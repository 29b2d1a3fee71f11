"""The whole arm's first natural frequency, all six joints (or joints 2-6), for the optimiser.

The summary's figure (``mechanisms.<name>.stiffness.first_natural_frequency_hz``,
``hsarm.arm_measures.stiffness_block``) is :func:`hsarm_core.stiffness.first_natural_frequency`
of the designed arm (:func:`design.handoff.designed_arm`): ``K v = w^2 M v`` in actuator
coordinates, ``M`` the complete arm's mass matrix (drive links, wrist bodies, tool and the
largest payload; the reflected rotor inertia left out: the motor held by its servo loop
sits on the far side of the spring), ``K = diag(1 / c_j)`` with each drive at its
softest slope K1 in series with the link members it carries (tube beams, coupler paths:
:func:`design.link_members.member_springs`, :func:`hsarm_core.stiffness.link_compliances`),
worst over the workspace and the wrist samples. This module writes the same quantity as
a function of the design variables (CasADi), so the constraint the optimiser sees and
the figure the summary reports are one number (tested to 1e-9).

How, without a symbolic ``Arm`` (a ``Body`` takes numbers):

* the drive links' geometry is fixed (the lengths must be fixed numbers), so the arm's
  kinematics is; the mass matrix is **linear** in each frame's inertial parameters
  (mass, first moment, inertia about the frame origin). At every sample point it is
  ``M = M_0 + Y pi``: ``M_0`` the mass matrix of every body the design does not change
  (the base arm's kept bodies and the payload: :func:`hsarm_core.mass_matrix`), ``Y``
  :func:`hsarm_core.dynamics.inertia_regressor` of the frames that carry drive links
  (the same CRBA with unit parameters), ``pi`` the drive bodies' parameters as
  expressions of the tube sizes, masses, offsets and counterweights, placed as
  :func:`design.handoff.design_to_arm` places them (:func:`design.handoff.link_placements`);
* the links' compliances over the scalar backend (:func:`hsarm_core.stiffness.link_compliances`)
  at the samples' actuator angles;
* the constraint "every natural frequency >= f_min" as the pivots of the LDL^T
  factorisation of ``K - w_min^2 M`` (:func:`hsarm_core.stiffness.frequency_margins`,
  Sylvester's law of inertia), ``>= 0`` at every sample point.

Why the pivots and not the eigenvalue: the pivots are rational functions of the entries
of M and K, smooth wherever the leading blocks are positive definite, with exact CasADi
first and second derivatives; the lowest eigenvalue is not differentiable where two
modes cross, which happens here: the base (joint 1 with the wrist roll) and the in-plane
(joints 2, 3 and 5) modes are nearly uncoupled and trade places as the design changes,
so a bound on the eigenvalue would give IPOPT a kinked constraint. The factorisation
eliminates the wrist joints first (Sylvester's law holds in any symmetric order): no drive
body enters their rows of M (only the bodies beyond the wrist move with its joints) and
they carry no link, so their pivots are numbers, checked once
(``natural_frequency.fixed_joints``: when they fail no design can pass, and the solver
says so at once), and the design's rows are the pivots of the 3 x 3 Schur complement of
joints 1-3: 3 N rows. The mass matrix is one constant sparse matrix-vector product
``Y pi`` and the factorisation elementwise over the N-columns, so the graph stays small.

``natural_frequency_modes: without_base`` (``NaturalFrequencyLimit.rigid_joints``) uses this
model unchanged with joint 1 held rigid: its row and column are left out of the
factorisation (2 N design rows) and of the eigen-solve (compliance 0). The base's mode is
set by the turret and the base drive; the drive links' design can only lower it (every
mass adds ``m r^2`` about the base axis), so a study whose base drive caps the all-joint
figure bounds the other modes and reports the all-joint one beside it
(``stiffness.requirement``).

Why the softest slope K1 (``drive_torque='zero'``) and the largest payload: the
tangent slope at the static torque is piecewise constant in the torque (K1, K2, K3), so
a bound on it would jump where a sample's torque crosses a break torque; K1 is the
slope at zero torque, which the drive passes through in every reversing move, and the
lowest, so the figure is a lower bound of the tangent frequency at any load. Adding
mass adds a positive semidefinite term to M, so every natural frequency falls
(Courant-Fischer): the largest payload of the range is its worst (tested).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import casadi as ca
import numpy as np

from hsarm_core import backend as B
from hsarm_core.arm import Arm
from hsarm_core.dynamics import inertia_regressor, joint_to_actuator, mass_matrix
from hsarm_core.errors import ModelError
from hsarm_core.stiffness import link_compliances

from .handoff import LinkPlacement, designed_arm, drive_body_names, link_placements
from .mechanisms import Mechanism

if TYPE_CHECKING:
    from .problem import DesignProblem

__all__ = ["ArmFrequencyModel", "arm_frequency_model", "sample_configurations"]


def sample_configurations(
    workspace: Any, mechanism: Mechanism, n_joints: int, wrist_deg: Any
) -> np.ndarray:
    """DH joint angles [rad], shape (K N, n): the workspace at every wrist sample.

    The workspace's ``theta1``, ``theta2`` and the drive's elbow as DH theta3
    (:meth:`Mechanism.dh_from_elbow`), joints 4-6 at each row of ``wrist_deg``
    [deg] (wrist sample slowest).
    """
    w = np.atleast_2d(np.asarray(wrist_deg, dtype=float))
    N = workspace.n_points
    blocks = []
    for row in w:
        q = np.zeros((N, n_joints))
        q[:, 0], q[:, 1] = workspace.theta1, workspace.theta2
        q[:, 2] = mechanism.dh_from_elbow(workspace.elbow)
        q[:, 3 : 3 + row.size] = np.radians(row)
        blocks.append(q)
    return np.concatenate(blocks)


@dataclass(frozen=True, eq=False)
class ArmFrequencyModel:
    """What the all-joint frequency constraint needs besides the design (module docstring).

    Attributes
    ----------
    q : ndarray, shape (N, n) [rad]
        The sample points (DH), :func:`sample_configurations`.
    phi : ndarray, shape (N, n) [rad]
        Their actuator angles (the coupler paths' transmission angles).
    mass0 : ndarray, shape (N, n, n) [kg m^2]
        Actuator-coordinate mass matrix of the bodies the design does not change, the
        payload included.
    regressor : ndarray, shape (N, n, n, 10 F)
        :func:`hsarm_core.dynamics.inertia_regressor` of :attr:`frames`.
    frames : tuple of str
        The frames that carry drive links.
    placements : tuple of LinkPlacement
        Each link's frame, direction and offset (:func:`design.handoff.link_placements`).
    lengths : dict of str to float [m]
        The link lengths the kinematics was built with (a design must keep them).
    payload_kg : float
    stiffness : tuple of n float [N m/rad]
        Each drive's softest slope K1.
    """

    q: np.ndarray
    phi: np.ndarray
    mass0: np.ndarray
    regressor: np.ndarray
    frames: tuple[str, ...]
    placements: tuple[LinkPlacement, ...]
    lengths: dict[str, float]
    payload_kg: float
    stiffness: tuple[float, ...]

    @property
    def n_points(self) -> int:
        return int(self.q.shape[0])

    @property
    def n_joints(self) -> int:
        return int(self.q.shape[1])

    def check_lengths(self, params: Mapping[str, Any]) -> None:
        """A ModelError if a design's link length differs from the model's (numbers only)."""
        for name, v in self.lengths.items():
            x = params.get(name, v)
            if B.is_casadi(x):
                raise ModelError(
                    f"natural_frequency: {name} must be fixed for the all-joint model "
                    "(it places the drive frames); use natural_frequency_modes: joints_2_3"
                )
            if abs(float(x) - v) > 1e-12 * max(1.0, abs(v)):
                raise ModelError(
                    f"natural_frequency: {name} = {float(x):.9g} m, but the all-joint model "
                    f"was built with {v:.9g} m; build it again (arm_frequency_model)"
                )

    def frame_parameters(
        self, mechanism: Mechanism, params: Mapping[str, Any], members: Mapping[str, Any]
    ) -> list[Any]:
        """The drive frames' inertial parameters ``pi`` (10 per frame, the regressor's order).

        Per link: its member (tube and mounted parts) or its lumped body, and its
        counterweight, placed as :func:`design.handoff.design_to_arm` places them;
        ``m``, ``h = m c`` and ``Io`` (about the frame origin, parallel-axis theorem)
        summed per frame. Floats or CasADi expressions of ``params``.
        """
        p = mechanism.resolve(params)
        acc: dict[str, list[Any]] = {f: [0.0] * 10 for f in self.frames}
        for pl in self.placements:
            lk = pl.link
            body = pl.member_properties(members[lk.id]) if lk.id in members else pl.lumped(p)
            for part in (body, pl.counterweight(p)):
                m, c = part.mass, part.com
                Io = part.about_origin()
                vals = [m, *(B.mul(m, ci) for ci in c),
                        Io[0][0], Io[1][1], Io[2][2], Io[0][1], Io[0][2], Io[1][2]]  # fmt: skip
                a = acc[pl.frame]
                for k, v in enumerate(vals):
                    a[k] = B.add(a[k], v)
        return [v for f in self.frames for v in acc[f]]

    @property
    def fixed_joints(self) -> tuple[int, ...]:
        """Actuators whose mass-matrix row no drive body enters (the wrist: only bodies
        beyond it move with its joints) and that carry no link: their part of the
        problem does not depend on the design."""
        n = self.n_joints
        return tuple(
            j for j in range(n) if not np.any(self.regressor[:, j, :, :]) and j not in (1, 2)
        )

    def mass_entries(self, pi: Sequence[Any]) -> list[list[Any]]:
        """``M = M_0 + Y pi`` per entry, ``[i][j]``: an (N,) array, or a CasADi column
        where the entry depends on ``pi`` (a numeric array where no drive body enters)."""
        n = self.n_joints
        iu = [(i, j) for i in range(n) for j in range(i, n)]
        if any(B.is_casadi(v) for v in pi):
            N = self.n_points
            sym = [ij for ij in iu if np.any(self.regressor[:, ij[0], ij[1], :])]
            cols = {ij: self.mass0[:, ij[0], ij[1]] for ij in iu if ij not in sym}
            Y = np.concatenate([self.regressor[:, i, j, :] for i, j in sym])
            M0 = np.concatenate([self.mass0[:, i, j] for i, j in sym])
            big = ca.DM(M0) + ca.mtimes(ca.sparsify(ca.DM(Y)), ca.vertcat(*pi))
            cols.update({ij: big[k * N : (k + 1) * N] for k, ij in enumerate(sym)})
        else:
            M = self.mass0 + self.regressor @ np.asarray(pi, dtype=float)
            cols = {ij: M[:, ij[0], ij[1]] for ij in iu}
        return [[cols[(min(i, j), max(i, j))] for j in range(n)] for i in range(n)]

    def mass_matrices(self, pi: Sequence[float]) -> np.ndarray:
        """``M_0 + Y pi`` as an (N, n, n) array (numbers only)."""
        return self.mass0 + self.regressor @ np.asarray(pi, dtype=float)

    def compliances(self, links: Sequence[Any], symbolic: bool = False) -> list[Any]:
        """``c_j = 1 / K1_j + c_link,j`` per actuator at the sample points (scalar backend).

        ``symbolic``: the links' sections are CasADi expressions (the angles then enter
        as constant CasADi columns).
        """
        conv = ca.DM if symbolic else (lambda a: a)
        cols = [conv(np.ascontiguousarray(self.phi[:, j])) for j in range(self.n_joints)]
        c_link = link_compliances(links, cols)
        return [B.add(1.0 / k, c) for k, c in zip(self.stiffness, c_link, strict=True)]


def arm_frequency_model(
    arm: Arm,
    problem: DesignProblem,
    *,
    stiffness: Sequence[float],
    payload_kg: float,
    payload_com: Sequence[float] = (0.0, 0.0, 0.0),
    wrist_deg: Any = ((0.0, 0.0, 0.0),),
) -> ArmFrequencyModel:
    """The :class:`ArmFrequencyModel` of a problem on a base arm (module docstring).

    Parameters
    ----------
    arm : Arm
        The study's arm with its hardware (``StudySetup.arm``).
    problem : DesignProblem
        Its link lengths must be fixed; the model is built at its variables' start
        values (only the kinematics and the kept bodies are taken from there).
    stiffness : sequence of n float [N m/rad]
        Each joint's drive stiffness (K1).
    payload_kg : float
        The payload of the range the frequency is evaluated with (its largest).
    payload_com : sequence of 3 [m]
        In the tool frame.
    wrist_deg : array_like, shape (K, 3) [deg]

    Raises
    ------
    ModelError
        For a link length that is a decision variable, or a stiffness count other than n.
    """
    mech = problem.mechanism
    k = tuple(float(v) for v in stiffness)
    if len(k) != arm.n_joints or not all(np.isfinite(v) and v > 0 for v in k):
        raise ModelError(
            f"natural_frequency: expected {arm.n_joints} finite drive stiffnesses > 0, got {k}"
        )
    names = {lk.length for lk in mech.links} | {s.length for lk in mech.links for s in lk.pivot}
    var = sorted(names & set(problem.variable_names))
    if var:
        raise ModelError(
            f"natural_frequency: the all-joint model needs the link lengths fixed, {var[0]} is "
            "a decision variable (use constraints.natural_frequency_modes: joints_2_3)"
        )
    x0 = problem.parameters([v.start for v in problem.variables])
    full = {k_: float(v) for k_, v in x0.items()}
    designed = designed_arm(arm, problem, full)
    drive = set(drive_body_names(designed, mech))
    kept = designed.sub_arm([b.name for b in designed.bodies if b.name not in drive])
    if payload_kg > 0:
        kept = kept.with_payload(float(payload_kg), payload_com)
    q = sample_configurations(problem.workspace, mech, arm.n_joints, wrist_deg)
    places = tuple(link_placements(arm, mech, problem.mechanism_parameters(full)))
    frames = tuple(dict.fromkeys(pl.frame for pl in places))
    mass0 = np.asarray(
        mass_matrix(kept, q, coordinates="actuator", include_drive_inertia=False), dtype=float
    ).reshape(q.shape[0], arm.n_joints, arm.n_joints)
    Y = inertia_regressor(designed, q, frames, coordinates="actuator")
    phi = np.asarray(joint_to_actuator(designed, q), dtype=float)
    for a in (q, phi, mass0, Y):
        a.setflags(write=False)
    lengths = {n: full[n] for n in sorted(names)}
    return ArmFrequencyModel(q, phi, mass0, Y, frames, places, lengths, float(payload_kg), k)
