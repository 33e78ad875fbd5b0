"""Every route answers with the right status, content type and body."""

import os
import re
import subprocess
import time

from harness import request

JSON = {"Content-Type": "application/json"}
LOG_LINE = re.compile(r"^ts=\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z method=(\S+) path=(\S+) "
                      r"status=(\d+) bytes=(\d+) us=(\d+) peer=(\S+) end=(\w+)$")


def example(ctx):
    with open(os.path.join(ctx.data_dir, "alpha3.json"), "rb") as f:
        return f.read()


def test_healthz(ctx):
    r = request(ctx.shared().port, "GET", "/healthz")
    assert r.status == 200 and r.is_json(), (r.status, r.header("Content-Type"))
    ctx.schemas.validate("health.json", r.json())


def test_version(ctx):
    r = request(ctx.shared().port, "GET", "/v1/version")
    assert r.status == 200 and r.is_json(), (r.status, r.header("Content-Type"))
    ctx.schemas.validate("version.json", r.json())


def test_analyze(ctx):
    r = request(ctx.shared().port, "POST", "/v1/analyze", example(ctx), JSON)
    assert r.status == 200 and r.is_json(), (r.status, r.body[:300])
    ctx.schemas.validate("analyze-response.json", r.json())


def test_every_example_on_every_route(ctx):
    """Every example vehicle of the tests and of `aerod check`'s tests, sent
    to analyze, validate and check, gets a reply of the route's schema
    (request() checks each one): a body with no fins too, whose Barrowman
    terms are its nose's alone and whose check fails."""
    port = ctx.shared().port
    folders = (ctx.data_dir, os.path.join(ctx.source_dir, "tests", "check", "data"))
    answered = 0
    for folder in folders:
        for name in sorted(os.listdir(folder)):
            if not name.endswith(".json"):
                continue
            with open(os.path.join(folder, name), "rb") as f:
                body = f.read()
            for route in ("/v1/analyze", "/v1/validate", "/v1/check"):
                try:
                    r = request(port, "POST", route, body, JSON)
                except AssertionError as e:
                    raise AssertionError("%s to %s: %s" % (name, route, e))
                answered += r.status == 200
                if name == "no_fins.json" and r.status == 200:
                    doc = r.json()
                    if route == "/v1/analyze":
                        assert [c["name"] for c in doc["barrowman"]["components"]] == ["nose"], doc
                    elif route == "/v1/check":
                        assert doc["verdict"] == "fail", doc["verdict"]
    assert answered >= 60, answered


def test_analyze_same_as_cli(ctx):
    """`aerod analyze FILE` prints the body of POST /v1/analyze, byte for byte
    (and a newline)."""
    r = request(ctx.shared().port, "POST", "/v1/analyze", example(ctx), JSON)
    cli = subprocess.run([ctx.binary, "analyze", os.path.join(ctx.data_dir, "alpha3.json")],
                         capture_output=True, timeout=20)
    assert r.status == 200 and cli.returncode == 0, (r.status, cli.returncode)
    assert cli.stdout == r.body + b"\n", (len(cli.stdout), len(r.body))


def test_validate(ctx):
    r = request(ctx.shared().port, "POST", "/v1/validate", example(ctx), JSON)
    assert r.status == 200 and r.is_json(), (r.status, r.body[:300])
    ctx.schemas.validate("validate-response.json", r.json())


def test_media_type_parameters(ctx):
    """Content-Type parameters and case are accepted."""
    for ctype in ("application/json; charset=utf-8", "Application/JSON", "application/json ;x=y"):
        r = request(ctx.shared().port, "POST", "/v1/validate", example(ctx),
                    {"Content-Type": ctype})
        assert r.status == 200, (ctype, r.status, r.body[:200])


def test_openapi(ctx):
    """GET /openapi.yaml serves the source tree's file byte for byte."""
    with open(os.path.join(ctx.source_dir, "openapi.yaml"), "rb") as f:
        want = f.read()
    r = request(ctx.shared().port, "GET", "/openapi.yaml")
    assert r.status == 200, r.status
    assert r.header("Content-Type") == "application/yaml", r.header("Content-Type")
    assert r.body == want, "served openapi.yaml differs from the source tree's"


def test_schemas(ctx):
    """Each schemas/NAME.json is served at /v1/schemas/NAME, byte for byte."""
    names = sorted(ctx.schemas.docs)
    assert names, "no schemas in " + ctx.schemas.dir
    for name in names:
        with open(os.path.join(ctx.schemas.dir, name), "rb") as f:
            want = f.read()
        r = request(ctx.shared().port, "GET", "/v1/schemas/" + name[:-len(".json")])
        assert r.status == 200 and r.is_json(), (name, r.status)
        assert r.body == want, name + " differs from the source tree's"


def test_unknown_schema(ctx):
    for path in ("/v1/schemas/nope", "/v1/schemas/", "/v1/schemas/error.json",
                 "/v1/schemas/../openapi"):
        ctx.check_error(request(ctx.shared().port, "GET", path), 404, "not_found", "")


def test_head(ctx):
    """HEAD is GET without a body."""
    r = request(ctx.shared().port, "HEAD", "/healthz")
    assert r.status == 200 and r.body == b"", (r.status, r.body)
    assert r.header("Content-Length") == "15", r.header("Content-Length")


def test_query_ignored(ctx):
    r = request(ctx.shared().port, "GET", "/healthz?verbose=1")
    assert r.status == 200, r.status


def test_log_lines(ctx):
    """One logfmt line per request, with the fields a log pipeline needs."""
    d = ctx.shared()
    request(d.port, "GET", "/v1/version?marker=log-test")
    request(d.port, "POST", "/v1/analyze", b"{", JSON)
    deadline = time.monotonic() + 2
    while time.monotonic() < deadline:
        lines = [LOG_LINE.match(l) for l in d.request_lines()]
        ok = [m.groups() for m in lines if m]
        if any(g[1] == "/v1/version" and g[2] == "200" for g in ok) and \
           any(g[1] == "/v1/analyze" and g[2] == "400" for g in ok):
            break
        time.sleep(0.05)
    bad = [l for l in d.request_lines() if not LOG_LINE.match(l)]
    assert not bad, "malformed log lines: %r" % bad[:3]
    assert any(g[0] == "POST" and g[1] == "/v1/analyze" and g[2] == "400" and int(g[3]) > 0
               and g[5] == "127.0.0.1" and g[6] == "ok" for g in ok), ok[-5:]


def test_log_escapes_path(ctx):
    """A decoded path with a newline or quote cannot forge a log line."""
    d = ctx.shared()
    request(d.port, "GET", "/x%0Ats=forged%22%20method=GET")
    line = d.wait_line(lambda l: "forged" in l, 2)
    assert line is not None and 'path="/x\\x0ats=forged\\" method=GET"' in line, line
    assert not any(l.startswith("ts=forged") for l in d.lines)


def tests(ctx):
    return [(f.__name__, f) for f in (
        test_healthz, test_version, test_analyze, test_every_example_on_every_route,
        test_analyze_same_as_cli, test_validate,
        test_media_type_parameters,
        test_openapi, test_schemas, test_unknown_schema, test_head, test_query_ignored,
        test_log_lines, test_log_escapes_path)]
