#!/usr/bin/env bash
# hexbench's one entry point for a fresh Debian machine: installs what is missing, builds
# incrementally, then runs the main job or the tests.
#
#   ./dev.sh run               set up, build, run the main job
#   ./dev.sh test              set up, build, run every test (what CI runs)
#   ./dev.sh test --sanitize   the same under AddressSanitizer + UndefinedBehaviorSanitizer
#   ./dev.sh bench             set up, build, run the benchmark programs and check speed targets
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(cmake make g++ libsimbody-dev libeigen3-dev libyaml-cpp-dev libgtest-dev libgmock-dev
          libbenchmark-dev libcli11-dev nlohmann-json3-dev gnuplot-nox libceres-dev
          pybind11-dev python3-dev python3-numpy)
# The tests also start a one-node Slurm cluster (tests/slurm/cluster.sh) and open the run index in
# a headless browser (tests/sim/app/index_browser_test.cc); the Python module's tests use pytest and
# its example matplotlib; pandas is there so that read()'s DataFrame form is tested.
TEST_PACKAGES=(slurm-wlm munge chromium gmsh calculix-ccx python3-pytest python3-matplotlib python3-pandas)

install_missing() {  # install_missing [extra packages...]
  local missing=()
  for p in "${PACKAGES[@]}" "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "dev.sh: installing ${missing[*]}" >&2
  local sudo=()
  [ "$(id -u)" -ne 0 ] && sudo=(sudo)
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

build() {  # build DIR [cmake options...]
  local dir=$1
  shift
  if [ ! -f "$dir/CMakeCache.txt" ]; then
    cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DHEXBENCH_WERROR=ON "$@" >/dev/null
  fi
  cmake --build "$dir" -j "$(nproc)"
}

command=${1:-}
shift || true
case "$command" in
  run)
    install_missing
    build build
    # The main job: every scenario in scenarios/, results in results/<scenario>/.
    ./build/sim/hexbench run scenarios --out results --jobs "$(nproc)"
    ;;
  test)
    install_missing "${TEST_PACKAGES[@]}"
    if [ "${1:-}" = "--sanitize" ]; then
      # The Python module is left out: a sanitized extension needs the sanitizer runtime preloaded
      # into Debian's interpreter (docs/python.md says how to run its tests so).
      build build-sanitize -DHEXBENCH_SANITIZE=ON -DHEXBENCH_BUILD_BENCHMARKS=OFF -DHEXBENCH_PYTHON=OFF
      ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
        ctest --test-dir build-sanitize --output-on-failure -j "$(nproc)"
    else
      build build
      ctest --test-dir build --output-on-failure -j "$(nproc)"
    fi
    ;;
  bench)
    install_missing
    build build
    status=0
    for b in build/tests/bench/*_benchmark; do "$b" || status=1; done
    PYTHONPATH=build/python /usr/bin/python3 tests/bench/python_benchmark.py --build build || status=1
    exit $status
    ;;
  *)
    sed -n '2,9p' "$0" >&2
    exit 2
    ;;
esac
