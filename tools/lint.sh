#!/usr/bin/env bash
# `make lint`: clang-format (.clang-format), clang-tidy (.clang-tidy, on the compile commands of
# BUILD) and ESLint (eslint.config.mjs, when node_modules has it) over the C++ and JavaScript
# sources. Reports every finding and exits non-zero when there is one; changes nothing.
#   LINT_FILES="a.cpp b.h"  check only these files (default: every tracked source file)
#   LINT_CHANGED=1          check only files changed against the merge base with main
#   LINT_TIDY=0             skip clang-tidy (the slow part: ~1 s per translation unit)
set -uo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
find_tools() {
  fmt=$(command -v clang-format-14 || command -v clang-format || true)
  tidy=$(command -v clang-tidy-14 || command -v clang-tidy || true)
}
find_tools
if [ -z "$fmt" ] || [ -z "$tidy" ]; then
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  $SUDO apt-get update -qq && $SUDO apt-get install -y -qq --no-install-recommends clang-format clang-tidy
  find_tools
fi
if [ -z "$fmt" ] || [ -z "$tidy" ]; then
  echo "lint: clang-format and clang-tidy are needed (apt-get install clang-format clang-tidy)" >&2
  exit 2
fi

if [ -n "${LINT_FILES:-}" ]; then
  files=$LINT_FILES
elif [ "${LINT_CHANGED:-0}" = 1 ]; then
  base=$(git merge-base HEAD main 2>/dev/null || git rev-parse HEAD)
  files=$(git diff --name-only --diff-filter=d "$base" -- '*.cpp' '*.h' '*.js' '*.mjs')
else
  files=$(git ls-files '*.cpp' '*.h' '*.js' '*.mjs' | grep -v '^web/vendor/')
fi
cpp=$(printf '%s\n' $files | grep -E '\.(cpp|h)$' || true)
js=$(printf '%s\n' $files | grep -E '\.(js|mjs)$' || true)
status=0

echo "== clang-format ($(printf '%s\n' $cpp | grep -c .) files)"
fmt_bad=0
for f in $cpp; do
  if ! "$fmt" --dry-run --Werror "$f" >/dev/null 2>&1; then
    echo "  $f: $("$fmt" "$f" | diff "$f" - | grep -c '^>') line(s) differ (run $fmt -i $f)"
    fmt_bad=$((fmt_bad + 1))
  fi
done
echo "clang-format: $fmt_bad file(s) not formatted"
[ $fmt_bad -eq 0 ] || status=1

if [ "${LINT_TIDY:-1}" != 0 ]; then
  if [ ! -f "$BUILD/compile_commands.json" ]; then
    echo "lint: $BUILD/compile_commands.json is missing: configure first (make build)" >&2
    exit 2
  fi
  units=$(printf '%s\n' $cpp | grep -E '^(src|apps)/.*\.cpp$' || true)
  echo "== clang-tidy ($(printf '%s\n' $units | grep -c .) translation units)"
  out=$(mktemp)
  for f in $units; do
    "$tidy" -p "$BUILD" --quiet --extra-arg=-Wno-unknown-warning-option "$f" 2>/dev/null
  done > "$out"
  findings=$(grep -cE ': (warning|error): ' "$out" || true)
  grep -E ': (warning|error): ' "$out" | sort -u
  echo "clang-tidy: $findings finding(s); by check:"
  grep -oE '\[[a-z-]+[a-z.-]*\]$' "$out" | sort | uniq -c | sort -rn
  rm -f "$out"
  [ "$findings" = 0 ] || status=1
fi

if [ -n "$js" ]; then
  if [ -x node_modules/.bin/eslint ]; then
    echo "== eslint"
    node_modules/.bin/eslint $js || status=1
  else
    echo "== eslint: not installed (npm install), skipped"
  fi
fi
exit $status
