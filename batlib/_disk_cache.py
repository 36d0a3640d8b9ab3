"""Arrays kept on disk across processes, keyed on every input and on batlib's code.

Off unless the environment variable ``BATLIB_CACHE`` names a folder (``make
test`` and ``make book`` set it to ``_build/batlib-cache``, emptied at the start
of every ``make test``): the notebooks and the tests run in many processes and
several of them solve the same envelope table (:func:`batlib.envelope_table`).

An entry's name is the SHA-256 of its key (pickled: every input, exactly),
of the source of every module of batlib, and of the numpy and scipy versions,
so a changed input, a changed line of the library or another numpy can never
be answered from a stale entry; an unequal pickle of equal inputs can only
miss.  Entries are written to a temporary file and renamed into place, so a
reader sees a whole entry or none.
"""

from __future__ import annotations

import functools
import hashlib
import os
import pickle
import tempfile
from pathlib import Path

import numpy as np

ENV = "BATLIB_CACHE"


@functools.lru_cache(maxsize=1)
def code_digest():
    """SHA-256 of every batlib module's source (sorted by name) and of numpy's and scipy's versions."""
    import scipy

    h = hashlib.sha256(f"numpy {np.__version__} scipy {scipy.__version__}".encode())
    for path in sorted(Path(__file__).parent.glob("*.py")):
        h.update(path.name.encode())
        h.update(path.read_bytes())
    return h.hexdigest()


def _path(kind, key):
    folder = os.environ.get(ENV)
    if not folder:
        return None
    digest = hashlib.sha256(code_digest().encode() + pickle.dumps(key, protocol=4)).hexdigest()
    return Path(folder) / f"{kind}-{digest}.npz"


def load(kind, key):
    """The arrays stored under ``key`` (a dict), or None (no entry, or the cache is off)."""
    path = _path(kind, key)
    if path is None or not path.exists():
        return None
    with np.load(path, allow_pickle=False) as f:
        return {name: f[name] for name in f.files}


def store(kind, key, arrays):
    """Keep ``arrays`` (a dict of numpy arrays) under ``key``; nothing when the cache is off."""
    path = _path(kind, key)
    if path is None:
        return
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            np.savez(f, **arrays)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
