"""Fairness: every name an exercise displays is accepted in each documented spelling.

For every exercise of the bank and several seeds, the spellings of each symbol come from the
exercise's own symbol table (``safe_parse.spellings``: ASCII ``J2``, ``J_2``, Unicode ``J₂``, the
displayed form, LaTeX ``J_{2}``, ``\\dot{\\theta}_1``); the key is rewritten with every name in one
spelling style at a time, also wrapped in LaTeX delimiters, and must be judged correct.  Part
names must be the same for every variant.
"""

from __future__ import annotations

import pytest

from mfm_sym.exercises import exercise, list_exercises
from mfm_sym.exercises.safe_parse import Limits, _tokenize, canonical_name, spellings

SEEDS = (0, 1, 2)
WRAPPERS = ("$$ {} $$", "\\( {} \\)", "${}$")


def _rewrite(text: str, spelled: dict[str, str]) -> str:
    """``text`` with each name token replaced by its spelling (tokens keep their places)."""
    ex_tokens = _tokenize(text, _LIMITS)
    out, last = [], 0
    for token in ex_tokens:
        if token.kind == "name" and token.text in spelled:
            out += [text[last:token.pos], " ", spelled[token.text], " "]
            last = token.pos + len(token.raw)
    return "".join(out) + text[last:]


_LIMITS = Limits(max_length=10**7, max_tokens=10**7)


def _styles(ex) -> list[dict[str, str]]:
    """One {name in the key: spelling} per spelling style (the k-th spelling of each name)."""
    per_name = {}
    for info in ex._symbol_info:
        names = [info.name, *info.aliases]
        per_name[info.name] = [s for n in names for s in spellings(n)]
    depth = max((len(v) for v in per_name.values()), default=0)
    return [{n: v[min(k, len(v) - 1)] for n, v in per_name.items()} for k in range(depth)]


CASES = [(i, s) for i in list_exercises() for s in SEEDS]


@pytest.mark.parametrize("exercise_id, seed", CASES)
def test_every_spelling_of_every_name_is_read_as_that_name(exercise_id, seed):
    ex = exercise(exercise_id, seed)
    for info in ex._symbol_info:
        for name in (info.name, *info.aliases):
            for spelled in spellings(name):
                assert ex.vocabulary.symbols.get(canonical_name(spelled)) == info.quantity, (name, spelled)


@pytest.mark.parametrize("exercise_id, seed", CASES)
def test_the_key_in_every_spelling_is_correct(exercise_id, seed):
    ex = exercise(exercise_id, seed)
    styles = _styles(ex)
    for part in ex.parts:
        key = ex.answer_text(part)
        for k, style in enumerate(styles):
            text = _rewrite(key, style)
            if k == 1:  # also inside LaTeX delimiters, once per part
                text = WRAPPERS[seed % len(WRAPPERS)].format(text)
            verdict = ex.check(text, part, timeout=30)
            assert verdict.status == "correct", (part, text[:200], verdict.message)


def test_the_issue_examples():
    ex = exercise("ch05.double.M_star_entry", 1)
    expected = ex.answer_text()
    assert "J2" in expected
    for text in ("J₂ + m₂ l₂²", "J2 + m2*l2^2", "J_2 + m_2 l_2^2", "$$J_2 + m_2 l_2^2$$", "\\(J_{2} + m_{2} l_{2}^{2}\\)"):
        assert ex.check(text).status == "correct", text
    top = exercise("ch10.top.F_star", 0)
    assert "R1_33" in top.answer_text()
    for text in ("[0, R₃₃ g l m, -R₃₂ g l m]", "[0, R_33 g l m, -R_32 g l m]", "{0, R33 g l m, -R_{32} g l m}"):
        assert top.check(text).status == "correct", text


def test_part_names_are_the_same_for_every_variant():
    for exercise_id in list_exercises():
        names = {tuple(exercise(exercise_id, seed).parts) for seed in range(6)}
        assert len(names) == 1, (exercise_id, names)


def test_rates_typed_as_d_names_are_told_their_real_name():
    ex = exercise("ch05.cart.derivation", 0)
    v = ex.check("[[1, 0], [0, 1]]", "M_star")
    assert v.status == "incorrect"
    v = ex.check("[m l dtheta, 0]", "N_star_qdot")
    assert v.status == "invalid" and "theta_dot or θ̇" in v.message and "did you mean" not in v.message


def _displayed_forms(meaning: str) -> list[str]:
    """The symbol as the list of names shows it: the whole meaning ("J₂", "ω^(1)_3"), the part
    before a comma ("ω_1, the body component ..."), or the last word ("the joint angle θ1")."""
    forms = [meaning, meaning.split(",")[0]]
    if "/" not in meaning:
        forms.append(meaning.split()[-1])
    return [f for f in dict.fromkeys(forms)
            if len(f) <= 2 or any(not c.isascii() or c.isdigit() or c in "_^" for c in f)]


@pytest.mark.parametrize("exercise_id", list_exercises())
def test_the_displayed_form_of_every_name_is_read_as_that_name(exercise_id):
    for seed in SEEDS:
        ex = exercise(exercise_id, seed)
        for info in ex._symbol_info:
            for form in _displayed_forms(info.meaning):
                try:
                    name = canonical_name(form)
                except ValueError:
                    continue  # not a single name (ξ(0), dω^(1)_1/dt): the ASCII names are listed beside it
                assert ex.vocabulary.symbols.get(name) == info.quantity, (info.name, info.meaning, form)


# R = cof(R) on SO(3): each entry is the cofactor of its place
_COFACTORS = {(i, j): ((i % 3 + 1, j % 3 + 1), ((i + 1) % 3 + 1, (j + 1) % 3 + 1),
                       (i % 3 + 1, (j + 1) % 3 + 1), ((i + 1) % 3 + 1, j % 3 + 1))
              for i in (1, 2, 3) for j in (1, 2, 3)}


@pytest.mark.parametrize("exercise_id", [i for i in list_exercises() if exercise(i, 0).rotations])
def test_keys_rewritten_with_rotation_identities_are_correct(exercise_id):
    ex = exercise(exercise_id, 0)
    (group,) = ex.rotations
    name = {(i + 1, j + 1): ex.vocabulary.name_of(group[i][j]) for i in range(3) for j in range(3)}

    def cofactor(i, j, sign="-"):
        (a, b), (c, d), (e, f), (g, h) = _COFACTORS[(i, j)]
        return f"({name[a, b]}*{name[c, d]} {sign} {name[e, f]}*{name[g, h]})"

    for part in ex.parts:
        key = ex.answer_text(part)
        used = [(i, j) for (i, j), n in name.items() if n in {t.text for t in _tokenize(key, _LIMITS)}]
        assert used, (exercise_id, part)
        rewritten = _rewrite(key, {name[ij]: cofactor(*ij) for ij in used})
        assert ex.check(rewritten, part, timeout=30).status == "correct", rewritten[:200]
        unit = " * (" + " + ".join(f"{name[k, 1]}^2" for k in (1, 2, 3)) + ")"  # a column of R has length 1
        assert ex.check(_rewrite(key, {name[used[0]]: name[used[0]] + unit}), part, timeout=30).status == "correct"
        wrong = _rewrite(key, {name[used[0]]: cofactor(*used[0], sign="+")})
        assert ex.check(wrong, part, timeout=30).status == "incorrect", wrong[:200]
