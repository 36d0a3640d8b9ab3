"""Interactive explorers: ipywidgets controls wired to a matplotlib figure.

The figure is built once; on every slider move only its artists are updated
(``line.set_ydata`` and friends, in the caller's ``update`` function) and the
figure is redrawn into an ``Output`` widget.  Nothing is rebuilt, so an update
costs one recomputation with :mod:`batlib` and one render.

Widgets need a live kernel: in the static book they are inert, so each
explorer cell in the notebooks is paired with a static figure.
"""

from __future__ import annotations


def live_figure(fig, update, controls):
    """Return a widget box that re-renders ``fig`` whenever a control changes.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure, already built with the artists ``update`` modifies.
    update : callable
        Called as ``update(**values)`` with the controls' current values
        (keyword per control name); it must update ``fig``'s artists in place.
    controls : dict of str to ipywidgets.ValueWidget
        The controls (sliders, dropdowns), by keyword name.

    Returns
    -------
    ipywidgets.VBox
        The controls above an ``Output`` holding the rendered figure.
    """
    import ipywidgets as widgets
    import matplotlib.pyplot as plt
    from IPython.display import display

    out = widgets.Output()

    def redraw(*_):
        update(**{name: c.value for name, c in controls.items()})
        with out:
            out.clear_output(wait=True)
            display(fig)

    for c in controls.values():
        c.observe(redraw, names="value")
    plt.close(fig)          # the inline backend must not show it a second time
    redraw()
    return widgets.VBox([widgets.HBox(list(controls.values())), out])
