// A live run on a robot picked on the page: the examples' robots/restaurant_sim.json (the "sim"
// transport: the built-in simulator behind the robot bridge, its scenario playing the sensors, 20
// times real time). The robot moves on the map, the status line names the robot, the sensor
// buttons are disabled (the robot's sensors are read, not played) and so are speed and single step.
// The robot moves only once the user has confirmed it, in a dialog naming it and its transport.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import * as s from './studio.mjs';

const f = s.useStudio();
const why = f.why;

test('a sim robot picked on the page runs the task: it moves, the status names it, the sensors are its own', { skip: why }, async () => {
  const robot = f.page.getByTestId('robot');
  await f.page.waitForFunction(() => [...document.getElementById('robot').options].some((o) => o.value === 'robots/restaurant_sim.json'),
    null, { timeout: 30000 });
  const offered = await robot.evaluate((sel) => [...sel.options].map((o) => o.value));
  assert.ok(!offered.includes('restaurant/story.json'), 'a scenario is not offered as a robot');
  assert.equal(await robot.inputValue(), '', 'the built-in simulator by default');
  await robot.selectOption('robots/restaurant_sim.json');
  assert.equal(await f.page.getByTestId('scenario').isDisabled(), true, 'no scenario plays a robot\'s sensors');
  const asked = [];
  f.page.on('dialog', (d) => asked.push(d.message()));  // the fixture accepts it
  await f.page.getByTestId('btn-run').click();
  await f.page.waitForFunction(() => /robot robots\/restaurant_sim\.json/.test(document.getElementById('run-state').textContent),
    null, { timeout: 60000 });
  // The robot moves: it visits at least three regions, one after another.
  await f.page.waitForFunction(() => new Set(window.__mnemo.live.log.map((r) => r.region)).size >= 3, null, { timeout: 60000 });
  const rows = await f.page.evaluate(() => window.__mnemo.live.log.map((r) => ({ t: r.t, region: r.region })));
  assert.equal(asked.length, 1, 'the user was asked once');
  assert.match(asked[0], /robot restaurant_sim \(sim, /);
  assert.ok(rows.at(-1).t > rows[0].t);
  assert.equal(await f.page.getByTestId('sensor-order').isDisabled(), true, 'the robot\'s sensors are not the page\'s');
  assert.equal(await f.page.getByTestId('btn-step').isDisabled(), true, 'a robot runs in real time');
  assert.equal(await f.page.getByTestId('speed').isDisabled(), true);
  await s.screenshot(f.page, 'panel-run', 'robot-run');
  await f.page.getByTestId('btn-stop').click();
  await f.page.waitForFunction(() => !document.getElementById('btn-run').disabled);
  assert.equal(await f.page.getByTestId('speed').isDisabled(), false, 'speed is back for the simulator');
});
