"""The starting exercise file that ``mfm exercises new ID --model MODEL --out DIR`` writes.

``MODEL`` is a ready model's name (``double_pendulum``), a model file (``.toml``) or a URDF; the
file refers to it, describes the bodies and joints in the book's notation, and asks for [B],
[M*] and {F*} (with two named wrong answers) so that ``mfm exercises check DIR`` passes at once.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

from .fileformat import _ID, AuthoringError

__all__ = ["new_exercise_file"]


def _model_reference(model: str, out_dir: Path) -> tuple[str, object]:
    from ...model_file import load_model_file
    from ...models import ready_model

    p = Path(model)
    if p.suffix.lower() == ".toml":
        if not p.is_file():
            raise AuthoringError(f"{p}: no such model file")
        return f'file = "{Path(os.path.relpath(p.resolve(), out_dir.resolve())).as_posix()}"', load_model_file(p).model
    if p.suffix.lower() == ".urdf":
        from ...importers.urdf import model_from_urdf

        if not p.is_file():
            raise AuthoringError(f"{p}: no such URDF file")
        return f'urdf = "{Path(os.path.relpath(p.resolve(), out_dir.resolve())).as_posix()}"', model_from_urdf(p)
    try:
        return f'ready = "{model}"', ready_model(model)
    except ValueError as exc:
        raise AuthoringError(f"--model {model!r}: not a model file (.toml), a URDF (.urdf) or a ready model: {exc}") \
            from None


def _toml_string(text: str) -> str:
    return '"""\n' + text.replace("\\", "\\\\").replace('"""', '\\"\\"\\"') + '\n"""'


def new_exercise_file(exercise_id: str, model: str, out_dir: "str | Path") -> Path:
    """Write ``out_dir/<name>.toml``, a working exercise on ``model`` to edit; returns its path."""
    from ..bank import latex_name

    if not _ID.match(exercise_id):
        raise AuthoringError(f"id {exercise_id!r} must be lower-case words joined by '.', such as 'course.cart.B'")
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    path = out / (re.sub(r"[^A-Za-z0-9_]+", "_", exercise_id.split(".", 1)[1]) + ".toml")
    if path.exists():
        raise AuthoringError(f"{path}: exists already (choose another id or folder)")
    reference, m = _model_reference(model, out)
    names = m.latex_names
    lines = [f"The model has {len(m.bodies)} bod{'y' if len(m.bodies) == 1 else 'ies'} ({m.dim}D):", ""]
    for b in m.bodies:
        parent = f"body {m.body(b.parent).index}" if b.parent else "the inertial frame"
        coords = ", ".join(f"${names.get(q, latex_name(q.name))}$" for q in b.coordinates) or "none"
        lines.append(f"* body {b.index} ({b.name}): a {type(b.joint).__name__.lower()} joint to {parent}; "
                     f"coordinates {coords}.")
    params = [s.name for s in m.parameters]
    if params:
        lines += ["", "Parameters: " + ", ".join(f"${latex_name(n)}$" for n in params) + "."]
    if m.gravity is not None:
        lines += ["", "Gravity acts on every body."]
    statement = "\n".join(lines)
    meanings = [f'{q.name} = "the joint coordinate {q.name} of body {b.index} ({b.name})"'
                for b in m.bodies for q in b.coordinates]
    meanings += [f'{n} = {{ meaning = "the parameter {n}", positive = true }}' for n in params]
    names_table = "\n".join(meanings)
    parts = ['''[[part]]
name = "B"
quantity = "B"
kind = "matrix"
points = 1
hints = ["$[B]$ has one row per entry of $\\\\{\\\\dot X\\\\}$ and one column per essential velocity."]

[[part.wrong]]
name = "B transposed"
transform = "transpose"
feedback = "This is $[B]^T$: $[B]$ maps $\\\\{\\\\dot q\\\\}$ to $\\\\{\\\\dot X\\\\}$."
''', '''[[part]]
name = "M_star"
quantity = "M_star"
kind = "matrix"
points = 1
''']
    if m.gravity is not None:
        parts.append('''[[part]]
name = "F_star"
quantity = "F_star"
kind = "vector"
points = 1

[[part.wrong]]
name = "gravity reversed"
transform = "gravity_sign"
feedback = "Check the direction of gravity: the weight pulls the centres of mass down."
''')
    text = f'''# An exercise file: edit the statement and the parts, then run
#   mfm exercises check {out.as_posix()}
# The keys are computed by mfm_sym from the model; nothing in this file is executed.

[exercise]
id = "{exercise_id}"
title = "The {m.name.replace('_', ' ')}: [B], [M*] and {{F*}}"
statement = {_toml_string(statement)}

# [draw]                      # random draws, used as {{{{name}}}} in any string below
# sign = {{ choice = [-1, 1] }}
# a = {{ range = [0.5, 2.0], digits = 1 }}

[model]
{reference}

[names]                       # meanings of the names the students type (edit them)
{names_table}

''' + "\n".join(parts)
    path.write_text(text, encoding="utf-8")
    return path
