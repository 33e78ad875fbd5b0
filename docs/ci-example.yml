# Example GitHub Actions workflow for a rocketry club's design repository:
# on every push and pull request, `aerod check` runs on every vehicle file,
# annotates the pull request at the line of each field at fault, and fails
# the build when a vehicle is not safe to fly.
#
# Copy to .github/workflows/aerod-check.yml in the design repository, and
# give it aerod's source in one of two ways:
#   - a vendored copy or a git submodule at AEROD_SRC (default "aerod"):
#       git submodule add <aerod's git URL> aerod && git -C aerod checkout v0.1.0
#     (the checkout step below fetches submodules; the submodule's commit or
#     the vendored tree pins the version and keys the build cache); or
#   - the repository variable AEROD_REPO (Settings > Secrets and variables >
#     Actions > Variables) set to aerod's git URL, and AEROD_REF below to the
#     tag or commit to build.
# With neither, the build step fails and says so.
# Vehicle files are OpenRocket .ork or RockSim .rkt designs, or aerod request
# files (the format of POST /v1/analyze, with the optional "flight" object for
# the verdict's profile and thresholds). aerod check walks the folder itself.
# The motors' RASP .eng files in MOTORS give the launch and burnout CG; a
# design whose motor has no file there is checked without a launch CG
# (IMPORT_MOTOR_UNKNOWN).
#
# Exit status of `aerod check`: 0 every vehicle passes (warn passes unless
# --strict), 1 a vehicle fails, 2 bad input (unreadable or invalid file); the
# check step's status is that status. aerod's own test suite runs the check
# steps of this file on a folder of designs (tests/ci/test_ci_example.py).

name: aerod check

on:
  push:
    paths: ["**.ork", "**.rkt", "**.json", "**.eng", ".github/workflows/aerod-check.yml"]
  pull_request:
    paths: ["**.ork", "**.rkt", "**.json", "**.eng", ".github/workflows/aerod-check.yml"]

env:
  AEROD_SRC: aerod                   # a vendored copy or submodule of aerod's source, if any
  AEROD_REPO: ${{ vars.AEROD_REPO }}  # else: aerod's git URL, a repository variable
  AEROD_REF: v0.1.0                  # the tag or commit of AEROD_REPO to build: pin it
  DESIGNS: designs                   # folder of .ork / .rkt / .json files
  MOTORS: motors                     # folder of the motors' .eng files

jobs:
  stability:
    runs-on: ubuntu-24.04
    steps:
      - uses: actions/checkout@v4
        with:
          submodules: true

      # Which aerod: the commit or tree of AEROD_SRC, or AEROD_REPO at AEROD_REF.
      - name: Locate aerod
        id: aerod
        run: |
          if [ -f "$AEROD_SRC/CMakeLists.txt" ]; then
            echo "key=src-$(git rev-parse "HEAD:$AEROD_SRC")" >> "$GITHUB_OUTPUT"
          elif [ -n "$AEROD_REPO" ]; then
            echo "key=repo-$AEROD_REF" >> "$GITHUB_OUTPUT"
          else
            echo "::error title=aerod check::no aerod source: add it at $AEROD_SRC (a git submodule or a vendored copy) or set the repository variable AEROD_REPO to its git URL (see the comments of this workflow)"
            exit 1
          fi

      - name: Cache the aerod build
        id: cache
        uses: actions/cache@v4
        with:
          path: aerod-bin
          key: aerod-${{ runner.os }}-${{ steps.aerod.outputs.key }}

      - name: Build aerod
        if: steps.cache.outputs.cache-hit != 'true'
        run: |
          src=$AEROD_SRC
          if [ ! -f "$src/CMakeLists.txt" ]; then
            src=aerod-src
            git clone --depth 1 --branch "$AEROD_REF" "$AEROD_REPO" "$src"
          fi
          sudo apt-get update -qq
          sudo apt-get install -y -qq --no-install-recommends \
            build-essential cmake pkg-config libmicrohttpd-dev libcjson-dev \
            libzip-dev zlib1g-dev libxml2-dev
          cmake -S "$src" -B aerod-build -DCMAKE_BUILD_TYPE=Release -DAEROD_BUILD_TESTS=OFF
          cmake --build aerod-build --target aerod -j "$(nproc)"
          mkdir -p aerod-bin && cp aerod-build/server/aerod aerod-bin/

      - name: Runtime libraries
        if: steps.cache.outputs.cache-hit == 'true'
        run: |
          sudo apt-get update -qq
          sudo apt-get install -y -qq --no-install-recommends libmicrohttpd12t64 libcjson1 \
            libzip4t64 zlib1g libxml2

      - name: aerod on PATH
        run: echo "$PWD/aerod-bin" >> "$GITHUB_PATH"

      # Annotations on the pull request (::error / ::warning file=...,line=...).
      # The status of aerod check (0 pass, 1 a design fails, 2 bad input) is
      # the status of the step: it is the script's last command.
      - name: Check every design
        run: |
          motors=()
          for m in "$MOTORS"/*.eng; do [ -e "$m" ] && motors+=(--motor "$m"); done
          aerod check --format github "${motors[@]}" "$DESIGNS"
        # Stricter clubs: add --strict (a warning fails the build too), or
        # thresholds of their own: --min-margin 1.5 --profile windy ...

      # The same verdicts as JUnit XML, for the test report view, even when
      # the step above failed (each vehicle's warnings are in its test case).
      - name: JUnit report
        if: always()
        run: |
          motors=()
          for m in "$MOTORS"/*.eng; do [ -e "$m" ] && motors+=(--motor "$m"); done
          # 0, 1 and 2 are verdicts, in the report; anything else (no aerod,
          # a crash) fails the step.
          aerod check --format junit "${motors[@]}" "$DESIGNS" > aerod-check.xml || [ $? -le 2 ]
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: aerod-check-junit
          path: aerod-check.xml
