// mnemo studio's page: wires the task list, the editor with its forms and compiled view, the map and
// region editor, synthesis and the live run to the server's API (docs/studio-api.md).
import './style.css';
import { api, ApiError, besideFile } from './api.js';
import { createEditor, toLint, kDebounceMs } from './editor.js';
import { settingsChanges, kNewTask } from './spec_text.js';
import { SettingsForm } from './settings_form.js';
import { renderSentence } from './compiled_view.js';
import { MapView, regionsText } from './map.js';
import { SynthPanel } from './synth_panel.js';
import { LiveRun } from './live.js';

const $ = (id) => document.getElementById(id);

const metrics = { keystroke: null, diagnostics: [], live: {} };
const task = {
  open: false,           // false on the first screen: no task opened nor started, nothing to check
  path: null,            // the .spec being edited, relative to FOLDER (null: new, not saved yet)
  savedText: '',
  regionsPath: null,     // its .regions
  regionsSaved: '[]',    // JSON of the regions as last read or saved
  lastCompile: null,
  cursorLine: 1,
};

function status(text, kind = 'info') {
  const s = $('status');
  s.textContent = text;
  s.dataset.kind = kind;
}

const specDirty = () => editor.text() !== task.savedText;
const regionsDirty = () => task.regionsPath !== null && JSON.stringify(map.regions) !== task.regionsSaved;
function showDirty() {
  $('dirty-mark').hidden = !specDirty();
  $('regions-dirty').hidden = !regionsDirty();
}

function compileRequest() {
  // (compile ignores the strategy; synthesize and run extract the controller with it)
  const req = { path: task.path ?? 'untitled.spec', text: editor.text(), stay_there: $('stay-there').checked,
                strategy: $('strategy').value };
  if (regionsDirty()) req.regions_text = regionsText(map.regions);
  return req;
}

// The lint source: one /api/compile per pause in typing; its answer also feeds the names, the map
// and the compiled view.
async function check(view) {
  if (!task.open) return [];   // the first screen: no text was written, so nothing is wrong
  const doc = view.state.doc;
  const typed = metrics.keystroke;
  const t0 = performance.now();
  let diags;
  try {
    const res = await api.compile(compileRequest());
    task.lastCompile = res;
    diags = res.diagnostics ?? [];
    editor.setNames(res.names ?? {});
    map.setOverlay(res.map);
    showSentence();
    $('diag-count').textContent = res.ok ? '✓ compiles' : `${diags.filter((d) => d.severity === 'error').length} error(s)`;
    $('diag-count').dataset.ok = res.ok;
  } catch (e) {
    diags = e instanceof ApiError && e.diagnostics.length ? e.diagnostics : [{ severity: 'error', line: 0, message: e.message }];
    $('diag-count').textContent = 'not compiled';
    $('diag-count').dataset.ok = false;
  }
  const t1 = performance.now();
  if (typed !== null) {
    metrics.keystroke = null;
    requestAnimationFrame(() => {
      const t2 = performance.now();
      metrics.diagnostics.push({ total: t2 - typed, waited: t0 - typed, after_debounce: t2 - typed - kDebounceMs,
                                 request: t1 - t0, render: t2 - t1 });
    });
  }
  if (view.state.doc !== doc) return [];
  return toLint(doc, diags, task.path);
}

function showSentence() {
  const sentences = task.lastCompile?.sentences ?? [];
  renderSentence($('compiled-view'), sentences.find((s) => s.line === task.cursorLine));
}

let writingSettings = false;
const editor = createEditor($('editor'), {
  check,
  onDoc: () => {
    if (!task.open) startTask();   // typed into the first screen's editor: a new task, checked from now on
    metrics.keystroke ??= performance.now();
    if (!writingSettings) form.fromText(editor.text());
    showDirty();
  },
  onCursor: (line) => {
    if (line !== task.cursorLine) { task.cursorLine = line; showSentence(); }
  },
});

const form = new SettingsForm($('settings-form'), (settings) => {
  const changes = settingsChanges(editor.text(), settings);
  if (!changes.length) return;
  writingSettings = true;
  editor.view.dispatch({ changes });
  writingSettings = false;
  const regionsPath = settings.region_file ? besideFile(task.path ?? '', settings.region_file) : null;
  if (regionsPath !== task.regionsPath) loadRegions();
});

const map = new MapView($('map'), {
  onChange: () => { showDirty(); editor.recheck(); },
  onSelect: (r) => {
    $('region-props').hidden = !r;
    if (r) {
      $('region-name').value = r.name;
      $('region-color').value = /^#[0-9a-f]{6}$/i.test(r.color) ? r.color : '#cccccc';
    }
  },
});
for (const tool of ['select', 'rect', 'poly']) {
  $(`tool-${tool}`).onclick = () => {
    map.setTool(tool);
    document.querySelectorAll('.tool').forEach((b) => b.classList.toggle('active', b.id === `tool-${tool}`));
  };
}
$('region-name').onchange = (e) => {
  const err = map.renameSelected(e.target.value.trim());
  if (err) { status(err, 'error'); e.target.value = map.regions[map.selected]?.name ?? ''; }
};
$('region-color').oninput = (e) => map.recolourSelected(e.target.value);
$('btn-region-delete').onclick = () => map.deleteSelected();
$('btn-regions-save').onclick = () => saveRegions();

// The compiled view and the diagnostics follow the stay-there switch (a live run restarts itself).
$('stay-there').addEventListener('change', () => editor.recheck());
const synth = new SynthPanel({ request: compileRequest, editor, status });
const live = new LiveRun({ map, request: compileRequest, status, metrics });

const hex = (c) => (Array.isArray(c) ? `#${c.map((v) => Number(v).toString(16).padStart(2, '0')).join('')}` : c);

async function loadRegions() {
  const rf = form.settings?.region_file;
  task.regionsPath = rf ? besideFile(task.path ?? '', rf) : null;
  $('region-file').textContent = task.regionsPath ?? '(no region file)';
  if (!task.regionsPath) { map.setRegions([]); return; }
  try {
    const res = await api.regions(task.regionsPath);
    // The editor holds the boundary and the obstacles as regions too, as the .regions file does.
    const regions = [
      ...(res.regions ?? []).map((r) => ({ ...r, color: hex(r.color) })),
      ...(res.obstacles ?? []).map((r) => ({ ...r, color: hex(r.color), obstacle: true })),
      ...(res.boundary?.length ? [{ name: 'boundary', color: '#c0c0c0', points: res.boundary }] : []),
    ];
    map.setRegions(regions);
    task.regionsSaved = JSON.stringify(map.regions);
  } catch (e) {
    status(`map: ${e.message}`, 'error');
    map.setRegions([]);
    task.regionsSaved = '[]';
  }
  showDirty();
}

async function saveRegions() {
  if (!task.regionsPath) { status('the task names no region file', 'error'); return; }
  try {
    await api.writeRegions(task.regionsPath, map.regions);
    task.regionsSaved = JSON.stringify(map.regions);
    status(`saved ${task.regionsPath}`);
    $('btn-regions-save').dataset.saved = task.regionsSaved.length;
  } catch (e) {
    status(`map not saved: ${e.message}`, 'error');
  }
  showDirty();
  editor.recheck();
}

// Leaves the first screen: the welcome goes, the editor's text is a task to check from now on.
function startTask() {
  task.open = true;
  $('welcome').hidden = true;
}

const unsavedOk = () => (!specDirty() && !regionsDirty()) || confirm('Unsaved changes will be lost. Continue?');

async function openSpec(path) {
  if (!unsavedOk()) return;
  try {
    const res = await api.readFile(path);
    await live.stop();
    task.path = path;
    task.savedText = res.text;
    task.lastCompile = null;
    startTask();
    editor.setText(res.text);
    form.fromText(res.text);
    $('file-name').textContent = path;
    markCurrent();
    await loadRegions();
    status(`opened ${path}`);
  } catch (e) {
    status(`cannot open ${path}: ${e.message}`, 'error');
  }
  showDirty();
}

async function save(asPath = null) {
  const path = asPath ?? task.path;
  if (!path) return saveAs();
  try {
    await api.writeFile(path, editor.text(), asPath !== null);
  } catch (e) {
    if (!(e instanceof ApiError && e.status === 409 && confirm(`${path} exists. Replace it?`))) {
      status(`not saved: ${e.message}`, 'error');
      return;
    }
    await api.writeFile(path, editor.text(), false);
  }
  task.path = path;
  task.savedText = editor.text();
  $('file-name').textContent = path;
  status(`saved ${path}`);
  showDirty();
  await refreshFiles();
  if (asPath !== null) {
    // A new place: the region file and the diagnostics' file name are relative to it.
    await loadRegions();
    editor.recheck();
  }
}

async function saveAs() {
  const path = prompt('Save the task as (a path inside the folder, ending in .spec):', task.path ?? 'new_task.spec');
  if (!path) return;
  await save(path.endsWith('.spec') ? path : `${path}.spec`);
}

async function refreshFiles() {
  const res = await api.files();
  $('root-name').textContent = res.root ?? '';
  const list = $('spec-list');
  list.replaceChildren();
  for (const p of res.specs ?? []) {
    const li = document.createElement('li');
    li.textContent = p;
    li.dataset.path = p;
    li.dataset.testid = `spec-${p}`;
    li.onclick = () => openSpec(p);
    list.appendChild(li);
  }
  const sel = $('scenario');
  const chosen = sel.value;
  sel.replaceChildren(new Option('sensors by hand', ''), ...(res.scenarios ?? []).map((s) => new Option(s, s)));
  sel.value = chosen;
  const robot = $('robot');
  const chosenRobot = robot.value;
  robot.replaceChildren(new Option('built-in simulator', ''), ...(res.robots ?? []).map((r) => new Option(r, r)));
  robot.value = chosenRobot;
  markCurrent();
  // The welcome's one click: the restaurant, the main job's task, when the folder has it.
  const example = (res.specs ?? []).find((p) => p.endsWith('restaurant/restaurant.spec')) ?? res.specs?.[0];
  $('btn-open-example').hidden = !example;
  if (example) {
    $('btn-open-example').textContent = example.endsWith('restaurant.spec') ? 'Open the restaurant example' : `Open ${example}`;
    $('btn-open-example').onclick = () => openSpec(example);
  }
}

function markCurrent() {
  for (const li of $('spec-list').children) li.classList.toggle('current', li.dataset.path === task.path);
}

$('btn-new').onclick = () => {
  if (!unsavedOk()) return;
  task.path = null;
  task.savedText = '';
  startTask();
  editor.setText(kNewTask);
  form.fromText(kNewTask);
  $('file-name').textContent = 'new task (not saved)';
  markCurrent();
  loadRegions();
};
$('btn-save').onclick = () => save();
$('btn-save-as').onclick = () => saveAs();
window.addEventListener('beforeunload', (e) => {
  if (specDirty() || regionsDirty()) { e.preventDefault(); e.returnValue = ''; }
});

window.__mnemo = { editor, map, live, synth, metrics, task, openSpec };

refreshFiles().then(() => {
  const want = new URLSearchParams(location.search).get('open');
  if (want) openSpec(want);
}).catch((e) => status(`cannot list the folder: ${e.message}`, 'error'));
