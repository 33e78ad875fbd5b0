"""`aerod serve` configuration: --help, bad values, environment variables."""

import os
import re
import socket
import time

from harness import Daemon, request, run_aerod

FLAGS = {
    "--bind": "AEROD_BIND", "--port": "AEROD_PORT", "--threads": "AEROD_THREADS",
    "--max-body": "AEROD_MAX_BODY", "--max-response": "AEROD_MAX_RESPONSE",
    "--max-mach-points": "AEROD_MAX_MACH_POINTS", "--max-alpha-points": "AEROD_MAX_ALPHA_POINTS",
    "--connection-timeout": "AEROD_CONNECTION_TIMEOUT",
    "--header-timeout": "AEROD_HEADER_TIMEOUT", "--body-timeout": "AEROD_BODY_TIMEOUT",
    "--max-import-body": "AEROD_MAX_IMPORT_BODY",
    "--connection-limit": "AEROD_CONNECTION_LIMIT", "--per-ip-limit": "AEROD_PER_IP_LIMIT",
    "--connection-memory": "AEROD_CONNECTION_MEMORY", "--cors-origin": "AEROD_CORS_ORIGIN",
    "--quiet": "AEROD_QUIET",
}
JSON = {"Content-Type": "application/json"}


def test_help(ctx):
    rc, out, err = run_aerod(ctx.binary, ["--help"])
    assert rc == 0 and err == "", (rc, err)
    for flag, env in FLAGS.items():
        m = re.search(r"^  %s\b.*\n\s+env %s, default (\S+)" % (re.escape(flag), env), out, re.M)
        assert m, "--help does not list %s with %s and its default" % (flag, env)
    for default in ("127.0.0.1", "8080", "262144", "10"):
        assert "default " + default in out, default
    assert "--help" in out


def test_help_lists_every_route(ctx):
    """Every path of openapi.yaml, with its methods, is in serve --help's Routes."""
    import yaml
    rc, out, _ = run_aerod(ctx.binary, ["--help"])
    routes = " ".join(out[out.index("Routes:"):].split())
    with open(os.path.join(ctx.source_dir, "openapi.yaml"), encoding="utf-8") as f:
        paths = yaml.safe_load(f)["paths"]
    for path, ops in paths.items():
        for method in ("get", "post"):
            if method in ops:
                assert "%s %s" % (method.upper(), path) in routes, (method, path, routes)


BAD = [
    (["--port", "70000"], {}), (["--port", "-1"], {}), (["--port", "abc"], {}), (["--port"], {}),
    (["--port="], {}), (["--threads", "0"], {}), (["--max-body", "0"], {}),
    (["--max-body", "1k"], {}), (["--max-body", "99999999999999999999999"], {}),
    (["--bind", "localhost"], {}), (["--bind", "1.2.3.4.5"], {}),
    (["--connection-timeout", "0"], {}), (["--max-mach-points", "0"], {}),
    (["--cors-origin", "https://a.example\x7f"], {}), (["--quiet=1"], {}),
    (["--frobnicate"], {}), (["positional"], {}), (["--threads", "4", "--connection-limit", "2"], {}),
    ([], {"AEROD_PORT": "99999"}), ([], {"AEROD_THREADS": "many"}),
    ([], {"AEROD_QUIET": "maybe"}), ([], {"AEROD_BIND": "::1::1"}),
]


def test_bad_values_exit_2(ctx):
    for args, env in BAD:
        rc, out, err = run_aerod(ctx.binary, ["--port", "0"] + args if not env else args, env)
        assert rc == 2, (args, env, rc, err)
        assert err.startswith("aerod serve: ") and "listening" not in err, (args, env, err)


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def test_env_port(ctx):
    port = free_port()
    d = Daemon(ctx.binary, ["--quiet"], env={"AEROD_PORT": str(port)}, port_flag=False)
    try:
        assert d.port == port, (d.port, port)
        assert request(port, "GET", "/healthz").status == 200
    finally:
        d.kill()


def test_flags_override_env(ctx):
    """A flag wins over its variable, even an invalid one."""
    env = {"AEROD_PORT": "not-a-port", "AEROD_MAX_BODY": "junk", "AEROD_QUIET": "0"}
    d = Daemon(ctx.binary, ["--max-body", "100", "--quiet"], env=env)
    try:
        ctx.check_error(request(d.port, "POST", "/v1/analyze", b" " * 101, JSON),
                        413, "body_too_large", "")
        time.sleep(0.2)
        assert d.request_lines() == [], d.request_lines()
    finally:
        d.kill()


def test_env_limits(ctx):
    env = {"AEROD_MAX_BODY": "4096", "AEROD_MAX_MACH_POINTS": "3", "AEROD_QUIET": "yes",
           "AEROD_CORS_ORIGIN": "https://a.example, https://b.example",
           "AEROD_CONNECTION_TIMEOUT": "5", "AEROD_THREADS": "1", "AEROD_BIND": "127.0.0.1"}
    d = Daemon(ctx.binary, [], env=env)
    try:
        with open(os.path.join(ctx.data_dir, "alpha3.json"), "rb") as f:
            body = f.read()  # a 5-point Mach range
        ctx.check_error(request(d.port, "POST", "/v1/analyze", body, JSON),
                        400, "too_many_points", "/conditions/mach")
        ctx.check_error(request(d.port, "POST", "/v1/analyze", b" " * 4097, JSON),
                        413, "body_too_large", "")
        for origin in ("https://a.example", "https://b.example"):
            r = request(d.port, "GET", "/healthz", headers={"Origin": origin})
            assert r.header("Access-Control-Allow-Origin") == origin, (origin, dict(r.headers))
        time.sleep(0.2)
        assert d.request_lines() == [], "AEROD_QUIET=yes still logs"
    finally:
        d.kill()


def test_port_in_use_exit_1(ctx):
    d = Daemon(ctx.binary, ["--quiet"])
    try:
        rc, _, err = run_aerod(ctx.binary, ["--port", str(d.port)])
        assert rc == 1 and "cannot listen on 127.0.0.1:%d" % d.port in err, (rc, err)
    finally:
        d.kill()


def tests(ctx):
    return [(f.__name__, f) for f in (
        test_help, test_help_lists_every_route, test_bad_values_exit_2, test_env_port,
        test_flags_override_env,
        test_env_limits, test_port_in_use_exit_1)]
