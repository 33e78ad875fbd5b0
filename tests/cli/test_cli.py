#!/usr/bin/python3
"""`aerod analyze` and `aerod validate` on the example vehicles: exit codes,
JSON replies, and the numbers of tests/unit/test_barrowman.c's hand
calculation for alpha3.json (in its own unit, mm)."""
import json
import pathlib
import subprocess
import sys

AEROD = sys.argv[1]
DATA = pathlib.Path(sys.argv[2])
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent))
from tally import check, finish  # noqa: E402


def run(*args, stdin=None):
    p = subprocess.run([AEROD, *args], input=stdin, capture_output=True, timeout=30)
    return p.returncode, p.stdout, p.stderr


def close(a, b, rel):
    return abs(a - b) <= rel * abs(b)


# Every example vehicle analyses, with the reply's top-level parts.
examples = sorted(DATA.glob("*.json"))
check("examples exist", len(examples) >= 3, str(examples))
for f in examples:
    rc, out, err = run("analyze", str(f))
    check(f"{f.name} exit 0", rc == 0, err.decode())
    try:
        doc = json.loads(out)
    except ValueError as e:
        check(f"{f.name} JSON", False, str(e))
        continue
    for key in ("units", "vehicle", "barrowman", "warnings"):
        check(f"{f.name} has {key}", key in doc)
    b = doc.get("barrowman", {})
    check(f"{f.name} cp inside vehicle", 0 < b.get("cp", -1) < doc["vehicle"]["length"])
    check(f"{f.name} components", b.get("components", [{}])[0].get("name") == "nose")

# alpha3.json by hand (see test_barrowman.c): CN_alpha 25.72503, CP 250.9684 mm,
# margin 3.16535 cal at CG 175 mm, 3.58202 at burnout.
rc, out, _ = run("analyze", str(DATA / "alpha3.json"))
doc = json.loads(out)
b = doc["barrowman"]
check("alpha3 units", doc["units"] == "mm")
check("alpha3 length", close(doc["vehicle"]["length"], 300.0, 1e-9))
check("alpha3 cn_alpha", close(b["cn_alpha"], 25.72503, 1e-5), b["cn_alpha"])
check("alpha3 cp", close(b["cp"], 250.9684, 1e-5), b["cp"])
check("alpha3 margin", close(b["static_margin_calibers"], 3.16535, 1e-5))
check("alpha3 burnout margin", close(b["static_margin_burnout_calibers"], 3.58202, 1e-5))
check("alpha3 three fins", doc["vehicle"]["fin_sets"][0]["aspect_ratio"] == 2.5)

# Drag: the build-up's components add up to its total; power on below off.
d = doc["drag"]
total = [sum(c["cd"][i] for c in d["components"]) for i in range(len(d["mach"]))]
check("drag components sum to cd", all(close(t, c, 1e-4) for t, c in zip(total, d["cd"])))
check("drag generic curve at Mach 0.3", close(d["generic"]["power_off"][2], 0.5105, 1e-9),
      d["generic"]["power_off"])
on = json.loads((DATA / "alpha3.json").read_text())
on["conditions"]["power"] = "on"
rc, out_on, _ = run("analyze", "-", stdin=json.dumps(on).encode())
d_on = json.loads(out_on)["drag"]
check("drag power on below power off", all(a < b for a, b in zip(d_on["cd"], d["cd"])))
cal = json.loads((DATA / "alpha3.json").read_text())
cal["conditions"]["drag_calibration"] = {"mach": 0.3, "cd": 0.6}
rc, out_cal, _ = run("analyze", "-", stdin=json.dumps(cal).encode())
d_cal = json.loads(out_cal)["drag"]
check("drag calibration hits the measured CD", close(d_cal["cd"][2], 0.6, 1e-5), d_cal["cd"])
check("drag calibration reported", d_cal["calibration"]["source"] == "measured")

# The same request on stdin gives the same bytes.
rc2, out2, _ = run("analyze", "-", stdin=(DATA / "alpha3.json").read_bytes())
check("stdin same reply", rc2 == 0 and out2 == out)

# Units: the same vehicle in m and in mm give the same coefficients.
req = json.loads((DATA / "alpha3.json").read_text())
v = req["vehicle"]
k = 0.001
v["units"] = "m"
for part in [v["nose"], *v["body"], *v["fin_sets"]]:
    for key in ("length", "diameter", "root_chord", "tip_chord", "span", "sweep_length",
                "thickness", "position"):
        if key in part:
            part[key] *= k
for key in ("cg", "cg_burnout"):
    v["mass"][key] *= k
rc, out_m, _ = run("analyze", "-", stdin=json.dumps(req).encode())
bm = json.loads(out_m)["barrowman"]
check("units m vs mm cn", close(bm["cn_alpha"], b["cn_alpha"], 1e-5))
check("units m vs mm cp", close(bm["cp"] / k, b["cp"], 1e-5))

# Other planforms, in mm. Elliptical fins of alpha3's root chord and span (see
# test_barrowman.c elliptical_by_hand): CN_alpha 25.73583, CP 246.3782 mm,
# margin 2.974093 cal. Free-form: alpha3's trapezoid as an outline gives
# alpha3's reply, its geometry and Barrowman block alike.
ell = json.loads((DATA / "alpha3.json").read_text())
fin = ell["vehicle"]["fin_sets"][0]
for key in ("tip_chord", "sweep_length"):
    del fin[key]
fin["planform"] = "elliptical"
rc, out_e, _ = run("analyze", "-", stdin=json.dumps(ell).encode())
be = json.loads(out_e)["barrowman"]
check("elliptical exit 0", rc == 0)
check("elliptical cn_alpha", close(be["cn_alpha"], 25.73583, 1e-5), be["cn_alpha"])
check("elliptical cp", close(be["cp"], 246.3782, 1e-5), be["cp"])
check("elliptical margin", close(be["static_margin_calibers"], 2.974093, 1e-5))
fm = json.loads(out_e)["extended"]["fin_models"][0]
check("elliptical general fin model", fm["model"] == "general" and
      fm["reason"].startswith("an elliptical outline"), fm)
ff = json.loads((DATA / "alpha3.json").read_text())
fin = ff["vehicle"]["fin_sets"][0]
for key in ("root_chord", "tip_chord", "span", "sweep_length"):
    del fin[key]
fin["planform"] = "free_form"
fin["points"] = [[0, 0], [20, 50], [50, 50], [50, 0]]
rc, out_f, _ = run("analyze", "-", stdin=json.dumps(ff).encode())
doc_f, doc_t = json.loads(out_f), json.loads(out)
check("free-form exit 0", rc == 0)
check("free-form geometry is the trapezoid's",
      doc_f["vehicle"]["fin_sets"] == doc_t["vehicle"]["fin_sets"], doc_f["vehicle"]["fin_sets"])
check("free-form barrowman is the trapezoid's", doc_f["barrowman"] == doc_t["barrowman"])

# validate: geometry without the method.
rc, out, _ = run("validate", str(DATA / "hpr_boattail.json"))
doc = json.loads(out)
check("validate exit 0", rc == 0)
check("validate has no barrowman", doc.get("valid") is True and "barrowman" not in doc)
check("validate boattail", close(doc["vehicle"]["boattail"]["half_angle_deg"], 5.710593, 1e-5))

# Bad input: exit 2 and an error document naming the field.
bad = json.loads((DATA / "alpha3.json").read_text())
bad["vehicle"]["fin_sets"][0]["span"] = 0
rc, out, _ = run("analyze", "-", stdin=json.dumps(bad).encode())
err = json.loads(out)
check("bad span exit 2", rc == 2)
check("bad span pointer", err["error"]["pointer"] == "/vehicle/fin_sets/0/span", err)
check("bad span code", err["error"]["code"] == "invalid_vehicle")
rc, out, _ = run("analyze", "-", stdin=b"{not json")
check("bad json exit 2", rc == 2 and json.loads(out)["error"]["code"] == "invalid_json")
rc, _, _ = run("analyze", "/nonexistent/file.json")
check("missing file exit 2", rc == 2)
rc, _, _ = run("frobnicate")
check("unknown command exit 2", rc == 2)

# --format csv: the tables of the reply, the same numbers as its JSON.
import csv  # noqa: E402
import io  # noqa: E402

rc, out, _ = run("analyze", str(DATA / "alpha3.json"))
reply = json.loads(out)
rc, out, err = run("analyze", str(DATA / "alpha3.json"), "--format", "csv")
table = list(csv.reader(io.StringIO(out.decode())))
check("csv exit 0", rc == 0, err.decode())
check("csv header", table[0][:4] == ["mach", "reynolds", "cn_alpha_per_rad", "cp_mm"], table[0])
check("csv rows", len(table) == 1 + len(reply["extended"]["mach"]), len(table))
check("csv no blank line", out.endswith(b"\n") and not out.endswith(b"\n\n"))
i = table[0].index("static_margin_cg_calibers")
check("csv margin is the reply's",
      [float(r[i]) for r in table[1:]] == reply["extended"]["static_margin_calibers"])
rc, out2, _ = run("analyze", str(DATA / "alpha3.json"), "--format=csv", "--table=mach")
check("csv --table=mach is the default", rc == 0 and out2 == out)
rc, out, _ = run("analyze", str(DATA / "alpha3.json"), "--format", "csv", "--table", "alpha")
alpha = list(csv.reader(io.StringIO(out.decode())))
check("csv alpha", rc == 0 and alpha[0][0] == "alpha_deg"
      and len(alpha) == 1 + len(reply["extended"]["alpha"]["alpha_deg"]), alpha[:2])
# The drag table: what RocketPy's Rocket(power_off_drag="drag.csv") loads with
# numpy.loadtxt(path, delimiter=","): two float columns, no header.
rc, out, _ = run("analyze", str(DATA / "alpha3.json"), "--format", "csv", "--table", "drag")
drag = [[float(x) for x in line.split(",")] for line in out.decode().splitlines()]
check("csv drag exit 0", rc == 0)
check("csv drag two columns", all(len(r) == 2 for r in drag), drag[:2])
check("csv drag is the reply's", [r[0] for r in drag] == reply["drag"]["mach"]
      and [r[1] for r in drag] == reply["drag"]["cd"])
rc, out, _ = run("analyze", str(DATA / "alpha3.json"), "--format", "json")
check("--format json is the default", rc == 0 and json.loads(out) == reply)
# Design files and their options still parse around the new flags.
designs = DATA.parent / "import" / "designs"
rc, out, err = run("analyze", "--format", "csv", str(designs / "two_stage.ork.xml"), "--stage",
                   "0", "--table", "drag")
check("csv of a design file with --stage", rc == 0 and len(out.splitlines()) > 1, err.decode())
# Bad flags: exit 2; errors stay JSON.
for args in (("--format", "xml"), ("--format", "csv", "--table", "lift"), ("--table", "drag"),
             ("--format",)):
    rc, _, err = run("analyze", str(DATA / "alpha3.json"), *args)
    check(f"bad {' '.join(args)} exit 2", rc == 2 and err, err.decode())
rc, out, _ = run("analyze", "-", "--format", "csv", stdin=b"{not json")
check("csv of bad json is the JSON error", rc == 2
      and json.loads(out)["error"]["code"] == "invalid_json")

# Out of memory is never bad input: a command reading 12 MB from standard
# input, with RLIMIT_DATA lowered under it once it waits for that input
# (as a sanitizer's shadow memory must be mapped first), cannot grow its
# buffer past 8 MB: each command exits 1 with the reason on stderr, not 2. The same
# input with the memory it needs is bad input (2).
HEADROOM = 12 << 20


def vm_data(pid):
    with open("/proc/%d/status" % pid) as f:
        return next(int(line.split()[1]) * 1024 for line in f if line.startswith("VmData:"))


def waits_for_input(pid):
    with open("/proc/%d/wchan" % pid) as f:
        return f.read().startswith("pipe_")


def run_short_of_memory(cmd, limit_memory):
    import resource
    import time
    p = subprocess.Popen([AEROD, cmd, "-"], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE)
    deadline = time.monotonic() + 10
    while not waits_for_input(p.pid) and time.monotonic() < deadline:
        time.sleep(0.01)
    if limit_memory:
        limit = vm_data(p.pid) + HEADROOM
        resource.prlimit(p.pid, resource.RLIMIT_DATA, (limit, limit))
    try:
        p.stdin.write(b" " * 12_000_000)
    except BrokenPipeError:
        pass
    try:
        p.stdin.close()
    except BrokenPipeError:
        pass
    err = p.stderr.read()
    p.stdout.read()
    return p.wait(timeout=30), err


for cmd in ("analyze", "validate", "import", "check"):
    rc, err = run_short_of_memory(cmd, True)
    check(f"{cmd} out of memory exit 1", rc == 1 and b"out of memory" in err, (rc, err[-300:]))
rc, err = run_short_of_memory("analyze", False)
check("the same input with memory: exit 2", rc == 2, (rc, err[-300:]))

finish()
