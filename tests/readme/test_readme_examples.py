#!/usr/bin/python3
"""Runs every curl example of README.md against a real aerod on a free
loopback port and checks the status each one is marked with
(<!-- example: status=N --> before its ```sh block).

usage: test_readme_examples.py AEROD REPO_ROOT"""
import pathlib
import re
import subprocess
import sys
import time

AEROD, ROOT = sys.argv[1], pathlib.Path(sys.argv[2])
EXAMPLE = re.compile(r"<!-- example: status=(\d+) -->\s*```sh\n(.*?)\n```", re.S)


def start():
    p = subprocess.Popen([AEROD, "serve", "--port", "0", "--quiet", "--cors-origin",
                          "https://calc.example"], stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 10
    while time.monotonic() < deadline:
        line = p.stderr.readline()
        m = re.search(r"listening on \S+:(\d+)", line)
        if m:
            return p, int(m.group(1))
    p.kill()
    raise SystemExit("daemon did not start")


def main():
    examples = EXAMPLE.findall((ROOT / "README.md").read_text())
    if len(examples) < 8:
        raise SystemExit(f"only {len(examples)} examples found in README.md")
    daemon, port = start()
    passed = failed = 0
    try:
        for status, cmd in examples:
            cmd = cmd.replace("http://127.0.0.1:8080", f"http://127.0.0.1:{port}")
            run = subprocess.run(["bash", "-c", cmd + " -o /dev/null -w '%{http_code}'"],
                                 cwd=ROOT, capture_output=True, text=True, timeout=20)
            got = run.stdout.strip()[-3:]
            if run.returncode == 0 and got == status:
                passed += 1
            else:
                failed += 1
                print(f"FAIL: {cmd}\n  wanted {status}, got {got!r} (curl exit {run.returncode})")
    finally:
        daemon.terminate()
        code = daemon.wait(timeout=15)
        if code != 0:
            failed += 1
            print(f"FAIL: daemon exited {code} after SIGTERM")
    print(f"{passed} passed, {failed} failed")
    sys.exit(1 if failed else 0)


main()
