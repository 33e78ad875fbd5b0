"""Transport rules: error statuses, keep-alive, CORS, connection limits."""

import http.client
import json
import os
import threading
import time

from harness import Daemon, Reply, checked, connect, only_reply, read_reply, request, wait_closed

JSON = {"Content-Type": "application/json"}
MAX_BODY = 262144  # the default of --max-body
ALLOWED = "https://allowed.example"  # in the shared daemon's --cors-origin


def example(ctx):
    with open(os.path.join(ctx.data_dir, "alpha3.json"), "rb") as f:
        return f.read()


def head(method, path, headers):
    lines = ["%s %s HTTP/1.1" % (method, path), "Host: 127.0.0.1"]
    lines += ["%s: %s" % kv for kv in headers]
    return ("\r\n".join(lines) + "\r\n\r\n").encode()


def chunked(data, size=16384):
    out = b""
    for i in range(0, len(data), size):
        piece = data[i:i + size]
        out += b"%x\r\n" % len(piece) + piece + b"\r\n"
    return out + b"0\r\n\r\n"


def test_413_content_length(ctx):
    """Rejected on the headers alone: the reply comes before any body byte."""
    s = connect(ctx.shared().port, timeout=2)
    with s:
        s.sendall(head("POST", "/v1/analyze", [("Content-Type", "application/json"),
                                               ("Content-Length", str(MAX_BODY + 1))]))
        r = read_reply(s, "POST", "/v1/analyze")
    ctx.check_error(r, 413, "body_too_large", "")


def test_413_chunked(ctx):
    s = connect(ctx.shared().port)
    with s:
        s.sendall(head("POST", "/v1/analyze", [("Content-Type", "application/json"),
                                               ("Transfer-Encoding", "chunked")]))
        s.sendall(chunked(b" " * (MAX_BODY + 40000)))
        r = read_reply(s, "POST", "/v1/analyze")
    ctx.check_error(r, 413, "body_too_large", "")


def test_chunked_request_ok(ctx):
    s = connect(ctx.shared().port)
    with s:
        s.sendall(head("POST", "/v1/analyze", [("Content-Type", "application/json"),
                                               ("Transfer-Encoding", "chunked")]))
        s.sendall(chunked(example(ctx), size=100))
        r = read_reply(s, "POST", "/v1/analyze")
    assert r is not None and r.status == 200, r and (r.status, r.body[:200])
    ctx.schemas.validate("analyze-response.json", r.json())


def test_expect_100_continue(ctx):
    """A client that waits for 100 Continue gets it, then the answer; an
    oversized one gets 413 instead of 100."""
    body = example(ctx)
    s = connect(ctx.shared().port)
    with s:
        s.sendall(head("POST", "/v1/analyze", [("Content-Type", "application/json"),
                                               ("Content-Length", str(len(body))),
                                               ("Expect", "100-continue")]))
        interim = s.recv(4096)
        assert interim.startswith(b"HTTP/1.1 100 "), interim
        s.sendall(body)
        r = read_reply(s, "POST", "/v1/analyze")
    assert r is not None and r.status == 200, r and r.status
    s = connect(ctx.shared().port, timeout=2)
    with s:
        s.sendall(head("POST", "/v1/analyze", [("Content-Type", "application/json"),
                                               ("Content-Length", str(MAX_BODY + 1)),
                                               ("Expect", "100-continue")]))
        ctx.check_error(read_reply(s, "POST", "/v1/analyze"), 413, "body_too_large", "")


def stream_until_reply(sock, piece, most):
    """Sends piece over and over, as a client that also reads does (curl
    stops sending on an error reply), until a reply starts or most bytes
    went out; returns (bytes sent, everything read until the daemon closed)."""
    sent, got = 0, b""
    sock.setblocking(False)
    while sent < most and b"\r\n\r\n" not in got.replace(b"HTTP/1.1 100 Continue\r\n\r\n", b""):
        try:
            got += sock.recv(65536)
        except BlockingIOError:
            pass
        try:
            sent += sock.send(piece)
        except BlockingIOError:
            time.sleep(0.001)
        except BrokenPipeError:  # the daemon stopped reading: its reply is in
            break
    sock.setblocking(True)
    sock.settimeout(3)
    while True:
        more = sock.recv(65536)
        if not more:
            return sent, got
        got += more


def test_chunked_far_over_limit_413(ctx):
    """A chunked body that never ends, with or without Expect: 100-continue,
    or announced as a chunk of 2^64 - 1 bytes: one 413 as soon as the body
    crosses the limit, then an end of stream; with the CORS headers, so a
    page of an allowed origin reads it."""
    for expect, first in ((False, b""), (True, b""), (False, b"ffffffffffffffff\r\n")):
        s = connect(ctx.shared().port)
        with s:
            fields = [("Content-Type", "application/json"), ("Transfer-Encoding", "chunked"),
                      ("Origin", ALLOWED)]
            s.sendall(head("POST", "/v1/analyze", fields + [("Expect", "100-continue")] * expect))
            if expect:
                assert s.recv(4096).startswith(b"HTTP/1.1 100 ")
            s.sendall(first)
            piece = b" " * 16384 if first else chunked(b" " * 16384)[:-5]
            sent, got = stream_until_reply(s, piece, 256 * MAX_BODY)
        # The reply must come while the body is still being sent; what the
        # kernel's buffers hold on loopback (up to tcp_rmem's 32 MB) counts as sent.
        assert sent < 256 * MAX_BODY, "no 413 within %d bytes" % sent
        reply = only_reply(got, "/v1/analyze")
        ctx.check_error(reply, 413, "body_too_large", "")
        assert reply.header("Access-Control-Allow-Origin") == ALLOWED, reply.headers
        assert reply.header("Vary") == "Origin", reply.headers
    assert request(ctx.shared().port, "GET", "/healthz").status == 200


def test_413_at_exact_limit(ctx):
    """The limit itself is accepted (then fails as JSON, not as size)."""
    r = request(ctx.shared().port, "POST", "/v1/analyze", b" " * MAX_BODY, JSON)
    ctx.check_error(r, 400, "invalid_json", "")


def test_gzip(ctx):
    """Content-Encoding: gzip when Accept-Encoding takes it (RFC 9110
    12.5.3): the same bytes once unpacked, a third of them on the wire; not
    for a small reply, q=0 or identity; Vary names Accept-Encoding."""
    port, body = ctx.shared().port, example(ctx)
    plain = request(port, "POST", "/v1/analyze", body, JSON)
    assert plain.header("Content-Encoding") is None
    for ae in ("gzip", "deflate, gzip;q=0.5, br", "x-gzip", "*", "GZIP"):
        r = request(port, "POST", "/v1/analyze", body, dict(JSON, **{"Accept-Encoding": ae}))
        assert r.header("Content-Encoding") == "gzip", (ae, r.header("Content-Encoding"))
        assert r.body == plain.body, ae
        assert r.wire_length < len(plain.body) / 2, (r.wire_length, len(plain.body))
        assert "Accept-Encoding" in r.header("Vary") and "Accept" in r.header("Vary").split(", ")
    for ae in ("gzip;q=0", "identity", "br", "gzip;q=0, *", "*;q=0"):
        r = request(port, "POST", "/v1/analyze", body, dict(JSON, **{"Accept-Encoding": ae}))
        assert r.header("Content-Encoding") is None, ae
        assert r.body == plain.body
    doc = json.loads(body)
    doc["conditions"]["mach"] = {"from": 0.1, "to": 2.0, "step": 0.05}  # a 39-row table
    csv = request(port, "POST", "/v1/analyze", json.dumps(doc),
                  dict(JSON, **{"Accept": "text/csv", "Accept-Encoding": "gzip"}))
    assert csv.header("Content-Encoding") == "gzip" and csv.body.startswith(b"mach,"), csv.body[:40]
    small = request(port, "GET", "/healthz", headers={"Accept-Encoding": "gzip"})
    assert small.header("Content-Encoding") is None
    assert "Accept-Encoding" not in (small.header("Vary") or ""), small.header("Vary")


def test_gzip_page_etag(ctx):
    """The page's gzip'ed form is another representation: another ETag,
    and each revalidates only itself."""
    port = ctx.shared().port
    plain = request(port, "GET", "/app.js")
    gz = request(port, "GET", "/app.js", headers={"Accept-Encoding": "gzip"})
    assert gz.header("Content-Encoding") == "gzip" and gz.body == plain.body
    assert gz.header("ETag") != plain.header("ETag"), gz.header("ETag")
    again = request(port, "GET", "/app.js", headers={"Accept-Encoding": "gzip",
                                                     "If-None-Match": gz.header("ETag")})
    assert again.status == 304, again.status
    assert "Accept-Encoding" in (again.header("Vary") or ""), "a 304 names what its 200 would"
    other = request(port, "GET", "/app.js", headers={"Accept-Encoding": "gzip",
                                                     "If-None-Match": plain.header("ETag")})
    assert other.status == 200 and other.body == plain.body


def test_415(ctx):
    port = ctx.shared().port
    body = example(ctx)
    for headers in ({"Content-Type": "text/plain"}, {"Content-Type": "application/jsonx"},
                    {"Content-Type": "application/x-www-form-urlencoded"}, {}):
        r = request(port, "POST", "/v1/analyze", body, headers)
        ctx.check_error(r, 415, "unsupported_media_type", "")


def test_405_allow(ctx):
    port = ctx.shared().port
    cases = [("GET", "/v1/analyze", "POST, OPTIONS"), ("PUT", "/v1/validate", "POST, OPTIONS"),
             ("DELETE", "/v1/analyze", "POST, OPTIONS"), ("POST", "/healthz", "GET, HEAD, OPTIONS"),
             ("PUT", "/v1/version", "GET, HEAD, OPTIONS"),
             ("POST", "/openapi.yaml", "GET, HEAD, OPTIONS"),
             ("PATCH", "/v1/schemas/error", "GET, HEAD, OPTIONS"),
             ("get", "/healthz", "GET, HEAD, OPTIONS")]
    for method, path, allow in cases:
        r = request(port, method, path, b"{}" if method != "GET" else None, JSON)
        ctx.check_error(r, 405, "method_not_allowed", "")
        assert r.header("Allow") == allow, (method, path, r.header("Allow"))


def test_404(ctx):
    port = ctx.shared().port
    for method, path in (("GET", "/nope"), ("POST", "/v1/analyze/"),
                         ("POST", "/V1/ANALYZE"), ("GET", "/healthz/"), ("GET", "/v2/version")):
        r = request(port, method, path, b"{}" if method == "POST" else None, JSON)
        ctx.check_error(r, 404, "not_found", "")


def test_400_transfer_encoding(ctx):
    port = ctx.shared().port
    for te in (["gzip"], ["chunked, gzip"], ["identity"], ["gzip, chunked"], ["chunked", "chunked"]):
        s = connect(port, timeout=2)
        with s:
            s.sendall(head("POST", "/v1/analyze", [("Content-Type", "application/json")] +
                           [("Transfer-Encoding", v) for v in te]) + b"2\r\n{}\r\n0\r\n\r\n")
            r = read_reply(s, "POST", "/v1/analyze")
        ctx.check_error(r, 400, "bad_transfer_encoding", "")


def test_keep_alive(ctx):
    """Many requests, successes and errors without a body, on one connection."""
    conn = http.client.HTTPConnection("127.0.0.1", ctx.shared().port, timeout=5)
    body = example(ctx)
    steps = [("GET", "/healthz", None, 200), ("POST", "/v1/analyze", body, 200),
             ("POST", "/v1/validate", body, 200), ("GET", "/v1/version", None, 200),
             ("GET", "/openapi.yaml", None, 200), ("HEAD", "/healthz", None, 200),
             ("POST", "/v1/analyze", b"{", 400), ("GET", "/nope", None, 404),
             ("PUT", "/healthz", None, 405), ("OPTIONS", "/v1/analyze", None, 204),
             ("GET", "/healthz", None, 200)]
    try:
        conn.connect()
        sock = conn.sock
        for i, (method, path, data, status) in enumerate(steps):
            conn.request(method, path, body=data, headers=JSON if data is not None else {})
            resp = conn.getresponse()
            checked(path, Reply(resp.status, resp.headers, resp.read()))
            assert resp.status == status, (i, method, path, resp.status)
            assert not resp.will_close, (i, method, path, "server closed the connection")
            assert conn.sock is sock, (i, method, path, "a new socket was opened")
    finally:
        conn.close()


def test_idle_keep_alive_times_out(ctx):
    s = connect(ctx.shared().port)
    with s:
        s.sendall(head("GET", "/healthz", []))
        assert read_reply(s, "GET", "/healthz").status == 200
        took = wait_closed(s, 4)
    assert 1.0 <= took, "closed after %.2f s, before the 2 s timeout" % took


def test_cors_preflight_allowed(ctx):
    r = request(ctx.shared().port, "OPTIONS", "/v1/analyze", headers={
        "Origin": ALLOWED, "Access-Control-Request-Method": "POST",
        "Access-Control-Request-Headers": "content-type"})
    assert r.status == 204 and r.body == b"", (r.status, r.body)
    assert r.header("Access-Control-Allow-Origin") == ALLOWED, dict(r.headers)
    assert "Origin" in (r.header("Vary") or ""), dict(r.headers)
    assert "POST" in (r.header("Access-Control-Allow-Methods") or ""), dict(r.headers)
    assert "content-type" in (r.header("Access-Control-Allow-Headers") or "").lower()
    assert int(r.header("Access-Control-Max-Age") or 0) > 0, dict(r.headers)


def test_cors_preflight_disallowed(ctx):
    r = request(ctx.shared().port, "OPTIONS", "/v1/analyze", headers={
        "Origin": "https://evil.example", "Access-Control-Request-Method": "POST"})
    assert r.status == 204, r.status
    assert r.header("Access-Control-Allow-Origin") is None, dict(r.headers)
    assert r.header("Access-Control-Allow-Methods") is None, dict(r.headers)
    assert "Origin" in (r.header("Vary") or ""), dict(r.headers)


def test_cors_simple_requests(ctx):
    port = ctx.shared().port
    body = example(ctx)
    r = request(port, "POST", "/v1/analyze", body, dict(JSON, Origin=ALLOWED))
    assert r.status == 200 and r.header("Access-Control-Allow-Origin") == ALLOWED
    r = request(port, "POST", "/v1/analyze", body, dict(JSON, Origin=ALLOWED + ".evil"))
    assert r.status == 200 and r.header("Access-Control-Allow-Origin") is None
    r = request(port, "GET", "/nope", headers={"Origin": ALLOWED})
    assert r.status == 404 and r.header("Access-Control-Allow-Origin") == ALLOWED


def test_cors_wildcard_and_default(ctx):
    d = Daemon(ctx.binary, ["--quiet", "--cors-origin", "*"])
    try:
        r = request(d.port, "GET", "/healthz", headers={"Origin": "https://any.example"})
        assert r.header("Access-Control-Allow-Origin") == "*", dict(r.headers)
    finally:
        d.kill()
    d = Daemon(ctx.binary, ["--quiet"])
    try:
        r = request(d.port, "GET", "/healthz", headers={"Origin": ALLOWED})
        assert r.header("Access-Control-Allow-Origin") is None and r.header("Vary") is None
    finally:
        d.kill()


def test_concurrent_clients(ctx):
    port = ctx.shared().port
    body = example(ctx)
    failures = []

    def client():
        conn = http.client.HTTPConnection("127.0.0.1", port, timeout=10)
        try:
            for _ in range(10):
                conn.request("POST", "/v1/analyze", body=body, headers=JSON)
                resp = conn.getresponse()
                checked("/v1/analyze", Reply(resp.status, resp.headers, resp.read()))
                if resp.status != 200:
                    failures.append(resp.status)
        except Exception as e:  # collected: the assertion below reports it
            failures.append(repr(e))
        finally:
            conn.close()

    threads = [threading.Thread(target=client) for _ in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(30)
    assert not failures, failures[:5]


def test_per_ip_limit(ctx):
    d = Daemon(ctx.binary, ["--quiet", "--per-ip-limit", "2"])
    try:
        held = [connect(d.port), connect(d.port)]
        for s in held:
            s.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\n")
        time.sleep(0.2)  # MHD has accepted both before the third
        third = connect(d.port)
        with third:
            try:
                third.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n")
            except (BrokenPipeError, ConnectionResetError):
                pass
            wait_closed(third, 2)
        for s in held:
            s.sendall(b"\r\n")
            assert read_reply(s, "GET", "/healthz").status == 200
            s.close()
    finally:
        d.kill()


def tests(ctx):
    return [(f.__name__, f) for f in (
        test_413_content_length, test_413_chunked, test_chunked_request_ok,
        test_expect_100_continue, test_chunked_far_over_limit_413,
        test_413_at_exact_limit, test_gzip, test_gzip_page_etag, test_415, test_405_allow, test_404, test_400_transfer_encoding,
        test_keep_alive, test_idle_keep_alive_times_out, test_cors_preflight_allowed,
        test_cors_preflight_disallowed, test_cors_simple_requests, test_cors_wildcard_and_default,
        test_concurrent_clients, test_per_ip_limit)]
