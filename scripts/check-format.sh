#!/usr/bin/env bash
# Fails when a C++ file differs from the house style (.clang-format). Debian's clang-format 14,
# which scripts/install-deps.sh installs. `bash scripts/check-format.sh --fix` formats in place.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
mapfile -t files < <(git ls-files '*.h' '*.cc')
if [ "${1:-}" = "--fix" ]; then
  clang-format -i "${files[@]}"
  exit 0
fi
clang-format --dry-run -Werror "${files[@]}"
echo "check-format: ${#files[@]} files follow .clang-format"
