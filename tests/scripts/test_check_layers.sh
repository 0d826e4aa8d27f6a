#!/usr/bin/env bash
# The layer check passes on the repository and fails on a tree with one include against the
# layer order (core reaching up into pha), naming the file, the line and the include.
set -euo pipefail
script="$1"
repository="$2"
python3 "$script" "$repository"

tree=$(mktemp -d)
trap 'rm -rf "$tree"' EXIT
mkdir -p "$tree/core" "$tree/pha"
printf '#pragma once\n#include "pha/model.hpp"\n' > "$tree/core/bad.hpp"
printf '#pragma once\n#include "core/config.hpp"\n' > "$tree/pha/model.hpp"
if output=$(python3 "$script" "$tree"); then
  echo "FAIL: the layer check accepted core/bad.hpp including pha/model.hpp" >&2
  exit 1
fi
grep -q "core/bad.hpp:2: core may not include 'pha/model.hpp'" <<<"$output" || {
  echo "FAIL: the layer check did not name the file, line and include:" >&2
  echo "$output" >&2
  exit 1
}
echo "ok: $output"
