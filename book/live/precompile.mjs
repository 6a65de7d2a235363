// Compile the live cells' Python modules to bytecode with Pyodide's own interpreter, at build time.
//
//   node precompile.mjs PYODIDE_DIR LIVE_DIR OUT_ZIP WHEEL...
//
// Runs the Pyodide of PYODIDE_DIR (the npm package the book ships) under Node, unpacks the wheels
// the way the page does (LIVE_DIR/live_site.py), starts the runner (LIVE_DIR/runner.py) as the page
// does, keeps every module of the wheels it imported as an unchecked-hash .pyc file (the files of
// a build never change), made of the code object the import itself compiled (nothing is compiled
// twice), and writes them, as paths relative to site-packages, into OUT_ZIP (bytecode.zip); a module
// imported later is compiled in the page as usual. The page unpacks that archive beside the sources,
// so that a first visit imports sympy, mpmath and mfm_sym without compiling them (compiling is most
// of their import time in Pyodide).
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
import importlib.machinery, importlib.util, os, sys, zipfile
from importlib._bootstrap_external import _code_to_hash_pyc
sys.path.insert(0, "/home/pyodide/live")
import mfm_live_site
# every module of site-packages imported from here on is compiled once, by the import itself: its
# code object is kept as an unchecked-hash .pyc (what py_compile writes) when it is compiled
site = mfm_live_site.SITE + "/"
compiled = {}
source_to_code = importlib.machinery.SourceFileLoader.source_to_code
def keep(self, data, path, *args, **kwargs):
    code = source_to_code(self, data, path, *args, **kwargs)
    if isinstance(path, str) and path.startswith(site) and path.endswith(".py"):
        compiled[path] = bytes(_code_to_hash_pyc(code, importlib.util.source_hash(data), False))
    return code
importlib.machinery.SourceFileLoader.source_to_code = keep
mfm_live_site.install(${JSON.stringify(paths)})
import mfm_live_runner
mfm_live_runner.start(None)
importlib.machinery.SourceFileLoader.source_to_code = source_to_code
imported = {getattr(m, "__file__", None) for m in list(sys.modules.values())}
with zipfile.ZipFile("/home/pyodide/bytecode.zip", "w") as archive:
    for source in sorted(f for f in compiled if f in imported):
        info = zipfile.ZipInfo(os.path.relpath(importlib.util.cache_from_source(source), site), (1980, 1, 1, 0, 0, 0))
        info.compress_type = zipfile.ZIP_DEFLATED
        archive.writestr(info, compiled[source])
`);
writeFileSync(out, py.FS.readFile("/home/pyodide/bytecode.zip"));
