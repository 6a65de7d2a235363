"""Generated JavaScript against the engine, run with node: the ES module (imported by a driver)
and the plain browser script (run in a ``vm`` context, where it must define
``window.MFM_<model>``).

For every model of :data:`mfm_sym.codegen.checking.CHECK_MODELS`, at 20 random states both
flavours' massMatrix, forcing, qdot, prescribed, rhs, rk4Step, so3Step and step(state, t, dt, p)
must equal the engine's lambdified functions (steppers written out again with numpy) to
1e-12 relative; ``step`` and ``lieStep`` must equal one step of the Python ``lie-rk4``
(:func:`mfm_sym.simulation.integrators.lie_rk4_step`, Runge–Kutta–Munthe-Kaas) and, over many
steps, show its fourth order. Also: the thrown errors name the function and the argument, rollPitchYaw
recovers the angles of R3(yaw) R2(pitch) R1(roll), and the output is byte-identical when
generated twice.
"""

from __future__ import annotations

import json
import re
import subprocess
from functools import lru_cache
from pathlib import Path

import numpy as np
import pytest

from mfm_sym import derive, external_tools
from mfm_sym.codegen import generate, generate_source
from mfm_sym.codegen.checking import CHECK_MODELS, compare_with_reference, sample_inputs
from mfm_sym.lie.numeric import rot1, rot2, rot3

NODE = external_tools.find("node")
pytestmark = pytest.mark.skipif(NODE is None, reason="node is not installed: the generated JavaScript cannot be run")

TOLERANCE = 1e-12
N_STATES = 20

DRIVER = r'''
const fs = require("fs");
const vm = require("vm");
const { pathToFileURL } = require("url");
const [modulePath, scriptPath, inputPath, globalName] = process.argv.slice(2);
const inputs = JSON.parse(fs.readFileSync(inputPath, "utf8"));
function run(m) {
  return inputs.map((s) => {
    const y = s.q.concat(s.u);
    const named = {};
    m.PARAMETERS.forEach((n, i) => { named[n] = s.p[i]; });
    return {
      prescribed: m.prescribed(s.t, s.p),
      mass_matrix: m.massMatrix(s.t, s.q, s.p),
      forcing: m.forcing(s.t, s.q, s.u, s.p),
      qdot: m.qdot(s.t, Float64Array.from(s.q), s.u, s.p),
      rhs: m.rhs(s.t, y, named),
      rk4_step: m.rk4Step(s.t, y, s.dt, s.p),
      so3_step: m.so3Step(s.t, y, s.dt, s.p),
      step: m.step(y, s.t, s.dt, named),
      lie_step: m.lieStep(s.t, y, s.dt, s.p),
    };
  });
}
(async () => {
  const mod = await import(pathToFileURL(modulePath).href);
  const browser = { window: {} };
  vm.createContext(browser);
  vm.runInContext(fs.readFileSync(scriptPath, "utf8"), browser);
  const bare = {};
  vm.createContext(bare);
  vm.runInContext(fs.readFileSync(scriptPath, "utf8"), bare);
  process.stdout.write(JSON.stringify({
    module: run(mod),
    script: run(browser.window[globalName]),
    exports: Object.keys(mod).sort(),
    globals: Object.keys(browser.window),
    bareGlobal: typeof bare[globalName],
    frozen: Object.isFrozen(browser.window[globalName]),
  }));
})().catch((e) => { console.error(e); process.exit(1); });
'''


@lru_cache(maxsize=None)
def derived(name: str):
    return derive(CHECK_MODELS[name]())


def node(tmp_path: Path, script: str, *args: str) -> str:
    path = tmp_path / "driver.cjs"
    path.write_text(script)
    r = subprocess.run([NODE, str(path), *args], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    return r.stdout


def files_of(tmp_path: Path, name: str) -> tuple[Path, Path]:
    paths = generate(derived(name), "javascript", tmp_path / "gen")
    return next(p for p in paths if p.suffix == ".mjs"), next(p for p in paths if p.suffix == ".js")


@pytest.mark.parametrize("name", list(CHECK_MODELS))
def test_module_and_browser_script_match_the_engine(tmp_path, name):
    dm = derived(name)
    mjs, js = files_of(tmp_path, name)
    samples = sample_inputs(dm, N_STATES, seed=17)
    (tmp_path / "inputs.json").write_text(json.dumps(
        [{"t": s.t, "q": list(s.q), "u": list(s.u), "p": list(s.p), "dt": s.dt} for s in samples]))
    glob = "MFM_" + dm.model.name
    out = json.loads(node(tmp_path, DRIVER, str(mjs), str(js), str(tmp_path / "inputs.json"), glob))
    assert out["globals"] == [glob] and out["frozen"]
    assert out["bareGlobal"] == "object"  # without window the script attaches to globalThis
    assert set(out["exports"]) >= {"massMatrix", "forcing", "qdot", "prescribed", "rhs", "rk4Step", "so3Step",
                                   "step", "rollPitchYaw", "expSO3", "parameterVector", "PARAMETERS"}
    for flavour in ("module", "script"):
        got = out[flavour]
        lie = [{"step": g.pop("step"), "lie_step": g.pop("lie_step")} for g in got]
        worst = compare_with_reference(dm, samples, got, TOLERANCE)
        print(name, flavour, {k: f"{v:.1e}" for k, v in worst.items()})
        for s, g in zip(samples, lie):
            want = python_lie_rk4_step(dm, s)
            for key in ("step", "lie_step"):
                err = np.abs(np.asarray(g[key]) - want).max() / max(1.0, np.abs(want).max())
                assert err < TOLERANCE, (name, flavour, key, err)


def python_lie_rk4_step(dm, s) -> np.ndarray:
    """One step of the Python lie-rk4 (mfm_sym.simulation.integrators.lie_rk4_step) from a sample."""
    from mfm_sym.simulation.integrators import ModelSystem, lie_rk4_step

    numeric = dm.numeric
    system = ModelSystem(numeric, dict(zip(dm.parameters, s.p)))
    rotations, y = system.layout.split(np.concatenate([s.q, s.u]))
    return system.layout.join(*lie_rk4_step(system, s.t, s.dt, rotations, y))


LIE_RUN = r'''
const { pathToFileURL } = require("url");
(async () => {
  const m = await import(pathToFileURL(process.argv[2]).href);
  const [y0, p, tEnd, steps] = JSON.parse(process.argv[3]);
  const out = {};
  for (const n of steps) {
    let y = y0.slice();
    const dt = tEnd / n;
    for (let k = 0; k < n; k++) y = m.step(y, k * dt, dt, p);
    out[n] = y;
  }
  process.stdout.write(JSON.stringify(out));
})().catch((e) => { console.error(e); process.exit(1); });
'''


def test_generated_lie_rk4_runs_like_python_and_is_fourth_order(tmp_path):
    """The heavy top for 2 s: the generated step (lieStep) against Python's lie-rk4 with the same step
    (agreement to round-off after 400 steps), and its error against a tight adaptive run falling by
    about 2^4 when the step is halved (R stays on SO(3))."""
    from mfm_sym.simulation import simulate

    dm = derived("heavy_top")
    mjs, _ = files_of(tmp_path, "heavy_top")
    p = {"m": 1.0, "A": 0.02, "C": 0.04, "l": 0.1, "g": 9.81}
    start = {"pitch1": 0.3, "omega1_3": 30.0}
    python = simulate(dm, t_end=2.0, dt=0.005, method="lie-rk4", parameters=p, initial=start, energy=False)
    y0 = np.concatenate([python.q[0], python.u[0]])
    pv = [p[n] for n in dm.parameters]
    out = json.loads(node(tmp_path, LIE_RUN, str(mjs), json.dumps([y0.tolist(), pv, 2.0, [100, 200, 400]])))
    np.testing.assert_allclose(out["400"], np.concatenate([python.q[-1], python.u[-1]]), rtol=0, atol=1e-11)
    tight = simulate(dm, t_end=2.0, dt=None, method="solve_ivp", parameters=p, initial=start, energy=False,
                     rtol=1e-12, atol=1e-14)
    exact = np.concatenate([tight.q[-1], tight.u[-1]])
    errors = [np.abs(np.asarray(out[str(n)]) - exact).max() for n in (100, 200, 400)]
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all(orders > 3.5), (errors, orders)
    R = np.asarray(out["400"])[:9].reshape(3, 3)
    assert np.abs(R.T @ R - np.eye(3)).max() < 1e-13


ERRORS = r'''
const { pathToFileURL } = require("url");
(async () => {
  const m = await import(pathToFileURL(process.argv[2]).href);
  const p = Object.fromEntries(m.PARAMETERS.map((n) => [n, 1.0]));
  const out = {};
  const attempt = (key, f) => { try { f(); out[key] = null; } catch (e) { out[key] = [e.constructor.name, e.message]; } };
  attempt("qLength", () => m.massMatrix(0, [0.1, 0.2, 0.3], p));
  attempt("missing", () => { const r = { ...p }; delete r.g; m.forcing(0, [0.1, 0.2], [0, 0], r); });
  attempt("unknown", () => m.forcing(0, [0.1, 0.2], [0, 0], { ...p, gravity: 9.81 }));
  attempt("string", () => m.qdot(0, [0.1, 0.2], [0, "fast"], p));
  attempt("notArray", () => m.rhs(0, 3, p));
  attempt("time", () => m.rhs("now", [0, 0, 0, 0], p));
  attempt("singular", () => m.rhs(0, [0.1, 0.2, 0, 0], { ...p, m2: 0, J2: 0 }));
  const R = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
  out.identity = m.rollPitchYaw(R);
  process.stdout.write(JSON.stringify(out));
})().catch((e) => { console.error(e); process.exit(1); });
'''


def test_errors_name_the_function_and_the_argument(tmp_path):
    mjs, _ = files_of(tmp_path, "double_pendulum")
    out = json.loads(node(tmp_path, ERRORS, str(mjs)))
    assert out["qLength"] == ["RangeError", "double_pendulum massMatrix: q needs 2 values (theta1, theta2), got 3"]
    assert out["missing"] == ["RangeError", "double_pendulum parameterVector: missing parameter values for g"]
    assert out["unknown"][0] == "RangeError" and "unknown parameters gravity" in out["unknown"][1]
    assert out["string"] == ["TypeError", "double_pendulum qdot: u[1] (theta2_dot) = fast is not a number"]
    assert out["notArray"][0] == "TypeError" and "y must be an array of 4 numbers" in out["notArray"][1]
    assert out["time"] == ["TypeError", "double_pendulum rhs: t = now is not a number"]
    assert out["singular"][0] == "Error" and re.search("not positive definite .* theta2_dot", out["singular"][1])
    assert out["identity"] == [0, 0, 0]


RPY = r'''
const { pathToFileURL } = require("url");
(async () => {
  const m = await import(pathToFileURL(process.argv[2]).href);
  const cases = JSON.parse(process.argv[3]);
  process.stdout.write(JSON.stringify({
    flat: cases.map((R) => m.rollPitchYaw(R)),
    rows: cases.map((R) => m.rollPitchYaw([R.slice(0, 3), R.slice(3, 6), R.slice(6, 9)])),
    exp: m.expSO3([0.3, -0.2, 0.1], 0.5),
  }));
})().catch((e) => { console.error(e); process.exit(1); });
'''


def test_roll_pitch_yaw_and_exp_so3(tmp_path):
    import scipy.linalg

    from mfm_sym.lie.numeric import tilde

    mjs, _ = files_of(tmp_path, "heavy_top")
    rng = np.random.default_rng(21)
    angles = [(rng.uniform(-np.pi, np.pi), rng.uniform(-np.pi / 2, np.pi / 2), rng.uniform(-np.pi, np.pi))
              for _ in range(30)]
    cases = [(rot3(y) @ rot2(p) @ rot1(r)).ravel().tolist() for r, p, y in angles]
    out = json.loads(node(tmp_path, RPY, str(mjs), json.dumps(cases)))
    np.testing.assert_allclose(out["flat"], angles, atol=1e-9)
    np.testing.assert_allclose(out["rows"], angles, atol=1e-9)
    np.testing.assert_allclose(np.reshape(out["exp"], (3, 3)), scipy.linalg.expm(0.5 * tilde([0.3, -0.2, 0.1])),
                               rtol=0, atol=2e-15)


def test_javascript_is_identical_when_generated_twice_and_documents_its_arguments():
    a = generate_source(derive(CHECK_MODELS["simplified_ship_crane"]()), "javascript")
    b = generate_source(derive(CHECK_MODELS["simplified_ship_crane"]()), "javascript")
    assert a == b
    assert sorted(a) == ["mfm_simplified_ship_crane.js", "mfm_simplified_ship_crane.mjs"]
    dm = derived("simplified_ship_crane")
    for file, text in a.items():
        assert text.startswith(f"// {file} ")
        assert "generated by mfm_sym 0.1.0" in text.splitlines()[0]
        assert "Units: as the parameters you pass" in text
        head = "\n".join(line for line in text.splitlines() if line.startswith("//"))
        assert [n for n in re.findall(r"^//    p\[\d+\]\s+(\w+)", head, flags=re.M)] == dm.parameters
        assert [n for n in re.findall(r"^//    q\[\d+\]\s+(\w+)", head, flags=re.M)] == dm.coordinates
        assert "xi(t) = A*sin(2*pi*f*t)" in head
        assert not re.search(r"\d{4}-\d{2}-\d{2}|\d\d:\d\d:\d\d|/tmp/|/work/|/home/", text)
    assert "window.MFM_simplified_ship_crane" in a["mfm_simplified_ship_crane.js"]
    assert "\nexport function step(state, t, dt, p)" in a["mfm_simplified_ship_crane.mjs"]
