#!/usr/bin/env bash
# Refresh the MathJax 3 files the package ships (mfm_sym/vendor/mathjax/): the online book, the
# exercise sheets and the feedback pages load them from there.
#
# The version comes from package.json / package-lock.json at the repository root, installed
# with `npm ci` (which checks the lockfile's integrity hash). Only the files the book loads are
# copied: the combined TeX-to-CommonHTML component with every TeX extension built in (so no
# extension is fetched on demand), and the CommonHTML web fonts it asks for.
#
# Usage:  bash scripts/vendor_mathjax.sh        (then commit mfm_sym/vendor/mathjax)
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo"
npm_config_cache="$repo/.cache/npm" npm ci --ignore-scripts --no-audit --no-fund  # npm's cache in the checkout

src="node_modules/mathjax"
dest="mfm_sym/vendor/mathjax"
version="$(node -p "require('./$src/package.json').version")"

rm -rf "$dest"
mkdir -p "$dest/output/chtml/fonts/woff-v2"
cp "$src/es5/tex-chtml-full.js" "$dest/"
cp "$src/es5/output/chtml/fonts/woff-v2/"*.woff "$dest/output/chtml/fonts/woff-v2/"
cp "$src/LICENSE" "$dest/LICENSE"
echo "$version" > "$dest/VERSION"
echo "MathJax $version vendored into $dest ($(du -sh "$dest" | cut -f1))"
