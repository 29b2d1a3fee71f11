"""The six-bar against the five-bar at equal moving mass (hsarm.arm_measures): the
construction keeps the mass, the couplers share the five-bar coupler's section."""

from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from hsarm.arm_measures import _half_area_wall, six_vs_five_equal_mass
from hsarm.resolve import prepare_study
from hsarm_core.members import RoundTube

ROOT = Path(__file__).resolve().parent.parent


def test_half_area_wall_halves_the_section():
    for d, t in ((0.015, 0.001), (0.04, 0.003), (0.02, 0.01)):
        assert RoundTube(d, _half_area_wall(d, t)).area == pytest.approx(
            RoundTube(d, t).area / 2, rel=1e-12
        )


@pytest.fixture(scope="module")
def finding():
    setup = prepare_study(ROOT / "studies" / "whole_arm.yaml")
    five = setup.problems["five_bar"]
    params = {k: float(v) for k, v in five.parameters([v.start for v in five.variables]).items()}
    params["mc5"], params["rc5"] = 2.0, 0.1  # a counterweight, as designs carry one
    result = SimpleNamespace(success=True, parameters=params)
    return setup, six_vs_five_equal_mass(setup, {"five_bar": result})


def test_equal_mass_six_bar_has_the_five_bars_mass_and_coupler_mass(finding):
    _setup, f = finding
    d = f.to_dict()
    five, six = d["five_bar"], d["six_bar"]
    assert six["moving_mass_kg"] == pytest.approx(five["moving_mass_kg"], rel=1e-12)
    p5, p6 = f.parameters["five_bar"], f.parameters["six_bar"]
    same = ("l2", "l3", "l4", "l5", "outer_diameter_2", "wall_2", "outer_diameter_3", "wall_3",
            "outer_diameter_5", "wall_5", "m2", "m3", "m5")  # fmt: skip
    assert {k: p6[k] for k in same} == {k: p5[k] for k in same}
    assert p6["m4"] + p6["m6"] == pytest.approx(p5["m4"], rel=1e-12)
    assert p6["wall_4"] == p6["wall_6"] == pytest.approx(six["coupler_wall_mm"] * 1e-3)
    assert p6["outer_diameter_6"] == p6["outer_diameter_4"]
    assert {k: p6[k] for k in ("mc5", "rc5")} == {"mc5": 2.0, "rc5": 0.1}
    # two half-section couplers in parallel: the stretch part is the one coupler's, the
    # levers carry half the torque each, so the coupler paths' share must fall
    assert six["coupler_paths_mm"] < five["coupler_paths_mm"]
    r = d["ratio_six_to_five"]
    assert r["tip_deflection"] == pytest.approx(
        six["tip_deflection_mm"] / five["tip_deflection_mm"], rel=1e-12
    )
    assert np.isfinite(r["first_natural_frequency"])
