#!/usr/bin/env bash
# Fails when a tracked C++ file is not formatted with clang-format-16 (.clang-format).
set -euo pipefail
cd "$(dirname "$0")/.."
bad=0
while IFS= read -r f; do
  if ! clang-format-16 --dry-run --Werror "$f" >/dev/null 2>&1; then
    echo "not formatted: $f (run: clang-format-16 -i $f)"
    bad=1
  fi
done < <(git ls-files '*.h' '*.cxx' 2>/dev/null || find app modules tools tests plugins -name '*.h' -o -name '*.cxx')
exit $bad
