// Bundle the live cells' 3D view (viewer.js) with three.js into one classic script: dist/viewer.js.
//
//   (cd ../../mfm_sym/web && npm ci --ignore-scripts --prefer-offline --cache ../../.cache/npm)   # once
//   node build.mjs            # writes dist/viewer.js and dist/LICENSE.three.txt (commit them)
//   node build.mjs --check    # exit 1 when dist/ is not what the sources give
//
// three.js and esbuild come from mfm_sym/web's node_modules, at the versions its package-lock.json
// pins (the ship page's bundle uses the same). The bundle's first line records the versions and the
// SHA-256 of viewer.js. three.js is MIT-licensed: dist/LICENSE.three.txt.

import { createHash } from "node:crypto";
import { copyFileSync, mkdirSync, readFileSync, writeFileSync } from "node:fs";
import { createRequire } from "node:module";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const web = join(here, "..", "..", "mfm_sym", "web");
const modules = join(web, "node_modules");
const argv = process.argv.slice(2);
if (argv.some((a) => a !== "--check")) throw new Error(`usage: node build.mjs [--check] (bad argument ${argv[0]})`);
const check = argv.includes("--check");

const readJSON = (path) => JSON.parse(readFileSync(path, "utf8"));
const lock = readJSON(join(web, "package-lock.json"));
const versions = {};
for (const name of ["three", "esbuild"]) {
  const installed = readJSON(join(modules, name, "package.json")).version;
  const locked = lock.packages[`node_modules/${name}`].version;
  if (installed !== locked) {
    throw new Error(`build.mjs: ${name} is ${installed} in mfm_sym/web/node_modules, package-lock.json pins ${locked} (npm ci there)`);
  }
  versions[name] = locked;
}
const { build } = createRequire(join(web, "package.json"))("esbuild");

const result = await build({
  absWorkingDir: here,
  entryPoints: ["viewer.js"],
  nodePaths: [modules],
  bundle: true,
  format: "iife",
  platform: "browser",
  target: ["es2020"],
  minify: true,
  legalComments: "inline",
  write: false,
  logLevel: "warning",
});
const sha256 = createHash("sha256").update(readFileSync(join(here, "viewer.js"))).digest("hex");
const header = { bundle: "book/live/viewer.js", three: versions.three, esbuild: versions.esbuild,
                 license: "three.js: MIT (LICENSE.three.txt)", sources: { "viewer.js": sha256 } };
const text = `/* ${JSON.stringify(header)} */\n${result.outputFiles[0].text}`;
const out = join(here, "dist", "viewer.js");
const license = readFileSync(join(modules, "three", "LICENSE"), "utf8");
if (check) {
  const old = (path) => { try { return readFileSync(path, "utf8"); } catch { return null; } };
  if (old(out) !== text || old(join(here, "dist", "LICENSE.three.txt")) !== license) {
    console.error("dist/ is not what viewer.js and the pinned versions give: run node build.mjs");
    process.exit(1);
  }
  console.log("dist/viewer.js and dist/LICENSE.three.txt are up to date");
} else {
  mkdirSync(dirname(out), { recursive: true });
  writeFileSync(out, text);
  writeFileSync(join(here, "dist", "LICENSE.three.txt"), license);
  console.log(`wrote dist/viewer.js (${(text.length / 1024).toFixed(0)} KiB)`);
}
