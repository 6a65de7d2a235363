"""Live cells in headless Chromium: edit a model cell of the built book, derive and simulate it in the page.

The built book is served by a plain local HTTP server (Python's ``http.server``); every other host
name is mapped to nowhere. One page (chapter 4) is loaded once and its live cell is edited
several ways, because each load of the page starts Python in the browser anew:

* add a link to the pendulum, run: the rendered steps are the same LaTeX, in the same order, as
  mfm_sym derives in Python for that source; simulate: the generated JavaScript's final state
  equals the Python simulation (RK4, same dt) of the same model;
* a spatial two-joint crane-and-boom whose boom axis is changed from e2 to e1: the same checks;
* a typo, an unknown joint type, a non-unit axis: the package's message in the page;
* an endless loop: stopped by the timeout, the page answers meanwhile, Python restarts and the
  cell runs again.

It also checks that nothing is requested from another host, that the worker's own requests are
seen (so the check covers them), and that the console stays clean. The book is the full build of
tests/test_book_build.py when that ran first in the same session, else a build executing only
chapter 4 (the live cells do not need executed outputs); ``MFM_BOOK_HTML=<html folder>`` reuses an
earlier build. Needs Debian's ``chromium``.
"""

from __future__ import annotations

import functools
import http.server
import importlib.util
import json
import os
import random
import sys
import threading
import time
from pathlib import Path

import pytest

from chromium import CHROMIUM, SKIP_REASON, WEBGL_FLAGS, Chromium

REPO = Path(__file__).resolve().parents[1]
BOOK = REPO / "book"

pytestmark = pytest.mark.skipif(CHROMIUM is None, reason=SKIP_REASON)
pytest.importorskip("jupyter_book", reason="Jupyter Book 1 is in the book extra (pip install -e '.[book]')")


def _load(name: str, path: Path):
    if name not in sys.modules:
        spec = importlib.util.spec_from_file_location(name, path)
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        spec.loader.exec_module(module)
    return sys.modules[name]


builder = _load("mfm_book_build", BOOK / "build.py")


@pytest.fixture(scope="module")
def html(tmp_path_factory) -> Path:
    if os.environ.get("MFM_BOOK_HTML"):  # a book built before (book/build.py), to rerun these tests quickly
        return Path(os.environ["MFM_BOOK_HTML"])
    full = tmp_path_factory.getbasetemp() / "book"
    if (full / "build-result.json").is_file():  # the full build of test_book_build.py, with the live files
        result = builder.build_once(full)
    else:
        result = builder.build(tmp_path_factory.getbasetemp() / "live-book", only=["ch04_pendulum"], echo=False)
    assert result.ok, result.log[-6000:]
    assert (result.html / "_static" / "live" / "manifest.json").is_file()
    return result.html


class _Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@pytest.fixture(scope="module")
def server(html):
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(_Quiet, directory=str(html)))
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{httpd.server_address[1]}"
    httpd.shutdown()


@pytest.fixture(scope="module")
def browser():
    chromium = Chromium(CHROMIUM, WEBGL_FLAGS)  # the 3D view of Simulate draws with WebGL (SwiftShader)
    yield chromium
    chromium.close()


def _open(browser, url: str, before_load: str | None = None) -> str:
    """A tab at ``url`` with console, log and network recorded, also in the Web Workers it starts.

    Workers pause on start (``waitForDebuggerOnStart``) until :func:`_serve_workers` has switched
    on their recording, so even their first request is seen.
    """
    target = browser.send("Target.createTarget", {"url": "about:blank"})["targetId"]
    browser.tabs.append(target)
    session = browser.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
    for domain in ("Page", "Runtime", "Log", "Network"):
        browser.send(f"{domain}.enable", {}, session)
    # the book's service worker is left alone: paused for a debugger, it would hold the page's navigation
    browser.send("Target.setAutoAttach", {"autoAttach": True, "waitForDebuggerOnStart": True, "flatten": True,
                                          "filter": [{"type": "service_worker", "exclude": True}, {}]}, session)
    if before_load:
        browser.send("Page.addScriptToEvaluateOnNewDocument", {"source": before_load}, session)
    browser.send("Page.navigate", {"url": url}, session)
    browser.wait_for_event("Page.loadEventFired")
    return session


_workers: dict[str, str] = {}  # worker session -> its page's session


def _serve_workers(browser) -> None:
    """Switch on recording in every newly started worker, then let it run."""
    for event in list(browser.events):
        if event.get("method") == "Target.attachedToTarget":
            child = event["params"]["sessionId"]
            if child not in _workers:
                _workers[child] = event.get("sessionId")
                if event["params"]["targetInfo"].get("type") == "worker":    # not the book's service worker
                    for domain in ("Runtime", "Log", "Network"):
                        browser.send(f"{domain}.enable", {}, child)
                browser.send("Runtime.runIfWaitingForDebugger", {}, child)


def _wait(browser, session: str, expression: str, timeout: float, what: str = "") -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        _serve_workers(browser)
        if browser.evaluate(session, expression):
            return
        time.sleep(0.2)
    raise TimeoutError(f"page never satisfied {what or expression}")


def _sessions(page: str) -> list[str]:
    return [page, *(child for child, parent in _workers.items() if parent == page)]


@pytest.fixture(scope="module")
def page(browser, server):
    session = _open(browser, f"{server}/ch04_pendulum.html")
    assert browser.evaluate(session, "MFMLive.unavailable") == ""
    assert browser.evaluate(session, "MFMLive.cells.length") == 1
    browser.evaluate(session, "MFMLive.cells[0].open(), 1")
    return session


def _run(browser, session, source: str, kind: str = "run", timeout: float = 400) -> str:
    """Put ``source`` into the live cell, press Run (or Simulate), wait until it is done; the cell's state."""
    button = "runButton" if kind == "run" else "simButton"
    browser.evaluate(session, "(() => { const cell = MFMLive.cells[0]; cell.editor.value = " + json.dumps(source)
                     + f"; cell.{button}.click(); return 1; }})()")
    _wait(browser, session, "!MFMLive.cells[0].busy", timeout, f"the live cell to finish ({kind})")
    return browser.evaluate(session, "MFMLive.cells[0].cell.dataset.live")


RENDERED = """(() => {
  const out = MFMLive.cells[0].output;
  const steps = [...out.querySelectorAll('.live-step')];
  return {
    titles: steps.map(s => s.querySelector('h4').dataset.title),
    latex: steps.map(s => s.querySelector('.live-math').dataset.latex),
    math: out.querySelectorAll('.live-math').length,
    typeset: out.querySelectorAll('.live-math mjx-container').length,
    deferred: out.querySelectorAll('.live-math.live-deferred').length,
    errors: out.querySelectorAll('mjx-merror').length,
    error: (out.querySelector('.live-error') || {}).textContent || null,
  };
})()"""


def _python_derivation(source: str):
    """What mfm_sym derives in Python for the cell ``source``: the model it builds, derived."""
    import sympy as sp

    import mfm_sym
    from mfm_sym import DerivedModel, Model, derive, models

    ns = {"sp": sp, "NAMES": {}, "models": models, **{n: getattr(mfm_sym, n) for n in mfm_sym.__all__}}
    exec(compile(source, "<cell>", "exec"), ns)
    derived = [v for v in ns.values() if isinstance(v, DerivedModel)]
    return derived[-1] if derived else derive([v for v in ns.values() if isinstance(v, Model)][-1])


def _check_derivation_and_simulation(browser, session, source: str, seed: int):
    assert _run(browser, session, source) == "done", browser.evaluate(session, RENDERED)["error"]
    shown = browser.evaluate(session, RENDERED)
    dm = _python_derivation(source)
    assert shown["titles"] == [s.title + (f" (Eq. {s.eq})" if s.eq else "") for s in dm.derivation.steps]
    assert shown["latex"] == dm.derivation.to_latex()
    assert shown["math"] == shown["typeset"] > 0 and shown["errors"] == 0 and shown["deferred"] == 0

    # simulate with random parameters and initial state: the page's generated JS against Python's RK4
    rng = random.Random(seed)
    parameters = {p: round(rng.uniform(0.5, 2.0), 3) for p in dm.parameters}
    parameters["g"] = 9.81
    q0 = [round(rng.uniform(-1, 1), 3) for _ in dm.coordinates]
    u0 = [round(rng.uniform(-1, 1), 3) for _ in dm.speeds]
    with_options = source + f"\nsimulation = {{'t_end': 1.0, 'dt': 0.01, 'parameters': {parameters!r}, " \
                            f"'q0': {q0!r}, 'u0': {u0!r}}}\n"
    assert _run(browser, session, with_options) == "done"
    assert _run(browser, session, with_options, kind="simulate") == "done", browser.evaluate(session, RENDERED)
    sim = browser.evaluate(session, "MFMLive.cells[0].simulation")
    assert sim["steps"] == 100 and sim["y0"] == q0 + u0
    assert browser.evaluate(session, "MFMLive.cells[0].output.querySelectorAll('svg.live-plot polyline').length") \
        == len(dm.coordinates)

    from mfm_sym.simulation import simulate

    python = simulate(dm, 1.0, dt=0.01, method="rk4", parameters=parameters, initial=(q0, u0), energy=False)
    expected = [*python.q[-1], *python.u[-1]]
    assert sim["y"] == pytest.approx(expected, rel=1e-9, abs=1e-9)
    moved = max(abs(a - b) for a, b in zip(sim["y"], sim["y0"]))
    assert moved > 1e-3  # the comparison is about a state that really changed
    _check_drawn_poses(browser, session, dm, parameters, python)


def _check_drawn_poses(browser, session, dm, parameters, python):
    """The 3D view draws every body at E^(α) of Python's simulation, and every joint at its place, at a few times."""
    from mfm_sym.poses import BodyPoses, scene

    _wait(browser, session, "MFMLive.cells[0].view !== undefined && MFMLive.cells[0].view !== null", 30, "the 3D view")
    assert browser.evaluate(session, "MFMLive.cells[0].view.renderer.info.render.triangles") > 0
    times = browser.evaluate(session, "MFMLive.cells[0].view.times")
    poses = BodyPoses(dm, parameters)
    joints = scene(dm, parameters)["joints"]
    names = [b.name for b in dm.model.bodies]
    checked = 0
    for k in (0, len(times) // 3, len(times) - 1):
        drawn = browser.evaluate(session, f"(() => {{ const v = MFMLive.cells[0].view; v.show({k}); return v.drawn(); }})()")
        step = int(round(times[k] / python.dt))
        assert python.t[step] == pytest.approx(times[k], abs=1e-12)
        expected = dict(zip(names, poses.pose(python.t[step], python.q[step])))
        for name, (R, x) in expected.items():
            assert drawn["bodies"][name]["R"] == pytest.approx(R, abs=1e-9)
            assert drawn["bodies"][name]["x"] == pytest.approx(x, abs=1e-9)
        for j in joints:  # a joint is fixed in its parent's frame: x^(p) + R^(p) location, axis R^(p) a
            if j["kind"] == "free":
                continue
            Rp, xp = expected[j["parent"]] if j["parent"] else ([1, 0, 0, 0, 1, 0, 0, 0, 1], [0, 0, 0])
            point = [xp[i] + sum(Rp[3 * i + c] * j["location"][c] for c in range(3)) for i in range(3)]
            assert drawn["joints"][j["body"]]["point"] == pytest.approx(point, abs=1e-9)
            if j["axis"]:
                axis = [sum(Rp[3 * i + c] * j["axis"][c] for c in range(3)) for i in range(3)]
                assert drawn["joints"][j["body"]]["axis"] == pytest.approx(axis, abs=1e-9)
        checked += 1
    assert checked == 3


DOUBLE = '''pendulum = Model("pendulum", dim=2)
pendulum.add_body("bob", mass="m", inertia="J", joint=Revolute("theta"),
                  cm_offset=(0, "-l"))
pendulum.add_body("bob2", mass="m2", inertia="J2", parent="bob", joint=Revolute("theta2", location=(0, "-L")),
                  cm_offset=(0, "-l2"))
pendulum.set_gravity("g")
dm = derive(pendulum)
NAMES.update(dm.names)
print(pendulum)
'''

CRANE = '''crane = Model("crane_boom", dim=3)
crane.add_body("crane", mass="m2", inertia=("J21", "J22", "J23"),
               joint=Revolute("phi", axis=(0, 0, 1)), cm_offset=(0, 0, "c"))
crane.add_body("boom", mass="m3", inertia=("J31", "J32", "J33"), parent="crane",
               joint=Revolute("xi", axis={axis}, location=(0, 0, "d")), cm_offset=("b", 0, 0))
crane.set_gravity("g")
'''


def test_add_a_link_to_the_pendulum_derive_and_simulate_in_the_page(browser, page):
    _check_derivation_and_simulation(browser, page, DOUBLE, seed=4)


def test_change_the_boom_axis_derive_and_simulate_in_the_page(browser, page):
    _check_derivation_and_simulation(browser, page, CRANE.format(axis="(1, 0, 0)"), seed=11)
    e2 = _python_derivation(CRANE.format(axis="(0, 1, 0)"))
    shown = browser.evaluate(page, RENDERED)
    assert shown["latex"] != e2.derivation.to_latex()  # the edit really changed what the page shows


def test_the_3d_view_of_a_ready_model_turns_its_rotation_matrix_like_python(browser, page):
    """The heavy top (a ball joint, R^(1) in the state, the Lie-group step): drawn poses equal Python's."""
    from mfm_sym.simulation import simulate

    q0, u0 = [1, 0, 0, 0, 1, 0, 0, 0, 1], [0.7, -0.4, 9.0]
    source = f"model = models.heavy_top()\nsimulation = {{'t_end': 1.0, 'dt': 0.01, 'q0': {q0!r}, 'u0': {u0!r}}}\n"
    assert _run(browser, page, source) == "done"
    assert _run(browser, page, source, kind="simulate") == "done"
    parameters = browser.evaluate(page, "MFMLive.cells[0].simulation.parameters")
    dm = _python_derivation("model = models.heavy_top()\n")
    python = simulate(dm, 1.0, dt=0.01, method="lie-rk4", parameters=parameters, initial=(q0, u0), energy=False)
    _check_drawn_poses(browser, page, dm, parameters, python)


@pytest.mark.parametrize("source, words", [
    (CRANE.replace("Revolute(\"xi\"", "Revolut(\"xi\"").format(axis="(0, 1, 0)"),
     ["NameError", "Revolut", "did you mean 'Revolute'", "line 5"]),
    (CRANE.replace("joint=Revolute(\"phi\", axis=(0, 0, 1))", "joint=\"hinge\"").format(axis="(0, 1, 0)"),
     ["ModelError", "'hinge' is not a joint", "line 2"]),
    (CRANE.format(axis="(1, 1, 0)"), ["ModelError", "not a unit vector", "1.41421", "line 4"]),
    (CRANE.replace('("J31", "J32", "J33")', "(1, 1, 5)").format(axis="(0, 1, 0)"),
     ["ModelError", "triangle inequality", "line 4"]),  # a numeric check, which must not need numpy
    ("def f():\n    return f()\nf()\n", ["RecursionError", "maximum recursion depth", "line 2"]),
])
def test_a_students_mistake_shows_the_packages_message(browser, page, source, words):
    assert _run(browser, page, source) == "error"
    text = browser.evaluate(page, RENDERED)["error"]
    for word in words:
        assert word in text


def test_steps_are_shown_as_they_are_computed(browser, page):
    """The first step is on the page, typeset, before Python has derived the last one."""
    assert _run(browser, page, DOUBLE) == "done"
    cell = browser.evaluate(page, "(() => { const c = MFMLive.cells[0]; "
                                  "return {steps: c.stepSeconds, result: c.resultSeconds, n: c.result.steps.length}; })()")
    assert len(cell["steps"]) == cell["n"] > 10 and cell["steps"] == sorted(cell["steps"])
    assert cell["steps"][0] < cell["result"], cell


# run on a first visit: how many of the sympy modules imported at the start were loaded from the
# build's bytecode.zip (an unchecked-hash .pyc, flags 1) rather than compiled in the page (flags 0)
_PRECOMPILED = """import importlib.util, sys
site = [p for p in sys.path if p.endswith("/site-packages")][0]
imported = [m.__file__ for m in list(sys.modules.values()) if (getattr(m, "__file__", None) or "").startswith(site + "/sympy/")]
def flags(source):
    with open(importlib.util.cache_from_source(source), "rb") as pyc:
        return int.from_bytes(pyc.read(8)[4:8], "little")
print("precompiled", len(imported), sum(flags(f) == 1 for f in imported))
model = models.planar_pendulum()
"""

_SNAPSHOT_KEYS = "caches.open('mfm-python-snapshot').then((c) => c.keys()).then((keys) => keys.map((r) => r.url))"

# the stored snapshot with its Pyodide build id changed (bytes 16-47 of the header), as after an
# update of Pyodide, and an entry of another build of the book beside it
_STALE_SNAPSHOT = """(async () => {
  const cache = await caches.open('mfm-python-snapshot');
  const [key] = await cache.keys();
  const bytes = new Uint8Array(await (await cache.match(key)).arrayBuffer());
  for (let k = 16; k < 48; k++) bytes[k] ^= 0xff;
  await cache.put(key, new Response(bytes));
  await cache.put(new URL('0000000000000000.bin', key.url).href, new Response(new Uint8Array(8)));
  return (await cache.keys()).length;
})()"""


def test_a_second_visit_starts_from_the_snapshot_and_works_offline(browser, html):
    """A first visit stores a memory snapshot of Python after its imports; the second visit, with the
    server gone, is served by the service worker, restores Python from the snapshot and derives.
    A stale snapshot (another Pyodide build) is dropped, Python starts anew and a new one is stored,
    and another build's entry is deleted; the visit after that uses the new snapshot. The first visit
    imports sympy from the bytecode the build compiled (bytecode.zip), compiling none of it."""
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(_Quiet, directory=str(html)))
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    url = f"http://127.0.0.1:{httpd.server_address[1]}/ch04_pendulum.html"
    phases, keys = [], []
    try:
        for visit in ("first", "offline", "stale", "after the rebuild"):
            session = _open(browser, url)
            browser.evaluate(session, "MFMLive.cells[0].open(), 1")
            source = _PRECOMPILED if visit == "first" else "model = models.planar_pendulum()"
            assert _run(browser, session, source) == "done", visit
            if visit == "first":
                words = browser.evaluate(session, "MFMLive.cells[0].result.stdout").split()
                assert words[0] == "precompiled" and int(words[1]) > 300 and words[1] == words[2], words
            phases.append(browser.evaluate(session, "MFMLive.loadPhases"))
            if phases[-1]["snapshot"] in ("made", "rebuilt"):
                _wait(browser, session, "MFMLive.snapshotStored === true", 120, "the snapshot stored")
            keys.append(browser.evaluate(session, _SNAPSHOT_KEYS))
            if visit == "first":
                _wait(browser, session, "navigator.serviceWorker.controller !== null", 30, "the service worker")
                time.sleep(2)                   # the service worker stores the live files
                httpd.shutdown()
                httpd.server_close()            # refused at once, not queued: offline
            if visit == "offline":
                assert browser.evaluate(session, _STALE_SNAPSHOT) == 2
    finally:
        httpd.server_close()
    assert [p["snapshot"] for p in phases] == ["made", "used", "rebuilt", "used"], phases
    assert "build id mismatch" in phases[2]["snapshotError"], phases[2]
    assert all(len(k) == 1 and k[0].endswith(".bin") for k in keys), keys     # one build, one snapshot
    assert keys[0] == keys[2] and "0000000000000000" not in keys[2][0], keys


def test_a_large_step_is_typeset_only_on_request(browser, page):
    browser.evaluate(page, "MFMLive.largeStep = 300, 1")
    try:
        assert _run(browser, page, DOUBLE) == "done"
    finally:
        browser.evaluate(page, "MFMLive.largeStep = 20000, 1")
    shown = browser.evaluate(page, RENDERED)
    assert 0 < shown["deferred"] < shown["math"] and shown["typeset"] == shown["math"] - shown["deferred"]
    browser.evaluate(page, "MFMLive.cells[0].output.querySelector('.live-typeset').click(), 1")
    _wait(browser, page, "MFMLive.cells[0].output.querySelectorAll('.live-math.live-deferred mjx-container, "
                         ".live-math:not(.live-deferred) mjx-container').length > " + str(shown["typeset"]), 30)
    after = browser.evaluate(page, RENDERED)
    assert after["deferred"] == shown["deferred"] - 1 and after["typeset"] == shown["typeset"] + 1
    assert after["latex"] == shown["latex"] and after["errors"] == 0


def test_an_endless_loop_is_stopped_the_page_answers_and_python_restarts(browser, page):
    loads = browser.evaluate(page, "MFMLive.loads")
    browser.evaluate(page, "MFMLive.timeoutSeconds = 8, 1")
    try:
        browser.evaluate(page, "MFMLive.cells[0].editor.value = 'while True:\\n    pass\\n'; "
                               "MFMLive.cells[0].runButton.click(); 1")
        _wait(browser, page, "MFMLive.cells[0].busy", 10)
        assert browser.evaluate(page, "1 + 1", timeout=5) == 2  # the page answers while the loop runs
        _wait(browser, page, "!MFMLive.cells[0].busy", 30, "the timeout to stop the loop")
        assert "stopped after 8 s" in browser.evaluate(page, RENDERED)["error"]
    finally:
        browser.evaluate(page, "MFMLive.timeoutSeconds = 300, 1")
    assert _run(browser, page, DOUBLE) == "done"
    assert browser.evaluate(page, "MFMLive.loads") == loads + 1


def test_the_stop_button_stops_a_running_cell_at_once(browser, page):
    loads = browser.evaluate(page, "MFMLive.loads")
    browser.evaluate(page, "MFMLive.cells[0].editor.value = 'while True:\\n    pass\\n'; "
                           "MFMLive.cells[0].runButton.click(); 1")
    _wait(browser, page, "MFMLive.cells[0].busy", 10)
    browser.evaluate(page, "MFMLive.cells[0].stopButton.click(), 1")
    _wait(browser, page, "!MFMLive.cells[0].busy", 5, "Stop to end the run")
    assert "stopped: Python was restarted" in browser.evaluate(page, RENDERED)["error"]
    assert _run(browser, page, DOUBLE) == "done"
    assert browser.evaluate(page, "MFMLive.loads") == loads + 1


def test_nothing_left_the_local_host_and_the_console_is_clean(browser, page, server):
    sessions = _sessions(page)
    assert len(sessions) >= 4  # the page and three workers (after the endless loop and after Stop)
    requests = [url for s in sessions for url in browser.requests(s)]
    assert [u for u in requests if not u.startswith(server + "/")] == []
    for needed in ("pyodide.asm.wasm", "python_stdlib.zip", "sympy-1.14.0-py3-none-any.whl", "mfm_sym-"):
        assert any(needed in u for u in requests), f"the worker's request for {needed} was not recorded"
    # the one 404 allowed is the browser's own request for /favicon.ico (the book has none)
    network_errors = [e["params"]["entry"] for e in browser.events
                      if e.get("method") == "Log.entryAdded" and e.get("sessionId") in sessions
                      and e["params"]["entry"].get("level") == "error" and e["params"]["entry"].get("source") == "network"]
    assert [e for e in network_errors if not e.get("url", "").endswith("/favicon.ico")] == []
    assert [p for s in sessions for p in browser.problems(s) if not p.startswith("log (network)")] == []


@pytest.mark.parametrize("chapter", ["ch03_rotations_2d", "ch04_pendulum", "ch05_planar_multibody", "ch07_se3_chains",
                                     "ch08_variations_hamilton", "ch09_rigid_body", "ch10_heavy_top", "ch11_ship_crane"])
def test_every_deriving_chapter_page_has_its_live_cell_and_the_loader(html, chapter):
    page = (html / f"{chapter}.html").read_text(encoding="utf8")
    assert page.count("tag_live-model") == 1
    assert '<script defer="defer" src="_static/live/live.js' in page and "_static/live/live.css" in page


def test_from_file_url_the_button_says_why_it_is_unavailable(browser, html):
    session = browser.open((html / "ch04_pendulum.html").as_uri())
    button = browser.evaluate(session, "(() => { const b = document.querySelector('.live-open'); "
                                       "return [b.disabled, b.title, document.querySelector('.live-unavailable').textContent]; })()")
    assert button[0] is True and "served over HTTP" in button[1] and button[1] == button[2]


def test_without_webassembly_the_button_says_why(browser, server):
    session = _open(browser, f"{server}/ch11_ship_crane.html", before_load="delete globalThis.WebAssembly;")
    assert browser.evaluate(session, "typeof WebAssembly") == "undefined"
    reason = browser.evaluate(session, "document.querySelector('.live-open').title")
    assert "need WebAssembly" in reason
    assert browser.evaluate(session, "document.querySelector('.live-open').disabled") is True
    assert browser.evaluate(session, "document.querySelectorAll('mjx-container').length") > 0  # the static book works
