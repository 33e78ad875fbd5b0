#!/usr/bin/env bash
# The HTTP contract's own checks: schemas/ and openapi.yaml against each
# other and against what the daemon really prints.
#
#   bash tests/contract/check_contract.sh AEROD_BINARY
#
#   (a) every schemas/*.json is a valid JSON Schema 2020-12 document (with
#       $schema, $id, title, description; every $ref resolves);
#   (b) every tests/data/*.json is valid against schemas/request.json;
#   (c) `aerod analyze` and `aerod validate` of every tests/data/*.json exit
#       0 and print replies valid against analyze-response.json and
#       validate-response.json; the cases of tests/contract/requests.json
#       (valid ones accepted, invalid ones rejected by request.json and by
#       the binary with the expected error, valid against error.json);
#   (d) openapi.yaml: every example valid against its schema, the schema
#       names it lists are the files of schemas/, and `redocly lint` (the
#       version pinned in package.json; installed with `npm ci` when
#       node_modules/.bin/redocly is missing) reports no error and no warning;
#   (e) the reply examples of openapi.yaml are what aerod prints today.
#   (d2) openapi-typescript types of openapi.yaml compile for a typed client;
#   (d3) Prism as a validating proxy passes every README example and every
#       tests/data request, and flags a deliberately broken schema;
#   (d4) Dredd: every operation once per documented status, 0 failing
#       (tests/contract/dredd_hooks.js says why it skips what it skips);
#   openapi.yaml is generated (scripts/bundle_openapi.py) from
#   contract/openapi.source.yaml and schemas/; (d) checks it is fresh.
#
# Needs /usr/bin/python3 with Debian's python3-jsonschema and python3-yaml,
# and node/npm for (d). Prints one line per check; the last line is
# "N passed, M failed"; exits 1 if any check failed, 2 on bad usage.
set -u

if [ $# -ne 1 ] || [ ! -x "$1" ]; then
    echo "usage: $0 AEROD_BINARY (an executable aerod)" >&2
    exit 2
fi
AEROD=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
PY=/usr/bin/python3
HELPER="$ROOT/tests/contract/schema_check.py"
cd "$ROOT" || exit 2

passed=0
failed=0
pass() { passed=$((passed + 1)); echo "PASS $*"; }
fail() { failed=$((failed + 1)); echo "FAIL $*"; }

TMP=$(mktemp -d "${TMPDIR:-/tmp}/aerod-contract.XXXXXX") || exit 2
trap 'rm -rf "$TMP"' EXIT

# Runs the helper and counts its PASS/FAIL lines; a helper that fails to run
# (a traceback, a missing module) is a failure too.
helper() {
    local out status line
    out=$("$PY" "$HELPER" "$ROOT/schemas" "$@" 2>"$TMP/helper.err")
    status=$?
    while IFS= read -r line; do
        case "$line" in
            PASS\ *) pass "${line#PASS }" ;;
            FAIL\ *) fail "${line#FAIL }" ;;
            ?*) echo "$line" ;;
        esac
    done <<<"$out"
    if [ "$status" -ne 0 ]; then
        fail "schema_check.py $1 exited $status: $(tail -n 3 "$TMP/helper.err" | tr '\n' ' ')"
    fi
}

if ! "$PY" -c 'import jsonschema, yaml' 2>/dev/null; then
    fail "$PY lacks jsonschema or yaml (apt-get install python3-jsonschema python3-yaml)"
    echo "$passed passed, $failed failed"
    exit 1
fi

echo "== (a) schemas/*.json are JSON Schema 2020-12"
helper check-schemas

echo "== (b) tests/data/*.json are valid requests"
data=("$ROOT"/tests/data/*.json)
if [ ! -e "${data[0]}" ]; then
    fail "no tests/data/*.json"
    data=()
fi
[ ${#data[@]} -gt 0 ] && helper validate request.json "${data[@]}"

echo "== (c) aerod's replies match the response schemas"
for f in "${data[@]}"; do
    name=$(basename "$f" .json)
    for route in analyze validate; do
        out="$TMP/aerod-$route-$name.json"
        "$AEROD" "$route" "$f" >"$out" 2>"$TMP/aerod.err"
        status=$?
        if [ "$status" -ne 0 ]; then
            fail "aerod $route tests/data/$name.json: exit status $status: $(head -c 300 "$out") $(tail -n 2 "$TMP/aerod.err")"
            continue
        fi
        helper validate "$route-response.json" "$out"
    done
done
helper cases "$ROOT" "$AEROD" "$ROOT/tests/contract/requests.json"

echo "== (d) openapi.yaml"
helper openapi-examples "$ROOT/contract/openapi.source.yaml"
if "$PY" "$ROOT/scripts/bundle_openapi.py" --check; then
    pass "openapi.yaml is the fresh bundle of contract/openapi.source.yaml and schemas/"
else
    fail "openapi.yaml is stale: run scripts/bundle_openapi.py"
fi
if grep -q 'prefixItems\|\$defs' "$ROOT/openapi.yaml"; then
    fail "openapi.yaml holds prefixItems or \$defs: the bundle must be self-contained"
else
    pass "openapi.yaml: no prefixItems, no \$defs"
fi
REDOCLY="$ROOT/node_modules/.bin/redocly"
OPENAPI_TS="$ROOT/node_modules/.bin/openapi-typescript"
TSC="$ROOT/node_modules/.bin/tsc"
PRISM="$ROOT/node_modules/.bin/prism"
DREDD="$ROOT/node_modules/.bin/dredd"
if [ ! -x "$REDOCLY" ] || [ ! -x "$OPENAPI_TS" ] || [ ! -x "$TSC" ] || [ ! -x "$PRISM" ] ||
   [ ! -x "$DREDD" ]; then
    echo "node_modules/.bin: a tool is missing: npm ci"
    if ! npm ci --no-audit --no-fund >"$TMP/npm.log" 2>&1; then
        tail -n 20 "$TMP/npm.log"
    fi
fi
if [ ! -x "$REDOCLY" ]; then
    fail "redocly lint openapi.yaml: redocly is not installed and npm ci failed"
else
    export REDOCLY_TELEMETRY=off REDOCLY_SUPPRESS_UPDATE_NOTICE=true
    "$REDOCLY" lint openapi.yaml --format=json >"$TMP/lint.json" 2>"$TMP/lint.err"
    status=$?
    totals=$("$PY" -c 'import json,sys; t=json.load(open(sys.argv[1]))["totals"]; print(t["errors"], t["warnings"])' "$TMP/lint.json" 2>/dev/null)
    read -r errors warnings <<<"${totals:-x x}"
    if [ "$status" -eq 0 ] && [ "$errors" = 0 ] && [ "$warnings" = 0 ]; then
        pass "redocly lint openapi.yaml: 0 errors, 0 warnings"
    else
        "$REDOCLY" lint openapi.yaml --format=stylish 2>&1 | grep -v '[║╔╚]' | tail -n 40
        fail "redocly lint openapi.yaml: exit status $status, $errors errors, $warnings warnings"
    fi
fi

echo "== (d2) openapi-typescript: typed requests and replies compile"
if [ ! -x "$OPENAPI_TS" ] || [ ! -x "$TSC" ]; then
    fail "openapi-typescript or tsc is not installed and npm ci failed"
else
    mkdir -p "$TMP/ts"
    cp "$ROOT/tests/contract/typescript/client.ts" "$TMP/ts/client.ts"
    TSFLAGS=(--noEmit --strict --target es2020 --module es2020 --moduleResolution node)
    if ! "$OPENAPI_TS" "$ROOT/openapi.yaml" -o "$TMP/ts/aerod.d.ts" >"$TMP/ts/gen.log" 2>&1; then
        fail "openapi-typescript openapi.yaml: $(tail -n 3 "$TMP/ts/gen.log")"
    elif "$TSC" "${TSFLAGS[@]}" "$TMP/ts/client.ts" >"$TMP/ts/tsc.log" 2>&1; then
        pass "openapi-typescript types: a request literal and a reply read compile (tsc --strict)"
    else
        fail "tsc on tests/contract/typescript/client.ts: $(head -n 5 "$TMP/ts/tsc.log")"
    fi
    # The negative control: the types do check (a unit aerod does not know fails).
    sed 's/units: "mm"/units: "millimetres"/' "$TMP/ts/client.ts" >"$TMP/ts/wrong.ts"
    if "$TSC" "${TSFLAGS[@]}" "$TMP/ts/wrong.ts" >/dev/null 2>&1; then
        fail "tsc accepted a request with units \"millimetres\": the types check nothing"
    else
        pass "tsc rejects a request with units \"millimetres\""
    fi
fi

echo "== (d3) Prism as a validating proxy in front of aerod"
if [ ! -x "$PRISM" ]; then
    fail "prism is not installed and npm ci failed"
elif "$PY" "$ROOT/tests/contract/prism_check.py" "$AEROD" "$ROOT" "$PRISM" >"$TMP/prism.log" 2>&1; then
    pass "Prism: $(tail -n 1 "$TMP/prism.log") (README examples, tests/data on every POST route, the negative control)"
else
    grep -v '^PASS' "$TMP/prism.log" | tail -n 20
    fail "Prism found violations (tests/contract/prism_check.py)"
fi

echo "== (d4) Dredd against aerod"
if [ ! -x "$DREDD" ]; then
    fail "dredd is not installed and npm ci failed"
elif bash "$ROOT/tests/contract/dredd_check.sh" "$AEROD" "$DREDD" >"$TMP/dredd.log" 2>&1; then
    pass "Dredd: $(head -n 1 "$TMP/dredd.log") (skips, each with its reason: $(tail -n +2 "$TMP/dredd.log" | sed 's/^ *//' | tr '\n' ';'))"
else
    tail -n 40 "$TMP/dredd.log"
    fail "Dredd found failures (tests/contract/dredd_check.sh)"
fi

echo "== (e) openapi.yaml's reply examples are today's replies"
if "$PY" "$ROOT/scripts/update_openapi_examples.py" "$AEROD" --check; then
    pass "reply examples current"
else
    fail "reply examples stale: run scripts/update_openapi_examples.py $AEROD"
fi

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
