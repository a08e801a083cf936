#!/usr/bin/env bash
# Installs the Debian 12 packages mpteb needs; does nothing when all are present.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libceres-dev libeigen3-dev libyaml-cpp-dev libcli11-dev libtbb-dev
  libopencv-dev libpcl-dev libcgal-dev libtorch-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  # BLAS for libtorch (via libblas.so.3): Social GAN training 1.7x faster than
  # ATLAS. Serial, so parallel episodes do not oversubscribe the cores. Its
  # alternatives priority (90) beats ATLAS (35), so it becomes active at once.
  libopenblas0-serial
  # tests/slurm/slurm_array_test.sh: a one-node Slurm cluster.
  slurm-wlm munge
  # make fuzz: libFuzzer (libclang_rt.fuzzer) with clang 14.
  clang-14 libclang-rt-14-dev
  # The ctest ReportInBrowser: `mpteb report`'s pages in headless Chromium,
  # driven from Debian's python3 by Selenium.
  chromium chromium-driver python3-selenium
  # The Python module (python/) and its tests, examples and benchmark, for
  # Debian's /usr/bin/python3.
  python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest
  python3-matplotlib
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install_deps: installing missing Debian packages: ${missing[*]}"
if [ "$(id -u)" -eq 0 ]; then
  sudo_cmd=()
elif command -v sudo >/dev/null 2>&1; then
  sudo_cmd=(sudo)
else
  echo "install_deps: need root or sudo to install: ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
