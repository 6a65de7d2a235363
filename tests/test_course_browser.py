"""The pages an instructor hands out render their mathematics with the vendored MathJax, in
headless Chromium, with nothing fetched from the network: a student's HTML sheet and a feedback
page."""

from __future__ import annotations

import json

import pytest

from chromium import CHROMIUM, SKIP_REASON, Chromium
from course_helpers import fill, key
from mfm_sym.exercises.course.feedback import write_feedback
from mfm_sym.exercises.course.gradebook import Gradebook, grade_assignment
from mfm_sym.exercises.course.sheets import generate, vendored_mathjax


@pytest.mark.skipif(CHROMIUM is None, reason=SKIP_REASON)
@pytest.mark.skipif(vendored_mathjax() is None, reason="book/vendor/mathjax is missing (scripts/vendor_mathjax.sh)")
def test_sheet_and_feedback_pages_typeset_math_offline(tmp_path):
    (tmp_path / "set.txt").write_text("ch04.pendulum.B\n")
    (tmp_path / "roster.csv").write_text("id\nada@uni.example\n")
    generate(tmp_path / "set.txt", tmp_path / "roster.csv", 1, tmp_path / "hw")
    manifest = json.loads((tmp_path / "hw" / "manifest.json").read_text())
    answers = key(manifest, "ada@uni.example")
    first = next(iter(answers))
    answers[first] = "(" + answers[first] + ")" + "+0" * 150     # a long typed line, still the right answer
    fill(tmp_path / "hw" / "students" / "ada@uni.example.ipynb", answers, tmp_path / "in" / "x.ipynb")
    with Gradebook(tmp_path / "gradebook.sqlite") as gb:
        grade_assignment(gb, tmp_path / "hw", tmp_path / "in")
        files = write_feedback(gb, "hw", tmp_path / "feedback", with_key=True)
    pages = [tmp_path / "hw" / "students" / "ada@uni.example.html", files.html[0]]
    browser = Chromium(CHROMIUM, host_rules="MAP * ~NOTFOUND")
    try:
        for page in pages:
            session = browser.open(page.as_uri())
            browser.wait_until(session, "document.querySelectorAll('mjx-container').length >= 1", timeout=60,
                               what=f"MathJax typesetting {page.name}")
            assert browser.evaluate(session, "!document.body.innerText.includes('\\\\(')"), page
            assert all(u.startswith(("file://", "data:", "about:")) for u in browser.requests(session))
            assert not browser.problems(session), browser.problems(session)
            # at a phone's width nothing runs out of its box and the page does not scroll sideways
            browser.send("Emulation.setDeviceMetricsOverride",
                         {"width": 420, "height": 800, "deviceScaleFactor": 1, "mobile": False}, session)
            wide = browser.evaluate(session, "[...document.querySelectorAll('body *')].filter(e => "
                                             "getComputedStyle(e).overflowX === 'visible' && "
                                             "e.scrollWidth > e.clientWidth + 1 && !e.closest('mjx-container'))"
                                             ".map(e => e.tagName + ': ' + e.textContent.slice(0, 60))")
            assert wide == [] and browser.evaluate(session, "document.documentElement.scrollWidth <= innerWidth"), \
                (page.name, wide)
    finally:
        browser.close()
