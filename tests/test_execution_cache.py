"""The book's execution cache re-executes what changed, and only that.

``make book`` uses Jupyter Book's execution cache (jupyter-cache, matched
the way myst-nb matches it: ``match_cache_notebook``), and
``book/execution_cache.py`` empties it whenever the library changes.  These
tests run that matching on the book's own notebooks in a scratch cache, and
the library key on a scratch copy of the package, without building the book.
"""

import copy
import importlib.util
import shutil
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parent.parent
spec = importlib.util.spec_from_file_location("execution_cache", ROOT / "book" / "execution_cache.py")
execution_cache = importlib.util.module_from_spec(spec)
spec.loader.exec_module(execution_cache)


@pytest.fixture(scope="module")
def cached(tmp_path_factory):
    """A scratch cache holding every notebook of the book with its stored outputs."""
    from jupyter_cache import get_cache
    from jupyter_cache.base import CacheBundleIn
    cache = get_cache(str(tmp_path_factory.mktemp("cache")))
    books = execution_cache.book_notebooks()
    for path in books:
        nb = nbformat.read(str(path), as_version=4)
        cache.cache_notebook_bundle(CacheBundleIn(nb, str(path)), check_validity=False)
    return cache, {p: nbformat.read(str(p), as_version=4) for p in books}


def _matches(cache, nb):
    try:
        cache.match_cache_notebook(nb)
        return True
    except KeyError:
        return False


def test_every_chapter_of_the_book_is_a_notebook_in_the_cache(cached):
    cache, books = cached
    assert len(books) >= 10
    assert all(_matches(cache, nb) for nb in books.values())


def test_a_changed_code_cell_re_executes_that_notebook_alone(cached):
    cache, books = cached
    touched = ROOT / "notebooks" / "02_geometry.ipynb"
    changed = dict(books)
    changed[touched] = copy.deepcopy(books[touched])
    cell = next(c for c in changed[touched].cells if c.cell_type == "code")
    cell.source += "\n# one changed line"
    executes = [p for p, nb in changed.items() if not _matches(cache, nb)]
    assert executes == [touched]


def test_a_changed_sentence_re_executes_nothing(cached):
    cache, books = cached
    nb = copy.deepcopy(books[ROOT / "notebooks" / "03_dynamics.ipynb"])
    cell = next(c for c in nb.cells if c.cell_type == "markdown")
    cell.source += "\n\nOne more sentence."
    assert _matches(cache, nb)


def _scratch_library(tmp_path):
    for name in execution_cache.KEYED:
        src = ROOT / name
        if src.is_dir():
            shutil.copytree(src, tmp_path / name, ignore=shutil.ignore_patterns("__pycache__"))
        else:
            shutil.copy(src, tmp_path / name)
    return tmp_path


def test_a_change_to_batlib_empties_the_cache_and_nothing_else_does(tmp_path):
    root = _scratch_library(tmp_path)
    cache, doctrees = root / "_build" / ".jupyter_cache", root / "_build" / ".doctrees"
    assert execution_cache.check(root)                      # a new tree: no key yet
    (cache / "executed").mkdir()
    doctrees.mkdir(parents=True)
    assert not execution_cache.check(root)                  # nothing changed: kept
    assert (cache / "executed").exists() and doctrees.exists()
    module = root / "batlib" / "ball.py"
    module.write_text(module.read_text() + "\n# a change to the physics\n")
    assert execution_cache.check(root)                      # batlib changed: emptied
    assert not (cache / "executed").exists() and not doctrees.exists()
    assert not execution_cache.check(root)


def test_the_library_key_sees_data_files_and_the_pinned_environment(tmp_path):
    root = _scratch_library(tmp_path)
    key = execution_cache.library_key(root)
    data = next((root / "batlib" / "data").iterdir())
    data.write_bytes(data.read_bytes() + b"\n")
    assert execution_cache.library_key(root) != key
    key = execution_cache.library_key(root)
    env = root / "environment.txt"
    env.write_text(env.read_text() + "\n")
    assert execution_cache.library_key(root) != key


def test_status_says_every_notebook_executes_after_a_change_to_batlib(tmp_path):
    """status() reads the cache as the next build will: every notebook cached after they are
    put in under the library's key; none after a change to batlib (check empties the cache)."""
    from jupyter_cache import get_cache
    from jupyter_cache.base import CacheBundleIn
    root = _scratch_library(tmp_path)
    shutil.copy(ROOT / "_toc.yml", root / "_toc.yml")
    books = execution_cache.book_notebooks()
    for path in books:
        (root / path.relative_to(ROOT)).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(path, root / path.relative_to(ROOT))
    assert execution_cache.library_changed(root) and execution_cache.check(root)
    cache = get_cache(str(root / "_build" / ".jupyter_cache"))
    for path in books:
        nb = nbformat.read(str(path), as_version=4)
        cache.cache_notebook_bundle(CacheBundleIn(nb, str(root / path.relative_to(ROOT))),
                                    check_validity=False)
    assert not execution_cache.library_changed(root)
    assert set(execution_cache.status(root).values()) == {True}
    module = root / "batlib" / "ball.py"
    module.write_text(module.read_text() + "\n# a change to the physics\n")
    assert execution_cache.library_changed(root)
    status = execution_cache.status(root)
    assert len(status) == len(books) and set(status.values()) == {False}
