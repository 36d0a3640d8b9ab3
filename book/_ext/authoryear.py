"""A pybtex style whose bibliography labels are author-year, to match the citations.

Registered as ``authoryear`` for sphinxcontrib-bibtex (``bibtex_default_style``).
"""

from pybtex.plugin import register_plugin
from pybtex.style.formatting.plain import Style as PlainStyle
from pybtex.style.labels import BaseLabelStyle


def _names(entry):
    people = entry.persons.get("author") or entry.persons.get("editor") or []
    last = [" ".join(p.last_names).replace("{", "").replace("}", "") for p in people]
    if not last:
        return entry.fields.get("key", "Anon.")
    if len(last) == 1:
        return last[0]
    if len(last) == 2:
        return f"{last[0]} and {last[1]}"
    return f"{last[0]} et al."


class AuthorYearLabelStyle(BaseLabelStyle):
    def format_labels(self, sorted_entries):
        for entry in sorted_entries:
            yield f"{_names(entry)}, {entry.fields.get('year', 'n.d.')}"


class AuthorYearStyle(PlainStyle):
    default_label_style = AuthorYearLabelStyle

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        # pybtex binds the sorting plugin's sort() per instance; replace it
        self.sort = self._sort_by_label

    @staticmethod
    def _sort_by_label(entries):
        """Alphabetical by the label's author part (institutions included), then year."""
        return sorted(entries, key=lambda e: (_names(e).lower(), e.fields.get("year", "")))


register_plugin("pybtex.style.formatting", "authoryear", AuthorYearStyle)


def setup(app):
    return {"parallel_read_safe": True, "parallel_write_safe": True}
