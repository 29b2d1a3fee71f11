"""Pose and path accuracy and repeatability after ISO 9283 [iso9283].

The pose figures (AP, RP = l_bar + 3 S_l, orientation) are defined in
:mod:`hsarm_core.iso9283.pose`.

Test poses (the standard's procedure, ISO 9283:1998, 6.8 [iso9283]): a cube in the most
used part of the workspace; P1 at its centre; P2 to P5 on a diagonal plane of the cube (the rectangle
through two opposite edges), on the rectangle's diagonals, at 10 % of the diagonal's length
from the corners (:func:`cube_test_positions`). The standard repeats the cycle P1 ... P5
``n = 30`` times at rated load and 100 % rated speed, approaching each pose from one
direction.

The rest of the procedure ([iso9283]; clause numbers of ISO 9283:1998):

* :func:`largest_workspace_cube`: the largest cube, edges along the base axes, about a
  chosen centre (the most used region) that one inverse-kinematics branch reaches inside
  the joint limits (6.8);
* :func:`pose_test_sequence`: the ``n`` cycles P1 ... P5 in order, led in from P5 so that
  every pose is always reached from the same predecessor, optionally through an approach
  position so that the last stretch into each pose runs along one stated direction
  (6.9, 6.10, 7.2);
* :func:`pose_stabilisation`: the position stabilisation time and overshoot from a time
  series of the attained position (7.4, 7.5);
* :func:`pose_test_result`: the figures of one test per pose and overall, with
  :meth:`PoseTestResult.to_dict` giving the ``validation.iso9283`` record;
* :func:`path_statistics`: path accuracy ``AT_p`` and repeatability ``RT_p`` from ``n``
  attained paths sampled at corresponding points (8.2, 8.3), with
  :func:`corresponding_points` (the intersections with the planes normal to the
  commanded path; :func:`corresponding_samples` where they lie, and
  :func:`corresponding_orientations` the attained orientation there for the orientation
  components ``AT_a``, ``AT_b``, ``AT_c``, ``RT_a``, ...) and :func:`linear_test_path` (the straight line on the diagonal plane,
  6.8).

The standard's text was not at hand (only its table of contents, which gives the clause
numbers): the definitions follow the clauses as summarised in the project's references
([iso9283]) and are stated in each docstring, so a reader with the standard can check them
line by line.

Units: positions in metres, angles in radians, times in seconds (convert at the edge).
"""

from .cube import (
    TOOL_DOWN,
    WorkspaceCube,
    cube_configurations,
    cube_corners,
    cube_test_positions,
    largest_workspace_cube,
)
from .path import (
    PathStatistics,
    corresponding_orientations,
    corresponding_points,
    corresponding_samples,
    linear_test_path,
    path_statistics,
)
from .pose import (
    PoseStatistics,
    barycentre,
    distance_statistics,
    orientation_deviations,
    pose_accuracy,
    pose_repeatability,
    pose_statistics,
)
from .result import PoseTestResult, pose_test_result
from .sequence import ISO_PATH_CYCLES, ISO_POSE_CYCLES, PoseSequence, pose_test_sequence
from .stabilisation import PoseStabilisation, pose_stabilisation

__all__ = [
    "ISO_PATH_CYCLES",
    "ISO_POSE_CYCLES",
    "TOOL_DOWN",
    "PathStatistics",
    "PoseSequence",
    "PoseStabilisation",
    "PoseStatistics",
    "PoseTestResult",
    "WorkspaceCube",
    "barycentre",
    "corresponding_orientations",
    "corresponding_points",
    "corresponding_samples",
    "cube_configurations",
    "cube_corners",
    "cube_test_positions",
    "distance_statistics",
    "largest_workspace_cube",
    "linear_test_path",
    "orientation_deviations",
    "path_statistics",
    "pose_accuracy",
    "pose_repeatability",
    "pose_stabilisation",
    "pose_statistics",
    "pose_test_result",
    "pose_test_sequence",
]
