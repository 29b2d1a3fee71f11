"""ISO 9283 pose and path characteristics against hand calculations and closed forms."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import brentq

import hsarm_core as hc
from hsarm_core.errors import ModelError
from hsarm_core.ik import inverse_kinematics_batch
from hsarm_core.iso9283 import (
    ISO_POSE_CYCLES,
    TOOL_DOWN,
    barycentre,
    corresponding_orientations,
    corresponding_points,
    corresponding_samples,
    cube_corners,
    cube_test_positions,
    distance_statistics,
    largest_workspace_cube,
    linear_test_path,
    orientation_deviations,
    path_statistics,
    pose_accuracy,
    pose_repeatability,
    pose_stabilisation,
    pose_statistics,
    pose_test_result,
    pose_test_sequence,
)


def test_equal_distances_by_hand():
    # Four points 1 mm from (10, 20, 30) mm along +-x and +-y:
    #   p_bar = (10, 20, 30) mm; commanded (10, 20, 29) mm -> AP = |(0, 0, 1)| = 1 mm
    #   l_j = 1, 1, 1, 1 mm -> l_bar = 1 mm, S_l = 0 -> RP = 1 mm
    c = np.array([10.0, 20.0, 30.0]) * 1e-3
    pts = c + 1e-3 * np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0]], dtype=float)
    cmd = np.array([10.0, 20.0, 29.0]) * 1e-3
    np.testing.assert_allclose(barycentre(pts), c, atol=1e-15)
    assert pose_accuracy(pts, cmd) == pytest.approx(1e-3)
    assert pose_repeatability(pts) == pytest.approx(1e-3)
    st = pose_statistics(pts, cmd)
    np.testing.assert_allclose(st.accuracy_xyz, [0.0, 0.0, 1e-3], atol=1e-15)
    assert st.std_distance == pytest.approx(0.0, abs=1e-15)
    d = st.to_dict()
    assert d["AP_mm"] == pytest.approx(1.0) and d["RP_mm"] == pytest.approx(1.0)
    assert d["n"] == 4 and "AP_abc_rad" not in d


def test_unequal_distances_by_hand():
    # Three points on the x axis at x = 0, 1, 5 (m):
    #   p_bar = (2, 0, 0); l_j = 2, 1, 3 -> l_bar = 2
    #   S_l = sqrt(((2-2)^2 + (1-2)^2 + (3-2)^2) / (3 - 1)) = sqrt(2 / 2) = 1
    #   RP = l_bar + 3 S_l = 2 + 3 = 5
    #   commanded (2, 0, 4): AP = |(0, 0, -4)| = 4, AP_z = -4
    pts = np.array([[0.0, 0, 0], [1.0, 0, 0], [5.0, 0, 0]])
    lj, lbar, s = distance_statistics(pts)
    np.testing.assert_allclose(lj, [2.0, 1.0, 3.0])
    assert (lbar, s) == (pytest.approx(2.0), pytest.approx(1.0))
    st = pose_statistics(pts, [2.0, 0.0, 4.0])
    assert st.repeatability == pytest.approx(5.0)
    assert st.accuracy == pytest.approx(4.0)
    np.testing.assert_allclose(st.accuracy_xyz, [0.0, 0.0, -4.0])


def test_orientation_statistics_by_hand():
    # Commanded: identity at (0.5, 0, 0.2) m. Attained: rotations about z by 1, 2, 3 mrad
    # at the commanded position.
    #   c_j = 0.001, 0.002, 0.003 -> AP_c = c_bar - c_c = 0.002 rad
    #   S_c = sqrt((0.001^2 + 0 + 0.001^2) / 2) = 0.001 -> RP_c = +/- 0.003 rad
    #   a_j = b_j = 0 -> AP_a = AP_b = 0, RP_a = RP_b = 0
    cmd = np.eye(4)
    cmd[:3, 3] = [0.5, 0.0, 0.2]
    poses = []
    for c in (1e-3, 2e-3, 3e-3):
        T = cmd.copy()
        T[:3, :3] = [[np.cos(c), -np.sin(c), 0], [np.sin(c), np.cos(c), 0], [0, 0, 1]]
        poses.append(T)
    st = pose_statistics(np.array(poses), cmd)
    np.testing.assert_allclose(st.orientation_accuracy, [0.0, 0.0, 2e-3], atol=1e-15)
    np.testing.assert_allclose(st.orientation_repeatability, [0.0, 0.0, 3e-3], atol=1e-15)
    assert st.accuracy == pytest.approx(0.0, abs=1e-15) and st.repeatability == pytest.approx(
        0.0, abs=1e-15
    )
    # deviations are taken about the base axes, so a rotated commanded frame changes nothing
    R0 = np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]])
    dev = orientation_deviations(np.array(poses)[:, :3, :3] @ R0, R0)
    np.testing.assert_allclose(dev[:, 2], [1e-3, 2e-3, 3e-3], atol=1e-15)


def test_cube_test_positions_by_hand():
    # Cube of side 0.2 m centred at (0.5, 0, 0.3) m, base axes. Half-side s = 0.1. The plane
    # corners (-s,-s,-s), (s,-s,-s), (s,s,s), (-s,s,s); P = C + 0.2 (centre - C), i.e. the
    # centre plus 0.8 x the corner offset: +-0.08 m.
    P = cube_test_positions([0.5, 0.0, 0.3], 0.2)
    c = np.array([0.5, 0.0, 0.3])
    expect = c + 0.08 * np.array([[0, 0, 0], [-1, -1, -1], [1, -1, -1], [1, 1, 1], [-1, 1, 1]])
    np.testing.assert_allclose(P, expect, atol=1e-15)
    # each of P2..P5 is 10 % of the space diagonal (0.2 sqrt 3) from its corner
    corners = c + 0.1 * np.array([[-1, -1, -1], [1, -1, -1], [1, 1, 1], [-1, 1, 1]])
    np.testing.assert_allclose(np.linalg.norm(P[1:] - corners, axis=1), 0.1 * 0.2 * np.sqrt(3))
    # the four points are coplanar (a diagonal plane through the centre)
    n = np.cross(P[2] - P[1], P[4] - P[1])
    np.testing.assert_allclose((P - P[1]) @ n, 0.0, atol=1e-15)
    # rotated cube: the layout turns with its axes
    R = np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]])
    Pr = cube_test_positions(c, 0.2, R)
    np.testing.assert_allclose(Pr - c, (P - c) @ R.T, atol=1e-15)


def test_bad_inputs_are_refused():
    with pytest.raises(ModelError, match="points: expected shape"):
        pose_repeatability([[0.0, 0.0, 0.0]])
    with pytest.raises(ModelError, match="commanded"):
        pose_accuracy(np.zeros((3, 3)), [0.0, 0.0])
    with pytest.raises(ModelError, match="side"):
        cube_test_positions([0, 0, 0], -1.0)
    with pytest.raises(ModelError, match="axes"):
        cube_test_positions([0, 0, 0], 0.1, np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(ModelError, match="commanded: expected a \\(4, 4\\) pose"):
        pose_statistics(np.tile(np.eye(4), (3, 1, 1)), [0.0, 0.0, 0.0])


# --- the test cube ------------------------------------------------------------------


def test_cube_corners_by_hand():
    # side 0.2 about (0.5, 0, 0.3): corner k has bits (x, y, z) of k, +-0.1 m
    C = cube_corners([0.5, 0.0, 0.3], 0.2)
    assert C.shape == (8, 3)
    np.testing.assert_allclose(C[0], [0.4, -0.1, 0.2])
    np.testing.assert_allclose(C[1], [0.6, -0.1, 0.2])
    np.testing.assert_allclose(C[6], [0.4, 0.1, 0.4])
    np.testing.assert_allclose(C[7], [0.6, 0.1, 0.4])
    # P2..P5 sit on the diagonals C0-C7 and C1-C6 of the plane through C0, C1, C7, C6
    P = cube_test_positions([0.5, 0.0, 0.3], 0.2)
    for p, corner in zip(P[1:], C[[0, 1, 7, 6]], strict=True):
        np.testing.assert_allclose(p, corner + 0.2 * (P[0] - corner), atol=1e-15)


@pytest.fixture(scope="module")
def thesis_arm():
    return hc.load_arm("thesis")


def test_largest_workspace_cube_is_reachable_and_maximal(thesis_arm):
    centre = [0.45, 0.0, -0.1]
    cube = largest_workspace_cube(thesis_arm, centre, tolerance=1e-4)
    assert 0.05 < cube.side < 1.0
    np.testing.assert_allclose(cube.positions, cube_test_positions(centre, cube.side))
    np.testing.assert_allclose(cube.poses[:, :3, :3], np.broadcast_to(TOOL_DOWN, (5, 3, 3)))

    def one_branch(side: float, grid: int) -> bool:
        g = np.linspace(-0.5, 0.5, grid)
        pts = np.asarray(centre) + side * np.stack(np.meshgrid(g, g, g), -1).reshape(-1, 3)
        T = np.tile(np.eye(4), (len(pts), 1, 1))
        T[:, :3, :3], T[:, :3, 3] = TOOL_DOWN, pts
        return bool(inverse_kinematics_batch(thesis_arm, T, within_limits=True).valid.all(0).any())

    assert one_branch(cube.side, 5)
    assert not one_branch(cube.side + 2e-3, 5)  # maximal up to the bisection tolerance
    sol = inverse_kinematics_batch(thesis_arm, cube.poses, within_limits=True)
    assert sol.valid[:, cube.branch].all()
    with pytest.raises(ModelError, match=r"centre: .* not reachable"):
        largest_workspace_cube(thesis_arm, [3.0, 0.0, 0.0])
    with pytest.raises(ModelError, match="grid"):
        largest_workspace_cube(thesis_arm, centre, grid=1)


# --- the sequence -------------------------------------------------------------------


def test_pose_test_sequence_order_and_approach():
    P = cube_test_positions([0.4, 0.0, 0.0], 0.2)
    seq = pose_test_sequence(P)
    # lead-in to P5 plus 30 cycles of P1..P5
    assert len(seq) == 1 + 5 * ISO_POSE_CYCLES and seq.cycles == 30
    assert seq.measured.sum() == 150 and not seq.measured[0]
    assert seq.pose_index.tolist()[:7] == [4, 0, 1, 2, 3, 4, 0]
    # every measured visit of P1 comes right after a visit of P5: the same move every time
    rows = seq.measured_rows("P1")
    assert rows.size == 30 and np.all(seq.pose_index[rows - 1] == 4)
    np.testing.assert_allclose(seq.positions[rows], np.broadcast_to(P[0], (30, 3)))

    u = np.array([0.0, 0.0, -2.0])  # approach from above, normalised inside
    seq = pose_test_sequence(P, cycles=2, approach_direction=u, approach_distance=0.01)
    assert len(seq) == 2 * (1 + 5 * 2)
    np.testing.assert_allclose(seq.approach_direction, [0.0, 0.0, -1.0])
    meas = np.flatnonzero(seq.measured)
    # the row before each measured pose is its approach position, 10 mm above it
    np.testing.assert_allclose(seq.positions[meas - 1] - seq.positions[meas], [[0, 0, 0.01]] * 10)
    assert np.all(seq.pose_index[meas - 1] == seq.pose_index[meas])
    assert not seq.measured[meas - 1].any()

    with pytest.raises(ModelError, match="approach_direction: needed"):
        pose_test_sequence(P, approach_distance=0.01)
    with pytest.raises(ModelError, match="cycles"):
        pose_test_sequence(P, cycles=0)
    with pytest.raises(ModelError, match="test_poses: expected shape"):
        pose_test_sequence(np.zeros((5, 2)))


# --- stabilisation time and overshoot -----------------------------------------------


def test_stabilisation_piecewise_linear_by_hand():
    # x: -2 -> 0.5 -> -0.25 -> 0.05 -> 0 at t = 0..4 s, band 0.1, approach along +x.
    #   first entry: x = -0.1 on the first segment, f = 1.9 / 2.5 = 0.76 -> t = 0.76 s
    #   it leaves (x = 0.5), passes through the band on the third segment and is out at
    #   -0.25; it re-enters for good at x = -0.1 on the fourth: f = 0.15 / 0.3 -> t = 2.5 s
    #   stabilisation time 2.5 - 0.76 = 1.74 s; overshoot 0.5 (at t = 1 s, beyond 0 along +x)
    t = [0.0, 1.0, 2.0, 3.0, 4.0]
    x = np.array([-2.0, 0.5, -0.25, 0.05, 0.0])
    p = np.c_[x, np.zeros(5), np.zeros(5)]
    r = pose_stabilisation(t, p, band=0.1, final=[0.0, 0.0, 0.0])
    assert r.entry_time == pytest.approx(0.76)
    assert r.settle_time == pytest.approx(2.5)
    assert r.stabilisation_time == pytest.approx(1.74)
    assert r.overshoot == pytest.approx(0.5)
    d = r.to_dict("mm")
    assert d["overshoot_mm"] == pytest.approx(500.0) and d["band_mm"] == pytest.approx(100.0)
    # approaching from the other side, the same excursion is short of the pose: no overshoot
    r2 = pose_stabilisation(t, p, band=0.1, final=[0.0, 0.0, 0.0], approach_direction=[-1, 0, 0])
    assert r2.overshoot == pytest.approx(0.25)  # -0.25 is beyond 0 along -x


def test_stabilisation_of_a_damped_response():
    # Second-order step response x(t) = 1 - e^(-z w t) (cos wd t + z / sqrt(1 - z^2) sin wd t)
    # travelling L = 5 mm along u = (1, 1, 0)/sqrt 2. Closed forms: overshoot
    # L exp(-pi z / sqrt(1 - z^2)) at t = pi / wd; the band crossings solve
    # L |1 - x(t)| = b (first one on the rise, last one after the last peak above b / L).
    z, w, L, b = 0.3, 2 * np.pi * 5.0, 5e-3, 0.05e-3
    wd = w * np.sqrt(1 - z**2)

    def x(t):
        return 1 - np.exp(-z * w * t) * (np.cos(wd * t) + z / np.sqrt(1 - z**2) * np.sin(wd * t))

    t = np.linspace(0.0, 2.0, 200_001)
    u = np.array([1.0, 1.0, 0.0]) / np.sqrt(2)
    p0 = np.array([0.4, -0.1, 0.2])
    pos = p0 + L * x(t)[:, None] * u
    r = pose_stabilisation(t, pos, band=b, final=p0 + L * u)

    def gap(s):
        return L * abs(1 - x(s)) - b

    t_first_at_one = (np.pi - np.arctan(np.sqrt(1 - z**2) / z)) / wd  # x = 1 the first time
    t_entry = brentq(gap, 0.0, t_first_at_one)
    peaks = np.arange(1, 100) * np.pi / wd
    k = int(np.flatnonzero(L * np.exp(-z * w * peaks) > b)[-1])
    t_settle = brentq(gap, peaks[k], peaks[k + 1])
    assert r.entry_time == pytest.approx(t_entry, abs=1e-6)
    assert r.settle_time == pytest.approx(t_settle, abs=1e-6)
    assert r.stabilisation_time == pytest.approx(t_settle - t_entry, abs=2e-6)
    assert r.overshoot == pytest.approx(L * np.exp(-np.pi * z / np.sqrt(1 - z**2)), rel=1e-8)
    np.testing.assert_allclose(r.approach_direction, u)
    # a wider band is entered earlier and left for good earlier
    r_wide = pose_stabilisation(t, pos, band=4 * b, final=p0 + L * u)
    assert r_wide.entry_time < r.entry_time and r_wide.settle_time < r.settle_time


def test_stabilisation_refuses_bad_series():
    t = [0.0, 1.0, 2.0]
    p = [[0.0, 0, 0], [1.0, 0, 0], [2.0, 0, 0]]
    with pytest.raises(ModelError, match="not stabilised"):
        pose_stabilisation(t, p, band=0.1, final=[5.0, 0.0, 0.0])
    with pytest.raises(ModelError, match="strictly increasing"):
        pose_stabilisation([0.0, 0.0, 1.0], p, band=0.1)
    with pytest.raises(ModelError, match="positions: expected shape \\(3, 3\\)"):
        pose_stabilisation(t, p[:2], band=0.1)
    with pytest.raises(ModelError, match="band"):
        pose_stabilisation(t, p, band=0.0)


# --- path accuracy and repeatability ------------------------------------------------


def test_path_statistics_by_hand():
    # Commanded points c = (0, 0, 0), (1, 0, 0), (2, 0, 0) mm; three attained paths.
    #   at c_1: all on the command               -> dev 0, l = 0, 0, 0      -> RT_1 = 0
    #   at c_2: y = 1, 2, 6 mm -> x_bar = (1, 3, 0), dev 3; l = 2, 1, 3
    #           l_bar = 2, S_l = sqrt((0 + 1 + 1) / 2) = 1             -> RT_2 = 5
    #   at c_3: z = 4, 4, 4 mm -> dev 4; l = 0                             -> RT_3 = 0
    #   AT_p = max dev = 4 mm (at c_3); RT_p = max RT_i = 5 mm (at c_2)
    mm = 1e-3
    c = mm * np.array([[0.0, 0, 0], [1.0, 0, 0], [2.0, 0, 0]])
    paths = np.stack([c, c, c])
    paths[:, 1, 1] = mm * np.array([1.0, 2.0, 6.0])
    paths[:, 2, 2] = 4 * mm
    st = path_statistics(paths, c)
    assert st.n == 3
    np.testing.assert_allclose(st.deviation, mm * np.array([0.0, 3.0, 4.0]), atol=1e-15)
    np.testing.assert_allclose(st.mean_distance, mm * np.array([0.0, 2.0, 0.0]), atol=1e-15)
    np.testing.assert_allclose(st.std_distance, mm * np.array([0.0, 1.0, 0.0]), atol=1e-15)
    assert st.accuracy == pytest.approx(4 * mm) and st.accuracy_index == 2
    assert st.repeatability == pytest.approx(5 * mm) and st.repeatability_index == 1
    d = st.to_dict()
    assert d["AT_mm"] == pytest.approx(4.0) and d["RT_mm"] == pytest.approx(5.0)
    assert d["RT_at_mm"] == pytest.approx([1.0, 0.0, 0.0])
    with pytest.raises(ModelError, match="attained: expected shape \\(n, 3, 3\\)"):
        path_statistics(paths[:1], c)


def test_corresponding_points_on_a_tilted_line():
    # Commanded: the P2 -> P4 diagonal of a cube. Attained: the same line sampled at other
    # spacing, shifted sideways by a linear drift s * n (n normal to the line). The plane
    # normal to the line at c_i cuts the attained polyline exactly at c_i + s_i n.
    P = cube_test_positions([0.45, 0.0, -0.1], 0.25)
    c = linear_test_path(P, points=21)
    np.testing.assert_allclose(c[0], P[1]) and np.testing.assert_allclose(c[-1], P[3])
    np.testing.assert_allclose(c[10], P[0], atol=1e-15)  # the line passes through P1
    tan = (P[3] - P[1]) / np.linalg.norm(P[3] - P[1])
    nrm = np.cross(tan, [0.0, 0.0, 1.0])
    nrm /= np.linalg.norm(nrm)
    s = np.linspace(-0.05, 1.05, 37)
    drift = 2e-4 * s
    attained = P[1] + s[:, None] * (P[3] - P[1]) + drift[:, None] * nrm
    got = corresponding_points(attained, c)
    frac = np.linspace(0.0, 1.0, 21)
    np.testing.assert_allclose(got, c + (2e-4 * frac)[:, None] * nrm, atol=1e-12)
    # ten such paths with different drifts: AT = worst mean drift, RT from their spread
    paths = np.stack(
        [
            corresponding_points(
                P[1] + s[:, None] * (P[3] - P[1]) + (k * 1e-5 * s)[:, None] * nrm, c
            )
            for k in range(10)
        ]
    )
    st = path_statistics(paths, c)
    assert st.accuracy == pytest.approx(4.5e-5, rel=1e-9) and st.accuracy_index == 20
    with pytest.raises(ModelError, match="does not cross"):
        corresponding_points(attained[:5], c)


def _rz(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _rx(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def test_path_orientation_statistics_by_hand():
    # Commanded orientation the identity at both points; three attained paths.
    #   at c_1: rotations about z by 1, 2, 6 mrad -> c_bar = 3 mrad, S_c = sqrt((4+1+9)/2)
    #           = sqrt(7) mrad; about x and y nothing
    #   at c_2: about x by 4 mrad in every path -> a_bar = 4 mrad, S_a = 0
    #   AT_abc = (4, 0, 3) mrad; RT_abc = (0, 0, 3 sqrt 7) mrad
    mrad = 1e-3
    c = np.array([[0.0, 0, 0], [1e-3, 0, 0]])
    paths = np.stack([c, c, c])
    R = np.empty((3, 2, 3, 3))
    for j, a in enumerate((1.0, 2.0, 6.0)):
        R[j, 0] = _rz(a * mrad)
        R[j, 1] = _rx(4 * mrad)
    st = path_statistics(paths, c, attained_orientations=R, commanded_orientations=np.eye(3))
    np.testing.assert_allclose(
        st.orientation_accuracy, mrad * np.array([4.0, 0.0, 3.0]), atol=1e-15
    )
    np.testing.assert_allclose(
        st.orientation_repeatability, mrad * np.array([0.0, 0.0, 3 * np.sqrt(7.0)]), atol=1e-12
    )
    d = st.to_dict()
    assert d["AT_abc_rad"] == pytest.approx([4 * mrad, 0.0, 3 * mrad])
    # a commanded orientation turned by 4 mrad about x at c_2 takes that angle out
    Rc = np.stack([np.eye(3), _rx(4 * mrad)])
    st2 = path_statistics(paths, c, attained_orientations=R, commanded_orientations=Rc)
    np.testing.assert_allclose(
        st2.orientation_accuracy, mrad * np.array([0.0, 0.0, 3.0]), atol=1e-12
    )
    assert path_statistics(paths, c).orientation_accuracy is None
    with pytest.raises(ModelError, match="commanded_orientations"):
        path_statistics(paths, c, attained_orientations=R)


def test_corresponding_orientations_interpolate_at_the_crossing():
    # An attained path along x through samples at x = 0, 1, 2 mm, turning about z at a
    # constant rate, 10 mrad per sample. The normal plane at x = 1.25 mm cuts segment 1 a
    # quarter of the way: the orientation there is a rotation of 12.5 mrad about z.
    x = 1e-3 * np.array([0.0, 1.0, 2.0])
    attained = np.stack([x, np.zeros(3), np.zeros(3)], axis=1)
    rots = np.stack([_rz(10e-3 * k) for k in range(3)])
    c = np.array([[0.25e-3, 0, 0], [1.25e-3, 0, 0]])
    pts, seg, frac = corresponding_samples(attained, c)
    np.testing.assert_allclose(pts, c, atol=1e-15)
    assert seg.tolist() == [0, 1]
    np.testing.assert_allclose(frac, [0.25, 0.25])
    got = corresponding_orientations(rots, seg, frac)
    np.testing.assert_allclose(got[0], _rz(2.5e-3), atol=1e-14)
    np.testing.assert_allclose(got[1], _rz(12.5e-3), atol=1e-14)
    with pytest.raises(ModelError, match="segment"):
        corresponding_orientations(rots, np.array([2]), np.array([0.5]))


def test_pose_test_result_by_hand():
    # 3 cycles over P1..P5. P2 is attained 1, 2 and 6 mm off in y in cycles 1, 2, 3:
    #   AP(P2) = 3 mm, l = 2, 1, 3 mm -> RP(P2) = 2 + 3 x 1 = 5 mm; the other poses exact.
    P = cube_test_positions([0.45, 0.0, -0.1], 0.2)
    seq = pose_test_sequence(P, cycles=3)
    attained = seq.positions[seq.measured].copy()
    rows_p2 = np.flatnonzero(seq.pose_index[seq.measured] == 1)
    attained[rows_p2, 1] += 1e-3 * np.array([1.0, 2.0, 6.0])
    stab = pose_stabilisation([0.0, 1.0, 2.0], [[-1e-3, 0, 0], [1e-4, 0, 0], [0.0, 0, 0]], 5e-5)
    paths = np.stack([linear_test_path(P, 5)] * 2)
    res = pose_test_result(
        seq, attained, stabilisation={1: [stab, stab]}, path=path_statistics(paths, paths[0])
    )
    d = res.to_dict()
    assert [p["name"] for p in d["poses"]] == ["P1", "P2", "P3", "P4", "P5"]
    assert d["poses"][1]["AP_mm"] == pytest.approx(3.0) and d["poses"][1]["RP_mm"] == pytest.approx(
        5.0
    )
    assert d["poses"][0]["AP_mm"] == pytest.approx(0.0, abs=1e-12)
    assert d["AP_mm"] == pytest.approx(3.0) and d["RP_mm"] == pytest.approx(5.0)
    assert (
        d["AT_mm"] == pytest.approx(0.0) and d["RT_mm"] == pytest.approx(0.0) and d["cycles"] == 3
    )
    assert d["poses"][1]["overshoot_mm"] == pytest.approx(0.1)
    assert d["poses"][1]["stabilisation_time_s"] == pytest.approx(stab.stabilisation_time)
    assert d["poses"][0]["stabilisation_time_s"] is None
    np.testing.assert_allclose(d["poses"][2]["position_m"], P[2])
    # every row may be passed; the unmeasured ones are ignored
    every = seq.positions.copy()
    every[seq.measured] = attained
    assert pose_test_result(seq, every).to_dict()["RP_mm"] == pytest.approx(5.0)
    with pytest.raises(ModelError, match="attained: expected shape \\(15, 3\\)"):
        pose_test_result(seq, attained[:4])
