"""Headless Chromium driven over the DevTools protocol on a pipe, shared by the browser tests.

Chromium runs with ``--remote-debugging-pipe`` (file descriptors 3 and 4), so no extra Python
package is needed; every host name is mapped to nowhere, so a page that tries to fetch anything
from another site shows it as a failed request. Needs Debian's ``chromium`` package.
"""

from __future__ import annotations

import json
import os
import select
import shutil
import subprocess
import tempfile
import time

from mfm_sym import external_tools


def find_chromium() -> str | None:
    """The Chromium executable (``mfm_sym.external_tools``), or None."""
    return external_tools.find("chromium")


CHROMIUM = find_chromium()
SKIP_REASON = "headless Chromium is not installed (Debian: apt-get install -y chromium)"
#: the flags of every start: headless, no background connections, no crash reporter, no user state
BASE_FLAGS = [*external_tools.TOOLS["chromium"].flags, "--disable-dev-shm-usage"]
#: WebGL in headless Chromium needs the SwiftShader software renderer
WEBGL_FLAGS = ["--use-angle=swiftshader", "--enable-unsafe-swiftshader"]


class Chromium:
    """Headless Chromium speaking the DevTools protocol on file descriptors 3 (in) and 4 (out)."""

    def __init__(self, executable: str, extra_flags: list[str] | None = None,
                 host_rules: str = "MAP * ~NOTFOUND, EXCLUDE 127.0.0.1", window: tuple[int, int] = (1280, 800)):
        self.profile = tempfile.mkdtemp(prefix="chromium-profile-")
        to_browser_r, self._to_browser = os.pipe()
        self._from_browser, from_browser_w = os.pipe()

        def wire_pipes():  # in the child: fd 3 reads our commands, fd 4 writes replies
            r, w = os.dup(to_browser_r), os.dup(from_browser_w)
            os.dup2(r, 3)
            os.dup2(w, 4)

        self.proc = subprocess.Popen(
            [executable, *BASE_FLAGS, *(extra_flags or []), f"--host-resolver-rules={host_rules}",
             f"--window-size={window[0]},{window[1]}", f"--user-data-dir={self.profile}",
             "--remote-debugging-pipe", "about:blank"],
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
            preexec_fn=wire_pipes, close_fds=False, env=external_tools.environment())
        os.close(to_browser_r)
        os.close(from_browser_w)
        self._buffer = b""
        self._next_id = 0
        self.events: list[dict] = []
        self.tabs: list[str] = []

    def close_tabs(self) -> None:
        """Close every tab opened by :meth:`open` (each one renders continuously while open)."""
        while self.tabs:
            self.send("Target.closeTarget", {"targetId": self.tabs.pop()})
        self.events.clear()

    def _receive(self, timeout: float) -> dict:
        deadline = time.monotonic() + timeout
        while b"\0" not in self._buffer:
            left = deadline - time.monotonic()
            if left <= 0:
                raise TimeoutError("no message from Chromium")
            ready, _, _ = select.select([self._from_browser], [], [], left)
            if ready:
                chunk = os.read(self._from_browser, 1 << 20)
                if not chunk:
                    raise EOFError("Chromium closed the DevTools pipe")
                self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def send(self, method: str, params: dict | None = None, session: str | None = None, timeout: float = 60) -> dict:
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self._to_browser, json.dumps(message).encode() + b"\0")
        while True:
            reply = self._receive(timeout)
            if reply.get("id") == self._next_id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error']}")
                return reply.get("result", {})
            self.events.append(reply)

    def wait_for_event(self, method: str, timeout: float = 60) -> dict:
        for i, event in enumerate(self.events):
            if event.get("method") == method:
                return self.events.pop(i)
        deadline = time.monotonic() + timeout
        while True:
            event = self._receive(max(0.0, deadline - time.monotonic()))
            if event.get("method") == method:
                return event
            self.events.append(event)

    def evaluate(self, session: str, expression: str, timeout: float = 120):
        result = self.send("Runtime.evaluate", {"expression": expression, "awaitPromise": True,
                                                "returnByValue": True}, session, timeout)
        if "exceptionDetails" in result:
            details = result["exceptionDetails"]
            text = details.get("exception", {}).get("description") or details.get("text")
            raise PageScriptError(text)
        return result["result"].get("value")

    def open(self, url: str) -> str:
        """A new tab with console, log and network recording on, at ``url`` once loaded; returns its session."""
        target = self.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        self.tabs.append(target)
        session = self.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        for domain in ("Page", "Runtime", "Log", "Network"):
            self.send(f"{domain}.enable", {}, session)
        self.send("Page.navigate", {"url": url}, session)
        self.wait_for_event("Page.loadEventFired")
        return session

    def wait_until(self, session: str, expression: str, timeout: float = 60, what: str = "") -> None:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.evaluate(session, expression):
                return
            time.sleep(0.2)
        raise TimeoutError(f"page never satisfied {what or expression}")

    def problems(self, session: str) -> list[str]:
        """Console errors and warnings, uncaught exceptions and log errors of one tab."""
        out = []
        for e in self.events:
            if e.get("sessionId") != session:
                continue
            m, p = e.get("method"), e.get("params", {})
            if m == "Runtime.exceptionThrown":
                d = p["exceptionDetails"]
                out.append("exception: " + (d.get("exception", {}).get("description") or d.get("text", "")))
            elif m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
                out.append(f"console.{p['type']}: " + " ".join(str(a.get("value", a.get("description")))
                                                            for a in p.get("args", [])))
            elif m == "Log.entryAdded" and p["entry"].get("level") == "error":
                out.append(f"log ({p['entry'].get('source')}): {p['entry'].get('text')}")
        return out

    def requests(self, session: str) -> list[str]:
        return [e["params"]["request"]["url"] for e in self.events
                if e.get("sessionId") == session and e.get("method") == "Network.requestWillBeSent"]

    def drain(self, seconds: float) -> None:
        """Collect the events that arrive within ``seconds``."""
        try:
            while True:
                self.events.append(self._receive(seconds))
        except TimeoutError:
            pass

    def close(self) -> None:
        try:
            self.send("Browser.close", timeout=10)
            self.proc.wait(timeout=10)
        except Exception:
            self.proc.kill()
            self.proc.wait(timeout=10)
        finally:
            os.close(self._to_browser)
            os.close(self._from_browser)
            shutil.rmtree(self.profile, ignore_errors=True)


class PageScriptError(RuntimeError):
    """A script evaluated in the page threw."""
