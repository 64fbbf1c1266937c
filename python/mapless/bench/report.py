"""``mapless report``: one self-contained HTML page (PNG plots embedded as base64) or the same
tables as Markdown, from a results store.

For each scene family and each strategy cell (strategy/sensor/params):

- ratio against n on log-log axes (median per n, quartiles as error bars), the fitted exponent
  (least squares of log ratio on log n over every reached run, with a 95% confidence interval
  from the t distribution; :mod:`mapless.experiments.fit`, as growth fits), and the theorem's curve
  for the family's problem (that of the paper's strategy for it, from
  :func:`mapless.experiments.theorem_curve`), scaled to the data (wall and point-to-point: sqrt(n),
  Theorems 2.4 and 4.1; room: 2^sqrt(3 log2 n), Theorem 3.1);
- box plots of the ratio per n;
- the worst run (a run that did not reach, else the largest ratio) drawn on its scene.

Scene files (no family) get the tables only.
"""

from __future__ import annotations

import base64
import html
import io
import json
import math
import statistics
from typing import Any, Dict, List, Optional, Tuple

from ..experiments.fit import fit_points
from ..experiments.theorem import theorem_curve
from .spec import label
from .store import Store

__all__ = ["write_report", "fit_exponent", "THEOREMS", "collect"]

#: problem -> (the paper's strategy for it, whose theorem curve is drawn; citation)
THEOREMS: Dict[str, Tuple[str, str]] = {
    "wall": ("wall-sweep", "Theorem 2.4 (wall problem, O(√n)); Ω(√n) for any deterministic robot [26]"),
    "point": ("point-to-point", "Theorem 4.1 (point to point, O(√n))"),
    "room": ("room-find", "Theorem 3.1 (room problem, O(2^√(3 log n)))"),
}


def _drawable(v: Any) -> bool:
    """A ratio a log axis can show: a finite number > 0 (a foreign or damaged store may hold 0,
    a negative number or inf; those runs stay in the tables and are left out of the plots)."""
    return v is not None and math.isfinite(v) and v > 0


def fit_exponent(ns: List[float], ratios: List[float]) -> Optional[Dict[str, float]]:
    """Least squares of log(ratio) on log(n): ``{slope, lo, hi, intercept, points}`` (95% CI on
    the slope; :func:`mapless.experiments.fit.fit_points`, as growth fits), or None with fewer
    than two distinct n."""
    return fit_points(ns, ratios, 0.95)


# -- data ---------------------------------------------------------------------------------------
def collect(store: Store) -> Dict[str, Any]:
    cols = ["id", "family", "scene", "scene_hash", "strategy", "sensor", "params", "family_params", "n", "seed",
            "ratio", "ratio_upper", "reached", "reason", "walked", "optimum", "optimum_kind", "spl", "cpu_seconds"]
    fams: Dict[str, Dict[str, List[Dict[str, Any]]]] = {}
    for r in store.rows(cols):
        fam = r["family"] or "scene files"
        if r["family"] and r["family_params"] not in (None, "{}"):
            fp = json.loads(r["family_params"])
            fam += " " + " ".join(f"{k}={v}" for k, v in sorted(fp.items()))
        fams.setdefault(fam, {}).setdefault(label(r["strategy"], r["sensor"], r["params"]), []).append(r)
    return {"families": fams, "experiments": store.experiments()}


def _q(xs: List[float], q: float) -> float:
    xs = sorted(xs)
    if len(xs) == 1:
        return xs[0]
    pos = q * (len(xs) - 1)
    lo = int(math.floor(pos))
    hi = min(lo + 1, len(xs) - 1)
    return xs[lo] + (xs[hi] - xs[lo]) * (pos - lo)


def _problem(store: Store, rows: List[Dict[str, Any]]) -> Optional[str]:
    from ..experiments.families import problem_of

    for r in rows:
        if r["scene_hash"]:
            sc = store.scene(r["scene_hash"])
            if sc is not None:
                return problem_of(sc)
    return None


SCENE_FILES_N = "Scene files: n is the distance from start to target (the paper's n), measured on each scene."


def _cell_table(cells: Dict[str, List[Dict[str, Any]]]) -> Tuple[List[str], List[List[str]], Dict[str, Any]]:
    head = ["strategy", "n", "runs", "reached", "median ratio", "p90 ratio", "worst ratio", "mean SPL", "CPU ms"]
    body: List[List[str]] = []
    fits: Dict[str, Any] = {}
    for lab in sorted(cells):
        rs = cells[lab]
        by_n: Dict[int, List[Dict[str, Any]]] = {}
        for r in rs:
            by_n.setdefault(r["n"], []).append(r)
        for n in sorted(by_n):
            g = by_n[n]
            ratios = [r["ratio"] for r in g if r["ratio"] is not None]
            spl = [r["spl"] for r in g if r["spl"] is not None]
            cpu = [r["cpu_seconds"] for r in g if r["cpu_seconds"] is not None]
            errs = sum(1 for r in g if r["reason"].startswith("error:"))
            # a bracketed optimum (3-D) brackets the ratio: walked/upper (`ratio`) to walked/lower
            ups = [_ratio_up(r) for r in g if r["ratio"] is not None]
            bracketed = any(r.get("optimum_kind") == "bounds" for r in g)

            def cell(f: Any) -> str:
                if not ratios:
                    return _fmt(None)
                if not bracketed:
                    return _fmt(f(ratios))
                return f"{_fmt(f(ratios))}–{_fmt(f(ups))}"

            body.append([lab, str(n), str(len(g)), f"{sum(r['reached'] for r in g)}/{len(g)}" + (f" ({errs} err)" if errs else ""),
                         cell(statistics.median), cell(lambda xs: _q(xs, 0.9)), cell(max),
                         _fmt(statistics.fmean(spl) if spl else None),
                         _fmt(1000 * statistics.fmean(cpu) if cpu else None, "{:.2f}")])
        ok = [r for r in rs if r["ratio"] is not None]
        fits[lab] = fit_exponent([r["n"] for r in ok], [r["ratio"] for r in ok])
    return head, body, fits


def _any_bounds(data: Dict[str, Any]) -> bool:
    return any(r.get("optimum_kind") == "bounds" for cells in data["families"].values() for rs in cells.values() for r in rs)


def _ratio_up(r: Dict[str, Any]) -> float:
    """walked / optimum_lower for a bracketed run, the ratio itself when d(S) is exact."""
    up = r.get("ratio_upper")
    return float(up) if up is not None else float(r["ratio"])


def _fmt(x: Optional[float], f: str = "{:.3g}") -> str:
    return "–" if x is None or (isinstance(x, float) and not math.isfinite(x)) else f.format(x)


def _fit_text(fit: Optional[Dict[str, float]]) -> str:
    if not fit:
        return "–"
    hi = "∞" if not math.isfinite(fit["hi"]) else f"{fit['hi']:.3f}"
    lo = "-∞" if not math.isfinite(fit["lo"]) else f"{fit['lo']:.3f}"
    return f"{fit['slope']:.3f} [{lo}, {hi}]"


# -- plots --------------------------------------------------------------------------------------
def _png(fig: Any) -> str:
    import matplotlib.pyplot as plt

    from ..plot import declutter_ticks

    for ax in fig.axes:
        declutter_ticks(ax)  # no two tick labels touch (fixed n ticks on log axes, minor labels)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=80, bbox_inches="tight")
    plt.close(fig)
    return base64.b64encode(buf.getvalue()).decode("ascii")


def _growth_plot(fam: str, cells: Dict[str, List[Dict[str, Any]]], fits: Dict[str, Any], problem: Optional[str]) -> Optional[str]:
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    any_pts = False
    all_n: List[int] = []
    first_medians: List[float] = []
    for i, lab in enumerate(sorted(cells)):
        by_n: Dict[int, List[float]] = {}
        for r in cells[lab]:
            if _drawable(r["ratio"]):
                by_n.setdefault(r["n"], []).append(r["ratio"])
        if not by_n:
            continue
        ns = sorted(by_n)
        med = [statistics.median(by_n[n]) for n in ns]
        lo = [m - _q(by_n[n], 0.25) for n, m in zip(ns, med)]
        hi = [_q(by_n[n], 0.75) - m for n, m in zip(ns, med)]
        fit = fits.get(lab)
        tag = f" (exp {fit['slope']:.2f})" if fit else ""
        line = ax.errorbar(ns, med, yerr=[lo, hi], marker="o", ms=4, capsize=3, lw=1.3, label=lab + tag)
        if fit:
            xs = [min(ns), max(ns)]
            ax.plot(xs, [math.exp(fit["intercept"]) * x ** fit["slope"] for x in xs], ls="-", lw=0.8, alpha=0.6,
                    color=line[0].get_color())
        all_n += ns
        first_medians.append(med[0] / 1.0)
        any_pts = True
    if not any_pts:
        plt.close(fig)
        return None
    if problem in THEOREMS and len(set(all_n)) >= 2:
        strategy, cite = THEOREMS[problem]
        n0, n1 = min(all_n), max(all_n)
        xs = [n0 * (n1 / n0) ** (k / 40) for k in range(41)]
        curve = theorem_curve(strategy, None, xs)
        if curve is not None:
            name, vals = curve
            scale = statistics.median(first_medians) / vals[0]
            ax.plot(xs, [scale * v for v in vals], ls="--", color="#555", lw=1.2,
                    label=f"{name} (shape, scaled): {cite.split(' (')[0]}")
    from matplotlib.ticker import NullFormatter, ScalarFormatter

    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.xaxis.set_major_formatter(ScalarFormatter())
    ax.xaxis.set_minor_formatter(NullFormatter())
    _log_y(ax)
    ax.set_xticks(sorted(set(all_n)))
    ax.set_xlabel("n")
    ax.set_ylabel("ratio = walked / d(S)")
    ax.set_title(f"{fam}: ratio against n")
    ax.grid(True, which="both", alpha=0.25)
    ax.legend(fontsize=7, loc="upper left")
    return _png(fig)


def _log_y(ax: Any) -> None:
    """Plain numbers on a log y axis; the minor ticks labelled too when it spans little."""
    from matplotlib.ticker import NullFormatter, ScalarFormatter

    ax.yaxis.set_major_formatter(ScalarFormatter())
    lo, hi = ax.get_ylim()
    ax.yaxis.set_minor_formatter(ScalarFormatter() if hi / max(lo, 1e-12) < 30 else NullFormatter())


def _box_plot(fam: str, cells: Dict[str, List[Dict[str, Any]]]) -> Optional[str]:
    import matplotlib.pyplot as plt

    labs = [lab for lab in sorted(cells) if any(_drawable(r["ratio"]) for r in cells[lab])]
    ns = sorted({r["n"] for lab in labs for r in cells[lab] if _drawable(r["ratio"])})
    if not labs or not ns:
        return None
    fig, ax = plt.subplots(figsize=(max(6.4, 0.5 * len(ns) * len(labs) + 2), 4.2))
    width = 0.8 / len(labs)
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, lab in enumerate(labs):
        data, pos = [], []
        for j, n in enumerate(ns):
            xs = [r["ratio"] for r in cells[lab] if r["n"] == n and _drawable(r["ratio"])]
            if xs:
                data.append(xs)
                pos.append(j + (i - (len(labs) - 1) / 2) * width)
        if data:
            bp = ax.boxplot(data, positions=pos, widths=width * 0.9, patch_artist=True, manage_ticks=False)
            for b in bp["boxes"]:
                b.set_facecolor(colors[i % len(colors)])
                b.set_alpha(0.6)
            ax.plot([], [], color=colors[i % len(colors)], lw=6, alpha=0.6, label=lab)
    ax.set_xticks(range(len(ns)))
    ax.set_xticklabels([str(n) for n in ns])
    ax.set_yscale("log")
    _log_y(ax)
    ax.set_xlabel("n")
    ax.set_ylabel("ratio")
    ax.set_title(f"{fam}: ratio per n")
    ax.grid(True, axis="y", which="both", alpha=0.25)
    ax.legend(fontsize=7, loc="upper left")
    return _png(fig)


def _worst(rows: List[Dict[str, Any]]) -> Optional[Dict[str, Any]]:
    failed = [r for r in rows if not r["reached"] and not r["reason"].startswith("error:")]
    if failed:
        return max(failed, key=lambda r: (r["n"], r["walked"] or 0.0))
    ok = [r for r in rows if r["ratio"] is not None]
    return max(ok, key=lambda r: r["ratio"]) if ok else None


def _worst_plot(store: Store, lab: str, r: Dict[str, Any]) -> Optional[str]:
    """The worst run drawn on the part of its scene the trace covers, at a readable aspect
    (:func:`mapless.plot.trace_region`); when the obstacles there are too small to see (a room
    comb at large n), a second panel shows the end of the trace close up."""
    import matplotlib.pyplot as plt

    from ..plot import plot_scene, trace_region
    from ..result import RunResult
    from ..scene import Scene

    d = store.run_result(r["id"])
    sd = store.scene(r["scene_hash"]) if r["scene_hash"] else None
    if d is None or sd is None:
        return None
    final = d.pop("final_scene", None)
    scene = Scene(final if final is not None else sd)
    run = RunResult(d, scene=scene)
    region = trace_region(scene, run)
    w, h = region[2] - region[0], region[3] - region[1]
    width = 5.6
    height = min(max(width * h / w, 2.8), 7.5) + 0.8
    detail = _detail_region(scene, run, region, width * 80)
    fig, axes = plt.subplots(1, 2 if detail else 1, figsize=(width * (1.9 if detail else 1), height), squeeze=False)
    what = f"ratio {r['ratio']:.3g}" if r["ratio"] is not None else (r["reason"] or "not reached")
    ax = axes[0][0]
    plot_scene(scene, run, ax=ax, title=f"{lab}, n={r['n']} seed {r['seed']}: {what}"[:90], region=region,
               legend="below")
    ax.title.set_fontsize(8)
    if detail:
        ax2 = axes[0][1]
        plot_scene(scene, run, ax=ax2, title="close up: the end of the trace", region=detail)
        ax2.title.set_fontsize(8)
        if ax2.get_legend() is not None:
            ax2.get_legend().remove()
        from matplotlib.patches import Rectangle

        ax.add_patch(Rectangle((detail[0], detail[1]), detail[2] - detail[0], detail[3] - detail[1], fill=False,
                               ec="#d62728", lw=1.0, ls="-", zorder=8))
    return _png(fig)


def _detail_region(scene: Any, run: Any, region: Tuple[float, float, float, float], px: float
                   ) -> Optional[Tuple[float, float, float, float]]:
    """A close-up window at the trace's end when the median obstacle in ``region`` would be
    under 3 pixels across at ``px`` pixels for the region's width; else None."""
    sizes = []
    for kind, pts in scene.outlines():
        if kind == "segment" or not pts:
            continue
        xs, ys = [p[0] for p in pts], [p[1] for p in pts]
        if max(xs) < region[0] or min(xs) > region[2] or max(ys) < region[1] or min(ys) > region[3]:
            continue
        sizes.append(min(max(xs) - min(xs), max(ys) - min(ys)))
    if not sizes or not len(run.trace):
        return None
    med = statistics.median(sizes)
    scale = px / (region[2] - region[0])
    if med * scale >= 3:
        return None
    half = 20 * med  # about 40 obstacle widths across
    x, y = (float(v) for v in run.trace[-1])
    return x - half, y - half, x + half, y + half


# -- output -------------------------------------------------------------------------------------
def _md_table(head: List[str], body: List[List[str]]) -> str:
    out = ["| " + " | ".join(head) + " |", "|" + "|".join("---" if i < 1 else "---:" for i in range(len(head))) + "|"]
    out += ["| " + " | ".join(c.replace("|", "\\|") for c in row) + " |" for row in body]
    return "\n".join(out)


def _html_table(head: List[str], body: List[List[str]]) -> str:
    h = "".join(f'<th title="click to sort">{html.escape(c)}</th>' for c in head)
    rows = "".join("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in row) + "</tr>" for row in body)
    return (f'<div class="tbl"><input class="tfilter" type="search" placeholder="filter rows…">'
            f'<table class="sortable"><thead><tr>{h}</tr></thead><tbody>{rows}</tbody></table></div>')


#: The report's only script: click a column head to sort (numbers as numbers, "–" last), type in
#: the box above a table to keep the rows that contain the text. No external file.
TABLE_JS = """
(function () {
  function key(td) {
    var t = td.textContent.trim(), m = /^[-+]?(\\d+\\.?\\d*|\\.\\d+)(e[-+]?\\d+)?/i.exec(t);
    return m ? [0, parseFloat(m[0]), t] : [t === "–" || t === "" ? 2 : 1, 0, t.toLowerCase()];
  }
  function cmp(a, b) { return a[0] - b[0] || a[1] - b[1] || (a[2] < b[2] ? -1 : a[2] > b[2] ? 1 : 0); }
  document.querySelectorAll("table.sortable").forEach(function (table) {
    var ths = table.tHead.rows[0].cells;
    Array.prototype.forEach.call(ths, function (th, col) {
      th.addEventListener("click", function () {
        var dir = th.getAttribute("data-dir") === "asc" ? -1 : 1;
        Array.prototype.forEach.call(ths, function (o) { o.removeAttribute("data-dir"); });
        th.setAttribute("data-dir", dir === 1 ? "asc" : "desc");
        var body = table.tBodies[0], rows = Array.prototype.slice.call(body.rows);
        rows.sort(function (r1, r2) { return dir * cmp(key(r1.cells[col]), key(r2.cells[col])); });
        rows.forEach(function (r) { body.appendChild(r); });
      });
    });
    var box = table.parentNode.querySelector("input.tfilter");
    if (box) box.addEventListener("input", function () {
      var q = box.value.toLowerCase();
      Array.prototype.forEach.call(table.tBodies[0].rows, function (r) {
        r.style.display = r.textContent.toLowerCase().indexOf(q) >= 0 ? "" : "none";
      });
    });
  });
})();
"""


def plot_count(store: Store) -> int:
    """How many pictures an HTML report of ``store`` draws (for its progress bar)."""
    data = collect(store)
    return sum((2 if fam != "scene files" else 0) + len(cells) for fam, cells in data["families"].items())


def build(store: Store, fmt: str = "html", plots: Optional[bool] = None, viewer: Optional[str] = None,
          worst_ids: Optional[List[int]] = None, progress: Optional[Callable[[str], None]] = None) -> str:
    """The report's text. With ``viewer`` (a page's file name), each worst run links to
    ``viewer#run=ID``; the ids linked are appended to ``worst_ids``. ``progress(what)`` is
    called after each picture drawn (:func:`plot_count` of them)."""
    tick = progress or (lambda what: None)
    import matplotlib

    plots = (fmt == "html") if plots is None else plots
    if plots:
        matplotlib.use("Agg", force=False)
    data = collect(store)
    exps = data["experiments"]
    total = store.count()
    sections: List[Tuple[str, str]] = []  # (md, html)
    exp_head = ["id", "name", "host", "executor", "started", "ended", "mapless", "commit", "planned", "stored"]
    exp_body = [[str(e["id"]), e["name"], e["host"], e["executor"] or "", e["started"], e["ended"] or "(not finished)",
                 e["version"], e["git_commit"] or "", str(e["planned"]), str(store.count(e["id"]))] for e in exps]
    fit_head = ["family", "strategy", "fitted exponent [95% CI]", "points", "theorem"]
    fit_body: List[List[str]] = []
    fam_sections: List[Tuple[str, str]] = []
    for fam in sorted(data["families"]):
        cells = data["families"][fam]
        head, body, fits = _cell_table(cells)
        problem = None if fam == "scene files" else _problem(store, [r for rs in cells.values() for r in rs])
        theorem = THEOREMS[problem][1] if problem in THEOREMS else ""
        if fam != "scene files":
            for lab in sorted(cells):
                f = fits.get(lab)
                fit_body.append([fam, lab, _fit_text(f), str(f["points"]) if f else "0", theorem])
        md = [f"### {fam}", "", (f"Problem: {problem}; {theorem}." if problem else SCENE_FILES_N), "",
              _md_table(head, body), ""]
        ht = [f"<h2>{html.escape(fam)}</h2>",
              f"<p>{html.escape(f'Problem: {problem}; {theorem}.' if problem else SCENE_FILES_N)}</p>",
              _html_table(head, body)]
        if plots and fam != "scene files":
            g = _growth_plot(fam, cells, fits, problem)
            tick(f"{fam}: growth")
            b = _box_plot(fam, cells)
            tick(f"{fam}: box plot")
            imgs = [x for x in (g, b) if x]
            if imgs:
                ht.append('<div class="plots">' + "".join(
                    f'<img alt="{html.escape(fam)} plot" src="data:image/png;base64,{x}">' for x in imgs) + "</div>")
        if plots:
            worst = []
            for lab in sorted(cells):
                w = _worst(cells[lab])
                if w is not None:
                    png = _worst_plot(store, lab, w)
                    tick(f"{fam}: worst run of {lab}")
                    if png:
                        link = ""
                        if viewer:
                            link = f' · <a href="{html.escape(viewer)}#run={w["id"]}">replay in the viewer</a>'
                            if worst_ids is not None:
                                worst_ids.append(int(w["id"]))
                        worst.append(f'<figure><img alt="worst run {html.escape(lab)}" src="data:image/png;base64,{png}">'
                                     f"<figcaption>worst run of {html.escape(lab)}: {html.escape(w['scene'] or '')}, "
                                     f"seed {w['seed']}{link}</figcaption></figure>")
            if worst:
                ht.append("<h3>Worst run in each cell</h3><div class=\"plots\">" + "".join(worst) + "</div>")
        fam_sections.append(("\n".join(md), "\n".join(ht)))
    title = "mapless experiment report"
    md_out = [f"# {title}", "", f"{total} runs in {len(exps)} experiment{'s' if len(exps) != 1 else ''}.", "",
              *(["Where d(S) is a certified bracket (3-D), a ratio cell shows a–b: walked/upper – walked/lower "
                 "(fits and plots use walked/upper).", ""] if _any_bounds(data) else []),
              "## Experiments", "", _md_table(exp_head, exp_body), "",
              "## Fitted exponents (ratio ~ n^e, least squares on log-log, 95% CI)", "",
              _md_table(fit_head, fit_body) if fit_body else "(no family runs)", "", "## Per family and n", ""]
    md_out += [m for m, _ in fam_sections]
    if fmt == "md":
        return "\n".join(md_out).rstrip() + "\n"
    css = ("body{font-family:system-ui,sans-serif;max-width:1200px;margin:2em auto;padding:0 1em;color:#222}"
           "table{border-collapse:collapse;margin:1em 0;font-size:13px}th,td{border:1px solid #ccc;padding:3px 8px;"
           "text-align:right}th{background:#f0f0f0}td:first-child,th:first-child{text-align:left}"
           ".plots{display:flex;flex-wrap:wrap;gap:12px}figure{margin:0}figcaption{font-size:12px;color:#555}"
           "table.sortable th{cursor:pointer;user-select:none}th[data-dir=asc]:after{content:' ▲'}"
           "th[data-dir=desc]:after{content:' ▼'}input.tfilter{font-size:12px;margin-top:.6em;width:16em}")
    parts = [f"<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>{title}</title><style>{css}</style></head><body>",
             f"<h1>{title}</h1><p>{total} runs in {len(exps)} experiment{'s' if len(exps) != 1 else ''}. "
             "Ratio = walked / d(S) over runs that reached the target; d(S) is the exact offline optimum, or in 3-D a "
             "certified bracket lower ≤ d(S) ≤ upper, where a cell shows the ratio's bracket a–b (a = walked/upper, "
             "b = walked/lower; fits and plots use a).</p>",
             "<h2>Experiments</h2>", _html_table(exp_head, exp_body),
             "<h2>Fitted exponents</h2><p>ratio ≈ c·n<sup>e</sup>: least squares of log ratio on log n over every "
             "reached run; 95% confidence interval from the t distribution. The theorem's curve is drawn "
             "dashed on each plot for its shape, scaled to the data at the smallest n.</p>",
             _html_table(fit_head, fit_body) if fit_body else "<p>(no family runs)</p>"]
    parts += [h for _, h in fam_sections]
    parts.append(f"<script>{TABLE_JS}</script>")
    parts.append("</body></html>")
    return "\n".join(parts)


def viewer_path(out: str) -> str:
    """The viewer page written beside an HTML report: ``report.html`` -> ``report-runs.html``."""
    import os

    stem, _ = os.path.splitext(out)
    return stem + "-runs.html"


def write_report(store: Store, out: str, fmt: str = "html", progress: Optional[bool] = None) -> None:
    """Write the report; an HTML report also gets its worst runs in a viewer page beside it
    (:func:`viewer_path`), each figure linking to its run there. A progress bar on stderr
    counts the pictures drawn (``progress``: default when stderr is a terminal)."""
    import os
    import sys

    from ..viewer import store_page, write_page

    page = viewer_path(out) if fmt == "html" else None
    ids: List[int] = []
    show = (sys.stderr.isatty() if progress is None else progress) and fmt == "html"
    if show:
        from rich.console import Console
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

        with Progress(TextColumn("[bold]report"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                      TextColumn("{task.fields[what]}"), console=Console(file=sys.stderr, stderr=True),
                      transient=True) as bar:
            task = bar.add_task("report", total=plot_count(store) + (1 if page else 0), what="")
            text = build(store, fmt, viewer=os.path.basename(page) if page else None, worst_ids=ids,
                         progress=lambda what: bar.update(task, advance=1, what=what))
            if page and ids:
                viewer_text = store_page(store.path, ids, title="mapless: the worst run of each cell")
                bar.update(task, advance=1, what="viewer page")
    else:
        text = build(store, fmt, viewer=os.path.basename(page) if page else None, worst_ids=ids)
        if page and ids:
            viewer_text = store_page(store.path, ids, title="mapless: the worst run of each cell")
    d = os.path.dirname(out)
    if d:
        os.makedirs(d, exist_ok=True)
    from ..atomic import atomic_write

    with atomic_write(out) as f:  # the old report or the new one, never a partial file
        f.write(text)
    if page and ids:
        write_page(page, viewer_text)
