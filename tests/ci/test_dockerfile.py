#!/usr/bin/python3
"""The Dockerfile and scripts/deps.sh stay in step: the image installs its
packages only through deps.sh (`build` in the build stage, `runtime` in the
final one) and builds the daemon preset; deps.sh's runtime list is exactly
what the binary links (each library aerod needs, by readelf's NEEDED and
dpkg -S, is in it, and each library in it is needed), plus the image's
ca-certificates and curl (its HEALTHCHECK); the build list has the
development package of each runtime library.

usage: test_dockerfile.py AEROD REPO_ROOT"""
import json
import pathlib
import re
import subprocess
import sys

AEROD = sys.argv[1]
ROOT = pathlib.Path(sys.argv[2])
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent))
from tally import check, finish  # noqa: E402


deps = (ROOT / "scripts" / "deps.sh").read_text()


def deps_list(name):
    m = re.search(rf"^{name}=\(([^)]*)\)", deps, re.M | re.S)
    return set(re.sub(r"#[^\n]*", "", m.group(1)).split()) if m else set()


runtime, build = deps_list("runtime"), deps_list("build")
check("deps.sh has runtime and build lists", runtime and build, (runtime, build))

# ---- The Dockerfile: stages, and every package through deps.sh ----
text = (ROOT / "Dockerfile").read_text()
logical = re.sub(r"\\\n", " ", text)   # continuation lines joined
stages = re.split(r"^FROM ", logical, flags=re.M)[1:]
check("two stages", len(stages) == 2, len(stages))
check("no package installed but through deps.sh",
      not re.search(r"apt-get install|apt install|dpkg -i", logical), logical)
if len(stages) == 2:
    build_stage, final_stage = stages
    check("build stage on Debian 12", build_stage.startswith("debian:12 "), build_stage[:40])
    check("final stage on Debian 12 slim", final_stage.startswith("debian:12-slim"),
          final_stage[:40])
    check("build stage: deps.sh build", re.search(r"bash scripts/deps\.sh build\b", build_stage))
    check("build stage: the daemon preset", "cmake --preset daemon" in build_stage and
          "cmake --build --preset daemon --target aerod" in build_stage, build_stage)
    check("final stage: deps.sh runtime",
          re.search(r"COPY scripts/deps\.sh (\S+)\n", final_stage) and
          re.search(r"bash \S*deps\.sh runtime\b", final_stage), final_stage)
    m = re.search(r"COPY --from=build /src/build/daemon/server/aerod (\S+)", final_stage)
    check("final stage copies the daemon preset's binary", m, final_stage)
    entry = re.search(r"^ENTRYPOINT (.+)$", final_stage, re.M)
    check("entrypoint runs it", m and entry and json.loads(entry.group(1))[:2] == [m.group(1),
                                                                                 "serve"],
          entry and entry.group(1))
    check("healthcheck with curl on /healthz", re.search(r"HEALTHCHECK .*curl .*/healthz",
                                                         final_stage), final_stage)
    check("runs as a non-root user", re.search(r"^USER (?!root)\S+", final_stage, re.M))
presets = json.loads((ROOT / "CMakePresets.json").read_text())
daemon = [p for p in presets["configurePresets"] if p["name"] == "daemon"]
check("the daemon preset: release without tests", daemon and
      daemon[0]["cacheVariables"].get("AEROD_BUILD_TESTS") == "OFF" and
      daemon[0]["cacheVariables"].get("CMAKE_BUILD_TYPE") == "Release", daemon)

# ---- deps.sh's runtime list against what the binary links ----
needed = re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]",
                    subprocess.run(["readelf", "-d", AEROD], capture_output=True, text=True,
                                   check=True).stdout)
paths = dict(re.findall(r"^\s*(\S+) => (/\S+)", subprocess.run(
    ["ldd", AEROD], capture_output=True, text=True, check=True).stdout, re.M))
check("aerod links shared libraries", len(needed) >= 5, needed)


def package_of(path):
    # Merged /usr: dpkg may know the file under /lib or /usr/lib, or its target.
    real = str(pathlib.Path(path).resolve())
    for p in (path, real, "/usr" + path, path.removeprefix("/usr")):
        r = subprocess.run(["dpkg", "-S", p], capture_output=True, text=True)
        if r.returncode == 0:
            return r.stdout.split(":")[0].strip()
    return None


linked = set()
for lib in needed:
    if re.match(r"lib(asan|ubsan|lsan|tsan)\.", lib):
        continue   # the sanitizer build's runtimes
    pkg = package_of(paths.get(lib, ""))
    check(f"{lib} is from a package", pkg, paths.get(lib))
    if pkg and pkg != "libc6":
        linked.add(pkg)
image_only = {"ca-certificates", "curl"}
check("every library aerod links is in deps.sh's runtime list", linked <= runtime,
      sorted(linked - runtime))
check("every runtime library of deps.sh is linked", runtime - image_only <= linked,
      sorted(runtime - image_only - linked))
check("the image's own: ca-certificates, curl", image_only <= runtime, runtime)
for pkg in sorted(linked):
    dev = {"libmicrohttpd12": "libmicrohttpd-dev", "libcjson1": "libcjson-dev",
           "libzip4": "libzip-dev", "zlib1g": "zlib1g-dev", "libxml2": "libxml2-dev"}.get(pkg)
    check(f"deps.sh build has the development package of {pkg}", dev in build, (dev, build))

finish()
