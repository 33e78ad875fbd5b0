#!/usr/bin/python3
"""`aerod check`: every verdict rule on a vehicle built to trip it
(tests/check/data/) and on one built to pass, the exit codes, the flags that
override the thresholds, every output format (JUnit XML checked for the
elements and attributes the JUnit schema requires, GitHub annotations in the
`::warning file=...::` form with the line of the field at fault), and
POST /v1/check giving the same document as `aerod check --format json`.

usage: test_check.py AEROD REPO_ROOT"""
import http.client
import json
import math
import os
import pathlib
import re
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

AEROD = sys.argv[1]
ROOT = pathlib.Path(sys.argv[2])
DATA = ROOT / "tests" / "check" / "data"
EXAMPLES = sorted((ROOT / "tests" / "data").glob("*.json"))
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent))
from tally import check, finish  # noqa: E402


def run(*args, stdin=None, env=None):
    full = dict(os.environ)
    full.update(env or {})
    p = subprocess.run([AEROD, "check", *map(str, args)], input=stdin, capture_output=True,
                       timeout=60, env=full)
    return p.returncode, p.stdout.decode(), p.stderr.decode()


def check_json(*args):
    rc, out, err = run("--format", "json", *args)
    try:
        return rc, json.loads(out)
    except ValueError as e:
        check(f"json of {args}", False, f"{e}: {out[:300]} {err[:300]}")
        return rc, {}


def one(path, *flags):
    """The document of one vehicle, and the exit status."""
    rc, doc = check_json(*flags, path)
    return rc, (doc.get("vehicles") or [{}])[0]


def codes(v, severity=None):
    return {w["code"] for w in v.get("warnings", [])
            if severity is None or w["severity"] == severity}


def reasons(v):
    return {w["code"]: w for w in v.get("stability", {}).get("reasons", [])}


# ---- Every rule: the vehicle that trips it, the verdict, the exit status ----
# (file, verdict, exit status, codes that must be there with their severity,
#  codes that must not)
RULES = [
    ("pass_calm", "pass", 0, {}, {"MARGIN_BELOW_RECOMMENDED", "MARGIN_WEATHERCOCK",
                                  "GUST_ANGLE_HIGH", "SLENDER_VEHICLE"}),
    ("no_cg", "fail", 1, {"NO_CG": "error"}, {"MARGIN_NEGATIVE"}),
    ("no_fins", "fail", 1, {"NO_FINS": "error", "MARGIN_NEGATIVE": "error"}, {"NO_CG"}),
    ("unstable", "fail", 1, {"MARGIN_NEGATIVE": "error"}, {"MARGIN_BELOW_MINIMUM"}),
    ("below_minimum", "fail", 1, {"MARGIN_BELOW_MINIMUM": "error",
                                  "GUST_MARGIN_BELOW_MINIMUM": "warning"}, {"MARGIN_NEGATIVE"}),
    ("below_recommended_windy", "warn", 0, {"MARGIN_BELOW_RECOMMENDED": "warning"},
     {"MARGIN_BELOW_MINIMUM"}),
    ("pass_recommended_calm", "pass", 0, {}, {"MARGIN_BELOW_RECOMMENDED"}),
    ("hybrid_cg_aft", "fail", 1, {"MARGIN_BELOW_MINIMUM": "error", "CG_MOVES_AFT": "info"}, set()),
    ("gust_angle_high", "warn", 0, {"GUST_ANGLE_HIGH": "warning"},
     {"GUST_MARGIN_NEGATIVE", "GUST_MARGIN_BELOW_MINIMUM", "GUST_ANGLE_OUTSIDE_SWEEP"}),
    ("gust_tumble", "fail", 1, {"GUST_MARGIN_NEGATIVE": "error", "GUST_ANGLE_HIGH": "warning"},
     {"MARGIN_BELOW_MINIMUM", "ALPHA_MARGIN_ZERO"}),
    ("alpha_margin_zero", "warn", 0, {"ALPHA_MARGIN_ZERO": "warning",
                                      "ALPHA_MARGIN_BELOW_MINIMUM": "info"},
     {"MARGIN_BELOW_MINIMUM"}),
    ("transonic_not_analysed", "warn", 0, {"TRANSONIC_NOT_ANALYSED": "warning",
                                           "PEAK_MACH_BEYOND_SWEEP": "warning"}, set()),
    # The model's loss for this vehicle is 0.2 calibre, under the 0.5 at which it
    # becomes a warning (that branch: test_stability.c), so an info.
    ("transonic_loss", "warn", 0, {"TRANSONIC_MARGIN_LOSS": "info"},
     {"MARGIN_BELOW_RECOMMENDED"}),
    ("slender", "warn", 0, {"SLENDER_VEHICLE": "info", "MARGIN_BELOW_RECOMMENDED": "warning"},
     set()),
    ("boattail_separation", "warn", 0, {"BOATTAIL_FLOW_SEPARATION": "warning"}, set()),
    ("fin_aspect_ratio", "warn", 0, {"FIN_ASPECT_RATIO_OUTSIDE_DATA": "warning",
                                     "MARGIN_WEATHERCOCK": "info"}, set()),
    ("fin_thickness", "warn", 0, {"FIN_THICKNESS_OUTSIDE_DATA": "warning"}, set()),
    ("damping_negative", "fail", 1, {"DAMPING_NEGATIVE": "warning", "MARGIN_NEGATIVE": "error"},
     set()),
    ("worst_case_fails", "fail", 1, {"MARGIN_BELOW_MINIMUM": "error"},
     {"MARGIN_BELOW_RECOMMENDED"}),
]
for name, verdict, status, must, must_not in RULES:
    path = DATA / f"{name}.json"
    rc, v = one(path)
    check(f"{name}: exit {status}", rc == status, f"got {rc}")
    check(f"{name}: verdict {verdict}", v.get("verdict") == verdict, v.get("verdict"))
    st = v.get("stability", {})
    check(f"{name}: stability verdict", st.get("verdict") == verdict)
    for code, sev in must.items():
        got = [w for w in v.get("warnings", []) if w["code"] == code]
        check(f"{name}: {code}", len(got) == 1, [w["code"] for w in v.get("warnings", [])])
        if got:
            w = got[0]
            check(f"{name}: {code} is {sev}", w["severity"] == sev, w["severity"])
            check(f"{name}: {code} message has numbers", re.search(r"\d", w["message"]),
                  w["message"])
            check(f"{name}: {code} pointer", re.fullmatch(r"(/([^~/]|~[01])*)*", w["pointer"])
                  and w["pointer"].startswith("/"), w["pointer"])
            if sev != "info":
                check(f"{name}: {code} among the reasons", code in reasons(v))
    for code in must_not:
        check(f"{name}: no {code}", code not in codes(v), sorted(codes(v)))
    # Every reason is a warning or an error, and the verdict follows them.
    sevs = {w["severity"] for w in st.get("reasons", [])}
    want = "fail" if "error" in sevs else "warn" if "warning" in sevs else "pass"
    check(f"{name}: verdict from the reasons", want == verdict, sevs)

# Numbers in the findings: the pointers and where they apply.
_, v = one(DATA / "hybrid_cg_aft.json")
r = reasons(v)
check("hybrid: the last CG position governs",
      r.get("MARGIN_BELOW_MINIMUM", {}).get("pointer") == "/flight/cg_positions/3", r)
check("hybrid: four margin blocks", len(v["stability"]["margins"]) == 5,   # cg + 4 positions
      len(v["stability"]["margins"]))
check("hybrid: margins in order", [m["source"] for m in v["stability"]["margins"]] ==
      ["cg", "cg_positions[0]", "cg_positions[1]", "cg_positions[2]", "cg_positions[3]"])
_, v = one(DATA / "gust_tumble.json")
g = v["stability"]["gust"]
check("gust: angle atan(9/11)", abs(g["angle_deg"] - 39.2894) < 1e-3, g)
check("gust: speed needed 9/tan(5 deg)", abs(g["min_rail_exit_speed"] - 102.870) < 1e-2, g)
w = reasons(v)["GUST_MARGIN_NEGATIVE"]
check("gust: alpha of the finding", abs(w["alpha_deg"] - 39.2894) < 1e-3 and w["mach"] == 0.3, w)
check("gust: margin negative", g["margin_calibers"] < 0, g)
_, v = one(DATA / "alpha_margin_zero.json")
a = v["stability"]["margins"][0]["alpha"]
check("alpha: zero crossing reported", 25 < a.get("alpha_at_zero_margin_deg", 0) < 40, a)
check("alpha: minimum crossing before zero",
      a["alpha_at_min_margin_deg"] < a["alpha_at_zero_margin_deg"], a)
_, v = one(DATA / "transonic_loss.json")
t = v["stability"]["margins"][0]["transonic"]
check("transonic: loss is max before 0.8 less min in 0.8..1.2",
      abs(t["loss_calibers"] - (t["subsonic_max_calibers"] - t["transonic_min_calibers"])) < 1e-5
      and t["loss_calibers"] > 0.1 and 0.8 <= t["transonic_min_at_mach"] <= 1.2, t)
check("transonic: the finding's Mach",
      [w["mach"] for w in v["warnings"] if w["code"] == "TRANSONIC_MARGIN_LOSS"] ==
      [t["transonic_min_at_mach"]])
_, v = one(DATA / "pass_calm.json")
st = v["stability"]
d = st["damping"]
check("damping block", all(k in d for k in ("corrective_moment_coefficient",
                                            "damping_moment_coefficient", "damping_ratio",
                                            "natural_frequency_hz", "wavelength_of_yaw", "note")), d)
check("damping: single-plane note", "underestimates the damping" in d["note"])
check("damping: at the rail-exit speed", d["speed"] == 30 and
      d["speed_source"] == "launch.rail_exit_speed", d)
check("damping: cm_alpha is -CN_alpha x margin at that Mach", d["cm_alpha"] < 0)
check("contract fields", all(k in st for k in ("verdict", "min_static_margin_calibers",
                                               "at_mach")), st)
check("recommendation calm", st["recommendation"]["governing_profile"] == "calm" and
      st["recommendation"]["recommended_margin_calibers"] == 1, st["recommendation"])

_, v = one(ROOT / "tests" / "data" / "alpha3.json")
check("alpha3: gust angle beyond its angle sweep", "GUST_ANGLE_OUTSIDE_SWEEP" in codes(v, "warning"))
_, v = one(ROOT / "tests" / "data" / "transition.json")
check("transition: no pitch inertia", "NO_PITCH_INERTIA" in codes(v, "info") and
      "damping_ratio" not in v["stability"]["damping"])

# ---- docs/warnings.md lists every code of the system ----
doc = (ROOT / "docs" / "warnings.md").read_text()
documented = set(re.findall(r"^\| `([A-Z_]+)` \|", doc, re.M))
for src in ("core/src/model/diag.c",):
    names = re.findall(r'\] = "([A-Z_]+)"', (ROOT / src).read_text())
    check(f"{src} has codes", len(names) > 10, names)
    missing = sorted(set(names) - documented)
    check(f"docs/warnings.md documents every code of {src}", not missing, missing)

# ---- docs/ci-example.yml: a workflow that runs aerod check on every vehicle ----
wf_text = (ROOT / "docs" / "ci-example.yml").read_text()
check("ci example runs aerod check", "aerod check --format github" in wf_text and
      "aerod check --format junit" in wf_text)
try:
    import yaml
except ImportError:
    yaml = None
if yaml is not None:
    wf = yaml.safe_load(wf_text)
    steps = [st for job in wf["jobs"].values() for st in job["steps"]]
    check("ci example is a workflow", wf.get("name") and True in wf and steps and
          any("aerod check" in st.get("run", "") for st in steps), list(wf))

# ---- The example vehicles: CI runs exactly this, it must exit 0 ----
rc, out, err = run(*EXAMPLES)
check("aerod check tests/data/*.json exits 0", rc == 0, out[-600:] + err)
check("every example reported", all(str(p) in out for p in EXAMPLES))
rc, doc = check_json(*EXAMPLES)
check("examples: no fail, no error", doc.get("counts", {}).get("fail") == 0 and
      doc["counts"]["error"] == 0, doc.get("counts"))

# ---- Issue 15: a design that passes nominally and fails on its worst case ----
# worst_case_fails.json: the 54 mm calm-day vehicle at 1.34322 cal nominal
# (Barrowman, the lowest) with tolerances of 5 mm on the CG, 1 mm on the span,
# 2 mm on the fin position. Its band at Barrowman's point is
# sqrt(0.5144^2 + (5/54)^2 + (s_span x 1)^2 + (s_pos x 2)^2), s the reply's
# own d(margin)/d(input) in cal/mm; the worst case, nominal less the band,
# is under the one-calibre minimum: fail, and the message names the change.
WC = DATA / "worst_case_fails.json"
rc, out, _ = run(WC)
check("worst case: exit 1", rc == 1, rc)
check("worst case: FAIL", f"{WC}: FAIL" in out, out[:200])
check("worst case: text gives both margins and the band's source",
      "static margin: min 1.34 cal" in out and re.search(
          r"worst case: 0\.8\d+ cal by Barrowman \(nominal 1\.34 there, band 0\.5\d+ cal: "
          r"subsonic validation error 0\.514, tolerances 0\.1\d*\); the verdict read the "
          r"worst-case margin", out), out)
m = re.search(r"error MARGIN_BELOW_MINIMUM at /vehicle/mass/cg: the worst-case static margin "
              r"is (0\.8\d+) calibres .*\(nominal 1\.34 less a band of (0\.5\d+) calibres from "
              r"the subsonic validation error and the design's tolerances\).*for a worst case of "
              r"1 calibres, move the CG ([\d.]+) mm forward, or add ([\d.]+) mm of fin span\n", out)
check("worst case: the message names nominal, worst case, band, source and the changes", m, out)
rc, out, _ = run("--nominal", WC)
check("worst case --nominal: PASS, exit 0", rc == 0 and f"{WC}: PASS" in out and
      "the verdict read the nominal margin" in out, out[:400])
_, v = one(WC)
st = v["stability"]
u = st["uncertainty"]
sens = u["sensitivities"]
band = math.sqrt(0.5144 ** 2 + (5 * sens["cg"][0]) ** 2 + (1 * sens["fin_span"][0]) ** 2 +
                 (2 * sens["fin_position"][0]) ** 2)
check("worst case: d(margin)/d(cg) = -1/d = -1/54 cal/mm", abs(sens["cg"][0] + 1 / 54) < 1e-6,
      sens["cg"][0])
check("worst case: the band by hand from the sensitivities and tolerances",
      st["worst_case_method"] == "barrowman" and abs(st["band_calibers"] - band) < 2e-5 and
      abs(st["worst_case_margin_calibers"] - (1.34322 - band)) < 2e-5, (st["band_calibers"], band))
changes = {c["input"]: c["change"] for c in u["changes"]}
check("worst case: the CG change reaches 1 cal exactly: (1 - worst) x 54 mm",
      abs(-changes["cg"] - (1 - st["worst_case_margin_calibers"]) * 54) < 1e-3, changes)
# The fins are flush with the aft end (850 + 120 = 970 mm): moving them aft
# (nor a longer root chord) is no change to offer.
check("worst case: no fin move aft past the aft end", "fin_position" not in changes and
      "root_chord" not in changes and "nose_length" in changes, changes)
# The named changes, applied to the file: the CG's reaches the minimum (its
# effect is exact); the span's is linear with the band held, and the margin
# grows less than linearly with it: it closes over 90 % of the gap
# (docs/uncertainty.md, "Limits found").
base = json.loads(WC.read_text())
gap = 1.0 - st["worst_case_margin_calibers"]
for field, change, tol in (("cg", changes["cg"], 1e-4), ("span", changes["fin_span"], 0.1 * gap)):
    req = json.loads(json.dumps(base))
    if field == "cg":
        req["vehicle"]["mass"]["cg"] += change
    else:
        req["vehicle"]["fin_sets"][0][field] += change
    rc, out, _ = run("--format", "json", "-", stdin=json.dumps(req).encode())
    after = json.loads(out)["vehicles"][0]
    worst = after["stability"]["worst_case_margin_calibers"]
    check(f"worst case: {field} changed by {change:.4g} mm reaches 1 cal ({worst})",
          abs(worst - 1.0) < tol and (field != "cg" or (after["verdict"] == "pass" and rc == 0)),
          worst)

# With verdict_margin "nominal" the change named is the nominal margin's:
# below_recommended_windy.json is 1.34322 cal nominal on its 54 mm body,
# under the windy 1.5; (1.5 - 1.34322) x 54 = 8.466 mm of CG forward, which
# applied brings the nominal margin (not the worst case) to 1.5.
BW = DATA / "below_recommended_windy.json"
rc, out, _ = run(BW)
m = re.search(r"for a nominal margin of 1\.5 calibres, move the CG ([\d.]+) mm forward", out)
check("nominal: the change named is for the nominal margin, by hand 8.47 mm",
      m and abs(float(m.group(1)) - (1.5 - 1.34322) * 54) < 0.01, out)
req = json.loads(BW.read_text())
_, v = one(BW)
req["vehicle"]["mass"]["cg"] += {c["input"]: c["change"]
                                 for c in v["stability"]["uncertainty"]["changes"]}["cg"]
rc, out, _ = run("--format", "json", "-", stdin=json.dumps(req).encode())
after = json.loads(out)["vehicles"][0]["stability"]
check("nominal: the CG change applied gives a nominal margin of 1.5 cal",
      abs(after["min_static_margin_calibers"] - 1.5) < 1e-4, after["min_static_margin_calibers"])

# ---- Exit codes ----
rc, _, _ = run(DATA / "pass_calm.json", DATA / "below_recommended_windy.json")
check("pass + warn: 0", rc == 0, rc)
rc, _, _ = run("--strict", DATA / "pass_calm.json", DATA / "below_recommended_windy.json")
check("pass + warn --strict: 1", rc == 1, rc)
rc, _, _ = run("--strict", DATA / "pass_calm.json")
check("pass --strict: 0", rc == 0, rc)
rc, _, _ = run(DATA / "pass_calm.json", DATA / "unstable.json")
check("pass + fail: 1", rc == 1, rc)
rc, _, _ = run(DATA / "unstable.json", DATA / "bad_vehicle.json")
check("fail + bad input: 2", rc == 2, rc)
for bad in ("bad_vehicle", "bad_json", "bad_cg_position"):
    rc, v = one(DATA / f"{bad}.json")
    check(f"{bad}: exit 2", rc == 2, rc)
    check(f"{bad}: verdict error with errors", v.get("verdict") == "error" and v.get("errors"), v)
_, v = one(DATA / "bad_cg_position.json")
check("bad cg position: pointer", v["errors"][0]["pointer"] == "/flight/cg_positions/1" and
      v["errors"][0]["rule"] == "outside_vehicle", v["errors"])
rc, out, _ = run(DATA / "no-such-file.json")
check("missing file: 2", rc == 2 and "cannot read" in out, out)
rc, out, err = run()
check("no file: 2 with usage", rc == 2 and "usage" in err, err)
for args in (["--min-margin", "abc"], ["--min-margin"], ["--stage", "3"], ["--profile", "gale"],
             ["--format", "xml"], ["--bogus"], ["--strict=yes"]):
    rc, _, err = run(*args, DATA / "pass_calm.json")
    check(f"bad option {args}: 2", rc == 2 and err, (rc, err))
rc, out, _ = run("--help")
check("--help: 0", rc == 0 and "--min-margin" in out and "exit status" in out)
rc, out, _ = run("-", stdin=(DATA / "pass_calm.json").read_bytes())
check("stdin", rc == 0 and "-: PASS" in out, out)
# below_minimum's nominal 0.806 cal less its band 0.514 (Barrowman's subsonic
# validation error) is 0.292 cal, under 0.5 too: the minimum of 0.5 passes
# the nominal margin only (issue 15: the worst case is the default).
rc, out, _ = run("--min-margin=0.5", "--nominal", DATA / "below_minimum.json")
check("--opt=value form", rc == 0, out)

# ---- Flags override the file ----
_, v = one(DATA / "below_minimum.json", "--min-margin", "0.5", "--nominal")
check("--min-margin 0.5: no longer under the minimum",
      "MARGIN_BELOW_MINIMUM" not in codes(v) and v["verdict"] == "warn", sorted(codes(v)))
_, w = one(DATA / "below_minimum.json", "--min-margin", "0.5")
st = w["stability"]
check("--min-margin 0.5: the worst case 0.806 - 0.514 = 0.292 still under it",
      "MARGIN_BELOW_MINIMUM" in codes(w) and w["verdict"] == "fail" and
      abs(st["worst_case_margin_calibers"] - 0.292) < 5e-4 and
      abs(st["min_static_margin_calibers"] - st["band_calibers"] -
          st["worst_case_margin_calibers"]) < 1e-5, st.get("worst_case_margin_calibers"))
check("--min-margin in the thresholds",
      v["stability"]["thresholds"]["min_margin_calibers"] == 0.5)
_, v = one(DATA / "pass_recommended_calm.json", "--profile", "windy")
check("--profile windy over the file's calm", "MARGIN_BELOW_RECOMMENDED" in codes(v), codes(v))
_, v = one(DATA / "below_recommended_windy.json", "--stage", "2")
check("--stage 2: windy asks 1.0", v["verdict"] == "pass", v["verdict"])
_, v = one(DATA / "pass_calm.json", "--recommended-margin", "3")
check("--recommended-margin 3", "MARGIN_BELOW_RECOMMENDED" in codes(v) and
      v["stability"]["recommendation"]["overridden"] is True)
_, v = one(DATA / "pass_calm.json", "--weathercock", "2")
check("--weathercock 2", "MARGIN_WEATHERCOCK" in codes(v))
_, v = one(DATA / "pass_calm.json", "--peak-mach", "1.3")
check("--peak-mach 1.3: beyond the sweep", "PEAK_MACH_BEYOND_SWEEP" in codes(v) and
      v["stability"]["recommendation"]["governing_profile"] == "transonic", sorted(codes(v)))
_, v = one(DATA / "pass_calm.json", "--peak-mach", "0.5")
check("--peak-mach 0.5: the envelope", v["stability"]["envelope"]["mach_points"] == 5,
      v["stability"]["envelope"])
_, v = one(DATA / "pass_calm.json", "--peak-altitude", "12000")
check("--peak-altitude 12000: jetstream",
      v["stability"]["recommendation"]["governing_profile"] == "jetstream")
_, v = one(DATA / "pass_calm.json", "--wind-speed", "8", "--rail-exit-speed", "20")
check("--wind-speed/--rail-exit-speed", "GUST_ANGLE_HIGH" in codes(v) and
      abs(v["stability"]["gust"]["angle_deg"] - 21.8014) < 1e-3, v["stability"].get("gust"))
_, v = one(DATA / "gust_angle_high.json", "--gust-limit", "15")
check("--gust-limit 15", "GUST_ANGLE_HIGH" not in codes(v))
_, v = one(DATA / "slender.json", "--slender-calibers", "30")
check("--slender-calibers 30", "SLENDER_VEHICLE" not in codes(v))
# The same thresholds from the request's flight object.
req = json.loads((DATA / "below_minimum.json").read_text())
req["flight"] = {"min_margin_calibers": 0.5, "verdict_margin": "nominal"}
rc, out, _ = run("--format", "json", "-", stdin=json.dumps(req).encode())
v = json.loads(out)["vehicles"][0]
check("flight.min_margin_calibers", "MARGIN_BELOW_MINIMUM" not in codes(v), sorted(codes(v)))
check("flight.verdict_margin", v["stability"]["verdict_margin"] == "nominal")
req["flight"] = {"min_margin_calibers": 0.5, "bogus": 1}
rc, out, _ = run("--format", "json", "-", stdin=json.dumps(req).encode())
v = json.loads(out)["vehicles"][0]
check("flight: unknown field rejected", rc == 2 and v["errors"][0]["pointer"] == "/flight/bogus",
      v)
for field, value in (("stage", 3), ("profile", "gale"), ("peak_mach", -1), ("cg_positions", []),
                     ("gust_limit_deg", 0), ("damping_speed", 0), ("slender_calibers", 0)):
    req["flight"] = {field: value}
    rc, out, _ = run("--format", "json", "-", stdin=json.dumps(req).encode())
    v = json.loads(out)["vehicles"][0]
    check(f"flight.{field} = {value!r} rejected", rc == 2 and
          v["errors"][0]["pointer"].startswith(f"/flight/{field}"), v.get("errors"))

# ---- Text ----
files = [DATA / "pass_calm.json", DATA / "below_recommended_windy.json",
         DATA / "unstable.json", DATA / "bad_vehicle.json"]
rc, out, _ = run(*files)
check("text: exit 2", rc == 2)
check("text: a line per vehicle", all(re.search(rf"^{re.escape(str(f))}: (PASS|WARN|FAIL|ERROR)",
                                                out, re.M) for f in files), out)
check("text: verdicts", f"{files[0]}: PASS" in out and f"{files[1]}: WARN" in out and
      f"{files[2]}: FAIL" in out and f"{files[3]}: ERROR" in out)
check("text: summary", "4 vehicles: 1 pass, 1 warn, 1 fail, 1 bad input; exit status 2" in out,
      out[-300:])
check("text: reasons with code and pointer",
      "error MARGIN_NEGATIVE at /vehicle/mass/cg:" in out)
check("text: damping says single-plane", "single-plane: underestimates the damping" in out)
check("text: the input error", "error invalid_vehicle at /vehicle/fin_sets/0/span" in out)

# ---- JSON ----
rc, doc = check_json(*files)
check("json: top level", doc.get("verdict") == "error" and doc.get("exit_status") == 2 and
      doc.get("strict") is False and doc.get("counts") == {"vehicles": 4, "pass": 1, "warn": 1,
                                                          "fail": 1, "error": 1}, doc.get("counts"))
check("json: files in order", [v["file"] for v in doc["vehicles"]] == [str(f) for f in files])
rc, doc = check_json(DATA / "no-such-file.json")
e = doc["vehicles"][0]
check("json: unreadable file", e["verdict"] == "error" and e["error"]["code"] == "unreadable_file",
      e)

# ---- JUnit ----
ISO = re.compile(r"^\d{4}-\d{2}-\d{2}T\d{2}:\d{2}:\d{2}$")
DECIMAL = re.compile(r"^-?\d+(\.\d+)?$")
rc, out, _ = run("--format", "junit", *files, env={"SOURCE_DATE_EPOCH": "1700000000"})
check("junit: exit 2", rc == 2)
try:
    root = ET.fromstring(out)
except ET.ParseError as e:
    root = None
    check("junit: well-formed XML", False, f"{e}: {out[:500]}")
if root is not None:
    # The JUnit schema (Apache Ant's format, windyroad JUnit.xsd): <testsuites>
    # (no attributes) of <testsuite> with the required attributes name,
    # timestamp, hostname, tests, failures, errors, time, and in an aggregate
    # document id and package; children in order: properties, testcase*,
    # system-out, system-err; <testcase name classname time> with at most one
    # of skipped, error, failure, which need a type. A checked vehicle's test
    # case also has its own properties (first) and system-out (last), as
    # Jenkins, GitLab and pytest's writer have them.
    check("junit: root", root.tag == "testsuites" and not root.attrib, root.attrib)
    suites = list(root)
    check("junit: one testsuite", len(suites) == 1 and suites[0].tag == "testsuite")
    s = suites[0]
    for a in ("name", "timestamp", "hostname", "tests", "failures", "errors", "time", "id",
              "package"):
        check(f"junit: testsuite@{a}", a in s.attrib and s.attrib[a] != "", s.attrib)
    check("junit: timestamp from SOURCE_DATE_EPOCH", s.get("timestamp") == "2023-11-14T22:13:20",
          s.get("timestamp"))
    check("junit: timestamp form", ISO.match(s.get("timestamp", "")))
    check("junit: integers", all(re.fullmatch(r"\d+", s.get(a, "")) for a in
                                 ("tests", "failures", "errors", "id")))
    check("junit: time decimal", DECIMAL.match(s.get("time", "")))
    tags = [c.tag for c in s]
    check("junit: child order", tags[0] == "properties" and tags[-2:] == ["system-out",
                                                                          "system-err"] and
          all(t == "testcase" for t in tags[1:-2]), tags)
    for p in s.find("properties"):
        check("junit: property", p.tag == "property" and p.get("name") and "value" in p.attrib)
    cases = s.findall("testcase")
    check("junit: a test case per file", len(cases) == len(files) == int(s.get("tests")))
    for c in cases:
        check("junit: testcase attributes", c.get("name") and c.get("classname") and
              DECIMAL.match(c.get("time", "")), c.attrib)
        kids = [k.tag for k in c if k.tag not in ("properties", "system-out")]
        check("junit: at most one outcome", len(kids) <= 1 and
              set(kids) <= {"failure", "error", "skipped"}, kids)
        tags_c = [k.tag for k in c]
        check("junit: testcase child order", tags_c in (kids, ["properties", *kids, "system-out"]),
              tags_c)
        for k in c:
            if k.tag in ("failure", "error"):
                check("junit: outcome type", k.get("type"), k.attrib)
    outcome = {c.get("name").split(" (")[0]: [k.tag for k in c
                                              if k.tag not in ("properties", "system-out")]
               for c in cases}
    check("junit: pass has none", outcome[str(files[0])] == [])
    check("junit: warn passes without --strict", outcome[str(files[1])] == [])
    check("junit: fail is a failure", outcome[str(files[2])] == ["failure"])
    check("junit: bad input is an error", outcome[str(files[3])] == ["error"])
    check("junit: counts", s.get("failures") == "1" and s.get("errors") == "1")
    f = [c for c in cases if c.get("name").startswith(str(files[2]))][0].find("failure")
    check("junit: failure type is the first reason", f.get("type") == "MARGIN_NEGATIVE", f.attrib)
    check("junit: system-out holds the report", "aerod check: 4 vehicles" in
          (s.find("system-out").text or ""))
    check("junit: the report's exit status is the command's", "; exit status 2\n" in
          (s.find("system-out").text or ""), (s.find("system-out").text or "")[-200:])
    # A warn vehicle passes, but its warnings are in its test case: the
    # verdict and one "warning" property per warning, and the same lines
    # (severity, code, pointer, message; the text report's) in its system-out,
    # the text report's lines for it; every warning of `--format json` is
    # among them.
    _, text_out, _ = run(files[1])
    want = [l[2:] for l in text_out.splitlines()
            if re.match(r"^  (error|warning|info) [A-Z_]+ at ", l)]
    _, jdoc = check_json(files[1])
    jwarn = [f"{w['severity']} {w['code']} at {w['pointer'] or '/'}: {w['message']}"
             for w in jdoc["vehicles"][0]["warnings"] if w["severity"] != "info"]
    check("junit: the warn vehicle has a warning", jwarn and set(jwarn) <= set(want) and
          any(" MARGIN_BELOW_RECOMMENDED at /vehicle/mass/cg: " in w for w in want),
          (jwarn, want))
    warn_case = [c for c in cases if c.get("name").startswith(str(files[1]))][0]
    props = warn_case.find("properties")
    check("junit: warn case has properties", props is not None)
    if props is not None:
        pairs = [(q.get("name"), q.get("value")) for q in props]
        check("junit: warn case verdict property", pairs[:1] == [("verdict", "warn")], pairs)
        check("junit: warn case warning properties",
              [v for n, v in pairs[5:]] == want and all(n == "warning" for n, _ in pairs[5:]),
              pairs)
        # the margins (issue 15): 1.34322 nominal less the band 0.5144 (Barrowman's
        # subsonic validation error) = 0.82882, and which one the verdict read
        margins = dict(pairs[1:5])
        check("junit: margin properties",
              list(margins) == ["static_margin_calibers", "worst_case_margin_calibers",
                                "band_calibers", "verdict_margin"] and
              abs(float(margins["static_margin_calibers"]) - float(margins["band_calibers"]) -
                  float(margins["worst_case_margin_calibers"])) < 2e-6 and
              margins["band_calibers"] == "0.5144" and margins["verdict_margin"] == "nominal",
              margins)
    sysout = warn_case.find("system-out")
    check("junit: warn case system-out has a line per warning",
          sysout is not None and (sysout.text or "").splitlines() == want,
          sysout is not None and sysout.text)
    pass_case = [c for c in cases if c.get("name").startswith(str(files[0]))][0]
    check("junit: pass case verdict property",
          pass_case.find("properties/property").attrib == {"name": "verdict", "value": "pass"})
    bad_case = [c for c in cases if c.get("name").startswith(str(files[3]))][0]
    check("junit: bad input case has no warnings", [k.tag for k in bad_case] == ["error"])
rc, out, _ = run("--format", "junit", "--verbose", files[1])
c = ET.fromstring(out).find("testsuite/testcase")
check("junit --verbose: the info notes too",
      any(l.startswith("info FIN_MODEL_GENERAL at /vehicle/fin_sets/0: ")
          for l in (c.find("system-out").text or "").splitlines()), out[:3000])
rc, out, _ = run("--format", "junit", "--strict", files[1])
root = ET.fromstring(out)
c = root.find("testsuite/testcase")
check("junit --strict: warn is a failure", rc == 1 and c.find("failure") is not None and
      root.find("testsuite").get("failures") == "1")

# ---- GitHub annotations ----
ANNOT = re.compile(r"^::(error|warning|notice) file=([^,:]+)(?:,line=(\d+))?,title=([^:]+)::(.+)$")
rc, out, _ = run("--format", "github", DATA / "hybrid_cg_aft.json", DATA / "gust_angle_high.json",
                 DATA / "bad_vehicle.json", DATA / "bad_json.json")
check("github: exit 2", rc == 2)
lines = out.splitlines()
annots = [ANNOT.match(l) for l in lines if l.startswith("::")]
check("github: every command well formed", annots and all(annots),
      [l for l in lines if l.startswith("::") and not ANNOT.match(l)])
annots = [m for m in annots if m]


def annotation(file, title):
    got = [m for m in annots if m.group(2) == str(file) and m.group(4).endswith(title)]
    return got[0] if got else None


def line_of(path, needle):
    for i, l in enumerate(path.read_text().splitlines(), 1):
        if needle in l:
            return i
    return 0


m = annotation(DATA / "hybrid_cg_aft.json", "MARGIN_BELOW_MINIMUM")
check("github: ::error for a fail reason", m and m.group(1) == "error", m and m.group(0))
check("github: line of /flight/cg_positions/3",
      m and int(m.group(3)) == line_of(DATA / "hybrid_cg_aft.json", '"cg_positions"'),
      m and m.group(0))
check("github: the message has the numbers and the pointer",
      m and "calibres" in m.group(5) and m.group(5).endswith("(/flight/cg_positions/3)"))
m = annotation(DATA / "gust_angle_high.json", "GUST_ANGLE_HIGH")
check("github: ::warning for a warn reason", m and m.group(1) == "warning", m and m.group(0))
check("github: line of /launch/rail_exit_speed",
      m and int(m.group(3)) == line_of(DATA / "gust_angle_high.json", '"rail_exit_speed"'))
m = annotation(DATA / "bad_vehicle.json", "invalid_vehicle")
check("github: ::error for bad input", m and m.group(1) == "error")
check("github: line of the bad span",
      m and int(m.group(3)) == line_of(DATA / "bad_vehicle.json", '"span": 0'), m and m.group(0))
m = annotation(DATA / "bad_json.json", "invalid_json")
check("github: line of the JSON syntax error",
      m and int(m.group(3)) == line_of(DATA / "bad_json.json", ",,"), m and m.group(0))
check("github: no info by default", not any(m.group(1) == "notice" for m in annots))
check("github: summary line", lines[-1].startswith("aerod check: 4 vehicles"))
rc, out, _ = run("--format", "github", "--strict", DATA / "gust_angle_high.json")
check("github --strict: warn reasons are errors", rc == 1 and
      "::error file=" in out and "GUST_ANGLE_HIGH" in out, out)
rc, out, _ = run("--format", "github", "--verbose", DATA / "pass_calm.json")
check("github --verbose: notices", rc == 0 and "::notice file=" in out and
      "DAMPING_SINGLE_PLANE" in out, out)
# Escapes of the workflow command format.
req = json.loads((DATA / "unstable.json").read_text())
tmp = pathlib.Path(os.environ.get("TMPDIR", "/tmp")) / f"aerod check, 50% {os.getpid()}.json"
tmp.write_text(json.dumps(req))
try:
    rc, out, _ = run("--format", "github", tmp)
    check("github: file property escaped",
          f"file={str(tmp).replace('%', '%25').replace(',', '%2C')}" in out, out[:300])
finally:
    tmp.unlink()


# ---- POST /v1/check is `aerod check --format json` for one vehicle ----
def start():
    p = subprocess.Popen([AEROD, "serve", "--port", "0", "--quiet"], stderr=subprocess.PIPE,
                         text=True)
    deadline = time.monotonic() + 10
    while time.monotonic() < deadline:
        m = re.search(r"listening on \S+:(\d+)", p.stderr.readline())
        if m:
            return p, int(m.group(1))
    p.kill()
    raise SystemExit("daemon did not start")


def post(port, path, body, method="POST"):
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=10)
    try:
        c.request(method, path, body=body, headers={"Content-Type": "application/json"})
        r = c.getresponse()
        return r.status, r.getheader("Allow"), r.read()
    finally:
        c.close()


ALL_BLOCKS = "summary,vehicle,barrowman,extended,drag,stability,warnings,uncertainty"
daemon, port = start()
try:
    for name in ("pass_calm", "unstable", "hybrid_cg_aft", "below_recommended_windy"):
        body = (DATA / f"{name}.json").read_bytes()
        status, _, reply = post(port, "/v1/check", body)
        _, cli = one(DATA / f"{name}.json")
        cli.pop("file", None)
        check(f"POST /v1/check {name}: 200", status == 200, status)
        check(f"POST /v1/check {name}: same as the CLI", json.loads(reply) == cli)
        # check always computes the margins' sensitivities; analyze when asked
        status, _, reply = post(port, "/v1/analyze?min_severity=info&include=" + ALL_BLOCKS, body)
        a = json.loads(reply)
        check(f"analyze {name}: the stability block", a.get("stability") == cli["stability"])
        # analyze also runs the drag build-up, whose notes check does not need
        drag = {"DRAG_FLIGHT_AVERAGE", "NOSE_WAVE_DRAG_EQUIVALENT_CONE", "FIN_THICKNESS_MISSING",
                "FINS_FRONTAL_AREA", "DRAG_ABOVE_GENERIC"}
        check(f"analyze {name}: the warnings",
              [w for w in a.get("warnings", []) if w["code"] not in drag] == cli["warnings"])
        # By default analyze withholds the infos, and says how many.
        status, _, reply = post(port, "/v1/analyze", body)
        quiet = json.loads(reply)
        infos = [w for w in a["warnings"] if w["severity"] == "info"]
        check(f"analyze {name}: infos withheld by default, and counted",
              quiet["warnings"] == [w for w in a["warnings"] if w["severity"] != "info"] and
              quiet["summary"]["warnings"]["withheld"] == len(infos) and
              quiet["summary"]["warnings"]["info"] == len(infos),
              quiet["summary"]["warnings"])
        check(f"analyze {name}: the summary's margin is the verdict's",
              quiet["summary"].get("verdict") == cli["verdict"] and
              quiet["summary"]["static_margin"]["calibers"] ==
              cli["stability"]["min_static_margin_calibers"], quiet["summary"])
    for ex in EXAMPLES:
        status, _, reply = post(port, "/v1/check", ex.read_bytes())
        check(f"POST /v1/check {ex.name}", status == 200 and
              json.loads(reply)["verdict"] in ("pass", "warn"), status)
    status, _, reply = post(port, "/v1/check", (DATA / "bad_vehicle.json").read_bytes())
    err = json.loads(reply)
    check("POST /v1/check bad vehicle: 400", status == 400 and
          err["error"]["pointer"] == "/vehicle/fin_sets/0/span", (status, err))
    _, cli = one(DATA / "bad_vehicle.json")
    check("POST /v1/check bad vehicle: the CLI's errors", cli["errors"] == err["errors"])
    status, allow, _ = post(port, "/v1/check", None, "GET")
    check("GET /v1/check: 405 with Allow", status == 405 and "POST" in (allow or ""), status)
    status, _, reply = post(port, "/v1/analyze?min_severity=info",
                            (DATA / "no_cg.json").read_bytes())
    a = json.loads(reply)
    check("analyze without a CG: no stability block, NO_CG among the warnings",
          "stability" not in a and "NO_CG" in codes(a), sorted(codes(a)))
finally:
    daemon.terminate()
    code = daemon.wait(timeout=15)
    check("daemon exits 0", code == 0, code)

finish()
