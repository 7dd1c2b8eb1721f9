#!/usr/bin/env bash
# Install what partsynth needs and is missing: Debian packages (apt, sudo when not root), then npm
# packages from package-lock.json. Idempotent and quiet when everything is present.
#   tools/install-deps.sh demo   what `make demo` needs: compiler, CMake and the libraries of the
#                                partsynth binary, node/npm for the viewer's three.js
#   tools/install-deps.sh [all]  also what the tests and benchmarks need: GoogleTest, Google
#                                Benchmark, CGAL (the SDF's peer), Chromium (the browser tests),
#                                pybind11, NumPy and pytest for Debian's /usr/bin/python3 (the
#                                Python module, python/) and Dask (partsynth-dask, docs/SCALE.md)
# The same package names serve Debian 12 and Debian 13 (libembree-dev is Embree 3 on 12, Embree 4
# on 13; CMake picks either, cmake/dependencies.cmake).
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-all}
case "$mode" in demo | all) ;; *) echo "usage: $0 [demo|all]" >&2; exit 2 ;; esac

packages=(cmake g++ make pkg-config libeigen3-dev libtbb-dev libsqlite3-dev nlohmann-json3-dev
  libcli11-dev libtinyobjloader-dev libtinygltf-dev libnanoflann-dev libcpp-httplib-dev
  libspectra-dev libembree-dev libboost-dev)
if [ "$mode" = all ]; then
  packages+=(libcgal-dev libsuitesparse-dev libgtest-dev libgmock-dev libbenchmark-dev chromium
    python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest python3-distributed
    python3-dask)
fi
command -v node >/dev/null 2>&1 || packages+=(nodejs)
command -v npm >/dev/null 2>&1 || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  case "$status" in *"install ok installed"*) ;; *) missing+=("$p") ;; esac
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# npm packages (three.js for the viewer; the glTF validator for tests; playwright-core drives
# Debian's chromium in the browser tests).
if [ -f package-lock.json ]; then
  stamp=node_modules/.partsynth-lock
  if [ ! -f "$stamp" ] || ! cmp -s package-lock.json "$stamp"; then
    echo "install-deps: npm ci"
    npm ci --no-audit --no-fund --loglevel=error
    cp package-lock.json "$stamp"
  fi
fi
