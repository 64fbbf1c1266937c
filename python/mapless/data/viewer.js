// mapless run viewer: one function, no dependencies, no network. Python (mapless/viewer.py) embeds
// this file and the data in one HTML page (or a notebook cell) and calls maplessViewer(root, data).
//
// data = {title, scenes: {key: {name, bounds, obstacles: [{kind: "poly"|"seg", pts}], start, target}},
//         runs: [{id, scene, family, strategy, sensor, n, seed, label, box, trace, reveals: [[step, ob]],
//                 contacts: [step], walked, optimum, ratio, reached, reason,
//                 map (optional: {edges: [[p, q]], visited: [p]}, the strategy's own, e.g. rao-map's)}]}
// Step k shows trace[0..k]; obstacle ob is known at step k iff its reveal step <= k.
function maplessViewer(root, data) {
  "use strict";
  var NS = "http://www.w3.org/2000/svg";
  var runs = data.runs || [];
  function el(tag, attrs, parent) {
    var e = document.createElementNS(NS, tag);
    for (var k in attrs) e.setAttribute(k, attrs[k]);
    if (parent) parent.appendChild(e);
    return e;
  }
  function h(tag, attrs, parent, text) {
    var e = document.createElement(tag);
    for (var k in attrs) e.setAttribute(k, attrs[k]);
    if (text !== undefined) e.textContent = text;
    if (parent) parent.appendChild(e);
    return e;
  }
  function fmt(x, p) {
    if (x === null || x === undefined || !isFinite(x)) return "–";
    return Number(x).toPrecision(p || 4).replace(/\.?0+$/, "").replace(/\.?0+e/, "e");
  }
  root.classList.add("mv-root");
  root.innerHTML = "";
  var list = h("div", {"class": "mv-list"}, root);
  var main = h("div", {"class": "mv-main"}, root);
  var title = h("div", {"class": "mv-title"}, main);
  var controls = h("div", {"class": "mv-controls"}, main);
  var play = h("button", {"class": "mv-play", type: "button"}, controls, "▶ play");
  var slider = h("input", {"class": "mv-step", type: "range", min: "0", max: "0", value: "0", step: "1"}, controls);
  var stepBox = h("input", {"class": "mv-stepnum", type: "number", min: "0", value: "0"}, controls);
  var fogLabel = h("label", {}, controls);
  var fog = h("input", {"class": "mv-fog", type: "checkbox"}, fogLabel);
  fogLabel.appendChild(document.createTextNode(" fog of war (hide unknown)"));
  var reset = h("button", {"class": "mv-reset", type: "button"}, controls, "fit view");
  var status = h("div", {"class": "mv-status"}, main);
  var svg = el("svg", {"class": "mv-svg", width: "100%", height: "520", preserveAspectRatio: "xMidYMid meet"});
  main.appendChild(svg);
  var legend = h("div", {"class": "mv-legend"}, main);
  legend.innerHTML =
    '<span><i style="background:#9aa0a6;border:2px solid #e08000"></i>known obstacle (revealed by this step)</span>' +
    '<span><i style="border:1px dashed #999"></i>not yet known</span>' +
    '<span><i style="background:#1f77b4;height:3px"></i>trace (arrow: direction)</span>' +
    '<span><i style="border-radius:50%;border:2px solid #9467bd"></i>contact</span>' +
    '<span><i style="border-radius:50%;background:#1f77b4;border:1px solid #000"></i>robot</span>' +
    '<span><i style="border-radius:50%;background:#2ca02c"></i>start</span>' +
    '<span><i style="background:#d62728"></i>target</span>' +
    '<span><i style="background:#c5b0d5;height:2px"></i>strategy\'s map (rao-map)</span>' +
    '<span>wheel: zoom, drag: pan</span>';
  var world = el("g", {transform: "scale(1,-1)"}, svg);
  var gBounds = el("g", {"class": "mv-bounds"}, world);
  var gObs = el("g", {"class": "mv-obstacles"}, world);
  var gTarget = el("g", {"class": "mv-target"}, world);
  var gMap = el("g", {"class": "mv-map"}, world);
  var trace = el("polyline", {"class": "mv-trace", fill: "none", stroke: "#1f77b4", "stroke-width": "2",
                              "vector-effect": "non-scaling-stroke", "stroke-linejoin": "round"}, world);
  var gArrows = el("g", {"class": "mv-arrows"}, world);
  var gContacts = el("g", {"class": "mv-contacts"}, world);
  var start = el("circle", {"class": "mv-start", fill: "#2ca02c"}, world);
  var robot = el("circle", {"class": "mv-robot", fill: "#1f77b4", stroke: "#000", "vector-effect": "non-scaling-stroke"}, world);

  var cur = null, scene = null, obEls = [], revealAt = [], view = null, home = null, step = 0, timer = null;

  function setView(v) {
    view = v;
    svg.setAttribute("viewBox", v[0] + " " + v[1] + " " + v[2] + " " + v[3]);
    var r = 0.006 * Math.max(v[2], v[3]);
    start.setAttribute("r", 1.4 * r);
    robot.setAttribute("r", 1.3 * r);
    var cs = gContacts.childNodes;
    for (var i = 0; i < cs.length; i++) cs[i].setAttribute("r", r);
    var ts = gTarget.querySelectorAll("circle");
    for (var j = 0; j < ts.length; j++) ts[j].setAttribute("r", 1.6 * r);
    drawArrows();
  }

  function load(run) {
    stop();
    cur = run;
    step = 0;
    scene = data.scenes[run.scene];
    root.setAttribute("data-run", run.id);
    title.textContent = run.label;
    while (gBounds.firstChild) gBounds.removeChild(gBounds.firstChild);
    while (gObs.firstChild) gObs.removeChild(gObs.firstChild);
    while (gTarget.firstChild) gTarget.removeChild(gTarget.firstChild);
    if (scene.bounds) {
      var b = scene.bounds;
      el("rect", {x: b[0], y: b[1], width: b[2] - b[0], height: b[3] - b[1], fill: "#fcfcfa", stroke: "#333",
                  "stroke-width": "2", "vector-effect": "non-scaling-stroke"}, gBounds);
    }
    obEls = [];
    revealAt = [];
    for (var i = 0; i < scene.obstacles.length; i++) revealAt.push(Infinity);
    for (var r = 0; r < run.reveals.length; r++) {
      var ev = run.reveals[r];
      if (ev[0] < revealAt[ev[1]]) revealAt[ev[1]] = ev[0];
    }
    scene.obstacles.forEach(function (ob, i) {
      var pts = ob.pts.map(function (p) { return p[0] + "," + p[1]; }).join(" ");
      var e = el(ob.kind === "seg" ? "polyline" : "polygon",
                 {points: pts, "data-ob": i, "class": "mv-ob", "vector-effect": "non-scaling-stroke"}, gObs);
      if (ob.kind === "seg") e.classList.add("mv-seg");
      obEls.push(e);
    });
    var t = scene.target;
    if (t.kind === "wall") {
      el("line", {x1: t.seg[0][0], y1: t.seg[0][1], x2: t.seg[1][0], y2: t.seg[1][1], stroke: "#d62728",
                  "stroke-width": "2", "stroke-dasharray": "6 3", "vector-effect": "non-scaling-stroke"}, gTarget);
    } else {
      el("circle", {cx: t.at[0], cy: t.at[1], fill: "#d62728"}, gTarget);
    }
    start.setAttribute("cx", scene.start[0]);
    start.setAttribute("cy", scene.start[1]);
    while (gMap.firstChild) gMap.removeChild(gMap.firstChild);
    if (run.map) {
      // The map the strategy recorded (rao-map, §9): its edges and visited vertices, at the run's end.
      run.map.edges.forEach(function (e) {
        el("line", {x1: e[0][0], y1: e[0][1], x2: e[1][0], y2: e[1][1], stroke: "#c5b0d5", "stroke-width": "1",
                    "vector-effect": "non-scaling-stroke"}, gMap);
      });
      var rr = 0.004 * Math.max(run.box[2] - run.box[0], run.box[3] - run.box[1]);
      run.map.visited.forEach(function (p) {
        el("circle", {cx: p[0], cy: p[1], r: String(rr), fill: "#9467bd", "class": "mv-map-visited"}, gMap);
      });
    }
    while (gContacts.firstChild) gContacts.removeChild(gContacts.firstChild);
    run.contacts.forEach(function (k) {
      var p = run.trace[k];
      el("circle", {cx: p[0], cy: p[1], "data-step": k, fill: "white", stroke: "#9467bd", "stroke-width": "2",
                    "vector-effect": "non-scaling-stroke"}, gContacts);
    });
    var bx = run.box;  // xmin, ymin, xmax, ymax (world)
    home = [bx[0], -bx[3], bx[2] - bx[0], bx[3] - bx[1]];
    var asp = home[3] / Math.max(home[2], 1e-12);
    svg.setAttribute("height", String(Math.round(Math.max(260, Math.min(640, (svg.clientWidth || 800) * asp)))));
    slider.max = String(Math.max(run.trace.length - 1, 0));
    stepBox.max = slider.max;
    setView(home.slice());
    setStep(run.trace.length - 1);
  }

  function drawArrows() {
    // A few arrowheads along the drawn trace, evenly spaced in distance, show its direction.
    while (gArrows.firstChild) gArrows.removeChild(gArrows.firstChild);
    if (!cur || step < 1 || !view) return;
    var tr = cur.trace, total = 0, i;
    for (i = 1; i <= step; i++) total += Math.hypot(tr[i][0] - tr[i - 1][0], tr[i][1] - tr[i - 1][1]);
    if (total <= 0) return;
    // at most 8, at least a tenth of the view apart
    var vs = Math.max(view[2], view[3]), gap = Math.max(total / 9, 0.1 * vs);
    var count = 8, s = 0, next = gap / 2, size = 0.012 * vs;
    for (i = 1; i <= step && count > 0; i++) {
      var dx = tr[i][0] - tr[i - 1][0], dy = tr[i][1] - tr[i - 1][1], len = Math.hypot(dx, dy);
      while (len > 0 && s + len >= next && count > 0) {
        var f = (next - s) / len, x = tr[i - 1][0] + f * dx, y = tr[i - 1][1] + f * dy;
        var ux = dx / len, uy = dy / len;
        var pts = [[x + size * ux, y + size * uy], [x - size * ux + 0.6 * size * uy, y - size * uy - 0.6 * size * ux],
                   [x - size * ux - 0.6 * size * uy, y - size * uy + 0.6 * size * ux]];
        el("polygon", {points: pts.map(function (p) { return p[0] + "," + p[1]; }).join(" "), fill: "#1f77b4",
                       "class": "mv-arrow"}, gArrows);
        next += gap;
        count--;
      }
      s += len;
    }
  }

  function setStep(k) {
    if (!cur) return;
    k = Math.max(0, Math.min(cur.trace.length - 1, Math.round(Number(k) || 0)));
    step = k;
    slider.value = String(k);
    stepBox.value = String(k);
    root.setAttribute("data-step", String(k));
    var pts = [];
    for (var i = 0; i <= k; i++) pts.push(cur.trace[i][0] + "," + cur.trace[i][1]);
    trace.setAttribute("points", pts.join(" "));
    var known = 0;
    for (var j = 0; j < obEls.length; j++) {
      var kn = revealAt[j] <= k;
      if (kn) known++;
      obEls[j].classList.toggle("mv-known", kn);
      obEls[j].classList.toggle("mv-unknown", !kn);
    }
    var contacts = 0, cs = gContacts.childNodes;
    for (var c = 0; c < cs.length; c++) {
      var on = Number(cs[c].getAttribute("data-step")) <= k;
      if (on) contacts++;
      cs[c].style.display = on ? "" : "none";
    }
    var p = cur.trace[k] || scene.start;
    robot.setAttribute("cx", p[0]);
    robot.setAttribute("cy", p[1]);
    var walked = 0;
    for (var w = 1; w <= k; w++) walked += Math.hypot(cur.trace[w][0] - cur.trace[w - 1][0], cur.trace[w][1] - cur.trace[w - 1][1]);
    var txt = "step " + k + " / " + (cur.trace.length - 1) + " · walked " + fmt(walked);
    if (cur.optimum) txt += " · ratio so far " + fmt(walked / cur.optimum, 3) + " (d(S) = " + fmt(cur.optimum) + ")";
    txt += " · known " + known + " / " + obEls.length + " obstacles · contacts " + contacts;
    if (k === cur.trace.length - 1) txt += " · " + (cur.reached ? "reached" : (cur.reason || "not reached"));
    status.textContent = txt;
    drawArrows();
  }

  function stop() {
    if (timer) clearInterval(timer);
    timer = null;
    play.textContent = "▶ play";
  }
  play.addEventListener("click", function () {
    if (timer) { stop(); return; }
    if (!cur) return;
    if (step >= cur.trace.length - 1) setStep(0);
    var per = Math.max(1, Math.ceil(cur.trace.length / 300));
    play.textContent = "❚❚ pause";
    timer = setInterval(function () {
      if (step >= cur.trace.length - 1) { stop(); return; }
      setStep(step + per);
    }, 33);
  });
  slider.addEventListener("input", function () { stop(); setStep(slider.value); });
  stepBox.addEventListener("change", function () { stop(); setStep(stepBox.value); });
  fog.addEventListener("change", function () { root.classList.toggle("mv-fog-on", fog.checked); });
  reset.addEventListener("click", function () { if (home) setView(home.slice()); });

  // zoom about the cursor, pan by dragging
  function toWorld(ev) {
    var r = svg.getBoundingClientRect();
    var s = Math.max(view[2] / r.width, view[3] / r.height);
    var ox = (r.width * s - view[2]) / 2, oy = (r.height * s - view[3]) / 2;
    return [view[0] - ox + (ev.clientX - r.left) * s, view[1] - oy + (ev.clientY - r.top) * s, s];
  }
  svg.addEventListener("wheel", function (ev) {
    if (!view) return;
    ev.preventDefault();
    var p = toWorld(ev), f = Math.exp((ev.deltaY > 0 ? 1 : -1) * 0.15);
    setView([p[0] - (p[0] - view[0]) * f, p[1] - (p[1] - view[1]) * f, view[2] * f, view[3] * f]);
  }, {passive: false});
  var drag = null;
  svg.addEventListener("pointerdown", function (ev) {
    if (!view) return;
    drag = {x: ev.clientX, y: ev.clientY, v: view.slice(), s: toWorld(ev)[2]};
    if (svg.setPointerCapture) svg.setPointerCapture(ev.pointerId);
  });
  svg.addEventListener("pointermove", function (ev) {
    if (!drag) return;
    setView([drag.v[0] - (ev.clientX - drag.x) * drag.s, drag.v[1] - (ev.clientY - drag.y) * drag.s, drag.v[2], drag.v[3]]);
  });
  svg.addEventListener("pointerup", function () { drag = null; });
  svg.addEventListener("pointercancel", function () { drag = null; });

  // the run list (a store): filters by family, strategy and n
  if (runs.length > 1) {
    var filt = h("div", {"class": "mv-filters"}, list);
    var keys = [["family", "family"], ["strategy", "strategy"], ["n", "n"]];
    var sels = {};
    keys.forEach(function (kv) {
      var lab = h("label", {}, filt, kv[1] + " ");
      var sel = h("select", {"class": "mv-filter-" + kv[0]}, lab);
      h("option", {value: ""}, sel, "all");
      var vals = {};
      runs.forEach(function (r) { vals[String(r[kv[0]])] = r[kv[0]]; });
      Object.keys(vals).sort(function (a, b) {
        var x = vals[a], y = vals[b];
        return (typeof x === "number" && typeof y === "number") ? x - y : String(x).localeCompare(String(y));
      }).forEach(function (v) { h("option", {value: v}, sel, v); });
      sel.addEventListener("change", fill);
      sels[kv[0]] = sel;
    });
    var count = h("div", {"class": "mv-count"}, list);
    var table = h("table", {"class": "mv-runs"}, list);
    var head = h("tr", {}, h("thead", {}, table));
    ["run", "family", "strategy", "sensor", "n", "seed", "reached", "ratio"].forEach(function (c) { h("th", {}, head, c); });
    var body = h("tbody", {}, table);
    var rows = runs.map(function (r) {
      var tr = h("tr", {"data-run": r.id}, body);
      [r.id, r.family, r.strategy, r.sensor, r.n, r.seed, r.reached ? "yes" : (r.reason || "no"), fmt(r.ratio, 3)].forEach(function (c) {
        h("td", {}, tr, String(c === null || c === undefined ? "" : c));
      });
      tr.addEventListener("click", function () { select(r.id); });
      return tr;
    });
    function fill() {
      var shown = 0;
      runs.forEach(function (r, i) {
        var ok = keys.every(function (kv) { var v = sels[kv[0]].value; return v === "" || String(r[kv[0]]) === v; });
        rows[i].style.display = ok ? "" : "none";
        if (ok) shown++;
      });
      count.textContent = shown + " of " + runs.length + " runs (click one to view it)";
    }
    fill();
    root.mvRows = rows;
  } else {
    list.style.display = "none";
  }
  function select(id) {
    var r = runs.filter(function (x) { return String(x.id) === String(id); })[0];
    if (!r) return false;
    if (root.mvRows) root.mvRows.forEach(function (tr) { tr.classList.toggle("mv-sel", tr.getAttribute("data-run") === String(r.id)); });
    load(r);
    if (data.hash && window.history && window.history.replaceState) window.history.replaceState(null, "", "#run=" + r.id);
    return true;
  }
  var m = data.hash ? /run=([^&]+)/.exec(window.location.hash) : null;
  if (runs.length && !(m && select(decodeURIComponent(m[1])))) select(runs[0].id);
  root.mvSetStep = setStep;
  root.mvSelect = select;
  root.mvState = function () { return {run: cur && cur.id, step: step, view: view && view.slice()}; };
}
