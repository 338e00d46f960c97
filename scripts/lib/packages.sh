# Sourced by the scripts: installs missing Debian packages, and nothing when all are present
# (apt-get update only runs when something is missing).
require_packages() {
  local missing=()
  local pkg
  for pkg in "$@"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "error: need root (or sudo) to install: ${missing[*]}" >&2; return 1; }
    sudo=(sudo)
  fi
  echo "installing: ${missing[*]}"
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

# Every Debian package a script or test uses is in one of these lists, and nowhere else:
# lint.dependencies (scripts/check-dependencies) fails when a test imports a Python module or
# calls a program whose package no list names (a fresh machine has none of them).

# What every build of the project needs on a Debian 12 host.
BIRP_BUILD_PACKAGES=(cmake make g++ python3 libeigen3-dev libgtest-dev libbenchmark-dev nlohmann-json3-dev
                     libcli11-dev libtomlplusplus-dev)

# Cross builds and their emulators (toolchains/, tests/mcu/): ARM Linux and Cortex-M compilers,
# GoogleTest's sources (cross builds compile them), qemu-user and qemu-system-arm.
BIRP_CROSS_PACKAGES=(googletest g++-aarch64-linux-gnu g++-arm-linux-gnueabihf gcc-arm-none-eabi
                     libstdc++-arm-none-eabi-newlib libnewlib-arm-none-eabi qemu-user qemu-system-arm)

# What the native test suites use beyond the build: the formatter (lint.format), numpy (the NPY
# tests check our files against numpy's reader), git (lint.format lists the tracked files), dpkg
# for the packages' checks and systemd for systemd-analyze verify of their unit (installed, not
# running: nothing here needs a running systemd).
BIRP_TEST_PACKAGES=(clang-format python3-numpy git dpkg systemd)

# The vcan tests and the demo's robot loop: can-utils and python3-can as independent peers on the
# bus, QEMU with busybox and cpio for the VM that has SocketCAN (tests/vcan/README.md), iproute2
# for a host whose kernel has vcan (run-in-vcan tries it before booting the VM).
BIRP_VCAN_PACKAGES=(can-utils python3-can qemu-system-x86 busybox-static cpio iproute2)

# The fuzz stage (the fuzz preset, tests/fuzz): clang and its libFuzzer and sanitizer runtimes.
BIRP_FUZZ_PACKAGES=(clang libclang-rt-14-dev)

# The Python module and its tests (python/, the python stage): the interpreter's headers, pybind11,
# numpy (already a test package), pytest, matplotlib for the examples, and pip, setuptools, wheel
# and venv for `pip install ./python` (python/setup.py) into a venv, offline.
BIRP_PYTHON_PACKAGES=(python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib
                      python3-pip python3-setuptools python3-wheel python3-venv)

# By hand only (scripts/tidy): too slow for CI.
BIRP_TIDY_PACKAGES=(clang-tidy)
