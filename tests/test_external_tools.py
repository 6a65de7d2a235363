"""Every external program the project starts runs on a new machine: an empty home folder, nothing on stderr.

A program that reads or writes state in the user's home (Octave's history file, a Chromium
profile, dconf's cache) behaves differently on a machine whose home folder holds nothing; each one
is started through :mod:`mfm_sym.external_tools`, and each one is run here with an empty home
folder. A program added to ``TOOLS`` is checked here without a new test, and a program started
another way (found with ``shutil.which`` or started by a literal name) is caught by the source scan.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

import pytest

from mfm_sym import external_tools
from mfm_sym.external_tools import TOOLS

REPO = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("name", sorted(TOOLS))
def test_each_tool_runs_with_an_empty_home_and_prints_nothing_on_stderr(name, tmp_path, monkeypatch):
    tool = TOOLS[name]
    if external_tools.find(name) is None:
        pytest.skip(f"{name} is not installed (Debian package {tool.debian!r}; scripts/system_packages.sh installs it)")
    home = tmp_path / "home"
    home.mkdir()
    monkeypatch.setenv("HOME", str(home))
    for key in ("XDG_CONFIG_HOME", "XDG_CACHE_HOME", "XDG_DATA_HOME", "XDG_STATE_HOME"):
        monkeypatch.delenv(key, raising=False)
    work = tmp_path / "work"
    work.mkdir()
    for file, text in tool.smoke_files:
        (work / file).write_text(text, encoding="utf8")
    args = [a.replace("{dir}", str(work)) for a in tool.smoke]
    done = external_tools.run(name, args, cwd=work, input=tool.smoke_input, timeout=180)
    assert done.returncode == 0, f"{name} exited {done.returncode}: {done.stderr[-2000:]}"
    assert done.stderr == "", f"{name} printed on stderr with an empty home folder:\n{done.stderr[-2000:]}"
    assert tool.smoke_output in done.stdout, done.stdout[-2000:]
    assert list(home.iterdir()) == [], f"{name} wrote into the user's home folder: {list(home.iterdir())}"


def test_the_environment_points_every_home_folder_at_one_folder_of_its_own(monkeypatch):
    monkeypatch.setenv("HOME", "/nonexistent-home")
    env = external_tools.environment()
    home = Path(env["HOME"])
    assert home == external_tools.tool_home() and home.is_dir()
    for key in ("XDG_CONFIG_HOME", "XDG_CACHE_HOME", "XDG_DATA_HOME", "XDG_STATE_HOME", "TEXMFVAR"):
        assert Path(env[key]).is_dir() and home in Path(env[key]).parents, key
    assert os.environ["HOME"] == "/nonexistent-home"  # the caller's environment is not changed


def test_a_missing_tool_is_named_with_its_package(monkeypatch):
    monkeypatch.setitem(TOOLS, "nothere", external_tools.Tool("nothere", ("mfm-no-such-program",), debian="pkg-x"))
    assert external_tools.find("nothere") is None
    with pytest.raises(external_tools.ToolNotFoundError, match="nothere is not installed.*pkg-x"):
        external_tools.command("nothere")
    with pytest.raises(KeyError, match="unknown tool 'octav'"):
        external_tools.command("octav")


def _sources() -> list[Path]:
    files = [p for folder in ("mfm_sym", "tests", "book", "benchmarks", "scripts", "examples")
             for p in (REPO / folder).rglob("*") if p.suffix in (".py", ".md") and p.is_file()
             and "_build" not in p.parts and "node_modules" not in p.parts]
    return [p for p in files if p.name not in ("external_tools.py", "test_external_tools.py")]


def test_no_source_starts_an_external_tool_around_external_tools():
    names = sorted({Path(e).name for tool in TOOLS.values() for e in tool.executables}, key=len, reverse=True)
    alternatives = "|".join(re.escape(n) for n in names)
    found_by_name = re.compile(rf"shutil\.which\(\s*[\"']({alternatives})[\"']")
    started_by_name = re.compile(rf"(?:subprocess\.\w+|Popen)\(\s*\[\s*[\"']({alternatives})[\"']")
    offenders = []
    for path in _sources():
        for number, line in enumerate(path.read_text(encoding="utf8", errors="replace").splitlines(), 1):
            if found_by_name.search(line) or started_by_name.search(line):
                offenders.append(f"{path.relative_to(REPO)}:{number}: {line.strip()}")
    assert not offenders, ("start these through mfm_sym.external_tools (find/command/run), which keeps them "
                           "out of the user's home folder:\n" + "\n".join(offenders))
