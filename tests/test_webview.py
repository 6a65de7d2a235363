"""The Python side of the web view: default parameters, trajectory export and the page build.

Closed forms and independent integrations only: the prescribed crane and boom angles against
φ = φ̇ t and ξ = A sin(2π t / T), the exported angles against R by atan2, the exported run against
``solve_ivp`` on the lambdified equations, the defaults against the thesis's printed numbers.
The bundle the package ships (``mfm_sym/web/dist/app.js``) is checked against the pinned versions
and the current sources, and rebuilt byte for byte when Node.js is there. The browser itself is
tested in ``test_webview_browser.py``.
"""

from __future__ import annotations

import hashlib
import html.parser
import json
import math

import numpy as np
import pytest

from mfm_sym import external_tools, webview
from mfm_sym.webview import WebViewError

WEB = webview.web_source_dir()
NEEDS_NODE = pytest.mark.skipif(external_tools.find("node") is None or external_tools.find("npm") is None,
                                reason="rebuilding the bundle needs Node.js and npm (Debian: apt-get install -y nodejs npm)")


# ------------------------------------------------------------------ defaults
def test_defaults_name_every_parameter_of_the_model():
    names = set(webview.derived_model().parameters)
    assert set(webview.DEFAULT_PARAMETERS) == names
    assert set(webview.PARAMETER_NOTES) == names
    assert all(webview.PARAMETER_NOTES[n].strip() for n in names)


def test_defaults_are_chapter_13s_parameters():
    """One parameter set for the page and chapter 13: mfm_sym.thesis.beyond.afloat_parameters."""
    from mfm_sym.thesis import beyond

    assert webview.DEFAULT_PARAMETERS == beyond.afloat_parameters()
    assert webview.PARAMETER_NOTES == beyond.AFLOAT_NOTES
    assert webview.derived_model() is beyond.derived_at_sea()


def test_defaults_are_the_thesis_numbers():
    p = webview.DEFAULT_PARAMETERS
    # ship: 4100 t, an 85 x 22 x 10 m cuboid (section 4), e1 along the length
    assert p["m1"] == 4100
    assert p["J11"] == pytest.approx(4100 * (22**2 + 10**2) / 12, rel=1e-14)
    assert p["J12"] == pytest.approx(4100 * (85**2 + 10**2) / 12, rel=1e-14)
    assert p["J13"] == pytest.approx(4100 * (85**2 + 22**2) / 12, rel=1e-14)
    # boom 78 + 3.8 + 3.4 t with the printed moments read as kg·m²
    assert p["m3"] == pytest.approx(85.2, rel=1e-14)
    assert (p["J31"], p["J32"], p["J33"]) == pytest.approx((117.63498, 11800.369, 11739.636), rel=1e-12)
    # appendix D comments: crane CM 13.208 m up, top of the crane 17.012 m, outreach 23.899 m
    assert (p["h1"], p["h2"], p["h3"]) == (0, 0, pytest.approx(13.208))
    assert (p["d1"], p["d2"], p["d3"]) == (0, 0, pytest.approx(17.012 - 13.208))
    assert (p["c1"], p["c2"], p["c3"]) == (pytest.approx(23.899 / 2), 0, 0)
    # excitation: φ̇ = 0.15 rad/s, f = 0.05 Hz, amplitude 81°/2 (Dynamics.js)
    assert p["phi_rate"] == 0.15 and p["T_boom"] == pytest.approx(20) and p["A"] == pytest.approx(40.5 * math.pi / 180)
    assert p["g"] == 9.81 and p["hs"] == 1


def test_defaults_give_the_box_hull_afloat():
    """GMt of a box (KB + BM − KG) and 5 % of critical roll damping, from the textbook formulas."""
    p = webview.DEFAULT_PARAMETERS
    delta = p["m1"] + p["m2"] + p["m3"]
    draft = delta / (1.025 * 85 * 22)
    assert p["GMt"] == pytest.approx(draft / 2 + 22**2 / (12 * draft) - 10 / 2, rel=1e-12)
    k_roll = delta * p["g"] * p["GMt"]
    assert p["c_roll"] / (2 * math.sqrt(k_roll * p["J11"])) == pytest.approx(0.05)
    assert p["k_heave"] == pytest.approx(1.025 * 9.81 * 85 * 22)


@pytest.mark.parametrize("params, words", [
    ({"nope": 1.0}, "unknown parameter 'nope'"),
    ({"GMt": "1.5"}, "parameter 'GMt': '1.5' is not a number"),
    ({"GMt": True}, "parameter 'GMt': True is not a number"),
    ({"A": float("nan")}, "parameter 'A': nan is not finite"),
    ({"m1": 0.0}, "parameter 'm1' must be positive"),
    ({"T_boom": -20.0}, "parameter 'T_boom' must be positive"),
    ({"hs": 0.5}, "parameter 'hs' switches restoring off (0) or on (1)"),
])
def test_page_parameters_refuse_bad_values(params, words):
    with pytest.raises(WebViewError) as err:
        webview.page_parameters(params)
    assert words in str(err.value)


def test_page_parameters_override_defaults():
    p = webview.page_parameters({"hs": 0, "GMt": 2})
    assert p["hs"] == 0.0 and p["GMt"] == 2.0 and p["m1"] == 4100
    assert webview.DEFAULT_PARAMETERS["hs"] == 1  # the defaults are not changed


# ------------------------------------------------------------------ trajectory export
@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    path = tmp_path_factory.mktemp("traj") / "run.json"
    params = {"phi_rate": 0.3, "A": 0.5, "T_boom": 8.0}
    webview.export_trajectory(path, params, t_end=3.0, dt=0.02, method="lie-rk4", record_every=5)
    return path, params


def test_exported_trajectory_closed_forms(exported):
    path, params = exported
    data = webview.load_trajectory(path)
    t = np.array(data["t"])
    np.testing.assert_allclose(t, np.arange(31) * 0.1, atol=1e-12)  # every 5th step of 0.02 s, to 3 s
    p = data["parameters"]
    assert p == webview.page_parameters(params)
    np.testing.assert_allclose(data["phi"], p["phi_rate"] * t, atol=1e-12)
    np.testing.assert_allclose(data["xi"], p["A"] * np.sin(2 * np.pi * t / p["T_boom"]), atol=1e-12)
    R = np.array(data["R"]).reshape(-1, 3, 3)
    np.testing.assert_allclose(np.einsum("nji,njk->nik", R, R), np.broadcast_to(np.eye(3), R.shape), atol=1e-12)
    np.testing.assert_allclose(data["roll"], np.arctan2(R[:, 2, 1], R[:, 2, 2]), atol=1e-14)
    np.testing.assert_allclose(data["pitch"], np.arcsin(-R[:, 2, 0]), atol=1e-12)
    np.testing.assert_allclose(data["yaw"], np.arctan2(R[:, 1, 0], R[:, 0, 0]), atol=1e-14)
    assert np.max(np.abs(data["roll"])) > 1e-3  # the boom and crane really rock the ship
    assert data["method"] == "lie-rk4" and data["dt"] == 0.02 and data["model"] == "ship_crane_at_sea"


def test_exported_trajectory_matches_an_independent_integration(exported):
    from scipy.integrate import solve_ivp

    path, params = exported
    data = webview.load_trajectory(path)
    numeric = webview.derived_model().numeric
    p = webview.page_parameters(params)
    y0 = np.concatenate([numeric.initial_configuration(), np.zeros(len(numeric.speeds))])
    sol = solve_ivp(lambda t, y: numeric.rhs(t, y, p), (0.0, 3.0), y0, method="DOP853", rtol=1e-11, atol=1e-13,
                    t_eval=data["t"])
    R = sol.y[3:12].T.reshape(-1, 3, 3)
    np.testing.assert_allclose(data["roll"], np.arctan2(R[:, 2, 1], R[:, 2, 2]), atol=1e-8)
    np.testing.assert_allclose(data["yaw"], np.arctan2(R[:, 1, 0], R[:, 0, 0]), atol=1e-8)
    np.testing.assert_allclose(data["x"], sol.y[0:3].T, atol=1e-8)


def _valid(exported) -> dict:
    return json.loads(exported[0].read_text())


@pytest.mark.parametrize("change, words", [
    (lambda d: d.update(format="csv"), "not a mfm_sym.webview.trajectory file"),
    (lambda d: d.update(version=2), "version 2"),
    (lambda d: d.update(model="heavy_top"), "model 'heavy_top'"),
    (lambda d: d.update(t=[]), "empty time list"),
    (lambda d: d["x"].pop(), "'x' must be a list of shape (31, 3)"),
    (lambda d: d["R"][3].pop(), "'R' must be a list of shape (31, 9)"),
    (lambda d: d["roll"].__setitem__(2, float("nan")), "'roll' has non-finite values"),
    (lambda d: d["t"].__setitem__(5, 0.0), "times 't' must increase"),
    (lambda d: d["parameters"].update(wave=1.0), "unknown parameter 'wave'"),
    (lambda d: d.update(yaw="__import__('os').system('true')"), "'yaw' must be a list"),
])
def test_load_trajectory_refuses_bad_files(exported, tmp_path, change, words):
    data = _valid(exported)
    change(data)
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(data))
    with pytest.raises(WebViewError) as err:
        webview.load_trajectory(bad)
    assert words in str(err.value)


def test_load_trajectory_refuses_non_json(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text("{'t': [0.0]}  # python, not JSON")
    with pytest.raises(WebViewError, match="cannot read JSON"):
        webview.load_trajectory(bad)


def test_trajectory_of_another_model_is_refused():
    from mfm_sym import derive, models
    from mfm_sym.simulation import simulate

    res = simulate(derive(models.planar_pendulum()), t_end=0.1, dt=0.05, method="rk4",
                   parameters={"m": 1.0, "J": 0.1, "l": 1.0, "g": 9.81}, initial={"theta": 0.1})
    with pytest.raises(WebViewError, match="not 'planar_pendulum'"):
        webview.trajectory_dict(res)


# ------------------------------------------------------------------ the page build
class _Tags(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.tags: list[tuple[str, dict]] = []

    def handle_starttag(self, tag, attrs):
        self.tags.append((tag, dict(attrs)))


def _config(text: str) -> dict:
    opening = '<script type="application/json" id="mfm-config">'
    start = text.index(opening) + len(opening)
    return json.loads(text[start:text.index("</script>", start)])


def test_build_page_is_one_self_contained_file(exported, tmp_path):
    path, params = exported
    out = webview.build_page(tmp_path / "site", trajectory=path, dt=0.02)
    assert out == tmp_path / "site" / "index.html" and sorted(p.name for p in out.parent.iterdir()) == ["index.html"]
    text = out.read_text(encoding="utf-8")
    parser = _Tags()
    parser.feed(text)
    scripts = [a for t, a in parser.tags if t == "script"]
    assert len(scripts) == 3 and not any("src" in a for a in scripts)
    for tag, attrs in parser.tags:
        for key in ("src", "href", "action", "data"):
            assert key not in attrs, f"<{tag} {key}=...> would load something"
    assert not [t for t, _ in parser.tags if t in ("link", "iframe", "img", "object", "embed")]
    csp = [a["content"] for t, a in parser.tags if t == "meta" and a.get("http-equiv") == "Content-Security-Policy"]
    assert csp and "default-src 'none'" in csp[0] and "connect-src 'none'" in csp[0]
    config = _config(text)
    assert config["dt"] == 0.02 and config["modelGlobal"] == "MFM_ship_crane_at_sea"
    assert config["trajectory"] == json.loads(path.read_text())
    # the equations come from the code generator, not from the page's own sources
    assert "generated by mfm_sym" in text and "window.MFM_ship_crane_at_sea" in text


def test_build_page_takes_parameters_and_is_deterministic(tmp_path):
    a = webview.build_page(tmp_path / "a", {"GMt": 1.2, "hs": 0})
    config = _config(a.read_text(encoding="utf-8"))
    assert config["parameters"] == webview.page_parameters({"GMt": 1.2, "hs": 0}) and config["trajectory"] is None
    b = webview.build_page(tmp_path / "b", {"GMt": 1.2, "hs": 0})
    assert a.read_bytes() == b.read_bytes()


@pytest.mark.parametrize("kwargs, words", [
    ({"dt": 0.0}, "dt must be a number in (0, 0.1]"),
    ({"dt": float("nan")}, "dt must be a number"),
    ({"filename": "../page.html"}, "filename must be a plain *.html name"),
    ({"filename": "page.htm"}, "filename must be a plain *.html name"),
    ({"params": {"GMt": -float("inf")}}, "parameter 'GMt': -inf is not finite"),
    ({"trajectory": {"format": "x"}}, "not a mfm_sym.webview.trajectory file"),
    ({"trajectory": "TRAJ", "params": {"GMt": 3.0}}, "params GMt differ from the trajectory's"),
])
def test_build_page_refuses_bad_arguments(tmp_path, exported, kwargs, words):
    if kwargs.get("trajectory") == "TRAJ":
        kwargs = {**kwargs, "trajectory": exported[0]}
    with pytest.raises(WebViewError) as err:
        webview.build_page(tmp_path / "out", **kwargs)
    assert words in str(err.value)
    assert not (tmp_path / "out").exists()


def test_build_page_needs_no_node(tmp_path, monkeypatch):
    monkeypatch.setenv("PATH", str(tmp_path))  # no node, npm or anything else to run
    out = webview.build_page(tmp_path / "out")
    assert "window.MFM_ship_crane_at_sea" in out.read_text(encoding="utf-8")


def test_build_page_says_which_page_files_are_missing(tmp_path, monkeypatch):
    (tmp_path / "src").mkdir()
    (tmp_path / "src" / "index.html").write_text("/*STYLE*/ /*CONFIG*/ /*MODEL*/ /*APP*/")
    monkeypatch.setattr(webview, "web_source_dir", lambda: tmp_path)
    with pytest.raises(WebViewError, match=r"src/style\.css, dist/app\.js are missing"):
        webview.build_page(tmp_path / "out")
    assert not (tmp_path / "out").exists()


def test_build_page_inlines_scripts_safely(tmp_path, monkeypatch):
    """A ``</script>`` inside an inlined script cannot end its element; a marker inside an inlined text stays."""
    for name in webview.PAGE_FILES:
        (tmp_path / name).parent.mkdir(exist_ok=True)
        (tmp_path / name).write_text((WEB / name).read_text(encoding="utf-8"), encoding="utf-8")
    (tmp_path / "dist" / "app.js").write_text('var s = "</script><b>"; /*CONFIG*/', encoding="utf-8")
    monkeypatch.setattr(webview, "web_source_dir", lambda: tmp_path)
    text = webview.build_page(tmp_path / "out").read_text(encoding="utf-8")
    assert 'var s = "<\\/script><b>"; /*CONFIG*/' in text
    assert text.count("</script>") == 3 and _config(text)["modelGlobal"] == "MFM_ship_crane_at_sea"


# ------------------------------------------------------------------ the bundle shipped in the package
def _bundle_header() -> dict:
    first = (WEB / "dist" / "app.js").read_text(encoding="utf-8").split("\n", 1)[0]
    assert first.startswith("/* {") and first.endswith("} */"), first[:80]
    return json.loads(first[3:-3])


def test_bundle_is_built_from_the_pinned_versions_and_the_current_sources():
    header = _bundle_header()
    lock = json.loads((WEB / "package-lock.json").read_text(encoding="utf-8"))
    manifest = json.loads((WEB / "package.json").read_text(encoding="utf-8"))
    for name in ("three", "esbuild"):
        assert header[name] == lock["packages"][f"node_modules/{name}"]["version"] == manifest["devDependencies"][name]
    sources = {f"src/{p.name}": hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted((WEB / "src").glob("*.js"))}
    assert header["sources"] == sources, "src/ changed since dist/app.js was built: run node build.mjs in mfm_sym/web"


def test_bundle_carries_the_three_js_license():
    bundle = (WEB / "dist" / "app.js").read_text(encoding="utf-8")
    assert "@license" in bundle and "SPDX-License-Identifier: MIT" in bundle
    license_text = (WEB / "dist" / "LICENSE.three.txt").read_text(encoding="utf-8")
    assert license_text.startswith("The MIT License") and "three.js authors" in license_text


@NEEDS_NODE
def test_bundle_rebuilds_byte_for_byte():
    """``npm ci`` installs the locked versions (from npm's cache in the checkout's ``.cache/npm`` when it has
    them, not from the home folder), then the bundle is rebuilt in memory and compared with the shipped one."""
    lock = json.loads((WEB / "package-lock.json").read_text(encoding="utf-8"))

    def installed(name: str) -> str | None:
        meta = WEB / "node_modules" / name / "package.json"
        return json.loads(meta.read_text(encoding="utf-8"))["version"] if meta.is_file() else None

    if any(installed(n) != lock["packages"][f"node_modules/{n}"]["version"] for n in ("three", "esbuild")):
        cache = WEB.parents[1] / ".cache" / "npm"
        external_tools.run("npm", ["ci", "--ignore-scripts", "--prefer-offline", "--cache", str(cache)], cwd=WEB,
                           check=True, timeout=600)
    proc = external_tools.run("node", ["build.mjs", "--check"], cwd=WEB, timeout=120)
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_command_line_export_and_refusals(tmp_path, capsys):
    path = tmp_path / "cli.json"
    assert webview.main(["export", str(path), "--t-end", "0.2", "--dt", "0.02", "--set", "GMt=1.8",
                         "--set", "hs=0"]) == 0
    data = webview.load_trajectory(path)
    assert data["parameters"]["GMt"] == 1.8 and data["parameters"]["hs"] == 0 and data["t"][-1] == pytest.approx(0.2)
    assert webview.main(["export", str(tmp_path / "x.json"), "--set", "GMt=__import__('os')"]) == 2
    assert "is not a number" in capsys.readouterr().err
    assert webview.main(["build", str(tmp_path / "site"), "--set", "GMt"]) == 2
    assert "write name=value" in capsys.readouterr().err
    assert not (tmp_path / "site").exists()


# ------------------------------------------------------------------ the page's roll read-out table
NEEDS_NODE_ONLY = pytest.mark.skipif(external_tools.find("node") is None,
                                     reason="running the page's module needs Node.js (Debian: apt-get install -y nodejs)")


def _run_rolltable(script: str):
    """Run ``script`` (an ES module body with rolltable.js's exports imported) in Node.js; its JSON output."""
    module = (WEB / "src" / "rolltable.js").as_uri()
    code = f'import {{ foldPhi, interpolateEigenvalue, rollReadout, stencil }} from "{module}";\n{script}'
    proc = external_tools.run("node", ["--input-type=module", "-e", code], timeout=60)
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout)


def _synthetic_table(phi_symmetry, phis, a, b):
    xis, gmts = [-1.2, -0.5, 0.1, 0.6, 1.2], [1.0, 1.5, 2.5, 4.0, 7.0, 15.0]  # uneven GMt nodes, as the page's
    grid = lambda f: [[[f(p, x, g) for p in phis] for x in xis] for g in gmts]
    return {"phi_symmetry": phi_symmetry, "phi": phis, "xi": xis, "GMt": gmts, "decay_rate": grid(a), "omega_n2": grid(b)}


@NEEDS_NODE_ONLY
def test_roll_table_interpolation_closed_forms():
    """The page's interpolation (src/rolltable.js): exact at the nodes; cubic polynomials in ξ and GMt
    reproduced to round-off; in φ, cos 2φ on the quarter table (mirrored at 0 and π/2) and cos φ on the circle
    table within the cubic Lagrange bound 9 h⁴ max|f''''| / 384; φ folded by the mirror symmetry."""
    quarter = [math.pi / 16 * k for k in range(9)]
    circle = [2 * math.pi / 32 * k for k in range(32)]
    cubic = lambda p, x, g: 0.3 + 0.2 * x - 0.1 * x**3 + 0.05 * g - 0.002 * g**3 + 0.01 * x * g**2
    tq = _synthetic_table("quarter", quarter, lambda p, x, g: math.cos(2 * p), cubic)
    tc = _synthetic_table("circle", circle, lambda p, x, g: math.cos(p), cubic)
    rng = np.random.default_rng(3)
    pts = [[float(rng.uniform(-7, 7)), float(rng.uniform(-1.2, 1.2)), float(rng.uniform(1.0, 15.0))] for _ in range(40)]
    nodes = [[quarter[k], tq["xi"][j], tq["GMt"][i]] for k, j, i in ((0, 0, 0), (8, 4, 5), (3, 2, 4), (5, 1, 2))]
    out = _run_rolltable(f"""
        const tq = {json.dumps(tq)}, tc = {json.dumps(tc)}, pts = {json.dumps(pts)}, nodes = {json.dumps(nodes)};
        const at = (t, [p, x, g]) => interpolateEigenvalue(t, p, x, g);
        console.log(JSON.stringify({{
          quarter: pts.map((q) => at(tq, q)), circle: pts.map((q) => at(tc, q)), nodes: nodes.map((q) => at(tq, q)),
          folds: pts.map(([p]) => [foldPhi(p, "quarter"), foldPhi(-p, "quarter"), foldPhi(Math.PI - p, "quarter")]),
          inQuarter: {json.dumps(quarter)}.map((p) => foldPhi(p, "quarter")),
          readout: rollReadout(tq, {quarter[3]!r}, 0.1, 2.5), off: rollReadout(tq, 0.3, 0.2, 2.0, 0), outside: at(tq, [0, 1.3, 2]),
        }}));""")
    h = math.pi / 16
    for (p, x, g), q, c in zip(pts, out["quarter"], out["circle"]):
        assert abs(q["omegaN2"] - cubic(p, x, g)) < 1e-12 and abs(c["omegaN2"] - cubic(p, x, g)) < 1e-12
        assert abs(q["decayRate"] - math.cos(2 * p)) <= 9 * h**4 * 16 / 384
        assert abs(c["decayRate"] - math.cos(p)) <= 9 * (2 * h) ** 4 / 384
    for (p, x, g), n in zip(nodes, out["nodes"]):  # exact at the grid points
        assert n == {"decayRate": math.cos(2 * p), "omegaN2": cubic(p, x, g)}
    assert out["inQuarter"] == quarter  # a node stays a node
    for (p, *_), folds in zip(pts, out["folds"]):
        assert all(0 <= f <= math.pi / 2 for f in folds)
        assert max(folds) - min(folds) < 1e-12 and abs(math.cos(2 * folds[0]) - math.cos(2 * p)) < 1e-12
    a, b = math.cos(2 * quarter[3]), cubic(quarter[3], 0.1, 2.5)
    r = out["readout"]  # at a node, from the eigenvalue as roll_mode.readout_from_eigenvalue
    from mfm_sym.thesis.roll_mode import readout_from_eigenvalue

    expected = readout_from_eigenvalue(a, b)
    for key in expected:
        assert abs(r[key] - expected[key]) < 1e-14 * abs(expected[key]), key
    assert out["off"] is None and out["outside"] is None


def test_roll_table_grid_and_symmetry():
    """The table's grid (roll_table's keys) and its choice of φ range: a crane off the centre line breaks the
    mirror symmetry, so the table must go round the circle (checked without computing it)."""
    held = webview._held(webview.page_parameters())
    assert "GMt" not in held and "phi_rate" not in held and "hs" not in held
    assert webview._mirror_symmetric(held)
    assert not webview._mirror_symmetric({**held, "h2": 1.5})
    assert not webview._mirror_symmetric({**held, "h1": 4.0})
    assert webview.ROLL_TABLE_GMT[0] == 1.0 and webview.ROLL_TABLE_GMT[-1] == 15.0


# ------------------------------------------------------------------ the payload page
def test_payload_page_build(tmp_path, exported):
    """webview.build_page(model=PAYLOAD_MODEL): the generated script of models.ship_crane_payload, its ready
    parameters, the payload's drawing size and no roll table; a trajectory or an unknown model is refused."""
    from mfm_sym import models

    out = webview.build_page(tmp_path / "payload", model=webview.PAYLOAD_MODEL)
    text = out.read_text(encoding="utf-8")
    config = _config(text)
    assert config["model"] == "ship_crane_payload" and config["modelGlobal"] == "MFM_ship_crane_payload"
    assert "window.MFM_ship_crane_payload" in text and config["rollTable"] is None
    assert config["parameters"] == models.ship_crane_payload_parameters()
    assert config["parameters"]["L_rope"] == 10.0 and config["geometry"]["payload_size"] == 3.0
    with pytest.raises(WebViewError, match="trajectory can be played on the 'ship_crane_at_sea' page only"):
        webview.build_page(tmp_path / "bad", model=webview.PAYLOAD_MODEL, trajectory=exported[0])
    with pytest.raises(WebViewError, match="one of the models ship_crane_at_sea, ship_crane_payload, not 'heavy_top'"):
        webview.build_page(tmp_path / "bad", model="heavy_top")
    with pytest.raises(WebViewError, match="parameter 'L_rope' must be positive"):
        webview.page_parameters({"L_rope": 0.0}, model=webview.PAYLOAD_MODEL)
    with pytest.raises(WebViewError, match="unknown parameter 'L_rope' for model 'ship_crane_at_sea'"):
        webview.page_parameters({"L_rope": 5.0})
    assert not (tmp_path / "bad").exists()
    assert webview.main(["build", str(tmp_path / "cli"), "--model", "ship_crane_payload", "--set", "L_rope=12"]) == 0
    assert _config((tmp_path / "cli" / "index.html").read_text(encoding="utf-8"))["parameters"]["L_rope"] == 12.0


# ------------------------------------------------------------------ the playback page (two slews side by side)
class _Run:
    """A recorded run as mfm_sym.thesis.least_roll.SlewRun holds one (t, q, coordinates, label)."""

    coordinates = ("x1_1", "x1_2", "x1_3", "R1_11", "R1_12", "R1_13", "R1_21", "R1_22", "R1_23", "R1_31", "R1_32",
                   "R1_33", "phi", "xi")

    def __init__(self, label, rate, roll_amplitude):
        from mfm_sym.lie.numeric import rot1, rot2, rot3

        self.label, self.t = label, np.linspace(0.0, 10.0, 101)
        rows = []
        for t in self.t:
            roll, pitch, yaw = roll_amplitude * math.sin(1.3 * t), 0.002 * math.cos(0.7 * t), 0.001 * t
            R = rot3(yaw) @ rot2(pitch) @ rot1(roll)
            rows.append([0.01 * t, -0.02 * t, 0.05 * math.sin(t), *R.ravel(), rate * t, 0.1])
        self.q = np.array(rows)


def synthetic_runs():
    return [_Run("constant rate", 0.15, 0.01), _Run("least roll", 0.12, 0.002)]


def test_playback_run_and_page(tmp_path):
    runs = synthetic_runs()
    data = webview.playback_run(runs[0], offset=-5.0)
    assert data["label"] == "constant rate" and data["offset"] == -5.0 and len(data["t"]) == 101
    np.testing.assert_allclose(data["roll"], 0.01 * np.sin(1.3 * runs[0].t), atol=1e-14)
    np.testing.assert_allclose(data["pitch"], 0.002 * np.cos(0.7 * runs[0].t), atol=1e-14)
    np.testing.assert_allclose(data["yaw"], 0.001 * runs[0].t, atol=1e-14)
    np.testing.assert_allclose(data["phi"], 0.15 * runs[0].t, atol=1e-14)
    out = webview.build_playback_page(tmp_path / "site", runs, title="Two slews", separation=60.0)
    config = _config(out.read_text(encoding="utf-8"))
    assert out.name == "slews.html" and config["playback"]["title"] == "Two slews"
    assert [r["offset"] for r in config["playback"]["runs"]] == [-30.0, 30.0]
    assert "window.MFM_" not in out.read_text(encoding="utf-8")  # nothing is integrated on this page
    bad = _Run("bad", 0.1, 0.0)
    bad.coordinates = bad.coordinates[:-1]
    with pytest.raises(WebViewError, match="has no coordinates xi"):
        webview.playback_run(bad)
    bad = _Run("bad", 0.1, 0.0)
    bad.t = bad.t[::-1].copy()
    with pytest.raises(WebViewError, match="t must increase"):
        webview.playback_run(bad)
    with pytest.raises(WebViewError, match="exaggeration must be 1, 10, 30 or 100"):
        webview.build_playback_page(tmp_path / "x", runs, exaggeration=5)
    with pytest.raises(WebViewError, match="one or two runs, got 3"):
        webview.build_playback_page(tmp_path / "x", runs + runs[:1])
    assert not (tmp_path / "x").exists()
