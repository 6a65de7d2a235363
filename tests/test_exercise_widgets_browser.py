"""Browser widgets: the same answer gets the same verdict in the browser as in Python.

The expected values are read back from the widget's embedded JSON (what a page really carries)
and checked by ``js/answer_check.js`` in node over a corpus of answers (keys, rewritten keys,
wrong and malformed answers) for every exercise; then one page with several widgets is driven in
headless Chromium (typing into the answer boxes and pressing *Check*), with every request and
console error recorded.

Needs Node.js (``apt-get install -y nodejs``) and Debian's ``chromium``; each part is skipped only
when its tool is absent.
"""

from __future__ import annotations

import json
import re
import shutil
import subprocess
from pathlib import Path

import pytest
from chromium import CHROMIUM, SKIP_REASON, Chromium

import mfm_sym.exercises as exercises
from mfm_sym import external_tools
from mfm_sym.exercises import exercise, list_exercises
from mfm_sym.exercises.bank import answer_text
from mfm_sym.exercises.web import browser_widget, checker_script_html, standalone_page, widget_html

NODE = external_tools.find("node")
RUNNER = Path(exercises.__file__).parent / "js" / "run_checks.js"


def _embedded(html: str) -> dict:
    m = re.search(r'<script type="application/json" class="mfm-data">(.*?)</script>', html, re.S)
    assert m, "the widget carries no JSON"
    return json.loads(m.group(1))


def _corpus(ex, part) -> list[str]:
    e = ex.expected(part)
    key = ex.answer_text(part)
    shifted = e.applyfunc(lambda x: 2 * x + 1) if hasattr(e, "applyfunc") else 2 * e + 1
    texts = [key, f"cos(0)*({key})", answer_text(e, order="rev-lex"), answer_text(-e), answer_text(shifted),
             key + " +", "[[1, 2], [3]]", "x.__class__", "", "sqrt(-1)*0 + " + key, key.replace("*", " ", 2),
             "1/0", "q" * 3000]
    return texts


def _python_verdict(ex, part, text):
    v = ex.check(text, part)
    return {"status": v.status, "kind": v.kind, "code": v.code, "position": v.position, "method": v.method}


def _same(py: dict, js: dict) -> bool:
    if py["status"] == js["status"]:
        if py["status"] == "invalid":
            return py["code"] == js["code"] and py["position"] == js["position"]
        return py["status"] != "incorrect" or py["kind"] == js["kind"]
    # by design the browser has no exact stage: a close answer is undecided there
    return js["status"] == "undecided" and js["kind"] == "close" and py["method"] == "high_precision"


def test_widget_embeds_values_not_formulas():
    ex = exercise("ch04.pendulum.B", 1)
    html = widget_html("ch04.pendulum.B", seed=1, variants=2, include_script=False)
    data = _embedded(html)
    assert [v["seed"] for v in data["variants"]] == [1, 2]
    part = data["variants"][0]["parts"][0]
    assert part["expected"]["values"] == ex.export("B")["values"]
    assert ex.answer_text("B") not in html and "cos(theta)" not in json.dumps(part["expected"])
    assert "MFMAnswer" not in html and "<script>\n" not in html.split("mfm-data")[0]
    widget = browser_widget("ch04.pendulum.B", seed=1, include_script=True)
    assert "answer_check.js" in widget.data and "window.MFMExerciseWidget" in widget.data
    script = checker_script_html()
    assert not re.search(r"https?://|import\(|fetch\(|XMLHttpRequest|importScripts", script)  # nothing fetched


def test_checker_is_inlined_once_by_default(monkeypatch):
    import mfm_sym.exercises.web as web

    monkeypatch.setattr(web, "_SCRIPT_SHOWN", False)
    first = browser_widget("ch04.pendulum.B", seed=0, variants=1).data
    second = browser_widget("ch04.pendulum.M_star", seed=0, variants=1).data
    assert "function check(studentText, expected)" in first
    assert "function check(studentText, expected)" not in second


@pytest.mark.skipif(NODE is None, reason="node is not installed: the browser checker runs in node here")
def test_node_and_python_agree_on_every_exercise():
    cases, python = [], []
    for exercise_id in list_exercises():
        ex = exercise(exercise_id, 0)
        data = _embedded(widget_html(exercise_id, seed=0, variants=1, include_script=False))
        for p in data["variants"][0]["parts"]:
            for text in _corpus(ex, p["name"]):
                cases.append({"text": text, "expected": p["expected"]})
                python.append((exercise_id, p["name"], text, _python_verdict(ex, p["name"], text)))
    run = subprocess.run([NODE, str(RUNNER)], input=json.dumps({"cases": cases}), capture_output=True, text=True,
                         timeout=300, check=True)
    result = json.loads(run.stdout)
    assert result["forbidden_calls"] == 0
    mismatches = [(i, part, text[:60], py, {k: js.get(k) for k in ("status", "kind", "code", "position")})
                  for (i, part, text, py), js in zip(python, result["verdicts"]) if not _same(py, js)]
    assert not mismatches, mismatches[:5]
    statuses = {py["status"] for *_, py in python}
    assert {"correct", "incorrect", "invalid"} <= statuses


# ------------------------------------------------------------------------------ headless Chromium


PAGE_EXERCISES = ["ch04.pendulum.steps", "ch06.rotation.rodrigues", "ch10.top.F_star", "ch12.simplified.ship_inertia"]


@pytest.mark.skipif(CHROMIUM is None, reason=SKIP_REASON)
def test_page_in_headless_chromium_gives_python_verdicts(tmp_path):
    page = tmp_path / "exercises.html"
    page.write_text(standalone_page(PAGE_EXERCISES, seed=0, variants=2), encoding="utf-8")
    browser = Chromium(CHROMIUM, host_rules="MAP * ~NOTFOUND")
    try:
        session = browser.open(page.as_uri())
        assert browser.evaluate(session, "!!window.MFMAnswer && !!window.MFMExerciseWidget")
        assert browser.evaluate(session, "document.querySelectorAll('.mfm-exercise').length") == len(PAGE_EXERCISES)
        assert browser.evaluate(session, "Array.from(document.querySelectorAll('.mfm-missing')).every("
                                         "e => e.style.display === 'none')")
        checked = 0
        for w, exercise_id in enumerate(PAGE_EXERCISES):
            ex = exercise(exercise_id, 0)
            for part in ex.parts:
                for text in _corpus(ex, part)[:8]:
                    status = browser.evaluate(session, f"""(() => {{
                        const box = document.querySelectorAll('.mfm-exercise')[{w}]
                            .querySelector('.mfm-part[data-part={json.dumps(part)}]');
                        box.querySelector('textarea').value = {json.dumps(text)};
                        box.querySelector('button.mfm-check').click();
                        const f = box.querySelector('.mfm-feedback');
                        return [f.getAttribute('data-status'), f.getAttribute('data-kind'), f.textContent];
                    }})()""")
                    py = _python_verdict(ex, part, text)
                    js = {"status": status[0], "kind": status[1] or None, "code": py["code"], "position": py["position"]}
                    assert _same(py, js), (exercise_id, part, text[:60], py, status)
                    assert status[2].startswith(status[0] + ":")
                    checked += 1
        # the second variant: switch, then its key is correct there
        ex1 = exercise(PAGE_EXERCISES[1], 1)
        status = browser.evaluate(session, f"""(() => {{
            const w = document.querySelectorAll('.mfm-exercise')[1];
            w.querySelector('.mfm-next').click();
            const box = w.querySelector('.mfm-part');
            box.querySelector('textarea').value = {json.dumps(ex1.answer_text())};
            box.querySelector('button.mfm-check').click();
            return [w.querySelector('.mfm-variant-label').textContent,
                    box.querySelector('.mfm-feedback').getAttribute('data-status')];
        }})()""")
        assert "variant 1" in status[0] and status[1] == "correct"
        requests = [e["params"]["request"]["url"] for e in browser.events
                    if e.get("method") == "Network.requestWillBeSent"]
        assert all(u.startswith(("file://", "data:", "about:")) for u in requests), requests
        errors = [e for e in browser.events if e.get("method") == "Runtime.exceptionThrown"
                  or (e.get("method") == "Runtime.consoleAPICalled" and e["params"].get("type") == "error")]
        assert not errors, errors[:3]
        assert checked >= 40
    finally:
        browser.close()


@pytest.mark.skipif(CHROMIUM is None, reason=SKIP_REASON)
def test_hint_and_reveal_after_attempts_in_headless_chromium(tmp_path):
    exercise_id = "ch04.pendulum.B"
    ex = exercise(exercise_id, 0)
    plain = widget_html(exercise_id, 0, 1, include_script=False)
    assert '"answer"' not in plain and "mfm-reveal" not in plain  # no answer in the page unless asked
    page = tmp_path / "hint.html"
    page.write_text(standalone_page([exercise_id], hints={exercise_id: "Use $\\cos\\theta$ and `l`."}, reveal_after=2),
                    encoding="utf-8")
    browser = Chromium(CHROMIUM, host_rules="MAP * ~NOTFOUND")
    try:
        session = browser.open(page.as_uri())
        state = browser.evaluate(session, """(() => {
            const w = document.querySelector('.mfm-exercise');
            const box = w.querySelector('.mfm-part');
            const reveal = box.querySelector('button.mfm-reveal');
            const seen = [w.querySelector('.mfm-hint').style.display];
            w.querySelector('.mfm-hint-button').click();
            seen.push(w.querySelector('.mfm-hint').style.display, w.querySelector('.mfm-hint').textContent);
            box.querySelector('textarea').value = 'l +';          // invalid: not an attempt
            box.querySelector('button.mfm-check').click();
            box.querySelector('textarea').value = '[0, 0, 1]';    // wrong: attempt 1
            box.querySelector('button.mfm-check').click();
            seen.push(reveal.style.display);
            box.querySelector('button.mfm-check').click();        // attempt 2
            seen.push(reveal.style.display);
            reveal.click();
            seen.push(box.querySelector('.mfm-answer code').textContent,
                      box.querySelector('.mfm-answer-math').textContent);
            return seen;
        })()""")
        assert state[:3] == ["none", "block", "Use \\(\\cos\\theta\\) and l."]
        assert state[3:5] == ["none", "inline-block"]
        assert state[5] == ex.answer_text() and "*" in state[5]  # as typed, not Markdown italics
        assert state[6] == f"\\[{ex.answer_latex()}\\]"
        errors = [e for e in browser.events if e.get("method") == "Runtime.exceptionThrown"]
        assert not errors, errors[:3]
    finally:
        browser.close()


@pytest.mark.skipif(CHROMIUM is None, reason=SKIP_REASON)
def test_standalone_page_renders_math_with_the_vendored_mathjax(tmp_path):
    from mfm_sym.assets import MATHJAX as vendored
    shutil.copytree(vendored, tmp_path / "mathjax")
    page = tmp_path / "page.html"
    page.write_text(standalone_page(["ch04.pendulum.B"], reveal_after=1, mathjax_src="mathjax/tex-chtml-full.js"),
                    encoding="utf-8")
    browser = Chromium(CHROMIUM, host_rules="MAP * ~NOTFOUND")
    try:
        session = browser.open(page.as_uri())
        browser.wait_until(session, "!!(window.MathJax && MathJax.startup && MathJax.startup.promise)", what="MathJax")
        browser.evaluate(session, "MathJax.startup.promise.then(() => true)")
        assert browser.evaluate(session, "document.querySelectorAll('.mfm-prompt mjx-container').length") > 0
        browser.evaluate(session, """(() => {
            const box = document.querySelector('.mfm-part');
            box.querySelector('textarea').value = '[0, 0, 1]';
            box.querySelector('button.mfm-check').click();
            box.querySelector('button.mfm-reveal').click();
            return true; })()""")
        browser.wait_until(session, "document.querySelectorAll('.mfm-answer mjx-container').length > 0",
                           what="the revealed answer typeset")
        assert all(u.startswith(("file://", "data:", "about:")) for u in browser.requests(session))
    finally:
        browser.close()
