#!/usr/bin/env bash
# Fails when an include breaks the layering (docs/design.md): a folder may include only folders
# before it in framework -> systems -> estimators -> planners -> scenario -> diagrams ->
# experiments, every library header is included as "hpomdp/<folder>/...", the tool's own headers
# ("tools/...", never installed) only from tools/, tests/ and bench/, test helpers ("tests/...")
# only from tests/ and bench/, and benchmark helpers ("bench/...") only from bench/.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
order=(framework systems estimators planners scenario diagrams experiments)
rank() { local i; for i in "${!order[@]}"; do [ "${order[$i]}" = "$1" ] && echo "$i" && return; done; echo -1; }

status=0
while IFS= read -r file; do
  top=${file%%/*}
  here=$(rank "$top")
  while IFS= read -r line; do
    inc=$(sed -E 's/^#include "([^"]+)".*/\1/' <<<"${line#*:}")
    lineno=${line%%:*}
    case $inc in
      hpomdp/*)
        dep=${inc#hpomdp/}; dep=${dep%%/*}
        there=$(rank "$dep")
        if [ "$there" -lt 0 ]; then
          echo "$file:$lineno: \"$inc\" names no library folder"; status=1
        elif [ "$here" -ge 0 ] && [ "$there" -gt "$here" ]; then
          echo "$file:$lineno: $top/ must not include the later folder $dep/ (\"$inc\")"; status=1
        fi ;;
      tools/*)
        if [ "$top" != tools ] && [ "$top" != tests ] && [ "$top" != bench ]; then
          echo "$file:$lineno: only the tool, its tests and benchmarks may include the tool's headers (\"$inc\")"; status=1
        fi ;;
      tests/*)
        if [ "$here" -ge 0 ] || [ "$top" = tools ]; then
          echo "$file:$lineno: library code must not include test helpers (\"$inc\")"; status=1
        fi ;;
      bench/*)
        if [ "$top" != bench ]; then
          echo "$file:$lineno: only benchmarks may include benchmark helpers (\"$inc\")"; status=1
        fi ;;
      *)
        # Same-folder relative includes are not used: every project header goes through hpomdp/.
        if [ -e "$inc" ] || [ -e "$(dirname "$file")/$inc" ]; then
          echo "$file:$lineno: include \"$inc\" as \"hpomdp/$inc\""; status=1
        fi ;;
    esac
  done < <(grep -n '^#include "' "$file" || true)
done < <(git ls-files '*.h' '*.cc' | grep -v '^examples/')
[ $status -eq 0 ] && echo "check-layering: every include goes down the stack"
exit $status
