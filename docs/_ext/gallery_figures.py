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

__all__ = ["all_figures", "unmanaged_figures", "FigureScraper"]

#: per example file, the figures already drawn (module level: the scraper sits in Sphinx's configuration,
#: which is pickled with the environment, and a WeakSet does not pickle)
_DRAWN: dict[str, weakref.WeakSet] = {}


def all_figures(namespace: dict) -> list[Figure]:
    """Figures in ``namespace`` (and one level down in dicts, lists, tuples), in order, each once."""
    found, seen = [], set()

    def add(value):
        if isinstance(value, Figure) and id(value) not in seen:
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


def unmanaged_figures(namespace: dict) -> list[Figure]:
    """The figures of `all_figures` that pyplot does not manage (made with `matplotlib.figure.Figure`)."""
    return [f for f in all_figures(namespace) if f.canvas.manager is None]


class FigureScraper:
    """A sphinx-gallery image scraper for the unmanaged figures of an example (each one drawn once).

    It must come before sphinx-gallery's matplotlib scraper: that one closes the pyplot figures it draws,
    after which they look unmanaged; this one marks every pyplot figure it sees as drawn.
    """

    def __repr__(self):  # sphinx-gallery keys its cache on the repr of the configuration
        return "FigureScraper()"

    def __call__(self, block, block_vars, gallery_conf):
        from sphinx_gallery.scrapers import figure_rst

        done = _DRAWN.setdefault(block_vars["src_file"], weakref.WeakSet())
        new = []
        for fig in all_figures(block_vars["example_globals"]):
            if fig.canvas.manager is not None:
                done.add(fig)  # pyplot's: the matplotlib scraper draws it
            elif fig not in done:
                new.append(fig)
        paths = []
        for fig, path in zip(new, block_vars["image_path_iterator"]):
            done.add(fig)
            fig.savefig(path, dpi=90)
            paths.append(path)
        return figure_rst(paths, gallery_conf["src_dir"])
