// Live cells of the online book: edit a model cell, derive it in the page, simulate it.
//
// A code cell tagged `live-model` in a chapter (myst-nb renders the tag as the class
// `tag_live-model`) gets a "Live" button. It opens an editor with the cell's code; "Run" sends it
// to a Web Worker (worker.mjs) running Pyodide with sympy and mfm_sym, all served by the book
// itself; the derivation comes back as the package's steps (title, thesis Eq., LaTeX) and is
// typeset by the book's MathJax. "Simulate" generates the JavaScript of the derived model
// (mfm_sym.codegen, the code the 3D view runs), integrates it in the worker and plots it as SVG,
// and beside the plot plays the motion in 3D (viewer.js: each body's equivalent-inertia box at its
// frame E^(α), computed by Python at each recorded state; play/pause and a time slider).
// A request that runs longer than MFMLive.timeoutSeconds terminates the worker (an endless loop
// cannot freeze the page) and a new one starts. Nothing is fetched from another host.
(function () {
  "use strict";
  const script = document.currentScript;
  const base = new URL(".", script ? script.src : location.href);
  const SVG = "http://www.w3.org/2000/svg";

  const live = {
    timeoutSeconds: 300,
    // LaTeX longer than this (characters) is typeset only on request: MathJax lays out a formula on
    // the page's thread, and the ship–crane's M* and N* (50–70 kB) would hold the page for seconds.
    largeStep: 20000,
    cells: [],
    worker: null,
    loads: 0,
    loadedIn: null,       // seconds from the first request to a ready worker (cold load)
    unavailable: unavailableReason(),
    view3d: true,         // Simulate also plays the motion in 3D (dist/viewer.js)
  };
  window.MFMLive = live;

  /** Why live cells cannot run in this browser, or "" when they can. */
  function unavailableReason() {
    if (typeof WebAssembly !== "object" || typeof WebAssembly.instantiate !== "function") {
      return "Live cells need WebAssembly, which this browser does not offer; the book itself works without it.";
    }
    if (typeof Worker !== "function") return "Live cells need Web Workers, which this browser does not offer.";
    if (location.protocol === "file:") {
      return "Live cells need the book served over HTTP: browsers do not let a file:// page start the Python worker. " +
        "Serve the folder with any static server, e.g. `python -m http.server -d book/_build/html`, and open " +
        "http://localhost:8000/.";
    }
    return "";
  }

  // ------------------------------------------------------------------ the worker
  let nextId = 0;
  const pending = new Map();

  function startWorker() {
    const started = performance.now();
    const worker = new Worker(new URL("worker.mjs", base), { type: "module" });
    live.loads += 1;
    worker.onmessage = (event) => {
      const msg = event.data;
      if (msg.kind === "status") live.cells.forEach((c) => c.busy && c.setStatus(msg.text));
      else if (msg.kind === "ready") {
        live.loadedIn = live.loadedIn ?? (performance.now() - started) / 1000;
        live.loadPhases = live.loadPhases ?? msg.phases;     // seconds of each part; snapshot: made/used/rebuilt/none
      }
      else if (msg.kind === "snapshot") live.snapshotStored = msg.stored;
      else if (msg.kind === "broken") failAll(`Python could not start: ${msg.message}`);
      else if (msg.kind === "progress") {
        const job = pending.get(msg.id);
        if (job && job.onProgress) job.onProgress(msg.event);
      } else if (pending.has(msg.id)) {
        const { resolve, reject, timer } = pending.get(msg.id);
        pending.delete(msg.id);
        clearTimeout(timer);
        if (msg.kind === "result") resolve(msg.result);
        else reject(new LiveError(msg.message));
      }
    };
    worker.onerror = (event) => {
      event.preventDefault();
      failAll(`the live Python worker failed: ${event.message || "it could not be loaded"}`);
    };
    live.worker = worker;
    return worker;
  }

  class LiveError extends Error {}

  function failAll(message) {
    for (const { reject, timer } of pending.values()) {
      clearTimeout(timer);
      reject(new LiveError(message));
    }
    pending.clear();
    restart();
  }

  function restart() {
    if (live.worker) live.worker.terminate();
    live.worker = null;
  }

  /** Send one request; a request that outlives the timeout stops the worker (a new one starts next time).
   *  ``onProgress`` receives the worker's progress events of this request (a run's head, then each step). */
  function request(kind, payload, onProgress) {
    const worker = live.worker || startWorker();
    const id = ++nextId;
    return new Promise((resolve, reject) => {
      const seconds = live.timeoutSeconds;
      const timer = setTimeout(() => {
        pending.delete(id);
        restart();
        reject(new LiveError(`stopped after ${seconds} s: the cell ran too long (an endless loop?). ` +
          "Python was restarted; edit the cell and run it again."));
      }, seconds * 1000);
      pending.set(id, { resolve, reject, timer, onProgress });
      worker.postMessage({ id, kind, ...payload });
    });
  }

  // ------------------------------------------------------------------ rendering
  function el(tag, attrs, ...children) {
    const node = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) node.setAttribute(k, v);
    for (const c of children) node.append(c);
    return node;
  }

  /** Text with `$…$` math and `code` spans, as nodes (never as HTML: the text is the package's). */
  function inline(text) {
    const out = [];
    const parts = String(text).split(/(\$[^$]+\$|`[^`]+`|\*\*[^*]+\*\*)/);
    for (const part of parts) {
      if (!part) continue;
      if (part.startsWith("$")) out.push(`\\(${part.slice(1, -1)}\\)`);
      else if (part.startsWith("`")) out.push(el("code", {}, part.slice(1, -1)));
      else if (part.startsWith("**")) out.push(el("strong", {}, part.slice(2, -2)));
      else out.push(part);
    }
    return out;
  }

  function displayMath(latex) {
    return el("div", { class: "math notranslate nohighlight live-math", "data-latex": latex }, `\\[${latex}\\]`);
  }

  function deferredMath(latex) {
    const math = el("div", { class: "math notranslate nohighlight live-math live-deferred", "data-latex": latex });
    const button = el("button", { type: "button", class: "live-typeset btn btn-sm" },
      `Typeset this step (${Math.round(latex.length / 1000)} kB of LaTeX; the page pauses while MathJax lays it out)`);
    button.addEventListener("click", () => {
      button.remove();
      math.classList.remove("live-deferred");
      math.textContent = `\\[${latex}\\]`;
      typeset(math);
    });
    math.append(button);
    return math;
  }

  /** The package's Markdown (a summary table, `$$` blocks, paragraphs) as nodes. */
  function markdown(text) {
    const box = el("div", { class: "live-markdown" });
    const blocks = String(text).split(/\n\s*\n/);
    for (const block of blocks) {
      const lines = block.trim().split("\n");
      if (!lines[0]) continue;
      if (block.trim().startsWith("$$")) box.append(displayMath(block.trim().replace(/^\$\$|\$\$$/g, "").trim()));
      else if (lines[0].startsWith("|")) {
        const rows = lines.filter((l) => !/^\|[\s|:-]+\|$/.test(l))
          .map((l) => l.replace(/^\||\|$/g, "").split("|").map((c) => c.trim()));
        const table = el("table", { class: "table live-table" });
        rows.forEach((cells, r) => table.append(el("tr", {}, ...cells.map((c) => el(r ? "td" : "th", {}, ...inline(c))))));
        box.append(table);
      } else if (/^#+ /.test(lines[0])) box.append(el("h4", {}, ...inline(lines[0].replace(/^#+ /, ""))));
      else box.append(el("p", {}, ...inline(lines.join(" "))));
    }
    return box;
  }

  /** Typeset block by block, yielding to the page in between, so a long derivation never blocks it. */
  async function typeset(node, progress) {
    if (!(window.MathJax && MathJax.typesetPromise)) return;
    await MathJax.startup.promise;
    const blocks = node.classList.contains("live-result") ? [...node.children] : [node];
    for (let k = 0; k < blocks.length; k++) {
      if (progress) progress(`typesetting ${k + 1}/${blocks.length}…`);
      await MathJax.typesetPromise([blocks[k]]);
      await new Promise((resolve) => setTimeout(resolve, 0));
    }
  }

  function renderError(error) {
    const box = el("div", { class: "live-error", role: "alert" });
    box.append(el("strong", {}, `${error.type}: `), error.message);
    if (error.line) box.append(el("div", { class: "live-error-line" }, `line ${error.line}: `, el("code", {}, error.code)));
    return box;
  }

  /** What the cell printed and displayed, then (when it derived) the title and the model's summary. */
  function renderHead(result) {
    const out = el("div", { class: "live-result mathjax_process" });
    if (result.stdout) out.append(el("pre", { class: "live-stdout" }, result.stdout));
    for (const note of result.notes || []) out.append(el("p", { class: "live-note" }, note));
    let summaryShown = false;
    for (const item of result.display || []) {
      if (item.kind === "math") out.append(displayMath(item.latex));
      else if (item.kind === "markdown") {
        out.append(markdown(item.text));
        summaryShown = summaryShown || item.text === result.summary;
      } else out.append(el("pre", {}, item.text));
    }
    if (!result.ok && result.error) {
      out.append(renderError(result.error));
      return out;
    }
    out.append(el("h3", { class: "live-title" }, `The derivation of '${result.model}', step by step`));
    if (!summaryShown) out.append(markdown(result.summary));   // the cell's show_model(dm) printed it already
    return out;
  }

  function renderStep(step) {
    const section = el("section", { class: "live-step" });
    const heading = step.title + (step.eq ? ` (Eq. ${step.eq})` : "");
    section.append(el("h4", { "data-title": heading }, ...inline(heading)));
    if (step.explanation) section.append(el("p", {}, ...inline(step.explanation)));
    section.append(step.latex.length > live.largeStep ? deferredMath(step.latex) : displayMath(step.latex));
    return section;
  }

  function renderRun(result) {
    const out = renderHead(result);
    if (result.ok) for (const step of result.steps) out.append(renderStep(step));
    return out;
  }

  const COLORS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2"];

  /** A small SVG line plot of every recorded coordinate against t. */
  function plot(sim) {
    const W = 640, H = 280, L = 56, R = 12, T = 12, B = 34;
    const svg = document.createElementNS(SVG, "svg");
    svg.setAttribute("viewBox", `0 0 ${W} ${H}`);
    svg.setAttribute("class", "live-plot");
    svg.setAttribute("role", "img");
    svg.setAttribute("aria-label", `simulation of ${sim.model}: ${sim.names.join(", ")} against t`);
    const all = sim.series.flat();
    let lo = Math.min(...all), hi = Math.max(...all);
    if (!(hi > lo)) { lo -= 1; hi += 1; }
    const x = (t) => L + (W - L - R) * t / (sim.t_end || 1);
    const y = (v) => T + (H - T - B) * (hi - v) / (hi - lo);
    const add = (tag, attrs, text) => {
      const node = document.createElementNS(SVG, tag);
      for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, v);
      if (text !== undefined) node.textContent = text;
      svg.append(node);
      return node;
    };
    add("rect", { x: L, y: T, width: W - L - R, height: H - T - B, fill: "none", stroke: "#999" });
    for (const v of [lo, (lo + hi) / 2, hi]) add("text", { x: L - 4, y: y(v) + 4, "text-anchor": "end", "font-size": 11 }, v.toPrecision(3));
    for (const t of [0, sim.t_end / 2, sim.t_end]) add("text", { x: x(t), y: H - 18, "text-anchor": "middle", "font-size": 11 }, t.toPrecision(3));
    add("text", { x: (W + L) / 2, y: H - 4, "text-anchor": "middle", "font-size": 11 }, "t");
    sim.series.forEach((values, k) => {
      const points = values.map((v, i) => `${x(sim.times[i]).toFixed(1)},${y(v).toFixed(1)}`).join(" ");
      add("polyline", { points, fill: "none", stroke: COLORS[k % COLORS.length], "stroke-width": 1.5, "data-name": sim.names[k] });
    });
    const legend = el("div", { class: "live-legend" });
    sim.names.forEach((name, k) => legend.append(el("span", { style: `color:${COLORS[k % COLORS.length]}` }, `— ${name} `)));
    const box = el("div", { class: "live-simulation" });
    box.append(el("p", {}, `The generated JavaScript of '${sim.model}' (mfm_sym.codegen), ${sim.steps} steps of dt = ${sim.dt} ` +
      `to t = ${sim.t_end.toPrecision(3)} in ${sim.ms.toFixed(0)} ms; parameters ` +
      Object.entries(sim.parameters).map(([k, v]) => `${k} = ${v}`).join(", ") + "."),
      el("div", { class: "live-sim-row" }, el("div", { class: "live-plot-box" }, svg, legend)));
    return box;
  }

  // ------------------------------------------------------------------ the 3D view (dist/viewer.js, with three.js)
  let viewerScript = null;

  /** dist/viewer.js, loaded once, when the first simulation is shown. */
  function loadViewer() {
    if (window.mfmLiveViewer) return Promise.resolve(window.mfmLiveViewer);
    viewerScript = viewerScript || new Promise((resolve, reject) => {
      const tag = el("script", { src: new URL("dist/viewer.js", base).href });
      tag.onload = () => resolve(window.mfmLiveViewer);
      tag.onerror = () => reject(new Error("the 3D view's script could not be loaded"));
      document.head.append(tag);
    });
    return viewerScript;
  }

  /** The simulated motion in 3D beside the plot: every body's equivalent-inertia box at its frame. */
  async function show3d(cell, box, sim) {
    if (cell.view) { cell.view.dispose(); cell.view = null; }
    if (!live.view3d) return;
    const row = box.querySelector(".live-sim-row");
    const note = (text) => row.append(el("p", { class: "live-note live-view3d-note" }, text));
    if (!sim.scene || sim.scene.error || !sim.poses) {
      note(`No 3D view: ${(sim.scene && sim.scene.error) || "the simulation gave no body poses"}.`);
      return;
    }
    const container = el("div", { class: "live-view3d", role: "img",
      "aria-label": `3D view of ${sim.model}: each body as the box of its inertia at its frame` });
    row.append(container);
    try {
      const viewer = await loadViewer();
      cell.view = viewer.create(container, sim);
    } catch (error) {
      container.remove();
      note(`No 3D view: ${error.message || error} (WebGL may be off in this browser); the plot has the motion.`);
    }
  }

  // ------------------------------------------------------------------ one live cell
  class LiveCell {
    constructor(cell, index) {
      this.cell = cell;
      this.index = index;
      this.original = (cell.querySelector(".cell_input pre") || {}).textContent || "";
      this.busy = false;
      const bar = el("div", { class: "live-bar" });
      this.button = el("button", { type: "button", class: "live-open btn btn-sm" }, "▶ Live: edit and derive in the page");
      bar.append(this.button);
      if (live.unavailable) {
        this.button.disabled = true;
        this.button.title = live.unavailable;
        bar.append(el("span", { class: "live-unavailable" }, live.unavailable));
      }
      this.button.addEventListener("click", () => this.open());
      cell.prepend(bar);
      this.bar = bar;
    }

    open() {
      if (this.panel) return;
      this.editor = el("textarea", { class: "live-editor", spellcheck: "false", "aria-label": "model cell, editable" });
      this.editor.value = this.original.replace(/\n$/, "");
      this.editor.rows = Math.min(30, this.editor.value.split("\n").length + 1);
      this.editor.addEventListener("keydown", (e) => {
        if (e.key === "Enter" && (e.shiftKey || e.ctrlKey)) { e.preventDefault(); this.run(); }
      });
      this.runButton = el("button", { type: "button", class: "live-run btn btn-sm btn-primary" }, "Run (Shift+Enter)");
      this.simButton = el("button", { type: "button", class: "live-simulate btn btn-sm", disabled: "" }, "Simulate");
      this.stopButton = el("button", { type: "button", class: "live-stop btn btn-sm", disabled: "" }, "Stop");
      this.resetButton = el("button", { type: "button", class: "live-reset btn btn-sm" }, "Reset");
      this.status = el("span", { class: "live-status", "aria-live": "polite" });
      this.output = el("div", { class: "live-output" });
      this.runButton.addEventListener("click", () => this.run());
      this.simButton.addEventListener("click", () => this.simulate());
      this.stopButton.addEventListener("click", () => { failAll("stopped: Python was restarted"); });
      this.resetButton.addEventListener("click", () => { this.editor.value = this.original.replace(/\n$/, ""); });
      this.panel = el("div", { class: "live-panel" }, this.editor,
        el("div", { class: "live-buttons" }, this.runButton, this.simButton, this.stopButton, this.resetButton, this.status),
        el("p", { class: "live-hint" }, "Runs in your browser (Pyodide, sympy, mfm_sym; no server). The names of the " +
          "chapter's first cell are there (sp, Model, Revolute, …, derive, models, t); " +
          "print(inspect.getsource(models.ship_crane)) shows how a ready model is built, to copy and edit. " +
          "Simulate uses the package's " +
          "parameters for a ready model, else 1 (g = 9.81); set simulation = {\"t_end\": 5, \"dt\": 0.01, " +
          "\"parameters\": {...}, \"q0\": [...], \"u0\": [...]} in the cell to change them."),
        this.output);
      this.bar.after(this.panel);
      this.button.disabled = true;
      this.cell.dataset.live = "open";
      if (!live.worker) startWorker();     // Python starts while the student reads and edits the cell
    }

    setStatus(text) { this.status.textContent = text; }

    /** Show a run's head and steps as the worker sends them. Whatever arrived while MathJax was busy is
     *  typeset together next (one layout pass for several steps), in order, so an earlier step is never
     *  held back by a later one; a step's LaTeX stays hidden until it is typeset. */
    streamer(started) {
      const stream = { out: null, chain: Promise.resolve(), shown: 0 };
      this.stepSeconds = [];      // after Run: each step typeset on the page
      this.stepArrivals = [];     // after Run: each step received from the worker
      const queue = [];
      let running = false;
      const flush = async () => {
        running = true;
        try {
          while (queue.length) {
            const batch = queue.splice(0);
            if (window.MathJax && MathJax.typesetPromise) {
              await MathJax.startup.promise;
              await MathJax.typesetPromise(batch.map((b) => b.node));
            }
            batch.forEach((b) => b.after());
            await new Promise((resolve) => setTimeout(resolve, 0));
          }
        } finally {
          running = false;
        }
      };
      const show = (node, after) => {
        queue.push({ node, after });
        if (!running) stream.chain = flush();
      };
      stream.onProgress = (event) => {
        if (event.event === "head") {
          stream.out = renderHead({ ...event, ok: true });
          this.output.replaceChildren(stream.out);
          this.derived = false;
          for (const node of [...stream.out.children]) show(node, () => {});
        } else if (event.event === "step" && stream.out) {
          this.stepArrivals.push((performance.now() - started) / 1000);
          const section = renderStep(event.step);
          const math = section.querySelector(".live-math:not(.live-deferred)");
          if (math) math.classList.add("live-pending");
          stream.out.append(section);
          show(section, () => {
            if (math) math.classList.remove("live-pending");
            stream.shown += 1;
            this.stepSeconds.push((performance.now() - started) / 1000);
            this.setStatus(`deriving… ${stream.shown} steps shown`);
          });
        }
      };
      return stream;
    }

    async perform(kind, payload, render) {
      if (this.busy) return;
      this.busy = true;
      this.cell.dataset.live = "busy";
      [this.runButton, this.simButton, this.resetButton].forEach((b) => { b.disabled = true; });
      this.stopButton.disabled = false;
      const started = performance.now();
      const tick = setInterval(() => this.setStatus(`${kind === "run" ? "deriving" : "simulating"}… ` +
        `${((performance.now() - started) / 1000).toFixed(0)} s`), 1000);
      this.setStatus(live.worker ? "working…" : "starting Python…");
      let state = "done";
      const stream = kind === "run" ? this.streamer(started) : null;
      try {
        const result = await request(kind, payload, stream && stream.onProgress);
        this.resultSeconds = (performance.now() - started) / 1000;   // the worker's whole answer is in
        clearInterval(tick);
        if (kind === "run") {
          this.result = result;
          state = result.ok ? "done" : "error";
          if (result.ok && stream.out) {
            await stream.chain;                       // every step is on the page already, typeset in turn
          } else {
            const node = render(result);
            this.output.replaceChildren(node);
            await typeset(node, (text) => this.setStatus(text));
          }
          this.derived = result.ok;
        } else {
          const node = render(result);
          this.simulation = result;
          this.output.querySelector(".live-simulation")?.remove();
          this.output.append(node);
          await show3d(this, node, result);
          await typeset(node, (text) => this.setStatus(text));
        }
        this.seconds = (performance.now() - started) / 1000;   // request, rendering and typesetting
        cacheLiveFiles();
        this.setStatus(`${state === "done" ? "done" : "error"} in ${((performance.now() - started) / 1000).toFixed(1)} s`);
      } catch (error) {
        if (!(error instanceof LiveError)) throw error;
        state = "error";
        const box = renderError({ type: "Live cell", message: error.message });
        if (kind === "run") { this.output.replaceChildren(box); this.derived = false; } else this.output.append(box);
        this.setStatus("stopped");
      } finally {
        clearInterval(tick);
        this.busy = false;
        this.cell.dataset.live = state;
        this.runButton.disabled = false;
        this.resetButton.disabled = false;
        this.simButton.disabled = !this.derived;
        this.stopButton.disabled = true;
      }
    }

    run() { return this.perform("run", { source: this.editor.value }, renderRun); }

    simulate() { return this.perform("simulate", { source: this.editor.value }, plot); }
  }

  /** The book's service worker (book/live/sw.js at the site's root): after a first visit the pages and the
   *  live cells' Python come from the browser's cache, also offline. */
  function registerServiceWorker() {
    if (!("serviceWorker" in navigator) || !location.protocol.startsWith("http")) return;
    navigator.serviceWorker.register(new URL("../../mfm-live-sw.js", base))
      .then(() => navigator.serviceWorker.ready)
      .then((registration) => {
        live.serviceWorker = registration.active;
        const urls = [location.href, ...performance.getEntriesByType("resource").map((e) => e.name)];
        registration.active.postMessage({ kind: "cache", urls: urls.map((u) => u.split("#")[0]) });
      })
      .catch(() => {
        // no service worker (a private window, a host without the file): the book works as before
      });
  }

  /** After a live cell ran, the service worker keeps the live cells' own files too (Pyodide, wheels). */
  function cacheLiveFiles() {
    if (live.serviceWorker && !live.liveFilesCached) {
      live.liveFilesCached = true;
      live.serviceWorker.postMessage({ kind: "cache-live" });
    }
  }

  function init() {
    registerServiceWorker();
    document.querySelectorAll("div.cell.tag_live-model").forEach((cell, i) => live.cells.push(new LiveCell(cell, i)));
  }
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", init);
  else init();
})();
