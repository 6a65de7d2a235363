// Bundle the page's code with three.js into one classic script (IIFE): dist/app.js.
//
//   npm ci --ignore-scripts --prefer-offline --cache ../../.cache/npm   # once: package-lock.json's versions
//   node build.mjs                      # writes dist/app.js (commit it)
//   node build.mjs --check              # exit 1 when dist/app.js is not what the sources give
//
// dist/app.js ships inside the mfm_sym package, so mfm_sym.webview.build_page needs neither Node.js
// nor npm: it inlines the bundle, the template, the stylesheet, the settings and the generated model
// script into one HTML file. The bundle's first line records what it was built from (the versions of
// three.js and esbuild and the SHA-256 of each source file of this folder it contains);
// tests/test_webview.py checks it against package-lock.json and src/ without Node.js, and rebuilds it
// byte for byte when Node.js is there. three.js is MIT-licensed: dist/LICENSE.three.txt.

import { build } from "esbuild";
import { createHash } from "node:crypto";
import { copyFileSync, mkdirSync, readFileSync, writeFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const argv = process.argv.slice(2);
if (argv.some((a) => a !== "--check")) {
  throw new Error(`usage: node build.mjs [--check] (bad argument ${argv.find((a) => a !== "--check")})`);
}
const check = argv.includes("--check");

const readJSON = (path) => JSON.parse(readFileSync(join(here, path), "utf8"));
const lock = readJSON("package-lock.json");
const versions = {};
for (const name of ["three", "esbuild"]) {
  const installed = readJSON(join("node_modules", name, "package.json")).version;
  const locked = lock.packages[`node_modules/${name}`].version;
  if (installed !== locked) {
    throw new Error(`build.mjs: node_modules/${name} is ${installed}, package-lock.json pins ${locked} (run npm ci)`);
  }
  versions[name] = locked;
}

const result = await build({
  absWorkingDir: here,
  entryPoints: ["src/main.js"],
  bundle: true,
  format: "iife",
  platform: "browser",
  target: ["es2020"],
  minify: true,
  legalComments: "inline",
  metafile: true,
  write: false,
  logLevel: "warning",
});
const sha256 = (path) => createHash("sha256").update(readFileSync(join(here, path))).digest("hex");
const sources = Object.fromEntries(Object.keys(result.metafile.inputs)
  .filter((path) => !path.startsWith("node_modules/")).sort().map((path) => [path, sha256(path)]));
const header = { bundle: "mfm_sym.webview", three: versions.three, esbuild: versions.esbuild,
                 license: "three.js: MIT (LICENSE.three.txt)", sources };
const text = `/* ${JSON.stringify(header)} */\n${result.outputFiles[0].text}`;

const out = join(here, "dist", "app.js");
if (check) {
  let old = null;
  try { old = readFileSync(out, "utf8"); } catch { /* missing */ }
  const license = readFileSync(join(here, "node_modules", "three", "LICENSE"), "utf8");
  let oldLicense = null;
  try { oldLicense = readFileSync(join(here, "dist", "LICENSE.three.txt"), "utf8"); } catch { /* missing */ }
  if (old !== text || oldLicense !== license) {
    console.error("dist/ is not what the sources and the pinned versions give: run node build.mjs");
    process.exit(1);
  }
  console.log("dist/app.js and dist/LICENSE.three.txt are up to date");
} else {
  mkdirSync(dirname(out), { recursive: true });
  writeFileSync(out, text);
  copyFileSync(join(here, "node_modules", "three", "LICENSE"), join(here, "dist", "LICENSE.three.txt"));
  console.log(`wrote dist/app.js (${(text.length / 1024).toFixed(0)} KiB)`);
}
