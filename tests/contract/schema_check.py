"""JSON Schema checks of the contract, for check_contract.sh.

Needs python3-jsonschema (Debian 12: 4.10), so run it with /usr/bin/python3.

  schema_check.py SCHEMA_DIR check-schemas
      every *.json there is a valid 2020-12 schema with $schema, $id (its
      own file name under https://aerod.example/schemas/), title and
      description, and every $ref in it resolves (a line per file)
  schema_check.py SCHEMA_DIR validate SCHEMA FILE...
      each FILE (JSON; "-" is stdin) is valid against SCHEMA (a file name in
      SCHEMA_DIR)
  schema_check.py SCHEMA_DIR reject SCHEMA FILE...
      each FILE is NOT valid against SCHEMA
  schema_check.py SCHEMA_DIR openapi-examples OPENAPI
      every example in OPENAPI (a media type's or a parameter's `example` or
      `examples`) is valid against the schema beside it, a relative $ref to
      a schema file being resolved in SCHEMA_DIR (needs python3-yaml)
  schema_check.py SCHEMA_DIR cases ROOT AEROD CASES
      the cases of CASES (requests.json, paths in it relative to ROOT):
      each valid one is accepted by request.json and by `AEROD validate -`
      and `AEROD analyze -` (exit 0, replies valid against their schemas);
      each invalid one is rejected by request.json and by both (exit 2, an
      error reply valid against error.json naming the case's code, pointer
      and rule; and, when the case gives them, its number of errors and a
      text of the first error's message); a valid case's `warnings`
      ([code, pointer] pairs) must be among the analyze reply's warnings

Every command prints one line per check, "PASS what" or "FAIL what: why";
the exit status is 0 unless the command itself could not run (2: usage).
"""

import json
import os
import subprocess
import sys

import jsonschema

from json_patch import apply_patch

BASE = "https://aerod.example/schemas/"
DIALECT = "https://json-schema.org/draft/2020-12/schema"


BROKEN = {}   # schema file name -> why it could not be read


def load_dir(schema_dir):
    docs, store = {}, {}
    for name in sorted(os.listdir(schema_dir)):
        if name.endswith(".json"):
            try:
                with open(os.path.join(schema_dir, name), encoding="utf-8") as f:
                    doc = json.load(f)
            except (OSError, ValueError) as e:
                BROKEN[name] = str(e)
                continue
            docs[name] = doc
            if isinstance(doc, dict) and isinstance(doc.get("$id"), str):
                store[doc["$id"]] = doc
    return docs, store


def validator(docs, store, name):
    doc = docs[name]
    resolver = jsonschema.RefResolver(doc.get("$id", BASE + name), doc, store=store)
    return jsonschema.Draft202012Validator(doc, resolver=resolver,
                                           format_checker=jsonschema.FormatChecker())


def refs(node, path="#"):
    """Every ($ref value, location) in a schema document."""
    if isinstance(node, dict):
        for key, value in node.items():
            if key == "$ref" and isinstance(value, str):
                yield value, path
            else:
                yield from refs(value, path + "/" + key)
    elif isinstance(node, list):
        for i, value in enumerate(node):
            yield from refs(value, "%s/%d" % (path, i))


def check_schemas(docs, store):
    """Prints PASS or FAIL per schema file."""
    if not docs and not BROKEN:
        print("FAIL schemas: none found")
    for name, why in BROKEN.items():
        print("FAIL schemas/%s is a valid 2020-12 schema: not JSON: %s" % (name, why))
    for name, doc in docs.items():
        bad = []
        try:
            jsonschema.Draft202012Validator.check_schema(doc)
        except jsonschema.exceptions.SchemaError as e:
            bad.append("not a valid 2020-12 schema: %s" % e.message)
        else:
            if doc.get("$schema") != DIALECT:
                bad.append("$schema is not %s" % DIALECT)
            if doc.get("$id") != BASE + name:
                bad.append("$id is %r, wanted %r" % (doc.get("$id"), BASE + name))
            for key in ("title", "description"):
                if not isinstance(doc.get(key), str) or not doc[key]:
                    bad.append("no " + key)
            resolver = jsonschema.RefResolver(doc.get("$id", BASE + name), doc, store=store)
            for ref, where in refs(doc):
                if ref.startswith(("http:", "https:")) and not ref.startswith(BASE):
                    bad.append("%s: $ref %s leaves the contract" % (where, ref))
                    continue
                try:
                    resolver.resolve(ref)
                except jsonschema.exceptions.RefResolutionError as e:
                    bad.append("%s: $ref %s does not resolve: %s" % (where, ref, e))
        label = "schemas/%s is a valid 2020-12 schema" % name
        print(("FAIL %s: %s" % (label, "; ".join(bad))) if bad else "PASS " + label)


def read_json(path):
    if path == "-":
        return json.load(sys.stdin)
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def run_aerod(aerod, route, req):
    """(exit status, parsed stdout or None, why not JSON)."""
    p = subprocess.run([aerod, route, "-"], input=json.dumps(req).encode(),
                       capture_output=True, timeout=60)
    try:
        return p.returncode, json.loads(p.stdout.decode("utf-8")), None
    except ValueError as e:
        return p.returncode, None, "output is not JSON (%s; stderr %r)" % (e, p.stderr[-200:])


def first_error(validator_, instance):
    errors = sorted(validator_.iter_errors(instance), key=lambda e: list(e.absolute_path))
    if not errors:
        return None
    e = errors[0]
    return "at /%s: %s" % ("/".join(map(str, e.absolute_path)), e.message[:200])


def cases(docs, store, root, aerod, cases_path):
    with open(cases_path, encoding="utf-8") as f:
        fixture = json.load(f)
    base = read_json(os.path.join(root, fixture["base"]))
    v = {name: validator(docs, store, name) for name in
         ("request.json", "error.json", "analyze-response.json", "validate-response.json")}
    for case in fixture["valid"]:
        name = case["name"]
        req = apply_patch(base, case["patch"])
        why = first_error(v["request.json"], req)
        print(("FAIL request.json accepts: %s: %s" % (name, why)) if why
              else "PASS request.json accepts: " + name)
        for route in ("validate", "analyze"):
            label = "aerod %s accepts: %s" % (route, name)
            status, reply, why = run_aerod(aerod, route, req)
            if why is None and status != 0:
                why = "exit status %d: %s" % (status, json.dumps(reply)[:300])
            if why is None:
                why = first_error(v[route + "-response.json"], reply)
            if why is None and route == "analyze":
                got = [[w["code"], w["pointer"]] for w in reply.get("warnings", [])]
                missing = [w for w in case.get("warnings", []) if w not in got]
                if missing:
                    why = "warnings %s missing (got %s)" % (missing, got)
            print(("FAIL %s: %s" % (label, why)) if why else "PASS " + label)
    for case in fixture["invalid"]:
        name = case["name"]
        req = apply_patch(base, case["patch"])
        print(("FAIL request.json rejects: %s: the schema accepts it" % name)
              if v["request.json"].is_valid(req) else "PASS request.json rejects: " + name)
        for route in ("validate", "analyze"):
            label = "aerod %s rejects: %s" % (route, name)
            status, reply, why = run_aerod(aerod, route, req)
            if why is None and status != 2:
                why = "exit status %d, wanted 2" % status
            if why is None:
                why = first_error(v["error.json"], reply)
            if why is None:
                got = (reply["error"]["code"], reply["error"]["pointer"], reply["error"].get("rule"))
                want = (case["code"], case["pointer"], case.get("rule"))
                if got != want:
                    why = "first error %s at %r (rule %s), wanted %s at %r (rule %s)" % (got + want)
                elif "errors" in case and len(reply["errors"]) != case["errors"]:
                    why = "%d errors, wanted %d: %s" % (
                        len(reply["errors"]), case["errors"],
                        [(e["code"], e["pointer"]) for e in reply["errors"]])
                elif case.get("message_contains", "") not in reply["error"]["message"]:
                    why = "message %r lacks %r" % (reply["error"]["message"],
                                                   case["message_contains"])
            print(("FAIL %s: %s" % (label, why)) if why else "PASS " + label)


def openapi_examples(docs, store, path):
    import yaml
    with open(path, encoding="utf-8") as f:
        api = yaml.safe_load(f)
    bad, count = [], 0

    def check(schema, value, where):
        nonlocal count
        count += 1
        ref = schema.get("$ref") if isinstance(schema, dict) else None
        if ref is not None and not ref.startswith("#"):
            file_part, _, fragment = ref.partition("#")
            name = os.path.basename(file_part)
            if name not in docs:
                bad.append("%s: schema %s not in the schema directory" % (where, ref))
                return
            root = docs[name]
            resolver = jsonschema.RefResolver(root.get("$id", BASE + name), root, store=store)
            target = resolver.resolve("#" + fragment)[1] if fragment else root
            v = jsonschema.Draft202012Validator(target, resolver=resolver)
        elif ref is not None:
            bad.append("%s: a local $ref %s in an example's schema is not supported" % (where, ref))
            return
        else:
            v = jsonschema.Draft202012Validator(schema)
        why = first_error(v, value)
        if why:
            bad.append("%s: example invalid %s" % (where, why))

    def walk(node, where):
        if isinstance(node, dict):
            if "schema" in node and ("example" in node or "examples" in node):
                if "example" in node:
                    check(node["schema"], node["example"], where + "/example")
                for name, ex in (node.get("examples") or {}).items():
                    if isinstance(ex, dict) and "value" in ex:
                        check(node["schema"], ex["value"], "%s/examples/%s" % (where, name))
                    else:
                        bad.append("%s/examples/%s: no inline value to check" % (where, name))
            for key, value in node.items():
                walk(value, "%s/%s" % (where, str(key).replace("~", "~0").replace("/", "~1")))
        elif isinstance(node, list):
            for i, value in enumerate(node):
                walk(value, "%s/%d" % (where, i))

    walk(api, "#")
    if count == 0:
        bad.append("%s: no examples found" % path)
    if not bad:
        print("PASS %s: its %d examples are valid against their schemas" % (path, count))
    paths = api.get("paths", {})
    served = sorted(n[:-len(".json")] for n in docs)
    try:
        listed = [p for p in paths["/v1/schemas/{name}"]["parameters"]
                  if p.get("name") == "name"][0]["schema"]["enum"]
    except (KeyError, IndexError, TypeError):
        listed = None
    # The operation's examples agree: the schema its path example names is
    # the one its reply example shows.
    try:
        op = paths["/v1/schemas/{name}"]
        named = [p for p in op["parameters"] if p.get("name") == "name"][0]["example"]
        shown = [ex["value"]["$id"] for ex in
                 op["get"]["responses"]["200"]["content"]["application/json"]["examples"].values()]
    except (KeyError, IndexError, TypeError):
        named, shown = None, []
    if named is None or any(not i.endswith("/%s.json" % named) for i in shown) or not shown:
        bad.append("%s: /v1/schemas/{name}'s example %r is not the schema its reply example shows"
                   " %r" % (path, named, shown))
    else:
        print("PASS %s: /v1/schemas/{name}'s parameter and reply examples agree" % path)
    if listed is None or sorted(listed) != served:
        bad.append("%s: /v1/schemas/{name} lists %r, schemas/ holds %r" % (path, listed, served))
    else:
        print("PASS %s: /v1/schemas/{name} lists every schema file" % path)
    return bad


def main(argv):
    if len(argv) < 3:
        sys.stderr.write(__doc__)
        return 2
    schema_dir, cmd = argv[1], argv[2]
    docs, store = load_dir(schema_dir)
    bad = []
    if cmd == "check-schemas":
        check_schemas(docs, store)
    elif cmd == "openapi-examples" and len(argv) == 4:
        bad = openapi_examples(docs, store, argv[3])
    elif cmd == "cases" and len(argv) == 6:
        cases(docs, store, argv[3], argv[4], argv[5])
    elif cmd in ("validate", "reject") and len(argv) >= 5:
        name = argv[3]
        if name not in docs:
            print("FAIL schema %s: not in %s" % (name, schema_dir))
            return 1
        v = validator(docs, store, name)
        for path in argv[4:]:
            label = "%s %s %s" % (path, "valid against" if cmd == "validate" else
                                  "rejected by", name)
            try:
                why = first_error(v, read_json(path))
            except (OSError, ValueError) as e:
                print("FAIL %s: not JSON: %s" % (label, e))
                continue
            if cmd == "reject":
                why = None if why else "it is valid"
            print(("FAIL %s: %s" % (label, why)) if why else "PASS " + label)
    else:
        sys.stderr.write(__doc__)
        return 2
    for line in bad or []:
        print("FAIL " + line)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
