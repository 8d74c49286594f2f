#!/usr/bin/env bash
# Installs everything dpmapp needs to build, run and test on Debian 12 (run as root).
# Idempotent: packages already present are skipped by apt, so CI can call it every time.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config git
  libyaml-cpp-dev libeigen3-dev libopenmpi-dev openmpi-bin
  libhdf5-dev libpugixml-dev libmuparser-dev libvtk9-dev
  libcli11-dev libfmt-dev libspdlog-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-pip python3-venv
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
# Python tools for tests and validation: an independent JSON Schema validator, YAML for case variants,
# numpy and matplotlib for the validation checks and their figures, h5py to read HDF5 output independently;
# wheel so that `pip install --no-build-isolation ./python` (the reader, offline) builds with this setuptools.
python_tools=(check-jsonschema pyyaml numpy matplotlib h5py wheel)
if [ ! -x .venv/bin/python ] || ! .venv/bin/python -c "import yaml, numpy, matplotlib, h5py, wheel" 2>/dev/null \
    || [ ! -x .venv/bin/check-jsonschema ]; then
  python3 -m venv .venv
  .venv/bin/pip install -q "${python_tools[@]}"
fi
