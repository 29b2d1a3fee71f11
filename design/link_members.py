"""Mechanism links as structural members: mass, offset and inertia follow from the shape.

Today's lumped link (docs/source.md §5.2) has its mass ``m``, centre-of-mass offset ``g``
and inertia ``I`` as free numbers. A :class:`MemberLink` replaces them by a tube of a
material of the table (:mod:`hsarm_core.materials`) along the link, from its pivot
(``x = 0``) to its far pivot (``x = l``), with the parts mounted on it
(:class:`hsarm_core.members.MountedPart`), through :class:`hsarm_core.members.Member`:

    m = rho A l + sum m_k,   g = x_com,   I = I_zz about the centre of mass

with the member's z axis parallel to the joint axes (the in-plane inertia). The
section's sizes (outer diameter and wall of a round tube; width, height and wall of a
rectangular one) are parameters of their own, named ``<size>_<link id>`` (e.g.
``outer_diameter_5``, ``wall_5``) [m], fixed or decision variables; written over the
scalar backend, so CasADi symbols pass and IPOPT gets exact derivatives. A counterweight
stays the mechanism's explicit point mass ``mc``/``rc`` (a body of its own in the arm).

:func:`member_springs` maps the member links of a design to the links' springs of
:mod:`hsarm_core.stiffness` (:class:`~hsarm_core.stiffness.LinkBeam`,
:class:`~hsarm_core.stiffness.CouplerPath`), numeric or symbolic: the one map both the
optimiser's natural-frequency constraint (:class:`design.objectives.NaturalFrequencyLimit`)
and the summary's stiffness block (``hsarm.arm_measures.member_links``) use.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Literal

from hsarm_core import backend as B
from hsarm_core.errors import ModelError
from hsarm_core.materials import material
from hsarm_core.members import Member, MountedPart, RectangularTube, RoundTube
from hsarm_core.stiffness import CouplerPath, Link, LinkBeam

from .mechanisms import Mechanism

__all__ = ["SECTION_SIZES", "MemberLink", "member_springs"]

SectionKind = Literal["round", "rectangular"]
SECTION_SIZES: dict[str, tuple[str, ...]] = {
    "round": ("outer_diameter", "wall"),
    "rectangular": ("width", "height", "wall"),
}
"""The size parameters of each section kind (all lengths [m])."""


@dataclass(frozen=True)
class MemberLink:
    """One link of a mechanism given as a member (module docstring).

    Parameters
    ----------
    link : str
        The mechanism's link id (``'5'`` for the five-bar's forearm).
    section : {'round', 'rectangular'}
    material : str
        A name of the materials table (``hsarm_core.materials.available_materials()``).
    mounted : tuple of MountedPart
        Parts on the link at ``0 <= position <= l``.

    Raises
    ------
    ModelError
        For an unknown section kind or material.
    """

    link: str
    section: SectionKind
    material: str
    mounted: tuple[MountedPart, ...] = ()

    def __post_init__(self) -> None:
        f = f"members.{self.link}"
        if self.section not in SECTION_SIZES:
            raise ModelError(
                f"{f}.section: expected one of {', '.join(SECTION_SIZES)}, got {self.section!r}"
            )
        try:
            material(self.material)
        except ModelError as exc:
            raise ModelError(f"{f}.{exc}") from None
        object.__setattr__(self, "mounted", tuple(self.mounted))

    @property
    def size_parameters(self) -> dict[str, str]:
        """Size name -> parameter name (``{"outer_diameter": "outer_diameter_5", ...}``)."""
        return {s: f"{s}_{self.link}" for s in SECTION_SIZES[self.section]}

    def member(self, mechanism: Mechanism, params: Mapping[str, Any]) -> Member:
        """The :class:`~hsarm_core.members.Member` at the given (numeric or symbolic) sizes."""
        lk = mechanism.link(self.link)
        s = {k: params[v] for k, v in self.size_parameters.items()}
        section = RoundTube(**s) if self.section == "round" else RectangularTube(**s)
        return Member(
            params[lk.length], section, self.material, self.mounted, name=f"link_{self.link}"
        )

    def link_parameters(self, mechanism: Mechanism, params: Mapping[str, Any]) -> dict[str, Any]:
        """``{m_i, g_i, I_i}`` of the link from the member (module docstring)."""
        lk = mechanism.link(self.link)
        mp = self.member(mechanism, params).mass_properties()
        return {lk.mass: mp.mass, lk.offset: mp.com[0], lk.inertia: mp.inertia[2][2]}

    def wall_margins(self, params: Mapping[str, Any]) -> list[tuple[str, Any]]:
        """``wall - size / 2`` (must be ``<= 0``) for each outer size, as (label, value)."""
        p = self.size_parameters
        outer = [s for s in SECTION_SIZES[self.section] if s != "wall"]
        return [
            (f"{p['wall']} <= {p[s]}/2", B.sub(params[p["wall"]], B.mul(0.5, params[p[s]])))
            for s in outer
        ]


def member_springs(
    mechanism: Mechanism, members: Sequence[MemberLink], params: Mapping[str, Any]
) -> tuple[list[Link], tuple[str, ...]]:
    """The compliant links of a design: its member links as ``hsarm_core.stiffness`` springs.

    The upper arm a :class:`~hsarm_core.stiffness.LinkBeam` on actuator 2 (index 1), the
    forearm one on actuator 3 (index 2); in a parallel drive, each coupler a
    :class:`~hsarm_core.stiffness.CouplerPath` of actuator 3 kept parallel to the upper
    arm: the crank's lever ``l3`` (the six-bar's second coupler: its lever ``l6p`` on the
    crank's extension, the crank's section), the coupler's stretch, the forearm's lever
    (the forearm's section). A link given lumped (no section) is rigid, and so is a
    coupler path missing the crank's or the forearm's member. Indices are the arm's
    actuators (0-based, joint 1 = 0).

    Parameters
    ----------
    mechanism : Mechanism
    members : sequence of MemberLink
    params : mapping
        Every parameter (fixed and variable, member sizes included), floats or CasADi
        symbols (then the springs' compliances are CasADi expressions of the sizes).

    Returns
    -------
    links : list of LinkBeam or CouplerPath
    rigid : tuple of str
        The mechanism's link ids given lumped (rigid in this model).
    """
    by_role = {mechanism.link(ml.link).role: ml.member(mechanism, params) for ml in members}
    links: list[Link] = []
    for role, actuator in (("upper_arm", 1), ("forearm", 2)):
        if role in by_role:
            links.append(LinkBeam(by_role[role], actuator))
    rigid = tuple(lk.id for lk in mechanism.links if lk.role not in by_role)
    crank = next((lk for lk in mechanism.links if lk.role == "crank"), None)
    for lk in mechanism.links:
        if lk.role not in ("coupler", "second_coupler"):
            continue
        if lk.role not in by_role or "crank" not in by_role or "forearm" not in by_role:
            continue
        lever = params[crank.length] if lk.role == "coupler" else params["l6p"]
        lever = lever if B.is_casadi(lever) else float(lever)
        links.append(
            CouplerPath(
                by_role["crank"], by_role[lk.role], by_role["forearm"], lever, 2, 1,
                name=f"{lk.role.replace('_', ' ')} {lk.id} path",
            )
        )  # fmt: skip
    return links, rigid
