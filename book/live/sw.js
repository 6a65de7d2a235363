// The service worker of the online book (registered by live.js; staged at the site's root as
// mfm-live-sw.js by book/live/assets.py, which writes the build's VERSION below). After a first
// visit the book opens, and its live cells start, without the network:
//
// * the live cells' files (_static/live/: Pyodide, the wheels, the worker) come from a cache named
//   after this build, first: a second visit reads them from the disk at once; a new build brings a
//   new VERSION, hence a new cache, and the old one is dropped;
// * every other file of the site (pages, styles, MathJax) is answered from the cache too, and
//   refreshed from the server in the background, so the next visit sees a rebuilt book.
// (The worker keeps its own memory snapshot of Python in the Cache Storage cache
// "mfm-python-snapshot", under the same build's version; see worker.mjs.)
// Only this site's own GET requests are handled; nothing else is stored.
const VERSION = "__VERSION__";
const LIVE_CACHE = `mfm-live-${VERSION}`;
const SITE_CACHE = "mfm-site";
const LIVE_PATH = new URL("_static/live/", self.registration.scope).pathname;

self.addEventListener("install", () => self.skipWaiting());

self.addEventListener("activate", (event) => {
  event.waitUntil((async () => {
    for (const key of await caches.keys()) {
      if (key.startsWith("mfm-live-") && key !== LIVE_CACHE) await caches.delete(key);
    }
    await self.clients.claim();
  })());
});

// What a page loaded before this worker controlled it (the first visit) is stored on the page's word:
// {kind: "cache", urls} lists its resources; {kind: "cache-live"} the live cells' files too.
self.addEventListener("message", (event) => {
  const data = event.data || {};
  if (data.kind === "cache") event.waitUntil(store(data.urls || []));
  if (data.kind === "cache-live") event.waitUntil(liveFiles().then(store));
});

async function store(urls) {
  for (const address of urls) {
    const url = new URL(address, self.registration.scope);
    if (url.origin !== self.location.origin) continue;
    const cache = await caches.open(url.pathname.startsWith(LIVE_PATH) ? LIVE_CACHE : SITE_CACHE);
    if (await cache.match(url.href)) continue;
    try {
      const response = await fetch(url.href);
      if (response.ok) await cache.put(url.href, response);
    } catch (e) {
      // offline already: nothing to store
    }
  }
}

async function liveFiles() {
  const base = new URL(LIVE_PATH, self.location.origin);
  const manifest = await (await fetch(new URL("manifest.json", base))).json();
  const files = ["manifest.json", "live.js", "live.css", "worker.mjs", "runner.py", "live_site.py", "dist/viewer.js",
    ...["pyodide.mjs", "pyodide.asm.mjs", "pyodide.asm.wasm", "python_stdlib.zip", "pyodide-lock.json"]
      .map((name) => "pyodide/" + name),
    ...manifest.wheels.map((name) => "wheels/" + name), ...[manifest.display, manifest.bytecode].filter(Boolean)];
  return files.map((name) => new URL(name, base).href);
}

self.addEventListener("fetch", (event) => {
  const request = event.request;
  const url = new URL(request.url);
  if (request.method !== "GET" || url.origin !== self.location.origin || request.headers.has("range")) return;
  event.respondWith(url.pathname.startsWith(LIVE_PATH)
    ? cacheFirst(request, event)
    : cachedThenRefreshed(request, event));
});

async function cacheFirst(request, event) {
  const cache = await caches.open(LIVE_CACHE);
  const hit = await cache.match(request);
  if (hit) return hit;
  const response = await fetch(request);
  if (response.ok) event.waitUntil(cache.put(request, response.clone()));
  return response;
}

async function cachedThenRefreshed(request, event) {
  const cache = await caches.open(SITE_CACHE);
  const hit = await cache.match(request);
  const fresh = fetch(request).then((response) => {
    if (response.ok) return cache.put(request, response.clone()).then(() => response);
    return response;
  });
  if (hit) {
    event.waitUntil(fresh.catch(() => undefined));   // offline: the cached copy is all there is
    return hit;
  }
  return fresh;
}
