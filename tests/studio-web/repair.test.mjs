// The synthesis panel's repairs (issue #31): the restaurant without its kitchen assumption is
// unrealizable; the panel lists the repairs `mnemo explain --fix` finds, "Add" puts the first into
// the editor, synthesis runs again and says realizable; undo takes the sentence out again.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { spawnSync } from 'node:child_process';
import * as s from './studio.mjs';

const f = s.useStudio();
const why = f.why;
const kAssumption = 'If you were in kitchen then do not order.';

const synthesized = (page) => page.waitForFunction(
  () => ['done', 'failed'].includes(document.getElementById('synth-result').dataset.state), null, { timeout: 120000 });

test('an unrealizable task lists its repairs; Add puts one in the editor, undoably, and synthesis says realizable', { skip: why }, async () => {
  const page = f.page;
  const original = await page.evaluate(() => window.__mnemo.editor.text());
  const line = s.lineOf(original, kAssumption);
  assert.ok(line > 0);
  await page.evaluate((n) => {
    const v = window.__mnemo.editor.view;
    const l = v.state.doc.line(n);
    v.dispatch({ changes: { from: l.from, to: Math.min(l.to + 1, v.state.doc.length), insert: '' } });
  }, line);
  const without = await page.evaluate(() => window.__mnemo.editor.text());
  assert.ok(!without.includes(kAssumption));

  await page.getByTestId('btn-synth').click();
  await synthesized(page);
  assert.equal(await page.getByTestId('synth-verdict').textContent(), 'unrealizable');
  const repairs = page.getByTestId('synth-repair');
  assert.ok(await repairs.count() > 0, await page.getByTestId('synth-result').textContent());
  const first = await repairs.first().textContent();
  assert.match(first, /If you were in kitchen.* then do not order\./);
  assert.match(first, /checked: realizable, well separated, each assumption needed/);

  // The page's repair is the command line's first one, in the same words.
  const file = path.join(f.folder, 'restaurant/without.spec');
  fs.writeFileSync(file, without);
  const cli = spawnSync(s.mnemo, ['explain', file, '--fix'], { encoding: 'utf8' });
  assert.equal(cli.status, 1, cli.stderr);
  const sentence = first.match(/line \d+: (.*?\.)/)[1];
  assert.ok(cli.stdout.includes(sentence), cli.stdout);
  await s.screenshot(page, 'synth-result', 'repairs');

  await page.getByTestId('synth-repair-add').first().click();
  await page.waitForFunction(() => document.getElementById('synth-result').dataset.state === 'running');
  await synthesized(page);
  assert.equal(await page.getByTestId('synth-verdict').textContent(), 'realizable');
  const repaired = await page.evaluate(() => window.__mnemo.editor.text());
  assert.ok(repaired.includes(sentence));
  assert.equal(repaired.split('\n').length, without.split('\n').length + 1, 'one line added, every other kept');

  // One undo takes the repair out again.
  await page.evaluate(() => window.__mnemo.editor.view.focus());
  await page.keyboard.press('Control+z');
  assert.equal(await page.evaluate(() => window.__mnemo.editor.text()), without);
  assert.deepEqual(f.failed, []);
});
