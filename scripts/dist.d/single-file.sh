#!/usr/bin/env bash
# The single-file build: dist/relativistic-springs.html, with the wasm, JS and CSS of dist/ inlined.
set -euo pipefail
cd "$(dirname "$0")/../.."
node scripts/single-file.mjs dist dist/relativistic-springs.html
