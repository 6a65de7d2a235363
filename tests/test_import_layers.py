"""mfm_sym's modules import each other without cycles (module-level imports, read with ast): a lower layer
never imports a higher one, so each can be imported, tested and explained on its own."""

from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "mfm_sym"


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def import_graph() -> dict[str, set[str]]:
    """Module → the mfm_sym modules it imports at module level (not inside functions or classes' methods);
    ``from .a import b`` counts as an import of ``a.b`` when that is a module, else of ``a``, and of the
    sub-packages on the way (their ``__init__`` runs)."""
    files = {_module_name(p): p for p in PACKAGE.rglob("*.py")}
    graph: dict[str, set[str]] = {}
    for name, path in files.items():
        is_package = path.name == "__init__.py"
        here = name.split(".") if is_package else name.split(".")[:-1]
        deps: set[str] = set()
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in tree.body:  # module level only (and inside if / try at module level)
            for n in ast.walk(node) if isinstance(node, (ast.If, ast.Try)) else [node]:
                if isinstance(n, ast.Import):
                    targets = [a.name for a in n.names]
                elif isinstance(n, ast.ImportFrom):
                    if n.level:
                        base = here[: len(here) - (n.level - 1)]
                        mod = ".".join(base + ([n.module] if n.module else []))
                    else:
                        mod = n.module or ""
                    targets = [f"{mod}.{a.name}" if f"{mod}.{a.name}" in files else mod for a in n.names]
                else:
                    continue
                for tg in targets:
                    if not tg.startswith("mfm_sym."):
                        continue
                    while tg not in files and "." in tg:
                        tg = tg.rsplit(".", 1)[0]
                    # importing a.b.c runs the sub-packages' __init__ (a.b) too, but for the top package
                    # (the public façade, which imports everything) and the packages this module is in
                    parts = tg.split(".")
                    for k in range(2, len(parts) + 1):
                        dep = ".".join(parts[:k])
                        if dep in files and dep != name and not (name + ".").startswith(dep + "."):
                            deps.add(dep)
        graph[name] = deps
    return graph


def find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One import cycle (a list of modules, the first repeated at the end), or None."""
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(m: str):
        state[m] = 1
        stack.append(m)
        for d in sorted(graph.get(m, ())):
            if state.get(d) == 1:
                return stack[stack.index(d):] + [d]
            if d not in state:
                found = visit(d)
                if found:
                    return found
        stack.pop()
        state[m] = 2
        return None

    for m in sorted(graph):
        if m not in state:
            found = visit(m)
            if found:
                return found
    return None


def test_the_graph_sees_imports():
    g = import_graph()
    assert "mfm_sym.model" in g["mfm_sym.kinematics"]
    assert "mfm_sym.numeric.recursive" in g["mfm_sym.codegen.recursive_c"]


def test_find_cycle_names_a_cycle():
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert find_cycle({"a": {"b"}, "b": set()}) is None


def test_no_import_cycles():
    cycle = find_cycle(import_graph())
    assert cycle is None, "import cycle: " + " → ".join(cycle)


def full_import_graph() -> dict[str, set[str]]:
    """Like :func:`import_graph`, with the imports deferred into functions too (they run later, but
    still make a lower layer depend on a higher one)."""
    files = {_module_name(p): p for p in PACKAGE.rglob("*.py")}
    graph: dict[str, set[str]] = {}
    for name, path in files.items():
        here = name.split(".") if path.name == "__init__.py" else name.split(".")[:-1]
        deps: set[str] = set()
        for n in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(n, ast.Import):
                targets = [a.name for a in n.names]
            elif isinstance(n, ast.ImportFrom):
                mod = (".".join(here[: len(here) - (n.level - 1)] + ([n.module] if n.module else []))
                       if n.level else (n.module or ""))
                targets = [f"{mod}.{a.name}" if f"{mod}.{a.name}" in files else mod for a in n.names]
            else:
                continue
            for tg in targets:
                if tg.startswith("mfm_sym."):
                    while tg not in files and "." in tg:
                        tg = tg.rsplit(".", 1)[0]
                    if tg in files and tg != name and not (name + ".").startswith(tg + "."):
                        deps.add(tg)
        graph[name] = deps
    return graph


#: deferred imports that still close a cycle (each to be moved to the lower layer): the bank loads
#: its own exercise files through the authoring package, which registers them in the bank
KNOWN_DEFERRED = {("mfm_sym.exercises.bank", "mfm_sym.exercises.authoring.banks")}


def test_no_cycles_through_deferred_imports_but_the_known_ones():
    g = full_import_graph()
    for a, b in KNOWN_DEFERRED:
        assert b in g[a], f"{a} no longer imports {b}: take it off KNOWN_DEFERRED"
        g[a].discard(b)
    cycle = find_cycle(g)
    assert cycle is None, "import cycle (deferred imports included): " + " → ".join(cycle)
