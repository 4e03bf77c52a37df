// What every browser test of the studio needs: a temporary copy of examples/, `mnemo studio` started
// over it on a free port (the URL read from its first line, the process stopped at the end), and
// Debian's chromium driven by playwright-core with a fresh profile (no browser download). Everything
// is bounded in time, so a hung server or page fails the test instead of hanging CTest.
// A test file calls `useStudio()` once at its top: the fixture below does all of it before the
// file's tests and undoes it after them.
import { before, after } from 'node:test';
import { spawn, spawnSync } from 'node:child_process';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

export const sourceDir = process.env.MNEMO_SOURCE_DIR ?? path.resolve(import.meta.dirname, '../..');
export const mnemo = process.env.MNEMO_BINARY ?? path.join(sourceDir, 'build/mnemo');
export const shotsDir = process.env.MNEMO_SCREENSHOTS ?? path.join(os.tmpdir(), 'studio-screenshots');
export const chromiumPath = process.env.MNEMO_CHROMIUM ?? '/usr/bin/chromium';
const require = createRequire(path.join(sourceDir, 'web/package.json'));

// Why the tests cannot run here, or null.
export function missing() {
  if (!fs.existsSync(chromiumPath)) return `no browser at ${chromiumPath} (scripts/install-deps.sh installs chromium)`;
  if (!fs.existsSync(mnemo)) return `no mnemo binary at ${mnemo}`;
  try { require.resolve('playwright-core'); } catch { return 'playwright-core is not installed in web/node_modules (npm ci)'; }
  return null;
}

export function tempExamples() {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'mnemo-studio-'));
  fs.cpSync(path.join(sourceDir, 'examples'), path.join(dir, 'examples'), { recursive: true });
  return path.join(dir, 'examples');
}

const withTimeout = (promise, ms, what) => Promise.race([promise,
  new Promise((_, no) => setTimeout(() => no(new Error(`${what}: no answer in ${ms} ms`)), ms).unref())]);

// Starts `mnemo studio FOLDER --port 0`; resolves to {url, token, origin, stop, output}: `url` is the
// whole printed address, with its `?token=` (the page keeps the secret as a cookie once opened there).
export async function startStudio(folder) {
  const child = spawn(mnemo, ['studio', folder, '--port', '0'], { stdio: ['ignore', 'pipe', 'pipe'] });
  let output = '';
  const url = await withTimeout(new Promise((ok, no) => {
    const read = (chunk) => {
      output += chunk;
      // The whole URL, its query (a token) too: up to the end of its line.
      const m = /studio: (http:\/\/127\.0\.0\.1:\d+\/\S*)\r?\n/.exec(output);
      if (m) ok(m[1]);
    };
    child.stdout.on('data', read);
    child.stderr.on('data', (c) => { output += c; });
    child.on('exit', (code) => no(new Error(`mnemo studio exited (${code}) before printing its URL:\n${output}`)));
  }), 20000, 'mnemo studio');
  const stop = async () => {
    if (child.exitCode !== null) return;
    const gone = new Promise((ok) => child.on('exit', ok));
    child.kill('SIGTERM');
    const t = setTimeout(() => child.kill('SIGKILL'), 5000);
    await gone;
    clearTimeout(t);
  };
  const u = new URL(url);
  return { url, token: u.searchParams.get('token'), origin: u.origin, stop, output: () => output };
}

// `args`: more of chromium's switches (the guard test maps a name to 127.0.0.1).
export async function launchBrowser(args = []) {
  const { chromium } = require('playwright-core');
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'mnemo-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: chromiumPath,
    headless: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
           '--disable-background-networking', '--disable-component-update', '--disable-sync', ...args],
    viewport: { width: 1600, height: 1000 },
    acceptDownloads: true,
  });
  context.setDefaultTimeout(30000);  // generous: CI runs the C++ tests beside these on 2 cores
  const errors = [];
  context.on('page', (p) => p.on('pageerror', (e) => errors.push(e.message)));
  const close = async () => {
    await context.close();
    fs.rmSync(profile, { recursive: true, force: true });
  };
  return { context, errors, close };
}

// A page with the task `spec` open and compiled once.
export async function openTask(context, url, spec) {
  const page = await context.newPage();
  page.on('dialog', (d) => d.accept());
  const at = new URL(url);   // the printed URL may carry a query (a token): keep it
  at.searchParams.set('open', spec);
  await page.goto(at.href);
  await page.waitForFunction((p) => window.__mnemo?.task.path === p && window.__mnemo.task.lastCompile, spec);
  return page;
}

// The fixture of every browser test file: before its tests, a temporary copy of examples/ (given to
// `prepare(folder)` first, to add files), `mnemo studio` over it, chromium, and a page with the task
// `open` compiled (`open: null`: no page); after them, all of it stopped and removed. Returns an
// object whose fields are filled in by then:
//   why       why the tests cannot run here (pass as `{ skip: f.why }`), or false
//   folder    the temporary examples/ folder the studio serves
//   url       the studio's URL as printed (what a page is opened at)
//   context   the browser context; errors: the pages' uncaught errors
//   page      the page with `open` (null without)
//   requests  every URL the pages asked for; failed: those that failed or were answered >= 400
//   open(spec)  another page with the task `spec` open and compiled
//   blank()     another page at the studio's URL, no task asked for (the first screen)
export function useStudio({ open = 'restaurant/restaurant.spec', prepare } = {}) {
  const f = {
    why: missing() ?? false, folder: null, url: null, context: null, errors: [], page: null,
    requests: [], failed: [], studio: null, browser: null,
    open: (spec) => openTask(f.context, f.url, spec),
    blank: async () => {
      const page = await f.context.newPage();
      page.on('dialog', (d) => d.accept());
      await page.goto(f.url);
      return page;
    },
  };
  before(async () => {
    if (f.why) return;
    f.folder = tempExamples();
    if (prepare) await prepare(f.folder);
    f.studio = await startStudio(f.folder);
    f.url = f.studio.url;
    f.browser = await launchBrowser();
    f.context = f.browser.context;
    f.errors = f.browser.errors;
    f.context.on('request', (r) => f.requests.push(r.url()));
    f.context.on('requestfailed', (r) => f.failed.push(`${r.url()}: ${r.failure()?.errorText}`));
    f.context.on('response', (r) => { if (r.status() >= 400) f.failed.push(`${r.url()}: ${r.status()}`); });
    if (open) f.page = await f.open(open);
  });
  after(async () => {
    await f.browser?.close();
    await f.studio?.stop();
    if (f.folder) fs.rmSync(path.dirname(f.folder), { recursive: true, force: true });
  });
  return f;
}

export async function screenshot(page, testid, name) {
  fs.mkdirSync(shotsDir, { recursive: true });
  const file = path.join(shotsDir, `${name}.png`);
  await (testid ? page.getByTestId(testid).screenshot({ path: file }) : page.screenshot({ path: file }));
  return file;
}

// Puts the cursor (or a selection) in the editor as a click would, then the test types with the keyboard.
export async function select(page, line, fromColumn, toColumn = fromColumn) {
  await page.evaluate(([l, a, b]) => {
    const v = window.__mnemo.editor.view;
    const start = v.state.doc.line(l).from;
    v.dispatch({ selection: { anchor: start + a - 1, head: start + b - 1 }, scrollIntoView: true });
    v.focus();
  }, [line, fromColumn, toColumn]);
}

export const lineOf = (text, needle) => text.split('\n').findIndex((l) => l.includes(needle)) + 1;

// What the command line says of a .spec: the first diagnostic's place, message and notes.
export function cliDiagnostic(specPath) {
  const r = spawnSync(mnemo, ['compile', specPath], { encoding: 'utf8', timeout: 30000 });
  const m = /^(.*?):(\d+):(\d+): error: (.*)$/m.exec(r.stderr);
  return { status: r.status, line: Number(m?.[2]), column: Number(m?.[3]), message: m?.[4],
           notes: [...r.stderr.matchAll(/^note: (.*)$/gm)].map((n) => n[1]), stderr: r.stderr };
}

// The core of an unrealizable task as `mnemo synth` prints it: the line numbers of `file:line: text`.
export function cliCore(specPath) {
  const r = spawnSync(mnemo, ['synth', specPath], { encoding: 'utf8', timeout: 60000 });
  const core = r.stdout.slice(r.stdout.indexOf('core:'));
  return { status: r.status, stdout: r.stdout,
           lines: [...core.matchAll(/^\s+\S+?:(\d+): /gm)].map((m) => Number(m[1])).sort((a, b) => a - b) };
}

export function writeFigure(name, value) {
  fs.mkdirSync(shotsDir, { recursive: true });
  fs.writeFileSync(path.join(shotsDir, `${name}.json`), JSON.stringify(value, null, 2) + '\n');
  console.log(`figure ${name}: ${JSON.stringify(value)}`);
}
