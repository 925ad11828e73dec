// A small static file server for dist/: the right MIME types (application/wasm), the site's
// Content Security Policy as a header, and nothing else. Used by `make serve` and the e2e tests.
// Usage: node scripts/serve.mjs [DIR] [PORT]   (PORT 0 picks a free one)
import { createServer } from 'node:http';
import { readFile, stat } from 'node:fs/promises';
import { extname, join, normalize, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

export const CSP = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self' 'unsafe-inline'";

const TYPES = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8', '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm', '.svg': 'image/svg+xml', '.png': 'image/png',
  '.json': 'application/json', '.csv': 'text/csv; charset=utf-8', '.ico': 'image/x-icon',
};

/**
 * Starts serving `dir` on 127.0.0.1:`port` under the URL path `prefix` (so a test can host the
 * site under a sub-path as a course server would); resolves to the http.Server once it listens.
 * `cors`: every response allows any origin, as static hosts such as GitHub Pages send (a page
 * elsewhere can then load the inline widget's module script and its wasm); `csp`: the policy
 * header (a test's host page sends its own).
 */
export function serve(dir, port = 0, prefix = '/', { cors = false, csp = CSP } = {}) {
  const root = resolve(dir);
  const server = createServer(async (req, res) => {
    try {
      const url = new URL(req.url, 'http://127.0.0.1');
      if (!url.pathname.startsWith(prefix)) throw Object.assign(new Error('outside'), { code: 'ENOENT' });
      const rel = url.pathname.slice(prefix.length);
      let path = normalize(join(root, decodeURIComponent(rel)));
      if (path !== root && !path.startsWith(root + sep)) throw Object.assign(new Error('outside'), { code: 'ENOENT' });
      if ((await stat(path)).isDirectory()) path = join(path, 'index.html');
      const body = await readFile(path);
      res.writeHead(200, {
        'Content-Type': TYPES[extname(path)] ?? 'application/octet-stream',
        'Content-Security-Policy': csp,
        'Cache-Control': 'no-cache',
        ...(cors ? { 'Access-Control-Allow-Origin': '*' } : {}),
      });
      res.end(body);
    } catch (err) {
      res.writeHead(err.code === 'ENOENT' || err.code === 'ENOTDIR' ? 404 : 500, { 'Content-Type': 'text/plain' });
      res.end('not found\n');
    }
  });
  return new Promise((ok, bad) => {
    server.once('error', bad);
    server.listen(port, '127.0.0.1', () => ok(server));
  });
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const dir = process.argv[2] ?? 'dist';
  const port = Number(process.argv[3] ?? 8000);
  const server = await serve(dir, port);
  console.log(`Serving ${dir}/ at http://127.0.0.1:${server.address().port}/  (Ctrl-C stops it)`);
}
