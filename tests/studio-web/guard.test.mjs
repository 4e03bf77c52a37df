// No page but the studio's own drives the robot: in the browser where the user has the studio open
// (its cookie set), a page from another origin (a second local server this test starts, on
// 127.0.0.1 too: the same site, so the browser even sends the studio's cookie) tries the requests a
// web page can send without a CORS preflight (fetch with mode 'no-cors', a form submit, a WebSocket),
// and a PUT that needs one; a page reached through a rebound name (evil.example mapped to 127.0.0.1,
// as a DNS rebinding would) tries the API as its own origin. Every one is refused (403, seen in the
// network) and nothing changes: no run, no synthesis, no file written.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import * as s from './studio.mjs';

const why = s.missing() ?? false;
const spec = 'restaurant/restaurant.spec';
let folder, studio, browser, evil, evilOrigin;
const seen = [];  // [url, status] of every answer from the studio

// The other origin's page: it runs the attacks when loaded and says what it saw.
function attackPage(target, runId) {
  return `<!doctype html><title>elsewhere</title>
<iframe name="sink"></iframe>
<form id="f" method="POST" action="${target}/api/runs" enctype="text/plain" target="sink">
  <input name='{"path":"${spec}","text":"Robot starts in kitchen.","x":"' value='"}'>
</form>
<script>
(async () => {
  const body = JSON.stringify({ path: '${spec}', text: 'Robot starts in kitchen.' });
  const out = { thrown: [], ws: 'none' };
  for (const p of ['/api/runs', '/api/synthesize', '/api/file'])
    try { await fetch('${target}' + p, { method: 'POST', mode: 'no-cors', headers: { 'Content-Type': 'text/plain' }, body }); }
    catch (e) { out.thrown.push(p + ': ' + e.message); }
  try {
    await fetch('${target}/api/file', { method: 'PUT', headers: { 'Content-Type': 'application/json' },
      body: JSON.stringify({ path: 'pwned.spec', text: 'x', create: true }) });
  } catch (e) { out.put = e.message; }
  out.ws = await new Promise((done) => {
    const ws = new WebSocket('${target.replace('http', 'ws')}/api/runs/${runId}/live');
    ws.onmessage = () => done('message');
    ws.onerror = () => done('refused');
    setTimeout(() => done('timeout'), 10000);
  });
  document.getElementById('f').submit();
  window.__attacked = out;
})();
</script>`;
}

before(async () => {
  if (why) return;
  folder = s.tempExamples();
  studio = await s.startStudio(folder);
  evil = http.createServer((req, res) => {
    res.writeHead(200, { 'Content-Type': 'text/html' });
    res.end(attackPage(studio.origin, 'r1'));
  });
  await new Promise((ok) => evil.listen(0, '127.0.0.1', ok));
  evilOrigin = `http://127.0.0.1:${evil.address().port}`;
  browser = await s.launchBrowser(['--host-resolver-rules=MAP evil.example 127.0.0.1']);
  browser.context.on('response', (r) => { if (r.url().startsWith(studio.origin) || r.url().includes('evil.example')) seen.push([r.url(), r.status()]); });
});
after(async () => {
  await browser?.close();
  await studio?.stop();
  evil?.close();
  if (folder) fs.rmSync(path.dirname(folder), { recursive: true, force: true });
});

const api = (p, init = {}) => fetch(studio.origin + p, { ...init, headers: { Authorization: `token ${studio.token}`, ...init.headers } });

test('a page elsewhere cannot start a run, synthesize, write a file or watch a run, even with the studio open', { skip: why }, async () => {
  const page = await s.openTask(browser.context, studio.url, spec);  // the user's studio: its cookie is set
  const specText = fs.readFileSync(path.join(folder, spec), 'utf8');
  const run = await api('/api/runs', { method: 'POST', body: JSON.stringify({ path: spec, text: specText, speed: 1 }) });
  assert.equal(run.status, 200, 'the studio itself starts a run with its secret');
  assert.equal((await run.json()).run, 'r1');

  const other = await browser.context.newPage();
  await other.goto(evilOrigin + '/');
  await other.waitForFunction(() => window.__attacked, null, { timeout: 30000 });
  const attacked = await other.evaluate(() => window.__attacked);
  await other.waitForTimeout(500);  // the form's answer
  assert.deepEqual(attacked.thrown, [], 'the no-cors requests were sent');
  assert.ok(attacked.put, 'the PUT failed at its preflight');
  assert.equal(attacked.ws, 'refused');
  const refused = seen.filter(([u]) => u.startsWith(studio.origin + '/api/'));
  for (const p of ['/api/runs', '/api/synthesize', '/api/file'])
    assert.ok(refused.some(([u, status]) => u === studio.origin + p && status === 403), `${p} answered 403: ${JSON.stringify(refused)}`);
  assert.equal(refused.filter(([u]) => u === studio.origin + '/api/runs').length, 2, 'the fetch and the form');

  // Nothing changed.
  assert.equal((await api('/api/runs/r2')).status, 404, 'no second run');
  assert.equal((await api('/api/jobs/j1')).status, 404, 'no synthesis');
  assert.equal(fs.readFileSync(path.join(folder, spec), 'utf8'), specText);
  assert.ok(!fs.existsSync(path.join(folder, 'pwned.spec')));
  assert.equal((await api('/api/runs/r1', { method: 'DELETE' })).status, 200);
  await page.close();
  await other.close();
});

test('a page reached through a rebound name (DNS rebinding) is refused, though it is its own origin', { skip: why }, async () => {
  const port = new URL(studio.origin).port;
  const page = await browser.context.newPage();
  const first = await page.goto(`http://evil.example:${port}/?token=${studio.token}`);
  assert.equal(first.status(), 403, 'not even with the secret');
  const statuses = await page.evaluate(async () => {
    const put = await fetch('/api/file', { method: 'PUT', headers: { 'Content-Type': 'application/json' },
      body: JSON.stringify({ path: 'pwned.spec', text: 'x', create: true }) });
    const files = await fetch('/api/files');
    return [put.status, files.status];
  });
  assert.deepEqual(statuses, [403, 403]);
  assert.ok(!fs.existsSync(path.join(folder, 'pwned.spec')));
  await page.close();
});

test('the page opened without the secret says where to find it', { skip: why }, async () => {
  const page = await browser.context.newPage();
  await browser.context.clearCookies();
  const answer = await page.goto(studio.origin + '/');
  assert.equal(answer.status(), 403);
  assert.match(await page.textContent('body'), /\?token=/);
  await page.close();
});
