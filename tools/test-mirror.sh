#!/usr/bin/env bash
# Source files of the library and the CLI without a test file of the same name
# (tests/**/NAME_test.cpp or python/tests/test_NAME.py). Many are tested through another file's
# tests (a scenario, the CLI, the server); the list is what "tests mirror sources" still lacks.
cd "$(dirname "$0")/.."
n=0
for f in $(git ls-files 'src/partsynth/*.cpp' 'apps/partsynth/*.cpp' | grep -v '/main\.cpp$'); do
  s=$(basename "$f" .cpp)
  if [ -z "$(find tests python/tests \( -name "${s}_test.*" -o -name "test_${s}.py" \) -print -quit)" ]; then
    echo "$f"
    n=$((n + 1))
  fi
done
echo "$n of $(git ls-files 'src/partsynth/*.cpp' 'apps/partsynth/*.cpp' | grep -vc '/main\.cpp$') source files have no test file of their name" >&2
