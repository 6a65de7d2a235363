"""The 3D web view in headless Chromium: loads cleanly, renders, and integrates like Python.

Chromium is driven through the DevTools protocol over a pipe (``--remote-debugging-pipe``), so
no extra Python package is needed. The page is opened from ``file://`` (and once over a local
http server on 127.0.0.1) with every host name mapped to nowhere; the test records console
messages, exceptions and every request the page makes. WebGL in headless Chromium runs on the
SwiftShader software renderer (``--use-angle=swiftshader --enable-unsafe-swiftshader``).
A screenshot is kept in ``artifacts/screenshots/``.

Needs Debian's ``chromium`` package (``apt-get install -y chromium``); skipped only when it is
absent. Building the page needs no Node.js (the bundle ships in the package).
"""

from __future__ import annotations

import base64
import functools
import http.server
import io
import json
import math
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from chromium import CHROMIUM, SKIP_REASON, WEBGL_FLAGS, Chromium, PageScriptError
from mfm_sym import webview

REPO = Path(__file__).resolve().parents[1]
SCREENSHOTS = REPO / "artifacts" / "screenshots"


pytestmark = [pytest.mark.skipif(CHROMIUM is None, reason=SKIP_REASON)]

WINDOW = (1280, 800)
PANEL_WIDTH = 350  # px, mfm_sym/web/src/style.css #panel


# ------------------------------------------------------------------ a minimal DevTools client


# ------------------------------------------------------------------ fixtures
@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """The page without and with an embedded Python trajectory, and that trajectory."""
    root = tmp_path_factory.mktemp("webview")
    traj_path = webview.export_trajectory(root / "trajectory.json", t_end=6.0, dt=0.01, method="lie-rk4",
                                          record_every=5)
    plain = webview.build_page(root / "plain")
    embedded = webview.build_page(root / "embedded", trajectory=traj_path)
    return {"plain": plain, "embedded": embedded, "trajectory": traj_path, "root": root}


@pytest.fixture(scope="module")
def browser():
    b = Chromium(CHROMIUM, WEBGL_FLAGS, window=WINDOW)
    yield b
    b.close()


@pytest.fixture(autouse=True)
def _close_tabs(request):
    yield
    if "browser" in request.fixturenames:
        request.getfixturevalue("browser").close_tabs()


def _open_ready(browser: Chromium, url: str) -> str:
    session = browser.open(url)
    browser.wait_until(session, "!!(window.mfmTest && window.mfmTest.framesRendered > 10)", what="10 frames rendered")
    return session


def _png_pixels(png: bytes) -> np.ndarray:
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=float)


# ------------------------------------------------------------------ tests
def test_page_loads_renders_and_fetches_nothing(browser, built):
    session = _open_ready(browser, built["plain"].as_uri())
    t0 = browser.evaluate(session, "window.mfmTest.time")
    time.sleep(1.0)
    assert browser.evaluate(session, "window.mfmTest.time") > t0, "the simulation does not advance while playing"
    frames = browser.evaluate(session, "window.mfmTest.framesRendered")
    assert frames > 10
    browser.evaluate(session, "window.mfmTest.pause()")
    time.sleep(0.3)  # a frame or two with the ship still
    where = browser.evaluate(session, "window.mfmTest.shipScreenPosition()")
    shot = browser.send("Page.captureScreenshot", {"format": "png"}, session)["data"]
    png = base64.b64decode(shot)
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    (SCREENSHOTS / "webview_ship_crane.png").write_bytes(png)
    pixels = _png_pixels(png)
    scene = pixels[:, : pixels.shape[1] - PANEL_WIDTH - 10]  # the 3D view only, not the control panel
    colours = len(np.unique(scene.reshape(-1, 3), axis=0))
    assert scene.std() > 10 and colours > 200, f"the 3D view looks blank (std {scene.std():.1f}, {colours} colours)"
    # the ship is drawn where it should be: around its centre of mass the colours are not the sea's
    x, y = int(round(where["x"])), int(round(where["y"]))
    assert 0 < x < scene.shape[1] and 0 < y < scene.shape[0], where
    sea = scene[-20:, :20].reshape(-1, 3).mean(axis=0)  # bottom-left corner: open sea
    around = scene[y - 6: y + 7, x - 6: x + 7].reshape(-1, 3)
    assert np.median(np.linalg.norm(around - sea, axis=1)) > 40, (around.mean(axis=0), sea)
    # the WebGL canvas itself has content (not only the page around it)
    spread = browser.evaluate(session, """(() => {
        const c = document.querySelector('#view canvas');
        const g = c.getContext('webgl2') || c.getContext('webgl');
        const w = g.drawingBufferWidth, h = g.drawingBufferHeight, px = new Uint8Array(w * h * 4);
        g.readPixels(0, 0, w, h, g.RGBA, g.UNSIGNED_BYTE, px);
        let lo = 255, hi = 0;
        for (let i = 0; i < px.length; i += 4) { const v = px[i] + px[i + 1] + px[i + 2]; lo = Math.min(lo, v); hi = Math.max(hi, v); }
        return [w, h, hi - lo];
    })()""")
    assert spread[0] > 300 and spread[1] > 300 and spread[2] > 200, spread
    assert browser.problems(session) == []
    urls = browser.requests(session)
    assert urls and all(u.startswith(("file://", "data:", "blob:")) for u in urls), urls


def test_page_over_local_http_server(browser, built):
    directory = built["plain"].parent
    handler = functools.partial(_QuietHandler, directory=str(directory))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        base = f"http://127.0.0.1:{server.server_address[1]}/"
        session = _open_ready(browser, base + built["plain"].name)
        assert browser.problems(session) == []
        urls = browser.requests(session)
        assert urls == [base + built["plain"].name], urls  # one request: the page itself
    finally:
        server.shutdown()
        server.server_close()


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):  # keep pytest output clean
        pass


def test_generated_integrator_matches_python_to_1e_9_over_60_s(browser, built):
    """Over 60 s the page's fourth-order SO(3) step (dt = 0.01 s) agrees with Python's lie-rk4 on the same
    grid and with a tight adaptive Python run, both to 1e-9 rad (and 1e-9 m)."""
    session = _open_ready(browser, built["plain"].as_uri())
    js = browser.evaluate(session, "window.mfmTest.simulate(60, 0.01)")
    assert js["steps"] == 6000 and abs(js["t"] - 60) < 1e-9
    from mfm_sym.simulation import simulate

    p = webview.page_parameters()
    got = np.array([js["roll"], js["pitch"], js["yaw"]])
    same = simulate(webview.derived_model(), t_end=60.0, dt=0.01, method="lie-rk4", parameters=p, energy=False,
                    record_every=6000)
    tight = simulate(webview.derived_model(), t_end=60.0, dt=None, method="solve_ivp", parameters=p,
                     rtol=1e-12, atol=1e-14, energy=False)
    for ref in (same, tight):
        expected = ref.roll_pitch_yaw("ship")[-1]
        assert np.max(np.abs(expected)) > 5e-3, "the reference run barely moves; the comparison would be weak"
        np.testing.assert_allclose(got, expected, rtol=0, atol=1e-9)
        np.testing.assert_allclose(js["x"], ref.q[-1, :3], rtol=0, atol=1e-9)
    R = np.array(js["R"]).reshape(3, 3)
    assert np.max(np.abs(R.T @ R - np.eye(3))) < 1e-12  # R stays on SO(3)


def test_page_reproduces_chapter_13s_run(browser, built):
    """The page's defaults are chapter 13's parameters and its step is lie-rk4: run headless with the
    chapter's Δt = 0.05 s it reproduces mfm_sym.thesis.beyond.at_sea_run (the chapter's full run) at 60 s."""
    from mfm_sym.thesis import beyond

    session = _open_ready(browser, built["plain"].as_uri())
    js = browser.evaluate(session, "window.mfmTest.simulate(60, 0.05)")
    chapter = beyond.at_sea_run(t_end=60.0, dt=0.05, torques=False)
    assert np.abs(chapter.angles[-1]).max() > 5e-3
    np.testing.assert_allclose([js["roll"], js["pitch"], js["yaw"]], chapter.angles[-1], rtol=0, atol=1e-9)
    np.testing.assert_allclose(js["x"], chapter.x[-1], rtol=0, atol=1e-9)


def test_generated_step_is_the_scheme_it_says(browser, built):
    """The page's step is Python's lie-rk4 (Runge–Kutta–Munthe-Kaas, mfm_sym.simulation.integrators),
    step for step, with the package's lambdified equations: agreement to round-off over 80 steps."""
    from mfm_sym.simulation.integrators import ModelSystem, lie_rk4_step

    session = _open_ready(browser, built["plain"].as_uri())
    params = {"phi_rate": 0.4, "A": 0.6, "T_boom": 9.0, "hs": 0.0}
    dt, seconds = 0.05, 4.0
    js = browser.evaluate(session, f"window.mfmTest.simulate({seconds}, {dt}, {json.dumps(params)})")
    numeric = webview.derived_model().numeric
    system = ModelSystem(numeric, webview.page_parameters(params))
    rotations, y = system.layout.split(np.concatenate([numeric.initial_configuration(), np.zeros(len(numeric.speeds))]))
    for k in range(int(round(seconds / dt))):
        rotations, y = lie_rk4_step(system, k * dt, dt, rotations, y)
    np.testing.assert_allclose(js["state"], system.layout.join(rotations, y), rtol=0, atol=1e-10)


def test_static_trim_under_a_still_boom(browser, built):
    """Boom still along the bow (A = 0, φ̇ = 0): the ship settles at the trim where the restoring moment
    Δ g GMl sin θ balances the boom's weight, tan θ = m3 c1 / (Δ GMl − m2 h3 − m3 z_b), z_b = h3 + d3 + c3;
    no roll and no yaw (closed form, independent of the derivation)."""
    session = _open_ready(browser, built["plain"].as_uri())
    js = browser.evaluate(session, 'window.mfmTest.simulate(80, 0.02, {"A": 0, "phi_rate": 0})')
    p = webview.page_parameters()
    delta = p["m1"] + p["m2"] + p["m3"]
    z_b = p["h3"] + p["d3"] + p["c3"]
    theta = math.atan(p["m3"] * p["c1"] / (delta * p["GMl"] - p["m2"] * p["h3"] - p["m3"] * z_b))
    assert theta > 5e-4
    assert abs(js["pitch"] - theta) < 1e-3 * theta, (js["pitch"], theta)
    assert abs(js["roll"]) < 1e-12 and abs(js["yaw"]) < 1e-12


def test_natural_roll_period_readout_and_gmt_slider(browser, built):
    """The panel shows roll_readout's natural period and damping ratio (crane and boom along the bow, a
    grid point of the page's table) and the load periods; moving the GMt slider to 3.7 m restarts the run,
    changes the read-out and flags the resonance with 2ω + φ̇."""
    from mfm_sym.thesis import beyond
    from mfm_sym.thesis.roll_mode import roll_readout

    session = _open_ready(browser, built["plain"].as_uri())
    shown = browser.evaluate(session, "window.mfmTest.periods()")
    bow = roll_readout(webview.page_parameters())
    assert abs(shown["roll"] - bow["natural_period"]) < 1e-12 and shown["shown"] == f"{bow['natural_period']:.2f}"
    assert shown["damping"] == f"{bow['damping_ratio']:.3f}" and shown["now"] not in ("", "–")
    for key, value in beyond.excitation_periods(webview.page_parameters()).items():
        assert abs(shown["loads"][key] - value) < 1e-12 * value, key
    assert browser.evaluate(session, "document.getElementById('resonance').textContent") == ""
    # the payload's and the playback page's controls are not shown on this page
    for hidden in ("L_rope-row", "playback-controls", "playback-info"):
        assert browser.evaluate(session, f"document.getElementById('{hidden}').getBoundingClientRect().height") == 0
    assert browser.evaluate(session, "document.getElementById('roll-line').getBoundingClientRect().height") > 0
    browser.evaluate(session, """(() => { const r = document.getElementById('GMt_range'); r.value = '3.7';
                                        r.dispatchEvent(new Event('input')); r.dispatchEvent(new Event('change')); })()""")
    assert browser.evaluate(session, "window.mfmTest.parameters()")["GMt"] == 3.7
    soft = roll_readout(webview.page_parameters({"GMt": 3.7}))
    shown_soft = float(browser.evaluate(session, "document.getElementById('roll-period').textContent"))
    assert abs(shown_soft - soft["natural_period"]) <= 0.005 + webview.ROLL_TABLE_TOLERANCE["period"] * soft["natural_period"]
    assert "2ω+φ̇" in browser.evaluate(session, "document.getElementById('resonance').textContent")
    # the read-out at the angles of the moment: the table at the crane's φ and the boom's ξ now
    c = browser.evaluate(session, "window.mfmTest.seek(7.3)")
    now = roll_readout(webview.page_parameters({"GMt": 3.7}), c["joints"]["phi"], c["joints"]["xi"])
    text = browser.evaluate(session, "document.getElementById('roll-now').textContent")
    T_text, zeta_text = text.split(" s, ζ ")
    tol = webview.ROLL_TABLE_TOLERANCE  # 3.7 m lies between the table's GMt nodes: interpolated
    assert abs(float(T_text) - now["natural_period"]) <= 0.005 + tol["period"] * now["natural_period"], (text, now)
    assert abs(float(zeta_text) - now["damping_ratio"]) <= 0.0005 + tol["damping_ratio"], (text, now)
    # restoring off: no roll stiffness, no read-out
    browser.evaluate(session, """(() => { const h = document.getElementById('hs'); h.checked = false;
                                        h.dispatchEvent(new Event('change')); })()""")
    assert browser.evaluate(session, "document.getElementById('roll-period').textContent") == "none (no restoring)"
    assert browser.problems(session) == []


def test_roll_readout_table_is_roll_readout(browser, built):
    """The page's read-out is mfm_sym.thesis.roll_mode.roll_readout: at the table's grid points to 1e-12 (the
    periods in s, the damping ratio), between them (random φ over two turns, ξ within ±81°, GMt in the page's
    range) within webview.ROLL_TABLE_TOLERANCE; nothing outside the table or with restoring off."""
    from mfm_sym.thesis.roll_mode import roll_readout

    session = _open_ready(browser, built["plain"].as_uri())
    table = browser.evaluate(session, "window.mfmTest.rollTable()")
    assert table == webview.roll_table() and table["phi_symmetry"] == "quarter"
    assert webview.page_parameters()["GMt"] in table["GMt"]  # the page's starting GMt is a grid point
    lo, hi = (float(browser.evaluate(session, f"document.getElementById('GMt').{a}")) for a in ("min", "max"))
    assert (table["GMt"][0], table["GMt"][-1]) == (lo, hi)  # the table covers the field's range
    p = webview.page_parameters()
    ph, xi, G = table["phi"], table["xi"], table["GMt"]
    nodes = [(ph[0], xi[0], G[0]), (ph[-1], xi[-1], G[-1]), (ph[3], xi[6], G[7]), (ph[8], xi[2], G[1]),
             (ph[5], xi[11], G[12]), (ph[1], xi[9], G[4])]
    rng = np.random.default_rng(20261224)
    between = [(float(rng.uniform(-2 * math.pi, 2 * math.pi)), float(rng.uniform(xi[0], xi[-1])),
                float(rng.uniform(G[0], G[-1]))) for _ in range(24)]
    got = browser.evaluate(session, f"window.mfmTest.rollReadouts({json.dumps(nodes + between)})")
    tol = webview.ROLL_TABLE_TOLERANCE
    for (phi, x, GMt), js in zip(nodes + between, got):
        ref = roll_readout({**p, "GMt": GMt}, phi, x)
        at_node = (phi, x, GMt) in nodes
        for key in ("period", "natural_period", "damping_ratio"):
            bound = 1e-12 if at_node else (tol["damping_ratio"] if key == "damping_ratio" else tol["period"] * ref[key])
            assert abs(js[key] - ref[key]) <= bound, (key, phi, x, GMt, js[key], ref[key])
    outside = [(0.3, xi[-1] + 0.01, 5.0), (0.3, 0.2, G[0] - 0.01), (0.3, 0.2, G[-1] + 0.01), (float("nan"), 0.0, 5.0)]
    assert browser.evaluate(session, f"window.mfmTest.rollReadouts({json.dumps(outside)})") == [None] * 4
    assert browser.evaluate(session, "window.mfmTest.rollReadouts([[0.3, 0.2, 5.0]], 0)") == [None]
    assert browser.problems(session) == []


def test_invalid_value_is_reported_next_to_its_field_and_the_run_goes_on(browser, built):
    session = _open_ready(browser, built["plain"].as_uri())
    before = browser.evaluate(session, "window.mfmTest.parameters()")
    for field, text in (("A_deg", "500"), ("GMt", "-2"), ("T_boom", "")):
        browser.evaluate(session, f"""(() => {{ const e = document.getElementById('{field}'); e.value = '{text}';
                                            e.dispatchEvent(new Event('change')); }})()""")
        box = browser.evaluate(session, f"""(() => {{
            const m = document.getElementById('{field}-msg'), i = document.getElementById('{field}');
            const r = m.getBoundingClientRect(), s = i.getBoundingClientRect();
            return {{hidden: m.hidden, text: m.textContent, top: r.top, bottom: r.bottom, inputBottom: s.bottom,
                     invalid: i.getAttribute('aria-invalid'), height: window.innerHeight}}; }})()""")
        assert not box["hidden"] and "enter a number from" in box["text"] and "the run goes on" in box["text"], box
        assert box["invalid"] == "true"
        assert 0 <= box["top"] and box["bottom"] <= box["height"], box  # visible without scrolling
        assert box["top"] - box["inputBottom"] < 40, box  # right under its field
    assert browser.evaluate(session, "window.mfmTest.parameters()") == before  # the run keeps its values
    t0 = browser.evaluate(session, "window.mfmTest.time")
    time.sleep(0.5)
    assert browser.evaluate(session, "window.mfmTest.time") > t0  # and keeps running
    browser.evaluate(session, """(() => { const e = document.getElementById('A_deg'); e.value = '20';
                                        e.dispatchEvent(new Event('change')); })()""")
    assert browser.evaluate(session, "document.getElementById('A_deg-msg').hidden")
    assert abs(browser.evaluate(session, "window.mfmTest.parameters()")["A"] - math.radians(20)) < 1e-15
    assert browser.problems(session) == []


@pytest.mark.parametrize("width", [640, 676, 820])  # 676: the book's column at 1280 px
def test_embedded_size_shows_scene_and_panel(browser, built, width):
    """At the size the book embeds the page (its column at a 1280 px window, webview.EMBED_HEIGHT tall)
    the scene and the panel sit side by side, and the controls, period line, read-outs and plot are visible."""
    session = _open_ready(browser, built["plain"].as_uri())
    browser.send("Emulation.setDeviceMetricsOverride", {"width": width, "height": webview.EMBED_HEIGHT,
                                                        "deviceScaleFactor": 1, "mobile": False}, session)
    time.sleep(0.3)
    boxes = browser.evaluate(session, """(() => Object.fromEntries(['view', 'panel', 'phi_rate', 'GMt', 'periods',
        'readout', 'plot'].map((id) => { const r = document.getElementById(id).getBoundingClientRect();
        return [id, [r.left, r.top, r.right, r.bottom]]; })))()""")
    view, panel = boxes["view"], boxes["panel"]
    assert view[2] - view[0] >= 300 and view[3] - view[1] >= 0.9 * webview.EMBED_HEIGHT, boxes
    assert panel[0] >= view[2] - 1, boxes  # side by side
    for key in ("phi_rate", "GMt", "periods", "readout", "plot"):
        left, top, right, bottom = boxes[key]
        assert 0 <= top and bottom <= webview.EMBED_HEIGHT and right <= width, (key, boxes[key])
    shot = browser.send("Page.captureScreenshot", {"format": "png"}, session)["data"]
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    (SCREENSHOTS / f"webview_embedded_{width}px.png").write_bytes(base64.b64decode(shot))


def test_open_in_new_tab_button(browser, built, tmp_path):
    """The book's embed (webview.embed_html): the button opens the page in a new tab (a blob: URL), with
    no error on the host page (an inline onclick would see document.URL, a string, as URL)."""
    page = built["plain"].read_text(encoding="utf-8")
    host = tmp_path / "host.html"
    host.write_text("<!DOCTYPE html><html><head><meta charset='utf-8'></head><body><main style='max-width: 760px'>"
                    + webview.embed_html(page) + "</main></body></html>", encoding="utf-8")
    session = browser.open(host.as_uri())
    browser.send("Target.setDiscoverTargets", {"discover": True})
    try:
        result = browser.send("Runtime.evaluate", {"expression": "document.getElementById('mfm-web-view-open').click()",
                                                   "userGesture": True, "awaitPromise": True}, session)
        assert "exceptionDetails" not in result, result
        deadline = time.monotonic() + 20
        opened = None
        while opened is None and time.monotonic() < deadline:
            event = browser.wait_for_event("Target.targetCreated", timeout=max(0.1, deadline - time.monotonic()))
            info = event["params"]["targetInfo"]
            if info["type"] == "page" and info["url"].startswith("blob:"):
                opened = info
            elif info["type"] == "page" and info.get("openerId"):
                opened = info
        assert opened is not None, "no new tab opened"
        browser.tabs.append(opened["targetId"])
        url = opened["url"]
        while not url.startswith("blob:") and time.monotonic() < deadline:  # the new tab navigates to the page
            time.sleep(0.2)
            url = next(t["url"] for t in browser.send("Target.getTargets")["targetInfos"]
                       if t["targetId"] == opened["targetId"])
        assert url.startswith("blob:"), url
        browser.drain(1.0)
        assert browser.problems(session) == []
    finally:
        browser.send("Target.setDiscoverTargets", {"discover": False})


def test_python_trajectory_played_side_by_side(browser, built):
    """The embedded Python trajectory is shown next to the page's own run; at the samples they agree to 1e-6 rad."""
    session = _open_ready(browser, built["embedded"].as_uri())
    assert browser.problems(session) == []
    traj = json.loads(built["trajectory"].read_text())
    for t in (1.0, 3.5, 6.0):
        c = browser.evaluate(session, f"window.mfmTest.seek({t})")
        k = int(np.argmin(np.abs(np.array(traj["t"]) - t)))
        assert abs(traj["t"][k] - t) < 1e-9
        expected = [traj["roll"][k], traj["pitch"][k], traj["yaw"][k]]
        np.testing.assert_allclose(c["python"], expected, rtol=0, atol=1e-12)  # the page reads the file right
        np.testing.assert_allclose(c["browser"], expected, rtol=0, atol=1e-6)  # and its own run agrees
        assert abs(c["lastSample"]["t"] - t) < 1e-12  # the difference shown is taken at this very sample
        np.testing.assert_allclose(c["lastSample"]["browser"], c["browser"], rtol=0, atol=0)
        np.testing.assert_allclose(c["lastSample"]["python"], expected, rtol=0, atol=0)
        # the prescribed motions the page draws: φ = φ̇ t, ξ = A sin(2π t / T)
        p = traj["parameters"]
        assert abs(c["joints"]["phi"] - p["phi_rate"] * t) < 1e-12
        assert abs(c["joints"]["xi"] - p["A"] * math.sin(2 * math.pi * t / p["T_boom"])) < 1e-12
    readouts = browser.evaluate(session, "window.mfmTest.readouts()")
    assert readouts["roll"]["python"] not in ("", "–") and readouts["t"]["python"] == "6.00"
    assert abs(float(readouts["roll"]["browser"]) - float(readouts["roll"]["python"])) < 1e-3  # degrees, 4 decimals
    assert abs(float(readouts["roll"]["difference"])) < 1e-6 and readouts["t"]["difference"] == "at 6.00"
    assert browser.evaluate(session, "window.mfmTest.framesRendered") > 10
    assert browser.problems(session) == []


def test_trajectory_file_input_and_bad_files(browser, built, tmp_path):
    session = _open_ready(browser, built["plain"].as_uri())
    doc = browser.send("DOM.getDocument", {}, session)["root"]["nodeId"]
    node = browser.send("DOM.querySelector", {"nodeId": doc, "selector": "#traj-file"}, session)["nodeId"]
    browser.send("DOM.setFileInputFiles", {"files": [str(built["trajectory"])], "nodeId": node}, session)
    browser.wait_until(session, "document.getElementById('traj-info').textContent.includes('samples')",
                       what="the chosen trajectory file to load")
    assert browser.evaluate(session, "window.mfmTest.comparison().python !== null")
    assert browser.problems(session) == []
    # a file that is not a trajectory: a clear message on the page, nothing run
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"format": webview.TRAJECTORY_FORMAT, "version": 1, "model": "ship_crane_at_sea",
                               "t": [0, 1], "x": [[0, 0, 0]], "R": [], "roll": [], "pitch": [], "yaw": [],
                               "phi": [], "xi": [], "parameters": {}}))
    browser.send("DOM.setFileInputFiles", {"files": [str(bad)], "nodeId": node}, session)
    browser.wait_until(session, "!document.getElementById('error').hidden", what="an error message for a bad file")
    message = browser.evaluate(session, "document.getElementById('error').textContent")
    assert "'x' must be a list of 2 entries" in message
    for data, words in [({"format": "other"}, "'format' must be"),
                        ({**json.loads(built["trajectory"].read_text()), "model": "heavy_top"}, 'model "heavy_top"'),
                        ("window.pwned = 1", "not a JSON object")]:
        with pytest.raises(PageScriptError, match=words):
            browser.evaluate(session, f"window.mfmTest.loadTrajectory({json.dumps(data)})")
    assert browser.evaluate(session, "window.pwned === undefined")


def test_control_panel_restarts_with_new_parameters(browser, built):
    session = _open_ready(browser, built["plain"].as_uri())
    browser.evaluate(session, """(() => {
        const set = (id, v) => { const e = document.getElementById(id); e.value = v; e.dispatchEvent(new Event('change')); };
        set('phi_rate', '0.3'); set('A_deg', '20'); set('T_boom', '12');
        const hs = document.getElementById('hs'); hs.checked = false; hs.dispatchEvent(new Event('change'));
    })()""")
    p = browser.evaluate(session, "window.mfmTest.parameters()")
    assert p["phi_rate"] == 0.3 and abs(p["A"] - math.radians(20)) < 1e-15 and p["T_boom"] == 12 and p["hs"] == 0
    browser.evaluate(session, "window.mfmTest.pause()")
    t_paused = browser.evaluate(session, "window.mfmTest.time")
    time.sleep(0.5)
    assert browser.evaluate(session, "window.mfmTest.time") == t_paused
    browser.evaluate(session, "document.getElementById('reset').click()")
    assert browser.evaluate(session, "window.mfmTest.time") == 0
    # an out-of-range entry is refused with a message naming the field; the run keeps its parameters
    browser.evaluate(session, """(() => { const e = document.getElementById('A_deg'); e.value = '500';
                                        e.dispatchEvent(new Event('change')); })()""")
    assert "boom amplitude" in browser.evaluate(session, "document.getElementById('A_deg-msg').textContent")
    assert abs(browser.evaluate(session, "window.mfmTest.parameters()")["A"] - math.radians(20)) < 1e-15


def test_payload_page_draws_the_payload_where_python_simulates_it(browser, built):
    """The page of models.ship_crane_payload draws the rope and the payload; its payload's centre of mass,
    read from the drawn scene, is where Python's simulation puts it (lie-rk4, the same Δt), to 1e-9 m at
    three times. Python's position is composed by hand, Eq. 8: x^(1) + R^(1)(h + R3(φ)(d + R2(ξ)(c + b
    + R^(4/3)(0, 0, −L_r))))."""
    from mfm_sym.lie.numeric import rot2, rot3
    from mfm_sym.simulation import simulate

    page = webview.build_page(built["root"] / "payload", model=webview.PAYLOAD_MODEL)
    session = _open_ready(browser, page.as_uri())
    assert browser.evaluate(session, "window.mfmTest.parameterNames").count("L_rope") == 1
    assert "payload" in browser.evaluate(session, "document.querySelector('#panel h1').textContent")
    p = webview.page_parameters(model=webview.PAYLOAD_MODEL)
    run = simulate(webview.derived_model(webview.PAYLOAD_MODEL), t_end=6.0, dt=0.01, method="lie-rk4", parameters=p,
                   energy=False, record_every=100)
    vec = lambda name: np.array([p[name + "1"], p[name + "2"], p[name + "3"]])
    phi = run.prescribed[:, run.prescribed_names.index("phi"), 0]
    xi = run.prescribed[:, run.prescribed_names.index("xi"), 0]
    R1, R43 = run.R("ship"), run.R("payload")
    moved = 0.0
    for t in (4.0, 6.0, 2.0):  # the screenshot at t = 2 s: the payload hangs on the camera's side
        k = int(np.argmin(np.abs(run.t - t)))
        assert abs(run.t[k] - t) < 1e-9
        boom = rot3(phi[k]) @ rot2(xi[k])
        expected = run.q[k, :3] + R1[k] @ (vec("h") + rot3(phi[k]) @ vec("d")
                                            + boom @ (vec("c") + vec("b") + R43[k] @ np.array([0.0, 0.0, -p["L_rope"]])))
        browser.evaluate(session, f"window.mfmTest.seek({t})")
        drawn = browser.evaluate(session, "window.mfmTest.drawnPayload()")
        assert abs(drawn["t"] - t) < 1e-9
        np.testing.assert_allclose(drawn["x"], expected, rtol=0, atol=1e-9)
        moved = max(moved, np.linalg.norm(R43[k] - np.eye(3)))
    assert moved > 0.05  # the payload really swings relative to the boom
    assert browser.evaluate(session, "document.getElementById('roll-line').getBoundingClientRect().height") == 0
    assert browser.evaluate(session, "document.getElementById('L_rope-row').getBoundingClientRect().height") > 0
    # a longer rope: the page restarts with it and draws the payload L_r below the tip
    browser.evaluate(session, """(() => { const e = document.getElementById('L_rope'); e.value = '16';
                                        e.dispatchEvent(new Event('change')); })()""")
    assert browser.evaluate(session, "window.mfmTest.parameters()")["L_rope"] == 16.0
    browser.evaluate(session, "window.mfmTest.seek(0)")
    at_rest = run.q[0, :3] + R1[0] @ (vec("h") + rot3(phi[0]) @ vec("d") + rot3(phi[0]) @ rot2(xi[0])
                                       @ (vec("c") + vec("b") + np.array([0.0, 0.0, -16.0])))
    np.testing.assert_allclose(browser.evaluate(session, "window.mfmTest.drawnPayload()")["x"], at_rest, rtol=0, atol=1e-12)
    shot = browser.send("Page.captureScreenshot", {"format": "png"}, session)["data"]
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    (SCREENSHOTS / "webview_ship_crane_payload.png").write_bytes(base64.b64decode(shot))
    assert browser.problems(session) == []


def test_playback_page_draws_the_recorded_runs(browser, built):
    """webview.build_playback_page: two recorded runs side by side, each ship drawn at its run's x^(1) (shifted
    along e2) and R^(1), its boom hinge at x^(1) + R^(1)(h + R3(φ) d) and turned by R^(1) R3(φ) R2(ξ), exactly
    at the samples (1e-12); the read-outs are the runs' angles; exaggeration changes the drawing only."""
    from mfm_sym.lie.numeric import rot2, rot3
    from test_webview import synthetic_runs

    runs = synthetic_runs()
    page = webview.build_playback_page(built["root"] / "slews", runs, description="two test runs")
    session = _open_ready(browser, page.as_uri())
    assert browser.evaluate(session, "window.mfmTest.labels") == ["constant rate", "least roll"]
    p = webview.page_parameters()
    h, d = np.array([p["h1"], p["h2"], p["h3"]]), np.array([p["d1"], p["d2"], p["d3"]])
    for k in (0, 37, 100):
        t = float(runs[0].t[k])
        drawn = browser.evaluate(session, f"window.mfmTest.seek({t!r})")
        for run, offset, got in zip(runs, (-32.0, 32.0), drawn):
            x, R, phi, xi = run.q[k, :3], run.q[k, 3:12].reshape(3, 3), run.q[k, 12], run.q[k, 13]
            base = x + np.array([0.0, offset, 0.0])
            np.testing.assert_allclose(got["ship"], base, rtol=0, atol=1e-12)
            np.testing.assert_allclose(np.reshape(got["R"], (3, 3)), R, rtol=0, atol=1e-12)
            np.testing.assert_allclose(got["hinge"], base + R @ (h + rot3(phi) @ d), rtol=0, atol=1e-12)
            np.testing.assert_allclose(np.reshape(got["boomR"], (3, 3)), R @ rot3(phi) @ rot2(xi), rtol=0, atol=1e-12)
        shown = browser.evaluate(session, "window.mfmTest.readouts()")
        roll_a, roll_b = (math.degrees(math.atan2(r.q[k, 10], r.q[k, 11])) for r in runs)
        assert shown["roll"]["a"] == f"{roll_a:.4f}" and shown["roll"]["b"] == f"{roll_b:.4f}"
    browser.evaluate(session, """(() => { const e = document.getElementById('exaggerate'); e.value = '10';
                                        e.dispatchEvent(new Event('change')); })()""")
    k = 37
    drawn = browser.evaluate(session, f"window.mfmTest.seek({float(runs[0].t[k])!r})")
    R_drawn = np.reshape(drawn[0]["R"], (3, 3))
    roll = math.atan2(runs[0].q[k, 10], runs[0].q[k, 11])
    assert abs(math.atan2(R_drawn[2, 1], R_drawn[2, 2]) - 10 * roll) < 1e-12  # drawn ten times the roll
    shown = browser.evaluate(session, "window.mfmTest.readouts()")
    assert shown["roll"]["a"] == f"{math.degrees(roll):.4f}"  # the read-out is the run's
    assert browser.evaluate(session, "document.getElementById('playback-info').textContent") == "two test runs"
    time.sleep(0.3)
    shot = browser.send("Page.captureScreenshot", {"format": "png"}, session)["data"]
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    (SCREENSHOTS / "webview_playback.png").write_bytes(base64.b64decode(shot))
    assert browser.problems(session) == []
