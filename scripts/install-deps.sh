#!/usr/bin/env bash
# Installs the Debian packages pbound needs, only those that are missing.
set -euo pipefail
packages=(g++ cmake make pkg-config ccache
  libcgal-dev libgmp-dev libmpfr-dev libeigen3-dev
  coinor-libipopt-dev libnlopt-dev libnlopt-cxx-dev libboost-dev
  libcli11-dev nlohmann-json3-dev libfmt-dev libgtest-dev libbenchmark-dev
  gnuplot-nox fonts-dejavu-core chromium libpng-dev  # report figures; report and PNG checks in the tests
  python3 python3-jsonschema  # the tests validate specs and --json output against docs/schemas
  python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib  # the Python package, its tests and example
  help2man  # the man page, made from pbound --help-all
  libopenmpi-dev openmpi-bin)  # optional: the branch-and-bound across MPI ranks (mpirun)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
