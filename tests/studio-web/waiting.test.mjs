// A controller that waits for the environment says so on the live-state line, as the trace's
// `waiting` does (docs/strategies.md): "waiting for call (line N) in lobby" while the task needs a
// call first (tests/english/six_rooms/after_call.spec, eager), and, with the page's strategy select
// on "standard", the patrol that stands in the lab for the call it was promised (patrol.spec).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import * as s from './studio.mjs';

const f = s.useStudio({
  open: 'six_rooms/after_call.spec',
  prepare: (folder) => fs.cpSync(path.join(s.sourceDir, 'tests/english/six_rooms'), path.join(folder, 'six_rooms'), { recursive: true }),
});
const why = f.why;
const specText = (name) => fs.readFileSync(path.join(s.sourceDir, 'tests/english/six_rooms', name), 'utf8');
const liveState = () => f.page.getByTestId('live-state').textContent();

async function waitWaiting(page) {
  await page.waitForFunction(() => document.getElementById('live-state').dataset.waiting, null, { timeout: 60000 });
}

test('the eager robot that must wait for a call says for what, where and which sentence', { skip: why }, async () => {
  assert.equal(await f.page.getByTestId('strategy').inputValue(), 'eager');
  await f.page.getByTestId('speed').fill('10');
  await f.page.getByTestId('btn-run').click();
  await waitWaiting(f.page);
  const line = s.lineOf(specText('after_call.spec'), 'Infinitely often call');
  assert.match(await liveState(), new RegExp(`waiting for call \\(line ${line}\\) in lobby`));
  // The call comes: the robot goes.
  await f.page.getByTestId('sensor-call').click();
  await f.page.waitForFunction(() => window.__mnemo.live.log.some((r) => r.region === 'ward2'), null, { timeout: 60000 });
  assert.doesNotMatch(await liveState(), /waiting/);
  await f.page.getByTestId('btn-stop').click();
});

test('with the strategy select on "standard" the patrol waits in the lab for the call', { skip: why }, async () => {
  const page = await f.open('six_rooms/patrol.spec');
  await page.getByTestId('strategy').selectOption('standard');
  await page.getByTestId('speed').fill('10');
  await page.getByTestId('btn-run').click();
  await waitWaiting(page);
  const line = s.lineOf(specText('patrol.spec'), 'Infinitely often call');
  assert.match(await page.getByTestId('live-state').textContent(), new RegExp(`waiting for call \\(line ${line}\\) in lab`));
  await s.screenshot(page, 'map', 'waiting-standard');
  await page.getByTestId('btn-stop').click();
  assert.deepEqual(f.errors, []);
});
