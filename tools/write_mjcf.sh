#!/usr/bin/env bash
# Rewrites the generated MJCF files in mjcf/ (kind "generated" in
# mjcf/models.txt) from the experiments' --write-mjcf, after a change to
# a generator. Hand-written files (kind "source") are left alone.
#
#   bash tools/write_mjcf.sh [build folder (build)]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build}/bin
while read -r file dof kind exe args; do
  [[ -z "$file" || "$file" == \#* || "$kind" != generated ]] && continue
  # shellcheck disable=SC2086  # the arguments are words
  "$bin/$exe" $args --quiet --write-mjcf "mjcf/$file"
  echo "mjcf/$file ($exe $args, $dof degrees of freedom)"
done <mjcf/models.txt
