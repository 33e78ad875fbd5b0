"""A headless Chromium driven over the DevTools protocol (a WebSocket of
JSON commands and events): just what the page test needs. Chromium is
Debian's; the WebSocket client is Debian's python3-websocket."""

import base64
import json
import os
import re
import shutil
import subprocess
import tempfile
import time
import urllib.request

import websocket

LISTENING = re.compile(r"DevTools listening on (ws://\S+)")
START_TIMEOUT = 20.0


class ProtocolError(Exception):
    pass


class Browser:
    """One Chromium with one page. Console errors, uncaught exceptions and
    the browser's own error log (CSP violations, failed loads) are
    collected in `errors`."""

    def __init__(self, chromium, width, height):
        self.profile = tempfile.mkdtemp(prefix="aerod-chromium-")
        argv = [chromium, "--headless=new", "--no-sandbox", "--disable-gpu",
                "--remote-debugging-address=127.0.0.1", "--remote-debugging-port=0",
                "--user-data-dir=" + self.profile, "--no-first-run", "--no-default-browser-check",
                "--disable-extensions", "--disable-background-networking", "--disable-sync",
                "--disable-component-update", "--window-size=%d,%d" % (width, height),
                "about:blank"]
        self.proc = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                     stderr=subprocess.PIPE, text=True)
        try:
            browser_url = self._wait_listening()
            port = re.match(r"ws://[^:]+:(\d+)/", browser_url).group(1)
            self.ws = websocket.create_connection(self._page_url(port), timeout=30,
                                                  suppress_origin=True)
        except BaseException:
            self.close()
            raise
        self.next_id = 0
        self.events = []
        self.errors = []
        for domain in ("Page", "Runtime", "Log"):
            self.call(domain + ".enable")

    def _wait_listening(self):
        deadline = time.monotonic() + START_TIMEOUT
        seen = []
        while time.monotonic() < deadline:
            line = self.proc.stderr.readline()
            if not line:
                break
            seen.append(line.strip())
            m = LISTENING.search(line)
            if m:
                return m.group(1)
        raise AssertionError("chromium did not start its DevTools endpoint: %r" % seen[-5:])

    @staticmethod
    def _page_url(port):
        with urllib.request.urlopen("http://127.0.0.1:%s/json/list" % port, timeout=10) as r:
            targets = json.load(r)
        return next(t["webSocketDebuggerUrl"] for t in targets if t["type"] == "page")

    def close(self):
        if getattr(self, "ws", None):
            self.ws.close()
        if self.proc.poll() is None:
            self.proc.kill()
        self.proc.wait()
        self.proc.stderr.close()
        shutil.rmtree(self.profile, ignore_errors=True)

    def _note(self, msg):
        method, p = msg.get("method"), msg.get("params", {})
        if method == "Runtime.consoleAPICalled" and p["type"] in ("error", "assert"):
            self.errors.append("console.%s: %s" % (p["type"], " ".join(
                str(a.get("value", a.get("description"))) for a in p["args"])))
        elif method == "Runtime.exceptionThrown":
            d = p["exceptionDetails"]
            self.errors.append("exception: %s" % d.get("exception", {}).get("description", d["text"]))
        elif method == "Log.entryAdded" and p["entry"]["level"] == "error":
            e = p["entry"]
            self.errors.append("log (%s): %s %s" % (e["source"], e["text"], e.get("url", "")))
        self.events.append(msg)

    def call(self, method, **params):
        self.next_id += 1
        mine = self.next_id
        self.ws.send(json.dumps({"id": mine, "method": method, "params": params}))
        while True:
            msg = json.loads(self.ws.recv())
            if msg.get("id") == mine:
                if "error" in msg:
                    raise ProtocolError("%s: %s" % (method, msg["error"]))
                return msg["result"]
            self._note(msg)

    def evaluate(self, expression):
        """The value of a JavaScript expression (awaited if a promise)."""
        r = self.call("Runtime.evaluate", expression=expression, awaitPromise=True,
                      returnByValue=True)
        if "exceptionDetails" in r:
            d = r["exceptionDetails"]
            raise AssertionError("%s: %s" % (expression[:80], d.get("exception", {}).get(
                "description", d["text"])))
        return r["result"].get("value")

    def wait_for(self, expression, timeout=10.0, what=None):
        """Polls until expression is truthy; returns its value."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            v = self.evaluate(expression)
            if v:
                return v
            time.sleep(0.05)
        raise AssertionError("timed out waiting for %s" % (what or expression))

    def navigate(self, url):
        self.call("Page.navigate", url=url)

    def viewport(self, width, height, mobile=False):
        self.call("Emulation.setDeviceMetricsOverride", width=width, height=height,
                  deviceScaleFactor=1, mobile=mobile)

    def type_into(self, element_id, text):
        """Focuses the control, selects what it holds and types text over it,
        as the keyboard would (input events included)."""
        self.evaluate("(() => { const e = document.getElementById(%s); e.scrollIntoView();"
                      " e.focus(); e.select(); })()" % json.dumps(element_id))
        self.call("Input.insertText", text=text)

    def choose_file(self, selector, path):
        """Picks path in the file input, as the file dialog would."""
        root = self.call("DOM.getDocument")["root"]["nodeId"]
        node = self.call("DOM.querySelector", nodeId=root, selector=selector)["nodeId"]
        self.call("DOM.setFileInputFiles", files=[os.path.abspath(path)], nodeId=node)

    def click(self, selector):
        """A real mouse click at the middle of the element."""
        box = self.evaluate("(() => { const e = document.querySelector(%s);"
                            " e.scrollIntoView({block: 'center'}); const r = e.getBoundingClientRect();"
                            " return [r.x + r.width / 2, r.y + r.height / 2]; })()"
                            % json.dumps(selector))
        for kind in ("mousePressed", "mouseReleased"):
            self.call("Input.dispatchMouseEvent", type=kind, x=box[0], y=box[1], button="left",
                      clickCount=1)

    def key(self, key, code, keycode, shift=False):
        for kind in ("rawKeyDown", "keyUp"):
            self.call("Input.dispatchKeyEvent", type=kind, key=key, code=code,
                      windowsVirtualKeyCode=keycode, modifiers=8 if shift else 0)

    def screenshot(self, path, full_page=True):
        shot = self.call("Page.captureScreenshot", format="png", captureBeyondViewport=full_page)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "wb") as f:
            f.write(base64.b64decode(shot["data"]))
