#!/usr/bin/env bash
# Builds the deployable static site in dist/: index.html, www/ (JS, CSS, icon), pkg/ (JS glue and
# the release .wasm, optimised by binaryen's wasm-opt from npm). Every URL in it is relative.
set -euo pipefail
cd "$(dirname "$0")/.."

crate=relativistic_springs
cargo build --lib --profile wasm --target wasm32-unknown-unknown
rm -rf target/wasm-bindgen dist
wasm-bindgen --target web --no-typescript --out-dir target/wasm-bindgen \
  "target/wasm32-unknown-unknown/wasm/$crate.wasm"

mkdir -p dist/pkg
cp target/wasm-bindgen/$crate.js dist/pkg/
# -Oz: 2.1 KB less gzipped than -O3 on the opt-level z build (BENCHMARKS.md, "Why the wasm is built for size");
# --converge repeats the passes until the module stops shrinking (about 0.6 KB more);
# --low-memory-unused lets it fold constant offsets into loads and stores (2.5 KB), which holds
# for Rust's wasm layout: the stack grows down from 1 MiB and the data lies above it, so no
# address below 1024 is ever used; the producers and target-features sections are metadata.
# --one-caller-inline-max-function-size=3000: a function of more than 3000 bytes called from one
# place stays a function instead of being inlined there (binaryen's default inlines any size):
# 3.9 KB less gzipped (zlib -9: 256 086 -> 252 227 bytes on 22 Dec 2026), the raw size within
# 14 bytes; a call into a function that large costs nothing measurable (bench-web's core steps
# per second and chapter 4's frames within their noise). Limits of 1000 and 20 gave 250.7 and
# 237.4 KB but slowed the classical and combined workloads by up to 30 %.
node_modules/binaryen/bin/wasm-opt -Oz --converge --low-memory-unused \
  --one-caller-inline-max-function-size=3000 \
  --strip-producers --strip-target-features \
  --enable-bulk-memory --enable-nontrapping-float-to-int --enable-reference-types \
  --enable-sign-ext --enable-mutable-globals \
  "target/wasm-bindgen/${crate}_bg.wasm" -o "dist/pkg/${crate}_bg.wasm"
cp index.html dist/
cp -r www dist/www
# Optional extra build steps (the single-file build, say) live in scripts/dist.d/.
for step in scripts/dist.d/*.sh; do [ -e "$step" ] && bash "$step"; done

wasm_bytes=$(wc -c < "dist/pkg/${crate}_bg.wasm")
gz_bytes=$(gzip -9 -c "dist/pkg/${crate}_bg.wasm" | wc -c)
echo "dist: built dist/ (wasm ${wasm_bytes} bytes, ${gz_bytes} gzipped)"
