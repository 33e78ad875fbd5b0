#!/usr/bin/python3
"""docs/ci-example.yml, run: its steps' `run:` scripts are taken out of the
workflow and executed as GitHub's runner does (bash --noprofile --norc -eo
pipefail), with the built aerod on PATH, the workflow's env and a temporary
folder of designs: the check step exits 0 when every design passes, 1 when
one fails and 2 on bad input (the status of `aerod check` itself, never a
wrapper's); the JUnit step writes the report whatever the verdict; the
locate step fails loudly without an aerod source and keys the cache by it.
The workflow names no placeholder repository and installs the packages of
scripts/deps.sh.

usage: test_ci_example.py AEROD REPO_ROOT"""
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import yaml

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "import"))
from test_import_cli import ENG  # noqa: E402  (the import tests' made-up T10 motor)

AEROD = pathlib.Path(sys.argv[1]).resolve()
ROOT = pathlib.Path(sys.argv[2])
WF_PATH = ROOT / "docs" / "ci-example.yml"
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent))
from tally import check, finish  # noqa: E402


text = WF_PATH.read_text()
wf = yaml.safe_load(text)
step_list = [st for job in wf["jobs"].values() for st in job["steps"]]
steps = {st["name"]: st for st in step_list if "name" in st}
env = wf.get("env", {})

# No placeholder address: aerod comes from AEROD_SRC or a variable the user sets.
check("no example.com / github.com/example address",
      not re.search(r"example\.(com|org|net)|github\.com/example", text), text[:400])
check("AEROD_REPO is the user's repository variable",
      env.get("AEROD_REPO") == "${{ vars.AEROD_REPO }}", env.get("AEROD_REPO"))
check("the checkout fetches submodules",
      any(st.get("uses", "").startswith("actions/checkout@") and
          st.get("with", {}).get("submodules") is True for st in step_list))
for name in ("Locate aerod", "Build aerod", "aerod on PATH", "Check every design",
             "JUnit report"):
    check(f"step {name!r}", name in steps and "run" in steps[name], list(steps))


def run_step(name, cwd, extra_env=None, path_dirs=()):
    """The step's script as the runner runs it: its own file, bash -eo pipefail."""
    script = pathlib.Path(cwd) / f".step-{re.sub(r'[^a-z]', '-', name.lower())}.sh"
    script.write_text(steps[name]["run"])
    e = {k: str(v) for k, v in env.items() if "${{" not in str(v)}
    e.update({"PATH": os.pathsep.join([*map(str, path_dirs), os.environ["PATH"]]),
              "HOME": os.environ.get("HOME", "/tmp"), "GITHUB_OUTPUT": str(cwd / "output"),
              "GITHUB_PATH": str(cwd / "path"), "AEROD_REPO": ""})
    e.update(extra_env or {})
    p = subprocess.run(["bash", "--noprofile", "--norc", "-eo", "pipefail", str(script)],
                       cwd=cwd, env=e, capture_output=True, timeout=120)
    return p.returncode, p.stdout.decode(), p.stderr.decode()


with tempfile.TemporaryDirectory(prefix="aerod-ci-example-") as tmp:
    tmp = pathlib.Path(tmp)
    # "aerod on PATH": the step adds $PWD/aerod-bin; the built aerod is there.
    ws = tmp / "ws"
    (ws / "aerod-bin").mkdir(parents=True)
    os.symlink(AEROD, ws / "aerod-bin" / "aerod")
    rc, _, err = run_step("aerod on PATH", ws)
    added = (ws / "path").read_text().splitlines() if (ws / "path").exists() else []
    check("aerod on PATH: exit 0", rc == 0, err)
    check("aerod on PATH adds aerod-bin", added == [str(ws / "aerod-bin")], added)
    bindirs = [pathlib.Path(d) for d in added]

    designs = ws / env["DESIGNS"]
    designs.mkdir()
    for f in sorted((ROOT / "tests" / "data").glob("*.json")):
        shutil.copy(f, designs)
    n_designs = len(list(designs.iterdir()))

    def junit():
        rc, out, err = run_step("JUnit report", ws, path_dirs=bindirs)
        try:
            root = ET.parse(ws / "aerod-check.xml").getroot()
        except (ET.ParseError, FileNotFoundError) as e:
            check("JUnit report: XML", False, f"{e} {err}")
            return rc, None
        return rc, root.find("testsuite")

    # Every design passes: 0.
    rc, out, err = run_step("Check every design", ws, path_dirs=bindirs)
    check("check step, passing designs: exit 0", rc == 0, out[-1500:] + err)
    check("check step: annotations", re.search(r"^::(warning|error) file=", out, re.M) and
          "aerod check:" in out, out[:500])
    rc, s = junit()
    check("JUnit step, passing designs: exit 0", rc == 0)
    check("JUnit: every design a test case, no failure", s is not None and
          s.get("tests") == str(n_designs) and s.get("failures") == "0", s is not None and s.attrib)

    # An OpenRocket design whose motor is in MOTORS: the step passes it as
    # --motor (without it the design has no launch CG and fails).
    shutil.copy(ROOT / "tests" / "import" / "designs" / "single_stage.ork.xml",
                designs / "single_stage.ork")
    n_designs += 1
    rc, out, err = run_step("Check every design", ws, path_dirs=bindirs)
    check("check step, a design without its motor file: exit 1", rc == 1 and
          "IMPORT_MOTOR_UNKNOWN" in out, f"{rc} {out[-800:]} {err}")
    (ws / env["MOTORS"]).mkdir()
    (ws / env["MOTORS"] / "t10.eng").write_text(ENG)
    rc, out, err = run_step("Check every design", ws, path_dirs=bindirs)
    check("check step, the design with its motor file: exit 0", rc == 0 and
          "single_stage.ork: " in out and "IMPORT_MOTOR_UNKNOWN" not in out,
          f"{rc} {out[-1500:]} {err}")
    rc, s = junit()
    check("JUnit: the design too", rc == 0 and s is not None and s.get("tests") == str(n_designs),
          s is not None and s.attrib)

    # One failing vehicle: 1, not a wrapper's status (xargs' 123, a pipeline's).
    shutil.copy(ROOT / "tests" / "check" / "data" / "unstable.json", designs)
    rc, out, err = run_step("Check every design", ws, path_dirs=bindirs)
    check("check step, a failing design: exit 1", rc == 1, f"{rc} {out[-1500:]} {err}")
    check("check step: the failure annotated",
          re.search(r"^::error file=[^\n]*unstable\.json", out, re.M), out[-1500:])
    rc, s = junit()
    check("JUnit step, a failing design: exit 0 (the report is written)", rc == 0, rc)
    check("JUnit: one failure", s is not None and s.get("failures") == "1" and
          s.get("tests") == str(n_designs + 1), s is not None and s.attrib)

    # Bad input: 2.
    shutil.copy(ROOT / "tests" / "check" / "data" / "bad_json.json", designs)
    rc, out, err = run_step("Check every design", ws, path_dirs=bindirs)
    check("check step, bad input: exit 2", rc == 2, f"{rc} {out[-800:]} {err}")
    rc, s = junit()
    check("JUnit step, bad input: exit 0", rc == 0, rc)

    # No aerod at all: the JUnit step fails instead of writing nothing.
    rc, _, _ = run_step("JUnit report", ws)
    check("JUnit step without aerod: fails", rc != 0, rc)

    # Locate aerod, in a design repository (a git work tree).
    repo = tmp / "repo"
    repo.mkdir()
    git = ["git", "-C", str(repo), "-c", "user.name=t", "-c", "user.email=t@localhost"]
    subprocess.run([*git, "init", "-q"], check=True)
    (repo / "README").write_text("designs\n")
    subprocess.run([*git, "add", "README"], check=True)
    subprocess.run([*git, "commit", "-q", "-m", "designs"], check=True)
    rc, out, err = run_step("Locate aerod", repo)
    check("locate: no source and no AEROD_REPO fails", rc != 0, rc)
    check("locate: says what to do", "::error" in out and "AEROD_REPO" in out and
          env["AEROD_SRC"] in out, out + err)
    (repo / "output").unlink(missing_ok=True)
    rc, out, err = run_step("Locate aerod", repo, {"AEROD_REPO": "file:///srv/git/aerod.git"})
    key = (repo / "output").read_text() if (repo / "output").exists() else ""
    check("locate: AEROD_REPO keys by AEROD_REF", rc == 0 and key == f"key=repo-{env['AEROD_REF']}\n",
          f"{rc} {key!r} {err}")
    (repo / "output").unlink(missing_ok=True)
    vendored = repo / env["AEROD_SRC"]
    vendored.mkdir()
    shutil.copy(ROOT / "CMakeLists.txt", vendored)
    subprocess.run([*git, "add", env["AEROD_SRC"]], check=True)
    subprocess.run([*git, "commit", "-q", "-m", "vendor aerod"], check=True)
    tree = subprocess.run([*git, "rev-parse", f"HEAD:{env['AEROD_SRC']}"], capture_output=True,
                          text=True, check=True).stdout.strip()
    rc, out, err = run_step("Locate aerod", repo)
    key = (repo / "output").read_text() if (repo / "output").exists() else ""
    check("locate: a vendored copy keys by its tree", rc == 0 and key == f"key=src-{tree}\n",
          f"{rc} {key!r} {err}")

# The packages the workflow installs are scripts/deps.sh's (Ubuntu 24.04's
# names for the runtime libraries of the 64-bit time_t transition: ...t64).
deps = (ROOT / "scripts" / "deps.sh").read_text()


def deps_list(name):
    m = re.search(rf"^{name}=\(([^)]*)\)", deps, re.M | re.S)
    return set(re.sub(r"#[^\n]*", "", m.group(1)).split()) if m else set()


def installed(step):
    m = re.search(r"apt-get install [^\n]*--no-install-recommends((?:[^\n]*\\\n)*[^\n]*)",
                  steps[step]["run"])
    return set(m.group(1).replace("\\", " ").split()) if m else set()


runtime, build = deps_list("runtime"), deps_list("build")
check("deps.sh lists", runtime and build, (runtime, build))
check("workflow build packages are deps.sh's build list (git: on the runner)",
      installed("Build aerod") == build - {"git"}, (installed("Build aerod"), build))
check("workflow runtime packages are deps.sh's runtime libraries",
      {p.removesuffix("t64") for p in installed("Runtime libraries")} ==
      runtime - {"ca-certificates", "curl"}, (installed("Runtime libraries"), runtime))

finish()
