// The editor against the real server: the compiler's own diagnostic underlined at the CLI's line and
// column with the CLI's message and notes, gone once corrected; the compiled view of a memory sentence;
// the settings forms writing into the text. Also measures keystroke-to-diagnostics for the restaurant.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import * as s from './studio.mjs';

const f = s.useStudio();
const why = f.why;

const specFile = () => path.join(f.folder, 'restaurant/restaurant.spec');
const errorMarks = () => f.page.locator('.cm-lintRange-error');

test('an unknown region is underlined where the CLI says, with its message and notes; corrected, the underline goes', { skip: why }, async () => {
  const text = fs.readFileSync(specFile(), 'utf8');
  const line = s.lineOf(text, 'After each time you have sensed order, go to kitchen');
  const column = text.split('\n')[line - 1].indexOf('kitchen') + 1;
  assert.equal(await errorMarks().count(), 0, 'the restaurant compiles as it is');

  await s.select(f.page, line, column, column + 'kitchen'.length);
  await f.page.keyboard.type('kichen', { delay: 30 });
  await errorMarks().first().waitFor();

  // The same text through the command line: the page must say what it says, where it says it.
  const typo = path.join(path.dirname(specFile()), 'typo.spec');
  fs.writeFileSync(typo, await f.page.evaluate(() => window.__mnemo.editor.text()));
  const cli = s.cliDiagnostic(typo);
  fs.rmSync(typo);
  assert.equal(cli.status, 2);
  assert.equal(cli.line, line);
  assert.equal(cli.column, column);
  assert.equal(await errorMarks().count(), 1);
  assert.equal(await errorMarks().first().textContent(), 'kichen');
  const at = await f.page.evaluate(() => {
    const v = window.__mnemo.editor.view;
    const pos = v.posAtDOM(document.querySelector('.cm-lintRange-error'));
    const l = v.state.doc.lineAt(pos);
    return { line: l.number, column: pos - l.from + 1 };
  });
  assert.deepEqual(at, { line: cli.line, column: cli.column });

  await errorMarks().first().hover();
  const tip = f.page.getByTestId('diagnostic-message').first();
  await tip.waitFor();
  const said = await tip.textContent();
  assert.ok(said.includes(cli.message), `tooltip '${said}' lacks the CLI's '${cli.message}'`);
  assert.ok(cli.notes.length > 0);
  for (const n of cli.notes) assert.ok(said.includes(n), `tooltip '${said}' lacks the note '${n}'`);
  await s.screenshot(f.page, 'panel-editor', 'editor-diagnostic');

  await s.select(f.page, line, column, column + 'kichen'.length);
  await f.page.keyboard.type('kitchen', { delay: 30 });
  await f.page.waitForFunction(() => document.querySelectorAll('.cm-lintRange-error').length === 0
    && document.getElementById('diag-count').dataset.ok === 'true');
});

test('the compiled view of "After each time you have sensed order, go to kitchen" shows its memory proposition and stay-there', { skip: why }, async () => {
  const text = fs.readFileSync(specFile(), 'utf8');
  const line = s.lineOf(text, 'After each time you have sensed order, go to kitchen');
  await s.select(f.page, line, 5);
  const view = f.page.getByTestId('compiled-view');
  await f.page.waitForFunction((l) => document.getElementById('compiled-view').dataset.line === String(l), line);
  const memory = view.getByTestId('memory');
  assert.ok(await memory.count() >= 1, 'a memory proposition');
  assert.match(await memory.first().textContent(), /m_order\w*.*order/s);
  const stay = view.getByTestId('stay-there-condition');
  assert.ok(await stay.count() >= 1, 'a stay-there condition');
  assert.match(await stay.first().textContent(), /stay_there/);
  assert.match(await view.getByTestId('sentence-form').textContent(), /\*4/);
  // Without the stay-there conditions the same sentence has none.
  await f.page.getByTestId('stay-there').uncheck();
  await f.page.waitForFunction(() => document.querySelectorAll('#compiled-view [data-testid=stay-there-condition]').length === 0);
  assert.ok(await memory.count() >= 1, 'the memory proposition stays');
  await f.page.getByTestId('stay-there').check();
  await stay.first().waitFor();
  await s.screenshot(f.page, 'compiled-view', 'compiled-view');

  // Highlighting: the memory phrase and the names of the last compile.
  assert.ok(await f.page.locator('.cm-mn-memory', { hasText: /you have sensed/ }).count() >= 1);
  assert.ok(await f.page.locator('.cm-mn-region', { hasText: 'kitchen' }).count() >= 1);
  assert.ok(await f.page.locator('.cm-mn-sensor', { hasText: 'order' }).count() >= 1);
});

test('a sensor disabled in the form is written into the text and the compiler sees it', { skip: why }, async () => {
  await f.page.getByTestId('enabled-sensors-truck').uncheck();
  assert.match(await f.page.evaluate(() => window.__mnemo.editor.text()), /^truck, 0$/m);
  // 'truck' is no longer a known name: the sentence using it is an error, located on it.
  await errorMarks().first().waitFor();
  assert.equal(await errorMarks().first().textContent(), 'truck');
  await f.page.getByTestId('enabled-sensors-truck').check();
  await f.page.waitForFunction(() => document.getElementById('diag-count').dataset.ok === 'true');
  await s.screenshot(f.page, 'panel-files', 'files-and-settings');
});

test('keystroke to diagnostics in the browser (a figure, not a timed assertion)', { skip: why }, async () => {
  const text = fs.readFileSync(specFile(), 'utf8');
  const line = s.lineOf(text, 'Go to check_in_desk');
  await f.page.evaluate(() => { window.__mnemo.metrics.diagnostics.length = 0; });
  for (let i = 0; i < 10; ++i) {
    await s.select(f.page, line, 1);
    await f.page.keyboard.type(i % 2 ? 'x' : 'y');
    await f.page.waitForFunction((n) => window.__mnemo.metrics.diagnostics.length > n, i);
    await f.page.keyboard.press('Delete');
    await f.page.waitForFunction((n) => window.__mnemo.metrics.diagnostics.length > n, i + 0.5);
  }
  const samples = await f.page.evaluate(() => window.__mnemo.metrics.diagnostics);
  assert.ok(samples.length >= 10);
  const median = (k) => samples.map((x) => x[k]).sort((a, b) => a - b)[Math.floor(samples.length / 2)];
  s.writeFigure('keystroke-to-diagnostics', {
    samples: samples.length, debounce_ms: 75,
    median_total_ms: +median('total').toFixed(1), median_after_debounce_ms: +median('after_debounce').toFixed(1),
    median_waited_ms: +median('waited').toFixed(1), median_request_ms: +median('request').toFixed(1), median_render_ms: +median('render').toFixed(1),
  });
  assert.deepEqual(f.errors, []);
});

test('the page works offline: everything it asked for came from the studio', { skip: why }, async () => {
  const origin = new URL(f.url).origin;
  assert.ok(f.requests.length > 5);
  assert.deepEqual(f.requests.filter((u) => !u.startsWith(origin)), []);
  assert.ok(f.requests.some((u) => /\/assets\/.*\.js$/.test(u)), 'the bundle is served by mnemo studio');
});
