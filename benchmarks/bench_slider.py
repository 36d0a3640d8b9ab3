"""Benchmark: one slider update, updating artists in place vs rebuilding the figure.

Run:  MPLBACKEND=Agg .venv/bin/python benchmarks/bench_slider.py   (or `make bench`)

One update = recompute with batlib (the exit-speed curve over the bat and the
loads and stresses for the new impact point) and redraw a three-panel figure,
as the chapters' explorers and the classroom app do.  Two ways to redraw, timed
side by side in one run:

* fast path: the figure is built once; each update calls set_ydata on its
  lines and repaints them over the cached background
  (batlib.explorer.FastRedraw, what live_figure uses);
* rebuild: each update creates the figure from scratch, plots, draws, closes.

Both are timed with the Agg canvas render alone and with the PNG encoding the
notebook front end needs (the same encoder for both).  Medians over repeated updates (shared, noisy
machines).  Goal: the fast path under 40 ms per update and at least 3x faster
than rebuilding.
"""

import statistics
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import batlib  # noqa: E402
from batlib.explorer import FastRedraw, canvas_png  # noqa: E402

A_LINE = np.linspace(0.5, 33.0, 131)
X = batlib.stations()
IMPACTS = np.linspace(8.0, 32.0, 25)


def compute(a):
    curve = batlib.analyze("optimized", A_LINE)
    r = batlib.analyze("optimized", a)
    return curve.v_out, r.moment, r.bending_stress


def build():
    fig, axes = plt.subplots(3, 1, figsize=(7, 7))
    lines = [axes[0].plot(A_LINE, np.zeros_like(A_LINE))[0],
             axes[1].plot(X, np.zeros_like(X))[0],
             axes[2].plot(X, np.zeros_like(X))[0]]
    marker = axes[0].plot([], [], "ko")[0]
    axes[0].set(ylim=(-2000, 3000), xlabel="a (in)", ylabel="v' (in/s)")
    axes[1].set(ylim=(-15, 15), xlabel="x (in)", ylabel="M_i (lbf in s)")
    axes[2].set(ylim=(-40000, 30000), xlabel="x (in)", ylabel="stress (psi)")
    fig.tight_layout()
    return fig, lines, marker


def fast_update(state, a, png):
    fig, lines, marker, painter = state
    v, m, s = compute(a)
    for line, y in zip(lines, (v, m, s)):
        line.set_ydata(y)
    marker.set_data([a], [np.interp(a, A_LINE, v)])
    painter.redraw()
    if png:
        painter.png()


def rebuild_update(a, png):
    fig, lines, marker = build()
    v, m, s = compute(a)
    for line, y in zip(lines, (v, m, s)):
        line.set_ydata(y)
    marker.set_data([a], [np.interp(a, A_LINE, v)])
    fig.canvas.draw()
    if png:
        canvas_png(fig)
    plt.close(fig)


def median_ms(fn, repeat=3):
    times = []
    for _ in range(repeat):
        for a in IMPACTS:
            t0 = time.perf_counter()
            fn(a)
            times.append(time.perf_counter() - t0)
    return 1e3 * statistics.median(times)


def main():
    fig, lines, marker = build()
    state = (fig, lines, marker, FastRedraw(fig))
    compute(20.0)                                        # warm the caches
    rows = []
    for png in (False, True):
        fast = median_ms(lambda a: fast_update(state, a, png))
        slow = median_ms(lambda a: rebuild_update(a, png))
        rows.append((png, fast, slow))
    compute_ms = median_ms(compute)
    print(f"backend: {matplotlib.get_backend()}; {len(IMPACTS)} impact points x 3 repeats")
    print(f"recompute with batlib only:            {compute_ms:7.2f} ms (median)")
    for png, fast, slow in rows:
        what = "render + PNG encode" if png else "canvas render only "
        print(f"{what}: update artists {fast:7.2f} ms, rebuild figure {slow:7.2f} ms, "
              f"ratio {slow / fast:5.1f}x")
    fast, slow = rows[0][1], rows[0][2]
    print(f"goal (canvas render): < 40 ms -> {'met' if fast < 40 else 'NOT met'}; "
          f">= 3x faster than rebuilding -> {'met' if slow / fast >= 3 else 'NOT met'}")


if __name__ == "__main__":
    main()
