"""The external programs that mfm_sym, its book and its tests start, kept away from the user's home.

A program started here neither reads nor writes state in the user's home folder: each one is
started with the flags that stop it reading start-up files or writing history (Octave's
``--norc --no-history``, a Chromium profile in a new temporary folder), and with ``HOME`` and the
XDG folders pointing at a folder this module creates (:func:`tool_home`), removed when the
process ends. So a result never depends on what an earlier program left in a home folder, and a
new machine, whose home folder holds nothing, behaves as a used one.

>>> TOOLS["octave"].flags
('--no-gui', '--quiet', '--norc', '--no-history', '--no-window-system')
>>> env = environment()
>>> env["HOME"] == str(tool_home()) and env["XDG_DATA_HOME"].startswith(env["HOME"])
True
"""

from __future__ import annotations

import atexit
import os
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Mapping, Sequence

__all__ = ["Tool", "TOOLS", "ToolNotFoundError", "find", "command", "environment", "run", "tool_home"]


class ToolNotFoundError(RuntimeError):
    """An external program that is needed is not installed."""


@dataclass(frozen=True)
class Tool:
    """One external program: the names it goes by, the flags it always gets, and a check run.

    ``smoke`` holds arguments and ``smoke_input`` a standard input for which the program must
    exit 0 with nothing on stderr and print ``smoke_output`` (``{dir}`` is a fresh folder holding
    ``smoke_files``); the tests run it with an empty home folder.
    """

    name: str
    executables: tuple[str, ...]
    flags: tuple[str, ...] = ()
    debian: str = ""
    smoke: tuple[str, ...] = ("--version",)
    smoke_files: tuple[tuple[str, str], ...] = ()
    smoke_input: str = ""
    smoke_output: str = ""


#: every external program the package, the book and the tests start
TOOLS: dict[str, Tool] = {
    tool.name: tool for tool in (
        Tool("octave", ("octave-cli", "octave"),
             flags=("--no-gui", "--quiet", "--norc", "--no-history", "--no-window-system"), debian="octave",
             smoke=("check.m",), smoke_files=(("check.m", "disp(1 + 1)\n"),), smoke_output="2"),
        Tool("node", ("node", "nodejs"), debian="nodejs",
             smoke=("-e", "console.log(1 + 1)"), smoke_output="2"),
        Tool("npm", ("npm",), flags=("--no-update-notifier", "--no-fund", "--no-audit"), debian="npm",
             smoke=("--version",)),
        Tool("gcc", ("gcc", "cc"), debian="gcc",
             smoke=("-std=c99", "-Wall", "-Werror", "-o", "{dir}/check", "{dir}/check.c", "-lm"),
             smoke_files=(("check.c", "#include <math.h>\nint main(void) { return (int) sqrt(0.0); }\n"),)),
        Tool("pdflatex", ("pdflatex",), flags=("-interaction=nonstopmode", "-halt-on-error"),
             debian="texlive-latex-base",
             smoke=("-output-directory", "{dir}", "{dir}/check.tex"),
             smoke_files=(("check.tex", "\\documentclass{article}\\begin{document}$x^2$\\end{document}\n"),),
             smoke_output="Output written"),
        # the real binary, not Debian's launcher script (whose checks print shell errors in a sandbox)
        Tool("chromium", ("/usr/lib/chromium/chromium", "chromium", "chromium-browser", "google-chrome"),
             flags=("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                    "--disable-background-networking", "--disable-component-update", "--disable-sync",
                    "--disable-extensions", "--disable-crash-reporter", "--disable-breakpad", "--log-level=3"),
             debian="chromium",
             smoke=("--user-data-dir={dir}/profile", "--dump-dom", "data:text/html,<p>ok</p>"),
             smoke_output="<p>ok</p>"),
    )
}


@lru_cache(maxsize=None)
def tool_home() -> Path:
    """The folder that stands for the home folder of every program started here (one per process)."""
    home = Path(tempfile.mkdtemp(prefix="mfm-sym-tool-home-"))
    atexit.register(shutil.rmtree, home, ignore_errors=True)
    return home


def environment(base: Mapping[str, str] | None = None) -> dict[str, str]:
    """``base`` (default: this process's environment) with the home and XDG folders in :func:`tool_home`.

    npm's cache stays where ``npm_config_cache`` says when it is set (a project's own cache folder);
    otherwise it is in the same folder.
    """
    home = tool_home()
    env = dict(os.environ if base is None else base)
    folders = {"HOME": home, "XDG_CONFIG_HOME": home / ".config", "XDG_CACHE_HOME": home / ".cache",
               "XDG_DATA_HOME": home / ".local" / "share", "XDG_STATE_HOME": home / ".local" / "state",
               "TEXMFVAR": home / ".texlive" / "texmf-var", "TEXMFCONFIG": home / ".texlive" / "texmf-config"}
    for key, folder in folders.items():
        folder.mkdir(parents=True, exist_ok=True)
        env[key] = str(folder)
    env.setdefault("npm_config_cache", str(home / ".npm"))
    env["npm_config_update_notifier"] = "false"
    return env


def find(name: str) -> str | None:
    """The executable of the tool ``name`` (a key of :data:`TOOLS`), or None when it is not installed."""
    tool = _tool(name)
    for executable in tool.executables:
        if os.path.isabs(executable):
            if os.access(executable, os.X_OK):
                return executable
        elif (found := shutil.which(executable)) is not None:
            return found
    return None


def command(name: str, *args: str) -> list[str]:
    """The command line that starts the tool ``name`` with its flags and ``args``.

    Raises :class:`ToolNotFoundError`, naming the Debian package, when it is not installed.
    """
    executable = find(name)
    if executable is None:
        tool = _tool(name)
        raise ToolNotFoundError(f"{name} is not installed (Debian package {tool.debian!r}: "
                                f"apt-get install -y {tool.debian})")
    return [executable, *_tool(name).flags, *args]


def run(name: str, args: Sequence[str] = (), *, env: Mapping[str, str] | None = None,
        **kwargs) -> subprocess.CompletedProcess:
    """``subprocess.run`` of :func:`command` in the :func:`environment`; ``kwargs`` go to subprocess.run.

    Output is captured as text unless ``kwargs`` say otherwise.
    """
    kwargs.setdefault("capture_output", "stdout" not in kwargs and "stderr" not in kwargs)
    kwargs.setdefault("text", True)
    return subprocess.run(command(name, *args), env=environment(env), **kwargs)


def _tool(name: str) -> Tool:
    try:
        return TOOLS[name]
    except KeyError:
        raise KeyError(f"unknown tool {name!r}; known: {', '.join(sorted(TOOLS))}") from None
