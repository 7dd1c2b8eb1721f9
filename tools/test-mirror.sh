#!/usr/bin/env bash
# Source files of the library and the CLI without a test file of the same name
# (tests/**/NAME_test.cpp or python/tests/test_NAME.py) and without a line
#   // Tested by tests/PATH (reason)
# naming the existing test file that covers them (a scenario, the CLI, the server, a sibling's
# test). A "Tested by" line that names a missing file is reported too. The list is what "tests
# mirror sources" still lacks.
cd "$(dirname "$0")/.."
n=0
total=0
for f in $(git ls-files 'src/partsynth/*.cpp' 'apps/partsynth/*.cpp' | grep -v '/main\.cpp$'); do
  total=$((total + 1))
  s=$(basename "$f" .cpp)
  if [ -n "$(find tests python/tests \( -name "${s}_test.*" -o -name "test_${s}.py" \) -print -quit)" ]; then
    continue
  fi
  named=$(grep -oE '^// Tested by [^ ]+' "$f" | head -1 | cut -d' ' -f4)
  if [ -n "$named" ] && [ -f "$named" ]; then continue; fi
  if [ -n "$named" ]; then echo "$f: names $named, which does not exist"; else echo "$f"; fi
  n=$((n + 1))
done
echo "$n of $total source files have no test file of their name and name none" >&2
[ "$n" -eq 0 ]
