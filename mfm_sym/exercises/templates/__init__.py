"""The exercise templates, one module per book chapter; importing this package registers them.

Each template is a function ``build(draw) -> Spec`` decorated with
:func:`mfm_sym.exercises.bank.template`: it draws the variant's parameters with ``draw`` and
computes every expected answer with mfm_sym.  Chapters 4, 5, 7, 10 and 11 have no module: their
exercises are exercise files (``mfm_sym/exercises/builtin/``), as are most of chapters 8, 9 and 13.
"""

from importlib import import_module

CHAPTER_MODULES = (
    "ch01_tools",
    "ch02_notation",
    "ch03_planar",
    "ch06_rotations",
    "ch08_variations",
    "ch09_rigid_body",
    "ch12_simplified",
    "ch14_codegen",
    "ch13b_linearization",
    "ch15_robots",
)

for _name in CHAPTER_MODULES:
    try:
        import_module(f"{__name__}.{_name}")
    except ModuleNotFoundError as _exc:  # a chapter not written yet
        if _exc.name != f"{__name__}.{_name}":
            raise
