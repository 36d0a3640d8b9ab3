"""The exercises of the teacher's edition (``make book``; these tests run under ``make test``).

Every exercise is a sphinx-exercise ``exercise`` directive labelled ``ex-C-K``
(Chapter C's K-th, ``book/_ext/exercises.py``), its solution a ``solution``
directive tied to it.  The teacher's edition shows every exercise with its
solution, and the instructors' page links them all.  The student edition's
checks are in ``test_student.py``; they share :data:`SOURCES`.
"""

import re
from pathlib import Path

import nbformat
import pytest
from pages import page_param

pytestmark = pytest.mark.book          # reads the built book: make test runs it after building it

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = ROOT / "notebooks"

EXERCISE = re.compile(r"^:::\{exercise\} (.+)\n:label: (ex-(\d+)-(\d+))\n", re.M)
SOLUTION = re.compile(r"^:::\{solution\} (ex-\d+-\d+)\n(?::[a-z]+:[^\n]*\n)*\n(.*?)^:::[ \t]*$", re.M | re.S)
EXERCISE_BLOCK = re.compile(r"^:::\{exercise\}.*?^:::[ \t]*$", re.M | re.S)
SCAFFOLD = re.compile(r"```.*?```|\$\$.*?\$\$|\$[^$]*\$|\{[a-z:]+\}`[^`]*`|`[^`]*`", re.S)


def exercises_in_sources():
    """{chapter page: [(label, title, prose)]} from the teacher's notebooks, in page order.

    ``prose`` is the longest run of plain words in the exercise's solution, with
    maths, code and roles taken out, that the book's text outside the solutions
    does not also hold: a phrase that must be on the teacher's page and on no
    student page (None for a solution that is nearly all maths).
    """
    markdown = {path: "\n".join(c.source for c in nbformat.read(path, as_version=4).cells
                                if c.cell_type == "markdown")
                for path in sorted(NOTEBOOKS.glob("*.ipynb"))}
    elsewhere = " ".join(" ".join(SOLUTION.sub(" ", md).split()) for md in markdown.values())
    elsewhere += " ".join(" ".join(p.read_text().split()) for p in (ROOT / "book").glob("*.md"))
    found = {}
    for path, md in markdown.items():
        solutions = {label: body for label, body in SOLUTION.findall(md)}
        entries = []
        for title, label, chapter, k in EXERCISE.findall(md):
            plain = SCAFFOLD.sub(" | ", solutions[label])
            runs = [" ".join(r.split()).strip(" ,-") for r in re.split(r"[^A-Za-z ,\n-]+", plain)]
            runs = sorted((r for r in runs if len(r) >= 15 and r not in elsewhere), key=len)
            entries.append((label, title, runs[-1] if runs else None))
        if entries:
            found[f"notebooks/{path.stem}.html"] = entries
    return found


SOURCES = exercises_in_sources()


def test_the_sources_hold_29_exercises_each_with_its_solution():
    """29 exercises in the chapters, labelled ex-C-K in order, each with one solution tied to it."""
    total, without_prose = 0, []
    for page, entries in SOURCES.items():
        chapter = int(re.search(r"/(\d+)_", page).group(1))
        assert [label for label, _, _ in entries] == [f"ex-{chapter}-{k}" for k in range(1, len(entries) + 1)]
        without_prose += [label for label, _, prose in entries if prose is None]
        total += len(entries)
    assert total == 29
    assert without_prose == []          # every solution has a phrase of its own to find on the page


def _exercises_on(page):
    """[(id, title text, solution title text or None)] for each exercise on the open page, in order.

    Titles with straight apostrophes, as written (Sphinx prints curly ones).
    """
    return page.evaluate("""() => {
        const title = e => e.querySelector('.admonition-title').textContent
            .replace(/\\s+/g, ' ').replace(/\u2019/g, "'").trim();
        return Array.from(document.querySelectorAll('div.exercise')).map(ex => {
            const sol = Array.from(document.querySelectorAll('div.solution')).find(s =>
                s.querySelector('.admonition-title a[href="#' + ex.id + '"]'));
            return [ex.id, title(ex), sol ? title(sol) : null];
        }); }""")


def _text(page):
    return " ".join(page.evaluate("document.querySelector('main').innerText").split())


# Each page's check runs beside test_browser's checks of the same page and reads
# the page they loaded (``page_param``, the ``loaded`` fixture in conftest.py).
@pytest.mark.parametrize("path", [page_param(path) for path in SOURCES], scope="session")
def test_teacher_edition_every_exercise_has_its_solution(loaded, path):
    """On the teacher's page each exercise reads 'Exercise C.K (title)' in order and has its solution, whose text is there."""
    page, _ = loaded
    found = _exercises_on(page)
    text = _text(page)
    # the folded solutions' text is in the page (innerText skips hidden text: read textContent)
    content = " ".join(page.evaluate("document.querySelector('main').textContent").split())
    expected = SOURCES[path]
    assert [f[0] for f in found] == [label for label, _, _ in expected]
    for (label, title, prose), (_, shown, solution) in zip(expected, found):
        number = label.removeprefix("ex-").replace("-", ".")
        assert shown == f"Exercise {number} ({title})", shown
        assert solution == f"Solution to Exercise {number} ({title})", f"{label}: solution {solution!r}"
        assert prose is None or prose in content, f"{label}: its solution's text is not on the page"
    assert "Solution to Exercise" in text


@pytest.mark.parametrize("path", [page_param("book/instructors.html")], scope="session")
def test_instructors_page_links_every_exercise(loaded, path):
    """The instructors' table links each of the 29 exercises, by label, to its page, named as it is numbered."""
    page, _ = loaded
    links = page.evaluate("""() => Array.from(document.querySelectorAll('#tab-instructors-exercises tbody a'))
        .map(a => [a.getAttribute('href'), a.textContent.trim().replace(/\u2019/g, "'")])""")
    expected = [(f"../{path}#{label}", f"Exercise {label[3:].replace('-', '.')} ({title})")
                for path, entries in SOURCES.items() for label, title, _ in entries]
    assert [tuple(link) for link in links] == expected
