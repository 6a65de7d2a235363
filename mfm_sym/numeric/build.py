"""Build C source into a shared library, cached on disk (no numpy here; the loader is :mod:`ctypes`).

The library's file name is a hash of the source, the compiler (its path and ``--version``) and
the flags, so a changed model, compiler or flag gives a new build and an unchanged one is loaded
from the cache. Each build happens in a temporary folder inside the cache folder and the library
is moved into place with an atomic rename, so two processes building the same model at once
both end with a complete library (one of the two identical files wins).

The cache folder is, in order: the ``cache_dir`` argument, ``$MFM_CACHE_DIR``,
``$XDG_CACHE_HOME/mfm_sym``, ``~/.cache/mfm_sym``. The compiler is ``$CC``, else the first of
``cc``, ``gcc``, ``clang`` on the PATH.
"""

from __future__ import annotations

import hashlib
import os
import shlex
import shutil
import subprocess
import sys
import tempfile
from collections.abc import Sequence
from functools import lru_cache
from pathlib import Path

__all__ = ["BuildError", "CompilerNotFoundError", "cache_folder", "find_compiler", "compiler_found", "build_library",
           "FLAGS"]

#: compiler flags of every build (the optimisation level is an argument)
FLAGS = ("-std=c99", "-fPIC", "-shared")
_SUFFIX = ".dll" if sys.platform == "win32" else (".dylib" if sys.platform == "darwin" else ".so")


class BuildError(RuntimeError):
    """The C library could not be built or stored; the message says why and what to do."""


class CompilerNotFoundError(BuildError):
    """No C compiler on this machine."""


def cache_folder(cache_dir: str | os.PathLike | None = None) -> Path:
    """The folder compiled libraries are kept in (created if missing; must be writable)."""
    if cache_dir is not None:
        folder = Path(cache_dir)
    elif os.environ.get("MFM_CACHE_DIR"):
        folder = Path(os.environ["MFM_CACHE_DIR"])
    else:
        base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
        folder = Path(base) / "mfm_sym"
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise BuildError(f"cannot create the cache folder {str(folder)!r} for compiled models ({exc.strerror}); "
                         "pass cache_dir= or set MFM_CACHE_DIR to a writable folder") from None
    if not folder.is_dir() or not os.access(folder, os.W_OK | os.X_OK):
        raise BuildError(f"the cache folder {str(folder)!r} for compiled models is not a writable folder; "
                         "pass cache_dir= or set MFM_CACHE_DIR to a writable folder")
    return folder


def find_compiler() -> list[str]:
    """The C compiler command: ``$CC`` or the first of cc, gcc, clang found on the PATH."""
    cc = os.environ.get("CC")
    if cc:
        cmd = shlex.split(cc)
        if cmd and shutil.which(cmd[0]):
            return cmd
        raise CompilerNotFoundError(f"the C compiler CC={cc!r} is not found; install it or unset CC "
                                    "(the lambdified functions, dm.numeric, need no compiler)")
    for name in ("cc", "gcc", "clang"):
        path = shutil.which(name)
        if path:
            return [path]
    raise CompilerNotFoundError("no C compiler found (looked for $CC, cc, gcc, clang): install one, e.g. "
                                "`apt-get install gcc` on Debian/Ubuntu or `xcode-select --install` on macOS "
                                "(the lambdified functions, dm.numeric, need no compiler)")


def compiler_found() -> bool:
    """Whether :func:`find_compiler` finds a C compiler (for code that compiles only when it can)."""
    try:
        find_compiler()
    except CompilerNotFoundError:
        return False
    return True


@lru_cache(maxsize=None)
def _compiler_identity(cmd: tuple[str, ...]) -> str:
    try:
        out = subprocess.run([*cmd, "--version"], capture_output=True, text=True, timeout=30)
        return out.stdout.splitlines()[0] if out.stdout else ""
    except (OSError, subprocess.SubprocessError):  # pragma: no cover - the build itself will say
        return ""


def library_key(source: str, cmd: list[str], flags: list[str]) -> str:
    """sha256 of the source, compiler path and version, and flags."""
    h = hashlib.sha256()
    for part in (source, " ".join(cmd), _compiler_identity(tuple(cmd)), " ".join(flags), _SUFFIX):
        h.update(part.encode("utf-8"))
        h.update(b"\0")
    return h.hexdigest()[:32]


@lru_cache(maxsize=None)
def _processor_identity() -> str:
    """The processor's model and instruction-set flags (a library built for this processor is keyed by them)."""
    import platform

    try:
        with open("/proc/cpuinfo", encoding="utf-8", errors="replace") as f:
            lines = [ln for ln in f if ln.startswith(("model name", "flags", "Features", "CPU part"))]
        return "".join(sorted(set(lines)))
    except OSError:
        return platform.processor() + platform.machine()


def build_library(source: str, name: str, *, cache_dir=None, opt: str = "-O2",
                  native: bool = False, include_dirs: Sequence[str] = ()) -> tuple[Path, bool]:
    """Compile ``source`` (one C99 translation unit) into a shared library; (path, built_now).
    ``include_dirs`` are searched for headers (``-I``).

    ``native``: for the instructions of this processor (``-march=native``: fused multiply-adds and
    wider vectors where it has them), keyed by the processor too, so a cache folder shared with another
    machine never loads it there, and with GCC's priority register allocator (``-fira-algorithm=priority``:
    on the long straight-line functions of the recursive C it allocates up to 3× sooner, the code as
    fast); a compiler that refuses these flags builds without them.
    An existing library for the same key is reused. Raises :class:`CompilerNotFoundError` or
    :class:`BuildError` with the compiler's first error lines.
    """
    includes = [f"-I{d}" for d in include_dirs]
    if native:
        try:
            return _build(source, name, cache_dir, [opt, "-march=native", "-fira-algorithm=priority", *FLAGS,
                                                    *includes], _processor_identity())
        except CompilerNotFoundError:
            raise
        except BuildError as exc:
            if not str(exc).startswith("compiling the C code"):
                raise
    return _build(source, name, cache_dir, [opt, *FLAGS, *includes], "")


def _build(source: str, name: str, cache_dir, flags: list[str], machine: str) -> tuple[Path, bool]:
    cmd = find_compiler()
    folder = cache_folder(cache_dir)
    key = library_key(source + machine, cmd, flags)
    target = folder / f"{name}-{key}{_SUFFIX}"
    if target.exists():
        return target, False
    try:
        work = Path(tempfile.mkdtemp(prefix=f".{name}-", dir=folder))
    except OSError as exc:
        raise BuildError(f"cannot write in the cache folder {str(folder)!r} ({exc.strerror}); "
                         "pass cache_dir= or set MFM_CACHE_DIR to a writable folder") from None
    try:
        src = work / f"{name}.c"
        src.write_text(source, encoding="utf-8")
        tmp = work / f"{name}{_SUFFIX}"
        proc = subprocess.run([*cmd, *flags, "-o", str(tmp), str(src), "-lm"], capture_output=True, text=True)
        if proc.returncode != 0 or not tmp.exists():
            lines = [ln for ln in (proc.stderr or proc.stdout).splitlines() if ln.strip()][:5]
            raise BuildError(f"compiling the C code of {name} failed ({' '.join(cmd)} exit {proc.returncode}): "
                             + " | ".join(lines))
        os.replace(tmp, target)  # atomic: a concurrent build of the same key writes the same bytes
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return target, True
