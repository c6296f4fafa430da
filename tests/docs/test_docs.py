"""The documentation cannot rot: the API reference covers the public contract, and the gallery and the
getting-started page run.

Building the whole site (``make docs``) takes minutes, so these checks work on its sources: the autosummary
entries of docs/api.rst against ``conjunct.__all__``, each gallery script run at coarse settings
(``CONJUNCT_FAST=1``, as a user would run it), and the Python cells of docs/getting-started.md run in order.
"""

from __future__ import annotations

import importlib.util
import re
import runpy
import warnings
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402

import conjunct  # noqa: E402

DOCS = Path(__file__).resolve().parents[2] / "docs"
EXAMPLES = sorted((DOCS / "examples").glob("plot_*.py"))


def _gallery_figures():
    spec = importlib.util.spec_from_file_location("gallery_figures", DOCS / "_ext" / "gallery_figures.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def autosummary_entries(text: str) -> set[str]:
    """The fully qualified names listed under the ``.. autosummary::`` directives of an reST text."""
    entries, inside, module = set(), False, ""
    for line in text.splitlines():
        if line.startswith(".. currentmodule::"):
            module, inside = line.split("::", 1)[1].strip(), False
        elif line.strip().startswith(".. autosummary::"):
            inside = True
        elif inside and line.strip() and not line.startswith(" "):
            inside = False
        elif inside and line.strip() and not line.strip().startswith(":"):
            entries.add(f"{module}.{line.strip()}" if module else line.strip())
    return entries


def test_autosummary_parser_reads_entries_and_stops_at_the_next_section():
    # the parser behind the API check: options and blank lines skipped, a heading ends a directive, names are
    # qualified by the current module
    text = (".. currentmodule:: conjunct\n\n.. autosummary::\n   :toctree: generated\n\n   run_case\n   Lubricant\n"
            "\nNext\n----\n\n   not_an_entry\n\n.. currentmodule:: conjunct.sweeps\n\n.. autosummary::\n\n   run_sweep\n")
    assert autosummary_entries(text) == {"conjunct.run_case", "conjunct.Lubricant", "conjunct.sweeps.run_sweep"}


def test_api_reference_documents_every_public_name():
    # a name added to conjunct.__all__ (the public contract of DESIGN.md) must get an entry in docs/api.rst, and
    # an entry of the conjunct namespace must name a public object: fails when the two lists drift apart
    text = (DOCS / "api.rst").read_text(encoding="utf-8")
    entries = {e.removeprefix("conjunct.") for e in autosummary_entries(text) if e.count(".") == 1}
    public = set(conjunct.__all__) - {"__version__"}
    assert not public - entries, f"public names missing from docs/api.rst: {sorted(public - entries)}"
    assert not entries - public, f"docs/api.rst lists names that are not in conjunct.__all__: {sorted(entries - public)}"
    assert "conjunct.__version__" in text  # the one public value, documented in the text


def test_every_thesis_chapter_has_a_gallery_example():
    # the gallery reproduces one study per chapter the package covers (chapters 2-4, 6-9)
    chapters = {re.match(r"plot_ch(\d+)_", p.name).group(1) for p in EXAMPLES}
    assert {"2", "3", "4", "6", "7", "8", "9"} <= chapters, sorted(chapters)


@pytest.mark.slow
@pytest.mark.parametrize("script", EXAMPLES, ids=[p.stem for p in EXAMPLES])
def test_gallery_example_runs_at_coarse_settings(script, tmp_path, monkeypatch):
    # each example as a user copies it, at the coarse settings of CONJUNCT_FAST=1: fails when an example no
    # longer runs against the package, or draws no figure (the gallery page would be empty)
    monkeypatch.setenv("CONJUNCT_FAST", "1")
    monkeypatch.chdir(tmp_path)
    plt.close("all")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)  # unconverged steps of a coarse grid are flagged, not errors
            namespace = runpy.run_path(str(script), run_name="__main__")
        drawn = len(plt.get_fignums()) + len(_gallery_figures().unmanaged_figures(namespace))
    finally:
        plt.close("all")
    assert drawn >= 1, f"{script.name} drew no figure"


def python_cells(markdown: str) -> list[str]:
    """The fenced ```python blocks of a Markdown page, in order."""
    return re.findall(r"^```python\n(.*?)^```", markdown, flags=re.S | re.M)


@pytest.mark.slow
def test_getting_started_cells_run_in_order(tmp_path, monkeypatch):
    # the getting-started page is a notebook in Markdown: its cells, run in one namespace in order, must work
    # against the package (a renamed function, variable or key fails here)
    cells = python_cells((DOCS / "getting-started.md").read_text(encoding="utf-8"))
    assert len(cells) >= 5
    monkeypatch.chdir(tmp_path)
    namespace: dict = {}
    try:
        for cell in cells:
            exec(compile(cell, "getting-started.md", "exec"), namespace)
    finally:
        plt.close("all")
    assert (tmp_path / "results" / "first-run" / "cycle.nc").exists()
    assert namespace["speeds"].sizes["engine.speed"] == 3
