#!/usr/bin/python3
"""docs/aerod.1 against the binary's own help, so the two cannot drift:
every subcommand of `aerod --help`, every long option of `aerod serve
--help` and `aerod check --help` and every variable of `aerod serve --help`
is named in the man page; and the page is well-formed roff (groff reports
no warning) when groff is installed.

usage: test_manpage.py AEROD REPO_ROOT"""
import pathlib
import re
import shutil
import subprocess
import sys

AEROD = sys.argv[1]
ROOT = pathlib.Path(sys.argv[2])
PAGE = ROOT / "docs" / "aerod.1"
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent))
from tally import check, finish  # noqa: E402


def helptext(*args):
    p = subprocess.run([AEROD, *args], capture_output=True, timeout=10)
    check(f"aerod {' '.join(args)} exit 0", p.returncode == 0, p.stderr)
    return p.stdout.decode()


roff = PAGE.read_text()
# The words as the page shows them: roff's \- is a hyphen, \fB... change font.
plain = re.sub(r"\\f[BIRP]", "", roff.replace("\\-", "-"))


def named(word):
    return re.search(rf"(?<![\w-]){re.escape(word)}(?![\w-])", plain) is not None


usage = helptext("--help")
commands = re.findall(r"^(?:usage:)?\s+aerod ([a-z]+) ", usage, re.M)
check("aerod --help lists the subcommands", set(commands) >= {"analyze", "validate", "render",
                                                              "import", "check", "serve"},
      commands)
for c in commands:
    check(f"man page has a .B {c} entry", re.search(rf"^\.B {c}$", roff, re.M), c)
check("man page names --version", named("--version"))

for sub in ("serve", "check"):
    text = helptext(sub, "--help")
    opts = sorted(set(re.findall(r"(?<![\w-])--[a-z][a-z-]*", text)))
    check(f"aerod {sub} --help has options", len(opts) >= 10, opts)
    for o in opts:
        check(f"man page names aerod {sub}'s {o}", named(o), o)
    for v in sorted(set(re.findall(r"\bAEROD_[A-Z_]+\b", text))):
        check(f"man page names aerod {sub}'s {v}", named(v), v)

for section in ("NAME", "SYNOPSIS", "DESCRIPTION", "EXIT STATUS", "FILES", "EXAMPLES"):
    check(f"man page section {section}", re.search(rf"^\.SH \"?{section}\"?$", roff, re.M))

if shutil.which("groff"):
    p = subprocess.run(["groff", "-man", "-Tutf8", "-ww", "-z", str(PAGE)], capture_output=True,
                       timeout=30)
    check("groff: no warnings", p.returncode == 0 and not p.stderr, p.stderr.decode())
else:
    print("groff not installed: roff warnings not checked")

finish()
