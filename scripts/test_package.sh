#!/usr/bin/env bash
# The Debian package, installed: builds it (scripts/package.sh, from the
# release build), checks its Depends against scripts/deps.sh's runtime
# libraries, installs it with dpkg -i into this system (as root, or with
# sudo), and runs what it installed: /usr/bin/aerod --version, `serve
# --port 0` answering /healthz, `check` on the example vehicles, the man
# page (man -w), the bash completion, and a program built against the
# installed libaero through pkg-config. A package that was not installed
# before is removed afterwards (AEROD_KEEP_PACKAGE=1 keeps it).
# scripts/test.sh runs it after the release build's tests.
#   bash scripts/test_package.sh [DEB]
set -euo pipefail
cd "$(dirname "$0")/.."

deb=${1:-$(bash scripts/package.sh)}
fails=0
fail() { echo "test_package: FAIL $*" >&2; fails=$((fails + 1)); }
echo "test_package: $deb" >&2

# Depends names every runtime library of scripts/deps.sh (ca-certificates and
# curl are the image's, for its HEALTHCHECK, not the binary's).
depends=$(dpkg-deb -f "$deb" Depends)
runtime=$(sed -n 's/^runtime=(\([^)]*\)).*/\1/p' scripts/deps.sh)
[ -n "$runtime" ] || fail "no runtime=(...) list in scripts/deps.sh"
for p in $runtime; do
    case $p in ca-certificates | curl) continue ;; esac
    # Debian 13 renamed some for the 64-bit time_t transition (libzip4t64...).
    grep -Eq "(^|, )${p}(t64)?( |,|$)" <<<"$depends" || fail "Depends lacks $p: $depends"
done
version=$(dpkg-deb -f "$deb" Version)
contents=$(dpkg-deb -c "$deb")
for f in ./usr/bin/aerod ./usr/share/man/man1/aerod.1 ./usr/share/bash-completion/completions/aerod \
    ./usr/lib/pkgconfig/aero.pc ./usr/include/aero/aero.h ./usr/share/doc/aerod/LICENSE; do
    grep -q " $f\$" <<<"$contents" || fail "the package lacks $f"
done

sudo=""
if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null; then
        sudo=sudo
    else
        echo "test_package: not root and no sudo: the package is built and its control" \
            "checked, but NOT installed or run (run as root, or install sudo)" >&2
        exit $((fails > 0))
    fi
fi

installed_before=no
dpkg-query -W -f='${Status}' aerod 2>/dev/null | grep -q "install ok installed" && installed_before=yes
daemon=""
cleanup() {
    [ -n "$daemon" ] && kill "$daemon" 2>/dev/null || true
    rm -rf "$tmp"
    if [ "$installed_before" = no ] && [ "${AEROD_KEEP_PACKAGE:-0}" != 1 ]; then
        $sudo dpkg --purge aerod >/dev/null || echo "test_package: could not remove aerod" >&2
    fi
}
tmp=$(mktemp -d)
trap cleanup EXIT
$sudo dpkg -i "$deb" >/dev/null || { echo "test_package: dpkg -i $deb failed" >&2; exit 1; }

[ "$(dpkg-query -W -f='${Version}' aerod)" = "$version" ] || fail "installed version"
out=$(/usr/bin/aerod --version) || fail "aerod --version exit $?"
[[ $out == "aerod $version (build "*")" ]] || fail "aerod --version: $out"

# The daemon: its listening line names the port it picked.
/usr/bin/aerod serve --port 0 --quiet 2>"$tmp/serve.err" &
daemon=$!
port=""
for _ in $(seq 100); do
    port=$(sed -n 's/^aerod: listening on 127\.0\.0\.1:\([0-9]*\)$/\1/p' "$tmp/serve.err")
    [ -n "$port" ] && break
    sleep 0.1
done
if [ -z "$port" ]; then
    fail "no listening line: $(cat "$tmp/serve.err")"
else
    health=$(curl -fsS "http://127.0.0.1:$port/healthz") || fail "GET /healthz"
    grep -q '"ok"' <<<"$health" || fail "/healthz: $health"
    v=$(curl -fsS "http://127.0.0.1:$port/v1/version") || fail "GET /v1/version"
    grep -q "\"version\":\"$version\"" <<<"$v" || fail "/v1/version: $v"
fi
kill -TERM "$daemon"
rc=0
wait "$daemon" || rc=$?
daemon=""
[ "$rc" -eq 0 ] || fail "aerod serve exit $rc after SIGTERM"

/usr/bin/aerod check tests/data/*.json >"$tmp/check.out" || fail "aerod check exit $?: $(tail -3 "$tmp/check.out")"

if command -v man >/dev/null; then
    page=$(man -w aerod) || fail "man -w aerod"
    [[ $page == /usr/share/man/man1/aerod.1* ]] || fail "man -w aerod: $page"
else
    [ -f /usr/share/man/man1/aerod.1 ] || fail "no /usr/share/man/man1/aerod.1"
fi

got=$(bash --norc --noprofile -c '. /usr/share/bash-completion/completions/aerod
    COMP_WORDS=(aerod ch); COMP_CWORD=1; _aerod aerod ch aerod; printf "%s\n" "${COMPREPLY[@]}"')
[ "$got" = check ] || fail "installed completion of 'aerod ch': $got"

# The library: a program against the installed headers and libaero.so.
if command -v cc >/dev/null && command -v pkg-config >/dev/null; then
    printf '#include <aero/aero.h>\n#include <stdio.h>\nint main(void) { puts(aero_status_name(AERO_OK)); return 0; }\n' >"$tmp/use.c"
    # shellcheck disable=SC2046
    cc -std=c11 -o "$tmp/use" "$tmp/use.c" $(pkg-config --cflags --libs aero) || fail "cc against aero.pc"
    [ "$("$tmp/use" 2>&1)" = ok ] || fail "the program against libaero.so: $("$tmp/use" 2>&1)"
    libs=$(ldd "$tmp/use")
    grep -Eq "libaero\.so\.0 => (/usr)?/lib/libaero\.so\.0 " <<<"$libs" || fail "not linked to the installed libaero.so.0: $libs"
fi

[ "$fails" -eq 0 ] && echo "test_package: the installed package works ($deb)" >&2
exit $((fails > 0))
