"""The two paths of ``dm.compile()`` side by side: the recursive library (the tree passes, the default where
the model allows, from 10 speeds on) and the explicit Eq. 61 library (``compile(explicit=True)``).

For each model: model → library wall seconds (derive + code generation + gcc in a fresh cache folder;
the explicit path needs the symbolic M*, the recursive one does not), and per CPU second of this
process, best of ``--repeat``: single calls of ``bind(p).accelerations`` and ``bind(p).rhs``, and a
batch of 1000 states in one ``accelerations`` call. The rule of ``compile()`` is checked against these.

    python benchmarks/bench_compile_paths.py [--repeat 3] [--markdown FILE] [MODEL ...]
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "tests")]

from mfm_sym import derive, models  # noqa: E402
from mfm_sym.codegen.checking import sample_inputs  # noqa: E402

MODELS = ("planar_pendulum", "double_pendulum", "two_link_arm", "heavy_top", "rigid_body", "chain3", "chain6",
          "chain10")
N_BATCH = 1000
N_SINGLE = 20_000


def _rate(fn, n: int, repeat: int) -> float:
    best = float("inf")
    for _ in range(repeat):
        t0 = time.process_time()
        fn()
        best = min(best, time.process_time() - t0)
    return n / best if best > 0 else float("inf")


def measure(name: str, repeat: int) -> dict:
    out = {}
    for path in ("recursive", "explicit"):
        with tempfile.TemporaryDirectory() as cache:
            t0 = time.perf_counter()
            dm = derive(models.ready_model(name))
            c = dm.compile(cache_dir=cache, explicit=path == "explicit")
            build = time.perf_counter() - t0
            assert c.dynamics == path
            s = sample_inputs(dm, N_BATCH, seed=1)
            p = {n: v for n, v in zip(dm.parameters, s[0].p)}
            p = {**p, **dm.default_parameters}
            Q, U = np.array([x.q for x in s]), np.array([x.u for x in s])
            b = c.bind(p)
            q, u, y = Q[0].copy(), U[0].copy(), np.concatenate([Q[0], U[0]])

            def single():
                for _ in range(N_SINGLE):
                    b.accelerations(0.0, q, u)

            def single_rhs():
                for _ in range(N_SINGLE):
                    b.rhs(0.0, y)

            def batch():
                for _ in range(20):
                    c.accelerations(0.0, Q, U, p)

            out[path] = {"build": build, "single": _rate(single, N_SINGLE, repeat),
                         "rhs": _rate(single_rhs, N_SINGLE, repeat), "batch": _rate(batch, 20 * N_BATCH, repeat)}
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("models", nargs="*", default=list(MODELS))
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--markdown", type=Path)
    a = ap.parse_args(argv)
    rows = []
    for name in a.models:
        r = measure(name, a.repeat)
        R, E = r["recursive"], r["explicit"]
        rows.append(f"| {name} | {R['build']:.2f} / {E['build']:.2f} | {R['single'] / 1e3:.0f}k / {E['single'] / 1e3:.0f}k "
                    f"| {R['rhs'] / 1e3:.0f}k / {E['rhs'] / 1e3:.0f}k | {R['batch'] / 1e6:.2f}M / {E['batch'] / 1e6:.2f}M "
                    f"| {R['batch'] / E['batch']:.2f}× |")
        print(rows[-1], flush=True)
    load = os.getloadavg()
    text = "\n".join([
        f"{platform.machine()}, {os.cpu_count()} cores, load average {load[0]:.1f} / {load[1]:.1f} / {load[2]:.1f} "
        "at the end; build: wall seconds from a Model in a fresh cache; rates per CPU second, best of "
        f"{a.repeat}; recursive / explicit", "",
        "| model | model → library (s) | bound accelerations /s | bound rhs /s | batch of 1000, states /s "
        "| batch recursive ÷ explicit |", "|---|---|---|---|---|---|", *rows, ""])
    print(text)
    if a.markdown:
        a.markdown.write_text(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
