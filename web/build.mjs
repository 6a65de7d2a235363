// Bundle the page into one self-contained HTML file (no module loading and no URL at run time).
//
//   node web/build.mjs --model MODEL.js --config CONFIG.json --out OUT.html
//
// MODEL.js: the generated classic browser script of the model (mfm_sym.codegen, JavaScript);
// CONFIG.json: parameters, geometry, step and optional trajectory (written by
// mfm_sym.webview.build_page). three.js and OrbitControls come from web/node_modules
// (`npm ci` in web/), bundled by esbuild into one classic script (IIFE).

import { build } from "esbuild";
import { readFileSync, writeFileSync, mkdirSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));

function args(argv) {
  const out = {};
  for (let i = 0; i < argv.length; i += 2) {
    const key = argv[i];
    if (!["--model", "--config", "--out"].includes(key) || i + 1 >= argv.length) {
      throw new Error(`usage: node build.mjs --model MODEL.js --config CONFIG.json --out OUT.html (bad argument ${key})`);
    }
    out[key.slice(2)] = argv[i + 1];
  }
  for (const k of ["model", "config", "out"]) if (!out[k]) throw new Error(`build.mjs: --${k} is required`);
  return out;
}

/** Text safe inside an inline <script> element. */
function scriptText(js) {
  const out = js.replace(/<\/(script)/gi, "<\\/$1");
  if (/<!--/.test(out) && /<script/i.test(out)) throw new Error("build.mjs: a script contains both <!-- and <script");
  return out;
}

const opts = args(process.argv.slice(2));
const model = readFileSync(resolve(opts.model), "utf8");
const config = JSON.parse(readFileSync(resolve(opts.config), "utf8"));
// JSON inside <script type="application/json">: escape "<" so no "</script>" can occur
const configText = JSON.stringify(config).replace(/</g, "\\u003c");

const bundle = await build({
  entryPoints: [join(here, "src", "main.js")],
  bundle: true,
  format: "iife",
  platform: "browser",
  target: ["es2020"],
  minify: true,
  legalComments: "inline",
  write: false,
  logLevel: "warning",
});
const app = bundle.outputFiles[0].text;

const template = readFileSync(join(here, "src", "index.html"), "utf8");
const css = readFileSync(join(here, "src", "style.css"), "utf8");
const parts = { "/*STYLE*/": css, "/*CONFIG*/": configText, "/*MODEL*/": scriptText(model), "/*APP*/": scriptText(app) };
let html = template;
for (const [marker, text] of Object.entries(parts)) {
  if (html.split(marker).length !== 2) throw new Error(`build.mjs: template marker ${marker} must occur once`);
  html = html.replace(marker, () => text);
}
mkdirSync(dirname(resolve(opts.out)), { recursive: true });
writeFileSync(resolve(opts.out), html);
console.log(`wrote ${opts.out} (${(html.length / 1024).toFixed(0)} KiB)`);
