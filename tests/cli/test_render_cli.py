#!/usr/bin/python3
"""`aerod render FILE --out DIR`: every example vehicle and a design file
draw into a temporary directory, each image well-formed SVG; exit 2 with the
error document on stdout for a bad request, 2 without --out or with a
directory that cannot be written."""
import json
import pathlib
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

AEROD = sys.argv[1]
DATA = pathlib.Path(sys.argv[2])
DESIGNS = pathlib.Path(sys.argv[3])
SVG = "{http://www.w3.org/2000/svg}"
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent))
from tally import check, finish  # noqa: E402


def run(*args, stdin=None):
    p = subprocess.run([AEROD, *args], input=stdin, capture_output=True, timeout=30)
    return p.returncode, p.stdout, p.stderr


def images(d):
    """{name: root element} of DIR/*.svg, None for one that does not parse."""
    out = {}
    for f in sorted(pathlib.Path(d).glob("*.svg")):
        try:
            out[f.stem] = ET.parse(f).getroot()
        except ET.ParseError as e:
            print(f"  {f}: {e}")
            out[f.stem] = None
    return out


for f in sorted(DATA.glob("*.json")) + [DESIGNS / "single_stage.ork.xml"]:
    with tempfile.TemporaryDirectory() as d:
        rc, out, err = run("render", str(f), "--out", d)
        check(f"{f.name} exit 0", rc == 0, err.decode())
        check(f"{f.name} prints nothing", out == b"", out[:200])
        got = images(d)
        for name in ("side_view", "cn_alpha", "cp"):
            check(f"{f.name} {name}.svg", name in got, sorted(got))
        for name, root in got.items():
            check(f"{f.name} {name}.svg well-formed", root is not None)
            if root is not None:
                check(f"{f.name} {name}.svg is an image", root.tag == SVG + "svg" and
                      root.get("role") == "img" and root.find(SVG + "title") is not None)

# alpha3: all seven images, five Mach points, the --out=DIR form.
with tempfile.TemporaryDirectory() as d:
    rc, _, err = run("render", f"--out={d}", str(DATA / "alpha3.json"))
    got = images(d)
    check("alpha3 exit 0", rc == 0, err.decode())
    check("alpha3 images", sorted(got) == sorted(
        ["side_view", "cn_alpha", "cp", "margin", "cd", "alpha_cn", "alpha_cp"]), sorted(got))
    cn = got.get("cn_alpha")
    check("alpha3 cn_alpha points", cn is not None and len(cn.findall(f".//{SVG}circle")) == 5)

# A bad request: exit 2, the error document on stdout, no image.
bad = json.loads((DATA / "alpha3.json").read_text())
del bad["vehicle"]["nose"]
with tempfile.TemporaryDirectory() as d:
    rc, out, _ = run("render", "-", "--out", d, stdin=json.dumps(bad).encode())
    check("bad request exit 2", rc == 2, rc)
    try:
        doc = json.loads(out)
    except ValueError:
        doc = {}
    check("bad request error document", doc.get("error", {}).get("code") == "missing_field", out)
    check("bad request writes nothing", not list(pathlib.Path(d).iterdir()))

rc, _, err = run("render", str(DATA / "alpha3.json"))
check("no --out exit 2", rc == 2 and b"--out" in err, (rc, err))
rc, _, err = run("render", str(DATA / "alpha3.json"), "--out", "/nonexistent/aerod-render")
check("unwritable --out exit 2", rc == 2, (rc, err))

finish()
