"""Rigid-body dynamics of an arm with a parallel drive, one code path for NumPy and CasADi.

The arm is a kinematic tree whose every frame turns about its own z axis by
``rho_k = a_k . q + b_k`` (see :mod:`hsarm_core.arm`). The composite-rigid-body
algorithm and the recursive Newton-Euler algorithm (Featherstone, "Rigid Body
Dynamics Algorithms", 2008, Tables 5.1 and 6.2) run on that tree in **frame-local
coordinates**, with one coordinate ``rho_k`` per frame; the generalized forces in DH
coordinates follow by virtual work, ``tau = A^T tau_rho`` and ``M = A^T M_rho A`` with
``A`` the constant matrix of coefficient rows ``a_k``. The closed loop of a five-bar is
exact in these coordinates, so its constraint forces do no virtual work and drop out.

Local coordinates keep the work small: every body's spatial inertia is a constant in
its own frame, a joint's motion subspace is the constant ``(e_z, 0)``, and the
transform from a frame to its parent is a rotation about z followed by the constant
DH twist (a signed permutation for the +-90 deg twists of the thesis arm) and a
constant shift. Together with the exact-zero short-circuits of
:mod:`hsarm_core.backend` this roughly halves the operation count of a world-frame
formulation, for the NumPy batches and the CasADi graphs alike.

The equation of motion is (2.2.2), docs/source.md §2.1:
``tau = M(q) qdd + C(q, qd) qd + tau_g(q)``.

The reflected inertia of the drives (gear ratio squared times rotor plus
wave-generator inertia, :attr:`hsarm_core.arm.Joint.reflected_inertia`) is a
separate term, diagonal in actuator coordinates; rotor gyroscopic coupling is
neglected (it scales with 1/N for a harmonic drive).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Literal

import casadi as ca
import numpy as np

from . import backend as B
from .arm import Arm
from .errors import ModelError
from .kinematics import (
    frame_poses,
    is_large_batch,
    joint_columns,
    node_cos_sin,
    node_rate,
    row_blocks,
)

__all__ = [
    "SpatialInertia",
    "actuator_to_joint",
    "bias_forces",
    "coriolis_forces",
    "drive_inertia",
    "dynamics_functions",
    "forward_dynamics",
    "gravity_torques",
    "inertia_regressor",
    "inverse_dynamics",
    "joint_to_actuator",
    "kinetic_energy",
    "mass_matrix",
    "potential_energy",
]

Coordinates = Literal["joint", "actuator"]

_ZERO3: B.Vec = (0.0, 0.0, 0.0)


def _sym(xx: Any, yy: Any, zz: Any, xy: Any, xz: Any, yz: Any) -> B.Mat:
    """A symmetric 3x3 matrix from its six entries (the mirrored entries are shared)."""
    return ((xx, xy, xz), (xy, yy, yz), (xz, yz, zz))


@dataclass(frozen=True, slots=True)
class SpatialInertia:
    """Spatial inertia about a frame's origin, in that frame's axes (internal building block).

    ``m`` [kg], ``h = m c`` [kg m] (first moment), ``Io`` [kg m^2] the rotational
    inertia about the origin (symmetric, mirrored entries shared), all as scalar
    expressions.
    """

    m: Any
    h: B.Vec
    Io: B.Mat

    def __add__(self, other: SpatialInertia) -> SpatialInertia:
        a, b = self.Io, other.Io
        return SpatialInertia(
            B.add(self.m, other.m),
            B.vadd(self.h, other.h),
            _sym(*(B.add(a[i][j], b[i][j]) for i, j in _UPPER)),
        )

    def apply(self, w: B.Vec, v: B.Vec) -> tuple[B.Vec, B.Vec]:
        """Spatial momentum ``(n, f)`` of the motion ``(w, v_o)``: n = Io w + h x v, f = m v - h x w."""
        n = B.vadd(B.mat_vec(self.Io, w), B.cross(self.h, v))
        f = B.vsub(B.vscale(self.m, v), B.cross(self.h, w))
        return n, f


_UPPER = ((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2))
_ZERO_INERTIA = SpatialInertia(0.0, _ZERO3, _sym(0.0, 0.0, 0.0, 0.0, 0.0, 0.0))


def _local_inertias(arm: Arm) -> list[SpatialInertia]:
    """Constant spatial inertia of the bodies on each tree frame, about its origin.

    ``Io = Ic + m (|c|^2 1 - c c^T)`` (parallel-axis theorem), ``h = m c``; several
    bodies on one frame add up. Python floats, snapped so exact zeros stay zeros.
    """
    out = [_ZERO_INERTIA] * len(arm.nodes)
    for body in arm.bodies:
        if body.mass == 0.0 and not np.any(body.inertia):
            continue
        m, c = float(body.mass), np.asarray(body.com, dtype=float)
        Io = body.inertia + m * (float(c @ c) * np.eye(3) - np.outer(c, c))
        k = arm.frame_index(body.frame)
        out[k] = out[k] + SpatialInertia(
            m, tuple(B.snap(m * x) for x in c), _sym(*(B.snap(Io[i, j]) for i, j in _UPPER))
        )
    return out


class _Link:
    """The transform from a tree frame to its parent: ``E = R_fix Rz(rho)``, origin at ``r``.

    ``E`` is formed once per frame from ``cos rho, sin rho`` and the constant twist
    ``R_fix``; for a +-90 deg twist every entry is +-cos, +-sin, 0 or 1.
    """

    def __init__(self, R_fix: np.ndarray, p_fix: np.ndarray, c: Any, s: Any):
        self.R = B.const_mat(R_fix)
        self.r: B.Vec = tuple(B.snap(x) for x in p_fix)
        self.c, self.s = c, s
        self.signed_permutation = bool(
            np.all(np.isin(np.asarray(self.R), (-1.0, 0.0, 1.0)))
            and np.all(np.abs(np.asarray(self.R)).sum(axis=1) == 1.0)
        )
        negated: dict[str, Any] = {}

        def term(coef: float, name: str, x: Any) -> Any:
            if coef == -1.0:  # one negation per frame, shared by every entry that needs it
                if name not in negated:
                    negated[name] = B.mul(-1.0, x)
                return negated[name]
            return B.mul(coef, x)

        # E_ij = alpha c + beta s + gamma, Rz = [[c, -s, 0], [s, c, 0], [0, 0, 1]]
        self.E: B.Mat = tuple(
            (
                B.add(term(Ri[0], "c", c), term(Ri[1], "s", s)),
                B.add(term(Ri[1], "c", c), term(-Ri[0], "s", s)),
                Ri[2],
            )
            for Ri in self.R
        )

    def rotate(self, v: B.Vec) -> B.Vec:
        """``E v``: from frame coordinates to parent coordinates (no shift)."""
        return B.mat_vec(self.E, v)

    def rotate_back(self, v: B.Vec) -> B.Vec:
        """``E^T v``: from parent coordinates to frame coordinates (no shift)."""
        return B.mat_vec(B.transpose(self.E), v)

    def force_to_parent(self, n: B.Vec, f: B.Vec) -> tuple[B.Vec, B.Vec]:
        """A spatial force (moment about the frame origin, force) in parent coordinates."""
        fp = self.rotate(f)
        return B.vadd(self.rotate(n), B.cross(self.r, fp)), fp

    def motion_from_parent(self, w: B.Vec, v: B.Vec) -> tuple[B.Vec, B.Vec]:
        """A spatial motion (angular, linear at the parent origin) in frame coordinates."""
        return self.rotate_back(w), self.rotate_back(B.vadd(v, B.cross(w, self.r)))

    def inertia_to_parent(self, I: SpatialInertia) -> SpatialInertia:
        """``X^* I X``: a spatial inertia about the frame origin, about the parent's origin.

        Rotation ``Io -> E Io E^T`` (``Rz`` on the six entries, then the constant twist),
        ``h -> E h``; then the shift of the origin by the constant r:
        ``Io += m (|r|^2 1 - r r^T) + 2 (r . h) 1 - r h^T - h r^T``, ``h += m r``.
        """
        c, s = self.c, self.s
        A = I.Io
        cc, ss, cs = B.mul(c, c), B.mul(s, s), B.mul(c, s)
        xy = B.add(B.mul(B.sub(cc, ss), A[0][1]), B.mul(cs, B.sub(A[0][0], A[1][1])))
        xx = B.add(B.sub(B.mul(cc, A[0][0]), B.mul(B.add(cs, cs), A[0][1])), B.mul(ss, A[1][1]))
        yy = B.sub(B.add(A[0][0], A[1][1]), xx)  # the trace is invariant
        xz = B.sub(B.mul(c, A[0][2]), B.mul(s, A[1][2]))
        yz = B.add(B.mul(s, A[0][2]), B.mul(c, A[1][2]))
        Az = _sym(xx, yy, A[2][2], xy, xz, yz)
        R = self.R
        if self.signed_permutation:  # (R A R^T)_ij = R_ik R_jl A_kl, one term each
            Io = _sym(
                *(
                    B.total(
                        [
                            B.mul(R[i][k] * R[j][l], Az[k][l])
                            for k in range(3)
                            for l in range(3)
                            if R[i][k] != 0.0 and R[j][l] != 0.0
                        ]
                    )
                    for i, j in _UPPER
                )
            )
        else:
            RA = B.mat_mul(R, Az)
            Io = _sym(*(B.dot(RA[i], R[j]) for i, j in _UPPER))
        h = self.rotate(I.h)
        r, m = self.r, float(I.m)
        if all(B._is_zero(x) for x in r):
            return SpatialInertia(m, h, Io)
        # 2 (r.h) 1 - r h^T - h r^T: diagonal 2 sum_{k != i} r_k h_k, off-diagonal -(r_i h_j + r_j h_i)
        t = [B.mul(2.0 * r[k], h[k]) for k in range(3)]
        r2 = sum(x * x for x in r)

        def shifted(i: int, j: int) -> Any:
            const = B.snap(m * ((r2 if i == j else 0.0) - r[i] * r[j]))
            if i == j:
                var = B.total([t[k] for k in range(3) if k != i])
                return B.add(B.add(Io[i][j], var), const)
            var = B.add(B.mul(r[i], h[j]), B.mul(r[j], h[i]))
            return B.add(B.sub(Io[i][j], var), const)

        return SpatialInertia(
            m,
            tuple(B.add(hk, B.snap(m * rk)) for hk, rk in zip(h, r, strict=True)),
            _sym(*(shifted(i, j) for i, j in _UPPER)),
        )


def _links(arm: Arm, qs: list[Any]) -> list[_Link]:
    return [
        _Link(nd.R_fix, nd.p_fix, c, s)
        for nd, (c, s) in zip(arm.nodes, node_cos_sin(arm, qs), strict=True)
    ]


def _coefficients(arm: Arm) -> list[list[float]]:
    return [[float(a) for a in node.coefficients] for node in arm.nodes]


def _mass_matrix_scalar(
    arm: Arm, qs: list[Any], inertias: list[SpatialInertia] | None = None
) -> list[list[Any]]:
    """Composite-rigid-body algorithm on the tree (Featherstone Table 6.2), local frames.

    ``I^c_k = I_k + sum_children X^* I^c_child X``; with ``S_k = (e_z, 0)``,
    ``M_rho[k, k] = (I^c_k)_zz`` and ``M_rho[k, j] = S_j . (X^* F)`` for the
    ancestors j, ``F = I^c_k S_k`` carried up the tree; then ``M = A^T M_rho A``.
    ``inertias``: the frames' spatial inertias ``I_k`` instead of the arm's bodies'.
    """
    n = arm.n_joints
    links = _links(arm, qs)
    comp = list(_local_inertias(arm) if inertias is None else inertias)
    nodes = arm.nodes
    for k in range(len(nodes) - 1, -1, -1):
        par = nodes[k].parent
        if par >= 0 and comp[k] is not _ZERO_INERTIA:
            comp[par] = comp[par] + links[k].inertia_to_parent(comp[k])
    Mrho: dict[tuple[int, int], Any] = {}
    for k in range(len(nodes)):
        Ic = comp[k]
        # F = I^c S: n = Io e_z, f = -h x e_z
        nk: B.Vec = (Ic.Io[0][2], Ic.Io[1][2], Ic.Io[2][2])
        fk: B.Vec = (B.mul(-1.0, Ic.h[1]), Ic.h[0], 0.0)
        Mrho[(k, k)] = nk[2]
        j = k
        while nodes[j].parent >= 0:
            nk, fk = links[j].force_to_parent(nk, fk)
            j = nodes[j].parent
            Mrho[(k, j)] = nk[2]
    # M = A^T M_rho A, upper triangle, mirrored (exactly symmetric)
    A = _coefficients(arm)
    M = [[0.0] * n for _ in range(n)]
    for (k, l), val in Mrho.items():
        if B._is_zero(val):
            continue
        pairs = [(k, l)] if k == l else [(k, l), (l, k)]
        for r, s in pairs:
            for i in range(n):
                if A[r][i] == 0.0:
                    continue
                for j in range(i, n):
                    if A[s][j] == 0.0:
                        continue
                    M[i][j] = B.add(M[i][j], B.mul(A[r][i] * A[s][j], val))
    for i in range(n):
        for j in range(i):
            M[i][j] = M[j][i]
    return M


def _rnea_scalar(
    arm: Arm, qs: list[Any], qds: list[Any], qdds: list[Any], gravity: bool
) -> list[Any]:
    """Recursive Newton-Euler on the tree (Featherstone Table 5.1), local frames.

    Forward: ``v_k = X v_parent + S rd_k``, ``a_k = X a_parent + S rdd_k + v_k x S rd_k``
    with the base accelerating at ``-g`` (gravity); ``f_k = I_k a_k + v_k x* I_k v_k``.
    Backward: ``tau_rho_k = S . f_k``, ``f_parent += X^* f_k``; then ``tau = A^T tau_rho``.
    """
    n = arm.n_joints
    links = _links(arm, qs)
    inertias = _local_inertias(arm)
    g = tuple(B.snap(x) for x in arm.gravity) if gravity else _ZERO3
    nodes = arm.nodes
    V: list[tuple[B.Vec, B.Vec]] = []
    Acc: list[tuple[B.Vec, B.Vec]] = []
    F: list[tuple[B.Vec, B.Vec]] = []
    for k, node in enumerate(nodes):
        rd, rdd = node_rate(node, qds), node_rate(node, qdds)
        if node.parent < 0:
            w0, v0 = _ZERO3, _ZERO3
            aw0, av0 = _ZERO3, tuple(B.mul(-1.0, x) for x in g)
        else:
            (w0, v0), (aw0, av0) = V[node.parent], Acc[node.parent]
        lk = links[k]
        w, v = lk.motion_from_parent(w0, v0)
        aw, av = lk.motion_from_parent(aw0, av0)
        w = (w[0], w[1], B.add(w[2], rd))
        # a += S rdd + v x (S rd), S = (e_z, 0): (w x e_z, v x e_z) = ((w_y, -w_x, 0), (v_y, -v_x, 0))
        aw = (
            B.add(aw[0], B.mul(w[1], rd)),
            B.sub(aw[1], B.mul(w[0], rd)),
            B.add(aw[2], rdd),
        )
        av = (B.add(av[0], B.mul(v[1], rd)), B.sub(av[1], B.mul(v[0], rd)), av[2])
        V.append((w, v))
        Acc.append((aw, av))
        I = inertias[k]
        na, fa = I.apply(aw, av)
        nv, fv = I.apply(w, v)
        # F = I A + V x* (I V):  (w x nv + v x fv,  w x fv)
        F.append((B.vadd(na, B.vadd(B.cross(w, nv), B.cross(v, fv))), B.vadd(fa, B.cross(w, fv))))
    tau_rho: list[Any] = [0.0] * len(nodes)
    for k in range(len(nodes) - 1, -1, -1):
        Fn, Ff = F[k]
        tau_rho[k] = Fn[2]
        par = nodes[k].parent
        if par >= 0:
            pn, pf = links[k].force_to_parent(Fn, Ff)
            F[par] = (B.vadd(F[par][0], pn), B.vadd(F[par][1], pf))
    A = _coefficients(arm)
    tau = [0.0] * n
    for k in range(len(nodes)):
        for j in range(n):
            if A[k][j] != 0.0:
                tau[j] = B.add(tau[j], B.mul(A[k][j], tau_rho[k]))
    return tau


# --- coordinate maps ---------------------------------------------------------------


def _inv_P(arm: Arm) -> np.ndarray:
    return np.linalg.inv(arm.actuator_matrix)


def drive_inertia(arm: Arm, coordinates: Coordinates = "joint") -> np.ndarray:
    """Reflected drive inertia (rotor + wave generator, times N^2) [kg m^2], shape (n, n).

    Diagonal ``D = diag(N_k^2 J_k)`` in actuator coordinates; ``P^-T D P^-1`` in DH
    joint coordinates (``q = P phi + c``).
    """
    D = arm.drive_inertia_matrix()
    if coordinates == "actuator":
        return D
    if coordinates != "joint":
        raise ModelError(f"coordinates: expected 'joint' or 'actuator', got {coordinates!r}")
    Pi = _inv_P(arm)
    return Pi.T @ D @ Pi


def joint_to_actuator(arm: Arm, q: Any) -> Any:
    """Actuator angles ``phi = P^-1 (q - c)`` from DH joint angles [rad] (shape (n,) or (N, n))."""
    Pi = _inv_P(arm)
    if B.is_casadi(q):
        return ca.DM(Pi) @ (q - ca.DM(arm.actuator_offset))
    q = np.asarray(q, dtype=float)
    return (q - arm.actuator_offset) @ Pi.T


def actuator_to_joint(arm: Arm, phi: Any) -> Any:
    """DH joint angles ``q = P phi + c`` from actuator angles [rad] (shape (n,) or (N, n))."""
    P = arm.actuator_matrix
    if B.is_casadi(phi):
        return ca.DM(P) @ phi + ca.DM(arm.actuator_offset)
    phi = np.asarray(phi, dtype=float)
    return phi @ P.T + arm.actuator_offset


def _rates(x: Any, n: int, name: str) -> list[Any]:
    cols, _, _ = joint_columns(x, n, name)
    return cols


def _matrix_out(M: list[list[Any]], like: Any, batched: bool) -> Any:
    out = B.assemble(M, like)
    if isinstance(out, np.ndarray) and not batched:
        return out[0]
    return out


def _vector_out(v: list[Any], like: Any, batched: bool, out: Any = None) -> Any:
    if any(B.is_casadi(x) for x in v):
        return ca.vertcat(*v)
    N = like.shape[0] if isinstance(like, np.ndarray) else 1
    if out is None:
        out = np.empty((N, len(v)))
    for j, x in enumerate(v):
        out[:, j] = x
    return out if batched else out[0]


def _congruence(M: Any, T: np.ndarray) -> Any:
    """``T^T M T`` for M of shape (n, n), (N, n, n) or CasADi."""
    if B.is_casadi(M):
        Td = ca.DM(T)
        return Td.T @ M @ Td
    return np.einsum("ki,...kl,lj->...ij", T, M, T)


def _project(v: Any, T: np.ndarray) -> Any:
    """``T^T v`` for v of shape (n,), (N, n) or CasADi."""
    if B.is_casadi(v):
        return ca.DM(T).T @ v
    return v @ T


def mass_matrix(
    arm: Arm, q: Any, *, coordinates: Coordinates = "joint", include_drive_inertia: bool = True
) -> Any:
    """Joint-space inertia matrix M(q) ((2.2.2), docs/source.md §2.1: the H of the source).

    Parameters
    ----------
    arm : Arm
    q : ndarray, shape (n,) or (N, n) [rad], or casadi (n, 1)
        DH joint angles (also when ``coordinates='actuator'``).
    coordinates : {'joint', 'actuator'}
        ``'joint'``: DH coordinates. ``'actuator'``: actuator coordinates phi
        (``q = P phi + c``), ``M_phi = P^T M P``; for the thesis arm phi2 and phi3
        are the absolute upper-arm and crank angles, where the five-bar gives
        (2.5.2).
    include_drive_inertia : bool
        Add the reflected drive inertia :func:`drive_inertia`.

    Returns
    -------
    M : ndarray, shape (n, n) or (N, n, n) [kg m^2], or casadi (n, n)
    """
    n = arm.n_joints
    qs, batched, like = joint_columns(q, n)
    if is_large_batch(like):
        M = np.empty((like.shape[0], n, n))
        for rows in row_blocks(like.shape[0]):
            B.assemble(_mass_matrix_scalar(arm, [c[rows] for c in qs]), like[rows], out=M[rows])
    else:
        M = _matrix_out(_mass_matrix_scalar(arm, qs), like, batched)
    if include_drive_inertia and np.any(arm.drive_inertia_matrix()):
        D = drive_inertia(arm, "joint")
        if B.is_casadi(M):
            M = M + ca.DM(D)
        else:
            M += D
    if coordinates == "actuator":
        return _congruence(M, arm.actuator_matrix)
    if coordinates != "joint":
        raise ModelError(f"coordinates: expected 'joint' or 'actuator', got {coordinates!r}")
    return M


INERTIAL_PARAMETERS = ("m", "hx", "hy", "hz", "Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz")
"""The order of a frame's 10 inertial parameters in :func:`inertia_regressor`: mass,
first moment ``h = m c`` and the inertia about the frame origin ``Io`` (frame axes)."""


def inertia_regressor(
    arm: Arm, q: Any, frames: Any, *, coordinates: Coordinates = "joint"
) -> np.ndarray:
    """The mass matrix's linear map from inertial parameters added on named frames.

    The composite-rigid-body algorithm is linear in the frames' spatial inertias, so
    bodies added on frames ``f`` with inertial parameters ``pi_f`` (mass, first moment
    ``h = m c`` and inertia ``Io`` about the frame origin in its axes, the order of
    :data:`INERTIAL_PARAMETERS`) change the mass matrix by exactly
    ``sum_f Y_f(q) pi_f``. Each column of ``Y`` is the CRBA of this module with one unit
    parameter on one frame and nothing else (the same code as :func:`mass_matrix`, no
    difference quotient), so ``mass_matrix(arm + bodies) = mass_matrix(arm) + Y pi``
    to rounding. For an optimiser: ``pi`` as CasADi expressions of the design variables
    (a link's tube sizes) while q is a numeric sample, the mass matrix is one constant
    matrix-vector product away (``design.arm_frequency``).

    Parameters
    ----------
    arm : Arm
        Its kinematics (bodies ignored).
    q : ndarray, shape (n,) or (N, n) [rad]
        DH joint angles.
    frames : sequence of str
        Frame names (``arm.frame_names``).
    coordinates : {'joint', 'actuator'}
        As for :func:`mass_matrix` (``P^T M P``); no reflected drive inertia (it does
        not depend on the bodies).

    Returns
    -------
    Y : ndarray, shape (N, n, n, 10 F) (or (n, n, 10 F) for one configuration)
        Column ``10 f + k``: the mass matrix of unit parameter k on frame ``frames[f]``.
    """
    n = arm.n_joints
    qs, batched, like = joint_columns(q, n)
    if B.is_casadi(like) or like is None:
        raise ModelError("inertia_regressor: q must be numeric, shape (n,) or (N, n)")
    idx = [arm.frame_index(f) for f in frames]
    N = like.shape[0]
    out = np.zeros((N, n, n, 10 * len(idx)))
    nodes = len(arm.nodes)
    for f, k_frame in enumerate(idx):
        for k in range(10):
            e = [0.0] * 10
            e[k] = 1.0
            unit = SpatialInertia(e[0], (e[1], e[2], e[3]), _sym(*e[4:]))
            inertias = [_ZERO_INERTIA] * nodes
            inertias[k_frame] = unit
            M = np.asarray(
                B.assemble(_mass_matrix_scalar(arm, qs, inertias), like), dtype=float
            ).reshape(N, n, n)
            out[..., 10 * f + k] = M
    if coordinates == "actuator":
        P = arm.actuator_matrix
        out = np.einsum("ki,nkl...,lj->nij...", P, out, P)
    elif coordinates != "joint":
        raise ModelError(f"coordinates: expected 'joint' or 'actuator', got {coordinates!r}")
    return out if batched else out[0]


def inverse_dynamics(
    arm: Arm,
    q: Any,
    qd: Any,
    qdd: Any,
    *,
    gravity: bool = True,
    coordinates: Coordinates = "joint",
    include_drive_inertia: bool = True,
) -> Any:
    """Joint torques ``tau = M qdd + C qd + tau_g`` ((2.2.2), docs/source.md §2.1) by Newton-Euler.

    Parameters
    ----------
    q, qd, qdd : ndarray, shape (n,) or (N, n) [rad, rad/s, rad/s^2], or casadi (n, 1)
        DH joint coordinates and their rates.
    gravity : bool
        Include ``tau_g``.
    coordinates : {'joint', 'actuator'}
        Return DH joint torques or actuator torques ``P^T tau`` [N m].
    include_drive_inertia : bool
        Add the reflected drive inertia torque ``D qdd``.

    Returns
    -------
    tau : ndarray, shape (n,) or (N, n) [N m], or casadi (n, 1)
    """
    n = arm.n_joints
    qs, batched, like = joint_columns(q, n)
    qds, qdds = _rates(qd, n, "qd"), _rates(qdd, n, "qdd")
    if is_large_batch(like):
        tau = np.empty((like.shape[0], n))
        for rows in row_blocks(like.shape[0]):
            part = _rnea_scalar(
                arm, [c[rows] for c in qs], [c[rows] for c in qds], [c[rows] for c in qdds], gravity
            )
            _vector_out(part, like[rows], True, out=tau[rows])
    else:
        tau = _vector_out(_rnea_scalar(arm, qs, qds, qdds, gravity), like, batched)
    if include_drive_inertia and np.any(arm.drive_inertia_matrix()):
        D = drive_inertia(arm, "joint")
        if B.is_casadi(tau):
            tau = tau + ca.DM(D) @ _as_column(qdd)
        else:
            tau = tau + np.asarray(qdd, dtype=float) @ D.T
    if coordinates == "actuator":
        return _project(tau, arm.actuator_matrix)
    if coordinates != "joint":
        raise ModelError(f"coordinates: expected 'joint' or 'actuator', got {coordinates!r}")
    return tau


def _as_column(x: Any) -> Any:
    if B.is_casadi(x):
        return x
    return ca.DM(np.asarray(x, dtype=float).reshape(-1, 1))


def _zeros_like_q(q: Any) -> Any:
    if B.is_casadi(q):
        return ca.DM.zeros(q.shape)
    return np.zeros(np.shape(q))


def bias_forces(arm: Arm, q: Any, qd: Any, *, coordinates: Coordinates = "joint") -> Any:
    """``C(q, qd) qd + tau_g(q)`` [N m]: the torque at zero acceleration."""
    z = _zeros_like_q(q)
    return inverse_dynamics(arm, q, qd, z, coordinates=coordinates)


def coriolis_forces(arm: Arm, q: Any, qd: Any, *, coordinates: Coordinates = "joint") -> Any:
    """Velocity terms ``C(q, qd) qd`` of (2.2.2) [N m] (centrifugal and Coriolis)."""
    z = _zeros_like_q(q)
    return inverse_dynamics(arm, q, qd, z, gravity=False, coordinates=coordinates)


def gravity_torques(arm: Arm, q: Any, *, coordinates: Coordinates = "joint") -> Any:
    """Gravity torques ``tau_g(q)`` of (2.2.2) [N m]."""
    z = _zeros_like_q(q)
    return inverse_dynamics(arm, q, z, z, coordinates=coordinates)


def forward_dynamics(
    arm: Arm, q: Any, qd: Any, tau: Any, *, include_drive_inertia: bool = True
) -> Any:
    """Joint accelerations ``qdd = M^-1 (tau - C qd - tau_g)`` ((2.2.2) solved for qdd).

    Parameters
    ----------
    q, qd : ndarray, shape (n,) or (N, n) [rad, rad/s], or casadi (n, 1)
        DH joint coordinates and rates.
    tau : ndarray, shape (n,) or (N, n) [N m], or casadi (n, 1)
        DH joint torques.
    include_drive_inertia : bool
        Include the reflected drive inertia :func:`drive_inertia` in M (the arm with
        its motors); False: the bare links.

    Returns
    -------
    qdd : ndarray, shape (n,) or (N, n) [rad/s^2], or casadi (n, 1)
    """
    M = mass_matrix(arm, q, include_drive_inertia=include_drive_inertia)
    b = bias_forces(arm, q, qd)
    if B.is_casadi(M) or B.is_casadi(b):
        return ca.solve(M, _as_column(tau) - b)
    rhs = np.asarray(tau, dtype=float) - b
    return np.linalg.solve(M, rhs[..., None])[..., 0]


def kinetic_energy(arm: Arm, q: Any, qd: Any, *, include_drive_inertia: bool = True) -> Any:
    """``T = 1/2 qd^T M(q) qd`` [J].

    Parameters
    ----------
    q, qd : ndarray, shape (n,) or (N, n) [rad, rad/s], or casadi (n, 1)
    include_drive_inertia : bool
        Count the rotors' energy ``1/2 phid^T D phid`` (reflected drive inertia).

    Returns
    -------
    T : float, ndarray shape (N,), or casadi (1, 1) [J]
    """
    M = mass_matrix(arm, q, include_drive_inertia=include_drive_inertia)
    if B.is_casadi(M):
        v = _as_column(qd)
        return 0.5 * v.T @ M @ v
    qd = np.asarray(qd, dtype=float)
    return 0.5 * np.einsum("...i,...ij,...j->...", qd, M, qd)


def potential_energy(arm: Arm, q: Any) -> Any:
    """Gravitational potential ``-sum_b m_b g . c_b`` [J] (zero at the base origin)."""
    qs, batched, like = joint_columns(q, arm.n_joints)
    poses = frame_poses(arm, qs)
    g = tuple(B.snap(x) for x in arm.gravity)
    U: Any = 0.0
    for body in arm.bodies:
        pose = poses[arm.frame_index(body.frame)]
        c = B.vadd(pose.p, B.mat_vec(pose.R, tuple(B.snap(x) for x in body.com)))
        U = B.sub(U, B.mul(float(body.mass), B.dot(g, c)))
    if B.is_casadi(U):
        return U
    U = (
        np.broadcast_to(np.asarray(U, dtype=float), (like.shape[0],))
        if isinstance(like, np.ndarray)
        else U
    )
    return U if batched else float(np.asarray(U).reshape(-1)[0])


def dynamics_functions(arm: Arm) -> dict[str, ca.Function]:
    """Compiled CasADi functions of the arm's dynamics (exact derivatives via AD).

    Returns
    -------
    dict
        ``'mass_matrix'``: q -> M; ``'inverse_dynamics'``: (q, qd, qdd) -> tau;
        ``'bias_forces'``: (q, qd) -> C qd + tau_g; ``'gravity_torques'``: q -> tau_g;
        ``'forward_dynamics'``: (q, qd, tau) -> qdd; ``'forward_kinematics'``: q -> T.
    """
    from .kinematics import forward_kinematics

    n = arm.n_joints
    q, qd, qdd, tau = (ca.SX.sym(s, n) for s in ("q", "qd", "qdd", "tau"))
    M = mass_matrix(arm, q)
    b = bias_forces(arm, q, qd)
    return {
        "mass_matrix": ca.Function("mass_matrix", [q], [M], ["q"], ["M"]),
        "inverse_dynamics": ca.Function(
            "inverse_dynamics",
            [q, qd, qdd],
            [inverse_dynamics(arm, q, qd, qdd)],
            ["q", "qd", "qdd"],
            ["tau"],
        ),
        "bias_forces": ca.Function("bias_forces", [q, qd], [b], ["q", "qd"], ["b"]),
        "gravity_torques": ca.Function(
            "gravity_torques", [q], [gravity_torques(arm, q)], ["q"], ["tau_g"]
        ),
        "forward_dynamics": ca.Function(
            "forward_dynamics", [q, qd, tau], [ca.solve(M, tau - b)], ["q", "qd", "tau"], ["qdd"]
        ),
        "forward_kinematics": ca.Function(
            "forward_kinematics", [q], [forward_kinematics(arm, q)], ["q"], ["T"]
        ),
    }
