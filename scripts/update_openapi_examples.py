#!/usr/bin/python3
"""Rewrites the reply examples of contract/openapi.source.yaml ("The reply for
tests/data/X") with what aerod returns for that file today, so they cannot
drift from the code, and bundles openapi.yaml again
(scripts/bundle_openapi.py). With --check, changes nothing and exits 1 if
any example is stale.

usage: scripts/update_openapi_examples.py AEROD [--check]"""
import json
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
SPEC = ROOT / "contract" / "openapi.source.yaml"
MARK = re.compile(r"^(\s*)summary: The reply for tests/data/(\S+\.json)")
ROUTE = re.compile(r"^  /v1/(analyze|validate|check):")


def reply(aerod, route, name):
    path = str(ROOT / "tests/data" / name)
    if route == "check":
        # POST /v1/check answers with one vehicle's entry of the CLI report
        p = subprocess.run([aerod, "check", "--format", "json", path], capture_output=True)
        doc = json.loads(p.stdout)["vehicles"][0]
        doc.pop("file")
        return doc
    p = subprocess.run([aerod, route, path], capture_output=True, check=True)
    return json.loads(p.stdout)


def main():
    aerod, check = sys.argv[1], "--check" in sys.argv[2:]
    lines = SPEC.read_text().split("\n")
    out, route, i, stale = [], None, 0, 0
    while i < len(lines):
        line = lines[i]
        m = ROUTE.match(line)
        if m:
            route = m.group(1)
        m = MARK.match(line)
        if m and route and i + 2 < len(lines) and lines[i + 1].strip() == "value:":
            indent = m.group(1) + "  "
            # the old block: the JSON lines after "value:", indented deeper
            j = i + 2
            while j < len(lines) and (lines[j].startswith(indent) or not lines[j].strip()):
                j += 1
            old = json.loads("\n".join(lines[i + 2:j]))
            new = reply(aerod, route, m.group(2))
            if old != new:
                stale += 1
            text = json.dumps(new, indent=2, ensure_ascii=False).split("\n")
            out += [line, lines[i + 1]] + [indent + t for t in text]
            i = j
            continue
        out.append(line)
        i += 1
    if check:
        print(f"contract/openapi.source.yaml: {stale} stale reply example(s)")
        sys.exit(1 if stale else 0)
    SPEC.write_text("\n".join(out))
    print(f"contract/openapi.source.yaml: {stale} example(s) rewritten")
    subprocess.run([sys.executable, str(ROOT / "scripts" / "bundle_openapi.py")], check=True)


main()
