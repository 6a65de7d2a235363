"""Front-end files shipped inside the package, so that the pages it writes work offline and from a wheel.

``vendor/mathjax/``: MathJax 3's TeX-to-CommonHTML component and its fonts, at the version pinned
in the repository's ``package-lock.json`` (refreshed by ``scripts/vendor_mathjax.sh``). The online
book, the exercise sheets and the feedback pages load it from there; nothing comes from a CDN.
The 3D page's sources and bundle are in ``web/`` (:mod:`mfm_sym.webview`).
"""

from __future__ import annotations

from pathlib import Path

__all__ = ["VENDOR", "MATHJAX", "mathjax_folder"]

#: the folder of vendored front-end files (copied whole into the book's ``_static/``)
VENDOR = Path(__file__).resolve().parent / "vendor"
#: the vendored MathJax folder (holds ``tex-chtml-full.js``)
MATHJAX = VENDOR / "mathjax"


def mathjax_folder() -> Path | None:
    """The vendored MathJax folder, or None when its files are missing (a broken install)."""
    return MATHJAX if (MATHJAX / "tex-chtml-full.js").is_file() else None
