// The studio's first screen, as a newcomer sees it after `mnemo studio examples`: no task open, so
// no error anywhere (no count, no underline, no red marker), no request the server cannot answer, no
// console error; a welcome whose one button opens the restaurant, which then compiles.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import * as s from './studio.mjs';

const f = s.useStudio({ open: null });

test('the first screen shows no error and asks for nothing the server lacks; one click opens the restaurant', { skip: f.why }, async () => {
  const page = await f.blank();
  const consoleErrors = [];
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  await page.getByTestId('spec-restaurant/restaurant.spec').waitFor();
  // Longer than the editor's debounce: a check of the empty editor would have answered by now.
  await page.waitForTimeout(1000);
  await page.waitForLoadState('networkidle');
  assert.equal(await page.evaluate(() => window.__mnemo.task.path), null);
  assert.equal(await page.getByTestId('diag-count').textContent(), '', 'no error count before any text');
  assert.equal(await page.locator('.cm-lintRange-error, .cm-lint-marker-error').count(), 0, 'no underline nor marker');
  assert.equal(await page.getByTestId('status').getAttribute('data-kind') === 'error', false);
  assert.deepEqual(f.failed, [], 'every request of the first screen was answered');
  assert.deepEqual(consoleErrors, []);
  assert.deepEqual(f.errors, []);
  const welcome = page.getByTestId('welcome');
  assert.ok(await welcome.isVisible());
  await s.screenshot(page, null, 'first-screen');

  await page.getByTestId('btn-open-example').click();
  await page.waitForFunction(() => window.__mnemo.task.path === 'restaurant/restaurant.spec'
    && document.getElementById('diag-count').dataset.ok === 'true');
  assert.equal(await welcome.isVisible(), false, 'the welcome goes once a task is open');
  assert.deepEqual(f.failed, []);
  await page.close();
});
