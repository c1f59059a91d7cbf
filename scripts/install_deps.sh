#!/usr/bin/env bash
# Installs the Debian 12 packages lidarmesh needs to build, test and plot (slurm-wlm and munge:
# the one-node cluster of scripts/slurm_local.sh that the `slurm` test runs experiments on;
# librosbag-storage-dev, libsensor-msgs-dev and libroscpp-core-dev: reading and writing ROS 1
# bags of sensor_msgs/PointCloud2, modules/io/bag_*;
# clang and libfuzzer-14-dev: the fuzz targets of scripts/fuzz.sh; libzstd-dev: final mesh tiles
# compressed after meshoptimizer's codecs, modules/maps/detail/tile_codec; libjemalloc-dev:
# the CLI's allocator, pipelines/cli/allocator.cpp; dpkg-dev: dpkg-source, which unpacks
# Debian's oneTBB source for the TSan build of scripts/onetbb_tsan.sh; libcpp-httplib-dev:
# the HTTP server of `lidarmesh view`, pipelines/view/; chromium: the browser its test drives
# headless; npm (with Debian's nodejs), unless an npm is already on PATH (a nodejs of another
# origin that bundles npm conflicts with Debian's npm package): it installs the page's three.js
# and the test's puppeteer-core from pipelines/view/web/package-lock.json, see the end);
# libceres-dev: the loop-closure pose graph, optimised on SE(3), modules/loop_closure/).
# Idempotent: when every package is present it returns in about a second without calling apt.
# Run as root (or with sudo available).
set -euo pipefail

PACKAGES=(
  cmake g++ make git pkg-config
  libeigen3-dev libboost-dev libyaml-cpp-dev libtbb-dev nlohmann-json3-dev
  libpcl-dev libflann-dev libnanoflann-dev
  libembree-dev libopen3d-dev libopenvdb-dev
  libcli11-dev catch2 libbenchmark-dev
  libmeshoptimizer-dev libzstd-dev libjemalloc-dev
  librosbag-storage-dev libsensor-msgs-dev libroscpp-core-dev
  python3-matplotlib python3-numpy python3-scipy
  python3-dev pybind11-dev
  slurm-wlm munge
  clang libfuzzer-14-dev dpkg-dev
  libcpp-httplib-dev chromium
  libceres-dev
)
if ! command -v npm >/dev/null; then PACKAGES+=(npm); fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# `lidarmesh view`'s page (three.js) and its browser test (puppeteer-core), exactly as
# pinned in package-lock.json: `npm ci`, skipped when node_modules already holds that lock
# (npm keeps a copy of the lock it installed in node_modules/.package-lock.json). Nothing is
# downloaded when the viewer runs.
install_web() {
  local web
  web="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/pipelines/view/web"
  if [ -f "$web/node_modules/.package-lock.json" ] &&
     [ "$web/node_modules/.package-lock.json" -nt "$web/package-lock.json" ] &&
     [ -f "$web/node_modules/three/build/three.module.js" ] &&
     [ -d "$web/node_modules/puppeteer-core" ]; then
    echo "install_deps: $web/node_modules matches package-lock.json"
    return 0
  fi
  if ! command -v npm >/dev/null; then
    echo "install_deps: no npm (it comes with nodejs): $web/node_modules not installed;" \
         "lidarmesh view and its browser test need it" >&2
    return 0
  fi
  echo "install_deps: npm ci in $web"
  # Not fatal: without the registry the build and every other test still run, and
  # `lidarmesh view` and its browser test say that node_modules is missing.
  if ! (cd "$web" && npm ci --no-audit --no-fund --loglevel=error --fetch-timeout=20000 \
                                --fetch-retries=1); then
    echo "install_deps: npm ci failed in $web (no npm registry?): lidarmesh view and its" \
         "browser test need it; run scripts/install_deps.sh again with the registry" >&2
  fi
}

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#PACKAGES[@]} packages present"
  install_web
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install_deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
install_web
