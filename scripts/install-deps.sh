#!/usr/bin/env bash
# Installs the Debian 12 packages rollres needs to build, test and run. Idempotent:
# packages already present are skipped, so a second run costs a few seconds.
# Used by README.md, .ci/run and the Dockerfile.
#   scripts/install-deps.sh          build + test dependencies
#   scripts/install-deps.sh --build    only what building the rollres target needs (the Dockerfile)
#   scripts/install-deps.sh --runtime  only what the binary needs at run time
set -euo pipefail

build_pkgs=(
  build-essential cmake pkg-config ninja-build
  libeigen3-dev libsundials-dev nlohmann-json3-dev libcpp-httplib-dev
  libgtest-dev libgmock-dev libbenchmark-dev libsqlite3-dev libspdlog-dev zlib1g-dev
  libpq-dev postgresql haproxy python3-yaml
  libzip-dev libpugixml-dev
  libcli11-dev librsvg2-dev
  libboost-dev
  clang libclang-rt-14-dev
  python3-scipy python3-numpy python3-pandas python3-pil fonts-dejavu-core
  curl jq chromium wrk
)
runtime_pkgs=(
  libsundials-cvode6 libsundials-arkode5 libsundials-kinsol6 libsundials-nvecserial6 libsundials-sunlinsol3 libsundials-sunmatrix4
  libcpp-httplib0.11 libsqlite3-0 libspdlog1.10 libfmt9 libpq5 ca-certificates librsvg2-2 libcairo2 fonts-dejavu-core
  libzip4 libpugixml1v5
)

# What only the tests, benchmarks and fuzzing need (left out by --build).
test_only_pkgs=(libgtest-dev libgmock-dev libbenchmark-dev clang libclang-rt-14-dev python3-scipy python3-numpy
  python3-pandas python3-pil curl jq chromium postgresql haproxy python3-yaml)

if [[ "${1:-}" == "--runtime" ]]; then pkgs=("${runtime_pkgs[@]}"); else pkgs=("${build_pkgs[@]}"); fi
if [[ "${1:-}" == "--build" ]]; then
  pkgs=()
  for p in "${build_pkgs[@]}"; do [[ " ${test_only_pkgs[*]} " == *" $p "* ]] || pkgs+=("$p"); done
fi
# The page's plotting library comes from npm at build time (ui/package-lock.json; it works
# with Debian's node 18 and npm 9): Debian's nodejs and npm where no node is installed, Debian's
# npm where a node without npm is.
if [[ "${1:-}" != "--runtime" ]]; then
  if ! command -v node >/dev/null; then pkgs+=(nodejs npm)
  elif ! command -v npm >/dev/null; then pkgs+=(npm); fi
fi

# INSTALL_DEPS_LIST=1: print the package list of this mode and stop (tests/support/dockerfile_check.py).
if [[ -n "${INSTALL_DEPS_LIST:-}" ]]; then printf '%s\n' "${pkgs[@]}"; exit 0; fi

missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#pkgs[@]} packages present"
  exit 0
fi
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
