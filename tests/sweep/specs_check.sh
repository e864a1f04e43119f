#!/usr/bin/env bash
# Every sweep spec shipped with the project is valid against the
# experiments as built: `sweep SPEC --list` reads the spec and has the
# experiment check its fixed parameters and every axis value.
#
#   specs_check.sh <bin dir> <source root>
set -uo pipefail
bin=$1; root=$2
fails=0; n=0
for spec in "$root"/experiments/*/sweeps/*.toml "$root"/experiments/sweep/examples/*.toml; do
  n=$((n + 1))
  if out=$("$bin/sweep" "$spec" --list --quiet 2>&1); then
    echo "ok   ${spec#"$root"/} ($(printf '%s\n' "$out" | wc -l) lines)"
  else
    echo "FAIL ${spec#"$root"/}: $out"; fails=$((fails + 1))
  fi
done
echo "specs check: $n specs, $fails failures"
[ "$n" -ge 1 ] && exit $((fails > 0))
