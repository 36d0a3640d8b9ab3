"""The book's execution cache, keyed on the library's code as well as the notebooks.

Jupyter Book keeps executed notebooks in ``_build/.jupyter_cache``
(jupyter-cache), matched to a notebook by a hash of its code cells and its
kernel: a notebook whose code has not changed is not executed again.  That
hash does not see :mod:`batlib`, whose code computes every number a chapter
shows.  This script adds what it cannot see:

``check``
    The cache key is a hash of every file of the package ``batlib``, of
    ``environment.txt`` and of ``pyproject.toml``.  When it differs from the
    key the cache was filled under, the cache and Sphinx's saved environment
    (``_build/.doctrees``) are removed, so the next build executes and reads
    every notebook again.  ``make book`` and ``make test`` call it first.
``import DIR``
    Puts the notebooks that nbval ran in ``make test`` (written to ``DIR``
    by ``tests/nbval_extras.py``) into the cache, so the book shows that run
    rather than executing every notebook a second time.
``status``
    Prints, for each notebook of the book, whether a build would take it
    from the cache or execute it (every one, if the library changed).

Run as ``python book/execution_cache.py check|import DIR|status``.
"""

from __future__ import annotations

import hashlib
import shutil
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
KEYED = ("batlib", "environment.txt", "pyproject.toml")


def library_key(root=ROOT):
    """The hash of every file the notebooks' results depend on besides their own code."""
    digest = hashlib.sha256()
    for name in KEYED:
        path = root / name
        files = sorted(p for p in path.rglob("*") if p.is_file()) if path.is_dir() else [path]
        for f in files:
            if "__pycache__" in f.parts or f.suffix == ".pyc":
                continue
            digest.update(str(f.relative_to(root)).encode())
            digest.update(f.read_bytes())
    return digest.hexdigest()


def _kept_key(root):
    """The library key the cache was filled under, or None."""
    key_file = root / "_build" / ".jupyter_cache" / "batlib.key"
    return key_file.read_text().strip() if key_file.exists() else None


def library_changed(root=ROOT):
    """True if the library's key differs from the one the cache was filled under (or none is kept)."""
    return library_key(root) != _kept_key(root)


def check(root=ROOT):
    """Empty the cache and Sphinx's environment if the library changed; return True if so."""
    cache = root / "_build" / ".jupyter_cache"
    key_file = cache / "batlib.key"
    key = library_key(root)
    if key == _kept_key(root):
        return False
    for path in (cache, root / "_build" / ".doctrees"):
        shutil.rmtree(path, ignore_errors=True)
    cache.mkdir(parents=True, exist_ok=True)
    key_file.write_text(key + "\n")
    return True


def _cache(root=ROOT):
    from jupyter_cache import get_cache
    return get_cache(str(root / "_build" / ".jupyter_cache"))


def book_notebooks(root=ROOT):
    """The notebooks of the book's table of contents, as paths."""
    import yaml
    toc = yaml.safe_load((root / "_toc.yml").read_text())
    files = [ch["file"] for part in toc["parts"] for ch in part["chapters"]]
    return [root / f"{f}.ipynb" for f in files if (root / f"{f}.ipynb").exists()]


def import_executed(folder, root=ROOT):
    """Cache every notebook nbval ran (``folder``/<path>); return the paths cached."""
    import nbformat
    from jupyter_cache.base import CacheBundleIn
    cache, done = _cache(root), []
    for source in book_notebooks(root):
        ran = Path(folder) / source.relative_to(root)
        if not ran.exists():
            continue
        nb = nbformat.read(str(ran), as_version=4)
        record = cache.add_nb_to_project(str(source))
        cache.cache_notebook_bundle(CacheBundleIn(nb, record.uri, data={"source": "nbval"}),
                                    check_validity=False, overwrite=True)
        done.append(source)
    return done


def status(root=ROOT):
    """``{notebook path: True if a build takes it from the cache}``: none is, if the library
    changed (the build's ``check`` will empty the cache first)."""
    import nbformat
    if library_changed(root):
        return {source: False for source in book_notebooks(root)}
    cache, out = _cache(root), {}
    for source in book_notebooks(root):
        try:
            cache.match_cache_notebook(nbformat.read(str(source), as_version=4))
            out[source] = True
        except KeyError:
            out[source] = False
    return out


def main(argv):
    if argv[:1] == ["check"]:
        print("execution cache: library changed, emptied" if check() else
              "execution cache: library unchanged, kept")
    elif argv[:1] == ["import"] and len(argv) == 2:
        done = import_executed(argv[1])
        print(f"execution cache: {len(done)} notebooks from nbval's run: "
              + ", ".join(p.stem for p in done))
    elif argv[:1] == ["status"]:
        for path, cached in status().items():
            print(f"{'cached  ' if cached else 'execute '} {path.relative_to(ROOT)}")
    else:
        sys.exit("usage: python book/execution_cache.py check | import DIR | status")


if __name__ == "__main__":
    main(sys.argv[1:])
