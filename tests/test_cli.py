"""The ``mfm`` command line: subcommands, outputs checked against closed forms, one-line errors,
plugins, progress display."""

from __future__ import annotations

import io
import subprocess
import sys
import types
from pathlib import Path

import numpy as np
import pytest

from mfm_sym import cli
from mfm_sym.models import READY_MODELS
from mfm_sym.simulation import SimulationResult, load_csv

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def run(capsys, *argv):
    code = cli.main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_models_lists_every_ready_model(capsys):
    code, out, err = run(capsys, "models")
    assert code == 0 and err == ""
    names = [line.split()[0] for line in out.splitlines()]
    assert names == [*READY_MODELS, "chainN"]


def test_simulate_pendulum_matches_small_oscillation(capsys, tmp_path):
    """θ(t) ≈ θ0 cos(Ω t), Ω² = m g l / (J + m l²), with parameters and θ0 from the command line."""
    csv = tmp_path / "p.csv"
    code, out, err = run(capsys, "simulate", "planar_pendulum", "--t-end", "2", "--dt", "0.01",
                         "--param", "m=2,l=0.6", "--param", "J=0.1", "--initial", "theta=0.001",
                         "--csv", str(csv), "--quiet")
    assert code == 0, err
    assert "model planar_pendulum: lie-rk4, t = 0 … 2 s, dt = 0.01, 200 steps" in out
    assert f"wrote {csv}" in out
    cols = load_csv(csv)
    Omega = np.sqrt(2 * 9.81 * 0.6 / (0.1 + 2 * 0.36))
    assert np.allclose(cols["theta"], 0.001 * np.cos(Omega * cols["t"]), atol=1e-9)
    assert cols["t"][-1] == 2.0


def test_simulate_model_file_with_its_settings(capsys, tmp_path):
    npz, png = tmp_path / "r.npz", tmp_path / "r.png"
    code, out, err = run(capsys, "simulate", str(EXAMPLES / "double_pendulum.toml"), "--t-end", "0.5",
                         "--method", "solve_ivp", "--npz", str(npz), "--plot", str(png), "-q")
    assert code == 0, err
    res = SimulationResult.load_npz(npz)
    assert res.model_name == "double_pendulum_rods" and res.method == "solve_ivp"
    assert res.dt == 0.005 and res.q[0].tolist() == [1.0, 0.5]  # the file's dt and initial state
    assert np.ptp(res.E) < 1e-8
    assert png.read_bytes()[:4] == b"\x89PNG"


def test_simulate_prints_orientation_and_orthogonality(capsys):
    code, out, err = run(capsys, "simulate", "heavy_top", "--t-end", "0.2", "--method", "midpoint", "-q")
    assert code == 0, err
    assert "roll1 =" in out and "yaw1 =" in out and "R1_11" not in out
    assert "max |R^T R - I| =" in out


@pytest.mark.parametrize("argv,expected", [
    (["simulate", "no_such_model"], "mfm: error: no ready model 'no_such_model'"),
    (["simulate", "missing.toml"], "mfm: error: missing.toml: no such model file"),
    (["simulate", "heavy_top", "--param", "m=__import__('os')"], "not a number (expressions are not evaluated)"),
    (["simulate", "heavy_top", "--param", "mass=1"], "unknown parameter(s) mass"),
    (["simulate", "heavy_top", "--param", "m"], "expected NAME=VALUE"),
    (["simulate", "heavy_top", "--initial", "omega=1"], "initial 'omega': not a coordinate"),
    (["simulate", "heavy_top", "--dt", "-1"], "dt must be positive"),
    (["simulate", "heavy_top", "--method", "euler"], "mfm simulate: error: argument --method: invalid choice"),
    (["simulate"], "mfm simulate: error: the following arguments are required: MODEL"),
    (["nonsense"], "mfm: error: argument COMMAND: invalid choice: 'nonsense'"),
    (["codegen", "heavy_top", "--lang", "fortran", "--out", "x"], "argument --lang: invalid choice"),
])
def test_errors_are_one_line_with_exit_code_2(capsys, argv, expected):
    code, out, err = run(capsys, *argv, "-q") if argv[0] == "simulate" and len(argv) > 1 else run(capsys, *argv)
    assert code == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and expected in lines[0], err
    assert "Traceback" not in err


def test_model_file_error_names_the_line(capsys, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text((EXAMPLES / "double_pendulum.toml").read_text().replace('mass = "m2"', 'mass = "m3"'))
    code, out, err = run(capsys, "derive", str(bad))
    assert code == 2
    n = next(i for i, line in enumerate(bad.read_text().splitlines(), 1) if 'mass = "m3"' in line)
    assert err.strip() == (f"mfm: error: bad.toml:{n}: [[body]] #2 'link2', key 'mass': 'm3': unknown name 'm3' "
                           "(did you mean 'm1'?) at character 1")


def test_debug_shows_the_traceback(capsys):
    code, out, err = run(capsys, "simulate", "no_such_model", "--debug")
    assert code == 2 and "Traceback" in err and err.strip().splitlines()[-1].startswith("mfm: error:")


def test_internal_errors_are_reported_as_such(capsys, monkeypatch):
    def broken(args):
        raise ZeroDivisionError("division by zero")

    monkeypatch.setattr(cli, "cmd_models", broken)
    code, out, err = run(capsys, "models")
    assert code == 1
    assert err.strip() == "mfm: internal error: ZeroDivisionError: division by zero (run with --debug for the traceback)"


def test_derive_outputs(capsys, tmp_path):
    tex, md, ltx = tmp_path / "p.tex", tmp_path / "p.md", tmp_path / "p.txt"
    code, out, err = run(capsys, "derive", "planar_pendulum", "--tex", str(tex), "--markdown", str(md),
                         "--latex", str(ltx), "-q")
    assert code == 0, err
    assert "coordinates: theta" in out and "parameters:  m, J, l, g" in out
    assert tex.read_text().startswith("\\documentclass") and tex.read_text().rstrip().endswith("\\end{document}")
    assert md.read_text().startswith("## Derivation of the equations of motion: planar_pendulum")
    assert "(Eq. 61)" in md.read_text()
    assert len(ltx.read_text().split("\n\n")) == md.read_text().count("### ")
    code, out, err = run(capsys, "derive", "planar_pendulum", "--markdown", "-", "-q")
    assert code == 0 and out.startswith("## Derivation") and "coordinates: theta" in err


def test_codegen_writes_code(capsys, tmp_path):
    pytest.importorskip("mfm_sym.codegen", reason="mfm_sym.codegen is not in this checkout")
    code, out, err = run(capsys, "codegen", "double_pendulum", "--lang", "python", "--out", str(tmp_path / "gen"), "-q")
    assert code == 0, err
    files = sorted((tmp_path / "gen").iterdir())
    assert files and all(f"wrote {f}" in out for f in files)


def test_codegen_without_the_module_says_so(capsys, monkeypatch):
    real = cli.importlib.import_module

    def fake(name, *a, **k):
        if name == "mfm_sym.codegen":
            raise ModuleNotFoundError("No module named 'mfm_sym.codegen'", name="mfm_sym.codegen")
        return real(name, *a, **k)

    monkeypatch.setattr(cli.importlib, "import_module", fake)
    code, out, err = run(capsys, "codegen", "double_pendulum", "--lang", "c", "--out", "x")
    assert code == 2
    assert err.strip() == "mfm: error: code generation is not available in this installation (no mfm_sym.codegen)"


def test_plugins_register_subcommands(capsys, monkeypatch):
    plugin = types.ModuleType("fake_mfm_plugin")

    def register(sub):
        p = sub.add_parser("hello", help="say hello")
        p.add_argument("--name", default="world")
        p.set_defaults(handler=lambda args: print(f"hello {args.name}") or 0)
        q = sub.add_parser("fail")
        q.set_defaults(handler=lambda args: (_ for _ in ()).throw(cli.CLIError("no exercises here")))

    plugin.register = register
    monkeypatch.setitem(sys.modules, "fake_mfm_plugin", plugin)
    monkeypatch.setattr(cli, "PLUGINS", ("fake_mfm_plugin", "mfm_sym.no_such_plugin"))
    assert run(capsys, "hello", "--name", "MFM")[:2] == (0, "hello MFM\n")
    code, out, err = run(capsys, "fail")
    assert code == 2 and err.strip() == "mfm: error: no exercises here"
    assert "hello" in run(capsys, "--help")[1]


def test_help_everywhere(capsys):
    for argv in ([], ["models"], ["derive"], ["simulate"], ["codegen"]):
        code, out, err = run(capsys, *argv, "--help")
        assert code == 0 and out.startswith("usage: mfm"), argv
    code, out, err = run(capsys)
    assert code == 2 and "usage: mfm" in err


def test_entry_point_runs():
    exe = Path(sys.executable).with_name("mfm")
    cmd = [str(exe)] if exe.exists() else [sys.executable, "-m", "mfm_sym.cli"]
    done = subprocess.run([*cmd, "models"], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0 and "heavy_top" in done.stdout
    done = subprocess.run([*cmd, "simulate", "nope"], capture_output=True, text=True, timeout=120)
    assert done.returncode == 2 and done.stderr.count("\n") == 1


# ------------------------------------------------------------------------------------ progress


class FakeStream(io.StringIO):
    def __init__(self, tty: bool):
        super().__init__()
        self._tty = tty

    def isatty(self):
        return self._tty


def test_progress_is_silent_for_quick_work():
    s = FakeStream(False)
    with cli.Progress("quick", stream=s, delay=1.0) as p:
        p.update(0.5)
    assert s.getvalue() == ""


def test_progress_shows_slow_work():
    s = FakeStream(False)
    with cli.Progress("slow", stream=s, delay=0.0) as p:
        p.update(0.25, "step 1")
    lines = s.getvalue().splitlines()
    assert lines[0].startswith("slow:  25.0% step 1 (") and lines[-1].startswith("slow: done in")


def test_progress_on_a_terminal_redraws_in_place(monkeypatch):
    import time

    s = FakeStream(True)
    monkeypatch.setattr(cli.os, "get_terminal_size", lambda fd: types.SimpleNamespace(columns=60))
    monkeypatch.setattr(s, "fileno", lambda: 2, raising=False)
    with cli.Progress("tty", stream=s, delay=0.0) as p:
        p.update(0.5)
        time.sleep(0.5)
    text = s.getvalue()
    assert text.startswith("\r") and "tty:  50.0%" in text and text.endswith("\n") and "done in" in text


def test_progress_can_be_disabled():
    s = FakeStream(False)
    with cli.Progress("off", stream=s, delay=0.0, enabled=False) as p:
        p.update(0.5)
    assert s.getvalue() == ""


def test_a_broken_plugin_does_not_break_the_other_commands(capsys, monkeypatch):
    plugin = types.ModuleType("broken_mfm_plugin")

    def register(sub):
        raise RuntimeError("bad plugin")

    plugin.register = register
    monkeypatch.setitem(sys.modules, "broken_mfm_plugin", plugin)
    monkeypatch.setattr(cli, "PLUGINS", ("broken_mfm_plugin",))
    code, out, err = run(capsys, "models")
    assert code == 0 and "heavy_top" in out
    assert err.strip() == ("mfm: warning: the subcommands of broken_mfm_plugin are unavailable "
                           "(RuntimeError: bad plugin)")
