"""A pytest plugin for nbval: numbers compared to 1e-6, and each fresh run kept.

**Numbers to a relative 1e-6.**  nbval compares a cell's fresh text outputs
with the stored ones exactly.  Run on another processor, the last digits of
a float move (a BLAS kernel sums in another order): of the glued numbers of
Chapters 2-8, stored on one machine and re-run on another, 39 differed, by
1e-16 to 3e-7 relative; none of them by a digit the text shows.  This plugin
compares every number in a text output (glued values, printed tables, HTML)
to a relative 1e-6 (two numbers both below 1e-12 in size, roundoff, are
equal) and everything else exactly: a shown number that changes in its
fourth or fifth digit still fails, as it must.

**Each fresh run kept.**  nbval runs every code cell of a notebook, top to
bottom in one new kernel, and compares what it prints with the outputs
stored in the notebook.  With ``--nbval-record=DIR`` this plugin also
writes that fresh run out, as a
notebook (the stored notebook's cells with nbval's outputs), to
``DIR/<path of the notebook>``.  ``book/execution_cache.py import DIR``
then hands those notebooks to the book's execution cache, so that
``make test`` runs each notebook once: nbval's run is the one the book
shows, and nbval has compared it with what is committed.

A notebook is written only when every one of its code cells ran (none
skipped) and every cell the book shows (not tagged ``remove-output`` or
``remove-cell``) produced outputs of the same kinds as the stored ones
(streams merged, as nbval compares them and as the book shows them).
nbval reads the kernel's messages directly, so output that the notebook
routes into an output widget (an explorer's picture) arrives as a cell
output; those cells are removed from the page, and any other difference
sends the notebook back to the book's own executor instead.
"""

from __future__ import annotations

import copy
import re
from pathlib import Path

import nbformat
import pytest

try:
    from nbval.plugin import IPyNbCell, coalesce_streams
except ImportError:                      # nbval not installed: nothing to record
    IPyNbCell = None

HIDDEN = {"remove-output", "remove-cell"}
RELATIVE, TINY = 1e-6, 1e-12
_NUMBER = re.compile(r"[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?")


def numbers_agree(fresh, stored, rel=RELATIVE, tiny=TINY):
    """True if two texts are the same but for numbers within ``rel`` of each other.

    The texts must match exactly outside their numbers, and hold the same
    count of numbers; each pair of numbers must agree to ``rel`` relative,
    or both be smaller than ``tiny`` in size.
    """
    if fresh == stored:
        return True
    if _NUMBER.split(fresh) != _NUMBER.split(stored):
        return False
    for a, b in zip(_NUMBER.findall(fresh), _NUMBER.findall(stored)):
        if a == b:
            continue
        x, y = float(a), float(b)
        size = max(abs(x), abs(y))
        if not (abs(x - y) <= rel * size or size < tiny):
            return False
    return True


def _aligned(fresh, stored, sanitize=str):
    """``fresh`` with each text that agrees with ``stored`` to the tolerance replaced by it.

    Texts are compared after ``sanitize`` (nbval's own sanitizers), as nbval
    compares them.
    """
    def agree(a, b):
        return isinstance(a, str) and isinstance(b, str) and numbers_agree(sanitize(a), sanitize(b))

    out = copy.deepcopy(fresh)
    for o, s in zip(out, stored):
        if "text" in o and agree(o["text"], s.get("text")):
            o["text"] = s["text"]
        for key, value in o.get("data", {}).items():
            ref = s.get("data", {}).get(key)
            if agree(value, ref):
                o["data"][key] = ref
    return out


def pytest_addoption(parser):
    parser.getgroup("nbval").addoption(
        "--nbval-record", metavar="DIR", default=None,
        help="write each notebook as nbval ran it to DIR (for the book's execution cache)")


#: The files that take longest (a fresh clone's run, two workers), longest first: handed
#: out first so that the two workers finish together (``make test`` passes
#: ``--no-loadscope-reorder``: xdist would otherwise order the files by their count of
#: tests).  A file not listed follows in collection order; a stale list only costs time.
LONGEST_FIRST = ("notebooks/08_field.ipynb", "notebooks/07_breakage.ipynb", "notebooks/05_stresses.ipynb",
                 "tests/test_field.py", "notebooks/04_loads.ipynb", "tests/test_grip.py",
                 "notebooks/verdict.ipynb", "notebooks/06_flexible.ipynb", "notebooks/03_dynamics.ipynb",
                 "tests/test_breakage.py", "notebooks/02_geometry.ipynb", "tests/test_diagnosis.py")


def pytest_collection_modifyitems(session, config, items):
    rank = {name: i for i, name in enumerate(LONGEST_FIRST)}
    items.sort(key=lambda item: rank.get(item.nodeid.split("::")[0], len(rank)))


def pytest_configure(config):
    if IPyNbCell is None:
        return
    if not getattr(IPyNbCell.compare_outputs, "_numbers_to_tolerance", False):
        exact = IPyNbCell.compare_outputs

        def compare_outputs(self, test, ref, skip_compare=None):
            return exact(self, _aligned(test, ref, self.sanitize), ref, skip_compare)

        compare_outputs._numbers_to_tolerance = True
        IPyNbCell.compare_outputs = compare_outputs
    folder = config.getoption("nbval_record", None)
    if folder:
        config.pluginmanager.register(_Recorder(Path(folder), config.rootpath), "nbval-recorder")


def _kinds(outputs):
    return [(o.get("output_type"), sorted(o.get("data", {})) if "data" in o else o.get("name"))
            for o in outputs]


class _Recorder:
    def __init__(self, folder, root):
        self.folder, self.root = folder, root
        self.cells = {}                  # notebook node id -> {cell_num: outputs or None}

    @pytest.hookimpl(trylast=True)
    def pytest_runtest_teardown(self, item, nextitem):
        if not isinstance(item, IPyNbCell):
            return
        parent = item.parent
        self.cells.setdefault(parent.nodeid, {})[item.cell_num] = item.test_outputs
        if nextitem is None or getattr(nextitem, "parent", None) is not parent:
            self._write(parent, self.cells.pop(parent.nodeid))

    def _write(self, parent, outputs):
        nb = copy.deepcopy(parent.nb)
        code = [c for c in nb.cells if c.cell_type == "code"]
        if len(outputs) != len(code) or any(outputs.get(i) is None for i in range(len(code))):
            return                       # a cell was skipped or never ran: the book executes it
        for i, cell in enumerate(code):
            fresh = [nbformat.from_dict(o) for o in outputs[i]]
            shown = not HIDDEN & set(cell.metadata.get("tags", []))
            if shown and _kinds(fresh) != _kinds(coalesce_streams(copy.deepcopy(cell.outputs))):
                return
            for o in fresh:
                if o.get("output_type") == "execute_result":
                    o["execution_count"] = i + 1
            cell.outputs = fresh
            cell.execution_count = i + 1
        path = Path(str(parent.fspath)).resolve()
        target = self.folder / path.relative_to(self.root)
        target.parent.mkdir(parents=True, exist_ok=True)
        nbformat.write(nb, str(target))
