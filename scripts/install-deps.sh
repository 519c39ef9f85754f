#!/usr/bin/env bash
# Installs the Debian 12 packages aerowrench needs. Idempotent and non-interactive; run as root.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config clang-format clang  # clang: libFuzzer (scripts/fuzz.sh)
  libeigen3-dev
  libbullet-dev libbullet-extras-dev
  liburdfdom-dev libassimp-dev
  liborocos-kdl-dev  # numeric inverse kinematics (src/sim/model/arm_kinematics.cpp)
  libutfcpp-dev  # a URDF checked as UTF-8 before TinyXML reads it (src/sim/model/xml_text.hpp)
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libssl-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libmujoco-dev libqhull-dev  # mujocoConfig.cmake lists /usr/include/libqhull_r
  python3-matplotlib python3-numpy
  pybind11-dev python3-pybind11 python3-pytest  # the Python module and its tests (python/)
  slurm-wlm munge  # the local cluster of the slurm tests (scripts/with_slurm.sh)
  valgrind  # memcheck on every URDF (test/memcheck/urdf_inputs.sh)
  libjs-three chromium  # aerowrench replay copies three.js r111; its page's test (ctest -L browser)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

if [[ $(id -u) -ne 0 ]]; then
  echo "install-deps: missing ${missing[*]}; run this script as root" >&2
  exit 1
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
