// Compile the live cells' Python modules to bytecode with Pyodide's own interpreter, at build time.
//
//   node precompile.mjs PYODIDE_DIR LIVE_DIR OUT_ZIP WHEEL...
//
// Runs the Pyodide of PYODIDE_DIR (the npm package the book ships) under Node, unpacks the wheels
// the way the page does (LIVE_DIR/live_site.py), starts the runner (LIVE_DIR/runner.py) as the page
// does, compiles every module of the wheels it imported to an unchecked-hash .pyc file (the files of
// a build never change) and writes them, as paths relative to site-packages, into OUT_ZIP
// (bytecode.zip); a module imported later is compiled in the page as usual. The page unpacks that archive beside the sources, so that a first visit imports
// sympy, mpmath and mfm_sym without compiling them (compiling is most of their import time in Pyodide).
import { readFileSync, writeFileSync } from "node:fs";
import { basename } from "node:path";
import { pathToFileURL } from "node:url";

const [pyodideDir, liveDir, out, ...wheels] = process.argv.slice(2);
const { loadPyodide } = await import(pathToFileURL(`${pyodideDir}/pyodide.mjs`).href);
const py = await loadPyodide({ indexURL: pyodideDir + "/", stdout: () => {}, stderr: (text) => console.error(text) });
py.FS.mkdirTree("/home/pyodide/wheels");
py.FS.mkdirTree("/home/pyodide/live");
const paths = wheels.map((wheel) => {
  const path = "/home/pyodide/wheels/" + basename(wheel);
  py.FS.writeFile(path, readFileSync(wheel));
  return path;
});
py.FS.writeFile("/home/pyodide/live/mfm_live_site.py", readFileSync(`${liveDir}/live_site.py`));
py.FS.writeFile("/home/pyodide/live/mfm_live_runner.py", readFileSync(`${liveDir}/runner.py`));
py.runPython(`
import importlib.util, os, py_compile, sys, zipfile
sys.path.insert(0, "/home/pyodide/live")
import mfm_live_site
mfm_live_site.install(${JSON.stringify(paths)})
import mfm_live_runner
mfm_live_runner.start(None)
site = mfm_live_site.SITE + "/"
sources = sorted({f for m in list(sys.modules.values()) if (f := getattr(m, "__file__", None) or "").startswith(site)
                  and f.endswith(".py")})
with zipfile.ZipFile("/home/pyodide/bytecode.zip", "w") as archive:
    for source in sources:
        target = importlib.util.cache_from_source(source)
        py_compile.compile(source, cfile=target, doraise=True,
                           invalidation_mode=py_compile.PycInvalidationMode.UNCHECKED_HASH)
        info = zipfile.ZipInfo(os.path.relpath(target, site), (1980, 1, 1, 0, 0, 0))
        info.compress_type = zipfile.ZIP_DEFLATED
        archive.writestr(info, open(target, "rb").read())
`);
writeFileSync(out, py.FS.readFile("/home/pyodide/bytecode.zip"));
