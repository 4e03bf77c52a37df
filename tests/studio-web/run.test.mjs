// Synthesis and the live run of the restaurant through the page: realizable; a click on `order`
// while the robot is between two regions sends it to the kitchen with the stay-there conditions, and
// is forgotten without them (the paper's point); the downloads hold the same story. Also measures the
// live run's updates and frames per second.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import * as s from './studio.mjs';

const f = s.useStudio();
const why = f.why;

const log = () => f.page.evaluate(() => window.__mnemo.live.log.map((r) => ({ t: r.t, region: r.region, in: r.in, target: r.target })));
const lastT = () => f.page.evaluate(() => window.__mnemo.live.log.at(-1)?.t ?? -1);
const inKitchen = (r) => r.region === 'kitchen' || (r.in ?? []).includes('kitchen');

// Waits until the robot is on its way from one region to another, then clicks the sensor's button.
async function clickWhileBetween(sensor) {
  await f.page.waitForFunction(() => window.__mnemo.live.log.some((r) => r.target && r.target !== r.region), null, { timeout: 30000 });
  const t = await lastT();
  await f.page.getByTestId(`sensor-${sensor}`).click();
  return t;
}

// Run time passes at `speed` times the wall clock; this waits for run time, bounded in wall time.
async function waitRunTime(until) {
  await f.page.waitForFunction((u) => (window.__mnemo.live.log.at(-1)?.t ?? 0) >= u, until, { timeout: 60000 });
}

test('synthesize: realizable, with the controller size', { skip: why }, async () => {
  await f.page.getByTestId('btn-synth').click();
  await f.page.waitForFunction(() => ['done', 'failed'].includes(document.getElementById('synth-result').dataset.state), null, { timeout: 60000 });
  assert.equal(await f.page.getByTestId('synth-verdict').textContent(), 'realizable');
  assert.match(await f.page.getByTestId('synth-result').textContent(), /\d+ states, \d+ transitions/);
  await s.screenshot(f.page, 'panel-run', 'synthesize');
});

// Every state the run line goes through, from now on.
const recordRunStates = () => f.page.evaluate(() => {
  const box = document.getElementById('run-state');
  window.__runStates = [];
  new MutationObserver(() => window.__runStates.push(box.dataset.state)).observe(box, { attributes: true, childList: true });
});

test('with stay-there, an order clicked while the robot is between regions takes it to the kitchen; the trace says so', { skip: why }, async () => {
  assert.ok(await f.page.getByTestId('stay-there').isChecked());
  await f.page.getByTestId('speed').fill('10');
  await recordRunStates();
  await f.page.getByTestId('btn-run').click();
  await f.page.getByTestId('sensor-order').waitFor();
  // POST /api/runs answers at once: the page says "synthesizing…" until the WebSocket says it runs.
  const states = await f.page.evaluate(() => window.__runStates.filter((x, i, all) => x !== all[i - 1]));
  assert.equal(states[0], 'synthesizing', states.join(' '));
  assert.ok(states.includes('running'), states.join(' '));
  const t0 = await clickWhileBetween('order');
  await f.page.waitForFunction(() => window.__mnemo.live.log.some((r) => r.region === 'kitchen' || (r.in ?? []).includes('kitchen')),
    null, { timeout: 60000 });
  const rows = await log();
  const arrival = rows.find(inKitchen);
  assert.ok(arrival.t > t0);
  assert.ok(await f.page.getByTestId('map-letter').count() >= 1, 'the memory event is lettered on the map');
  assert.ok(await f.page.getByTestId('timeline-letter').count() >= 1, 'and on the timeline');
  await s.screenshot(f.page, 'panel-map', 'map-live');
  await s.screenshot(f.page, 'panel-run', 'simulate');
  // The whole studio, with the cursor on the sentence the click is about (for the README).
  const text = fs.readFileSync(path.join(f.folder, 'restaurant/restaurant.spec'), 'utf8');
  const line = s.lineOf(text, 'After each time you have sensed order');
  // The compiled view shows the page's last compile: wait for one that has the sentence's memory
  // (a lint compile may still be on its way on a loaded machine), then put the cursor there.
  await f.page.waitForFunction((l) => (window.__mnemo.task.lastCompile?.sentences ?? []).some((x) => x.line === l && (x.memory ?? []).length > 0),
    line, { timeout: 60000 });
  await s.select(f.page, line, 1);
  await f.page.getByTestId('compiled-view').getByTestId('memory').first().waitFor();
  await s.screenshot(f.page, null, 'studio-live');

  // The downloaded trace tells the same.
  const [download] = await Promise.all([f.page.waitForEvent('download'), f.page.getByTestId('download-trace.jsonl').click()]);
  const trace = fs.readFileSync(await download.path(), 'utf8').trim().split('\n').map((l) => JSON.parse(l));
  assert.ok(trace.some((r) => r.t > t0 && inKitchen(r)), 'the trace has the robot in the kitchen after the click');
  for (const name of ['summary.json', 'map.svg', 'timeline.svg']) {
    const [d] = await Promise.all([f.page.waitForEvent('download'), f.page.getByTestId(`download-${name}`).click()]);
    assert.ok(fs.statSync(await d.path()).size > 0, `${name} downloads`);
  }
});

test('without stay-there, the same click is forgotten', { skip: why }, async () => {
  await f.page.getByTestId('stay-there').uncheck();   // the server recompiles and restarts the run
  await f.page.waitForFunction(() => window.__mnemo.live.log.length > 0 && window.__mnemo.live.log[0].t < 1, null, { timeout: 60000 });
  const t0 = await clickWhileBetween('order');
  await waitRunTime(t0 + 60);
  const rows = (await log()).filter((r) => r.t > t0);
  assert.ok(rows.length > 0);
  assert.equal(rows.filter(inKitchen).length, 0, 'the robot never went to the kitchen');
  await f.page.getByTestId('stay-there').check();
});

test('pause, single step, restart, a sensor switched on and off', { skip: why }, async () => {
  const state = () => f.page.getByTestId('run-state').getAttribute('data-state');
  await f.page.getByTestId('btn-pause').click();
  await f.page.waitForFunction(() => document.getElementById('run-state').dataset.state === 'paused');
  const t = await lastT();
  await f.page.waitForTimeout(300);
  assert.equal(await lastT(), t, 'a paused run stands still');
  await f.page.getByTestId('btn-step').click();
  await f.page.waitForFunction((t0) => (window.__mnemo.live.log.at(-1)?.t ?? 0) > t0, t);
  assert.equal(await state(), 'paused', 'a single step leaves it paused');
  await f.page.getByTestId('btn-pause').click();   // now "Resume"
  await f.page.waitForFunction(() => document.getElementById('run-state').dataset.state === 'running');

  await f.page.getByTestId('btn-restart').click();
  await f.page.waitForFunction(() => window.__mnemo.live.log.length > 0 && window.__mnemo.live.log[0].t < 1);

  // A switch makes the button toggle the sensor, where a click is otherwise a 0.2 s pulse.
  await f.page.getByTestId('sensor-switch-truck').check();
  await f.page.getByTestId('sensor-truck').click();
  await f.page.waitForFunction(() => window.__mnemo.live.log.at(-1)?.props?.truck === true);
  const on = await lastT();
  await waitRunTime(on + 2);
  assert.equal(await f.page.evaluate(() => window.__mnemo.live.log.at(-1).props.truck), true, 'still on 2 s later');
  await f.page.getByTestId('sensor-truck').click();
  await f.page.waitForFunction(() => window.__mnemo.live.log.at(-1)?.props?.truck === false);
  await f.page.getByTestId('sensor-switch-truck').uncheck();
});

test('a scenario file plays the sensors instead of the buttons', { skip: why }, async () => {
  await f.page.getByTestId('btn-stop').click();
  await f.page.getByTestId('scenario').selectOption('restaurant/order_pulse.json');
  await f.page.getByTestId('speed').fill('50');
  await f.page.getByTestId('btn-run').click();
  // order_pulse.json: a customer at 10 s, then an order on entering room2, so the robot ends in the kitchen.
  await f.page.waitForFunction(() => {
    const rows = window.__mnemo.live.log;
    const room2 = rows.findIndex((r) => r.region === 'room2');
    return room2 >= 0 && rows.slice(room2).some((r) => r.region === 'kitchen');
  }, null, { timeout: 60000 }).catch(async (e) => {
    const visits = (await log()).map((r) => r.region).filter((r, i, all) => r !== all[i - 1]);
    throw new Error(`${e.message}; regions visited: ${visits.join(' ')}`);
  });
  await f.page.getByTestId('scenario').selectOption('');
});

test('live updates and frames per second (a figure, not a timed assertion)', { skip: why }, async () => {
  await f.page.getByTestId('speed').fill('1');
  await f.page.getByTestId('speed').dispatchEvent('change');
  const a = await f.page.evaluate(() => ({ ...window.__mnemo.metrics.live, now: performance.now() }));
  await f.page.waitForTimeout(3000);
  const b = await f.page.evaluate(() => ({ ...window.__mnemo.metrics.live, now: performance.now() }));
  const secs = (b.now - a.now) / 1000;
  s.writeFigure('live-run-rates', {
    seconds: +secs.toFixed(2), speed: 1,
    messages_per_second: +((b.messages - a.messages) / secs).toFixed(1),
    frames_per_second: +((b.frames - a.frames) / secs).toFixed(1),
  });
  assert.ok(b.frames > a.frames, 'the page kept drawing');
  await f.page.getByTestId('btn-stop').click();
  assert.deepEqual(f.errors, []);
});

test('an unrealizable task: the run says "failed" with the reason, and Run works again', { skip: why }, async () => {
  const text = await f.page.evaluate(() => window.__mnemo.editor.text());
  await f.page.evaluate((t) => window.__mnemo.editor.setText(t), `${text}\nAlways not kitchen.\n`);
  await f.page.getByTestId('btn-run').click();
  await f.page.waitForFunction(() => document.getElementById('run-state').dataset.state === 'failed', null, { timeout: 60000 });
  assert.match(await f.page.getByTestId('run-state').textContent(), /failed: .*unrealizable/);
  assert.equal(await f.page.getByTestId('btn-run').isDisabled(), false);
  await f.page.evaluate((t) => window.__mnemo.editor.setText(t), text);
  assert.deepEqual(f.errors, []);
});
