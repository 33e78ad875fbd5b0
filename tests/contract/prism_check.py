#!/usr/bin/python3
"""Prism (the pinned @stoplight/prism-cli) as a validating proxy in front of
a real aerod: every README curl example and every tests/data request on
every POST route goes through it, and no reply may carry a violation
(Prism's `sl-violations` header; a README example of a bad request may,
and should, break the request's schema, never the reply's). The negative control proves Prism does
validate: through a copy of openapi.yaml whose analyze summary requires a
field aerod never writes, the analyze reply must be flagged.

usage: prism_check.py AEROD REPO_ROOT PRISM
Prints one line per check and "N passed, M failed"; exits 1 on a failure."""

import json
import pathlib
import re
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request

import yaml

AEROD, ROOT, PRISM = sys.argv[1], pathlib.Path(sys.argv[2]), sys.argv[3]
EXAMPLE = re.compile(r"<!-- example: status=(\d+) -->\s*```sh\n(.*?)\n```", re.S)
START_SECONDS = 60
ROUTES = ("/v1/analyze", "/v1/analyze?include=summary,at_mach&min_severity=info",
          "/v1/validate", "/v1/check", "/v1/render")
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent))
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "daemon"))
from harness import Daemon  # noqa: E402
from tally import check as tally_check, finish  # noqa: E402


def check(what, ok, detail=""):
    tally_check(what, ok, detail, show_passes=True)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_prism(spec, upstream):
    port = free_port()
    log = tempfile.TemporaryFile()
    p = subprocess.Popen([PRISM, "proxy", str(spec), "http://127.0.0.1:%d" % upstream,
                          "--host", "127.0.0.1", "--port", str(port)],
                         stdout=log, stderr=subprocess.STDOUT)
    deadline = time.monotonic() + START_SECONDS
    while time.monotonic() < deadline:
        try:
            urllib.request.urlopen("http://127.0.0.1:%d/healthz" % port, timeout=2)
            return p, port
        except OSError:
            time.sleep(0.3)
    p.kill()
    log.seek(0)
    raise SystemExit("prism did not start: %s" % log.read()[-500:])


def post(port, path, body):
    req = urllib.request.Request("http://127.0.0.1:%d%s" % (port, path), data=body,
                                 headers={"Content-Type": "application/json"})
    try:
        with urllib.request.urlopen(req, timeout=30) as r:
            return r.status, r.headers.get("sl-violations")
    except urllib.error.HTTPError as e:
        return e.code, e.headers.get("sl-violations")


def split(violations):
    """(request violations, response violations) of an sl-violations header."""
    found = json.loads(violations) if violations else []
    return ([v for v in found if v["location"][0] == "request"],
            [v for v in found if v["location"][0] != "request"])


def curl(cmd, port):
    """A README example through the proxy: (status, the sl-violations header)."""
    cmd = cmd.replace("http://127.0.0.1:8080", "http://127.0.0.1:%d" % port)
    run = subprocess.run(["bash", "-c", cmd + " -o /dev/null -D - -w '\\n%{http_code}'"],
                         cwd=ROOT, capture_output=True, text=True, timeout=30)
    lines = run.stdout.strip().splitlines()
    found = [l.split(":", 1)[1].strip() for l in lines if l.lower().startswith("sl-violations:")]
    return (lines[-1] if lines else "", found[0] if found else None)


def main():
    daemon = Daemon(AEROD, ["--quiet", "--cors-origin", "https://calc.example"])
    upstream = daemon.port
    prism = broken = None
    try:
        prism, port = start_prism(ROOT / "openapi.yaml", upstream)
        examples = EXAMPLE.findall((ROOT / "README.md").read_text())
        check("README has curl examples", len(examples) >= 8, len(examples))
        for status, cmd in examples:
            # An example of a bad request breaks the request's schema on
            # purpose: only its reply must match. A good one must match both.
            got, violations = curl(cmd, port)
            bad_request, bad_reply = split(violations)
            ok = got == status and not bad_reply and (status.startswith("4") or not bad_request)
            check("README example via Prism: %s" % cmd[:90], ok,
                  "(status %s, wanted %s; violations %s)" % (got, status, violations))
        for data in sorted((ROOT / "tests" / "data").glob("*.json")):
            body = data.read_bytes()
            for route in ROUTES:
                status, violations = post(port, route, body)
                check("%s %s via Prism" % (route, data.name), status == 200 and not violations,
                      "(status %s; violations %s)" % (status, violations))
        # The control: a response schema aerod cannot satisfy must be flagged.
        spec = yaml.safe_load((ROOT / "openapi.yaml").read_text())
        spec["components"]["schemas"]["analyze-response_summary"]["required"].append(
            "no_such_field")
        with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
            yaml.safe_dump(spec, f, sort_keys=False)
        broken, bport = start_prism(f.name, upstream)
        status, violations = post(bport, "/v1/analyze", (ROOT / "tests/data/alpha3.json").read_bytes())
        check("negative control: Prism flags a reply its (broken) schema does not allow",
              violations is not None and "no_such_field" in violations, violations)
        pathlib.Path(f.name).unlink()
    finally:
        for p in (prism, broken):
            if p:
                p.kill()
                p.wait()
        daemon.stop()
    finish()


if __name__ == "__main__":
    main()
