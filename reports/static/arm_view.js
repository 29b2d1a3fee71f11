/* hsarm report: the designed arm, to turn (reports/sections_arm_view.py).
   Reads the geometry of tables/arm_geometry.json inlined beside this script, draws every
   body as shaded faces (tubes and cylinders as prisms, boxes) on a 2-D canvas by an
   orthographic projection, far faces first (painter's algorithm, back faces culled);
   lumped links as bars, lumped bodies as discs, the skeleton as thin lines. Drag: turn;
   wheel: zoom; double-click: reset; buttons: the pose. No network, no library. */
(function () {
  "use strict";
  var COL = {tube: [158, 173, 194], part: [219, 120, 51], counterweight: [77, 77, 87],
             bar: [31, 120, 181], point: [140, 140, 153]};
  function colour(b) {
    if (b.role === "counterweight") return COL.counterweight;
    if (/_tube$/.test(b.kind)) return COL.tube;
    if (b.kind === "bar" || b.kind === "point") return COL[b.kind];
    return COL.part;
  }
  function add(a, b, s) { return [a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]]; }
  function sub(a, b) { return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]; }
  function dot(a, b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
  function cross(a, b) {
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  }
  function norm(a) { var n = Math.hypot(a[0], a[1], a[2]) || 1; return [a[0] / n, a[1] / n, a[2] / n]; }

  /* faces of one body at one pose: {pts: [[x,y,z],...], n: outward normal, rgb} */
  function faces(b, pose) {
    var pl = b.placement[pose], c = pl.origin, R = pl.axes, d = b.dimensions, out = [];
    var rgb = colour(b), i, k;
    function cyl(r, L, n) {
      var lo = [], hi = [];
      for (i = 0; i < n; i++) {
        var t = 2 * Math.PI * i / n, e = add(add([0, 0, 0], R[0], r * Math.cos(t)), R[1], r * Math.sin(t));
        lo.push(add(add(c, R[2], -L / 2), e, 1));
        hi.push(add(add(c, R[2], L / 2), e, 1));
      }
      for (i = 0; i < n; i++) {
        k = (i + 1) % n;
        var mid = add(add([0, 0, 0], R[0], Math.cos(2 * Math.PI * (i + 0.5) / n)), R[1], Math.sin(2 * Math.PI * (i + 0.5) / n));
        out.push({pts: [lo[i], lo[k], hi[k], hi[i]], n: mid, rgb: rgb});
      }
      out.push({pts: lo.slice().reverse(), n: [-R[2][0], -R[2][1], -R[2][2]], rgb: rgb});
      out.push({pts: hi, n: R[2], rgb: rgb});
    }
    function box(s) {
      for (var ax = 0; ax < 3; ax++) {
        for (var sg = -1; sg <= 1; sg += 2) {
          var u = R[(ax + 1) % 3], v = R[(ax + 2) % 3], f = add(c, R[ax], sg * s[ax] / 2);
          var hu = s[(ax + 1) % 3] / 2, hv = s[(ax + 2) % 3] / 2, q = [];
          [[-1, -1], [1, -1], [1, 1], [-1, 1]].forEach(function (p) { q.push(add(add(f, u, p[0] * hu), v, p[1] * hv)); });
          out.push({pts: q, n: [sg * R[ax][0], sg * R[ax][1], sg * R[ax][2]], rgb: rgb});
        }
      }
    }
    function bore(r, L, n) {  /* a tube's bore at both ends, a hair outside the caps */
      var dark = rgb.map(function (v) { return 0.45 * v; });
      [-1, 1].forEach(function (sg) {
        var q = [], e = add(c, R[2], sg * (L / 2 + 1e-4));
        for (i = 0; i < n; i++) {
          var t = 2 * Math.PI * i / n;
          q.push(add(add(e, R[0], r * Math.cos(t)), R[1], r * Math.sin(t)));
        }
        out.push({pts: sg < 0 ? q.reverse() : q, n: [sg * R[2][0], sg * R[2][1], sg * R[2][2]], rgb: dark});
      });
    }
    if (b.kind === "round_tube") {
      cyl(d.outer_diameter_m / 2, d.length_m, 16);
      bore(d.outer_diameter_m / 2 - d.wall_m, d.length_m, 16);
    }
    else if (b.kind === "cylinder") cyl(d.diameter_m / 2, d.length_m, 14);
    else if (b.kind === "rectangular_tube") box([d.width_m, d.height_m, d.length_m]);
    return out;
  }

  function View(root) {
    var g = JSON.parse(root.querySelector("script.arm-view-data").textContent);
    var self = this, canvas = document.createElement("canvas"), bar = document.createElement("div");
    canvas.width = 640; canvas.height = 460; canvas.style.cssText = "width:100%;max-width:640px;cursor:grab;touch-action:none;border:1px solid #ccd";
    bar.className = "arm-view-buttons";
    root.insertBefore(canvas, root.firstChild);
    root.insertBefore(bar, canvas.nextSibling);
    this.g = g; this.canvas = canvas; this.pose = g.poses[0].name;
    this.reset = function () { self.az = -62 * Math.PI / 180; self.el = 22 * Math.PI / 180; self.zoom = 1; };
    this.reset();
    var P = [];
    g.bodies.forEach(function (b) { g.poses.forEach(function (p) { P.push(b.placement[p.name].origin); }); });
    g.poses.forEach(function (p) { g.skeleton[p.name].forEach(function (s) { P.push(s[0], s[1]); }); });
    var lo = [1e9, 1e9, 1e9], hi = [-1e9, -1e9, -1e9];
    P.forEach(function (p) { for (var i = 0; i < 3; i++) { lo[i] = Math.min(lo[i], p[i]); hi[i] = Math.max(hi[i], p[i]); } });
    this.centre = [(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2];
    this.span = Math.max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) + 0.2;
    g.poses.forEach(function (p) {
      var btn = document.createElement("button");
      btn.type = "button"; btn.textContent = p.name === "reference" ? "reference pose" : "worst whole-arm decoupling";
      btn.title = p.label || p.name;
      btn.onclick = function () { self.pose = p.name; self.draw(); };
      bar.appendChild(btn);
    });
    var drag = null;
    canvas.addEventListener("pointerdown", function (e) { drag = [e.clientX, e.clientY]; canvas.setPointerCapture(e.pointerId); });
    canvas.addEventListener("pointerup", function () { drag = null; });
    canvas.addEventListener("pointermove", function (e) {
      if (!drag) return;
      self.az -= (e.clientX - drag[0]) * 0.01;
      self.el = Math.max(-1.5, Math.min(1.5, self.el + (e.clientY - drag[1]) * 0.01));
      drag = [e.clientX, e.clientY]; self.draw();
    });
    canvas.addEventListener("wheel", function (e) {
      e.preventDefault(); self.zoom = Math.max(0.3, Math.min(8, self.zoom * Math.exp(-e.deltaY * 0.001))); self.draw();
    }, {passive: false});
    canvas.addEventListener("dblclick", function () { self.reset(); self.draw(); });
    root.hidden = false;
    this.draw();
  }
  View.prototype.draw = function () {
    var ctx = this.canvas.getContext("2d"), W = this.canvas.width, H = this.canvas.height, g = this.g, pose = this.pose;
    var ca = Math.cos(this.az), sa = Math.sin(this.az), ce = Math.cos(this.el), se = Math.sin(this.el);
    var r = [-sa, ca, 0], u = [-se * ca, -se * sa, ce], f = [ce * ca, ce * sa, se], c = this.centre;
    var s = this.zoom * Math.min(W, H) / this.span, light = norm([0.4, -0.5, 0.77]);
    function pr(p) { var d = sub(p, c); return [W / 2 + s * dot(d, r), H / 2 - s * dot(d, u), dot(d, f)]; }
    var items = [];
    g.bodies.forEach(function (b) {
      faces(b, pose).forEach(function (fc) {
        if (dot(fc.n, f) <= 0) return;  // back face
        var q = fc.pts.map(pr), z = 0;
        q.forEach(function (p) { z += p[2]; });
        var k = 0.45 + 0.55 * Math.abs(dot(norm(fc.n), light));
        items.push({z: z / q.length, q: q, fill: "rgb(" + fc.rgb.map(function (v) { return Math.round(Math.min(255, k * v)); }).join(",") + ")"});
      });
      var pl = b.placement[pose];
      if (b.kind === "bar") {
        var h = b.dimensions.length_m / 2, a = pr(add(pl.origin, pl.axes[2], -h)), e = pr(add(pl.origin, pl.axes[2], h));
        items.push({z: (a[2] + e[2]) / 2, line: [a, e], w: 7, stroke: "rgb(31,120,181)", label: b.mass_kg.toPrecision(3) + " kg", at: pr(pl.com)});
      } else if (b.kind === "point") {
        var p = pr(pl.com);
        items.push({z: p[2], disc: p, rad: Math.max(3, s * b.dimensions.diameter_m / 2), fill: "rgba(140,140,153,0.45)"});
      }
      if (b.role === "counterweight") items.push({z: 1e9, text: b.mass_kg.toPrecision(3) + " kg", at: pr(pl.com)});
    });
    g.skeleton[pose].forEach(function (sg) {
      var a = pr(sg[0]), e = pr(sg[1]);
      items.push({z: (a[2] + e[2]) / 2 + 1e-4, line: [a, e], w: 1.2, stroke: "#666"});
    });
    items.sort(function (x, y) { return x.z - y.z; });
    ctx.clearRect(0, 0, W, H); ctx.fillStyle = "#fbfbfd"; ctx.fillRect(0, 0, W, H);
    ctx.lineJoin = "round"; ctx.lineCap = "round"; ctx.font = "11px sans-serif";
    items.forEach(function (it) {
      if (it.q) {
        ctx.beginPath(); ctx.moveTo(it.q[0][0], it.q[0][1]);
        for (var i = 1; i < it.q.length; i++) ctx.lineTo(it.q[i][0], it.q[i][1]);
        ctx.closePath(); ctx.fillStyle = it.fill; ctx.fill(); ctx.strokeStyle = it.fill; ctx.lineWidth = 0.6; ctx.stroke();
      } else if (it.line) {
        ctx.beginPath(); ctx.moveTo(it.line[0][0], it.line[0][1]); ctx.lineTo(it.line[1][0], it.line[1][1]);
        ctx.strokeStyle = it.stroke; ctx.lineWidth = it.w; ctx.stroke();
        if (it.label) { ctx.fillStyle = "#222"; ctx.fillText(" " + it.label, it.at[0] + 5, it.at[1] - 5); }
      } else if (it.disc) {
        ctx.beginPath(); ctx.arc(it.disc[0], it.disc[1], it.rad, 0, 2 * Math.PI); ctx.fillStyle = it.fill; ctx.fill();
      } else if (it.text) { ctx.fillStyle = "#222"; ctx.fillText(" " + it.text, it.at[0] + 5, it.at[1] - 5); }
    });
    var t = pr(g.tool[pose]); ctx.strokeStyle = "#000"; ctx.lineWidth = 1.5;
    ctx.beginPath(); ctx.moveTo(t[0] - 4, t[1] - 4); ctx.lineTo(t[0] + 4, t[1] + 4); ctx.moveTo(t[0] - 4, t[1] + 4); ctx.lineTo(t[0] + 4, t[1] - 4); ctx.stroke();
    var ps = g.poses.filter(function (p) { return p.name === pose; })[0];
    ctx.fillStyle = "#12355b"; ctx.font = "bold 12px sans-serif";
    ctx.fillText(ps.label || ps.name, 8, 16);
    ctx.font = "11px sans-serif";
    var info = "q = (" + ps.q_deg.map(function (v) { return v.toFixed(1); }).join(", ") + ") deg";
    if (ps.decoupling !== null && ps.decoupling !== undefined) info += ", |H12|/\u221a(H11 H22) = " + ps.decoupling.toPrecision(3);
    if (ps.payload_kg !== null && ps.payload_kg !== undefined) info += ", payload " + ps.payload_kg + " kg";
    ctx.fillText(info, 8, 32);
    // the base axes, 0.1 m
    var o = pr([0, 0, 0]);
    [[1, 0, 0, "x", "#c33"], [0, 1, 0, "y", "#3a3"], [0, 0, 1, "z", "#33c"]].forEach(function (a) {
      var e = pr([0.1 * a[0], 0.1 * a[1], 0.1 * a[2]]);
      ctx.strokeStyle = a[4]; ctx.lineWidth = 1.5; ctx.beginPath(); ctx.moveTo(o[0], o[1]); ctx.lineTo(e[0], e[1]); ctx.stroke();
      ctx.fillStyle = a[4]; ctx.fillText(a[3], e[0] + 2, e[1] - 2);
    });
  };
  function start() {
    var roots = document.querySelectorAll("div.arm-view");
    for (var i = 0; i < roots.length; i++) {
      try { new View(roots[i]); } catch (err) { roots[i].hidden = true; }
    }
  }
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
  else start();
})();
