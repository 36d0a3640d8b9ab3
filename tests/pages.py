"""Book pages in headless Chromium for the browser tests: opened with a log of what went wrong on them, and shared.

A page that several checks read (``test_browser``'s render and table checks,
``test_exercises``' checks of its exercises) is loaded once, by the
``loaded`` fixture (``conftest.py``), for every test parametrized by
:func:`page_param`.
"""

from pathlib import Path

import pytest


def page_param(path):
    """``path`` (a page of the built book) as a parameter of the tests that read it, in its xdist group.

    Parametrize with ``scope="session"``: pytest then runs all the tests of one
    page one after another (the ``loaded`` fixture loads it once for them),
    and ``--dist loadgroup`` keeps them on one worker.
    """
    return pytest.param(path, marks=pytest.mark.xdist_group(Path(path).stem))


def open_page(browser, url, errors):
    """Open ``url`` in a new 1280 x 900 page of ``browser`` and wait until the network is idle; returns the page.

    ``errors`` collects, for as long as the page is open, its console errors,
    page errors, failed requests, HTTP errors and any request that leaves the
    loopback.
    """
    page = browser.new_page(viewport={"width": 1280, "height": 900})
    page.on("console", lambda m: errors.append(f"console: {m.text}") if m.type == "error" else None)
    page.on("pageerror", lambda e: errors.append(f"page error: {e}"))
    page.on("requestfailed", lambda r: errors.append(f"request failed: {r.url}"))
    page.on("response", lambda r: errors.append(f"HTTP {r.status}: {r.url}") if r.status >= 400 else None)
    page.on("request", lambda r: errors.append(f"outside request: {r.url}")
            if not r.url.startswith(("http://127.0.0.1", "data:", "blob:")) else None)
    page.goto(url)
    page.wait_for_load_state("networkidle")
    return page


def load_page(browser, url, errors):
    """:func:`open_page`, then scrolled through so that lazy images load, every image in and every equation typeset."""
    page = open_page(browser, url, errors)
    page.evaluate("window.scrollTo(0, document.body.scrollHeight)")     # lazy images load too
    page.wait_for_function("Array.from(document.images).every(i => i.complete)", timeout=20000)
    if page.evaluate("!!document.querySelector('script[src*=\"mathjax\"]')"):
        page.wait_for_function("window.MathJax && MathJax.startup && MathJax.startup.promise",
                               timeout=20000)
        page.evaluate("MathJax.startup.promise")
    return page
