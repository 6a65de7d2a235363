#!/usr/bin/env bash
# Create .venv and install mfm_sym with its test, book and graders extras (PyPI only).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -x .venv/bin/python ]; then
  python3 -m venv .venv
fi
.venv/bin/python -m pip install -q --upgrade pip
.venv/bin/python -m pip install -q -e ".[test,book,graders]"
