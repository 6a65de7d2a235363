"""The book's API reference (book/api_reference.md) renders from the docstrings with no Sphinx
warning (nitpicky, warnings as errors), with the autodoc settings of book/_config.yml, and lists
the public API: models and joints, derive, numeric backends, simulation, codegen, export,
importers, exercises. (The full book build, tests/test_book_build.py, builds it too; this
builds the one page.)"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

yaml = pytest.importorskip("yaml")
pytest.importorskip("sphinx")
pytest.importorskip("myst_parser")

BOOK = Path(__file__).resolve().parents[1] / "book"


def test_api_reference_builds_without_warnings_and_documents_the_public_api(tmp_path):
    config = yaml.safe_load((BOOK / "_config.yml").read_text(encoding="utf8"))["sphinx"]["config"]
    assert "sphinx.ext.autodoc" in config["extensions"]
    settings = {k: config[k] for k in ("autodoc_typehints", "autodoc_member_order", "nitpick_ignore_regex")}
    conf = ["extensions = ['myst_parser', 'sphinx.ext.autodoc']",
            "myst_enable_extensions = ['dollarmath', 'amsmath', 'colon_fence']"]
    conf += [f"{k} = {v!r}" for k, v in settings.items()]
    (tmp_path / "conf.py").write_text("\n".join(conf) + "\n", encoding="utf8")
    shutil.copy(BOOK / "api_reference.md", tmp_path / "index.md")
    out = tmp_path / "_build"
    r = subprocess.run([sys.executable, "-m", "sphinx", "-b", "html", "-W", "-n", "--keep-going", "-q", "-E",
                        str(tmp_path), str(out)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr[-3000:]
    page = (out / "index.html").read_text(encoding="utf8")
    for name in ("mfm_sym.model.Model", "mfm_sym.model.Revolute", "mfm_sym.models.ship_crane_at_sea",
                 "mfm_sym.derivation.derive", "mfm_sym.derivation.DerivedModel.linearize",
                 "mfm_sym.numeric.compiled.CompiledModel", "mfm_sym.simulation.simulate", "mfm_sym.codegen.generate",
                 "mfm_sym.export.fmu.export_fmu", "mfm_sym.export.osp.osp_model_description",
                 "mfm_sym.importers.urdf.model_from_urdf", "mfm_sym.exercises.safe_parse.parse_answer"):
        assert f'id="{name}"' in page, name
