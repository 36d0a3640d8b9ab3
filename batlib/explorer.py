"""Interactive explorers: ipywidgets controls wired to a matplotlib figure.

The figure is built once.  Its lines and texts are the moving parts: on every
slider move the caller's ``update`` changes their data (``set_ydata`` and
friends), and :class:`FastRedraw` repaints only them over a cached image of
the static parts (axes, ticks, labels, legends), the blitting technique of
matplotlib's animation module, on the Agg canvas.  The result is encoded to
PNG and shown in an ``Output`` widget.  Nothing is rebuilt, so an update
costs one recomputation with :mod:`batlib`, one blit and one PNG encoding;
``benchmarks/bench_slider.py`` measures it against rebuilding the figure.

Widgets need a live kernel: in the static book they are inert, so each
explorer cell in the notebooks is paired with a static figure.
"""

from __future__ import annotations

import io

import numpy as np


class FastRedraw:
    """Repaint a figure's lines and texts over a cached background.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        A figure on an Agg canvas whose axes limits stay fixed.
    artists : list of matplotlib.artist.Artist, optional
        The artists that change.  Default: every line and text of every axes
        (fixed reference lines are cheap to repaint).

    Notes
    -----
    The artists are marked animated, so a plain ``fig.savefig`` would leave
    them out; use :meth:`png` to get the picture.
    """

    def __init__(self, fig, artists=None):
        self.fig = fig
        if artists is None:
            artists = [a for ax in fig.axes for a in (*ax.lines, *ax.texts)]
        self.artists = list(artists)
        for a in self.artists:
            a.set_animated(True)
        fig.canvas.draw()
        self.background = fig.canvas.copy_from_bbox(fig.bbox)

    def redraw(self):
        """Restore the background and draw the moving artists on it."""
        canvas = self.fig.canvas
        canvas.restore_region(self.background)
        for a in self.artists:
            a.axes.draw_artist(a)
        canvas.blit(self.fig.bbox)

    def png(self):
        """The current picture as PNG bytes."""
        return canvas_png(self.fig)


def canvas_png(fig):
    """PNG bytes of what ``fig``'s Agg canvas currently holds (no redraw)."""
    from PIL import Image
    buf = io.BytesIO()
    Image.fromarray(np.asarray(fig.canvas.buffer_rgba())).save(buf, format="png",
                                                              compress_level=1)
    return buf.getvalue()


def live_figure(fig, update, controls):
    """Return a widget box that re-renders ``fig`` whenever a control changes.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure, already built with the artists ``update`` modifies; its
        axes limits must stay fixed.
    update : callable
        Called as ``update(**values)`` with the controls' current values
        (keyword per control name); it must update ``fig``'s lines and
        texts in place.
    controls : dict of str to ipywidgets.ValueWidget
        The controls (sliders, dropdowns), by keyword name.

    Returns
    -------
    ipywidgets.VBox
        The controls above an ``Output`` holding the rendered figure.
    """
    import ipywidgets as widgets
    import matplotlib.pyplot as plt
    from IPython.display import Image, display
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    plt.close(fig)                  # the inline backend must not show it a second time
    FigureCanvasAgg(fig)            # then draw on Agg, whatever the notebook backend is
    painter = FastRedraw(fig)
    out = widgets.Output()

    def redraw(*_):
        update(**{name: c.value for name, c in controls.items()})
        painter.redraw()
        with out:
            out.clear_output(wait=True)
            display(Image(data=painter.png()))

    for c in controls.values():
        c.observe(redraw, names="value")
    redraw()
    return widgets.VBox([widgets.HBox(list(controls.values())), out])
