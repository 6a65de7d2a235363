#!/usr/bin/env bash
# Debian packages some tests use: a C compiler (generated C), Node.js (generated JavaScript and the
# browser answer checker), pdflatex (the .tex derivations), Chromium (book and web-view browser
# tests) and Octave (generated Octave code). Each test skips, saying why, only if its tool is
# truly absent; here we install what is missing.
set -euo pipefail
need=()
command -v gcc >/dev/null 2>&1 || need+=(gcc libc6-dev)
command -v node >/dev/null 2>&1 || need+=(nodejs)
command -v npm >/dev/null 2>&1 || need+=(npm)  # book/build.py: npm ci for the pinned Pyodide
command -v pdflatex >/dev/null 2>&1 || need+=(texlive-latex-base)
command -v chromium >/dev/null 2>&1 || need+=(chromium)
command -v octave-cli >/dev/null 2>&1 || need+=(octave)
if [ ${#need[@]} -gt 0 ]; then
  if [ "$(id -u)" = 0 ]; then
    echo "installing Debian packages: ${need[*]}"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${need[@]}" >/dev/null
  else
    echo "missing Debian packages: ${need[*]} (install them with apt-get as root)" >&2
  fi
fi
