"""The designed arm in 3-D: the geometry file (hsarm_core.geometry, hsarm.arm_view) and the
report's section (static figure for the PDF, the turnable view for report.html only)."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from fixtures.make_output import make_output_folder

import hsarm_core as hc
from design.handoff import designed_arm
from hsarm.arm_measures import whole_arm_block
from hsarm.arm_view import arm_geometry_data, worst_decoupling_pose
from hsarm.resolve import prepare_study
from hsarm_core.geometry import arm_geometry
from reports import ReportInputError, build_report
from reports.build import print_html
from reports.data import load_output
from reports.units import unicode_units

ROOT = Path(__file__).parent.parent
JS = ROOT / "reports" / "static" / "arm_view.js"


@pytest.fixture(scope="module")
def whole_arm():
    setup = prepare_study(ROOT / "studies" / "whole_arm.yaml")
    pb = setup.problems["five_bar"]
    x = {v.name: v.start for v in pb.variables}
    fa = pb.mechanism.forearm_link
    x[fa.counterweight_mass], x[fa.counterweight_distance] = 3.0, 0.15
    params = pb.parameters(x)
    return setup, pb, params, designed_arm(setup.arm, pb, params)


def test_tubes_are_placed_by_the_forward_kinematics(whole_arm):
    _, _, params, arm = whole_arm
    q = np.radians([20.0, 50.0, -30.0, 10.0, 20.0, 30.0])
    geo = arm_geometry(arm, {"p": q})
    bodies = {b["name"]: b for b in geo["bodies"]}
    T = hc.frame_transforms(arm, q)
    # the forearm tube runs from the elbow along -y3 over its length: centre at L/2
    tube = bodies["forearm_tube"]
    L = tube["dimensions"]["length_m"]
    T3 = T[arm.frame_index("link3")]
    np.testing.assert_allclose(
        tube["placement"]["p"]["origin"], T3[:3, 3] + T3[:3, :3] @ [0, -L / 2, 0], atol=1e-6
    )
    # its long axis (third row of axes) is the forearm's direction, -y3
    np.testing.assert_allclose(
        np.abs(tube["placement"]["p"]["axes"][2]), np.abs(T3[:3, 1]), atol=1e-6
    )
    assert tube["dimensions"]["outer_diameter_m"] == pytest.approx(
        params["outer_diameter_5"], abs=1e-6
    )
    # every body's centre of mass as the dynamics have it
    for b in arm.bodies:
        k = arm.frame_index(b.frame)
        com = T[k][:3, :3] @ b.com + T[k][:3, 3]
        np.testing.assert_allclose(bodies[b.name]["placement"]["p"]["com"], com, atol=1e-6)
    assert sum(b["mass_kg"] for b in geo["bodies"]) == pytest.approx(arm.total_mass, abs=1e-5)
    assert bodies["forearm_counterweight"]["kind"] == "cylinder"
    # the counterweight's arm is in the skeleton (from the elbow to it)
    cw = bodies["forearm_counterweight"]["placement"]["p"]["com"]
    assert any(np.allclose(s[1], cw, atol=1e-6) for s in geo["skeleton"]["p"])


def test_lumped_links_are_bars_from_pivot_to_pivot(thesis_arm):
    geo = arm_geometry(thesis_arm, {"zero": np.zeros(6)})
    bodies = {b["name"]: b for b in geo["bodies"]}
    # the upper arm: shoulder to elbow (a2 = 0.30); the forearm: the coupler pin behind the
    # elbow (0.22) to the wrist centre (d4 = 0.376); the crank to its coupler pivot (0.22)
    assert bodies["upper_arm"]["kind"] == "bar"
    assert bodies["upper_arm"]["dimensions"]["length_m"] == pytest.approx(0.30)
    assert bodies["forearm"]["dimensions"]["length_m"] == pytest.approx(0.22 + 0.376)
    assert bodies["crank"]["dimensions"]["length_m"] == pytest.approx(0.22)
    assert bodies["coupler"]["dimensions"]["length_m"] == pytest.approx(0.30)
    assert bodies["turret"]["kind"] == "point"  # at the shoulder: no link line
    assert set(geo["lumped"]) == set(bodies)


def test_worst_pose_is_where_the_summary_s_maximum_is(whole_arm):
    setup, pb, params, arm = whole_arm
    worst = worst_decoupling_pose(setup, pb, params)
    block = whole_arm_block(setup, pb, params)
    assert worst["decoupling"] == pytest.approx(max(block["decoupling_max"]), rel=1e-12)
    # independently: the whole arm's actuator-space mass matrix at that pose and payload
    a = arm.with_payload(worst["payload_kg"], setup.spec.whole_arm.payload_com_in_tool_m)
    a = hc.hardware.apply_hardware(a, setup.hardware)
    M = hc.mass_matrix(a, worst["q_rad"], coordinates="actuator")[1:3, 1:3]
    assert abs(M[0, 1]) / np.sqrt(M[0, 0] * M[1, 1]) == pytest.approx(worst["decoupling"], rel=1e-9)
    data = arm_geometry_data(setup, pb, params, arm)
    assert [p["name"] for p in data["poses"]] == ["reference", "worst_decoupling"]
    json.dumps(data, allow_nan=False)  # plain JSON


# --- the report -----------------------------------------------------------------------------


@pytest.fixture(scope="module")
def folder(tmp_path_factory) -> Path:
    out = make_output_folder(tmp_path_factory.mktemp("armview") / "out", validation=False)
    build_report(out, pdf=False)
    return out


def _view(text: str) -> str:
    i, j = text.index("<!--screen-only-->"), text.index("<!--/screen-only-->")
    return text[i:j]


def test_the_view_carries_the_file_and_stays_out_of_the_pdf(folder):
    text = (folder / "report.html").read_text(encoding="utf-8")
    view = _view(text)
    assert 'class="arm-view screen-only"' in view and " hidden>" in view  # shown by the script
    data = re.search(r'class="arm-view-data">(.*?)</script>', view, re.S).group(1)
    assert "<" not in data
    geo = json.loads((folder / "tables" / "arm_geometry.json").read_text())
    assert json.loads(data)["bodies"] == json.loads(unicode_units(json.dumps(geo["bodies"])))
    assert JS.read_text(encoding="utf-8") in view  # the script verbatim
    assert unicode_units(JS.read_text(encoding="utf-8")) == JS.read_text(encoding="utf-8")
    assert len(view.encode()) < 60_000
    pdf_copy = print_html(text)
    assert "<script" not in pdf_copy and 'class="arm-view' not in pdf_copy
    # the static figure stays in both
    sec = pdf_copy[pdf_copy.index('id="arm_view"') :]
    assert "data:image/png;base64," in sec.split("</section>")[0]


@pytest.mark.skipif(shutil.which("node") is None, reason="node is not installed")
def test_the_script_runs_and_draws(folder, tmp_path):
    """The view's script under Node with a minimal DOM: it un-hides the view, draws faces,
    and redraws on a drag, a wheel turn and the pose buttons."""
    text = (folder / "report.html").read_text(encoding="utf-8")
    view = _view(text)
    data = re.search(r'class="arm-view-data">(.*?)</script>', view, re.S).group(1)
    js = re.search(r"<script class=\"arm-view-js\">(.*?)</script>", view, re.S).group(1)
    (tmp_path / "data.json").write_text(data)
    (tmp_path / "view.js").write_text(js)
    harness = """
const fs = require('fs');
const data = fs.readFileSync(process.argv[2], 'utf8'), js = fs.readFileSync(process.argv[3], 'utf8');
let fills = 0;
const ctx = new Proxy({}, {get: (t, k) => (k in t ? t[k] : (k === 'fill' ? () => { fills++; } : () => {})),
                           set: (t, k, v) => { t[k] = v; return true; }});
function el(tag) { return {tag, style: {}, children: [], hidden: true,
  appendChild(c) { this.children.push(c); }, insertBefore(c) { this.children.push(c); },
  addEventListener(n, f) { this['on_' + n] = f; }, setPointerCapture() {}, getContext() { return ctx; }}; }
const root = el('div');
root.querySelector = () => ({textContent: data});
global.document = {readyState: 'complete', createElement: el, querySelectorAll: () => [root]};
eval(js);
const first = fills;
const canvas = root.children.find(c => c.tag === 'canvas');
canvas.on_pointerdown({clientX: 0, clientY: 0, pointerId: 1});
canvas.on_pointermove({clientX: 40, clientY: 10});
canvas.on_wheel({deltaY: 120, preventDefault() {}});
root.children.find(c => c.tag === 'div').children.forEach(b => b.onclick());
console.log(JSON.stringify({hidden: root.hidden, first, fills}));
"""
    (tmp_path / "h.js").write_text(harness)
    r = subprocess.run(
        ["node", str(tmp_path / "h.js"), str(tmp_path / "data.json"), str(tmp_path / "view.js")],
        capture_output=True, text=True, timeout=60, check=True,
    )  # fmt: skip
    res = json.loads(r.stdout)
    assert res["hidden"] is False
    assert res["first"] > 0 and res["fills"] >= 5 * res["first"]


def test_without_the_file_the_section_says_so(folder, tmp_path):
    out = tmp_path / "o"
    shutil.copytree(folder, out, ignore=shutil.ignore_patterns("report.*"))
    (out / "tables" / "arm_geometry.json").unlink()
    (path,) = build_report(out, pdf=False)
    text = path.read_text(encoding="utf-8")
    assert "No tables/arm_geometry.json in the output folder" in text
    assert "<script" not in text


def test_a_malformed_file_is_one_line(folder, tmp_path):
    out = tmp_path / "o"
    shutil.copytree(folder, out, ignore=shutil.ignore_patterns("report.*"))
    (out / "tables" / "arm_geometry.json").write_text('{"poses": []}')
    with pytest.raises(ReportInputError, match=r"^tables/arm_geometry.json: missing key 'bodies'$"):
        from reports.sections_arm_view import load_arm_geometry

        load_arm_geometry(load_output(out))
