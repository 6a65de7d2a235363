"""Browser widgets for the book: an exercise checked in the page, with no server.

:func:`browser_widget` shows an exercise's prompt, one answer box per part, a *Check* button and
the feedback.  The widget carries a few precomputed variants; for each part only the expected
*values* at the sample points are embedded (as JSON, from
:meth:`~mfm_sym.exercises.bank.Exercise.export`), never the formula, and the browser checker
``js/answer_check.js`` parses the student's text with the same grammar as Python and compares it
at those points, so a given answer gets the same verdict in the page and in Python.

The checker script is inlined once per page: :func:`checker_script` returns it (with the small
widget controller and its CSS), and ``browser_widget(..., include_script="auto")`` inlines it in
the first widget shown by this Python process.  In a notebook whose first widget cell is run
again later, show :func:`checker_script` once in its own cell (or pass ``include_script=True``);
a widget that finds no checker on the page says so.  Nothing is fetched from the network.

Computing a variant (its keys simplified, evaluated at the sample points) is most of a widget's
cost. When ``$MFM_EXERCISE_CACHE`` names a folder, each variant of the package's own exercises is
kept there as JSON, keyed by exercise, seed, whether answers are revealed, and a fingerprint of
the installed mfm_sym and sympy (:func:`package_fingerprint`); the book build sets it for its
chapters, which show the same variants in their own pages and in the bank's chapter.

>>> html = widget_html("ch04.pendulum.B", seed=1, variants=1, include_script=False)
>>> "mfm-exercise" in html and "answer_check" not in html
True
"""

from __future__ import annotations

import hashlib
import html as html_lib
import json
import os
import re
from functools import lru_cache
from pathlib import Path
from typing import Iterable

from .bank import exercise, is_shipped

__all__ = ["browser_widget", "widget_html", "checker_script", "checker_script_html", "standalone_page",
           "markdown_to_html", "widget_data", "package_fingerprint", "CACHE_VARIABLE"]

#: the environment variable naming a folder for computed variants (see the module docstring)
CACHE_VARIABLE = "MFM_EXERCISE_CACHE"

_JS_DIR = Path(__file__).resolve().parent / "js"
_SCRIPT_SHOWN = False

_CSS = """
.mfm-exercise { border: 1px solid #c8ccd0; border-radius: 6px; padding: 0.8em 1em; margin: 1em 0; }
.mfm-exercise .mfm-part { margin: 0.6em 0; }
.mfm-exercise textarea { width: 100%; box-sizing: border-box; font-family: monospace; font-size: 0.95em; }
.mfm-exercise button { margin: 0.3em 0.4em 0.3em 0; }
.mfm-exercise .mfm-feedback { white-space: pre-wrap; font-size: 0.92em; margin-top: 0.2em; }
.mfm-exercise .mfm-feedback[data-status="correct"] { color: #1a7f37; }
.mfm-exercise .mfm-feedback[data-status="incorrect"] { color: #b35900; }
.mfm-exercise .mfm-feedback[data-status="invalid"] { color: #cf222e; }
.mfm-exercise .mfm-feedback[data-status="undecided"] { color: #6e7781; }
.mfm-exercise .mfm-variant-label { color: #6e7781; font-size: 0.85em; }
.mfm-exercise .mfm-hint, .mfm-exercise .mfm-answer { margin: 0.3em 0; padding: 0.3em 0.6em; background: #f6f8fa; }
.mfm-exercise .mfm-answer code { white-space: pre-wrap; }
"""

# The widget controller: builds the answer boxes from the embedded JSON and calls MFMAnswer.check.
# Student text only ever reaches MFMAnswer.check and textContent (never innerHTML, eval or Function).
_CONTROLLER = r"""
(function (root) {
  "use strict";
  if (root.MFMExerciseWidget) { return; }
  function describe(v) {
    var lines = [v.status + ": " + v.message];
    (v.entries || []).forEach(function (e) {
      if ((v.entries || []).length > 1) { lines.push("  entry (" + e.row + "," + e.col + "): " + e.message); }
    });
    (v.hints || []).forEach(function (h) { lines.push("  hint: " + h); });
    return lines.join("\n");
  }
  function typeset(el) {
    var mj = root.MathJax;
    if (mj && typeof mj.typesetPromise === "function") { mj.typesetPromise([el]).catch(function () {}); }
  }
  function check(container, partName, text) {
    var state = container.mfmState;
    var variant = state.data.variants[state.index];
    var part = variant.parts.filter(function (p) { return p.name === partName; })[0];
    if (!part) { throw new Error("no part " + partName); }
    if (!root.MFMAnswer) { return { status: "undecided", message: "the answer checker is not loaded on this page", entries: [], hints: [] }; }
    var v = root.MFMAnswer.check(text, part.expected);
    if (v.status === "incorrect" && part.wrong) {  // a named mistake: its feedback first
      for (var i = 0; i < part.wrong.length; i++) {
        if (root.MFMAnswer.check(text, part.wrong[i].expected).status === "correct") {
          v.message = part.wrong[i].feedback + " (" + v.message + ")";
          break;
        }
      }
    }
    return v;
  }
  function bind(container, box) {
    var name = box.getAttribute("data-part");
    var input = box.querySelector("textarea");
    var feedback = box.querySelector(".mfm-feedback");
    box.querySelector("button.mfm-check").addEventListener("click", function () {
      var v;
      try { v = check(container, name, input.value); }
      catch (err) { v = { status: "undecided", message: "the checker failed: " + err, entries: [], hints: [] }; }
      feedback.setAttribute("data-status", v.status);
      feedback.setAttribute("data-kind", v.kind || "");
      feedback.textContent = describe(v);
      attempts(container, box, v);
    });
    var reveal = box.querySelector("button.mfm-reveal");
    if (reveal) { reveal.addEventListener("click", function () { showAnswer(container, box); }); }
  }
  // after reveal_after checked attempts that were not correct, offer the answer (when the author allows it)
  function attempts(container, box, v) {
    var after = container.mfmState.data.reveal_after;
    if (!after || v.status === "invalid") { return; }
    box.mfmAttempts = (box.mfmAttempts || 0) + 1;
    var reveal = box.querySelector("button.mfm-reveal");
    if (reveal && v.status !== "correct" && box.mfmAttempts >= after) { reveal.style.display = "inline-block"; }
  }
  function showAnswer(container, box) {
    var state = container.mfmState;
    var variant = state.data.variants[state.index];
    var part = variant.parts.filter(function (p) { return p.name === box.getAttribute("data-part"); })[0];
    if (!part || !part.answer) { return; }
    var shown = box.querySelector(".mfm-answer");
    shown.style.display = "block";
    var math = shown.querySelector(".mfm-answer-math");
    math.textContent = "\\[" + part.answer.latex + "\\]";                 // generated by mfm_sym
    shown.querySelector("code").textContent = part.answer.text;             // as typed: no Markdown, no italics
    typeset(shown);
  }
  function label(container) {
    var state = container.mfmState;
    var variant = state.data.variants[state.index];
    container.querySelector(".mfm-variant-label").textContent =
      " variant " + variant.seed + " (" + (state.index + 1) + " of " + state.data.variants.length + ")";
  }
  function render(container) {
    // rebuild prompt and answer boxes for another variant (the first one is in the page already)
    var state = container.mfmState;
    var variant = state.data.variants[state.index];
    container.querySelector(".mfm-prompt").innerHTML = variant.prompt_html;   // generated by mfm_sym
    var parts = container.querySelector(".mfm-parts");
    while (parts.firstChild) { parts.removeChild(parts.firstChild); }
    variant.parts.forEach(function (p) {
      var box = document.createElement("div");
      box.className = "mfm-part";
      box.setAttribute("data-part", p.name);
      box.innerHTML = p.box_html;                                               // generated by mfm_sym
      parts.appendChild(box);
      bind(container, box);
    });
    label(container);
    typeset(container);
  }
  function wire(container) {
    if (!container || container.mfmState) { return; }
    var data = JSON.parse(container.querySelector("script.mfm-data").textContent);
    container.mfmState = { data: data, index: 0 };
    Array.prototype.forEach.call(container.querySelectorAll(".mfm-part"), function (box) { bind(container, box); });
    var next = container.querySelector(".mfm-next");
    if (data.variants.length < 2) { next.style.display = "none"; }
    next.addEventListener("click", function () {
      container.mfmState.index = (container.mfmState.index + 1) % data.variants.length;
      render(container);
    });
    label(container);
    var hintButton = container.querySelector(".mfm-hint-button");
    if (hintButton) {
      hintButton.addEventListener("click", function () {
        var hint = container.querySelector(".mfm-hint");
        hint.style.display = hint.style.display === "none" ? "block" : "none";
      });
    }
    var missing = container.querySelector(".mfm-missing");
    if (missing) { missing.style.display = root.MFMAnswer ? "none" : "block"; }
  }
  function wireAll() {
    Array.prototype.forEach.call(document.querySelectorAll(".mfm-exercise"), wire);
  }
  root.MFMExerciseWidget = { wire: wire, wireAll: wireAll, check: check, describe: describe, render: render };
  if (document.readyState === "loading") { document.addEventListener("DOMContentLoaded", wireAll); } else { wireAll(); }
})(typeof window !== "undefined" ? window : this);
"""


@lru_cache(maxsize=1)
def checker_script() -> str:
    """The JavaScript to inline once per page: the answer checker and the widget controller."""
    checker = (_JS_DIR / "answer_check.js").read_text(encoding="utf-8")
    return checker + "\n" + _CONTROLLER


def checker_script_html() -> str:
    """``<style>`` and ``<script>`` elements with :func:`checker_script` (no external file)."""
    script = checker_script().replace("</script", "<\\/script")
    return f"<style>{_CSS}</style>\n<script>\n{script}\n</script>\n"


# ------------------------------------------------------------------------------------ Markdown


_MATH = re.compile(r"\$\$(.+?)\$\$|\$(.+?)\$", re.S)


def _inline(text: str) -> str:
    stash: list[str] = []

    def keep(match: re.Match) -> str:
        display, inline = match.group(1), match.group(2)
        body = html_lib.escape(display if display is not None else inline, quote=False)
        stash.append(f"\\[{body}\\]" if display is not None else f"\\({body}\\)")
        return f"\x00{len(stash) - 1}\x00"

    text = _MATH.sub(keep, text)
    text = html_lib.escape(text, quote=False)
    text = re.sub(r"`([^`]+)`", r"<code>\1</code>", text)
    text = re.sub(r"\*\*(.+?)\*\*", r"<strong>\1</strong>", text)
    return re.sub("\x00(\\d+)\x00", lambda m: stash[int(m.group(1))], text)


def markdown_to_html(text: str) -> str:
    """The small Markdown subset of exercise prompts (paragraphs, ``*`` lists, ``**bold**``,
    ``code``, ``$math$`` and ``$$math$$``, fenced code blocks with no blank line inside) as HTML;
    math is left for MathJax as ``\\(…\\)``.

    >>> markdown_to_html("Give **B** for $x < 1$:\\n\\n* `m`: mass")
    '<p>Give <strong>B</strong> for \\\\(x &lt; 1\\\\):</p>\\n<ul><li><code>m</code>: mass</li></ul>'
    """
    blocks = [b.strip() for b in re.split(r"\n\s*\n", text.strip()) if b.strip()]
    out = []
    for block in blocks:
        lines = block.splitlines()
        if len(lines) > 1 and lines[0].startswith("```") and lines[-1].strip() == "```":
            code = html_lib.escape("\n".join(lines[1:-1]), quote=False)
            out.append(f'<pre style="white-space: pre-wrap"><code>{code}</code></pre>')  # wraps in the column
        elif all(re.match(r"^[*-] ", ln) for ln in lines):
            items = "".join(f"<li>{_inline(ln[2:].strip())}</li>" for ln in lines)
            out.append(f"<ul>{items}</ul>")
        else:
            out.append(f"<p>{_inline(' '.join(ln.strip() for ln in lines))}</p>")
    return "\n".join(out)


# ------------------------------------------------------------------------------------ widgets


def widget_data(exercise_id: str, seed: int = 0, variants: int = 3, reveal_after: int | None = None) -> dict:
    """The JSON embedded in a widget: for each variant its prompt (HTML) and, per part, the
    browser checker's data (expected values at the sample points).  Only with ``reveal_after``
    does it also carry each part's answer (typed text and LaTeX), to show after that many
    checked attempts."""
    return _data_and_hints(exercise_id, seed, variants, reveal_after)[0]


def _data_and_hints(exercise_id: str, seed: int, variants: int, reveal_after: int | None) -> tuple[dict, list[str]]:
    """:func:`widget_data` and the hints of the first variant's parts."""
    if not isinstance(variants, int) or isinstance(variants, bool) or not 1 <= variants <= 20:
        raise ValueError(f"browser_widget: variants must be a whole number from 1 to 20, not {variants!r}")
    if reveal_after is not None and (isinstance(reveal_after, bool) or not isinstance(reveal_after, int)
                                     or not 1 <= reveal_after <= 100):
        raise ValueError(f"browser_widget: reveal_after must be None or a whole number from 1 to 100, not {reveal_after!r}")
    kept = [_variant(exercise_id, s, reveal_after is not None) for s in range(seed, seed + variants)]
    data = {"exercise": exercise_id, "variants": [v["data"] for v in kept], "reveal_after": reveal_after}
    return data, kept[0]["hints"]


def _variant(exercise_id: str, seed: int, reveal: bool) -> dict:
    """``{"data": one variant of widget_data, "hints": the parts' hints}``, from ``$MFM_EXERCISE_CACHE``
    when it holds it (the package's own exercises only), else computed (and kept there)."""
    folder = os.environ.get(CACHE_VARIABLE)
    path = None
    if folder and is_shipped(exercise_id):
        key = json.dumps([package_fingerprint(), exercise_id, seed, reveal])
        path = Path(folder) / f"variant-{hashlib.sha256(key.encode()).hexdigest()[:32]}.json"
        try:
            kept = json.loads(path.read_text(encoding="utf-8"))
            if isinstance(kept, dict) and isinstance(kept.get("data"), dict) and isinstance(kept.get("hints"), list):
                return kept
        except (OSError, ValueError):
            pass  # not there yet (or cut short by a crash): computed below
    ex = exercise(exercise_id, seed)
    parts = []
    for name in ex.parts:
        part = ex.part(name)
        label = f"`{name}`: {part.ask}" if part.ask else f"`{name}`"   # the answer's name, as code
        entry = {"name": name, "box_html": _box_html(name, markdown_to_html(label), reveal),
                 "expected": ex.export(name)}
        if part.wrong:  # named mistakes: their values, to tell their feedback
            entry["wrong"] = [{"name": w.name, "feedback": w.feedback, "expected": ex.export(name, w.answer)}
                              for w in part.wrong]
        if reveal:
            entry["answer"] = {"text": ex.answer_text(name), "latex": ex.answer_latex(name)}
        parts.append(entry)
    hints = [f"**{p}**: {h}" for p in ex.parts for h in ex.part(p).hints]
    variant = {"data": {"seed": seed, "prompt_html": markdown_to_html(ex.prompt), "parts": parts}, "hints": hints}
    if path is not None:
        try:  # written whole, then renamed: a reader never sees half a file
            Path(folder).mkdir(parents=True, exist_ok=True)
            partial = path.with_suffix(f".{os.getpid()}.tmp")
            partial.write_text(json.dumps(variant), encoding="utf-8")
            os.replace(partial, path)
        except OSError:
            pass  # a folder that cannot be written to only means no cache
    return variant


@lru_cache(maxsize=1)
def package_fingerprint() -> str:
    """A hash of sympy's version and of every source file of the installed mfm_sym (its vendored
    files aside): a kept variant is used only by the code that computed it."""
    import sympy

    root = Path(__file__).resolve().parents[1]
    digest = hashlib.sha256(sympy.__version__.encode())
    for path in sorted(root.rglob("*")):
        relative = path.relative_to(root)
        if path.is_file() and relative.parts[0] != "vendor" and "__pycache__" not in relative.parts \
                and path.suffix in (".py", ".toml", ".json", ".yaml", ".yml", ".md", ".js", ".txt"):
            digest.update(relative.as_posix().encode() + b"\0" + path.read_bytes() + b"\0")
    return digest.hexdigest()


def _box_html(name: str, label_html: str, reveal: bool = False) -> str:
    """The inside of one part's box: label, answer box, Check button, feedback (and, when the
    answer may be revealed, a hidden *Show answer* button and the place for the answer)."""
    revealing = (
        '<button type="button" class="mfm-reveal" style="display:none">Show answer</button>'
        '<div class="mfm-answer" style="display:none"><div class="mfm-answer-math"></div><code></code></div>'
        if reveal else ""
    )
    return (
        f'<div class="mfm-label">{label_html}</div>'
        f'<textarea rows="2" spellcheck="false" aria-label="answer for part {html_lib.escape(name)}"></textarea>'
        '<button type="button" class="mfm-check">Check</button>' + revealing +
        '<div class="mfm-feedback" aria-live="polite"></div>'
    )


def _json_for_script(data: dict) -> str:
    text = json.dumps(data, ensure_ascii=False, separators=(",", ":"), allow_nan=False)
    return text.replace("&", "\\u0026").replace("<", "\\u003c").replace(">", "\\u003e")


def widget_html(exercise_id: str, seed: int = 0, variants: int = 3, include_script: bool = True, *,
                hint: str | None = None, reveal_after: int | None = None) -> str:
    """The widget as an HTML fragment (with the checker script inlined when ``include_script``).

    ``hint`` (Markdown with math, written by the author; by default the parts' ``hints`` of an
    exercise file) is shown behind a *Hint* button;
    ``reveal_after`` offers *Show answer* on a part after that many checked, not correct attempts
    (the answer is then in the page's data: leave it ``None`` where answers must stay hidden)."""
    data, hints = _data_and_hints(exercise_id, seed, variants, reveal_after)
    first = data["variants"][0]
    if hint is None:  # the hints an exercise file gives its parts
        hint = "\n\n".join(hints) or None
    uid = "mfm-ex-" + hashlib.sha256(f"{exercise_id}|{seed}|{variants}".encode()).hexdigest()[:12]
    parts = [
        checker_script_html() if include_script else "",
        f'<div class="mfm-exercise" id="{uid}" data-exercise="{html_lib.escape(exercise_id)}" data-seed="{seed}">',
        f'<script type="application/json" class="mfm-data">{_json_for_script(data)}</script>',
        f'<div class="mfm-prompt mathjax_process">{first["prompt_html"]}</div>',
        '<div class="mfm-parts mathjax_process">'
        + "".join(f'<div class="mfm-part" data-part="{html_lib.escape(p["name"])}">{p["box_html"]}</div>'
                  for p in first["parts"])
        + "</div>",
        (f'<div><button type="button" class="mfm-hint-button">Hint</button>'
         f'<div class="mfm-hint mathjax_process" style="display:none">{markdown_to_html(hint)}</div></div>'
         if hint else ""),
        '<div><button type="button" class="mfm-next">Another variant</button>'
        '<span class="mfm-variant-label"></span></div>',
        '<div class="mfm-missing" style="display:none">The answer checker is not loaded on this page: '
        "show <code>mfm_sym.exercises.web.checker_script_html()</code> once, or pass include_script=True.</div>",
        "<noscript>This exercise is checked by JavaScript in the page.</noscript>",
        "</div>",
        f'<script>(function () {{ var el = document.getElementById("{uid}"); '
        "if (window.MFMExerciseWidget) { window.MFMExerciseWidget.wire(el); } "
        'else { el.querySelector(".mfm-missing").style.display = "block"; } })();</script>',
    ]
    return "\n".join(p for p in parts if p)


def browser_widget(exercise_id: str, seed: int = 0, *, variants: int = 3, include_script: "bool | str" = "auto",
                   hint: str | None = None, reveal_after: int | None = None):
    """The exercise as an ``IPython.display.HTML`` widget checked in the browser.

    ``include_script``: ``True`` inlines the checker, ``False`` relies on an earlier one on the
    page, ``"auto"`` inlines it the first time in this Python process.  ``hint`` and
    ``reveal_after``: see :func:`widget_html`.
    """
    global _SCRIPT_SHOWN
    try:
        from IPython.display import HTML
    except ImportError as exc:  # pragma: no cover - IPython comes with Jupyter
        raise ImportError("browser_widget needs IPython (pip install ipython); widget_html gives the HTML") from exc
    if include_script not in (True, False, "auto"):
        raise ValueError(f"include_script must be True, False or 'auto', not {include_script!r}")
    inline = (not _SCRIPT_SHOWN) if include_script == "auto" else bool(include_script)
    fragment = widget_html(exercise_id, seed, variants, include_script=inline, hint=hint, reveal_after=reveal_after)
    if inline:
        _SCRIPT_SHOWN = True
    return HTML(fragment)


def standalone_page(exercise_ids: Iterable[str], seed: int = 0, variants: int = 1, title: str = "Exercises", *,
                    hints: "dict[str, str] | None" = None, reveal_after: int | None = None,
                    mathjax_src: str | None = None) -> str:
    """A complete HTML page with one widget per exercise and the checker inlined once (for
    handing out as a file).  ``hints`` maps an exercise id to its hint; ``reveal_after`` as in
    :func:`widget_html`.  ``mathjax_src`` is the address of a MathJax 3 ``tex-chtml*.js`` served
    with the page (the package's vendored copy, ``mfm_sym/vendor/mathjax/tex-chtml-full.js``, copied
    next to it); without it math shows as LaTeX source.  Nothing is loaded from a CDN."""
    body = [checker_script_html()]
    head = ""
    if mathjax_src is not None:
        if not isinstance(mathjax_src, str) or re.search(r"^[a-z]+://(?!localhost)|[\"<>]", mathjax_src):
            raise ValueError(f"mathjax_src must be a relative or local address, not {mathjax_src!r}")
        head = ('<script>window.MathJax = {tex: {inlineMath: [["\\\\(", "\\\\)"]]}, '
                'options: {processHtmlClass: "mathjax_process"}};</script>'
                f'<script defer src="{html_lib.escape(mathjax_src)}"></script>')
    for i in exercise_ids:
        body.append(widget_html(i, seed, variants, include_script=False, hint=(hints or {}).get(i),
                                reveal_after=reveal_after))
    return (
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        f"<title>{html_lib.escape(title)}</title>{head}</head><body>\n<h1>{html_lib.escape(title)}</h1>\n"
        + "\n".join(body)
        + "\n</body></html>\n"
    )
