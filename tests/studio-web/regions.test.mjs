// The region editor: a rectangle drawn on the map, renamed and saved, is a region of the task: the
// saved .regions reads back with the command line, a sentence using it compiles, the task is
// realizable and the robot goes there.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import * as s from './studio.mjs';

const f = s.useStudio();
const why = f.why;

// Screen coordinates of a point of the map.
const screen = (x, y) => f.page.evaluate(([px, py]) => {
  const svg = document.getElementById('map');
  const p = svg.createSVGPoint();
  p.x = px; p.y = py;
  const q = p.matrixTransform(svg.getScreenCTM());
  return { x: q.x, y: q.y };
}, [x, y]);

async function drag(from, to) {
  const a = await screen(...from), b = await screen(...to);
  await f.page.mouse.move(a.x, a.y);
  await f.page.mouse.down();
  await f.page.mouse.move((a.x + b.x) / 2, (a.y + b.y) / 2, { steps: 4 });
  await f.page.mouse.move(b.x, b.y, { steps: 4 });
  await f.page.mouse.up();
}

test('draw a region, save the map, use it in a sentence: it compiles and the robot goes there', { skip: why }, async () => {
  // The yard between the loading dock and the entrance: its edges are theirs and the kitchen's.
  await f.page.getByTestId('tool-rect').click();
  await drag([250, 280], [450, 400]);
  const name = f.page.getByTestId('region-name');
  await name.waitFor();
  await name.fill('yard');
  await name.press('Enter');
  await f.page.getByTestId('region-yard').waitFor();
  const drawn = await f.page.evaluate(() => window.__mnemo.map.regions.find((r) => r.name === 'yard').points);
  assert.deepEqual(drawn, [[250, 280], [450, 280], [450, 400], [250, 400]]);
  // Not saved yet, the task already compiles against the edited map (regions_text).
  await f.page.waitForFunction(() => window.__mnemo.task.lastCompile?.names?.regions?.includes('yard'));

  await f.page.getByTestId('btn-regions-save').click();
  await f.page.waitForFunction(() => document.getElementById('regions-dirty').hidden);
  const saved = path.join(f.folder, 'restaurant/restaurant.regions');
  assert.match(fs.readFileSync(saved, 'utf8'), /"yard"/);

  // A sentence using it, typed at the end of the task.
  await f.page.evaluate(() => {
    const v = window.__mnemo.editor.view;
    v.dispatch({ selection: { anchor: v.state.doc.length } });
    v.focus();
  });
  await f.page.keyboard.type('\nGo to yard.\n');
  await f.page.waitForFunction(() => document.getElementById('diag-count').dataset.ok === 'true'
    && window.__mnemo.task.lastCompile?.names?.regions?.includes('yard'));
  await s.screenshot(f.page, 'panel-map', 'region-editor');

  // The command line agrees: the saved map and the text compile.
  const spec = path.join(f.folder, 'restaurant/with_yard.spec');
  fs.writeFileSync(spec, await f.page.evaluate(() => window.__mnemo.editor.text()));
  assert.equal(s.cliDiagnostic(spec).status, 0);

  await f.page.getByTestId('btn-synth').click();
  await f.page.waitForFunction(() => ['done', 'failed'].includes(document.getElementById('synth-result').dataset.state), null, { timeout: 60000 });
  assert.equal(await f.page.getByTestId('synth-verdict').textContent(), 'realizable');

  await f.page.getByTestId('speed').fill('20');
  await f.page.getByTestId('btn-run').click();
  await f.page.waitForFunction(() => window.__mnemo.live.log.some((r) => r.region === 'yard' || (r.in ?? []).includes('yard')),
    null, { timeout: 60000 });
  await f.page.getByTestId('btn-stop').click();
  assert.deepEqual(f.errors, []);
});

test('a polygon drawn, a vertex dragged, the region moved, recoloured and deleted', { skip: why }, async () => {
  await f.page.getByTestId('tool-poly').click();
  for (const [x, y] of [[500, 300], [560, 300], [530, 360]]) {
    const p = await screen(x, y);
    await f.page.mouse.click(p.x, p.y);
  }
  const first = await screen(500, 300);
  await f.page.mouse.click(first.x, first.y);   // on the first vertex: closes the polygon
  const regions = () => f.page.evaluate(() => window.__mnemo.map.regions.map((r) => ({ ...r, points: r.points.map((q) => [...q]) })));
  let drawn = (await regions()).at(-1);
  assert.deepEqual(drawn.points, [[500, 300], [560, 300], [530, 360]]);
  assert.match(drawn.name, /^region\d+$/);
  assert.equal(await f.page.getByTestId('regions-dirty').isHidden(), false, 'the map is marked unsaved');

  await drag([560, 300], [580, 310]);                        // vertex 1
  assert.deepEqual((await regions()).at(-1).points[1], [580, 310]);
  await drag([540, 320], [540, 340]);                        // inside: moves the whole region by (0, 20)
  assert.deepEqual((await regions()).at(-1).points, [[500, 320], [580, 330], [530, 380]]);

  await f.page.getByTestId('region-color').evaluate((e) => { e.value = '#123456'; e.dispatchEvent(new Event('input')); });
  assert.equal((await regions()).at(-1).color, '#123456');
  assert.equal(await f.page.getByTestId(`region-${drawn.name}`).getAttribute('fill'), '#123456');

  await f.page.getByTestId('btn-region-delete').click();
  assert.equal((await regions()).some((r) => r.name === drawn.name), false);
  await f.page.waitForFunction(() => document.getElementById('regions-dirty').hidden, null, { timeout: 2000 });
  assert.deepEqual(f.errors, []);
});
