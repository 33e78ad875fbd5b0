"""Deadlines on the whole of a request (server/src/http/http_guard.c): a
client that trickles its headers or body a byte at a time, each byte well
inside the idle timeout, is still closed at --header-timeout or
--body-timeout; near --connection-limit the connections still sending
headers are shed so a normal client gets in."""

import time

from harness import Daemon, connect, read_reply, request, wait_closed

TRICKLE_S = 0.4  # well inside the 3 s idle timeout: only a total deadline stops it


def trickle_until_closed(s, data, limit_s):
    """Sends data a byte every TRICKLE_S until the daemon closes s; the
    seconds that took (AssertionError past limit_s)."""
    start = time.monotonic()
    for i in range(len(data) * 100):
        if time.monotonic() - start > limit_s:
            raise AssertionError("still open after %.1f s" % limit_s)
        try:
            s.sendall(data[i % len(data):i % len(data) + 1])
        except OSError:
            return time.monotonic() - start
        time.sleep(TRICKLE_S)
        s.settimeout(0.01)
        try:
            if s.recv(65536) == b"":
                return time.monotonic() - start
        except (TimeoutError, OSError):
            pass
    raise AssertionError("trickled everything without being closed")


def test_header_deadline(ctx):
    d = Daemon(ctx.binary, ["--connection-timeout", "3", "--header-timeout", "2"])
    try:
        with connect(d.port) as s:
            took = trickle_until_closed(s, b"GET /healthz HTTP/1.1\r\nX-Slow: " + b"a" * 200, 6)
        assert 1.5 <= took <= 3.5, took
        assert request(d.port, "GET", "/healthz").status == 200
    finally:
        d.kill()


def test_body_deadline(ctx):
    d = Daemon(ctx.binary, ["--connection-timeout", "3", "--body-timeout", "2"])
    try:
        with connect(d.port) as s:
            s.sendall(b"POST /v1/validate HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                      b"Content-Length: 100000\r\n\r\n")
            took = trickle_until_closed(s, b'{"vehicle": ' + b" " * 1000, 6)
        assert 1.5 <= took <= 3.5, took
    finally:
        d.kill()


def test_keep_alive_then_deadline(ctx):
    """A kept-alive connection gets a new header deadline after each reply."""
    d = Daemon(ctx.binary, ["--connection-timeout", "3", "--header-timeout", "2"])
    try:
        with connect(d.port) as s:
            for _ in range(3):
                s.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n")
                r = read_reply(s, "GET", "/healthz")
                assert r is not None and r.status == 200
                time.sleep(1.2)  # three of these outlast one deadline: each reply restarts it
            # 2 s after the last reply, 1.2 s of which have passed
            assert wait_closed(s, 4) <= 1.5
    finally:
        d.kill()


def test_shedding(ctx):
    """At 90 % of --connection-limit the connections that have sent headers
    for over a second are closed, oldest first, and a normal request passes."""
    d = Daemon(ctx.binary, ["--connection-limit", "20", "--per-ip-limit", "0",
                            "--connection-timeout", "30", "--threads", "2"])
    held = []
    try:
        for _ in range(20):
            s = connect(d.port)
            s.sendall(b"GET /healthz HTTP/1.1\r\n")
            held.append(s)
        time.sleep(1.6)
        r = request(d.port, "GET", "/healthz")
        assert r.status == 200, r.status
        closed = 0
        for s in held:
            try:
                closed += wait_closed(s, 0.1) >= 0
            except AssertionError:
                pass
        assert closed >= 2, "no trickling connection was shed (%d closed)" % closed
    finally:
        for s in held:
            s.close()
        d.kill()


def tests(ctx):
    return [(name, fn) for name, fn in globals().items() if name.startswith("test_")]
