"""SIGTERM/SIGINT: stop accepting, finish what is in flight, exit 0.
SIGHUP: logged and ignored, nothing cut."""

import os
import signal
import socket
import time

from harness import Daemon, connect, read_reply

DRAINING = "aerod: SIGTERM: draining 1 requests"


def half_sent(ctx, d):
    """A connection holding an analyze request with half its body sent, and
    the other half to send."""
    with open(os.path.join(ctx.data_dir, "alpha3.json"), "rb") as f:
        body = f.read()
    s = connect(d.port)
    s.sendall(b"POST /v1/analyze HTTP/1.1\r\nHost: 127.0.0.1\r\n"
              b"Content-Type: application/json\r\nContent-Length: %d\r\n\r\n" % len(body))
    s.sendall(body[:len(body) // 2])
    return s, body[len(body) // 2:]


def test_sigterm_drains_slow_request(ctx):
    """Half a body is in when SIGTERM arrives: the request still gets its
    whole answer, new connections are refused, and the exit status is 0."""
    d = Daemon(ctx.binary, [])
    try:
        s, rest = half_sent(ctx, d)
        with s:
            time.sleep(0.3)
            d.proc.send_signal(signal.SIGTERM)
            assert d.wait_line(lambda l: l == DRAINING, 3), d.lines[-3:]
            try:
                socket.create_connection(("127.0.0.1", d.port), timeout=1).close()
                raise AssertionError("a new connection was accepted while draining")
            except ConnectionRefusedError:
                pass
            s.sendall(rest)
            r = read_reply(s, "POST", "/v1/analyze")
        assert r is not None and r.status == 200, r and (r.status, r.body[:200])
        assert r.header("Connection") == "close", dict(r.headers)
        ctx.schemas.validate("analyze-response.json", r.json())
        assert d.proc.wait(5) == 0, d.proc.returncode
        assert d.wait_line(lambda l: l == "aerod: stopped", 1), d.lines[-3:]
    finally:
        d.kill()


def test_sigint_idle(ctx):
    d = Daemon(ctx.binary, ["--quiet"])
    try:
        assert d.stop(signal.SIGINT, 3) == 0
    finally:
        d.kill()


def test_drain_is_bounded(ctx):
    """A client that never finishes cannot hold the shutdown past the timeout."""
    d = Daemon(ctx.binary, ["--quiet", "--connection-timeout", "1"])
    try:
        s = connect(d.port)
        with s:
            s.sendall(b"POST /v1/analyze HTTP/1.1\r\nHost: x\r\n"
                      b"Content-Type: application/json\r\nContent-Length: 100\r\n\r\n{")
            time.sleep(0.2)
            start = time.monotonic()
            assert d.stop(signal.SIGTERM, 4) == 0
            took = time.monotonic() - start
        assert took < 3, "shutdown took %.1f s" % took
    finally:
        d.kill()


def test_second_signal_stops_at_once(ctx):
    d = Daemon(ctx.binary, ["--quiet", "--connection-timeout", "30"])
    try:
        s = connect(d.port)
        with s:
            s.sendall(b"POST /v1/analyze HTTP/1.1\r\nHost: x\r\n"
                      b"Content-Type: application/json\r\nContent-Length: 100\r\n\r\n{")
            time.sleep(0.2)
            d.proc.send_signal(signal.SIGTERM)
            time.sleep(0.2)
            start = time.monotonic()
            assert d.stop(signal.SIGINT, 3) == 0
            took = time.monotonic() - start
        assert took < 1, "the second signal took %.1f s" % took
    finally:
        d.kill()


def test_sighup_ignored(ctx):
    """SIGHUP (a closed terminal, a log rotator) neither stops the daemon nor
    cuts a request in flight; it says so in the log."""
    d = Daemon(ctx.binary, [])
    try:
        s, rest = half_sent(ctx, d)
        with s:
            time.sleep(0.2)
            d.proc.send_signal(signal.SIGHUP)
            assert d.wait_line(lambda l: "SIGHUP ignored" in l, 3), d.lines[-3:]
            s.sendall(rest)
            r = read_reply(s, "POST", "/v1/analyze")
        assert r is not None and r.status == 200, r and (r.status, r.body[:200])
        assert r.header("Connection") != "close", dict(r.headers)
        assert d.proc.poll() is None, "the daemon stopped on SIGHUP"
        assert d.stop() == 0
    finally:
        d.kill()


def tests(ctx):
    return [(f.__name__, f) for f in (
        test_sigterm_drains_slow_request, test_sigint_idle, test_drain_is_bounded,
        test_second_signal_stops_at_once, test_sighup_ignored)]
