"""Shared pieces of the daemon tests: a real `aerod serve` on 127.0.0.1, raw
HTTP exchanges, and validation of replies against schemas/."""

import gzip
import http.client
import io
import json
import os
import re
import signal
import socket
import subprocess
import threading
import time

import jsonschema

LISTENING = re.compile(r"^aerod: listening on 127\.0\.0\.1:(\d+)$")
START_TIMEOUT = 5.0
IO_TIMEOUT = 5.0

# Every daemon started, so the runner can kill them all on any failure path.
_DAEMONS = []
# Set by the runner: every JSON reply read through request()/read_reply() is
# validated against its schema.
_SCHEMAS = None
ROUTE_SCHEMAS = {"/v1/analyze": "analyze-response.json",
                 "/v1/validate": "validate-response.json", "/v1/check": "check-response.json",
                 "/v1/version": "version.json", "/healthz": "health.json", "/readyz": "ready.json",
                 "/v1/import": "request.json", "/v1/render": "render-response.json",
                 "/example.json": "request.json"}


def use_schemas(schemas):
    global _SCHEMAS
    _SCHEMAS = schemas


class Daemon:
    """`aerod serve --port 0 ARGS`; stderr is drained by a thread (a full
    pipe would block the daemon's log writes)."""

    def __init__(self, binary, args=(), env=None, port_flag=True):
        argv = [binary, "serve"] + (["--port", "0"] if port_flag else []) + list(args)
        full_env = dict(os.environ)
        for key in list(full_env):
            if key.startswith("AEROD_"):
                del full_env[key]
        full_env.update(env or {})
        self.lines = []
        self.eof = False
        self._cond = threading.Condition()
        self.proc = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                     stderr=subprocess.PIPE, env=full_env)
        _DAEMONS.append(self)
        threading.Thread(target=self._drain, daemon=True).start()
        line = self.wait_line(LISTENING.match, START_TIMEOUT)
        if line is None:
            self.kill()
            raise AssertionError("daemon did not print its listening line; stderr: %r"
                                 % self.lines[-5:])
        self.port = int(LISTENING.match(line).group(1))

    def _drain(self):
        for raw in self.proc.stderr:
            with self._cond:
                self.lines.append(raw.decode("utf-8", "replace").rstrip("\n"))
                self._cond.notify_all()
        with self._cond:
            self.eof = True
            self._cond.notify_all()

    def wait_line(self, predicate, timeout, start=0):
        """The first stderr line from index start on that satisfies predicate."""
        deadline = time.monotonic() + timeout
        with self._cond:
            while True:
                for line in self.lines[start:]:
                    if predicate(line):
                        return line
                left = deadline - time.monotonic()
                if left <= 0 or self.eof:
                    return None
                self._cond.wait(min(left, 0.1))

    def request_lines(self):
        with self._cond:
            return [l for l in self.lines if l.startswith("ts=") and " method=" in l]

    def stop(self, sig=signal.SIGTERM, timeout=10.0):
        """Signals the daemon and returns its exit status."""
        self.proc.send_signal(sig)
        try:
            return self.proc.wait(timeout)
        finally:
            self.kill()

    def kill(self):
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()
        if self in _DAEMONS:
            _DAEMONS.remove(self)


def kill_all():
    for d in list(_DAEMONS):
        d.kill()


def run_aerod(binary, args, env=None, timeout=5.0):
    """Runs `aerod serve ARGS` to completion: (exit status, stdout, stderr)."""
    full_env = {k: v for k, v in os.environ.items() if not k.startswith("AEROD_")}
    full_env.update(env or {})
    p = subprocess.run([binary, "serve"] + list(args), env=full_env, capture_output=True,
                       timeout=timeout, stdin=subprocess.DEVNULL)
    return p.returncode, p.stdout.decode(), p.stderr.decode()


class Reply:
    def __init__(self, status, headers, body):
        self.status = status
        self.headers = headers  # http.client.HTTPMessage
        self.body = body

    def header(self, name):
        return self.headers.get(name)

    def json(self):
        return json.loads(self.body.decode("utf-8"))

    def is_json(self):
        ctype = (self.headers.get("Content-Type") or "").split(";")[0].strip().lower()
        return ctype == "application/json"


def request(port, method, path, body=None, headers=None):
    """One request on a fresh connection, via http.client; a gzip'ed body
    is unpacked (its size on the wire kept as .wire_length)."""
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=IO_TIMEOUT)
    try:
        conn.request(method, path, body=body, headers=headers or {})
        resp = conn.getresponse()
        data = resp.read()
        wire = len(data)
        if resp.headers.get("Content-Encoding") == "gzip":
            data = gzip.decompress(data)
        reply = Reply(resp.status, resp.headers, data)
        reply.wire_length = wire
        return checked(path, reply)
    finally:
        conn.close()


def checked(path, reply):
    """reply, once its JSON body (if any) has matched the schema for path."""
    if _SCHEMAS is not None and reply.is_json() and reply.body:
        _SCHEMAS.validate_reply(path, reply)
    return reply


def only_reply(data, path):
    """The one reply in data, the bytes a connection carried until it closed
    (after any 100 Continue): there must be nothing else, as a second
    status line would show."""
    interim = b"HTTP/1.1 100 Continue\r\n\r\n"
    if data.startswith(interim):
        data = data[len(interim):]
    head, _, rest = data.partition(b"\r\n\r\n")
    lines = head.decode("latin-1").split("\r\n")
    headers = http.client.parse_headers(io.BytesIO("\r\n".join(lines[1:] + ["", ""]).encode()))
    n = int(headers["Content-Length"])
    assert rest[n:] == b"", "bytes after the reply: %r" % rest[n:n + 200]
    return checked(path, Reply(int(lines[0].split(" ")[1]), headers, rest[:n]))


def connect(port, timeout=IO_TIMEOUT):
    s = socket.create_connection(("127.0.0.1", port), timeout=timeout)
    s.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
    return s


def read_reply(sock, method, path):
    """The reply on sock to METHOD PATH, or None when the server closed it
    without one."""
    resp = http.client.HTTPResponse(sock, method=method)
    try:
        resp.begin()
    except (http.client.RemoteDisconnected, ConnectionResetError):
        return None
    return checked(path, Reply(resp.status, resp.headers, resp.read()))


def wait_closed(sock, timeout):
    """Seconds until the peer closed sock (reading and dropping any bytes);
    raises AssertionError if it stays open longer than timeout."""
    start = time.monotonic()
    sock.settimeout(0.2)
    while time.monotonic() - start < timeout:
        try:
            if not sock.recv(65536):
                return time.monotonic() - start
        except socket.timeout:
            continue
        except ConnectionResetError:
            return time.monotonic() - start
    raise AssertionError("connection still open after %.1f s" % timeout)


class Schemas:
    """The JSON Schemas of schemas/: a missing or invalid file is a failure,
    never a skip."""

    def __init__(self, source_dir):
        self.dir = os.path.join(source_dir, "schemas")
        self.store = {}
        self.docs = {}
        if os.path.isdir(self.dir):
            for name in sorted(os.listdir(self.dir)):
                if name.endswith(".json"):
                    path = os.path.join(self.dir, name)
                    with open(path, encoding="utf-8") as f:
                        doc = json.load(f)
                    uri = "file://" + os.path.abspath(path)
                    self.docs[name] = (doc, uri)
                    self.store[uri] = doc
                    if isinstance(doc, dict) and "$id" in doc:
                        self.store[doc["$id"]] = doc

    def validate_reply(self, path, reply):
        try:
            doc = reply.json()
        except ValueError as e:
            raise AssertionError("%s: the JSON reply does not parse: %s" % (path, e))
        path = path.split("?")[0]
        if reply.status >= 400:
            self.validate("error.json", doc)
        elif path.startswith("/v1/schemas/"):
            jsonschema.Draft202012Validator.check_schema(doc)
        elif path in ROUTE_SCHEMAS:
            self.validate(ROUTE_SCHEMAS[path], doc)
        else:
            raise AssertionError("no schema for a %d JSON reply to %s" % (reply.status, path))

    def validate(self, name, instance):
        if name not in self.docs:
            raise AssertionError("schema %s missing from %s" % (name, self.dir))
        doc, uri = self.docs[name]
        jsonschema.Draft202012Validator.check_schema(doc)
        resolver = jsonschema.RefResolver(doc.get("$id", uri), doc, store=self.store)
        errors = sorted(jsonschema.Draft202012Validator(doc, resolver=resolver)
                        .iter_errors(instance), key=lambda e: list(e.path))
        if errors:
            e = errors[0]
            raise AssertionError("reply does not match %s at /%s: %s"
                                 % (name, "/".join(map(str, e.path)), e.message))


def check_error(schemas, reply, status, code, pointer=None):
    """reply is a JSON error document with this status, code (and pointer)."""
    assert reply is not None, "connection closed without a reply (wanted %d %s)" % (status, code)
    assert reply.status == status, "status %d, wanted %d; body %r" % (reply.status, status,
                                                                      reply.body[:300])
    assert reply.is_json(), "Content-Type %r" % reply.header("Content-Type")
    doc = reply.json()
    schemas.validate("error.json", doc)
    got = doc["error"]
    assert got["code"] == code, "code %r, wanted %r (%s)" % (got["code"], code, got)
    if pointer is not None:
        assert got["pointer"] == pointer, "pointer %r, wanted %r (%s)" % (got["pointer"],
                                                                          pointer, got)
    return doc

