// Tasks as files: an unrealizable task saved under a new name marks exactly the core sentences
// `mnemo synth` names; opening another task with unsaved changes asks first; a second tab compiles
// while the first one's synthesis runs, which can be cancelled.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import * as s from './studio.mjs';

const f = s.useStudio({ open: null, prepare: (folder) => writeGrid(path.join(folder, 'grid'), 14, 8) });
const why = f.why;

// A task whose synthesis takes seconds: an n x n grid, k remembered sensors, each sending the robot
// to a cell of its own.
function writeGrid(dir, n, k) {
  fs.mkdirSync(dir, { recursive: true });
  const regions = [{ name: 'boundary', color: [192, 192, 192], type: 'poly', position: [0, 0], size: [n * 10, n * 10],
                     points: [[0, 0], [n * 10, 0], [n * 10, n * 10], [0, n * 10]], holeList: [] }];
  for (let i = 0; i < n; ++i) for (let j = 0; j < n; ++j) {
    regions.push({ name: `c${i}_${j}`, color: [(i * 40) % 256, (j * 40) % 256, 128], type: 'rect', position: [i * 10, j * 10], size: [10, 10] });
  }
  fs.writeFileSync(path.join(dir, 'grid.regions'), `Regions: # Stored as JSON string\n${JSON.stringify(regions)}\n`);
  const sensors = Array.from({ length: k }, (_, i) => `s${i}`);
  let spec = '======== SETTINGS ========\n\nActions: # none\n\nCompileOptions:\nparser: memory\nuse_region_bit_encoding: True\n\n'
    + 'Customs: # none\n\nRegionFile: # beside\ngrid.regions\n\nSensors: # all enabled\n' + sensors.map((x) => `${x}, 1\n`).join('')
    + '\n\n======== SPECIFICATION ========\n\nSpec: # a grid\nRobot starts in c0_0.\n';
  sensors.forEach((x, t) => {
    spec += `After each time you have sensed ${x}, go to c${(t * 7 + 3) % n}_${(t * 5 + n - 1) % n}.\nInfinitely often not ${x}.\n`;
  });
  fs.writeFileSync(path.join(dir, 'grid.spec'), spec + `Go to c${n - 1}_${n - 1}.\n`);
}

test('an unrealizable task, saved as a new file, marks exactly the core sentences of mnemo synth', { skip: why }, async () => {
  const page = await f.open('restaurant/restaurant.spec');
  await page.evaluate(() => {
    const v = window.__mnemo.editor.view;
    v.dispatch({ selection: { anchor: v.state.doc.length } });
    v.focus();
  });
  await page.keyboard.type('\nAlways not kitchen.\n');
  await page.waitForFunction(() => document.getElementById('diag-count').dataset.ok === 'true');

  page.removeAllListeners('dialog');
  page.once('dialog', (d) => d.accept('restaurant/unreal.spec'));
  await page.getByTestId('btn-save-as').click();
  await page.waitForFunction(() => window.__mnemo.task.path === 'restaurant/unreal.spec' && document.getElementById('dirty-mark').hidden);
  const file = path.join(f.folder, 'restaurant/unreal.spec');
  assert.equal(fs.readFileSync(file, 'utf8'), await page.evaluate(() => window.__mnemo.editor.text()));
  await page.getByTestId('spec-restaurant/unreal.spec').waitFor();

  await page.getByTestId('btn-synth').click();
  await page.waitForFunction(() => ['done', 'failed'].includes(document.getElementById('synth-result').dataset.state), null, { timeout: 60000 });
  assert.equal(await page.getByTestId('synth-verdict').textContent(), 'unrealizable');
  const marked = await page.evaluate(() => {
    const v = window.__mnemo.editor.view;
    return [...document.querySelectorAll('.cm-core-line')].map((e) => v.state.doc.lineAt(v.posAtDOM(e)).number).sort((a, b) => a - b);
  });
  const cli = s.cliCore(file);
  assert.equal(cli.status, 1, cli.stdout);
  assert.ok(cli.lines.length > 0, cli.stdout);
  assert.deepEqual(marked, cli.lines);
  assert.ok((await page.getByTestId('synth-cause').textContent()).length > 0);
  await s.screenshot(page, null, 'studio');
  await s.screenshot(page, 'panel-editor', 'unrealizable-core');
  await page.close();
});

test('opening another task with unsaved changes asks first', { skip: why }, async () => {
  const page = await f.open('restaurant/restaurant.spec');
  await page.evaluate(() => { const v = window.__mnemo.editor.view; v.dispatch({ selection: { anchor: 0 } }); v.focus(); });
  await page.keyboard.type('# edited\n');
  page.removeAllListeners('dialog');
  const asked = new Promise((ok) => page.once('dialog', (d) => { ok(d.message()); d.dismiss(); }));
  await page.getByTestId('spec-locatives/locatives.spec').click();
  assert.match(await asked, /[Uu]nsaved/);
  assert.equal(await page.evaluate(() => window.__mnemo.task.path), 'restaurant/restaurant.spec');
  assert.match(await page.evaluate(() => window.__mnemo.editor.text()), /^# edited/);
  // Closing the tab asks too (beforeunload).
  const leaving = new Promise((ok) => page.once('dialog', (d) => { ok(d.type()); d.accept(); }));
  await page.close({ runBeforeUnload: true });
  assert.equal(await leaving, 'beforeunload');
});

test('a second tab works while the first synthesizes; the synthesis can be cancelled', { skip: why }, async () => {
  const first = await f.open('grid/grid.spec');
  await first.getByTestId('btn-synth').click();
  await first.waitForFunction(() => document.getElementById('synth-result').dataset.state === 'running');

  const second = await f.open('restaurant/restaurant.spec');
  const text = await second.evaluate(() => window.__mnemo.editor.text());
  const line = s.lineOf(text, 'Go to check_in_desk');
  await s.select(second, line, 7, 7 + 'check_in_desk'.length);
  await second.keyboard.type('check_in_dek');
  await second.locator('.cm-lintRange-error').first().waitFor();
  const stillRunning = await first.evaluate(() => document.getElementById('synth-result').dataset.state);
  assert.equal(stillRunning, 'running', 'the first synthesis was still running when the second tab got its answer');

  await first.getByTestId('btn-synth-cancel').click();
  await first.waitForFunction(() => document.getElementById('synth-result').dataset.state === 'cancelled');
  await first.close();
  await second.close();
  assert.deepEqual(f.errors, []);
});

test('a task with locatives: the map draws the pieces faintly and outlines the locative areas', { skip: why }, async () => {
  const page = await f.open('locatives/locatives.spec');
  const compiled = await page.evaluate(() => window.__mnemo.task.lastCompile.map);
  assert.ok(compiled.locatives.length >= 2, 'between A and B, within 30 of pond');
  assert.equal(await page.getByTestId('locative').count(), compiled.locatives.length);
  assert.equal(await page.locator('#map .piece').count(), compiled.pieces.length);
  assert.ok(compiled.pieces.length > compiled.regions.length, 'the decomposition cut the map');
  assert.equal(await page.getByTestId('settings-parser').inputValue(), 'structured');
  await s.screenshot(page, 'panel-map', 'map-locatives');
  await page.close();
});

test('new, then save: the file is created with the text of the editor; a second save overwrites it', { skip: why }, async () => {
  const page = await f.open('restaurant/restaurant.spec');
  await page.getByTestId('btn-new').click();
  await page.waitForFunction(() => window.__mnemo.task.path === null);
  // The forms fill in the new task's settings.
  await page.getByTestId('settings-region-file').fill('restaurant.regions');
  await page.getByTestId('settings-region-file').press('Enter');
  await page.getByTestId('add-sensors').fill('order');
  await page.getByTestId('add-sensors').press('Enter');
  await page.evaluate(() => { const v = window.__mnemo.editor.view; v.dispatch({ selection: { anchor: v.state.doc.length } }); v.focus(); });
  await page.keyboard.type('Robot starts in entrance.\nAfter each time you have sensed order, go to kitchen.\n');
  page.removeAllListeners('dialog');
  page.once('dialog', (d) => d.accept('restaurant/fresh.spec'));
  await page.getByTestId('btn-save').click();   // no name yet: asks for one
  await page.waitForFunction(() => window.__mnemo.task.path === 'restaurant/fresh.spec' && document.getElementById('dirty-mark').hidden);
  const file = path.join(f.folder, 'restaurant/fresh.spec');
  const text = fs.readFileSync(file, 'utf8');
  assert.match(text, /^RegionFile:.*\nrestaurant\.regions$/m);
  assert.match(text, /^Sensors:.*\norder, 1$/m);
  assert.equal(s.cliDiagnostic(file).status, 0, 'what the page saved compiles on the command line');
  await page.waitForFunction(() => document.getElementById('diag-count').dataset.ok === 'true');

  await page.evaluate(() => { const v = window.__mnemo.editor.view; v.dispatch({ selection: { anchor: v.state.doc.length } }); v.focus(); });
  await page.keyboard.type('Go to room1.\n');
  await page.getByTestId('dirty-mark').waitFor();
  await page.getByTestId('btn-save').click();
  await page.waitForFunction(() => document.getElementById('dirty-mark').hidden);
  assert.match(fs.readFileSync(file, 'utf8'), /Go to room1\.\n$/);
  await page.close();
});
