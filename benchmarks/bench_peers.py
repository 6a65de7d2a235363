"""mfm_sym's two numeric backends side by side with Pinocchio and modern_robotics on real arms.

Systems (built from published parameters in ``tests/reference/robot_arms.py``): a UR5 (6 DOF), a
Franka Panda (7 DOF) and the UR5 on a free-flying base (12 essential velocities). For each, in one run:

* model → code: CPU seconds (this process and the compiler) from a ``Model`` to the first
  accelerations, lambdified (derive + lambdify) and compiled (derive + C generation + build, in a
  fresh cache folder), each in a fresh Python process;
* single call from Python: forward dynamics u̇ = f(t, q, u) per second — ``dm.numeric.accelerations``
  (lambdify), ``dm.compile().accelerations`` (C, with the parameter dict, and through
  ``dm.compile().bind(p)``), ``pinocchio.aba``, ``modern_robotics.ForwardDynamics``;
* batched: N = 10⁴ states in one call (the compiled backend loops in C; lambdify and the peers loop
  in Python);
* C loop: the same batch, counting only the time in C (the kernel loops over the states);
* a whole simulation: 10⁴ RK4 steps — mfm_sym's loop in Python (lambdify), its loop in C
  (``simulate(..., backend="c")``) and a Python RK4 loop over ``pinocchio.aba``.

Rates are CPU time of this process (``time.process_time``), best of ``--repeat`` rounds in which the
compared calls alternate (so a change of the machine's load hits them alike); ratios are printed
against ``pinocchio.aba`` called from Python. Pinocchio's own C++ loop (``pin C++ loop``) is timed by
``benchmarks/pin_aba_loop.cpp``, built against the headers the ``pin`` wheel ships and Eigen's headers
from the system (``apt-get install libeigen3-dev``); without them that row stays empty.

    python benchmarks/bench_peers.py [--repeat 3] [--json FILE] [--markdown FILE]

With ``--recursive [SYSTEM ...]`` it measures the recursive C instead (``humanoid``: talos_reduced
with a floating base, ``tiago``: the full TIAGo, ``chain10/20/30``): model → library wall time,
single calls and batches of 200 against ``pinocchio.aba``, and the operation counts of forward
dynamics (the articulated-body recursion, and M* = LᵀL for comparison) and inverse dynamics beside
the classic recursive Newton–Euler's 150n − 48 multiplications — for ``compile_recursive``
(constants folded) and for ``dm.compile()`` (the path it takes, parameters as inputs); and the
generated C in a C loop over 10⁴ states (the batch kernel, several states per vector lane, and one
state at a time) against Pinocchio's ABA in a C++ loop (``pin_aba_loop.cpp``, compiled from
Pinocchio's headers with ``-O3 -march=native`` as the generated C is built for this processor).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "tests")]

from reference import robot_arms as ra  # noqa: E402

SYSTEMS = ("ur5", "panda", "floating_ur5")
N_BATCH = 10_000
N_STEPS = 10_000
DT = 1e-3


def _cpu_with_children() -> float:
    a, b = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return a.ru_utime + a.ru_stime + b.ru_utime + b.ru_stime


def setup_time(name: str, backend: str) -> float:
    """CPU seconds from Model to the first accelerations (run in a fresh process by ``--setup``)."""
    from mfm_sym import derive
    from mfm_sym.progress import set_progress

    set_progress(False)
    c0 = _cpu_with_children()
    dm = derive(ra.mfm_model(name))
    nm = dm.compile(cache_dir=tempfile.mkdtemp(prefix="mfm-bench-")) if backend == "c" else dm.numeric
    q, u = ra.random_state(name, np.random.default_rng(0))
    nm.accelerations(0.0, q, u, {"g": 9.81} if "g" in nm.parameters else {})
    return _cpu_with_children() - c0


def _fresh_setup(name: str, backend: str) -> float:
    out = subprocess.run([sys.executable, __file__, "--setup", name, backend], capture_output=True, text=True,
                         check=True, env=dict(os.environ, MFM_PROGRESS="0"))
    return float(out.stdout.strip().splitlines()[-1])


def _rates(fns: dict, counts: dict, repeat: int) -> dict:
    """Calls per CPU second of several functions, measured in interleaved rounds (so that a change of
    the machine's load hits all of them alike), best round of each."""
    for fn in fns.values():
        fn()  # warm up
    best = dict.fromkeys(fns, float("inf"))
    for _ in range(repeat):
        for key, fn in fns.items():
            t0 = time.process_time()
            for _ in range(counts[key]):
                fn()
            best[key] = min(best[key], time.process_time() - t0)
    return {key: counts[key] / max(best[key], 1e-9) for key in fns}


def _time(fn, repeat: int, warm: bool = True) -> float:
    if warm:
        fn()
    best = float("inf")
    for _ in range(repeat):
        t0 = time.process_time()
        fn()
        best = min(best, time.process_time() - t0)
    return best


def _mr_arm(name: str):
    """modern_robotics' (Mlist, Glist, Slist) for a fixed-base arm: link frames at the centres of mass,
    aligned with the base at q = 0 (the same geometry as our Model)."""
    arm = ra.ARMS[name]
    frames, axes = ra.link_frames(arm), ra.joint_axes(arm)
    cms, Gs, S = [], [], []
    for i in range(arm.dof):
        R = frames[i][:3, :3]
        cms.append(frames[i][:3, 3] + R @ np.asarray(arm.com[i]))
        G = np.zeros((6, 6))
        G[:3, :3] = R @ np.asarray(arm.inertia[i]) @ R.T
        G[3:, 3:] = arm.mass[i] * np.eye(3)
        Gs.append(G)
        p, w = axes[i]
        S.append(np.concatenate([w, -np.cross(w, p)]))
    Ms, prev = [], np.zeros(3)
    for c in cms + [cms[-1]]:
        T = np.eye(4)
        T[:3, 3] = c - prev
        Ms.append(T)
        prev = c
    return Ms, Gs, np.array(S).T


def _pin_cpp_driver() -> Path | None:
    """Build benchmarks/pin_aba_loop.cpp once (None when the headers or a C++ compiler are missing)."""
    import shutil

    import pinocchio as pin

    prefix = Path(pin.__file__).resolve().parents[4]  # …/site-packages/cmeel.prefix
    eigen = Path("/usr/include/eigen3")
    cxx = shutil.which("g++") or shutil.which("c++")
    if not (cxx and (prefix / "include" / "pinocchio").is_dir() and eigen.is_dir()):
        return None
    src = ROOT / "benchmarks" / "pin_aba_loop.cpp"
    import hashlib

    out = Path(tempfile.gettempdir()) / f"mfm-bench-pin_aba_loop-{hashlib.sha256(src.read_bytes()).hexdigest()[:12]}"
    if not out.exists():
        # Pinocchio's algorithms are templates compiled here from its headers: for this processor, as the
        # generated C is (-march=native), at -O3
        cmd = [cxx, "-O3", "-march=native", "-DNDEBUG", "-DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS", "-DBOOST_MPL_LIMIT_LIST_SIZE=30",
               "-DBOOST_MPL_LIMIT_VECTOR_SIZE=30", "-std=c++17", f"-I{prefix / 'include'}", f"-I{eigen}", str(src), "-o", str(out),
               f"-L{prefix / 'lib'}", "-lpinocchio_default", f"-Wl,-rpath,{prefix / 'lib'}"]
        if subprocess.run(cmd, capture_output=True).returncode != 0:
            return None
    return out


def _pin_cpp_rate(driver: Path, pm, QP, VP, repeat: int) -> float:
    work = Path(tempfile.mkdtemp(prefix="mfm-bench-pin-"))
    lines = []
    for j in range(1, pm.njoints):
        X, Y = pm.jointPlacements[j], pm.inertias[j]
        kind = pm.joints[j].shortname().removeprefix("JointModel")
        I = Y.inertia
        vals = [pm.parents[j], kind, *X.rotation.reshape(-1), *X.translation, Y.mass, *Y.lever,
                I[0, 0], I[0, 1], I[0, 2], I[1, 1], I[1, 2], I[2, 2]]
        lines.append(" ".join(repr(float(v)) if isinstance(v, float) or hasattr(v, "dtype") else str(v) for v in vals))
    (work / "model.txt").write_text("\n".join(lines) + "\n")
    (work / "model.txt.gravity").write_text(" ".join(repr(float(g)) for g in pm.gravity.linear) + "\n")
    np.savetxt(work / "states.txt", np.hstack([QP, VP]))
    out = subprocess.run([str(driver), str(work / "model.txt"), str(work / "states.txt"), "1"],
                         capture_output=True, text=True, check=True)
    # the C++ model is the Python one: the sum of the first accelerations over the states agrees
    import pinocchio as pin

    pd, tau = pm.createData(), np.zeros(pm.nv)
    ref = sum(pin.aba(pm, pd, q, v, tau)[0] for q, v in zip(QP, VP))
    assert abs(float(out.stdout.split()[1]) - ref) <= 1e-5 * max(1.0, abs(ref)), (out.stdout, ref)
    out = subprocess.run([str(driver), str(work / "model.txt"), str(work / "states.txt"), str(repeat)],
                         capture_output=True, text=True, check=True)
    return float(out.stdout.split()[0])


def bench_system(name: str, repeat: int) -> dict:
    import modern_robotics as mr
    import pinocchio as pin

    from mfm_sym import derive
    from mfm_sym.simulation import simulate

    dm = derive(ra.mfm_model(name))
    cm = dm.compile()
    nm = dm.numeric
    p = {"g": 9.81} if "g" in dm.parameters else {}
    pm = ra.pinocchio_model(name)
    pd = pm.createData()
    rng = np.random.default_rng(1)
    q, u = ra.random_state(name, rng)
    qp, vp = ra.pinocchio_state(name, q, u)
    tau = np.zeros(pm.nv)
    bound = cm.bind(p)
    out: dict = {"system": name, "dof": len(dm.speeds)}
    fns = {"single_lambdify": lambda: nm.accelerations(0.0, q, u, p),
           "single_c": lambda: cm.accelerations(0.0, q, u, p),
           "single_c_bound": lambda: bound.accelerations(0.0, q, u),
           "single_pin": lambda: pin.aba(pm, pd, qp, vp, tau)}
    counts = {"single_lambdify": 500, "single_c": 20000, "single_c_bound": 20000, "single_pin": 20000, "single_mr": 100}
    if name in ra.ARMS:
        Ms, Gs, S = _mr_arm(name)
        g = np.array([0, 0, -9.81])
        fns["single_mr"] = lambda: mr.ForwardDynamics(q, u, tau, g, np.zeros(6), Ms, Gs, S)
        err = np.max(np.abs(mr.ForwardDynamics(q, u, tau, g, np.zeros(6), Ms, Gs, S) - cm.accelerations(0.0, q, u, p)))
        out["mr_difference"] = float(err)
    out.update(_rates(fns, counts, repeat))
    # batches of states
    Q, U = map(np.array, zip(*[ra.random_state(name, rng) for _ in range(N_BATCH)]))
    QP, VP = map(np.array, zip(*[ra.pinocchio_state(name, a, b) for a, b in zip(Q, U)]))
    T0 = np.zeros(N_BATCH)
    k = N_BATCH // 20
    batched = _rates({"batched_c": lambda: cm.accelerations(T0, Q, U, p),
                      "batched_pin": lambda: [pin.aba(pm, pd, a, b, tau) for a, b in zip(QP, VP)]},
                     {"batched_c": 1, "batched_pin": 1}, repeat)
    out.update({key: v * N_BATCH for key, v in batched.items()})
    out["batched_lambdify"] = k / _time(lambda: nm.accelerations(T0[:k], Q[:k], U[:k], p), 1)
    driver = _pin_cpp_driver()
    out["pin_cpp_loop"] = _pin_cpp_rate(driver, pm, QP, VP, max(3, repeat)) if driver else None
    # the C loop alone: the batch kernel on prepared arrays
    P = np.ascontiguousarray(np.broadcast_to(np.array(cm.parameter_vector(p, 0.0, "accelerations")), (1, len(cm.parameters))))
    ud = np.empty((N_BATCH, len(dm.speeds)))
    kern = cm._c["accelerations"]
    times = () if cm.dynamics == "recursive" else (T0.ctypes.data,)  # the tree library takes no t
    out["dynamics"] = cm.dynamics
    out["c_loop"] = N_BATCH / _time(lambda: kern(N_BATCH, *times, Q.ctypes.data, U.ctypes.data,
                                                  P.ctypes.data, 0, ud.ctypes.data), repeat)
    # whole simulations: 10^4 RK4 steps
    z0 = (q, u)
    out["sim_c"] = _time(lambda: simulate(cm, N_STEPS * DT, DT, "rk4", p, z0, energy=False), repeat)
    k = N_STEPS // 20
    out["sim_lambdify"] = 20 * _time(lambda: simulate(nm, k * DT, DT, "rk4", p, z0, energy=False), 1)

    def pin_rk4():
        x, v = qp.copy(), vp.copy()
        for _ in range(N_STEPS):
            if name == "floating_ur5":  # integrate on the configuration manifold
                f = lambda x_, v_: pin.aba(pm, pd, x_, v_, tau)  # noqa: E731
                a1 = f(x, v)
                x2 = pin.integrate(pm, x, 0.5 * DT * v)
                a2 = f(x2, v + 0.5 * DT * a1)
                x3 = pin.integrate(pm, x, 0.5 * DT * (v + 0.5 * DT * a1))
                a3 = f(x3, v + 0.5 * DT * a2)
                x4 = pin.integrate(pm, x, DT * (v + 0.5 * DT * a2))
                a4 = f(x4, v + DT * a3)
                x = pin.integrate(pm, x, DT / 6 * (v + 2 * (v + 0.5 * DT * a1) + 2 * (v + 0.5 * DT * a2) + (v + DT * a3)))
                v = v + DT / 6 * (a1 + 2 * a2 + 2 * a3 + a4)
            else:
                a1 = pin.aba(pm, pd, x, v, tau)
                a2 = pin.aba(pm, pd, x + 0.5 * DT * v, v + 0.5 * DT * a1, tau)
                a3 = pin.aba(pm, pd, x + 0.5 * DT * (v + 0.5 * DT * a1), v + 0.5 * DT * a2, tau)
                a4 = pin.aba(pm, pd, x + DT * (v + 0.5 * DT * a2), v + DT * a3, tau)
                x = x + DT / 6 * (v + 2 * (v + 0.5 * DT * a1) + 2 * (v + 0.5 * DT * a2) + (v + DT * a3))
                v = v + DT / 6 * (a1 + 2 * a2 + 2 * a3 + a4)
        return x

    out["sim_pin"] = _time(pin_rk4, 1, warm=False)
    out["setup_lambdify"] = _fresh_setup(name, "lambdify")
    out["setup_c"] = _fresh_setup(name, "c")
    return out


def _fmt_rate(r: float) -> str:
    return f"{r / 1e6:.2f}M/s" if r >= 1e6 else f"{r / 1e3:.1f}k/s"


def markdown(results: list[dict], header: str) -> str:
    rows = [
        ("single call, lambdify", "single_lambdify", "rate"), ("single call, compiled C", "single_c", "rate"),
        ("single call, compiled C, `cm.bind(p)`", "single_c_bound", "rate"),
        ("single call, `pin.aba`", "single_pin", "rate"), ("single call, `mr.ForwardDynamics`", "single_mr", "rate"),
        ("batch of 10⁴, compiled C", "batched_c", "rate"), ("batch, lambdify (Python loop)", "batched_lambdify", "rate"),
        ("batch, `pin.aba` in a Python loop", "batched_pin", "rate"), ("C loop (kernel only)", "c_loop", "rate"),
        ("Pinocchio ABA, C++ loop", "pin_cpp_loop", "rate"),
        ("C loop ÷ Pinocchio's C++ loop", "c_over_cpp", "ratio"),
        ("10⁴ RK4 steps, C loop (s)", "sim_c", "time"), ("10⁴ RK4 steps, lambdify (s)", "sim_lambdify", "time"),
        ("10⁴ RK4 steps, Python loop over `pin.aba` (s)", "sim_pin", "time"),
        ("Model → lambdified, CPU (s)", "setup_lambdify", "time"), ("Model → compiled C, CPU incl. gcc (s)", "setup_c", "time"),
    ]
    lines = [header, "", "| | " + " | ".join(f"{r['system']} ({r['dof']})" for r in results) + " |",
             "|---|" + "---:|" * len(results)]
    for label, key, kind in rows:
        cells = []
        for r in results:
            v = r.get(key)
            if key == "c_over_cpp":
                v = r["c_loop"] / r["pin_cpp_loop"] if r.get("pin_cpp_loop") else None
            if v is None:
                cells.append("—")
            elif kind == "ratio":
                cells.append(f"{v:.2f}×")
            elif kind == "rate":
                ratio = v / r["single_pin"]
                cells.append(f"{_fmt_rate(v)} ({ratio:.2g}× pin)")
            else:
                cells.append(f"{v:.3g}")
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


# ------------------------------------------------------------------------------ the recursive path
# ``--recursive``: real robots at their real size (example-robot-data's URDFs) and chains of 10, 20
# and 30 bodies, with the recursive C (mfm_sym.codegen.recursive_c, constants folded).

RECURSIVE_SYSTEMS = ("humanoid", "tiago", "chain10", "chain20", "chain30")


def chain_urdf(n: int) -> str:
    """A chain of n links on revolute joints about alternating axes, joint origins rotated and offset."""
    links = ['<link name="base"/>']
    joints = []
    for k in range(n):
        links.append(f'<link name="l{k}"><inertial><origin xyz="0.02 0.01 0.15"/><mass value="{1 + 0.1 * k:.1f}"/>'
                     '<inertia ixx="0.02" ixy="0.001" ixz="0" iyy="0.021" iyz="0.0005" izz="0.005"/></inertial></link>')
        axis = ("1 0 0", "0 1 0", "0 0 1")[k % 3]
        joints.append(f'<joint name="j{k}" type="revolute"><parent link="{"base" if k == 0 else f"l{k - 1}"}"/>'
                      f'<child link="l{k}"/><origin xyz="0 0.02 0.3" rpy="0.1 0 0.2"/><axis xyz="{axis}"/>'
                      '<limit effort="1" velocity="1" lower="-3" upper="3"/></joint>')
    return '<robot name="chain">' + "".join(links + joints) + "</robot>"


def _recursive_system(name: str):
    """(URDF path, floating base, locked joints) of a benchmark system (a chain is written to a temp file)."""
    import re

    from reference.pinocchio_models import robot_file

    if name.startswith("chain"):
        path = Path(tempfile.mkdtemp(prefix="mfm-bench-chain-")) / f"{name}.urdf"
        path.write_text(chain_urdf(int(name[5:])))
        return str(path), False, ()
    rel = {"humanoid": "talos_data/robots/talos_reduced.urdf", "tiago": "tiago_description/robots/tiago.urdf"}[name]
    path = robot_file(rel)
    if name == "humanoid":  # the grippers' mimic joints locked, a floating base
        text = Path(path).read_text(encoding="utf-8")
        moving = re.findall(r'<joint name="([^"]+)" type="(?:revolute|continuous|prismatic)"', text)
        return path, True, tuple(n for n in moving if "gripper" in n)
    return path, False, ()


def bench_recursive(name: str, repeat: int) -> dict:
    import pinocchio as pin
    from reference.pinocchio_models import PinocchioRobot

    from mfm_sym import Model
    from mfm_sym.codegen.recursive_c import operation_counts
    from mfm_sym.numeric.recursive_compiled import compile_recursive

    path, floating, locked = _recursive_system(name)
    cache = tempfile.mkdtemp(prefix="mfm-bench-cache-")
    t0, c0 = time.perf_counter(), _cpu_with_children()
    model = Model.from_urdf(path, floating_base=floating, locked=locked)
    lib = compile_recursive(model, cache_dir=cache)
    build, build_cpu = time.perf_counter() - t0, _cpu_with_children() - c0
    ref = PinocchioRobot(path, floating, locked)
    pm, pd = ref.model, ref.data
    rng = np.random.default_rng(0)
    nq, nu = len(model.coordinates), len(model.speeds)
    q = np.zeros(nq)
    for i, c in enumerate(model.coordinates):  # a valid rotation for a free base: R = I
        q[i] = 1.0 if c.name in ("R1_11", "R1_22", "R1_33") else (0.0 if c.name.startswith(("R1_", "x1_")) else
                                                                  rng.uniform(-1, 1))
    u = rng.normal(size=nu)
    qp = pin.randomConfiguration(pm, -np.ones(pm.nq), np.ones(pm.nq))
    vp, tau = rng.normal(size=pm.nv), np.zeros(pm.nv)
    N = 200
    Q, U = np.tile(q, (N, 1)), np.tile(u, (N, 1))
    QP, VP = np.tile(qp, (N, 1)), np.tile(vp, (N, 1))
    # dm.compile(): the same passes with the parameters as inputs (the numeric interface's t, q, u, p)
    from mfm_sym import derive

    t0, c0 = time.perf_counter(), _cpu_with_children()
    cm = derive(Model.from_urdf(path, floating_base=floating, locked=locked)).compile(
        cache_dir=tempfile.mkdtemp(prefix="mfm-bench-cache-"))
    compile_build, compile_cpu = time.perf_counter() - t0, _cpu_with_children() - c0
    p = cm.model.default_parameters
    bound = cm.bind(p)
    fns = {"recursive C single": lambda: lib.accelerations(q, u),
           "pin.aba single": lambda: pin.aba(pm, pd, qp, vp, tau),
           "compile() bound single": lambda: bound.accelerations(0.0, q, u),
           "recursive C batch": lambda: lib.accelerations(Q, U),
           "compile() batch": lambda: cm.accelerations(0.0, Q, U, p),
           "pin.aba loop": lambda: [pin.aba(pm, pd, a, b, tau) for a, b in zip(QP, VP)]}
    rates = _rates(fns, {"recursive C single": 2000, "pin.aba single": 2000, "compile() bound single": 2000,
                         "recursive C batch": 10, "compile() batch": 10, "pin.aba loop": 10}, repeat)
    for k in ("recursive C batch", "compile() batch", "pin.aba loop"):
        rates[k] *= N  # states per second
    # the C loop alone: 10^4 different states through the batch kernel (several at once, one per vector
    # lane) and one at a time, against Pinocchio's ABA in a C++ loop over 10^4 of its random states
    NL = 10_000
    QL, UL = np.tile(q, (NL, 1)), rng.normal(size=(NL, nu))
    for i, c in enumerate(model.coordinates):
        if not c.name.startswith(("R1_", "x1_")):
            QL[:, i] = rng.uniform(-1, 1, size=NL)
    TL, OUT = np.zeros((NL, max(1, len(model.actuators)))), np.empty((NL, nu))
    loops = _rates({"C loop": lambda: lib._batch(NL, QL.ctypes.data, UL.ctypes.data, TL.ctypes.data, OUT.ctypes.data),
                    "C loop, one state at a time": lambda: lib._each(NL, QL.ctypes.data, UL.ctypes.data,
                                                                      TL.ctypes.data, OUT.ctypes.data)},
                   {"C loop": 1, "C loop, one state at a time": 1}, max(3, repeat))
    rates.update({k: v * NL for k, v in loops.items()})
    driver = _pin_cpp_driver()
    if driver:
        QPL = np.array([pin.randomConfiguration(pm, -np.ones(pm.nq), np.ones(pm.nq)) for _ in range(NL)])
        rates["pin C++ loop"] = _pin_cpp_rate(driver, pm, QPL, rng.normal(size=(NL, pm.nv)), max(3, repeat))
    ops = operation_counts(model)
    n_bodies = len(model.bodies)
    return {"system": name, "bodies": n_bodies, "speeds": nu, "model_to_library_s": round(build, 2),
            "model_to_library_cpu_s": round(build_cpu, 2), "compile_model_to_library_cpu_s": round(compile_cpu, 2),
            "gcc_s": round(lib.build_seconds, 2), "source_kB": len(lib.source) // 1000, "rates": rates,
            "single_vs_pin": rates["recursive C single"] / rates["pin.aba single"],
            "batch_vs_pin": rates["recursive C batch"] / rates["pin.aba loop"],
            "compile_path": cm.dynamics, "compile_model_to_library_s": round(compile_build, 2),
            "compile_single_vs_pin": rates["compile() bound single"] / rates["pin.aba single"],
            "compile_batch_vs_pin": rates["compile() batch"] / rates["pin.aba loop"],
            "c_loop_vs_pin_cpp": rates["C loop"] / rates["pin C++ loop"] if "pin C++ loop" in rates else None,
            "c_each_vs_pin_cpp": (rates["C loop, one state at a time"] / rates["pin C++ loop"]
                                  if "pin C++ loop" in rates else None),
            "load": os.getloadavg(),
            "ops": ops, "rnea_150n_48": 150 * nu - 48}


def recursive_markdown(results: list[dict], header: str) -> str:
    rows = ["| system | bodies | speeds | model → library, wall / CPU (s) | gcc (s) | single / pin.aba | batch / pin.aba loop "
            "| FD (ABA) mul / add / sin·cos | FD (M* = LᵀL) mul / add / sqrt | ID mul / add | 150n − 48 |",
            "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        fd, id_ = r["ops"]["forward dynamics"], r["ops"]["inverse dynamics"]
        ltl = r["ops"].get("forward dynamics by M* = LᵀL")
        ltl = f"{ltl['mul']} / {ltl['add']} / {ltl['sqrt']}" if ltl else "—"
        rows.append(f"| {r['system']} | {r['bodies']} | {r['speeds']} | {r['model_to_library_s']} / "
                    f"{r.get('model_to_library_cpu_s', '—')} | {r['gcc_s']} | "
                    f"{r['single_vs_pin']:.2f}× | {r['batch_vs_pin']:.2f}× | {fd['mul']} / {fd['add']} / "
                    f"{fd['sincos']} | {ltl} | {id_['mul']} / {id_['add']} | {r['rnea_150n_48']} |")
    rows += ["", "`dm.compile()` on the same systems (the path it takes; parameters as inputs, bound once):", "",
             "| system | path | model → library, wall / CPU (s) | bound single / pin.aba | batch / pin.aba loop |",
             "|---|---|---|---|---|"]
    for r in results:
        rows.append(f"| {r['system']} | {r['compile_path']} | {r['compile_model_to_library_s']} / "
                    f"{r.get('compile_model_to_library_cpu_s', '—')} | "
                    f"{r['compile_single_vs_pin']:.2f}× | {r['compile_batch_vs_pin']:.2f}× |")
    rows += ["", "The C loop alone (10⁴ states; the generated C built with `-march=native`, Pinocchio's ABA compiled "
             "from its headers with `-O3 -march=native`):", "",
             "| system | C loop, lanes | C loop, one state at a time | Pinocchio ABA, C++ loop | lanes ÷ C++ "
             "| one at a time ÷ C++ | load (1 min) |", "|---|---|---|---|---|---|---|"]
    for r in results:
        rt = r["rates"]
        cpp = rt.get("pin C++ loop")
        ratio = (lambda x: f"{x:.2f}×" if x is not None else "—")  # noqa: E731
        rows.append(f"| {r['system']} | {_fmt_rate(rt['C loop'])} | {_fmt_rate(rt['C loop, one state at a time'])} | "
                    f"{_fmt_rate(cpp) if cpp else '—'} | {ratio(r.get('c_loop_vs_pin_cpp'))} | "
                    f"{ratio(r.get('c_each_vs_pin_cpp'))} | {r['load'][0]:.1f} |")
    return header + "\n\n" + "\n".join(rows) + "\n"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--systems", nargs="*", default=list(SYSTEMS))
    ap.add_argument("--json", type=Path)
    ap.add_argument("--markdown", type=Path)
    ap.add_argument("--setup", nargs=2, metavar=("SYSTEM", "BACKEND"), help=argparse.SUPPRESS)
    ap.add_argument("--recursive", nargs="*", metavar="SYSTEM",
                    help=f"the recursive C on real robots and chains ({', '.join(RECURSIVE_SYSTEMS)}; none: all)")
    args = ap.parse_args()
    if args.setup:
        print(setup_time(*args.setup))
        return
    os.environ.setdefault("MFM_PROGRESS", "0")
    if args.recursive is not None:
        results = []
        loads = [os.getloadavg()]
        names = args.recursive or RECURSIVE_SYSTEMS
        for k, name in enumerate(names):
            results.append(bench_recursive(name, args.repeat))
            print(json.dumps(results[-1]), flush=True)
            if k == (len(names) - 1) // 2:
                loads.append(os.getloadavg())
        loads.append(os.getloadavg())
        load = " / ".join(f"{a:.1f}, {b:.1f}, {c:.1f}" for a, b, c in loads)
        md = recursive_markdown(results, f"{platform.machine()}, {os.cpu_count()} cores, load average (1, 5, 15 min) "
                                         f"at the start / middle / end: {load}; rates per CPU second, best of the "
                                         "repeats; model → library in a fresh cache, wall and CPU (this process and gcc)")
        print(md)
        if args.json:
            args.json.write_text(json.dumps({"results": results}, indent=1) + "\n")
        if args.markdown:
            args.markdown.write_text(md)
        return
    results = []
    for name in args.systems:
        r = bench_system(name, args.repeat)
        results.append(r)
        print(json.dumps(r), flush=True)
    load = os.getloadavg()
    header = (f"{platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}, "
              f"load average {load[0]:.1f} / {load[1]:.1f} / {load[2]:.1f} (1/5/15 min) at the end of the run; "
              "rates are calls per CPU second, best of the repeats")
    md = markdown(results, header)
    print(md)
    if args.json:
        args.json.write_text(json.dumps({"header": header, "results": results}, indent=1) + "\n")
    if args.markdown:
        args.markdown.write_text(md)


if __name__ == "__main__":
    main()
