// `nspg view --serve`: raw HTTP requests to 127.0.0.1:PORT: the viewer's files served,
// paths leaving the folder refused, methods other than GET and HEAD refused; then the page
// served over HTTP opens in headless Chromium without console errors.
//   node test/serve.test.mjs PORT DIR

import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { connect } from 'node:net';
import { resolve } from 'node:path';
import { chromium } from 'playwright-core';

const [port, dir] = process.argv.slice(2);
if (!port || !dir) {
  console.error('usage: node test/serve.test.mjs PORT DIR');
  process.exit(2);
}

/**
 * Sends a raw request line (no URL normalisation); resolves the status and the body. The
 * socket is not half-closed after the request (cpp-httplib 0.11 takes a half-closed client for
 * gone and answers nothing): the server closes it after the answer (HTTP/1.0, Connection: close).
 */
function request(method, target) {
  return new Promise((ok, fail) => {
    const chunks = [];
    const s = connect(Number(port), '127.0.0.1', () =>
      s.write(`${method} ${target} HTTP/1.0\r\nHost: x\r\nConnection: close\r\n\r\n`));
    s.setTimeout(120000, () => { s.destroy(); fail(new Error('timeout')); });
    s.on('data', (c) => chunks.push(c));
    s.on('error', fail);
    s.on('end', () => {
      const text = Buffer.concat(chunks);
      const split = text.indexOf('\r\n\r\n');
      const head = text.subarray(0, split).toString();
      ok({ status: Number(head.split(' ')[1]), head, body: text.subarray(split + 4) });
    });
  });
}

let checks = 0;
const check = (cond, msg) => { assert.ok(cond, msg); checks++; };
const index = await request('GET', '/');
check(index.status === 200 && index.body.equals(readFileSync(resolve(dir, 'index.html'))), 'GET / is index.html');
check(/content-type: text\/html/i.test(index.head), 'index.html is text/html');
const js = await request('GET', '/nspg-viewer.js');
check(js.status === 200 && js.body.length === readFileSync(resolve(dir, 'nspg-viewer.js')).length, 'GET the bundle');
check((await request('HEAD', '/scene.js')).status === 200, 'HEAD');
check((await request('GET', '/missing.js')).status === 404, 'a missing file is 404');
for (const bad of ['/../result.json', '/%2e%2e/%2e%2e/etc/passwd', '/..%2f..%2fetc/passwd', 'index.html'])
  check((await request('GET', bad)).status === 403, `refused: ${bad}`);
check((await request('POST', '/index.html')).status === 405, 'POST is refused');
check((await request('DELETE', '/index.html')).status === 405, 'DELETE is refused');

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-dev-shm-usage'],
});
try {
  const page = await browser.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`http://127.0.0.1:${port}/`, { timeout: 300000 });
  await page.waitForFunction(() => window.nspgViewer && window.nspgViewer.ready, null, { timeout: 300000 });
  const s = await page.evaluate(() => window.nspgViewer.stats());
  check(s.visualMeshes > 0 && s.postures > 0, 'the served page shows the robot');
  check(errors.length === 0, 'console errors: ' + errors.join('\n'));
} finally {
  await browser.close();
}
console.log(`serve test: ${checks} checks passed`);
