#!/usr/bin/python3
"""The page at GET / in a real headless Chromium (Debian's), against a real
`aerod serve` on loopback: it opens analysed, a known vehicle typed into
it shows the API's numbers, marks and plots, a bad field shows its error
at that field, and nothing is logged as an error. Screenshots at phone and
desktop widths go to ARTEFACTS.

usage: test_page.py AEROD SOURCE_DIR ARTEFACTS [CHROMIUM]
Every number compared is the API's own reply to the same request (checked
against schemas/), read with an independent HTTP client."""

import copy
import json
import os
import re
import shutil
import signal
import sys
import traceback

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "daemon"))
sys.dont_write_bytecode = True

import harness  # noqa: E402
from cdp import Browser  # noqa: E402

SUITE_SECONDS = 120
DESKTOP = (1280, 900)
PHONE = (375, 812)
PAGE_WEIGHT_GOAL = 100 * 1000  # bytes, uncompressed, everything the page loads
JSON = {"Content-Type": "application/json"}
READY = ("document.querySelector('#verdict-text') && document.querySelector('#side-view svg')"
         " && document.getElementById('status').textContent.startsWith('Analysed')")
# The only errors a bad field may log: the browser's note of the 400s
# themselves (the page asks for the analysis and the pictures at once).
EXPECTED_400 = re.compile(r"^log \(network\): .*status of 400 .* http://127\.0\.0\.1:\d+/v1/(analyze\?min_severity=info|render)$")


def api(port, path, doc):
    r = harness.request(port, "POST", path, json.dumps(doc).encode(), JSON)
    return r.status, r.json()


def wait_analysed(b, previous=None):
    """Until the page shows a new analysis (its status line changes)."""
    b.wait_for(READY, 20, "the page's first analysis")
    if previous is not None:
        b.wait_for("document.getElementById('status').textContent !== %s && %s"
                   % (json.dumps(previous), READY), 20, "a new analysis")


def forget_status(b):
    """Replaces the status line with a marker before an edit, so the wait
    sees the next analysis even when its line reads as the last one did
    (same vehicle, same milliseconds)."""
    marker = "(waiting for the test's next analysis)"
    b.evaluate("document.getElementById('status').textContent = %s" % json.dumps(marker))
    return marker


def enter_vehicle(b, doc):
    """Types the request into the JSON view, as a user pasting it would."""
    before = forget_status(b)
    b.evaluate("document.getElementById('json-view').open = true")
    b.type_into("json", json.dumps(doc, indent=2))
    wait_analysed(b, before)


def check_numbers(b, reply):
    """The figures shown are the API's: text to two decimals, data-value exact."""
    cp = b.evaluate("Number(document.getElementById('value-cp-extended').dataset.value)")
    assert cp == reply["extended"]["cp"][0], (cp, reply["extended"]["cp"][0])
    verdict = b.evaluate("[document.getElementById('verdict-text').className,"
                         " document.getElementById('verdict-text').textContent]")
    if "stability" not in reply:  # no CG: no margin to show
        assert verdict[0] == "verdict " and "no CG" in verdict[1], verdict
        assert b.evaluate("document.getElementById('value-margin')") is None
        return
    st = reply["stability"]
    shown = b.evaluate("(() => { const e = document.getElementById('value-margin');"
                       " return [e.textContent, Number(e.dataset.value)]; })()")
    want = st["min_static_margin_calibers"]
    assert shown == ["%.2f cal" % want, want], (shown, want)
    assert verdict[0] == "verdict " + st["verdict"], verdict


def check_marks(b, reply):
    """Each mark's line sits where the API's station falls on the drawing:
    docs/render.md's scale, x = 40 + x_from_tip * 880 / length in the
    drawing's units, taken to the screen by the drawing's own transform."""
    length = reply["vehicle"]["length"]
    marks = {"cp-extended": reply["extended"]["cp"][0], "cp-barrowman": reply["barrowman"]["cp"],
             "cg-launch": reply["stability"]["margins"][0]["cg"]}
    for mark, station in marks.items():
        got = b.evaluate("""(() => {
            const line = document.querySelector('#side-view #%s');
            const svg = line.ownerSVGElement, m = svg.getScreenCTM();
            const r = line.getBoundingClientRect();
            return {screen: r.x + r.width / 2, a: m.a, e: m.e};
        })()""" % mark)
        user = 40 + station * 880 / length
        want = got["a"] * user + got["e"]
        assert abs(got["screen"] - want) <= 1.0, (mark, got, want)


def check_plots(b, reply):
    """Every Mach plot has one point per Mach of the request, at those Machs."""
    machs = reply["extended"]["mach"]
    for plot, series in (("cn_alpha", "extended"), ("cp", "extended"), ("margin", "extended"),
                         ("margin", "extended-burnout"), ("cd", "drag")):
        got = b.evaluate("[...document.querySelectorAll('#plot-%s [id=%s-series-%s] circle')]"
                         ".map(c => Number(c.dataset.mach))" % (plot, plot, series))
        assert got == machs, (plot, series, got, machs)


def linear_map(ticks):
    """The axis's scale from its first and last tick: value -> user units."""
    (v0, p0), (v1, p1) = ticks[0], ticks[-1]
    return lambda v: p0 + (v - v0) * (p1 - p0) / (v1 - v0)


def near(vertices, x, y, tol):
    return any(abs(vx - x) <= tol and abs(vy - y) <= tol for vx, vy in vertices)


def check_headline(b, st):
    """The worst-case margin beside the nominal one, the band, and which
    one the verdict used, as the reply gives them."""
    got = b.evaluate("""(() => {
        const v = (id) => { const e = document.getElementById('value-' + id);
            return e && [e.textContent, Number(e.dataset.value), e.previousElementSibling.textContent]; };
        const note = document.getElementById('band-note');
        return {nominal: v('margin'), worst: v('margin-worst'), band: v('margin-band'),
                verdict: document.getElementById('verdict-text').textContent,
                note: note.hidden ? null : note.textContent};
    })()""")
    nominal, worst, band = (st["min_static_margin_calibers"], st["worst_case_margin_calibers"],
                            st["band_calibers"])
    assert got["nominal"][:2] == ["%.2f cal" % nominal, nominal], (got, nominal)
    assert got["worst"][:2] == ["%.2f cal" % worst, worst], (got, worst)
    assert got["band"][:2] == ["\u00b1%.2f cal" % band, band], (got, band)
    used, other = ("worst", "nominal") if st["verdict_margin"] == "worst_case" else ("nominal", "worst")
    assert got[used][2].endswith("(the verdict's)") and "verdict" not in got[other][2], got
    assert ("worst-case static margin %.2f cal" % worst) in got["verdict"], got["verdict"]
    assert ("nominal %.2f cal" % nominal) in got["verdict"], got["verdict"]
    word = "worst-case" if used == "worst" else "nominal"
    assert ("The verdict used the %s margin" % word) in got["verdict"], got["verdict"]
    assert got["note"] and "root-sum-square" in got["note"] and word in got["note"], got["note"]


def check_bands(b, reply):
    """The uncertainty drawn, at the reply's numbers. Side view: each CP's
    band spans cp -+ band_calibers x reference diameter, to docs/render.md's
    scale (x = 40 + x_from_tip * 880 / length) taken to the screen, within a
    pixel. Margin plot: at each Mach the band runs from margin - band to
    margin + band (Barrowman's, Mach 0, a strip across the plot), mapped
    through the scale the plot's own tick labels give, within 0.05 units."""
    st = reply["stability"]
    pts = st["uncertainty"]["points"]
    check_headline(b, st)
    length, d = reply["vehicle"]["length"], reply["vehicle"]["reference_diameter"]
    lowest = min(reply["extended"]["mach"])
    marks = {"cp-barrowman-band": pts["method"].index("barrowman"),
             "cp-extended-band": next(i for i, (m, mach) in enumerate(zip(pts["method"], pts["mach"]))
                                      if m == "extended" and mach == lowest)}
    for mark, i in marks.items():
        got = b.evaluate("""(() => {
            const r = document.querySelector('#side-view #%s');
            const m = r.ownerSVGElement.getScreenCTM(), box = r.getBoundingClientRect();
            return {left: box.left, right: box.right, a: m.a, e: m.e};
        })()""" % mark)
        half = pts["band_calibers"][i] * d
        for edge, station in (("left", pts["cp"][i] - half), ("right", pts["cp"][i] + half)):
            want = got["a"] * (40 + station * 880 / length) + got["e"]
            assert abs(got[edge] - want) <= 1.0, (mark, edge, got, want)
    plot = b.evaluate("""(() => {
        const svg = document.querySelector('#plot-margin svg');
        const ticks = (cls, attr) => [...svg.querySelectorAll('text.' + cls)]
            .map(t => [Number(t.textContent), Number(t.previousElementSibling.getAttribute(attr))]);
        const poly = (id) => { const e = svg.querySelector('[id=' + id + ']');
            return e && e.getAttribute('points').split(' ').map(p => p.split(',').map(Number)); };
        return {x: ticks('x-tick', 'x1'), y: ticks('y-tick', 'y1'), ext: poly('margin-band-extended'),
                bar: poly('margin-band-barrowman'), legend: svg.querySelector('[id=margin-legend]').textContent,
                desc: svg.querySelector('desc').textContent};
    })()""")
    mx, my = linear_map(plot["x"]), linear_map(plot["y"])
    for i, (m, mach) in enumerate(zip(pts["method"], pts["mach"])):
        top = pts["margin_calibers"][i] + pts["band_calibers"][i]
        bottom = pts["margin_calibers"][i] - pts["band_calibers"][i]
        if m == "extended":
            for edge in (top, bottom):
                assert near(plot["ext"], mx(mach), my(edge), 0.05), (mach, edge, mx(mach), my(edge), plot["ext"])
        else:  # a strip from the first Mach to the last
            for x in (mx(min(reply["extended"]["mach"])), mx(max(reply["extended"]["mach"]))):
                for edge in (top, bottom):
                    assert near(plot["bar"], x, my(edge), 0.05), (edge, x, my(edge), plot["bar"])
    if 0.3 in pts["mach"]:  # the worked example, printed
        i = pts["mach"].index(0.3)
        print("band at Mach 0.3: margin %g + band %g = %g cal -> y %.2f (ticks %s)" % (
            pts["margin_calibers"][i], pts["band_calibers"][i],
            pts["margin_calibers"][i] + pts["band_calibers"][i],
            my(pts["margin_calibers"][i] + pts["band_calibers"][i]), plot["y"]))
    verdict = "Verdict: worst case" if st["verdict_margin"] == "worst_case" else "Verdict: nominal"
    assert verdict in plot["legend"] and "RSS" in plot["legend"], plot["legend"]
    assert "root-sum-square" in plot["desc"] and ("%.2f cal" % st["worst_case_margin_calibers"]) in plot["desc"], plot["desc"]


def check_no_band(b, port, doc):
    """Without a CG: no margin, so no band anywhere and no worst case shown."""
    bare = copy.deepcopy(doc)
    for key in ("cg", "cg_burnout"):
        bare["vehicle"]["mass"].pop(key, None)
    code, reply = api(port, "/v1/analyze", bare)
    assert code == 200 and "uncertainty" not in reply.get("stability", {}), reply.get("stability")
    enter_vehicle(b, bare)
    check_numbers(b, reply)
    got = b.evaluate("""[document.querySelectorAll('#side-view .band, #side-view [id=caption-band]').length,
        document.querySelector('#plot-margin') === null, document.getElementById('value-margin-worst') === null,
        document.getElementById('band-note').hidden]""")
    assert got == [0, True, True, True], got


def check_old_reply(b, reply):
    """A reply with a CG but none of the uncertainty's fields (a daemon from
    before them), shown by the page's own Results: the figures as before,
    no worst case, no band note, and no error."""
    old = copy.deepcopy(reply)
    for key in ("worst_case_margin_calibers", "worst_case_at_mach", "worst_case_method",
                "band_calibers", "verdict_margin", "uncertainty"):
        old["stability"].pop(key)
    got = b.evaluate("""(async () => {
        const { Results } = await import('/results.js');
        new Results(document.getElementById('results'), () => {}).show(%s);
        const m = document.getElementById('value-margin');
        return [m.previousElementSibling.textContent, Number(m.dataset.value),
                document.getElementById('value-margin-worst') === null,
                document.getElementById('band-note').hidden,
                document.getElementById('verdict-text').textContent];
    })()""" % json.dumps(old))
    want = old["stability"]["min_static_margin_calibers"]
    assert got[:4] == ["Static margin (the verdict's)", want, True, True], got
    assert "worst" not in got[4] and ("static margin %.2f cal" % want) in got[4], got


def check_nominal(b, port, doc):
    """flight.verdict_margin "nominal", with tolerances on the CG and the
    fin span (so the band holds the design's part too): the page says the
    verdict used the nominal margin, and the plot's legend too."""
    nominal = copy.deepcopy(doc)
    nominal.setdefault("flight", {})["verdict_margin"] = "nominal"
    nominal["vehicle"]["tolerances"] = {"cg": 5, "fin_span": 2}
    code, reply = api(port, "/v1/analyze", nominal)
    assert code == 200 and reply["stability"]["verdict_margin"] == "nominal", reply["stability"]
    assert min(reply["stability"]["uncertainty"]["points"]["input_band_calibers"]) > 0, reply["stability"]
    enter_vehicle(b, nominal)
    check_numbers(b, reply)
    check_bands(b, reply)


def check_bad_field(b, port, doc):
    """A negative span: the API's message appears at the span's field."""
    bad = copy.deepcopy(doc)
    bad["vehicle"]["fin_sets"][0]["span"] = -5
    code, err = api(port, "/v1/analyze", bad)
    assert code == 400, code
    message = next(e["message"] for e in err["errors"]
                   if e["pointer"] == "/vehicle/fin_sets/0/span")
    b.type_into("f:/vehicle/fin_sets/0/span", "-5")
    shown = b.wait_for("document.getElementById('e:/vehicle/fin_sets/0/span').textContent",
                       10, "the span's error")
    assert message in shown, (shown, message)
    invalid = b.evaluate("document.getElementById('f:/vehicle/fin_sets/0/span')"
                         ".getAttribute('aria-invalid')")
    assert invalid == "true", invalid
    before = forget_status(b)
    b.type_into("f:/vehicle/fin_sets/0/span", str(doc["vehicle"]["fin_sets"][0]["span"]))
    wait_analysed(b, before)
    assert b.evaluate("document.querySelectorAll('[aria-invalid]').length") == 0


def check_unknown_object(b, port, doc):
    """A key the schema does not know, holding an object, typed into the JSON
    view: the form still draws it, and the API's error shows at it."""
    odd = copy.deepcopy(doc)
    odd["vehicle"]["colour"] = {"shade": "red"}
    code, err = api(port, "/v1/analyze", odd)
    assert code == 400 and err["error"]["pointer"] == "/vehicle/colour", err
    b.evaluate("document.getElementById('json-view').open = true")
    b.type_into("json", json.dumps(odd, indent=2))
    shown = b.wait_for("document.getElementById('e:/vehicle/colour') &&"
                       " document.getElementById('e:/vehicle/colour').textContent", 10,
                       "the unknown key's error")
    assert err["error"]["message"] in shown, (shown, err["error"]["message"])
    enter_vehicle(b, doc)


def check_form_edit(b, port, doc):
    """A form field edited: the JSON view holds the new value and the
    figures are the API's for the edited request."""
    edited = copy.deepcopy(doc)
    edited["vehicle"]["mass"]["cg"] = 160
    before = forget_status(b)
    b.type_into("f:/vehicle/mass/cg", "160")
    wait_analysed(b, before)
    view = json.loads(b.evaluate("document.getElementById('json').value"))
    assert view == edited, view
    code, reply = api(port, "/v1/analyze", edited)
    assert code == 200
    check_numbers(b, reply)
    before = forget_status(b)
    b.type_into("f:/vehicle/mass/cg", str(doc["vehicle"]["mass"]["cg"]))
    wait_analysed(b, before)


def check_import(b, port, design):
    """An OpenRocket file opened: the page shows what POST /v1/import makes of it."""
    with open(design, "rb") as f:
        r = harness.request(port, "POST", "/v1/import", f.read(), {"Content-Type": "application/xml"})
    assert r.status == 200, r.status
    imported = r.json()
    before = forget_status(b)
    b.choose_file("#load", design)
    b.wait_for("document.getElementById('import-note').textContent.startsWith('Imported')", 10,
               "the import note")
    wait_analysed(b, before)
    view = json.loads(b.evaluate("document.getElementById('json').value"))
    assert view == imported, "the JSON view differs from POST /v1/import's reply"
    name = b.evaluate("document.getElementById('f:/vehicle/name').value")
    assert name == imported["vehicle"]["name"], name
    code, reply = api(port, "/v1/analyze", imported)
    assert code == 200
    check_numbers(b, reply)


def check_links(b, reply):
    """A warning's link brings its field into focus."""
    pointer = next(w["pointer"] for w in reply["warnings"] if w.get("pointer", "").count("/") >= 2)
    b.click("#notes a[data-pointer=%s]" % json.dumps(pointer))
    focused = b.wait_for("document.activeElement && document.activeElement.id", 5)
    assert focused.startswith("f:") and pointer.startswith(focused[2:]), (focused, pointer)


def check_labels(b):
    """Every control has an accessible name, and Tab reaches the form."""
    unnamed = b.evaluate("[...document.querySelectorAll('input, select, textarea, button')]"
                         ".filter(e => !(e.labels && e.labels.length) && !e.getAttribute('aria-label')"
                         " && !e.textContent.trim()).map(e => e.id || e.outerHTML.slice(0, 60))")
    assert unnamed == [], unnamed
    b.evaluate("document.activeElement.blur(); window.scrollTo(0, 0)")
    seen = set()
    for _ in range(40):
        b.key("Tab", "Tab", 9)
        seen.add(b.evaluate("document.activeElement.id || document.activeElement.tagName"))
    assert any(s.startswith("f:/vehicle/") for s in seen), sorted(seen)


def page_weight(b):
    """Bytes of the document and every file it loaded (the API's replies apart)."""
    return b.evaluate("""(() => {
        const nav = performance.getEntriesByType('navigation')[0];
        const files = performance.getEntriesByType('resource')
            .filter(r => !/\\/v1\\/(analyze|render|import)/.test(r.name));
        return {total: nav.decodedBodySize + files.reduce((s, r) => s + r.decodedBodySize, 0),
                files: [[nav.name, nav.decodedBodySize]].concat(files.map(r => [r.name, r.decodedBodySize]))};
    })()""")


def check_phone(b, artefacts):
    b.viewport(*PHONE, mobile=True)
    b.wait_for("document.documentElement.clientWidth === %d" % PHONE[0], 5)
    overflow = b.evaluate("document.documentElement.scrollWidth")
    assert overflow <= PHONE[0], "the page is %d px wide at a %d px phone" % (overflow, PHONE[0])
    first = b.evaluate("document.querySelector('#verdict-text').getBoundingClientRect().top")
    assert first < PHONE[1], "the verdict is below the first screen (%d px)" % first
    b.evaluate("window.scrollTo(0, 0)")
    b.screenshot(os.path.join(artefacts, "page-phone-375-first-screen.png"), full_page=False)
    b.screenshot(os.path.join(artefacts, "page-phone-375.png"))
    b.viewport(*DESKTOP)


def test_page(binary, source, artefacts, chromium):
    d = harness.Daemon(binary, ["--threads", "2"])
    b = Browser(chromium, *DESKTOP)
    try:
        b.viewport(*DESKTOP)
        b.navigate("http://127.0.0.1:%d/" % d.port)
        wait_analysed(b)
        weight = page_weight(b)
        with open(os.path.join(source, "web", "example.json"), encoding="utf-8") as f:
            example = json.load(f)
        code, reply = api(d.port, "/v1/analyze", example)
        assert code == 200
        check_numbers(b, reply)
        b.screenshot(os.path.join(artefacts, "page-desktop-1280.png"))

        with open(os.path.join(source, "tests", "data", "alpha3.json"), encoding="utf-8") as f:
            known = json.load(f)
        enter_vehicle(b, known)
        code, reply = api(d.port, "/v1/analyze", known)
        assert code == 200
        check_numbers(b, reply)
        check_marks(b, reply)
        check_plots(b, reply)
        check_bands(b, reply)
        check_old_reply(b, reply)
        check_no_band(b, d.port, known)
        check_nominal(b, d.port, known)
        enter_vehicle(b, known)
        check_labels(b)
        check_links(b, reply)
        check_form_edit(b, d.port, known)
        check_import(b, d.port, os.path.join(source, "tests", "import", "designs",
                                             "single_stage.ork.xml"))
        assert b.errors == [], b.errors
        enter_vehicle(b, known)
        check_bad_field(b, d.port, known)
        check_unknown_object(b, d.port, known)
        unexpected = [e for e in b.errors if not EXPECTED_400.match(e)]
        assert unexpected == [], unexpected
        check_phone(b, artefacts)
        b.viewport(*DESKTOP)
        print("page weight: %d bytes (%s)" % (weight["total"], ", ".join(
            "%s %d" % (name.rsplit("/", 1)[-1] or "/", n) for name, n in weight["files"])))
        assert weight["total"] < PAGE_WEIGHT_GOAL, weight
    finally:
        b.close()
        d.stop()


def test_page_with_cors(binary, source, artefacts, chromium):
    """With --cors-origin naming another site, the page (same origin) works
    as before and nothing is logged as an error."""
    d = harness.Daemon(binary, ["--cors-origin", "https://calculator.example"])
    b = Browser(chromium, *DESKTOP)
    try:
        b.navigate("http://127.0.0.1:%d/" % d.port)
        wait_analysed(b)
        assert b.evaluate("document.querySelectorAll('#plots svg').length") >= 4
        assert b.errors == [], b.errors
    finally:
        b.close()
        d.stop()


def main(argv):
    binary, source, artefacts = argv[1], argv[2], argv[3]
    chromium = argv[4] if len(argv) > 4 else shutil.which("chromium")
    if not chromium:
        print("chromium not found: scripts/deps.sh installs Debian's chromium", file=sys.stderr)
        return 1
    os.makedirs(artefacts, exist_ok=True)
    harness.use_schemas(harness.Schemas(source))
    signal.signal(signal.SIGALRM, lambda *_: (_ for _ in ()).throw(TimeoutError("over %d s" % SUITE_SECONDS)))
    signal.alarm(SUITE_SECONDS)
    failed = 0
    for test in (test_page, test_page_with_cors):
        try:
            test(binary, source, artefacts, chromium)
            print("ok   %s" % test.__name__)
        except Exception:
            failed += 1
            print("FAIL %s\n%s" % (test.__name__, traceback.format_exc()))
        finally:
            harness.kill_all()
    print("screenshots in %s" % artefacts)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
