#!/usr/bin/python3
"""One version number, in one place: project(aerod VERSION ...) in
CMakeLists.txt. `aerod --version`, GET /v1/version, openapi.yaml's
info.version (and its /v1/version example) and CHANGELOG.md's newest
release must all show it.

usage: test_version.py AEROD REPO_ROOT CMAKE_PROJECT_VERSION"""
import json
import pathlib
import re
import subprocess
import sys
import urllib.request

import yaml

AEROD = sys.argv[1]
ROOT = pathlib.Path(sys.argv[2])
VERSION = sys.argv[3]
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent))
from tally import check, finish  # noqa: E402


check("CMake version is X.Y.Z", re.fullmatch(r"\d+\.\d+\.\d+", VERSION), VERSION)
cmake = (ROOT / "CMakeLists.txt").read_text()
m = re.search(r"^project\(aerod VERSION (\S+)", cmake, re.M)
check("CMakeLists.txt's project() is the build's version", m and m.group(1) == VERSION,
      m and m.group(1))

# aerod --version: "aerod X.Y.Z (build DESCRIBE)", exit 0, nothing on stderr.
p = subprocess.run([AEROD, "--version"], capture_output=True, timeout=10)
out = p.stdout.decode()
check("--version exit 0", p.returncode == 0, p.returncode)
check("--version stderr empty", p.stderr == b"", p.stderr)
m = re.fullmatch(r"aerod (\S+) \(build (\S+)\)\n", out)
check("--version form", m, repr(out))
check("--version is the CMake version", m and m.group(1) == VERSION, repr(out))
build = m.group(2) if m else None

# GET /v1/version of a running daemon.
d = subprocess.Popen([AEROD, "serve", "--port", "0"], stdin=subprocess.DEVNULL,
                     stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
try:
    line = d.stderr.readline().decode().strip()
    lm = re.fullmatch(r"aerod: listening on 127\.0\.0\.1:(\d+)", line)
    check("daemon listening line", lm, line)
    if lm:
        with urllib.request.urlopen(f"http://127.0.0.1:{lm.group(1)}/v1/version", timeout=10) as r:
            doc = json.loads(r.read())
        check("/v1/version is the CMake version", doc.get("version") == VERSION, doc)
        check("/v1/version build is --version's", doc.get("build") == build, doc)
finally:
    d.terminate()
    check("daemon exits 0 on SIGTERM", d.wait(timeout=20) == 0)

# openapi.yaml: info.version, and the example of GET /v1/version.
api = yaml.safe_load((ROOT / "openapi.yaml").read_text())
check("openapi.yaml info.version is the CMake version", str(api["info"]["version"]) == VERSION,
      f"openapi.yaml {api['info']['version']!r}, CMakeLists.txt {VERSION!r}")
examples = (api["paths"]["/v1/version"]["get"]["responses"]["200"]["content"]
            ["application/json"].get("examples", {}))
check("openapi.yaml has a /v1/version example", examples)
for name, ex in examples.items():
    check(f"openapi.yaml /v1/version example {name} is the CMake version",
          ex["value"]["version"] == VERSION, ex["value"])
check("openapi.yaml licence is the LICENSE's",
      api["info"]["license"].get("identifier") == "Apache-2.0" and
      "Apache License" in (ROOT / "LICENSE").read_text()[:200], api["info"]["license"])

# CHANGELOG.md: the newest release section is this version (bump both).
log = (ROOT / "CHANGELOG.md").read_text()
releases = re.findall(r"^## \[(\d+\.\d+\.\d+)\] - \d{4}-\d{2}-\d{2}$", log, re.M)
check("CHANGELOG.md has an Unreleased section", re.search(r"^## \[Unreleased\]$", log, re.M))
check("CHANGELOG.md's newest release is the CMake version", releases[:1] == [VERSION], releases)

finish()
