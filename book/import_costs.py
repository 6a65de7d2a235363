"""Leave out one optional import that costs every process of the book build about 1.6 s.

nbformat imports jsonschema, and jsonschema imports ``rfc3987_syntax`` when it is installed (it
comes with nbgrader's dependencies) to check the ``iri`` string format; that module builds 38
Lark parsers the moment it is imported. The book's processes import nbformat (the build and
its notebook workers, Sphinx, the kernels of chapters that ``glue`` values), and none of them
checks an IRI. A ``None`` in ``sys.modules`` makes that import fail, which jsonschema expects
of an uninstalled optional module; it then leaves the ``iri`` format unchecked. Nothing else
changes, and the book's pages are the same.
"""

from __future__ import annotations

import sys

#: the optional modules left out
SKIPPED = ("rfc3987_syntax",)


def skip_unused_optional_imports() -> None:
    """Make ``import rfc3987_syntax`` fail in this process (a no-op once it is imported)."""
    for name in SKIPPED:
        sys.modules.setdefault(name, None)
