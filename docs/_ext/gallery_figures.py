"""Find the figures a gallery example made, for sphinx-gallery and for the test of the examples.

conjunct's plotting functions return `matplotlib.figure.Figure` objects made
without pyplot (nothing is left open in a long session), which sphinx-gallery's
own matplotlib scraper does not see: it looks only at pyplot's figure manager.
`FigureScraper` finds them among the example's variables instead (alone, or as
values of a dict or items of a list/tuple, in the order they were made), so an
example shows a figure the way a Jupyter cell does: by keeping it in a variable.
Figures that pyplot manages are left to the matplotlib scraper.
"""

from __future__ import annotations

import weakref

from matplotlib.figure import Figure

__all__ = ["unmanaged_figures", "FigureScraper"]

#: per example file, the figures already drawn (module level: the scraper sits in Sphinx's configuration,
#: which is pickled with the environment, and a WeakSet does not pickle)
_DRAWN: dict[str, weakref.WeakSet] = {}


def unmanaged_figures(namespace: dict) -> list[Figure]:
    """Figures in ``namespace`` (and one level down in dicts, lists, tuples) that pyplot does not manage."""
    found, seen = [], set()

    def add(value):
        if isinstance(value, Figure) and value.canvas.manager is None and id(value) not in seen:
            seen.add(id(value))
            found.append(value)

    for name, value in list(namespace.items()):
        if name.startswith("__"):
            continue
        add(value)
        if isinstance(value, dict):
            for item in value.values():
                add(item)
        elif isinstance(value, (list, tuple)):
            for item in value:
                add(item)
    return found


class FigureScraper:
    """A sphinx-gallery image scraper for the unmanaged figures of an example (each one drawn once)."""

    def __repr__(self):  # sphinx-gallery keys its cache on the repr of the configuration
        return "FigureScraper()"

    def __call__(self, block, block_vars, gallery_conf):
        from sphinx_gallery.scrapers import figure_rst

        done = _DRAWN.setdefault(block_vars["src_file"], weakref.WeakSet())
        paths = []
        for fig, path in zip((f for f in unmanaged_figures(block_vars["example_globals"]) if f not in done),
                             block_vars["image_path_iterator"]):
            done.add(fig)
            fig.savefig(path, dpi=90)
            paths.append(path)
        return figure_rst(paths, gallery_conf["src_dir"])
