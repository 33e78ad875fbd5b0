"""Issue 15 over HTTP: the design's tolerances (vehicle.tolerances) and
flight.verdict_margin in the request; out-of-range or meaningless
tolerances are a 4xx naming the field and the rule broken; the worst-case
margin and its band in the reply, checked by hand against the reply's own
sensitivities and the tolerances; which margin the verdict reads; and
`include: ["uncertainty"]` asking for the sensitivities. Every reply is
validated against schemas/ by the harness."""

import json
import math
import os

from harness import request

JSON = {"Content-Type": "application/json"}


def example(ctx, name="alpha3.json"):
    with open(os.path.join(ctx.data_dir, name), encoding="utf-8") as f:
        return json.load(f)


def post(ctx, doc, route="/v1/analyze", query=""):
    return request(ctx.shared().port, "POST", route + query, json.dumps(doc).encode(), JSON)


def with_tolerances(ctx, tolerances, name="alpha3.json"):
    doc = example(ctx, name)
    doc["vehicle"]["tolerances"] = tolerances
    return doc


def test_tolerance_over_the_limit_is_400(ctx):
    """alpha3.json is in mm: the limit 0.1 m is 100 mm; every bad field is named."""
    for field in ("cg", "fin_position", "fin_span", "fin_thickness"):
        for route in ("/v1/analyze", "/v1/validate", "/v1/check"):
            r = post(ctx, with_tolerances(ctx, {field: 100.5}), route)
            got = ctx.check_error(r, 400, "out_of_range", "/vehicle/tolerances/" + field)
            assert "[0, 100]" in got["error"]["message"], got
    # 100 mm is at the limit and accepted
    r = post(ctx, with_tolerances(ctx, {"cg": 100}))
    assert r.status == 200, r.body[:300]


def test_negative_tolerance_is_400(ctx):
    r = post(ctx, with_tolerances(ctx, {"fin_span": -1, "cg": 2}))
    doc = ctx.check_error(r, 400, "out_of_range", "/vehicle/tolerances/fin_span")
    assert [e["pointer"] for e in doc["errors"]] == ["/vehicle/tolerances/fin_span"], doc


def test_tolerance_limit_in_the_request_unit(ctx):
    """contract_example.json is in metres: 0.1 passes, 0.11 is over."""
    assert post(ctx, with_tolerances(ctx, {"fin_position": 0.1}, "contract_example.json")).status \
        == 200
    r = post(ctx, with_tolerances(ctx, {"fin_position": 0.11}, "contract_example.json"))
    ctx.check_error(r, 400, "out_of_range", "/vehicle/tolerances/fin_position")


def test_thickness_tolerance_without_thickness_is_400(ctx):
    doc = with_tolerances(ctx, {"fin_thickness": 0.2})
    del doc["vehicle"]["fin_sets"][0]["thickness"]
    for route in ("/v1/analyze", "/v1/validate"):
        got = ctx.check_error(post(ctx, doc, route), 400, "invalid_vehicle",
                              "/vehicle/tolerances/fin_thickness")["error"]
        assert got["rule"] == "no_fin_thickness", got


def test_mass_tolerance_and_wrong_types_are_400(ctx):
    """No mass tolerance (the margin depends on the CG, not the mass)."""
    ctx.check_error(post(ctx, with_tolerances(ctx, {"mass": 0.001})), 400, "unknown_field",
                    "/vehicle/tolerances/mass")
    ctx.check_error(post(ctx, with_tolerances(ctx, {"cg": "2"})), 400, "wrong_type",
                    "/vehicle/tolerances/cg")
    ctx.check_error(post(ctx, with_tolerances(ctx, [1])), 400, "wrong_type",
                    "/vehicle/tolerances")


def test_verdict_margin_values(ctx):
    doc = example(ctx)
    doc["flight"] = {"verdict_margin": "nominal"}
    assert post(ctx, doc).status == 200
    doc["flight"] = {"verdict_margin": "worst"}
    got = ctx.check_error(post(ctx, doc), 400, "invalid_value", "/flight/verdict_margin")
    assert "worst_case" in got["error"]["message"], got


# Barrowman's mean |CP error| against the measurements below Mach 0.8
# (validation/bounds.json), in calibres: its method band at Mach 0.
BARROWMAN_SUBSONIC = 0.5144


def test_worst_case_by_hand(ctx):
    """alpha3.json (mm, d = 24) with tolerances cg 2, fin_span 1, fin_position
    1.5 mm. At Barrowman's point the band is the root-sum-square of its method
    band 0.5144 cal and each tolerance times the reply's d(margin)/d(input)
    (cal/mm; the CG's is -1/24 exactly): worst = nominal - band."""
    doc = with_tolerances(ctx, {"cg": 2, "fin_span": 1, "fin_position": 1.5})
    r = post(ctx, doc)
    assert r.status == 200, r.body[:300]
    full = r.json()
    st = full["stability"]
    u = st["uncertainty"]
    sens = u["sensitivities"]
    assert abs(sens["cg"][0] + 1 / 24) < 1e-7, sens["cg"]
    assert u["tolerances"] == {"cg": 2, "fin_span": 1, "fin_position": 1.5}, u["tolerances"]
    assert u["points"]["method"][0] == "barrowman" and u["points"]["mach"][0] == 0
    nominal = full["barrowman"]["static_margin_calibers"]
    assert u["points"]["margin_calibers"][0] == nominal, (u["points"], nominal)
    band = math.sqrt(BARROWMAN_SUBSONIC ** 2 + (2 * sens["cg"][0]) ** 2 +
                     (1 * sens["fin_span"][0]) ** 2 + (1.5 * sens["fin_position"][0]) ** 2)
    assert abs(u["points"]["band_calibers"][0] - band) < 2e-6, (u["points"]["band_calibers"], band)
    assert abs(u["points"]["worst_case_calibers"][0] - (nominal - band)) < 2e-5
    # each extended point likewise: its own method band (the larger source)
    pts = u["points"]
    for k in range(1, len(pts["mach"])):
        b = math.sqrt(pts["method_band_calibers"][k] ** 2 + (2 * sens["cg"][k]) ** 2 +
                      (1 * sens["fin_span"][k]) ** 2 + (1.5 * sens["fin_position"][k]) ** 2)
        assert abs(pts["band_calibers"][k] - b) < 2e-5, (k, pts["band_calibers"][k], b)
        assert abs(pts["worst_case_calibers"][k] - (pts["margin_calibers"][k] - b)) < 3e-5
    # the lowest worst case is the one the stability block and the summary report
    k = min(range(len(pts["mach"])), key=lambda i: pts["worst_case_calibers"][i])
    assert st["worst_case_margin_calibers"] == pts["worst_case_calibers"][k]
    assert st["band_calibers"] == pts["band_calibers"][k]
    assert (st["worst_case_method"], st["worst_case_at_mach"]) == (pts["method"][k],
                                                                    pts["mach"][k])
    sm = full["summary"]["static_margin"]
    assert (sm["worst_case_calibers"], sm["band_calibers"], sm["verdict_margin"]) == (
        st["worst_case_margin_calibers"], st["band_calibers"], "worst_case"), sm
    assert st["verdict_margin"] == "worst_case"
    # cp in the request's unit: the Barrowman CP of the barrowman block
    assert pts["cp"][0] == full["barrowman"]["cp"], (pts["cp"][0], full["barrowman"]["cp"])


def test_verdict_on_worst_or_nominal(ctx):
    """A recommended margin of 3 cal: alpha3's nominal 3.17 passes it, its
    worst case 3.17 - 0.5144 = 2.65 does not (warn, the finding's value the
    worst case); with verdict_margin nominal it passes."""
    doc = example(ctx)
    doc["flight"] = {"recommended_margin_calibers": 3}
    st = post(ctx, doc).json()["stability"]
    nominal = st["min_static_margin_calibers"]
    assert abs(st["worst_case_margin_calibers"] - (nominal - BARROWMAN_SUBSONIC)) < 2e-5, st
    assert st["verdict"] == "warn", st["verdict"]
    reasons = [w for w in st["reasons"] if w["code"] == "MARGIN_BELOW_RECOMMENDED"]
    assert len(reasons) == 1 and "worst-case static margin is 2.65 calibres" in \
        reasons[0]["message"] and "nominal 3.17" in reasons[0]["message"], st["reasons"]
    doc["flight"]["verdict_margin"] = "nominal"
    st = post(ctx, doc).json()["stability"]
    assert st["verdict_margin"] == "nominal"
    assert not [w for w in st["reasons"] if w["code"].startswith("MARGIN_")], st["reasons"]


def test_sensitivities_only_when_needed(ctx):
    """alpha3.json (no tolerance, worst case 2.65 over 1 cal): no perturbed
    analysis by default; `include: ["uncertainty"]` (or the query) asks for
    them, and gives the stability block alone."""
    doc = example(ctx)
    u = post(ctx, doc).json()["stability"]["uncertainty"]
    assert "sensitivities" not in u and "changes" not in u and "tolerances" not in u, u.keys()
    assert u["propagation"] == "linear" and u["combination"] == "root_sum_square"
    assert u["step_calibers"] == 0.001
    asked = post(ctx, dict(doc, include=["uncertainty"])).json()
    assert list(asked) == ["units", "stability"], list(asked)
    sens = asked["stability"]["uncertainty"]["sensitivities"]
    assert set(sens) == {"cg", "fin_span", "root_chord", "fin_position", "nose_length"}, sens
    # more span or fins further aft: more margin
    assert all(x > 0 for x in sens["fin_span"] + sens["fin_position"]), sens
    q = post(ctx, doc, query="?include=summary,stability,uncertainty").json()
    assert "sensitivities" in q["stability"]["uncertainty"]


def tests(ctx):
    return [(name, fn) for name, fn in globals().items() if name.startswith("test_")]
