"""Kernel-free interactive figures for the static book.

:func:`scrubber_html` turns precomputed frames (one set of curves per value of
a parameter) into a self-contained HTML snippet: a range slider and a
``<canvas>`` drawn by a few lines of plain JavaScript, with no kernel, no
widget library and nothing fetched from the network.  Moving the slider
redraws the canvas from the embedded data.

Examples
--------
>>> import numpy as np
>>> from batlib.webplot import scrubber_html
>>> x = np.linspace(0, 1, 5)
>>> html = scrubber_html("demo", "p", [0.0, 1.0], "in",
...                      [dict(title="y", ylabel="y", x=x,
...                            series=[dict(label="line", color="#1f77b4",
...                                         frames=[x, 2 * x])])])
>>> html.startswith('<div class="batscrub" id="demo"')
True
"""

from __future__ import annotations

import json

import numpy as np

_JS = r"""
(function () {
  const root = document.getElementById(%(id)s);
  const data = JSON.parse(root.querySelector("script[type='application/json']").textContent);
  const slider = root.querySelector("input[type=range]");
  const label = root.querySelector(".batscrub-value");
  const canvas = root.querySelector("canvas");
  const ctx = canvas.getContext("2d");
  const ratio = window.devicePixelRatio || 1;
  const W = canvas.width, H = canvas.height;
  canvas.width = W * ratio; canvas.height = H * ratio;
  canvas.style.width = W + "px"; canvas.style.height = H + "px";
  ctx.scale(ratio, ratio);
  function ticks(lo, hi, n) {
    const span = hi - lo, raw = span / n, mag = Math.pow(10, Math.floor(Math.log10(raw)));
    const step = [1, 2, 2.5, 5, 10].map(m => m * mag).find(s => span / s <= n) || 10 * mag;
    const out = [];
    for (let t = Math.ceil(lo / step) * step; t <= hi + 1e-9 * span; t += step) out.push(t);
    return out;
  }
  function fmt(v) { return (+v.toPrecision(4)).toLocaleString("en-US", {maximumFractionDigits: 3}); }
  function draw(k) {
    ctx.clearRect(0, 0, W, H);
    ctx.font = "11px sans-serif";
    const n = data.panels.length, ph = H / n;
    data.panels.forEach((p, j) => {
      const left = 70, right = W - 175, top = j * ph + 22, bottom = (j + 1) * ph - 34;
      const [x0, x1] = p.xlim, [y0, y1] = p.ylim;
      const X = x => left + (x - x0) / (x1 - x0) * (right - left);
      const Y = y => bottom - (y - y0) / (y1 - y0) * (bottom - top);
      ctx.strokeStyle = "#ddd"; ctx.fillStyle = "#333"; ctx.lineWidth = 1;
      ticks(y0, y1, 5).forEach(t => {
        ctx.beginPath(); ctx.moveTo(left, Y(t)); ctx.lineTo(right, Y(t)); ctx.stroke();
        ctx.textAlign = "right"; ctx.fillText(fmt(t), left - 4, Y(t) + 4);
      });
      ticks(x0, x1, 8).forEach(t => {
        ctx.beginPath(); ctx.moveTo(X(t), top); ctx.lineTo(X(t), bottom); ctx.stroke();
        ctx.textAlign = "center"; ctx.fillText(fmt(t), X(t), bottom + 14);
      });
      ctx.strokeStyle = "#333"; ctx.strokeRect(left, top, right - left, bottom - top);
      ctx.textAlign = "center"; ctx.fillText(p.xlabel, (left + right) / 2, bottom + 28);
      ctx.textAlign = "left"; ctx.font = "bold 12px sans-serif";
      ctx.fillText(p.title, left, top - 7); ctx.font = "11px sans-serif";
      ctx.save(); ctx.translate(14, (top + bottom) / 2); ctx.rotate(-Math.PI / 2);
      ctx.textAlign = "center"; ctx.fillText(p.ylabel, 0, 0); ctx.restore();
      (p.hlines || []).forEach(h => {
        ctx.strokeStyle = "#555"; ctx.setLineDash([5, 4]);
        ctx.beginPath(); ctx.moveTo(left, Y(h.y)); ctx.lineTo(right, Y(h.y)); ctx.stroke();
        ctx.setLineDash([]);
      });
      ctx.save(); ctx.beginPath(); ctx.rect(left, top, right - left, bottom - top); ctx.clip();
      p.series.forEach((s, i) => {
        const y = s.frames[k];
        ctx.strokeStyle = s.color; ctx.lineWidth = 2; ctx.setLineDash(s.dash ? [6, 4] : []);
        ctx.beginPath();
        let pen = false;
        y.forEach((v, m) => {
          if (v === null) { pen = false; return; }
          if (pen) ctx.lineTo(X(p.x[m]), Y(v)); else ctx.moveTo(X(p.x[m]), Y(v));
          pen = true;
        });
        ctx.stroke(); ctx.setLineDash([]);
      });
      (p.markers || []).forEach(mk => {
        const pt = mk.frames[k];
        if (pt === null) return;
        ctx.fillStyle = mk.color; ctx.beginPath(); ctx.arc(X(pt[0]), Y(pt[1]), 4, 0, 2 * Math.PI); ctx.fill();
      });
      ctx.restore();
      p.series.concat(p.markers || []).forEach((s, i) => {
        ctx.strokeStyle = s.color; ctx.fillStyle = s.color; ctx.lineWidth = 2;
        ctx.setLineDash(s.dash ? [6, 4] : []);
        ctx.beginPath(); ctx.moveTo(right + 10, top + 10 + 15 * i); ctx.lineTo(right + 30, top + 10 + 15 * i);
        ctx.stroke(); ctx.setLineDash([]);
        ctx.fillStyle = "#333"; ctx.textAlign = "left";
        ctx.fillText(s.label, right + 34, top + 14 + 15 * i);
      });
      (p.hlines || []).forEach((h, i) => {
        ctx.fillStyle = "#555"; ctx.textAlign = "left";
        ctx.fillText(h.label, right + 10, top + 14 + 15 * (p.series.length + (p.markers || []).length + i));
      });
    });
    label.textContent = data.name + " = " + data.values[k] + " " + data.unit +
      (data.notes ? "  " + data.notes[k] : "");
  }
  slider.addEventListener("input", () => draw(+slider.value));
  draw(+slider.value);
})();
"""


def _round(values, digits=4):
    arr = np.asarray(values, dtype=float)
    out = []
    for v in arr.ravel().tolist():
        out.append(None if not np.isfinite(v) else float(f"{v:.{digits}g}"))
    return out


def scrubber_html(element_id, name, values, unit, panels, *, start=0, notes=None,
                  width=720, height_per_panel=210):
    """HTML for a slider that scrubs through precomputed frames of line plots.

    Parameters
    ----------
    element_id : str
        Unique HTML id of the widget on its page.
    name : str
        Name of the varied parameter, shown beside the slider.
    values : sequence of float
        The parameter's value for each frame.
    unit : str
        Its unit, shown beside the value.
    panels : list of dict
        One dict per stacked panel: ``title``, ``ylabel``, ``x`` (array),
        optional ``xlabel``, ``xlim``, ``ylim``, ``hlines`` (list of
        ``{"y", "label"}``), ``markers`` (list of ``{"label", "color",
        "frames": [(x, y) or None per frame]}``) and ``series``: a list of
        ``{"label", "color", "dash" (bool, optional), "frames": [y array
        per frame]}``.  NaN values break a line.
    start : int, optional
        Index of the frame shown first.
    notes : sequence of str, optional
        A short text per frame shown beside the value.
    width, height_per_panel : int, optional
        Canvas size in CSS pixels.

    Returns
    -------
    str
        A ``<div>`` with the slider, the canvas, the data as JSON and the
        script; it needs nothing else.

    Raises
    ------
    ValueError
        If a series does not have one frame per value.
    """
    nvals = len(values)
    out_panels = []
    for p in panels:
        x = np.asarray(p["x"], float)
        ys = [np.asarray(f, float) for s in p["series"] for f in s["frames"]]
        for s in p["series"]:
            if len(s["frames"]) != nvals:
                raise ValueError(f"series {s['label']!r} has {len(s['frames'])} frames, "
                                 f"expected {nvals}")
        finite = np.concatenate([y[np.isfinite(y)] for y in ys] + [
            np.array([h["y"] for h in p.get("hlines", [])], float)])
        lo, hi = float(finite.min()), float(finite.max())
        pad = 0.05 * (hi - lo or 1.0)
        out_panels.append({
            "title": p["title"], "ylabel": p["ylabel"],
            "xlabel": p.get("xlabel", "distance from the knob x (in)"),
            "x": _round(x), "xlim": list(p.get("xlim", (float(x.min()), float(x.max())))),
            "ylim": list(p.get("ylim", (lo - pad, hi + pad))),
            "hlines": [{"y": float(h["y"]), "label": h["label"]} for h in p.get("hlines", [])],
            "series": [{"label": s["label"], "color": s["color"], "dash": bool(s.get("dash")),
                        "frames": [_round(f) for f in s["frames"]]} for s in p["series"]],
            "markers": [{"label": m["label"], "color": m["color"],
                         "frames": [None if f is None or not np.all(np.isfinite(f))
                                    else _round(f) for f in m["frames"]]}
                        for m in p.get("markers", [])],
        })
    data = {"name": name, "unit": unit, "values": [float(f"{v:.6g}") for v in values],
            "notes": list(notes) if notes is not None else None, "panels": out_panels}
    payload = json.dumps(data, separators=(",", ":")).replace("</", "<\\/")
    height = height_per_panel * len(panels)
    return (
        f'<div class="batscrub" id="{element_id}" style="max-width:{width}px">'
        f'<label style="display:block;font:13px sans-serif">'
        f'<input type="range" min="0" max="{nvals - 1}" step="1" value="{start}" '
        f'aria-label="{name}" style="width:60%;vertical-align:middle"> '
        f'<span class="batscrub-value" style="font-weight:bold"></span></label>'
        f'<canvas width="{width}" height="{height}"></canvas>'
        f'<script type="application/json">{payload}</script>'
        f"<script>{_JS % {'id': json.dumps(element_id)}}</script></div>"
    )
