"""The built book, opened in headless Chromium: math typeset, nothing fetched from elsewhere.

Chromium is driven through the DevTools protocol over a pipe (``--remote-debugging-pipe``), so
no extra Python package is needed. Each page is loaded from ``file://`` with every host name
mapped to nowhere; the test records every request the page makes, waits for MathJax to finish,
and inspects the rendered DOM. Screenshots go to ``artifacts/screenshots/``.

Needs Debian's ``chromium`` package (``apt-get install -y chromium``); skipped without it.
"""

from __future__ import annotations

import base64
import importlib.util
import sys
from pathlib import Path

import pytest

from chromium import CHROMIUM, SKIP_REASON, Chromium

REPO = Path(__file__).resolve().parents[1]
BOOK = REPO / "book"
SCREENSHOTS = REPO / "artifacts" / "screenshots"
def _toc_chapters() -> list[str]:
    """Every textbook chapter and section page (chNN_*, chNNa_*) in the table of contents, but the bank's listing."""
    import re

    names = re.findall(r"file:\s*(ch\d\d[a-z]?_\w+)", (BOOK / "_toc.yml").read_text(encoding="utf8"))
    return [n for n in names if not n.endswith("_exercise_bank")]


CHAPTERS = _toc_chapters()


pytestmark = pytest.mark.skipif(CHROMIUM is None, reason=SKIP_REASON)
pytest.importorskip("jupyter_book", reason="Jupyter Book 1 is in the book extra (pip install -e '.[book]')")


def _load_builder():
    name = "mfm_book_build"
    if name not in sys.modules:
        spec = importlib.util.spec_from_file_location(name, BOOK / "build.py")
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        spec.loader.exec_module(module)
    return sys.modules[name]


WAIT_FOR_MATHJAX = """new Promise(done => {
  const start = Date.now();
  const usesMathJax = [...document.scripts].some(s => /mathjax/i.test(s.src));
  (function poll() {
    if (!usesMathJax) return done('no-mathjax');
    if (window.MathJax && MathJax.startup && MathJax.startup.promise)
      return MathJax.startup.promise.then(() => document.fonts.ready).then(() => done('typeset'));
    if (Date.now() - start > 20000) return done('timeout');
    setTimeout(poll, 100);
  })();
})"""

INSPECT_PAGE = r"""(() => {
  const math = [...document.querySelectorAll('.math')];
  const visible = document.body.cloneNode(true);
  visible.querySelectorAll('pre, code, script, style, textarea, mjx-container, .sig').forEach(e => e.remove());
  const text = visible.textContent;
  const solutions = [...document.querySelectorAll('div.solution')];
  return {
    math: math.length,
    untypeset: math.filter(m => !m.querySelector('mjx-container')).length,
    containers: document.querySelectorAll('mjx-container').length,
    mathErrors: document.querySelectorAll('mjx-merror').length,
    rawMath: ['\\(', '\\)', '\\[', '$$'].filter(s => text.includes(s)),
    rawCommands: [...new Set((text + ' ' + document.title).match(/\\[A-Za-z]+|\w*_dot\b/g) || [])],
    exercises: document.querySelectorAll('div.exercise').length,
    solutions: solutions.length,
    solutionsWithToggle: solutions.filter(s => s.querySelector('button.toggle-button')).length,
    solutionsHidden: solutions.filter(s => s.classList.contains('toggle-hidden')).length,
    solutionsWithOutput: solutions.filter(s => s.querySelector('.cell_output')).length,
    images: [...document.images].filter(i => i.complete && i.naturalWidth > 0).length,
    brokenImages: [...document.images].filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.src),
  };
})()"""


MEASURE_WIDTHS = r"""(() => {
  // The text column, and everything in it that is wider: display math (the typeset formula itself,
  // not its scroll box), cell outputs, tables and images.
  const article = document.querySelector('article.bd-article') || document.querySelector('main') || document.body;
  const style = getComputedStyle(article);
  const column = article.clientWidth - parseFloat(style.paddingLeft) - parseFloat(style.paddingRight);
  const items = window.MathJax && MathJax.startup && MathJax.startup.document
    ? [...MathJax.startup.document.math] : [];
  const texOf = node => {
    const item = items.find(m => m.typesetRoot === node);
    return item ? item.math : (node.textContent || '');
  };
  // MathJax's assistive MathML is invisible but widens scrollWidth: leave it out while measuring
  const assistive = [...document.querySelectorAll('mjx-assistive-mml')];
  assistive.forEach(e => e.style.setProperty('display', 'none', 'important'));
  const wide = [];
  const check = (what, node, width) => {
    if (width > column + 1) wide.push({what, width: Math.round(width), text: texOf(node).slice(0, 120)});
  };
  article.querySelectorAll('mjx-container[display="true"]').forEach(c => {
    const m = c.querySelector('mjx-math');
    check('equation', c, m ? m.getBoundingClientRect().width : c.scrollWidth);
  });
  article.querySelectorAll('mjx-container:not([display="true"])').forEach(c => {
    check('inline math', c, c.getBoundingClientRect().width);
  });
  // inline math whose box hides what overflows it (the theme's span.math): nothing of it may be cut
  article.querySelectorAll('mjx-container:not([display="true"])').forEach(c => {
    const box = c.parentElement;
    const st = getComputedStyle(box);
    if (![st.overflowX, st.overflowY].some(v => v === 'hidden' || v === 'clip')) return;
    const cut = Math.max(box.scrollWidth - box.clientWidth, box.scrollHeight - box.clientHeight);
    if (cut > 1) wide.push({what: 'clipped inline math', width: Math.round(cut), text: texOf(c).slice(0, 120)});
  });
  article.querySelectorAll('.cell_output .output, .cell_output pre, table, img').forEach(e => {
    if (e.closest('mjx-container')) return;
    check(e.tagName.toLowerCase() === 'img' ? 'image' : 'output', e,
          Math.max(e.scrollWidth, e.getBoundingClientRect().width));
  });
  assistive.forEach(e => e.style.removeProperty('display'));
  return {column, wide};
})()"""


@pytest.fixture(scope="module")
def html(tmp_path_factory) -> Path:
    result = _load_builder().build_once(tmp_path_factory.getbasetemp() / "book")
    assert result.ok, "book build failed:\n" + result.log[-6000:]
    return result.html


@pytest.fixture(scope="module")
def browser():
    chromium = Chromium(CHROMIUM, host_rules="MAP * ~NOTFOUND")
    yield chromium
    chromium.close()


@pytest.fixture(scope="module")
def rendered(html, browser) -> dict[str, dict]:
    """Load every page once; record its requests, failures, errors and DOM inspection."""
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    pages = {}
    for name in _load_builder().toc_files():
        target = browser.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = browser.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        for domain in ("Page", "Network", "Runtime", "Log"):
            browser.send(f"{domain}.enable", session=session)
        browser.send("Emulation.setDeviceMetricsOverride",
                     {"width": 1280, "height": 1000, "deviceScaleFactor": 1, "mobile": False}, session)
        browser.events.clear()
        browser.send("Page.navigate", {"url": (html / f"{name}.html").as_uri()}, session)
        browser.wait_for_event("Page.loadEventFired")
        state = browser.evaluate(session, WAIT_FOR_MATHJAX)
        browser.drain(0.5)
        events = [e for e in browser.events if e.get("sessionId") == session]
        report = browser.evaluate(session, INSPECT_PAGE)
        report["widths"] = browser.evaluate(session, MEASURE_WIDTHS)
        report["mathjax"] = state
        report["requests"] = [e["params"]["request"]["url"] for e in events
                              if e.get("method") == "Network.requestWillBeSent"]
        report["failed"] = [e["params"] for e in events if e.get("method") == "Network.loadingFailed"]
        report["exceptions"] = [e["params"]["exceptionDetails"] for e in events
                                if e.get("method") == "Runtime.exceptionThrown"]
        report["console_errors"] = [e["params"] for e in events if e.get("method") == "Runtime.consoleAPICalled"
                                    and e["params"].get("type") == "error"]
        report["log_errors"] = [e["params"]["entry"] for e in events
                                if e.get("method") == "Log.entryAdded" and e["params"]["entry"]["level"] == "error"]
        shot = browser.send("Page.captureScreenshot", {"format": "png"}, session)
        (SCREENSHOTS / f"{name}.png").write_bytes(base64.b64decode(shot["data"]))
        if report["solutions"]:
            _screenshot_open_solution(browser, session, SCREENSHOTS / f"{name}-solution.png")
        browser.send("Target.closeTarget", {"targetId": target})
        pages[name] = report
    return pages


def _screenshot_open_solution(browser: Chromium, session: str, path: Path) -> None:
    """Open the first solution dropdown, scroll its exercise into view and take a screenshot."""
    browser.evaluate(session, """(() => {
      const sol = document.querySelector('div.solution');
      sol.querySelector('button.toggle-button').click();
      const ex = document.getElementById(sol.querySelector('p.admonition-title a').hash.slice(1));
      (ex || sol).scrollIntoView();
      return true;
    })()""")
    browser.drain(0.5)
    shot = browser.send("Page.captureScreenshot", {"format": "png"}, session)
    path.write_bytes(base64.b64decode(shot["data"]))


def test_every_page_loads_only_local_files(rendered):
    for name, page in rendered.items():
        assert page["requests"], f"{name}: no request recorded (was the page loaded?)"
        external = [u for u in page["requests"] if not u.startswith(("file://", "data:", "blob:", "about:"))]
        assert external == [], f"{name} requested {external}"
        assert page["failed"] == [], f"{name}: failed loads {page['failed']}"
        assert page["brokenImages"] == [], f"{name}: broken images {page['brokenImages']}"


def test_no_script_error_on_any_page(rendered):
    for name, page in rendered.items():
        assert page["exceptions"] == [], f"{name}: {page['exceptions']}"
        assert page["console_errors"] == [], f"{name}: {page['console_errors']}"
        assert page["log_errors"] == [], f"{name}: {page['log_errors']}"


def test_math_is_typeset_everywhere(rendered):
    for name, page in rendered.items():
        if page["math"] == 0:
            continue
        assert page["mathjax"] == "typeset", f"{name}: MathJax state {page['mathjax']}"
        assert page["untypeset"] == 0, f"{name}: {page['untypeset']} of {page['math']} formulas not typeset"
        assert page["containers"] >= page["math"], name
        assert page["mathErrors"] == 0, f"{name}: {page['mathErrors']} MathJax errors (unknown macro?)"
        assert page["rawMath"] == [], f"{name}: raw TeX left in the page text: {page['rawMath']}"


def test_no_tex_command_or_dot_name_in_the_visible_text(rendered):
    """Outside typeset math and code, a page shows no TeX command (``\\tilde``) and no ``theta_dot``.

    The text checked is the page's title and body with code, code output listings, API signatures and MathJax's
    output removed: a leak is a formula that was not typeset or a symbol name printed as text.
    """
    leaks = {name: page["rawCommands"] for name, page in rendered.items() if page["rawCommands"]}
    assert leaks == {}, f"raw TeX commands or _dot names in the visible text: {leaks}"


def test_nothing_is_wider_than_the_text_column(rendered):
    """At a 1280 px window every equation, cell output, table and image fits the text column."""
    for name, page in rendered.items():
        assert page["widths"]["column"] > 500, f"{name}: text column not found ({page['widths']})"
    wide = {name: page["widths"]["wide"] for name, page in rendered.items() if page["widths"]["wide"]}
    report = "\n".join(f"{name} (column {rendered[name]['widths']['column']:.0f} px): "
                       + "; ".join(f"{w['what']} {w['width']} px: {w['text']!r}" for w in items)
                       for name, items in wide.items())
    assert wide == {}, "wider than the text column:\n" + report
    for chapter in CHAPTERS:
        assert rendered[chapter]["math"] >= 20, f"{chapter}: only {rendered[chapter]['math']} formulas"


def test_the_mathjax_fonts_come_from_the_book(rendered):
    requests = rendered["ch03_rotations_2d"]["requests"]
    fonts = [u for u in requests if "/_static/mathjax/output/chtml/fonts/woff-v2/" in u]
    assert fonts and all(u.endswith(".woff") for u in fonts), requests


@pytest.mark.parametrize("chapter", CHAPTERS)
def test_exercises_and_hidden_computed_solutions_are_shown(rendered, chapter):
    page = rendered[chapter]
    assert page["exercises"] >= 3, page
    assert page["solutions"] >= 3, page
    assert page["solutionsWithToggle"] == page["solutions"], "every solution needs a dropdown button"
    assert page["solutionsHidden"] == page["solutions"], "solutions must start hidden"
    assert page["solutionsWithOutput"] == page["solutions"], "every solution is computed by a code cell"
    assert page["images"] >= 1, f"{chapter}: no plot rendered"


def test_screenshots_were_saved(rendered):
    for name in rendered:
        shot = SCREENSHOTS / f"{name}.png"
        assert shot.is_file() and shot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", shot
        assert shot.stat().st_size > 10_000, f"{shot} looks blank"


def test_the_width_and_leak_checks_catch_what_they_look_for(html, browser):
    """A page of the built book with its article replaced by known faults: the checks must see them."""
    source = (html / "ch03_rotations_2d.html").read_text(encoding="utf8")
    start = source.index('<article class="bd-article">')
    end = source.index("</article>", start)
    wide = r"\left[\begin{matrix}" + " & ".join([r"\sin{\left(\theta_{1} + \theta_{2} \right)}"] * 14) + r"\end{matrix}\right]"
    faults = (f'<div class="math notranslate nohighlight">\\[{wide}\\]</div>'
              f'<div class="math notranslate nohighlight">\\[x = 1\\]</div>'
              "<p>a leaked \\tilde\\omega and a name theta_dot in the text</p>"
              '<p>cut: <span class="math notranslate nohighlight" style="overflow: hidden; max-width: 40px">'
              "\\(a + b + c + d + e + f\\)</span></p>"
              '<div class="cell_output"><div class="output"><pre>' + "long line " * 200 + "</pre></div></div>")
    page = html / "_width_check.html"
    page.write_text(source[:start] + '<article class="bd-article">' + faults + source[end:], encoding="utf8")
    try:
        target = browser.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = browser.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        browser.send("Page.enable", session=session)
        browser.send("Emulation.setDeviceMetricsOverride",
                     {"width": 1280, "height": 1000, "deviceScaleFactor": 1, "mobile": False}, session)
        browser.send("Page.navigate", {"url": page.as_uri()}, session)
        browser.wait_for_event("Page.loadEventFired")
        assert browser.evaluate(session, WAIT_FOR_MATHJAX) == "typeset"
        report = browser.evaluate(session, INSPECT_PAGE)
        widths = browser.evaluate(session, MEASURE_WIDTHS)
        browser.send("Target.closeTarget", {"targetId": target})
    finally:
        page.unlink()
    assert {"\\tilde", "\\omega", "theta_dot"} <= set(report["rawCommands"]), report["rawCommands"]
    assert [w["what"] for w in widths["wide"]] == ["equation", "clipped inline math"], widths  # the printed text wraps
    assert widths["wide"][1]["width"] > 20 and "a + b" in widths["wide"][1]["text"]
    assert widths["wide"][0]["width"] > widths["column"] and "sin" in widths["wide"][0]["text"]
