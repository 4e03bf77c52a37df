// Highlighting of structured English (the grammar of LTLMoP's specEditor with mnemo's memory
// phrases): keywords, the memory phrases ("you have sensed", "each time", ...), and the names the last
// compile declared (regions, sensors, actions, customs), each a CSS class the page styles and the tests
// look for. Names arrive with setNames after each compile and re-highlight the visible text.
import { StateEffect, StateField, RangeSetBuilder } from '@codemirror/state';
import { Decoration, ViewPlugin, EditorView } from '@codemirror/view';

export const setNames = StateEffect.define();

export const namesField = StateField.define({
  create: () => ({ regions: [], sensors: [], actions: [], customs: [], memory: [] }),
  update(value, tr) {
    for (const e of tr.effects) if (e.is(setNames)) value = e.value;
    return value;
  },
});

// Longest phrases first: the memory phrases win over their single words.
const kMemoryPhrases = [
  'you have sensed', 'you have visited', 'you have been in', 'you have activated', 'you have done',
  'you were in', 'you were sensing', 'you were activating', 'the first time', 'each time', 'every time',
  'only once', 'from now on', 'for ever', 'forever',
];
const kKeywords = [
  'robot starts in', 'robot starts with', 'env starts with', 'environment starts with', 'starts with',
  'go to', 'visit', 'infinitely often', 'always', 'if and only if', 'iff', 'if', 'then', 'unless',
  'until', 'after', 'before', 'once', 'do', 'not', 'and', 'or', 'is', 'are', 'group', 'all', 'any',
  'each', 'you', 'activate', 'sensing', 'activating', 'in', 'near', 'within', 'of', 'from', 'between',
  'the region', 'avoid', 'stay there', 'stay', 'nothing', 'true', 'false',
];

const escape = (s) => s.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
const phraseRe = (list) => list.map((p) => p.split(' ').map(escape).join('\\s+'));

const marks = {
  memory: Decoration.mark({ class: 'cm-mn-memory' }),
  kw: Decoration.mark({ class: 'cm-mn-kw' }),
  region: Decoration.mark({ class: 'cm-mn-region' }),
  sensor: Decoration.mark({ class: 'cm-mn-sensor' }),
  action: Decoration.mark({ class: 'cm-mn-action' }),
  custom: Decoration.mark({ class: 'cm-mn-custom' }),
  comment: Decoration.mark({ class: 'cm-mn-comment' }),
  section: Decoration.mark({ class: 'cm-mn-section' }),
};

function wordClasses(names) {
  const m = new Map();
  for (const r of names.regions ?? []) m.set(r, 'region');
  for (const s of names.sensors ?? []) m.set(s, 'sensor');
  for (const a of names.actions ?? []) m.set(a, 'action');
  for (const c of names.customs ?? []) m.set(c, 'custom');
  return m;
}

const phrases = new RegExp(`\\b(?:(${phraseRe(kMemoryPhrases).join('|')})|(${phraseRe(kKeywords).join('|')}))\\b`, 'gi');

// Decorations of one line of the Spec (or a comment / header anywhere).
function decorateLine(builder, from, text, classes, inSpec) {
  const hash = text.indexOf('#');
  const body = hash >= 0 ? text.slice(0, hash) : text;
  if (/^=+.*=+\s*$/.test(text) || /^[A-Za-z]+:/.test(text)) {
    const end = /^=+/.test(text) ? text.length : text.indexOf(':') + 1;
    builder.push([from, from + end, marks.section]);
  } else if (inSpec) {
    const found = [];
    phrases.lastIndex = 0;
    for (let m; (m = phrases.exec(body));) found.push([m.index, m.index + m[0].length, m[1] ? marks.memory : marks.kw]);
    const wordRe = /[A-Za-z_][A-Za-z0-9_]*/g;
    for (let m; (m = wordRe.exec(body));) {
      const cls = classes.get(m[0]);
      if (cls && !found.some(([a, b]) => m.index < b && a < m.index + m[0].length)) {
        found.push([m.index, m.index + m[0].length, marks[cls]]);
      }
    }
    found.sort((a, b) => a[0] - b[0]);
    let last = 0;
    for (const [a, b, d] of found) if (a >= last) { builder.push([from + a, from + b, d]); last = b; }
  }
  if (hash >= 0) builder.push([from + hash, from + text.length, marks.comment]);
}

function build(view) {
  const classes = wordClasses(view.state.field(namesField));
  const doc = view.state.doc;
  const specStart = doc.toString().search(/^=+\s*SPECIFICATION/m);
  const ranges = [];
  for (const { from, to } of view.visibleRanges) {
    for (let pos = from; pos <= to;) {
      const line = doc.lineAt(pos);
      decorateLine(ranges, line.from, line.text, classes, specStart >= 0 && line.from > specStart);
      pos = line.to + 1;
    }
  }
  const builder = new RangeSetBuilder();
  let last = -1;
  for (const [a, b, d] of ranges) if (a >= last && b > a) { builder.add(a, b, d); last = b; }
  return builder.finish();
}

export const structuredEnglish = [
  namesField,
  ViewPlugin.fromClass(class {
    constructor(view) { this.decorations = build(view); }
    update(u) {
      if (u.docChanged || u.viewportChanged || u.transactions.some((t) => t.effects.some((e) => e.is(setNames)))) {
        this.decorations = build(u.view);
      }
    }
  }, { decorations: (v) => v.decorations }),
  EditorView.baseTheme({}),
];
