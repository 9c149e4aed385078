#!/usr/bin/env bash
# Installs the Debian 12 packages Stride needs. Safe to run again: does nothing when all are present.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config git clang-format
  liblcm-dev liblcm-bin liblcm-java libglib2.0-dev
  libbullet-dev libbullet-extras-dev liburdfdom-dev libeigen3-dev
  libyaml-cpp-dev libcli11-dev googletest libgtest-dev libgmock-dev libbenchmark-dev
  default-jdk-headless libjchart2d-java gnuplot-nox iproute2 util-linux procps tmux
  default-jre xvfb coinor-libipopt-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  exit 0
fi
if [[ $(id -u) -ne 0 ]]; then
  echo "stride setup: missing packages: ${missing[*]}; run as root or: sudo apt-get install ${missing[*]}" >&2
  exit 1
fi
echo "stride setup: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
