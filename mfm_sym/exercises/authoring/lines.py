"""Line numbers of tables and keys in TOML text (``tomllib`` keeps none), for error messages.

Paths are tuples such as ``("part", 2, "wrong", 1, "feedback")``: entries of arrays of tables
are counted from 1, also when nested (``[[part.wrong]]`` belongs to the last ``[[part]]``).
:meth:`LineIndex.find` falls back to the enclosing key or table.
"""

from __future__ import annotations

import re

__all__ = ["LineIndex"]

_HEADER = re.compile(r"^\s*(\[\[?)\s*([A-Za-z0-9_.\-\s\"']+?)\s*\]\]?\s*(#.*)?$")
_KEY = re.compile(r"^\s*((?:[A-Za-z0-9_\-]+|\"[^\"]*\")(?:\s*\.\s*(?:[A-Za-z0-9_\-]+|\"[^\"]*\"))*)\s*=")


class LineIndex:
    """Where each table header and key of a TOML text is (1-based line numbers)."""

    def __init__(self, text: str):
        self.lines: dict[tuple, int] = {}
        counts: dict[tuple, int] = {}
        prefix: tuple = ()
        depth = 0
        in_string: str | None = None
        for number, raw in enumerate(text.splitlines(), 1):
            if in_string:  # inside a multi-line string: only look for its end
                if raw.count(in_string) % 2 == 1:
                    in_string = None
                continue
            code = _without_strings(raw)
            if depth == 0:
                header = _HEADER.match(raw)
                if header:
                    names = [p.strip().strip("\"'") for p in header.group(2).split(".")]
                    prefix = self._resolve(names, header.group(1) == "[[", counts)
                    self.lines.setdefault(prefix, number)
                    continue
                key = _KEY.match(raw)
                if key:
                    path = (*prefix, *(p.strip().strip('"') for p in key.group(1).split(".")))
                    self.lines.setdefault(path, number)
            for quote in ('"""', "'''"):
                if raw.count(quote) % 2 == 1:
                    in_string = quote
            depth = max(0, depth + code.count("[") + code.count("{") - code.count("]") - code.count("}"))

    @staticmethod
    def _resolve(names: list[str], is_array: bool, counts: dict[tuple, int]) -> tuple:
        path: tuple = ()
        for k, name in enumerate(names):
            path = (*path, name)
            if k == len(names) - 1 and is_array:
                counts[path] = counts.get(path, 0) + 1
                path = (*path, counts[path])
            elif path in counts:
                path = (*path, counts[path])
        return path

    def find(self, path: tuple) -> int | None:
        """The line of ``path``, else of the nearest enclosing key or table (None if unknown)."""
        path = tuple(path)
        while path:
            if path in self.lines:
                return self.lines[path]
            path = path[:-1]
        return None


def _without_strings(line: str) -> str:
    line = re.sub(r"\"(?:[^\"\\]|\\.)*\"|'[^']*'", "", line)
    return line.split("#", 1)[0]
