"""Benchmark: right-hand-side evaluations per second, four ways, and the thesis's 3000-step run.

For the ship–crane (thesis section 3) and spatial chains of 2–10 links this measures how many
evaluations of d/dt [q, u] per second each of these gives:

* ``lambdify``: the engine's ``DerivedModel.numeric.rhs`` (``sympy.lambdify`` with cse, M* solved
  numerically);
* ``python``: the generated numpy-only Python module (``mfm_sym.codegen``, ``rhs``);
* ``C``: the generated C, timed inside a C loop (a small driver written here calls ``rhs`` N times
  between two ``clock_gettime`` calls), compiled with ``gcc -O2 -std=c99``; with valgrind
  installed, also its instructions per rhs (callgrind), which no other load can change;
* ``Kane``: a baseline written here with ``sympy.physics.mechanics``: ``KanesMethod`` for the same
  system, ``lambdify`` (cse) of the full mass matrix and forcing, ``numpy.linalg.solve`` per call.
  The ship's orientation is given by 3-2-1 angles there (Kane needs coordinates). Before timing,
  its accelerations are checked against the MFM's at a random state.

Then the thesis's run (section 4, appendix D): 3000 SO(3) steps of 0.05 s of the simplified
ship–crane with the thesis's numbers, with the generated C, the generated Python, and the
engine's rhs in a numpy stepper.

Usage::

    python benchmarks/bench_codegen.py                  # ship–crane and chains of 2..10 links
    python benchmarks/bench_codegen.py --links 2 4      # chains of 2..4 links only
    python benchmarks/bench_codegen.py --json out.json --markdown out.md

Deriving and lambdifying the 10-link chain takes minutes of sympy time (both for the MFM and
for Kane). Rates are per second of CPU time of the measuring process (so that other work on a
shared machine does not count), the best of three timed runs of at least ``--seconds`` each.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import sympy as sp
from sympy.physics.mechanics import KanesMethod, Point, ReferenceFrame, RigidBody, dynamicsymbols, inertia

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from mfm_sym import derive, external_tools, models  # noqa: E402
from mfm_sym.codegen import generate, system_of  # noqa: E402
from mfm_sym.codegen.checking import sample_inputs, so3_step_reference  # noqa: E402
from mfm_sym.thesis.parameters import model_parameters  # noqa: E402

T = dynamicsymbols._t
CHECK_STEPS = 500  # the thesis run's implementations are compared after this many steps (25 s)
GOALS = {"lambdify_ship_crane_rhs_per_s": 50_000, "c_ship_crane_rhs_per_s": 1_000_000, "thesis_run_s": 0.5}


# ---------------------------------------------------------------------------------- timing


def clock() -> float:
    """CPU time of this process: other load on a shared machine does not count (wall time would)."""
    return time.process_time()


def rate(fn, seconds: float, repeats: int = 3) -> float:
    """Calls per CPU second of ``fn()``: the best of ``repeats`` runs of at least ``seconds`` each."""
    fn()
    best = 0.0
    for _ in range(repeats):
        n, batch = 0, 1
        t0 = clock()
        while True:
            for _ in range(batch):
                fn()
            n += batch
            el = clock() - t0
            if el >= seconds:
                break
            batch *= 2
        best = max(best, n / el)
    return best


# ---------------------------------------------------------------------------------- Kane baseline


def _angles_321(R: np.ndarray) -> list[float]:
    """(a1, a2, a3) with R = R3(a1) R2(a2) R1(a3)."""
    return [float(np.arctan2(R[1, 0], R[0, 0])), float(np.arctan2(-R[2, 0], np.hypot(R[2, 1], R[2, 2]))),
            float(np.arctan2(R[2, 1], R[2, 2]))]


class KaneBaseline:
    """KanesMethod equations of a system, lambdified with cse: rhs(t, y) = solve(M_full, f_full)."""

    def __init__(self, N, q, u, kd, bodies, loads, params: dict[str, sp.Symbol], to_kane):
        kane = KanesMethod(N, q_ind=q, u_ind=u, kd_eqs=kd)
        kane.kanes_equations(bodies, loads)
        qs = [sp.Symbol(f"q{i}") for i in range(len(q))]
        us = [sp.Symbol(f"u{i}") for i in range(len(u))]
        rep = dict(zip(q, qs)) | dict(zip(u, us))
        self.names = sorted(params)
        args = [T, *qs, *us, *(params[n] for n in self.names)]
        self._M = sp.lambdify(args, kane.mass_matrix_full.xreplace(rep), modules="numpy", cse=True)
        self._f = sp.lambdify(args, kane.forcing_full.xreplace(rep), modules="numpy", cse=True)
        self.nq = len(q)
        self.to_kane = to_kane  # MFM y → Kane y

    def bind(self, p: dict[str, float]):
        pv = [p[n] for n in self.names]

        def rhs(t, y):
            return np.linalg.solve(self._M(t, *y, *pv), self._f(t, *y, *pv)).ravel()

        return rhs


def kane_ship_crane() -> KaneBaseline:
    """Ship (free, 3-2-1 angles, u = ẋ inertial and ω body), crane about the ship's e3 at h, boom
    about the crane's e2 at d; gravity, Fw and Mw on the ship, motors Mc and Mb with reactions."""
    N, O = ReferenceFrame("N"), Point("O")
    O.set_vel(N, 0)
    names = ("m1 m2 m3 J11 J12 J13 J21 J22 J23 J31 J32 J33 h1 h2 h3 d1 d2 d3 g Mc Mb "
             "Fw1 Fw2 Fw3 Mw1 Mw2 Mw3").split()
    p = {n: sp.Symbol(n, real=True) for n in names}
    x, v, a, w = (dynamicsymbols(f"{s}1:4") for s in ("x", "v", "a", "w"))
    phi, xi, phid, xid = dynamicsymbols("phi xi phid xid")
    S = ReferenceFrame("S")
    S.orient_body_fixed(N, a, "321")
    kd = [S.ang_vel_in(N).dot(e) - wi for e, wi in zip((S.x, S.y, S.z), w)]
    S.set_ang_vel(N, w[0] * S.x + w[1] * S.y + w[2] * S.z)
    C = ReferenceFrame("C")
    C.orient_axis(S, S.z, phi)
    C.set_ang_vel(S, phid * S.z)
    B = ReferenceFrame("B")
    B.orient_axis(C, C.y, xi)
    B.set_ang_vel(C, xid * C.y)
    P1 = O.locatenew("P1", x[0] * N.x + x[1] * N.y + x[2] * N.z)
    P1.set_vel(N, v[0] * N.x + v[1] * N.y + v[2] * N.z)
    P2 = P1.locatenew("P2", p["h1"] * S.x + p["h2"] * S.y + p["h3"] * S.z)
    P2.v2pt_theory(P1, N, S)
    P3 = P2.locatenew("P3", p["d1"] * C.x + p["d2"] * C.y + p["d3"] * C.z)
    P3.v2pt_theory(P2, N, C)
    bodies = [RigidBody("ship", P1, S, p["m1"], (inertia(S, p["J11"], p["J12"], p["J13"]), P1)),
              RigidBody("crane", P2, C, p["m2"], (inertia(C, p["J21"], p["J22"], p["J23"]), P2)),
              RigidBody("boom", P3, B, p["m3"], (inertia(B, p["J31"], p["J32"], p["J33"]), P3))]
    g = p["g"]
    loads = [(P1, -p["m1"] * g * N.z), (P2, -p["m2"] * g * N.z), (P3, -p["m3"] * g * N.z),
             (P1, p["Fw1"] * N.x + p["Fw2"] * N.y + p["Fw3"] * N.z),
             (S, p["Mw1"] * S.x + p["Mw2"] * S.y + p["Mw3"] * S.z),
             (C, p["Mc"] * S.z), (S, -p["Mc"] * S.z), (B, p["Mb"] * C.y), (C, -p["Mb"] * C.y)]
    kd = [xi_.diff(T) - vi for xi_, vi in zip(x, v)] + kd + [phi.diff(T) - phid, xi.diff(T) - xid]

    def to_kane(y):  # MFM [x, R (9), φ, ξ, u (8)] → Kane [x, a1..a3, φ, ξ, u]
        return np.concatenate([y[:3], _angles_321(y[3:12].reshape(3, 3)), y[12:14], y[14:]])

    return KaneBaseline(N, list(x) + list(a) + [phi, xi], list(v) + list(w) + [phid, xid], kd, bodies, loads, p,
                        to_kane)


def kane_chain(n: int) -> KaneBaseline:
    """n links from the origin, link k about its parent's e2 (k odd) or e1 (k even); CM at −l_k e3
    and the next joint at −L_k e3 from its joint (link frame); gravity −g e3."""
    N, O = ReferenceFrame("N"), Point("O")
    O.set_vel(N, 0)
    names = ["g"] + [f"{s}{k}" for k in range(1, n + 1) for s in ("m", "l")]
    names += [f"J{k}{i}" for k in range(1, n + 1) for i in (1, 2, 3)] + [f"L{k}" for k in range(1, n)]
    p = {s: sp.Symbol(s, real=True) for s in names}
    th = [dynamicsymbols(f"th{k}") for k in range(1, n + 1)]
    om = [dynamicsymbols(f"om{k}") for k in range(1, n + 1)]
    parent, joint, bodies, loads = N, O, [], []
    for k in range(1, n + 1):
        L = ReferenceFrame(f"L{k}")
        axis = parent.y if k % 2 else parent.x
        L.orient_axis(parent, axis, th[k - 1])
        L.set_ang_vel(parent, om[k - 1] * axis)
        G = joint.locatenew(f"G{k}", -p[f"l{k}"] * L.z)
        G.v2pt_theory(joint, N, L)
        bodies.append(RigidBody(f"link{k}", G, L, p[f"m{k}"], (inertia(L, p[f"J{k}1"], p[f"J{k}2"], p[f"J{k}3"]), G)))
        loads.append((G, -p[f"m{k}"] * p["g"] * N.z))
        if k < n:
            nxt = joint.locatenew(f"Q{k + 1}", -p[f"L{k}"] * L.z)
            nxt.v2pt_theory(joint, N, L)
            joint = nxt
        parent = L
    return KaneBaseline(N, th, om, [a.diff(T) - b for a, b in zip(th, om)], bodies, loads, p, lambda y: np.asarray(y))


# ---------------------------------------------------------------------------------- C driver

_C_DRIVER = r"""
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "PREFIX.h"

static const double y_init[PREFIX_UPPER_NY] = {Y0};
static const double p[PREFIX_UPPER_NP > 0 ? PREFIX_UPPER_NP : 1] = {P0};

static double now(void) /* CPU time of the process: other load on the machine does not count */
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char **argv)
{
    const long n = argc > 2 ? atol(argv[2]) : 1000000L;
    double y[PREFIX_UPPER_NY], yd[PREFIX_UPPER_NY], sink = 0.0, t = 0.0, t0, el;
    long i;
    int err = 0;
    memcpy(y, y_init, sizeof y);
    if (argc > 1 && strcmp(argv[1], "steps") == 0) {
        const double dt = atof(argv[3]);
        t = atof(argv[4]);
        t0 = now();
        for (i = 0; i < n && !err; ++i, t += dt) err = PREFIX_step(y, t, dt, p);
        el = now() - t0;
        sink = y[0];
    } else {
        t0 = now();
        for (i = 0; i < n; ++i) {
            err |= PREFIX_rhs(t, y, p, yd);
            sink += yd[PREFIX_UPPER_NY - 1];
            t += 1e-9;
        }
        el = now() - t0;
    }
    printf("%.9f %d %.17g\n", el, err, sink);
    for (i = 0; i < PREFIX_UPPER_NY; ++i) printf("%.17g ", y[i]);
    printf("\n");
    return err;
}
"""


def build_c(dm, y0, p, folder: Path) -> Path:
    paths = generate(dm, "c", folder)
    src = next(x for x in paths if x.suffix == ".c")
    pre = src.stem
    driver = (_C_DRIVER.replace("PREFIX_UPPER", pre.upper()).replace("PREFIX", pre)
              .replace("{Y0}", "{" + ", ".join(repr(float(v)) for v in y0) + "}")
              .replace("{P0}", "{" + (", ".join(repr(float(v)) for v in p) or "0") + "}"))
    (folder / "driver.c").write_text(driver)
    exe = folder / "bench"
    external_tools.run("gcc", ["-O2", "-std=c99", "-D_POSIX_C_SOURCE=199309L", "-Wall", "-Wextra",
                              "-Werror", "-o", str(exe), str(folder / "driver.c"), str(src), "-lm"], check=True)
    return exe


def c_rhs_rate(exe: Path, seconds: float) -> float:
    n = 10_000
    while True:
        out = subprocess.run([str(exe), "rhs", str(n)], capture_output=True, text=True, check=True).stdout.split()
        el = float(out[0])
        if el >= seconds:
            break
        n = int(n * max(2.0, 1.2 * seconds / max(el, 1e-6)))
    best = n / el
    for _ in range(2):
        el = float(subprocess.run([str(exe), "rhs", str(n)], capture_output=True, text=True, check=True).stdout.split()[0])
        best = max(best, n / el)
    return best


def c_instructions_per_rhs(exe: Path) -> float | None:
    """Instructions per rhs by callgrind (repeatable whatever the load): (I(2n) − I(n))/n."""
    valgrind = shutil.which("valgrind")
    if valgrind is None:
        return None
    counts = []
    for n in (2000, 4000):
        with tempfile.TemporaryDirectory() as tmp:
            r = subprocess.run([valgrind, "--tool=callgrind", f"--callgrind-out-file={tmp}/cg.out", str(exe), "rhs", str(n)],
                               capture_output=True, text=True)
            line = next((ln for ln in r.stderr.splitlines() if "Collected" in ln), None)
            if r.returncode != 0 or line is None:
                return None
            counts.append(int(line.split(":")[1].strip()))
    return (counts[1] - counts[0]) / 2000


def load_python(dm, folder: Path):
    [path] = generate(dm, "python", folder)
    spec = importlib.util.spec_from_file_location(path.stem, path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


# ---------------------------------------------------------------------------------- runs


def bench_system(name: str, seconds: float, work: Path) -> dict:
    print(f"[{name}] deriving ...", flush=True)
    t0 = clock()
    model = models.ship_crane() if name == "ship_crane" else models.chain(int(name[5:]))
    dm = derive(model)
    system = system_of(dm)
    t_derive = clock() - t0
    s = sample_inputs(dm, 1, seed=2024)[0]
    p = dict(zip(dm.parameters, s.p))
    y = np.array(s.y)
    row: dict = {"system": name, "speeds": len(dm.speeds), "state": len(y), "cse_temporaries": system.cse_count,
                 "derive_and_cse_s": round(t_derive, 2)}

    t0 = clock()
    num = dm.numeric
    num.rhs(s.t, y, p)
    row["lambdify_build_s"] = round(clock() - t0, 2)
    ref = num.rhs(s.t, y, p)
    row["lambdify"] = rate(lambda: num.rhs(s.t, y, p), seconds)

    mod = load_python(dm, work / name / "py")
    pv = list(s.p)
    assert np.allclose(mod.rhs(s.t, y, pv), ref, rtol=1e-10, atol=1e-12)
    row["python"] = rate(lambda: mod.rhs(s.t, y, pv), seconds)

    exe = build_c(dm, y, s.p, work / name / "c")
    row["c"] = c_rhs_rate(exe, seconds)
    row["c_instructions_per_rhs"] = c_instructions_per_rhs(exe)

    print(f"[{name}] building the Kane baseline ...", flush=True)
    t0 = clock()
    kb = kane_ship_crane() if name == "ship_crane" else kane_chain(int(name[5:]))
    row["kane_build_s"] = round(clock() - t0, 2)
    krhs = kb.bind(p)
    yk = kb.to_kane(y)
    nu = len(dm.speeds)
    err = float(np.max(np.abs(krhs(s.t, yk)[-nu:] - ref[-nu:])) / np.max(np.abs(ref[-nu:])))
    assert err < 1e-8, f"{name}: the Kane baseline's accelerations differ from the MFM's by {err:.1e}"
    row["kane_check_error"] = err
    row["kane"] = rate(lambda: krhs(s.t, yk), seconds)
    print(f"[{name}] lambdify {row['lambdify']:,.0f}/s  python {row['python']:,.0f}/s  C {row['c']:,.0f}/s  "
          f"Kane {row['kane']:,.0f}/s", flush=True)
    return row


def thesis_run(work: Path) -> dict:
    """3000 SO(3) steps of 0.05 s from t = 0.01 s (section 4), R(0) = I, ω(0) = 0."""
    dm = derive(models.simplified_ship_crane())
    values = model_parameters()
    p = {n: values[n] for n in dm.parameters}
    pv = [p[n] for n in dm.parameters]
    y0 = np.concatenate([np.eye(3).ravel(), np.zeros(3)])
    steps, dt, t0 = 3000, 0.05, 0.01
    out: dict = {"steps": steps, "dt": dt}

    exe = build_c(dm, y0, pv, work / "thesis" / "c")
    best = float("inf")
    for _ in range(3):
        res = subprocess.run([str(exe), "steps", str(steps), str(dt), str(t0)], capture_output=True, text=True, check=True)
        best = min(best, float(res.stdout.split()[0]))
    out["c_s"] = best
    res = subprocess.run([str(exe), "steps", str(CHECK_STEPS), str(dt), str(t0)], capture_output=True, text=True, check=True)
    y_c = np.array([float(v) for v in res.stdout.splitlines()[1].split()])

    mod = load_python(dm, work / "thesis" / "py")
    best = float("inf")
    for _ in range(3):
        y = list(y0)
        start = clock()
        for k in range(steps):
            y = mod.step(y, t0 + k * dt, dt, pv)
            if k == CHECK_STEPS - 1:
                y_py = np.array(y)
        best = min(best, clock() - start)
    out["python_s"] = best
    R = np.asarray(y, dtype=float)[:9].reshape(3, 3)
    out["orthogonality_error"] = float(np.linalg.norm(R.T @ R - np.eye(3)))

    num = dm.numeric
    start = clock()
    y_l = y0.copy()
    for k in range(steps):
        y_l = so3_step_reference(lambda t, yy: num.rhs(t, yy, p), t0 + k * dt, y_l, dt, [(0, 0)], 9)
        if k == CHECK_STEPS - 1:
            y_l500 = y_l.copy()
    out["lambdify_s"] = clock() - start
    # the run amplifies round-off (1e-15 grows to O(1) by t ~ 110 s): compare where it has not
    out["compared_after_s"] = CHECK_STEPS * dt
    out["c_vs_python"] = float(np.max(np.abs(y_c - y_py)))
    out["python_vs_lambdify"] = float(np.max(np.abs(y_py - y_l500)))
    return out


def machine() -> dict:
    gcc = external_tools.run("gcc", ["--version"]).stdout.splitlines()
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {"cpu": cpu, "cores": os.cpu_count(), "python": platform.python_version(), "numpy": np.__version__,
            "sympy": sp.__version__, "gcc": gcc[0] if gcc else "?",
            "load_average_at_start": [round(x, 2) for x in os.getloadavg()] if hasattr(os, "getloadavg") else None}


def markdown(result: dict) -> str:
    m = result["machine"]
    lines = [
        "### Code generation: rhs evaluations per second (of CPU time)",
        "",
        f"{m['cpu']}, {m['cores']} cores; Python {m['python']}, numpy {m['numpy']}, sympy {m['sympy']}, {m['gcc']}; "
        f"load average at the start {m['load_average_at_start']}.",
        "",
        "| system | speeds | lambdify + cse (engine) | generated Python | generated C (C loop) | Kane + lambdify "
        "| C instructions per rhs |",
        "| --- | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    for r in result["systems"]:
        ins = f"{r['c_instructions_per_rhs']:,.0f}" if r.get("c_instructions_per_rhs") else "n/a"
        lines.append(f"| {r['system']} | {r['speeds']} | {r['lambdify']:,.0f} | {r['python']:,.0f} | {r['c']:,.0f} | "
                     f"{r['kane']:,.0f} | {ins} |")
    th = result.get("thesis_run")
    if th:
        lines += ["", f"Thesis run (section 4): {th['steps']} SO(3) steps of {th['dt']} s of the simplified ship–crane: "
                      f"generated C {th['c_s'] * 1e3:.1f} ms, generated Python {th['python_s']:.2f} s, "
                      f"engine (lambdify) {th['lambdify_s']:.2f} s; ‖RᵀR − I‖ = {th['orthogonality_error']:.1e} after the run. "
                      f"After {th['compared_after_s']:g} s the states agree to {th['c_vs_python']:.0e} (C vs Python) and "
                      f"{th['python_vs_lambdify']:.0e} (Python vs engine); later the run amplifies round-off "
                      "(a change of 1e-15 grows to O(1) by t = 110 s), so end states are not compared."]
    verdict = {True: "met", False: "NOT met", None: "not measured"}
    lines += ["", "Goals: " + "; ".join(f"{k} {v}: {verdict[ok]}"
                                          for (k, v), ok in zip(GOALS.items(), result["goals_met"]))
              + f". Generated C at 1M rhs/s or more: {', '.join(result['c_at_least_1M']) or 'none'}."]
    return "\n".join(lines) + "\n"


def evaluate_goals(result: dict) -> None:
    """Add ``goals``, ``goals_met`` (in GOALS order) and ``c_at_least_1M`` (systems) to ``result``."""
    ship = [r for r in result["systems"] if r["system"] == "ship_crane"]
    th = result["thesis_run"]
    result["goals"] = GOALS
    result["goals_met"] = [  # None: not measured in this run
        ship[0]["lambdify"] >= GOALS["lambdify_ship_crane_rhs_per_s"] if ship else None,
        ship[0]["c"] >= GOALS["c_ship_crane_rhs_per_s"] if ship else None,
        th["python_s"] <= GOALS["thesis_run_s"] and th["c_s"] <= GOALS["thesis_run_s"],
    ]
    result["c_at_least_1M"] = [r["system"] for r in result["systems"] if r["c"] >= 1_000_000]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--links", nargs=2, type=int, default=(2, 10), metavar=("FIRST", "LAST"),
                    help="chain lengths to run (default 2 10)")
    ap.add_argument("--no-ship-crane", action="store_true", help="skip the ship-crane")
    ap.add_argument("--seconds", type=float, default=0.3, help="minimum time of each timed run")
    ap.add_argument("--json", type=Path, help="write the results as JSON here")
    ap.add_argument("--markdown", type=Path, help="write a Markdown summary here")
    args = ap.parse_args(argv)
    if external_tools.find("gcc") is None:
        print("gcc is needed for the C column", file=sys.stderr)
        return 2
    names = ([] if args.no_ship_crane else ["ship_crane"]) + [f"chain{n}" for n in range(args.links[0], args.links[1] + 1)]
    result: dict = {"machine": machine(), "systems": []}
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        for name in names:
            result["systems"].append(bench_system(name, args.seconds, work))
        print("[thesis run] ...", flush=True)
        result["thesis_run"] = thesis_run(work)
    evaluate_goals(result)
    text = markdown(result)
    print()
    print(text)
    if args.json:
        args.json.write_text(json.dumps(result, indent=2, sort_keys=True) + "\n")
    if args.markdown:
        args.markdown.write_text(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
