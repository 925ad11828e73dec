#!/usr/bin/env bash
# `make test`: runs every kind of test, keeps going after a failure, and ends with a summary
# naming each part that failed. Exits non-zero when any part failed.
set -uo pipefail
cd "$(dirname "$0")/.."

passed=0; failed=0; failures=()
part() {
  local name=$1; shift
  printf '\n==== %s: %s\n' "$name" "$*"
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); failures+=("$name"); fi
}

part native cargo test
part unit make --no-print-directory test-unit
part wasm make --no-print-directory test-wasm
part e2e make --no-print-directory test-e2e

printf '\n==== summary\n'
[ "$failed" -eq 0 ] || printf 'failed parts: %s\n' "${failures[*]}"
printf 'test parts: %d passed, %d failed\n' "$passed" "$failed"
[ "$failed" -eq 0 ]
