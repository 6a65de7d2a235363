"""Generated Octave/MATLAB functions against the engine, run with octave-cli.

For every model of :data:`mfm_sym.codegen.checking.CHECK_MODELS`, at 20 random states
``mfm_<model>_mass_matrix``, ``_forcing``, ``_qdot``, ``_prescribed``, ``_rhs``, ``_rk4_step``,
``_so3_step`` and ``_step`` must equal the engine's lambdified functions (steppers written out
again with numpy) to 1e-12 relative. Also: errors carry an identifier and name the function
and the argument, a struct of parameters works, roll/pitch/yaw and Rodrigues' formula are
right, and the files are byte-identical when generated twice (that part needs no Octave).

The tests that run Octave are skipped when ``octave-cli`` is not installed (Debian package
``octave``; ``apt-get install -y --no-install-recommends octave``).
"""

from __future__ import annotations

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

OCTAVE = external_tools.find("octave")
needs_octave = pytest.mark.skipif(
    OCTAVE is None, reason="octave-cli is not installed (Debian package 'octave'): the generated .m files cannot be run")

TOLERANCE = 1e-12
N_STATES = 20
OUTPUTS = ("prescribed", "mass_matrix", "forcing", "qdot", "rhs", "rk4_step", "so3_step", "step")


@lru_cache(maxsize=None)
def derived(name: str):
    return derive(CHECK_MODELS[name]())


def matrix(rows, ncols: int) -> str:
    """An Octave matrix literal that reads back exactly (repr of a float round-trips)."""
    if not rows or ncols == 0:
        return f"zeros({len(rows)}, {ncols})"
    return "[" + "; ".join(" ".join(repr(float(v)) for v in r) for r in rows) + "]"


def octave(folder: Path, script: str) -> subprocess.CompletedProcess:
    path = folder / "driver_script.m"
    path.write_text(script)
    return external_tools.run("octave", [str(path)], timeout=600, cwd=str(folder))


@needs_octave
@pytest.mark.parametrize("name", list(CHECK_MODELS))
def test_octave_functions_match_the_engine(tmp_path, name):
    dm = derived(name)
    generate(dm, "octave", tmp_path)
    pre = "mfm_" + dm.model.name
    samples = sample_inputs(dm, N_STATES, seed=19)
    nq, nu, np_ = len(dm.coordinates), len(dm.speeds), len(dm.parameters)
    calls = {
        "prescribed": f"{pre}_prescribed(t, p)'",  # rows [value, rate, acceleration], printed row by row
        "mass_matrix": f"{pre}_mass_matrix(t, q, p)'",
        "forcing": f"{pre}_forcing(t, q, u, p)",
        "qdot": f"{pre}_qdot(t, q', u, p)",  # a row vector is accepted too
        "rhs": f"{pre}_rhs(t, y, ps)",  # a struct of parameters
        "rk4_step": f"{pre}_rk4_step(t, y, dt, p)",
        "so3_step": f"{pre}_so3_step(t, y, dt, p)",
        "step": f"{pre}_step(y, t, dt, ps)",
    }
    fields = ", ".join(f"'{n}', p({i + 1})" for i, n in enumerate(dm.parameters))
    script = "\n".join([
        f"T = {matrix([[s.t] for s in samples], 1)};",
        f"DT = {matrix([[s.dt] for s in samples], 1)};",
        f"Q = {matrix([s.q for s in samples], nq)};",
        f"U = {matrix([s.u for s in samples], nu)};",
        f"P = {matrix([s.p for s in samples], np_)};",
        "for i = 1:rows(Q)",
        "  t = T(i); dt = DT(i); q = Q(i, :)'; u = U(i, :)'; p = P(i, :)'; y = [q; u];",
        f"  ps = struct({fields});" if np_ else "  ps = p;",
        *[f"  v = {call}; fprintf('{key}'); fprintf(' %.17g', v); fprintf('\\n');" for key, call in calls.items()],
        "end",
    ])
    r = octave(tmp_path, script)
    assert r.returncode == 0, r.stderr
    lines = iter(r.stdout.strip().splitlines())
    results = []
    for _ in samples:
        got = {}
        for key in OUTPUTS:
            k, *values = next(lines).split()
            assert k == key
            got[key] = np.array([float(v) for v in values])
        results.append(got)
    worst = compare_with_reference(dm, samples, results, TOLERANCE)
    print(name, {k: f"{v:.1e}" for k, v in worst.items()})


@needs_octave
def test_errors_name_the_function_and_the_argument(tmp_path):
    dm = derived("double_pendulum")
    generate(dm, "octave", tmp_path)
    pre = "mfm_double_pendulum"
    p_ok = ", ".join(f"'{n}', 1.0" for n in dm.parameters)
    script = "\n".join([
        f"p = struct({p_ok});",
        "function report(f)",
        "  try",
        "    f();",
        "    printf('no error\\n');",
        "  catch err",
        "    printf('%s|%s\\n', err.identifier, err.message);",
        "  end",
        "end",
        f"report(@() {pre}_mass_matrix(0, [0.1; 0.2; 0.3], p));",
        f"report(@() {pre}_forcing(0, [0.1; 0.2], [0; 0], rmfield(p, 'g')));",
        f"report(@() {pre}_qdot(0, [0.1; 0.2], 'ab', p));",
        f"report(@() {pre}_rhs(0, [0.1; 0.2; 0; 0], setfield(setfield(p, 'm2', 0), 'J2', 0)));",
        f"report(@() {pre}_parameter_vector(setfield(p, 'gravity', 9.81)));",
        f"disp({pre}_roll_pitch_yaw(eye(3)));",
        f"info = {pre}_info(); printf('%s\\n', strjoin(info.parameters, ','));",
    ])
    r = octave(tmp_path, "1;\n" + script)
    assert r.returncode == 0, r.stderr
    out = r.stdout.strip().splitlines()
    assert out[0] == f"{pre}:size|{pre}_mass_matrix: q needs 2 values (theta1, theta2), got 3"
    assert out[1] == f"{pre}:missing|{pre}_parameter_vector: missing parameter values for g"
    assert out[2] == f"{pre}:type|{pre}_qdot: u must be real numbers (theta1_dot, theta2_dot)"
    assert out[3].startswith(f"{pre}:singular|{pre}_rhs: the mass matrix M* is not positive definite") and "theta2_dot" in out[3]
    assert out[4].startswith(f"{pre}:unknown|{pre}_parameter_vector: unknown parameters gravity")
    assert out[5].split() == ["0", "0", "0"]
    assert out[6] == ",".join(dm.parameters)


@needs_octave
def test_roll_pitch_yaw_and_exp_so3(tmp_path):
    import scipy.linalg

    from mfm_sym.lie.numeric import tilde

    generate(derived("heavy_top"), "octave", tmp_path)
    rng = np.random.default_rng(23)
    angles = [(rng.uniform(-np.pi, np.pi), rng.uniform(-np.pi / 2, np.pi / 2), rng.uniform(-np.pi, np.pi))
              for _ in range(20)]
    Rs = [rot3(y) @ rot2(p) @ rot1(r) for r, p, y in angles]
    lines = [f"R = {matrix(R.tolist(), 3)}; fprintf(' %.17g', mfm_heavy_top_roll_pitch_yaw(R)); fprintf('\\n');"
             for R in Rs]
    lines.append("fprintf(' %.17g', mfm_heavy_top_exp_so3([0.3; -0.2; 0.1], 0.5)'); fprintf('\\n');")
    r = octave(tmp_path, "\n".join(lines))
    assert r.returncode == 0, r.stderr
    out = [[float(v) for v in line.split()] for line in r.stdout.strip().splitlines()]
    np.testing.assert_allclose(out[:-1], angles, atol=1e-9)
    np.testing.assert_allclose(np.reshape(out[-1], (3, 3)), scipy.linalg.expm(0.5 * tilde([0.3, -0.2, 0.1])),
                               rtol=0, atol=2e-15)


def test_octave_is_identical_when_generated_twice_and_documents_its_arguments():
    a = generate_source(derive(CHECK_MODELS["ship_crane"]()), "octave")
    b = generate_source(derive(CHECK_MODELS["ship_crane"]()), "octave")
    assert a == b
    dm = derived("ship_crane")
    expected = {f"mfm_ship_crane_{f}.m" for f in ("info", "check_vector", "parameter_vector", "prescribed",
                                                   "mass_matrix", "forcing", "qdot", "rhs", "rk4_step",
                                                   "so3_step", "step", "exp_so3", "roll_pitch_yaw")}
    assert set(a) == expected
    for file, text in a.items():
        assert text.startswith("% mfm_ship_crane_*.m (Octave/MATLAB, one function per file): the equations of "
                               "motion of the model 'ship_crane', generated by mfm_sym 0.1.0.")
        assert "Units: as the parameters you pass" in text
        head = "\n".join(line for line in text.splitlines() if line.startswith("%"))
        assert [n for n in re.findall(r"^%    p\((\d+)\)\s+(\w+)", head, flags=re.M)] == \
            [(str(i + 1), n) for i, n in enumerate(dm.parameters)]
        assert re.search(rf"^function .*\b{file[:-2]}\(", text, flags=re.M), file  # one function per file, named so
        assert not re.search(r"\d{4}-\d{2}-\d{2}|\d\d:\d\d:\d\d|/tmp/|/work/|/home/", text)
