#!/usr/bin/env bash
# Installs recoverdyn's build and test dependencies from Debian packages (bookworm).
# Safe to rerun: only missing packages are installed.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libginac-dev libcln-dev            # symbolic engine (generator only)
  libeigen3-dev                      # runtime linear algebra
  libfmt-dev catch2 libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libboost-dev                       # Boost.Odeint integrators
  libsundials-dev                    # CVODE BDF for the stiff flexible-joint loops (runtime)
  gnuplot-nox                        # figures
  libbenchmark-dev                   # bench/
  liburdfdom-dev                     # URDF import (generator/description/urdf_reader.cpp)
  libssl-dev                         # SHA-256 keys of the run-time robot cache (generator/compile)
  clang-14 libclang-rt-14-dev        # libFuzzer harnesses and sanitizer runtimes (fuzz/)
  python3-dev pybind11-dev python3-numpy   # the Python module (python/, docs/python.md)
  python3-pytest python3-yaml python3-matplotlib   # its tests and examples/python
  libopenmpi-dev openmpi-bin         # `recoverdyn sweep` over MPI ranks (generator/cli/sweep_mpi.cpp)
)
if [[ "${RECOVERDYN_WITH_PEERS:-1}" == 1 ]]; then
  packages+=(libmujoco-dev libdart-dev liborocos-kdl-dev liburdfdom-dev)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}" >&2
  SUDO=""; [[ $(id -u) -ne 0 ]] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
