// The settings forms write into the .spec text (web/src/spec_text.js): random settings written into
// the example tasks read back as written, and everything outside the edited values (the Spec, the
// comments, other headers) is kept byte for byte. No browser needed.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { readSettings, settingsChanges, findSections, kNewTask } from '../../web/src/spec_text.js';

const root = path.resolve(import.meta.dirname, '../..');
const tasks = ['examples/restaurant/restaurant.spec', 'examples/locatives/locatives.spec', 'examples/restaurant/restaurant_explicit.spec']
  .map((p) => fs.readFileSync(path.join(root, p), 'utf8'));

function apply(text, changes) {
  let out = '', at = 0;
  for (const c of changes) { out += text.slice(at, c.from) + c.insert; at = c.to; }
  return out + text.slice(at);
}

// A small deterministic generator (mulberry32), so a failure names its seed.
function rng(seed) {
  return () => {
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function randomSettings(r, base) {
  const names = (prefix) => Array.from({ length: Math.floor(r() * 4) }, (_, i) => `${prefix}${i}_${Math.floor(r() * 100)}`);
  const decl = (prefix, flag) => [...new Set(names(prefix))].map((name) => ({ name, enabled: flag ? r() < 0.5 : true }));
  const options = base.compile_options.map(([k, v]) => [k, r() < 0.5 ? v : (k === 'parser' ? (r() < 0.5 ? 'memory' : 'structured') : String(r() < 0.5))]);
  if (r() < 0.3) options.push([`extra_${Math.floor(r() * 10)}`, 'True']);
  return { sensors: decl('s', true), actions: decl('a', true), customs: decl('c', false),
           region_file: r() < 0.8 ? `map${Math.floor(r() * 9)}.regions` : base.region_file, compile_options: dedupe(options) };
}
const dedupe = (opts) => opts.filter(([k], i) => opts.findIndex(([j]) => j === k) === i);
const afterSettings = (text) => text.slice(text.search(/^=+\s*SPECIFICATION/m));
const comments = (text) => text.split('\n').filter((l) => l.trim().startsWith('#'));

test('random settings written into the examples read back as written; the rest of the text is kept', () => {
  for (let seed = 1; seed <= 300; ++seed) {
    const r = rng(seed);
    const text = tasks[seed % tasks.length];
    const want = randomSettings(r, readSettings(text));
    const out = apply(text, settingsChanges(text, want));
    assert.deepEqual(readSettings(out), want, `seed ${seed}`);
    assert.equal(afterSettings(out), afterSettings(text), `seed ${seed}: the Spec changed`);
    assert.deepEqual(comments(out), comments(text), `seed ${seed}: a comment was lost or moved`);
    // Writing the same settings again changes nothing.
    assert.deepEqual(settingsChanges(out, want), [], `seed ${seed}`);
  }
});

test('the settings as read from the restaurant, and the sections of a new task', () => {
  const s = readSettings(tasks[0]);
  assert.deepEqual(s.sensors, [{ name: 'truck', enabled: true }, { name: 'customer', enabled: true }, { name: 'order', enabled: true }]);
  assert.deepEqual(s.actions, [{ name: 'wear_tux', enabled: true }]);
  assert.equal(s.region_file, 'restaurant.regions');
  assert.deepEqual(s.compile_options, [['parser', 'memory'], ['use_region_bit_encoding', 'True'], ['decompose', 'False']]);
  assert.deepEqual(Object.keys(findSections(kNewTask)).sort(), ['Actions', 'CompileOptions', 'Customs', 'RegionFile', 'Sensors']);
  const inline = 'RegionFile: a.regions\n\n======== SPECIFICATION ========\n';
  assert.equal(readSettings(inline).region_file, 'a.regions');
  const moved = apply(inline, settingsChanges(inline, { ...readSettings(inline), region_file: 'b.regions' }));
  assert.equal(readSettings(moved).region_file, 'b.regions');
});
