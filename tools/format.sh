#!/usr/bin/env bash
# Formats every C++ source of the project with clang-format (Google style,
# .clang-format at the top level). Needs the clang-format package; not part
# of the build or the tests. `--check` lists unformatted files, exit 1 if any.
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.cc' '*.h')
if [[ "${1:-}" == "--check" ]]; then
  bad=0
  for f in "${files[@]}"; do
    if ! clang-format --dry-run --Werror "$f" >/dev/null 2>&1; then
      echo "$f"
      bad=1
    fi
  done
  exit "$bad"
fi
clang-format -i "${files[@]}"
