// Builds dist/relativistic-springs.html: the whole site in one HTML file that works opened from
// disk (file://) or uploaded to a learning-management system that takes a single file.
//
// From the already built dist/: every `<script type="module" src>` is bundled by esbuild into one
// inline module, with the wasm-bindgen glue's default `init()` replaced by one that hands it the
// .wasm as bytes decoded from base64 (a page opened from file:// cannot fetch its wasm);
// stylesheets become <style>, the icon and images become data: URLs. The page's CSP meta tag is
// replaced by a stricter one that allows the inline script by its sha256 hash, not 'unsafe-inline'.
//
// Usage: node scripts/single-file.mjs [DIST_DIR] [OUT_FILE]
import { build } from 'esbuild';
import { createHash } from 'node:crypto';
import { readFile, writeFile } from 'node:fs/promises';
import { dirname, extname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const CRATE = 'relativistic_springs';
const GLUE = `pkg/${CRATE}.js`;
const WASM = `pkg/${CRATE}_bg.wasm`;
const DATA_TYPES = { '.svg': 'image/svg+xml', '.png': 'image/png', '.jpg': 'image/jpeg', '.ico': 'image/x-icon' };

/** The single file's policy: nothing loads from anywhere; `hashes` are the inline scripts'. */
export function singleFilePolicy(hashes) {
  const scripts = hashes.map((h) => `'sha256-${h}'`).join(' ');
  return `default-src 'none'; script-src ${scripts} 'wasm-unsafe-eval'; style-src 'unsafe-inline'; `
    + "img-src data: blob:; base-uri 'none'; form-action 'none'";
}

/** The module that stands in for the glue: same exports, but `init()` instantiates inlined bytes. */
function inlineGlue(gluePath, wasmBase64) {
  const glue = JSON.stringify(gluePath);
  return `import glueInit from ${glue};
export * from ${glue};
const WASM_BASE64 = ${JSON.stringify(wasmBase64)};
/** Starts the module from the bytes inlined in this file (no fetch, so file:// works). */
export default function init() {
  const text = atob(WASM_BASE64);
  const bytes = new Uint8Array(text.length);
  for (let i = 0; i < text.length; i += 1) bytes[i] = text.charCodeAt(i);
  return glueInit({ module_or_path: bytes });
}
`;
}

/** Bundles the module at `entry` (inside `dist`) into one script, with the wasm inlined. */
async function bundle(dist, entry, wasmBase64) {
  const gluePath = resolve(dist, GLUE);
  const swapGlue = {
    name: 'inline-wasm',
    setup(b) {
      b.onResolve({ filter: new RegExp(`${CRATE}\\.js$`) }, (args) => {
        if (args.namespace === 'inline-wasm') return { path: gluePath };
        const target = resolve(args.resolveDir, args.path);
        return target === gluePath ? { path: 'glue', namespace: 'inline-wasm' } : undefined;
      });
      b.onLoad({ filter: /.*/, namespace: 'inline-wasm' }, () => ({
        contents: inlineGlue(gluePath, wasmBase64),
        resolveDir: dirname(gluePath),
        loader: 'js',
      }));
    },
  };
  const result = await build({
    entryPoints: [resolve(dist, entry)],
    bundle: true,
    format: 'esm',
    target: 'es2022',
    minify: true,
    write: false,
    logLevel: 'warning',
    plugins: [swapGlue],
  });
  const code = result.outputFiles[0].text.trim();
  // Inside <script>, these sequences would end the script or change how it is parsed.
  if (/<\/script|<!--/i.test(code)) throw new Error(`${entry}: the bundle contains "</script" or "<!--"`);
  return code;
}

async function dataUrl(dist, ref) {
  const type = DATA_TYPES[extname(ref).toLowerCase()];
  if (!type) throw new Error(`${ref}: no data: URL type for this file`);
  const bytes = await readFile(join(dist, ref));
  return `data:${type};base64,${bytes.toString('base64')}`;
}

function isLocal(ref) {
  return !/^([a-z][a-z0-9+.-]*:|#|\?|\/\/)/i.test(ref) && ref !== '';
}

/** Replaces every match of `pattern` in `html` with the awaited result of `fn(match, ...groups)`. */
async function replaceAsync(html, pattern, fn) {
  const parts = [];
  let last = 0;
  for (const m of html.matchAll(pattern)) {
    parts.push(html.slice(last, m.index), await fn(...m));
    last = m.index + m[0].length;
  }
  parts.push(html.slice(last));
  return parts.join('');
}

/** Inlines the stylesheets and turns the local images (the icon) into data: URLs. */
async function inlineAssets(dist, html) {
  let out = await replaceAsync(html, /<link\b[^>]*\brel="stylesheet"[^>]*\bhref="([^"]+)"[^>]*>/g, async (tag, href) => {
    const css = await readFile(join(dist, href), 'utf8');
    if (/url\(|@import|<\/style/i.test(css)) throw new Error(`${href}: url(), @import or </style> cannot be inlined`);
    return `<style>\n${css}</style>`;
  });
  out = await replaceAsync(out, /\b(src|href)="([^"]+)"/g, async (attr, name, ref) =>
    (isLocal(ref) && /\.(svg|png|jpg|ico)$/i.test(ref) ? `${name}="${await dataUrl(dist, ref)}"` : attr));
  const left = [...out.matchAll(/<(?:link|img|source|iframe|script)\b[^>]*\b(?:src|href)="([^"]+)"/g)]
    .map((m) => m[1]).filter((ref) => isLocal(ref) && !/\.m?js$/.test(ref));
  if (left.length) throw new Error(`index.html loads files that the single file cannot carry: ${left.join(', ')}`);
  return out;
}

/** Turns dist/index.html into the single file's text. */
export async function singleFile(dist) {
  const page = await readFile(join(dist, 'index.html'), 'utf8');
  const scripts = page.match(/<script\b[^>]*>/g) ?? [];
  if (!scripts.length || scripts.some((tag) => !/\btype="module"/.test(tag) || !/\bsrc="/.test(tag))) {
    throw new Error('index.html must load only module scripts by src (no inline or classic script)');
  }
  let html = await inlineAssets(dist, page);
  const policy = /<meta http-equiv="Content-Security-Policy" content="[^"]*">/;
  if (!policy.test(html)) throw new Error('index.html has no Content-Security-Policy meta tag to replace');
  // Scripts last, so that nothing above rewrites text inside them.
  const wasmBase64 = (await readFile(join(dist, WASM))).toString('base64');
  const hashes = [];
  html = await replaceAsync(html, /<script\b[^>]*\bsrc="([^"]+)"[^>]*><\/script>/g, async (tag, src) => {
    const code = await bundle(dist, src, wasmBase64);
    hashes.push(createHash('sha256').update(code, 'utf8').digest('base64'));
    return `<script type="module">${code}</script>`;
  });
  const meta = `<meta http-equiv="Content-Security-Policy" content="${singleFilePolicy(hashes)}">`;
  // Marks the page as the single file: its embed snippet has no www/embed-host.js to point at.
  return html.replace(policy, () => meta).replace(/<html\b/, '<html data-single-file=""');
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const dist = process.argv[2] ?? 'dist';
  const out = process.argv[3] ?? join(dist, 'relativistic-springs.html');
  try {
    const html = await singleFile(dist);
    await writeFile(out, html);
    console.log(`single file: wrote ${out} (${Buffer.byteLength(html)} bytes)`);
  } catch (err) {
    console.error(`single file: ${err.message}`);
    process.exit(1);
  }
}
