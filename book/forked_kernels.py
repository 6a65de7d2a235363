"""Kernels for the book build, forked from one process that has already imported the heavy modules.

Every chapter starts its own kernel, and every kernel imports sympy, numpy, matplotlib and
mfm_sym again: about 2 s of CPU per chapter, a sixth of a fresh build's notebook time on two
cores. ``book/execute_parallel.py`` therefore starts one *fork server* (this file run as a
script): it imports :data:`PRELOAD` once, with no thread and no ZeroMQ context running, and then
forks one child per notebook. The child is a new process like any kernel: it takes the
environment, working folder and command-line arguments that jupyter-client would give
``python -m ipykernel_launcher``, starts its own session (so an interrupt reaches it and its
children), and runs the same IPython kernel. Nothing is shared between chapters: every notebook
still gets a process of its own, started from the same imported modules and nothing else.

On the notebook side, :func:`kernel_manager_class` gives nbclient a jupyter-client kernel
manager whose provisioner asks the server for a child instead of starting a program; the
child's process id, signals and exit status are handled as jupyter-client handles a local
kernel's (:class:`ForkedProcess` stands for ``subprocess.Popen``).

The server stops when the process that started it closes its standard input (or dies); it kills
the kernels still running then. A kernel whose notebook process goes away is killed too.
"""

from __future__ import annotations

import importlib
import json
import os
import selectors
import signal
import socket
import subprocess
import sys
import threading
from pathlib import Path

#: imported by the server before it forks: what (nearly) every chapter imports, and the kernel itself
PRELOAD = ("numpy", "sympy", "sympy.physics.units", "sympy.tensor.tensor", "matplotlib", "matplotlib.pyplot",
           "scipy.integrate", "scipy.special", "scipy.linalg", "psutil",
           "mfm_sym", "mfm_sym.simulation", "mfm_sym.printing", "mfm_sym.exercises.templates", "mfm_sym.exercises.web",
           "IPython", "IPython.display", "ipykernel.kernelapp", "ipykernel.ipkernel", "ipykernel.debugger",
           )
#: the backend ipykernel selects for matplotlib; matplotlib reads it when it is imported, here before the fork
INLINE_BACKEND = "module://matplotlib_inline.backend_inline"


class ForkServerError(RuntimeError):
    """The fork server did not start or did not answer."""


# --------------------------------------------------------------------------- the server


def serve(address: str, ready: int) -> None:
    """Import :data:`PRELOAD`, listen at the Unix socket ``address`` and fork a kernel per request.

    "ready" is written to the file descriptor ``ready`` (then closed) once the server listens.
    """
    os.environ.setdefault("MPLBACKEND", INLINE_BACKEND)
    for name in PRELOAD:
        try:
            importlib.import_module(name)
        except ImportError:
            pass  # a chapter that needs it imports it (and reports it missing) itself
    if threading.active_count() != 1:
        raise SystemExit(f"an import in {PRELOAD} started a thread; forking now would be unsafe")
    import gc

    gc.collect()
    gc.freeze()  # the imported objects stay shared with the children instead of being copied by the collector
    listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    listener.bind(address)
    listener.listen(16)
    selector = selectors.DefaultSelector()
    selector.register(listener, selectors.EVENT_READ)
    selector.register(sys.stdin.fileno(), selectors.EVENT_READ)
    kernels: dict[int, socket.socket] = {}
    os.write(ready, b"ready\n")
    os.close(ready)
    while True:
        for key, _ in selector.select(timeout=0.05):
            if key.fileobj is listener:
                connection, _ = listener.accept()
                request = _read_line(connection)
                pid = os.fork()
                if pid == 0:  # the child: from here on a kernel, never back in this loop
                    selector.close()
                    listener.close()
                    connection.close()
                    _become_kernel(request)
                kernels[pid] = connection
                _send(connection, {"pid": pid})
                selector.register(connection, selectors.EVENT_READ)
            elif key.fileobj == sys.stdin.fileno():
                if not os.read(sys.stdin.fileno(), 4096):  # the build is over (or gone)
                    for pid in kernels:
                        _kill_group(pid)
                    return
            else:  # a notebook process hung up before its kernel ended
                pid = next(p for p, c in kernels.items() if c is key.fileobj)
                if not key.fileobj.recv(4096):
                    selector.unregister(key.fileobj)
                    _kill_group(pid)
        while kernels:
            try:
                pid, status = os.waitpid(-1, os.WNOHANG)
            except ChildProcessError:
                break
            if pid == 0:
                break
            connection = kernels.pop(pid, None)
            if connection is not None:
                try:
                    selector.unregister(connection)
                except KeyError:
                    pass
                _send(connection, {"exit": os.waitstatus_to_exitcode(status)})
                connection.close()


def _become_kernel(request: dict) -> None:
    """In the forked child: become ``python -m ipykernel_launcher ARGS`` with the request's environment and folder."""
    code = 1
    try:
        os.setsid()
        for signum in (signal.SIGINT, signal.SIGTERM, signal.SIGCHLD, signal.SIGPIPE):
            signal.signal(signum, signal.default_int_handler if signum == signal.SIGINT else signal.SIG_DFL)
        null = os.open(os.devnull, os.O_RDONLY)
        os.dup2(null, 0)
        os.close(null)
        os.chdir(request["cwd"])
        os.environ.clear()
        os.environ.update(request["env"])
        argv = request["argv"]
        if not forkable(argv):
            raise ForkServerError(f"not this Python's IPython kernel command: {argv}")
        import ipykernel_launcher  # noqa: F401  (its file name, as sys.argv[0] of a kernel started by -m)

        sys.argv = [ipykernel_launcher.__file__, *argv[3:]]
        # as ipykernel_launcher does: no script folder on sys.path (IPython puts the working folder back)
        if sys.path and Path(sys.path[0]).resolve() == Path(__file__).resolve().parent:
            del sys.path[0]
        if "numpy" in sys.modules:  # a new process draws a new seed for numpy's global generator
            sys.modules["numpy"].random.seed()
        from ipykernel import kernelapp

        code = 0
        app = kernelapp.IPKernelApp.instance()  # what kernelapp.launch_new_instance() does, but for one trait:
        # its default was read from the environment when ipykernel was imported, in the server
        app.parent_handle = int(os.environ.get("JPY_PARENT_PID") or 0)
        app.initialize()
        app.start()
    except SystemExit as stop:
        code = stop.code if isinstance(stop.code, int) else (0 if stop.code is None else 1)
    except BaseException:  # noqa: BLE001  (reported, and the child ends with status 1)
        import traceback

        traceback.print_exc()
        code = 1
    # the end of a kernel process: its exit handlers, flushed output, and never the server's loop again
    import atexit

    atexit._run_exitfuncs()
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):
            pass
    os._exit(code)


def _kill_group(pid: int) -> None:
    try:
        os.killpg(pid, signal.SIGKILL)
    except OSError:
        pass


def _send(connection: socket.socket, message: dict) -> None:
    try:
        connection.sendall((json.dumps(message) + "\n").encode())
    except OSError:
        pass


def _read_line(connection: socket.socket) -> dict:
    data = b""
    while not data.endswith(b"\n"):
        chunk = connection.recv(1 << 16)
        if not chunk:
            raise ForkServerError("the fork request ended early")
        data += chunk
    return json.loads(data)


# --------------------------------------------------------------------------- the notebook side


class ForkServer:
    """A fork server started in the background (``with ForkServer(folder) as server: ... server.address``).

    It imports :data:`PRELOAD` while the caller goes on; :attr:`address` waits until it listens."""

    def __init__(self, folder: Path, cwd: Path | None = None):
        self._address = str(Path(folder) / "kernels.sock")
        # the kernels write to the server's standard output and error as a kernel started by
        # jupyter-client writes to its notebook process's: the readiness line comes on a pipe of its own
        ready_read, ready_write = os.pipe()
        self._process = subprocess.Popen([sys.executable, __file__, self._address, str(ready_write)],
                                         stdin=subprocess.PIPE, cwd=cwd, pass_fds=(ready_write,))
        os.close(ready_write)
        self._ready = os.fdopen(ready_read, "rb")
        self._listening = False

    @property
    def address(self) -> str:
        """The server's Unix socket, once it listens (raises :class:`ForkServerError` if it never does)."""
        if not self._listening:
            with self._ready:
                line = self._ready.readline()
            if line.strip() != b"ready":
                self.close()
                raise ForkServerError(f"the kernel fork server did not start (exit status {self._process.poll()})")
            self._listening = True
        return self._address

    def close(self) -> None:
        """Stop the server, and with it every kernel it forked that still runs."""
        if not self._ready.closed:
            self._ready.close()
        if not self._listening:  # never asked for (every notebook was cached) or never ready: no kernel to end
            self._process.kill()
        if self._process.stdin and not self._process.stdin.closed:
            self._process.stdin.close()
        try:
            self._process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self._process.kill()
            self._process.wait()

    def __enter__(self) -> ForkServer:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


class ForkedProcess:
    """A kernel forked by the server, with the part of ``subprocess.Popen`` that jupyter-client uses."""

    stdin = stdout = stderr = None

    def __init__(self, address: str, argv: list[str], env: dict[str, str], cwd: str):
        self._connection = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        self._connection.connect(address)
        self._connection.sendall((json.dumps({"argv": argv, "env": env, "cwd": cwd}) + "\n").encode())
        self._buffer = b""
        self.returncode: int | None = None
        reply = self._next_message(block=True)
        if reply is None or "pid" not in reply:
            raise ForkServerError(f"the kernel fork server did not fork a kernel ({reply})")
        self.pid: int = reply["pid"]

    def _next_message(self, block: bool) -> dict | None:
        while b"\n" not in self._buffer:
            self._connection.setblocking(block)
            try:
                chunk = self._connection.recv(4096)
            except (BlockingIOError, InterruptedError):
                return None
            except socket.timeout:
                raise
            if not chunk:  # the server went away without a word: the kernel is gone with it
                return {"exit": -signal.SIGKILL}
            self._buffer += chunk
        line, self._buffer = self._buffer.split(b"\n", 1)
        return json.loads(line)

    def _collect(self, message: dict | None) -> None:
        if message is not None and "exit" in message:
            self.returncode = message["exit"]
            self._connection.close()

    def poll(self) -> int | None:
        if self.returncode is None:
            self._collect(self._next_message(block=False))
        return self.returncode

    def wait(self, timeout: float | None = None) -> int:
        if self.returncode is None:
            self._connection.settimeout(timeout)
            try:
                self._collect(self._next_message(block=True))
            except socket.timeout:
                raise subprocess.TimeoutExpired("forked kernel", timeout) from None
        return self.returncode

    def send_signal(self, signum: int) -> None:
        if self.returncode is None:
            os.kill(self.pid, signum)

    def terminate(self) -> None:
        self.send_signal(signal.SIGTERM)

    def kill(self) -> None:
        self.send_signal(signal.SIGKILL)


def forkable(cmd: list[str]) -> bool:
    """Whether the kernel command ``cmd`` is this Python's ``-m ipykernel_launcher``, which the server can fork."""
    return (len(cmd) >= 3 and list(cmd[1:3]) == ["-m", "ipykernel_launcher"]
            and os.path.abspath(cmd[0]) == os.path.abspath(sys.executable))


def kernel_manager_class(address: str) -> type:
    """An ``AsyncKernelManager`` (for nbclient's ``kernel_manager_class``) whose kernels the server at ``address`` forks."""
    import uuid

    from jupyter_client import AsyncKernelManager
    from jupyter_client.provisioning import LocalProvisioner

    class ForkingProvisioner(LocalProvisioner):
        async def launch_kernel(self, cmd, **kwargs):
            if not forkable(cmd):  # another kernel (another Python): started as a program, as usual
                return await super().launch_kernel(cmd, **kwargs)
            env = dict(kwargs.get("env") or os.environ)
            env["JPY_PARENT_PID"] = str(os.getpid())  # as jupyter-client's launcher sets it on Unix
            cwd = str(kwargs.get("cwd") or Path.cwd())
            self.process = ForkedProcess(address, list(cmd), env, cwd)
            self.pid = self.pgid = self.process.pid  # the child starts its own session
            self.cwd = cwd
            return self.connection_info

    class ForkingKernelManager(AsyncKernelManager):
        async def _async_pre_start_kernel(self, **kw):
            if self.provisioner is None:
                self.kernel_id = self.kernel_id or kw.pop("kernel_id", str(uuid.uuid4()))
                self.provisioner = ForkingProvisioner(kernel_id=self.kernel_id, kernel_spec=self.kernel_spec,
                                                      parent=self)
            return await super()._async_pre_start_kernel(**kw)

    return ForkingKernelManager


if __name__ == "__main__":
    serve(sys.argv[1], int(sys.argv[2]))
