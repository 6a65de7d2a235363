#!/usr/bin/env bash
# Refresh the MathJax 3 files the online book serves itself (book/vendor/mathjax/).
#
# The version comes from package.json / package-lock.json at the repository root, installed
# with `npm ci` (which checks the lockfile's integrity hash). Only the files the book loads are
# copied: the combined TeX-to-CommonHTML component with every TeX extension built in (so no
# extension is fetched on demand), and the CommonHTML web fonts it asks for.
#
# Usage:  bash scripts/vendor_mathjax.sh        (then commit book/vendor/mathjax)
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo"
npm ci --ignore-scripts --no-audit --no-fund

src="node_modules/mathjax"
dest="book/vendor/mathjax"
version="$(node -p "require('./$src/package.json').version")"

rm -rf "$dest"
mkdir -p "$dest/output/chtml/fonts/woff-v2"
cp "$src/es5/tex-chtml-full.js" "$dest/"
cp "$src/es5/output/chtml/fonts/woff-v2/"*.woff "$dest/output/chtml/fonts/woff-v2/"
cp "$src/LICENSE" "$dest/LICENSE"
echo "$version" > "$dest/VERSION"
echo "MathJax $version vendored into $dest ($(du -sh "$dest" | cut -f1))"
