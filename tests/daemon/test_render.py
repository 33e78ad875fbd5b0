"""POST /v1/render: the pictures as a JSON object of SVG documents (checked
against schemas/render-response.json by the harness), ?image= one of them
as image/svg+xml, the 400 error document for a bad request or image."""

import json
import os
import subprocess
import tempfile
import xml.etree.ElementTree as ET

from harness import request

JSON = {"Content-Type": "application/json"}
SVG_NS = "{http://www.w3.org/2000/svg}"
IMAGES = ("side_view", "cn_alpha", "cp", "margin", "cd", "alpha_cn", "alpha_cp")


def example(ctx):
    with open(os.path.join(ctx.data_dir, "alpha3.json"), "rb") as f:
        return f.read()


def text_of(text):
    return text.decode("utf-8") if isinstance(text, bytes) else text


def svg_root(text):
    root = ET.fromstring(text)
    assert root.tag == SVG_NS + "svg", root.tag
    assert root.get("role") == "img", root.attrib
    # Presentation attributes, no style sheet: the page inlines the images
    # under a CSP without inline styles.
    assert root.find(".//" + SVG_NS + "style") is None and "style=" not in text_of(text)
    return root


def test_render(ctx):
    r = request(ctx.shared().port, "POST", "/v1/render", example(ctx), JSON)
    assert r.status == 200 and r.is_json(), (r.status, r.body[:300])
    doc = r.json()
    ctx.schemas.validate("render-response.json", doc)
    assert sorted(doc["plots"]) == sorted(IMAGES[1:]), sorted(doc["plots"])
    side = svg_root(doc["side_view"])
    ids = {e.get("id") for e in side.iter() if e.get("id")}
    for mark in ("cg-launch", "cg-burnout", "cp-barrowman", "cp-extended", "body-outline",
                 "scale-bar", "caption"):
        assert mark in ids, (mark, sorted(ids))
    for name, text in doc["plots"].items():
        svg_root(text)
    cn = svg_root(doc["plots"]["cn_alpha"])
    assert len(cn.findall(".//" + SVG_NS + "circle")) == 5


def test_render_image(ctx):
    """?image=NAME is that image alone, byte for byte the JSON reply's."""
    port = ctx.shared().port
    whole = request(port, "POST", "/v1/render", example(ctx), JSON).json()
    for name in IMAGES:
        r = request(port, "POST", "/v1/render?image=" + name, example(ctx), JSON)
        assert r.status == 200, (name, r.status, r.body[:300])
        assert r.header("Content-Type") == "image/svg+xml", r.header("Content-Type")
        want = whole["side_view"] if name == "side_view" else whole["plots"][name]
        assert r.body.decode("utf-8") == want, name
        svg_root(r.body)


def test_render_same_as_cli(ctx):
    """`aerod render FILE --out DIR` writes the reply's images."""
    port = ctx.shared().port
    whole = request(port, "POST", "/v1/render", example(ctx), JSON).json()
    with tempfile.TemporaryDirectory() as d:
        cli = subprocess.run([ctx.binary, "render", os.path.join(ctx.data_dir, "alpha3.json"),
                              "--out", d], capture_output=True, timeout=20)
        assert cli.returncode == 0, cli.stderr
        assert sorted(os.listdir(d)) == sorted(n + ".svg" for n in IMAGES), os.listdir(d)
        with open(os.path.join(d, "side_view.svg"), encoding="utf-8") as f:
            assert f.read() == whole["side_view"]
        with open(os.path.join(d, "cp.svg"), encoding="utf-8") as f:
            assert f.read() == whole["plots"]["cp"]


def test_render_errors(ctx):
    port = ctx.shared().port
    bad = json.loads(example(ctx))
    del bad["vehicle"]["nose"]
    for path in ("/v1/render", "/v1/render?image=side_view"):
        r = request(port, "POST", path, json.dumps(bad).encode(), JSON)
        assert r.status == 400 and r.is_json(), (path, r.status, r.body[:300])
        ctx.schemas.validate("error.json", r.json())
        assert r.json()["error"]["code"] == "missing_field", r.json()
        assert r.json()["error"]["pointer"] == "/vehicle/nose", r.json()
    r = request(port, "POST", "/v1/render?image=nope", example(ctx), JSON)
    assert r.status == 400 and r.json()["error"]["code"] == "invalid_value", r.body
    no_cg = json.loads(example(ctx))
    del no_cg["vehicle"]["mass"]
    r = request(port, "POST", "/v1/render?image=margin", json.dumps(no_cg).encode(), JSON)
    assert r.status == 400 and r.json()["error"]["code"] == "invalid_value", r.body
    r = request(port, "POST", "/v1/render", json.dumps(no_cg).encode(), JSON)
    assert r.status == 200 and "margin" not in r.json()["plots"], r.body[:200]
    r = request(port, "POST", "/v1/render", example(ctx), {"Content-Type": "application/xml"})
    assert r.status == 415, r.status
    r = request(port, "GET", "/v1/render")
    assert r.status == 405 and r.header("Allow") == "POST, OPTIONS", (r.status, r.headers)


def tests(ctx):
    return [(f.__name__, f) for f in (
        test_render, test_render_image, test_render_same_as_cli, test_render_errors)]
