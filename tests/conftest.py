"""Shared fixtures."""

from pathlib import Path

import pytest

import batlib

ROOT = Path(__file__).resolve().parent.parent
HTML = ROOT / "_build" / "html"
STUDENT_HTML = ROOT / "_build" / "student" / "html"


@pytest.fixture(scope="session")
def browser():
    """Headless Chromium (book/headless.py), one for all the browser tests of a run (each test opens its own pages)."""
    from headless import chromium
    with chromium() as b:
        yield b


def _served(folder, absent):
    """Serve a built edition on a loopback port (book/headless.py); ``absent()`` fails or skips without it."""
    from headless import serve
    if not (folder / "index.html").exists():
        absent()
    with serve(folder) as url:
        yield url


@pytest.fixture(scope="session")
def book_url():
    """The built book (``make book``), served on a loopback port."""
    yield from _served(HTML, lambda: pytest.fail("the book is not built: run `make book` first (make test does)"))


@pytest.fixture(scope="session")
def student_url():
    """The student edition (``make student``), served on a loopback port; its tests skip without it."""
    yield from _served(STUDENT_HTML, lambda: pytest.skip("no student edition built: run `make student`"))


@pytest.fixture(scope="session")
def loaded(browser, book_url, path):
    """The book page ``path`` at 1280 x 900, loaded: every image in, every equation typeset; (page, errors so far).

    One load serves every check that reads the page (``test_browser``'s render
    and table checks, ``test_exercises``' exercise check): the modules
    parametrize ``path`` at session scope (:func:`pages.page_param`), so that
    pytest runs a page's tests one after another, and this fixture keeps that
    one page open for them, closing it when the next page is asked for.  The
    checks only read it.  ``errors`` collects the page's console errors, page
    errors, failed and outside requests and HTTP errors for as long as it is
    open (:func:`pages.open_page`).
    """
    from pages import load_page
    errors = []
    page = load_page(browser, f"{book_url}/{path}", errors)
    yield page, errors
    page.close()


@pytest.fixture(params=batlib.PROFILES)
def profile_name(request):
    return request.param
