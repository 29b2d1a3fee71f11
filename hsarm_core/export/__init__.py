"""URDF and MJCF exports of an arm: the serial tree for URDF, the closed loop for MuJoCo.

Both files describe the kinematic tree of :mod:`hsarm_core.arm` (DH frames ``link1`` ..
``linkN``, then drive frames such as ``crank`` and ``coupler``) with one revolute joint
per frame, SI units (m, kg, kg m^2, rad, rad/s) and full-precision numbers, so an
independent library reading them reproduces hsarm's kinematics and dynamics to
rounding error (``tests/test_oracles.py``).

**URDF** (:func:`urdf_string`, :func:`export_urdf`). One link per tree frame under a
root link ``base`` (the base frame {0}), one revolute joint per DH row whose origin is
the fixed part ``Rx(alpha) Tx(a)`` and ``Tz(d)`` of the modified-DH transform (Craig;
Table 4.1, docs/source.md §5.1), with the row's theta offset folded into the origin so the URDF joint
variable *is* the DH angle q_i. A drive frame turning by ``c q_j + b`` becomes a
revolute joint ``<joint j>_<frame>`` with ``<mimic joint="j" multiplier="c" offset="b"/>``
(the thesis crank: ``j3_crank = j3 + pi/2``; its coupler: ``j3_coupler = -j3 - pi/2``).
URDF cannot close a loop: the loop closures are cut and documented in an XML comment;
the mimic joints hold the parallelogram. Inertials are at the centre of mass with the
tensor in the link's axes. The tool frame is a fixed joint to a massless link ``tool``.
URDF has no gravity element; a comment gives the arm's.

**MJCF** (:func:`mjcf_string`, :func:`export_mjcf`). The same tree as nested bodies,
every tree frame with its own hinge (DH joints by their names, drive frames as
``<frame>_joint``: 8 degrees of freedom for the thesis arm), the
loop kept closed by ``<equality><connect site1 site2/>`` between two sites at the
loop-closure points, ``fullinertia`` inertials, gravity from the arm, joint ranges on
the DH hinges, no contacts, a ``tool`` site, joint sensors and (optionally) motors.
Two things differ from the URDF tree, both exact re-parameterisations:

* *Actuator hinges.* The reflected drive inertia ``N^2 J_rotor`` is diagonal in
  **actuator** coordinates phi (``q = P phi + c``, docs/source.md §5.5), so as MuJoCo
  ``armature`` it must sit on a hinge whose angle is an actuator angle. For the
  five-bar, motor 3 turns the crank about the shoulder axis relative to the turret:
  its angle is ``phi3 = theta2 + theta3 + pi/2``, not the crank's angle relative to the
  upper arm. A drive frame pivoting coaxially with its parent (the crank on link2) is
  therefore re-attached to the grandparent with the summed angle whenever that makes
  its angle an actuator angle (``T_p T_k = [R_p Rz(beta), p_p + R_p p_k] Rz(theta_p +
  theta_k)`` for a coaxial pivot). In the MJCF the crank hinge reads phi3; armature of
  actuator k goes on the hinge of phi_k (``j3`` gets none).
* *Massless frames.* MuJoCo rejects moving bodies without mass. A frame carrying no
  body (the thesis arm's link4) is merged into its only child body as an extra hinge
  at the frame's pose (MuJoCo composes the hinges of a body in order), which is exact.

* *Rotor hinges.* A motor with reflected inertia whose actuator angle no hinge of the
  tree measures (a two-link whose motor 3 turns the forearm's absolute angle
  ``phi3 = q2 + q3``) gets a hinge of its own on the base, ``rotor<k>_joint``, whose
  angle a fixed-tendon ``<equality><tendon>`` holds at ``phi_k``; its armature is
  ``N^2 J_rotor``. MuJoCo needs mass on a moving body: the rotor body has the floor
  1e-12 kg and 1e-13 kg m^2, the only inertia the export adds.

**Designed bodies.** A body with a drawn shape (:mod:`hsarm_core.shapes`: a member's
tube, a mounted part, a counterweight) is written as a body of its own, fixed to its
frame: a URDF link ``<body>`` with the fixed joint ``<body>_fixed``, an MJCF child body
without joints; each with its own inertial and a visual and collision geometry of its
outer size (cylinder or box; MJCF geoms make no contacts). The other bodies of a frame
are combined into the frame's inertial, as before.

:func:`urdf_coordinates` and :func:`mjcf_coordinates` return the constant map
``q_tree = G q + g0`` from DH angles to each file's joint coordinates;
``M_tree_reduced = G^T M_tree G`` and ``tau = G^T tau_tree`` are the virtual-work
projections that :mod:`hsarm_core.dynamics` applies internally.
"""

from ..errors import ExportError
from ._common import TreeCoordinates, rpy_from_matrix
from .mjcf import export_mjcf, mjcf_coordinates, mjcf_string
from .urdf import export_urdf, urdf_coordinates, urdf_string

__all__ = [
    "ExportError",
    "TreeCoordinates",
    "export_mjcf",
    "export_urdf",
    "mjcf_coordinates",
    "mjcf_string",
    "rpy_from_matrix",
    "urdf_coordinates",
    "urdf_string",
]
