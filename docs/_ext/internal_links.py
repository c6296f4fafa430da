"""Check every internal link of the built HTML site: the page it points to exists, and so does its anchor.

Sphinx warns about a :doc:, :ref: or Markdown link whose target it does not
know, but not about a raw ``href`` (a Markdown link to a heading slug, a link in
a docstring, a link inside the theme) nor about an anchor that no page defines.
When the HTML build has finished, this extension parses every written page,
collects its ``id``/``name`` anchors, and warns for each relative link whose
file or ``#anchor`` is missing; ``sphinx-build -W`` (``make docs``) turns each
warning into a failed build. Links with a scheme (``https:``, ``mailto:``) are
outside the site and not followed: the build is offline.
"""

from __future__ import annotations

from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlsplit

from sphinx.util import logging

logger = logging.getLogger(__name__)


class _Page(HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.anchors: set[str] = set()
        self.links: list[str] = []

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        for key in ("id", "name") if tag == "a" else ("id",):
            if attrs.get(key):
                self.anchors.add(attrs[key])
        for key in ("href", "src"):
            if tag in ("a", "link", "img", "script") and attrs.get(key):
                self.links.append(attrs[key])


def broken_links(outdir: Path) -> list[tuple[str, str]]:
    """(page, link) for every relative link of the HTML files under ``outdir`` that does not resolve."""
    pages = {}
    for path in outdir.rglob("*.html"):
        if path.relative_to(outdir).parts[0] in ("_static", "_sources"):  # the theme's templates, not pages
            continue
        page = _Page()
        page.feed(path.read_text(encoding="utf-8"))
        pages[path.resolve()] = page
    broken = []
    for path, page in sorted(pages.items()):
        for link in page.links:
            parts = urlsplit(link)
            if parts.scheme or parts.netloc or link.startswith("//"):
                continue
            target = (path.parent / unquote(parts.path)).resolve() if parts.path else path
            if parts.path.endswith("/"):
                target = target / "index.html"
            if not target.exists():
                broken.append((str(path.relative_to(outdir.resolve())), link))
                continue
            if parts.fragment and target.suffix == ".html":
                anchors = pages[target].anchors if target in pages else set()
                if unquote(parts.fragment) not in anchors:
                    broken.append((str(path.relative_to(outdir.resolve())), link))
    return broken


def _check(app, exception):
    if exception is not None or app.builder.format != "html":
        return
    for page, link in broken_links(Path(app.outdir)):
        logger.warning("broken internal link in %s: %s", page, link, type="internal_links", subtype="broken")


def setup(app):
    app.connect("build-finished", _check)
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
