"""A headless Chromium driven over the DevTools protocol on a pipe (``--remote-debugging-pipe``:
JSON messages separated by NUL on file descriptors 3 and 4), with the standard library only.

`Tab` keeps one page open across loads (`goto`, `evaluate`, `screenshot`, the page's script errors);
`render(url, script)` is one load in a tab of its own: what the page requested and what a script
evaluated in it returned.
"""

from __future__ import annotations

import fcntl
import json
import os
import shutil
import subprocess
import tempfile
import time

#: Flags of every run: no sandbox (root in CI), no GPU, no background traffic of the browser's own.
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run", "--mute-audio",
         "--disable-default-apps", "--disable-extensions", "--hide-scrollbars"]


def chromium() -> str | None:
    """The Chromium executable (Debian's `chromium`), or None."""
    return shutil.which("chromium") or shutil.which("chromium-browser")


class Browser:
    def __init__(self, timeout: float = 60.0):
        self.timeout = timeout
        self._id = 0
        self._buf = b""
        self.events: list[dict] = []
        cmd_r, self._cmd_w = os.pipe()  # we write commands, chromium reads fd 3
        self._res_r, res_w = os.pipe()  # chromium writes fd 4, we read
        self._profile = tempfile.mkdtemp(prefix="chromium-profile-")

        def fds():  # in the child: the pipe ends onto 3 and 4 (via fds above 10, as either may be 3 or 4)
            high = [fcntl.fcntl(fd, fcntl.F_DUPFD, 10) for fd in (cmd_r, res_w)]
            os.dup2(high[0], 3)
            os.dup2(high[1], 4)

        self.proc = subprocess.Popen([chromium(), *FLAGS, "--remote-debugging-pipe",
                                      f"--user-data-dir={self._profile}", "about:blank"],
                                     preexec_fn=fds, close_fds=False,
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(cmd_r)
        os.close(res_w)

    def send(self, method: str, params: dict | None = None, session: str | None = None) -> dict:
        self._id += 1
        msg = {"id": self._id, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = session
        os.write(self._cmd_w, json.dumps(msg).encode() + b"\0")
        while True:
            reply = self._next()
            if reply.get("id") == self._id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error']}")
                return reply.get("result", {})
            self.events.append(reply)

    def wait_event(self, method: str) -> dict:
        for e in self.events:
            if e.get("method") == method:
                return e
        while True:
            e = self._next()
            self.events.append(e)
            if e.get("method") == method:
                return e

    def _next(self) -> dict:
        deadline = time.monotonic() + self.timeout
        while b"\0" not in self._buf:
            if time.monotonic() > deadline:
                raise TimeoutError("chromium did not answer")
            chunk = os.read(self._res_r, 1 << 16)
            if not chunk:
                raise RuntimeError("chromium closed the DevTools pipe")
            self._buf += chunk
        msg, self._buf = self._buf.split(b"\0", 1)
        return json.loads(msg)

    def close(self):
        try:
            self.send("Browser.close")
        except Exception:  # noqa: BLE001 - it may already be gone
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        os.close(self._cmd_w)
        os.close(self._res_r)
        shutil.rmtree(self._profile, ignore_errors=True)


class Tab:
    """One page of one Chromium kept open across loads (a context manager): `goto`, `evaluate`,
    `screenshot`, and the script errors the page raised (`errors`)."""

    def __init__(self, width: int = 1280, height: int = 900, mobile: bool = False):
        self.b = Browser()
        try:
            target = self.b.send("Target.createTarget", {"url": "about:blank"})["targetId"]
            self.s = self.b.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
            for domain in ("Network", "Page", "Runtime"):
                self.b.send(f"{domain}.enable", session=self.s)
            self.resize(width, height, mobile)
        except Exception:
            self.b.close()
            raise

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.b.close()

    def resize(self, width: int, height: int, mobile: bool = False) -> None:
        self.b.send("Emulation.setDeviceMetricsOverride",
                    {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": mobile},
                    session=self.s)

    def goto(self, url: str) -> list[str]:
        """Load `url`, wait for its load event; the URLs of every request it made."""
        self.b.events.clear()
        self.b.send("Page.navigate", {"url": url}, session=self.s)
        self.b.wait_event("Page.loadEventFired")
        return [e["params"]["request"]["url"] for e in self.b.events
                if e.get("method") == "Network.requestWillBeSent"]

    @property
    def errors(self) -> list[str]:
        """The uncaught script errors since the last `goto`."""
        return [e["params"]["exceptionDetails"].get("exception", {}).get("description", str(e["params"]))
                for e in self.b.events if e.get("method") == "Runtime.exceptionThrown"]

    def evaluate(self, script: str):
        value = self.b.send("Runtime.evaluate", {"expression": script, "returnByValue": True,
                                                 "awaitPromise": True}, session=self.s)
        if "exceptionDetails" in value:
            raise RuntimeError(f"script failed: {value['exceptionDetails']}")
        return value["result"].get("value")

    def screenshot(self, path, full_page: bool = True) -> None:
        import base64

        params = {"format": "png", "captureBeyondViewport": full_page}
        if full_page:
            w, h = self.evaluate("[document.documentElement.scrollWidth, "
                                 "document.documentElement.scrollHeight]")
            params["clip"] = {"x": 0, "y": 0, "width": w, "height": h, "scale": 1}
        data = self.b.send("Page.captureScreenshot", params, session=self.s)["data"]
        with open(path, "wb") as f:
            f.write(base64.b64decode(data))


def render(url: str, script: str, width: int = 1200, height: int = 900) -> tuple[list[str], object]:
    """Load `url` in a new browser; return (URLs of every request the page made, value of `script`
    after load)."""
    with Tab(width, height) as tab:
        requests = tab.goto(url)
        return requests, tab.evaluate(script)
