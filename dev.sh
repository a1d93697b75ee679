#!/usr/bin/env bash
# posebridge's entry points for a fresh machine with Python 3.11+:
#   ./dev.sh run  [posebridge run flags]   set up, then run the bridge (no camera: replays the sample)
#   ./dev.sh test [pytest args]            set up (incl. test tools), then run the test suite
#   ./dev.sh vendor                        after changing package-lock.json: copy the viewer's modules
set -euo pipefail
cd "$(dirname "$0")"
PYTHON=${PYTHON:-python3}

setup_python() {
  if [ ! -x .venv/bin/python ]; then
    "$PYTHON" -m venv .venv
    .venv/bin/python -m pip install -q --upgrade pip
  fi
  # Reinstall only when pyproject.toml changed (the install is editable: code changes need none).
  local stamp=.venv/.posebridge-installed want
  want=$(cksum pyproject.toml)
  if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; then
    # opencv-contrib-python-headless replaced opencv-python-headless; both own cv2/, so the old one
    # goes first (removing it after the new one would delete the new one's files).
    if .venv/bin/python -m pip show -q opencv-python-headless >/dev/null 2>&1; then
      .venv/bin/python -m pip uninstall -q -y opencv-python-headless
    fi
    # convert: tflite and onnx, which `posebridge models install` needs (a plain install has neither);
    # ray: `posebridge batch --ray`, so its tests run (tests/test_batch.py).
    .venv/bin/python -m pip install -q -e '.[test,convert,ray]' 2> >(grep -v -e 'BuildBackendWarning' -e '^ ' -e '^!!' -e '^\*' >&2 || true)
    echo "$want" > "$stamp"
  fi
}

setup_node() {
  # The tests' JavaScript tools (three-vrm-animation, gltf-validator, three-vrm in Node) and the
  # source of the vendored viewer modules: from npm's lock, no CDN.
  if [ -f package.json ]; then
    if [ ! -d node_modules ] || [ package-lock.json -nt node_modules ]; then
      npm ci --no-audit --no-fund --loglevel=error
      touch node_modules
    fi
  fi
}

# The files the viewer's import map loads (bridge/viewer/index.html), as paths under node_modules.
# They are committed under bridge/viewer/vendor (with each package's LICENSE and package.json, which
# names its version) and ship as package data, so an installed posebridge needs no Node.js;
# tests/test_install.py checks that they are byte-identical to what `npm ci` installs from the lock.
VENDOR_FILES=(
  three/LICENSE three/package.json
  three/build/three.module.js three/build/three.core.js
  three/examples/jsm/loaders/GLTFLoader.js
  three/examples/jsm/utils/BufferGeometryUtils.js three/examples/jsm/utils/SkeletonUtils.js
  @pixiv/three-vrm/LICENSE @pixiv/three-vrm/package.json
  @pixiv/three-vrm/lib/three-vrm.module.js
)

vendor() {
  local dest=bridge/viewer/vendor f
  rm -rf "$dest/three" "$dest/@pixiv"  # a file the list no longer names goes too
  for f in "${VENDOR_FILES[@]}"; do
    mkdir -p "$dest/$(dirname "$f")"
    cp "node_modules/$f" "$dest/$f"
  done
  # -f: .gitignore's build/ also matches three/build.
  echo "dev.sh: copied ${#VENDOR_FILES[@]} files from node_modules into $dest (commit them: git add -f $dest)"
}

setup_system_test_tools() {
  # Debian chromium (viewer tests, driven by playwright) and liblo-tools (oscdump, an independent OSC parser).
  local need=()
  command -v chromium >/dev/null 2>&1 || need+=(chromium)
  command -v oscdump >/dev/null 2>&1 || need+=(liblo-tools)
  if [ ${#need[@]} -gt 0 ]; then
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
      apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need[@]}" >/dev/null
    else
      echo "dev.sh: please install ${need[*]} (e.g. sudo apt-get install -y ${need[*]}); the tests that need them will be skipped" >&2
    fi
  fi
}

cmd=${1:-}
[ $# -gt 0 ] && shift
case "$cmd" in
  run)
    setup_python  # no Node.js: the viewer's modules are vendored (bridge/viewer/vendor)
    exec .venv/bin/posebridge run "$@"
    ;;
  test)
    setup_python
    setup_node
    setup_system_test_tools
    .venv/bin/posebridge models install
    # Compile the solver's per-frame step into numba's cache once, before tests start processes
    # that would each compile it (a first run on a machine takes about 10 s).
    .venv/bin/python -c "import numpy as np; from posebridge.core.skeleton import default_skeleton; from posebridge.core.solver import Solver; Solver(default_skeleton()).solve_rows(np.zeros(1), np.zeros((1, 33, 5)))"
    exec .venv/bin/python -m pytest "$@"
    ;;
  vendor)
    setup_node
    vendor
    ;;
  *)
    echo "usage: ./dev.sh run [posebridge run flags] | ./dev.sh test [pytest args] | ./dev.sh vendor" >&2
    exit 2
    ;;
esac
