"""Issue 15 over HTTP: the design's tolerances (vehicle.tolerances) and
flight.verdict_margin in the request; out-of-range or meaningless
tolerances are a 4xx naming the field and the rule broken."""

import json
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


def tests(ctx):
    return [(name, fn) for name, fn in globals().items() if name.startswith("test_")]
