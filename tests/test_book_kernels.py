"""The book build's forked kernels (book/forked_kernels.py) behave as kernels started as programs.

A notebook executed in a kernel forked by the server shows what it shows in a kernel that
jupyter-client starts itself: the same text, the same figure bytes, the same working folder,
``sys.path``, ``sys.argv[0]`` and environment; a failing cell fails the same way. Every forked
kernel is a process of its own in a session of its own, with a new random seed, and none
outlives its notebook or the server.
"""

from __future__ import annotations

import importlib.util
import json
import os
import re
import sys
import time
from pathlib import Path

import pytest

pytest.importorskip("jupyter_cache", reason="jupyter-cache comes with the book extra (pip install -e '.[book]')")
nbformat = pytest.importorskip("nbformat", reason="nbformat comes with the book extra (pip install -e '.[book]')")
from jupyter_cache.executors.utils import single_nb_execution  # noqa: E402

BOOK = Path(__file__).resolve().parents[1] / "book"


def _load(name: str):
    spec = importlib.util.spec_from_file_location(f"mfm_book_{name}", BOOK / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


forked_kernels = _load("forked_kernels")

PROBE = [
    "import json, os, sys\nimport sympy as sp\nimport matplotlib.pyplot as plt\nfrom ipykernel.kernelapp import IPKernelApp\n"
    "x = sp.Symbol('x')\nprint(sp.latex(sp.integrate(sp.sin(x) ** 2, x)))\n"
    "print(json.dumps({'cwd': os.getcwd(), 'path': sys.path, 'argv0': os.path.basename(sys.argv[0]),\n"
    "                  'name': __name__, 'backend': plt.get_backend(), 'parent': IPKernelApp.instance().parent_handle,\n"
    "                  'env': sorted(k for k in os.environ if k.startswith(('JPY', 'MPL', 'OPENBLAS', 'HOME')))}))",
    "fig, ax = plt.subplots(figsize=(3, 2))\nax.plot([0, 1, 2], [1, 0, 1])\nax.set_title(r'$\\theta(t)$')\nplt.show()",
    "import numpy as np\nprint(np.random.rand(3), os.getpgid(0) == os.getpid(), os.getpid())",
]


def _notebook(cells: list[str]):
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(c) for c in cells])
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    return nb


def _run(cells: list[str], manager=None, timeout: int = 60):
    nb = _notebook(cells)
    options = {"kernel_manager_class": manager} if manager else {}
    result = single_nb_execution(nb, cwd=str(BOOK), timeout=timeout, allow_errors=False, **options)
    return nb, result


def _outputs(nb, index: int) -> list:
    return [{k: v for k, v in o.items() if k != "execution_count"} for o in nb.cells[index].outputs]


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # as book/execute_parallel.py sets it for the kernels
    with forked_kernels.ForkServer(tmp_path_factory.mktemp("forks"), cwd=BOOK) as running:
        yield running


def test_a_forked_kernel_shows_what_a_kernel_started_as_a_program_shows(server):
    manager = forked_kernels.kernel_manager_class(server.address)
    fresh, fresh_result = _run(PROBE)
    forked, forked_result = _run(PROBE, manager)
    again, _ = _run(PROBE, manager)
    assert fresh_result.err is None and forked_result.err is None, (fresh_result.err, forked_result.err)
    assert _outputs(forked, 0) == _outputs(fresh, 0)  # text, folder, sys.path, argv, environment
    facts = json.loads(forked.cells[0].outputs[0]["text"].splitlines()[-1])
    assert facts["cwd"] == str(BOOK) and facts["argv0"] == "ipykernel_launcher.py"
    assert "JPY_PARENT_PID" in facts["env"] and facts["backend"].endswith("backend_inline")
    assert _outputs(forked, 1) == _outputs(fresh, 1)  # the same PNG, byte for byte
    assert "image/png" in forked.cells[1].outputs[0]["data"]
    # a process of its own, in a session of its own, with a new seed for numpy's global generator
    draws = [nb.cells[2].outputs[0]["text"].split() for nb in (forked, again)]
    assert draws[0][-2] == draws[1][-2] == "True"
    assert draws[0][-1] != draws[1][-1] and str(os.getpid()) not in (draws[0][-1], draws[1][-1])
    assert draws[0][:-2] != draws[1][:-2]


def test_a_failing_cell_fails_in_a_forked_kernel_as_in_a_started_one(server):
    manager = forked_kernels.kernel_manager_class(server.address)
    cells = ["x = 1", "1 / x if x else None\nraise ValueError('a broken cell')"]
    (_, fresh), (_, forked) = _run(cells), _run(cells, manager)
    plain = re.sub(r"\x1b\[[0-9;]*m", "", str(forked.err))
    assert type(forked.err) is type(fresh.err) and "ValueError: a broken cell" in plain


def _gone(pid: int, within: float = 10.0) -> bool:
    deadline = time.monotonic() + within
    while time.monotonic() < deadline:
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            return True
        time.sleep(0.05)
    return False


def test_a_forked_kernel_that_times_out_is_killed_with_its_children(server, tmp_path):
    manager = forked_kernels.kernel_manager_class(server.address)
    record = tmp_path / "pids.json"
    cells = ["import json, os, subprocess, sys, time\n"
             "child = subprocess.Popen([sys.executable, '-c', 'import time; time.sleep(60)'])\n"
             f"open({str(record)!r}, 'w').write(json.dumps([os.getpid(), child.pid]))",
             "time.sleep(60)"]
    _, result = _run(cells, manager, timeout=3)
    assert result.err is not None and "timed out" in str(result.err).lower()
    kernel, child = json.loads(record.read_text())
    assert _gone(kernel) and _gone(child)


def test_closing_the_server_ends_its_kernels_and_a_request_that_is_no_kernel_fails(tmp_path):
    from jupyter_client.connect import write_connection_file

    connection, _ = write_connection_file(str(tmp_path / "kernel.json"))
    argv = [sys.executable, "-m", "ipykernel_launcher", "-f", connection]
    with forked_kernels.ForkServer(tmp_path, cwd=BOOK) as running:
        kernel = forked_kernels.ForkedProcess(running.address, argv, dict(os.environ), str(tmp_path))
        time.sleep(0.5)
        assert kernel.poll() is None and not _gone(kernel.pid, within=0.1)
        wrong = forked_kernels.ForkedProcess(running.address, [sys.executable, "-c", "pass"], dict(os.environ),
                                             str(tmp_path))
        assert wrong.wait(timeout=20) == 1  # "not this Python's IPython kernel command", and nothing else ran
    assert kernel.wait(timeout=20) == -9 and _gone(kernel.pid)


def test_notebooks_are_started_longest_first_by_their_expected_seconds(monkeypatch):
    """book/execute_parallel.py starts the notebooks that run longest first: a front matter's
    ``mfm_book: execution_seconds`` where the code's size would mislead (chapter 13b's optimisation
    is short code), else the size of the code."""
    monkeypatch.syspath_prepend(str(BOOK))
    import execute_parallel

    hinted = execute_parallel.read_notebook(BOOK / "ch13b_least_roll_slew.md")
    plain = execute_parallel.read_notebook(BOOK / "ch02_frames_and_notation.md")
    code = sum(len(c.source) for c in plain.cells if c.cell_type == "code")
    assert execute_parallel.expected_seconds(hinted) == hinted.metadata["mfm_book"]["execution_seconds"] >= 10
    assert execute_parallel.expected_seconds(plain) == code / execute_parallel.CODE_PER_SECOND
    assert execute_parallel.expected_seconds(hinted) > execute_parallel.expected_seconds(plain)
    plain.metadata["mfm_book"] = {"execution_seconds": "a while"}  # not a number: the code's size decides
    assert execute_parallel.expected_seconds(plain) == code / execute_parallel.CODE_PER_SECOND


def test_only_this_pythons_ipython_kernel_is_forked():
    """Any other kernel command (another Python, another program) is started as jupyter-client starts it."""
    assert forked_kernels.forkable([sys.executable, "-m", "ipykernel_launcher", "-f", "kernel.json"])
    assert not forked_kernels.forkable(["/opt/other/bin/python", "-m", "ipykernel_launcher", "-f", "kernel.json"])
    assert not forked_kernels.forkable([sys.executable, "-c", "pass"])
    assert not forked_kernels.forkable([sys.executable])
