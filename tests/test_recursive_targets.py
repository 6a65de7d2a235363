"""The recursive path generated as Python, JavaScript and Octave (constants folded, actuators as inputs) against
the explicit Eq. 61 at random states (M*, h, u̇ and inverse dynamics, 1e-12 relative): oblique prismatic
joints, rotated frames, a massive floating root; and the errors a caller meets."""

from __future__ import annotations

import json
import subprocess
import types

import numpy as np
import pytest

from mfm_sym import Model, derive, external_tools
from mfm_sym.codegen.recursive_c import recursive_c_source
from mfm_sym.codegen.recursive_javascript import recursive_javascript_source
from mfm_sym.codegen.recursive_octave import recursive_octave_source
from mfm_sym.codegen.recursive_python import recursive_python_source
from mfm_sym.numeric.recursive import RecursiveError

from .reference.pinocchio_models import CART
from .test_recursive import _random_state, _rel

TOL = 1e-12
NODE = external_tools.find("node")
OCTAVE = external_tools.find("octave")
RAIL = ('<link name="rail"><inertial><origin xyz="0.1 0 0.02"/><mass value="5"/><inertia ixx="0.3" ixy="0.01" '
        'ixz="0" iyy="0.4" iyz="0" izz="0.5"/></inertial></link>')

DRIVER = r"""
import { pathToFileURL } from "node:url";
import { readFileSync } from "node:fs";
const r = await import(pathToFileURL(process.argv[2]).href);
const cases = JSON.parse(readFileSync(process.argv[3], "utf8"));
const out = cases.map(([q, u, tau, ud]) => ({ M: r.massMatrix(q), h: r.forcing(q, u, tau),
  a: r.accelerations(q, u, tau), id: r.inverseDynamics(q, u, ud, tau) }));
const errors = [];
for (const f of [() => r.accelerations(cases[0][0].slice(1), cases[0][1], cases[0][2]),
                 () => r.forcing(cases[0][0], cases[0][1].map(() => NaN), cases[0][2])]) {
  try { f(); errors.push(null); } catch (e) { errors.push(`${e.name}: ${e.message}`); }
}
console.log(JSON.stringify({ out, errors, names: [r.COORDINATES, r.SPEEDS, r.ACTUATORS] }));
"""


def _cart(floating: bool) -> Model:
    return Model.from_urdf(CART.replace('<link name="rail"/>', RAIL), floating_base=floating)


def _cases(m: Model, dm, seed: int = 4, n: int = 4):
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        q, u = _random_state(m, rng)
        out.append((q, u, rng.normal(size=len(m.actuators)), rng.normal(size=len(u))))
    return out


def _expected(dm, q, u, tau, ud):
    pt = {**dm.default_parameters, **dict(zip([a.symbol.name for a in dm.model.actuators], tau))}
    n = dm.numeric
    return (n.mass_matrix(0.0, q, pt), n.forcing(0.0, q, u, pt), n.accelerations(0.0, q, u, pt),
            n.inverse_dynamics(0.0, q, u, ud, pt))


@pytest.fixture(scope="module", params=[False, True], ids=["fixed", "floating"])
def cart(request):
    m = _cart(request.param)
    return m, derive(m)


def test_python_module_agrees_with_eq61(cart):
    m, dm = cart
    mod = types.ModuleType("cart_recursive")
    exec(compile(recursive_python_source(m), "cart_recursive.py", "exec"), mod.__dict__)  # our own output
    assert mod.ACTUATORS == tuple(a.symbol.name for a in m.actuators) and mod.SPEEDS == tuple(c.name for c in m.speeds)
    for q, u, tau, ud in _cases(m, dm):
        M, h, a, tid = _expected(dm, q, u, tau, ud)
        assert _rel(mod.mass_matrix(q), M) <= TOL
        assert _rel(mod.forcing(q, u, tau), h) <= TOL
        assert _rel(mod.accelerations(q, u, tau), a) <= TOL
        assert _rel(mod.inverse_dynamics(q, u, ud, tau), tid) <= TOL
    q, u, tau, _ = _cases(m, dm, n=1)[0]
    with pytest.raises(ValueError, match=r"accelerations: q has \d+ entries, expected"):
        mod.accelerations(q[:-1], u, tau)
    with pytest.raises(ValueError, match="forcing: u is not finite"):
        mod.forcing(q, u * np.nan, tau)


@pytest.mark.skipif(NODE is None, reason="node is not installed: the generated JavaScript cannot be run")
def test_javascript_module_agrees_with_eq61(cart, tmp_path):
    m, dm = cart
    (tmp_path / "cart.mjs").write_text(recursive_javascript_source(m))
    (tmp_path / "driver.mjs").write_text(DRIVER)
    cases = _cases(m, dm)
    (tmp_path / "cases.json").write_text(json.dumps([[x.tolist() for x in c] for c in cases]))
    r = subprocess.run([NODE, str(tmp_path / "driver.mjs"), str(tmp_path / "cart.mjs"), str(tmp_path / "cases.json")],
                       capture_output=True, text=True, timeout=120, env=external_tools.environment())
    assert r.returncode == 0, r.stderr
    got = json.loads(r.stdout)
    assert got["names"] == [[c.name for c in m.coordinates], [c.name for c in m.speeds], [a.symbol.name for a in m.actuators]]
    for (q, u, tau, ud), o in zip(cases, got["out"]):
        M, h, a, tid = _expected(dm, q, u, tau, ud)
        assert _rel(o["M"], M) <= TOL and _rel(o["h"], h) <= TOL
        assert _rel(o["a"], a) <= TOL and _rel(o["id"], tid) <= TOL
    assert got["errors"][0].startswith("RangeError: accelerations: q has")
    assert got["errors"][1] == "RangeError: forcing: u is not finite"


@pytest.mark.skipif(OCTAVE is None, reason="octave-cli is not installed: the generated .m files cannot be run")
def test_octave_functions_agree_with_eq61(cart, tmp_path):
    m, dm = cart
    files = recursive_octave_source(m)
    for name, text in files.items():
        (tmp_path / name).write_text(text)
    pre = next(n for n in files if n.endswith("_core.m"))[: -len("_core.m")]
    cases = _cases(m, dm)
    lines = [f"addpath('{tmp_path}');", "function out(x), fprintf('%.17g ', x(:)); fprintf('\\n'); end"]
    for q, u, tau, ud in cases:
        v = lambda x: "[" + " ".join(repr(float(a)) for a in x) + "]"  # noqa: E731
        lines += [f"out({pre}_mass_matrix({v(q)}).');", f"out({pre}_forcing({v(q)}, {v(u)}, {v(tau)}));",
                  f"out({pre}_accelerations({v(q)}, {v(u)}, {v(tau)}));",
                  f"out({pre}_inverse_dynamics({v(q)}, {v(u)}, {v(ud)}, {v(tau)}));"]
    q = cases[0][0]
    lines += [f"try, {pre}_accelerations({q[1:].tolist()}, zeros(1, {len(m.speeds)})); catch e, disp(e.message); end",
              f"s = {pre}_info(); disp(strjoin(s.actuators, ','));"]
    script = tmp_path / "run.m"
    script.write_text("1;\n" + "\n".join(lines) + "\n")
    r = external_tools.run("octave", [str(script)], timeout=300, cwd=str(tmp_path))
    assert r.returncode == 0, r.stderr
    rows = r.stdout.strip().splitlines()
    for k, (q, u, tau, ud) in enumerate(cases):
        M, h, a, tid = _expected(dm, q, u, tau, ud)
        got = [np.array(rows[4 * k + j].split(), dtype=float) for j in range(4)]
        assert _rel(got[0].reshape(M.shape), M) <= TOL and _rel(got[1], h) <= TOL
        assert _rel(got[2], a) <= TOL and _rel(got[3], tid) <= TOL
    assert rows[-2].startswith(f"{pre}_accelerations: q has {len(q) - 1} entries")
    assert rows[-1] == ",".join(a.symbol.name for a in m.actuators)


def test_a_singular_mass_matrix_is_refused_by_name():
    """A massless leaf on a prismatic joint: its speed carries no inertia at any state, and every
    generator says so by name (the pivot folds to zero) instead of dividing by it."""
    slider = ('<mass value="0.4"/>\n    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/>')
    assert slider in CART
    m = Model.from_urdf(CART.replace(slider, '<mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>'))
    for generate in (recursive_python_source, recursive_javascript_source, recursive_octave_source,
                     recursive_c_source):
        with pytest.raises(RecursiveError, match=r"M\* is not positive definite at every state: speed 2 \(the "
                                                 r"joint of body 'slider'\) carries no inertia"):
            generate(m)


def test_mfm_codegen_recursive_writes_python_javascript_and_octave(tmp_path):
    from mfm_sym.cli import main

    path = tmp_path / "cart.urdf"
    path.write_text(CART.replace('<link name="rail"/>', RAIL))
    for lang, suffix, n in (("python", ".py", 1), ("js", ".mjs", 1), ("octave", ".m", 6)):
        assert main(["codegen", str(path), "--lang", lang, "--recursive", "--out", str(tmp_path / lang), "--quiet"]) == 0
        files = sorted((tmp_path / lang).iterdir())
        assert len(files) == n and all(f.suffix == suffix for f in files)
        assert all("generated by mfm_sym" in f.read_text().lower() for f in files)
