"""Sphinx configuration of the conjunct documentation site (``make docs``).

The stack: Sphinx with autodoc/autosummary and numpydoc for the API reference
(the docstrings are numpydoc), myst-parser for the Markdown pages (the existing
docs/validation.md, errata.md, cases.md and the guide), sphinx-gallery for the
examples (executed at every build), MathJax for the equations and the PyData
theme. No intersphinx: the build needs no network; links stay inside the site,
and ``_ext/internal_links.py`` checks that every one of them resolves.

The gallery runs at the thesis's settings; ``CONJUNCT_FAST=1`` in the
environment of the build makes every example coarse (what ``make test`` runs).
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "_ext"))

from gallery_figures import FigureScraper  # noqa: E402

import conjunct  # noqa: E402

os.environ.setdefault("MPLBACKEND", "Agg")

project = "conjunct"
author = "conjunct developers"
copyright = "conjunct developers, MIT licence"
release = conjunct.__version__
version = release

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "numpydoc",
    "myst_parser",
    "sphinx_gallery.gen_gallery",
    "internal_links",
]

source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
root_doc = "index"
exclude_patterns = ["_build", "figures", "img", "examples", "**.ipynb_checkpoints", "sg_execution_times.rst"]
templates_path = ["_templates"]
# the thesis's figures and equations are named with the figure/equation numbers of the thesis; Sphinx's own
# numbering would clash with them
numfig = False

# every cross-reference inside the site must resolve: a :func:`conjunct.X` to a name that is not in the API
# reference is a warning, and -W makes it an error; names of other packages (numpy, xarray, matplotlib, the
# standard library) are not linked (no intersphinx: the build is offline)
nitpicky = True
nitpick_ignore_regex = [
    (r"py:.*", r"(numpy|np|xarray|xr|matplotlib|scipy|pathlib|dask|pint|SurfaceTopography)(\..*)?"),
    (r"py:.*", r"(Path|Figure|Dataset|DataArray|ndarray|array|array_like|array-like|callable|optional|default.*)"),
    (r"py:.*", r"(str|int|float|bool|None|dict|list|tuple|sequence|Sequence|Callable|object|iterable|mapping)"),
]

# -- autodoc / autosummary / numpydoc ------------------------------------------------------------------------------
autosummary_generate = True
autosummary_imported_members = True
autodoc_default_options = {"members": True, "member-order": "bysource"}
autodoc_typehints = "none"  # the numpydoc Parameters sections carry the types and units
autodoc_class_signature = "mixed"
numpydoc_show_class_members = False  # members are documented on the class's page by autodoc
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False

# -- myst ----------------------------------------------------------------------------------------------------------
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence", "deflist"]
myst_heading_anchors = 4
myst_dmath_double_inline = True

# -- sphinx-gallery ------------------------------------------------------------------------------------------------
sphinx_gallery_conf = {
    "examples_dirs": "examples",
    "gallery_dirs": "auto_examples",
    "filename_pattern": r"/plot_",
    "within_subsection_order": "FileNameSortKey",
    "image_scrapers": (FigureScraper(), "matplotlib"),  # this order: see gallery_figures.FigureScraper
    "remove_config_comments": True,
    "download_all_examples": False,
    "show_memory": False,
    "default_thumb_file": str(HERE / "img" / "min_film.png"),
    "min_reported_time": 1,
    "abort_on_example_error": True,
    "write_computation_times": False,
    "run_stale_examples": True,  # every build runs every example: the figures are those of the code as it is
}

# -- HTML ----------------------------------------------------------------------------------------------------------
html_theme = "pydata_sphinx_theme"
html_title = f"conjunct {release}"
html_static_path: list[str] = []
html_show_sourcelink = False
html_theme_options = {
    "navigation_with_keys": False,
    "show_toc_level": 2,
    "secondary_sidebar_items": ["page-toc"],
    "footer_start": ["copyright"],
    "footer_end": ["sphinx-version"],
}
html_context = {"default_mode": "light"}
