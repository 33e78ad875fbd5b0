"""The analyze reply's summary (first, the numbers to quote), `include`
(request field, query parameter, command line) choosing the blocks,
`at_mach` rows keyed by Mach, and `min_severity` (infos withheld by
default, and counted). Every summary number is checked against the full
reply's own blocks."""

import json
import os
import subprocess

from harness import request

JSON = {"Content-Type": "application/json"}
BLOCKS = ["summary", "units", "vehicle", "barrowman", "extended", "drag", "stability",
          "warnings"]


def example(ctx, name="alpha3.json"):
    with open(os.path.join(ctx.data_dir, name), encoding="utf-8") as f:
        return json.load(f)


def analyze(ctx, doc, query=""):
    r = request(ctx.shared().port, "POST", "/v1/analyze" + query, json.dumps(doc).encode(), JSON)
    return r


def test_summary_first_and_consistent(ctx):
    for name in sorted(os.listdir(ctx.data_dir)):
        if not name.endswith(".json") or name == "contract_example.json":
            continue
        doc = example(ctx, name)
        r = analyze(ctx, doc, "?min_severity=info")
        assert r.status == 200, (name, r.status)
        assert r.body.startswith(b'{"summary":'), r.body[:40]
        full = r.json()
        assert list(full) == [k for k in BLOCKS if k in full], list(full)
        s, ex = full["summary"], full["extended"]
        lo = min(range(len(ex["mach"])), key=lambda i: ex["mach"][i])
        assert s["launch"] == {"mach": ex["mach"][lo], "cp": ex["cp"][lo],
                               "cp_calibers": s["launch"]["cp_calibers"],
                               "cn_alpha": ex["cn_alpha"][lo], "method": "extended"}, s["launch"]
        # cp / d, to the reply's 6 significant digits
        d = full["vehicle"]["reference_diameter"]
        assert abs(s["launch"]["cp_calibers"] - ex["cp"][lo] / d) <= 1e-5 * ex["cp"][lo] / d
        near = min(range(len(full["drag"]["mach"])),
                   key=lambda i: abs(full["drag"]["mach"][i] - 0.3))
        assert s["drag"] == {"mach": full["drag"]["mach"][near], "cd": full["drag"]["cd"][near]}
        st = full.get("stability")
        if st:
            m = s["static_margin"]
            assert s["verdict"] == st["verdict"]
            assert (m["calibers"], m["percent"], m["method"], m["cg"], m["cg_position"]) == (
                st["min_static_margin_calibers"], st["min_static_margin_percent"], st["method"],
                st["at_cg"], st["cg"]), (m, st)
            assert ("at_mach" in m) == (m["method"] == "extended")
        counts = {sev: sum(w["severity"] == sev for w in full["warnings"])
                  for sev in ("error", "warning", "info")}
        assert s["warnings"] == dict(counts, withheld=0, min_severity="info"), s["warnings"]


def test_min_severity(ctx):
    doc = example(ctx)
    full = analyze(ctx, doc, "?min_severity=info").json()
    infos = sum(w["severity"] == "info" for w in full["warnings"])
    assert infos > 0, "the example should raise info notes"
    quiet = analyze(ctx, doc).json()
    assert quiet["warnings"] == [w for w in full["warnings"] if w["severity"] != "info"]
    assert quiet["summary"]["warnings"]["withheld"] == infos
    assert quiet["summary"]["warnings"]["min_severity"] == "warning"
    errors_only = analyze(ctx, dict(doc, min_severity="error")).json()
    assert errors_only["warnings"] == [w for w in full["warnings"] if w["severity"] == "error"]
    # the query wins over the request's field
    assert analyze(ctx, dict(doc, min_severity="error"), "?min_severity=info").json() == full
    assert len(quiet["warnings"]) < len(full["warnings"])


def test_include(ctx):
    doc = example(ctx)
    short = analyze(ctx, doc, "?include=summary")
    assert short.status == 200 and list(short.json()) == ["summary", "units"], short.body[:200]
    full = analyze(ctx, doc).json()
    assert short.json()["summary"] == full["summary"]
    picked = analyze(ctx, dict(doc, include=["warnings", "drag"])).json()
    assert list(picked) == ["units", "drag", "warnings"], list(picked)
    assert picked["drag"] == full["drag"]
    over = analyze(ctx, dict(doc, include=["drag"]), "?include=barrowman").json()
    assert list(over) == ["units", "barrowman"], list(over)


def test_at_mach(ctx):
    doc = example(ctx)
    r = analyze(ctx, doc, "?include=extended,at_mach,drag")
    full = r.json()
    ex, rows = full["extended"], full["at_mach"]
    text = r.body.decode()
    # keys are the Machs exactly as the reply writes them in extended.mach
    written = text[text.index('"mach":[', text.index('"extended"')) + 8:]
    written = written[:written.index("]")].split(",")
    assert list(rows) == written, (list(rows), written)
    for i, key in enumerate(rows):
        row = rows[key]
        assert row["cp"] == ex["cp"][i] and row["cn_alpha"] == ex["cn_alpha"][i]
        assert row["static_margin_calibers"] == ex["static_margin_calibers"][i]
        assert row["cd"] == full["drag"]["cd"][i]
    assert rows["0.3"]["cp"] == ex["cp"][ex["mach"].index(0.3)]
    # Machs that write alike appear once (no duplicate keys)
    twin = dict(doc, conditions=dict(doc["conditions"], mach=[0.1, 0.1000001, 0.3]))
    r = analyze(ctx, twin, "?include=at_mach")
    assert r.status == 200 and r.body.count(b'"0.1":') == 1, r.body[:300]


def test_include_errors(ctx):
    doc = example(ctx)
    for query in ("?include=", "?include=summary,nope", "?include=summary,", "?min_severity=debug"):
        ctx.check_error(analyze(ctx, doc, query), 400, "out_of_range", "")
    for include, pointer, code in (([], "/include", "out_of_range"),
                                   (["summary", "nope"], "/include/1", "invalid_value"),
                                   (["drag", "drag"], "/include/1", "invalid_value"),
                                   ("summary", "/include", "wrong_type")):
        ctx.check_error(analyze(ctx, dict(doc, include=include)), 400, code, pointer)
    ctx.check_error(analyze(ctx, dict(doc, min_severity="all")), 400, "invalid_value",
                    "/min_severity")


def test_cli_view(ctx):
    """`aerod analyze --include --min-severity` prints what the query gives."""
    path = os.path.join(ctx.data_dir, "alpha3.json")
    cli = subprocess.run([ctx.binary, "analyze", path, "--include", "summary,at_mach",
                          "--min-severity=info"], capture_output=True, timeout=20)
    assert cli.returncode == 0, cli.stderr
    http = analyze(ctx, example(ctx), "?include=summary,at_mach&min_severity=info")
    assert json.loads(cli.stdout) == http.json()
    bad = subprocess.run([ctx.binary, "analyze", path, "--include", "everything"],
                         capture_output=True, timeout=20)
    assert bad.returncode == 2 and b"--include" in bad.stderr, bad.stderr


def tests(ctx):
    return [(name, fn) for name, fn in globals().items() if name.startswith("test_")]
