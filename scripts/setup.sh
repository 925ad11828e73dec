#!/usr/bin/env bash
# Installs what building and testing need, skipping whatever is already present, so a second
# run takes seconds. Usage: scripts/setup.sh [build|test]   (test also brings the browser)
set -euo pipefail
cd "$(dirname "$0")/.."

WASM_BINDGEN_VERSION=0.2.130   # must equal the wasm-bindgen pinned in Cargo.toml
WASM_PACK_VERSION=0.15.1
what=${1:-test}

say() { printf 'setup: %s\n' "$*"; }
fail() { printf 'setup: cannot install %s. %s\n' "$1" "$2" >&2; exit 1; }

command -v cargo >/dev/null || fail "cargo" "Install Rust with rustup (https://rustup.rs), then run make again."
command -v node >/dev/null && command -v npm >/dev/null \
  || fail "node/npm" "Install Node.js 20 or newer (Debian: apt-get install nodejs npm)."

if ! rustup target list --installed 2>/dev/null | grep -qx wasm32-unknown-unknown; then
  say "adding the wasm32-unknown-unknown target"
  rustup target add wasm32-unknown-unknown || fail "the wasm32 target" "Run: rustup target add wasm32-unknown-unknown"
fi

if [ "$(wasm-bindgen --version 2>/dev/null | awk '{print $2}')" != "$WASM_BINDGEN_VERSION" ]; then
  say "installing wasm-bindgen-cli $WASM_BINDGEN_VERSION (takes several minutes once)"
  # Not --locked: one of the CLI's locked dependencies is no longer in the registry.
  cargo install wasm-bindgen-cli --version "$WASM_BINDGEN_VERSION" \
    || fail "wasm-bindgen-cli" "Run: cargo install wasm-bindgen-cli --version $WASM_BINDGEN_VERSION"
fi

# npm packages: wasm-opt (binaryen; Debian's wasm-opt 108 emits a wasm Chromium rejects) and playwright-core.
# esbuild bundles the single-file build (dist/relativistic-springs.html).
if [ ! -x node_modules/binaryen/bin/wasm-opt ] || [ ! -d node_modules/playwright-core ] \
   || [ ! -d node_modules/esbuild ] \
   || [ package-lock.json -nt node_modules/.package-lock.json ]; then
  say "installing the npm tools (binaryen, playwright-core, esbuild)"
  npm ci --no-audit --no-fund || fail "the npm tools" "Run: npm ci"
fi

[ "$what" = test ] || exit 0

if [ "$(wasm-pack --version 2>/dev/null | awk '{print $2}')" = "" ]; then
  say "installing wasm-pack $WASM_PACK_VERSION (takes several minutes once)"
  cargo install wasm-pack --version "$WASM_PACK_VERSION" \
    || fail "wasm-pack" "Run: cargo install wasm-pack --version $WASM_PACK_VERSION"
fi

if [ ! -x /usr/bin/chromium ] || [ ! -x /usr/bin/chromedriver ]; then
  say "installing Debian's chromium and chromium-driver"
  if [ "$(id -u)" -eq 0 ]; then apt_get=(apt-get); else apt_get=(sudo apt-get); fi
  { "${apt_get[@]}" update && DEBIAN_FRONTEND=noninteractive "${apt_get[@]}" install -y chromium chromium-driver; } \
    || fail "chromium" "Run: apt-get install chromium chromium-driver (Debian's packages; the tests drive /usr/bin/chromium)"
fi
