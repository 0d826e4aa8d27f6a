#!/usr/bin/env bash
# Installs the Debian packages that building, testing and plotting need (run as root); Slurm
# and munge are for the slurm_campaign test, which starts a one-node cluster of its own; chromium
# (headless) renders the HTML campaign report in the cli_report test; gcovr and llvm (llvm-cov)
# measure coverage in the hardening build; python3-yaml reads scripts/mutants.py's list.
set -euo pipefail
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends \
  cmake ninja-build g++ libeigen3-dev libsundials-dev libyaml-cpp-dev nlohmann-json3-dev \
  libcli11-dev libtbb-dev libgtest-dev libgmock-dev libbenchmark-dev librapidcheck-dev \
  liborocos-kdl-dev libbullet-dev libbullet-extras-dev \
  libboost-dev libpagmo-dev libopenmpi-dev openmpi-bin python3-matplotlib python3-numpy python3-yaml clang \
  libfuzzer-14-dev llvm gcovr clang-format slurm-wlm munge chromium >/dev/null
