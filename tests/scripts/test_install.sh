#!/usr/bin/env bash
# `cmake --install` gives a prefix that another CMake project uses through find_package(handover),
# and the installed handover runs from wherever the prefix is moved, with its own configs.
set -euo pipefail
build="$1"
flags="${2:-}"  # the build's CMAKE_CXX_FLAGS: a sanitizer build's libraries need them to link
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cmake --install "$build" --prefix "$scratch/prefix" >/dev/null
mv "$scratch/prefix" "$scratch/moved"

mkdir -p "$scratch/consumer"
cat > "$scratch/consumer/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.22)
project(consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(handover REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE handover::pha)
CMAKE
cat > "$scratch/consumer/main.cpp" <<'CPP'
#include <iostream>
#include "pha/model.hpp"
int main(int, char** argv) {
  const handover::PhaModel model = handover::PhaModel::load(argv[1]);
  std::cout << model.mode_count() << " modes\n";
}
CPP
cmake -S "$scratch/consumer" -B "$scratch/consumer/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$scratch/moved" "-DCMAKE_CXX_FLAGS=$flags" >/dev/null
cmake --build "$scratch/consumer/build" >/dev/null
modes=$("$scratch/consumer/build/consumer" "$scratch/moved/share/handover/configs/pha_model.yaml")
[ "$modes" = "3 modes" ] || { echo "FAIL: the consumer read '$modes'" >&2; exit 1; }

# The moved program reads the moved configs: a scenario added there only is found.
sed -i 's/^scenarios:$/scenarios:\n  moved_only: {}/' "$scratch/moved/share/handover/configs/task.yaml"
(cd "$scratch" && env -u HANDOVER_CONFIG_DIR "$scratch/moved/bin/handover" simulate \
  --scenario moved_only -o "$scratch/run.csv" >/dev/null)
[ -s "$scratch/run.csv" ] || { echo "FAIL: the moved handover wrote no trace" >&2; exit 1; }
echo "ok: find_package(handover) from a moved prefix; its handover read its own configs"
