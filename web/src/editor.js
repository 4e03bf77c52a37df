// The task's editor: CodeMirror 6 with the structured-English highlighting, the compiler's
// diagnostics as lint underlines (at the server's line and column, message and notes on hover,
// rechecked 75 ms after the last keystroke: a compile costs the server about a millisecond, and the
// underline must follow a keystroke within 150 ms), and the core sentences of an unrealizable task
// as line decorations (class cm-core-line).
import { EditorView, basicSetup } from 'codemirror';
import { EditorState, StateEffect, StateField, Compartment } from '@codemirror/state';
import { Decoration } from '@codemirror/view';
import { linter, lintGutter } from '@codemirror/lint';
import { structuredEnglish, setNames } from './highlight.js';

export const kDebounceMs = 75;

// Diagnostic (1-based line and column; line 0 = the whole file) -> CodeMirror's {from, to}.
export function diagnosticRange(doc, d) {
  if (!d.line || d.line < 1 || d.line > doc.lines) return { from: 0, to: Math.min(doc.length, doc.line(1).length || 1) };
  const line = doc.line(d.line);
  const from = Math.min(line.from + Math.max(0, (d.column || 1) - 1), line.to);
  const to = Math.min(from + Math.max(1, d.length || 1), line.to);
  return { from, to: to > from ? to : Math.min(from + 1, doc.length) };
}

function renderMessage(d) {
  const el = document.createElement('div');
  el.className = 'mn-diagnostic';
  el.dataset.testid = 'diagnostic-message';
  el.textContent = d.message;
  for (const n of d.notes ?? []) {
    const note = document.createElement('div');
    note.className = 'mn-notes';
    note.textContent = `note: ${n}`;
    el.appendChild(note);
  }
  return el;
}

export function toLint(doc, diags, fileOfSpec) {
  const out = [];
  for (const d of diags) {
    // Diagnostics of another file (the .regions) have no place in this text: they go on line 1.
    const here = !d.file || !fileOfSpec || d.file === fileOfSpec || d.file.endsWith('.spec');
    const { from, to } = here ? diagnosticRange(doc, d) : diagnosticRange(doc, { line: 0 });
    out.push({
      from, to,
      severity: d.severity === 'note' ? 'info' : d.severity === 'warning' ? 'warning' : 'error',
      message: here ? d.message : `${d.file}:${d.line}:${d.column}: ${d.message}`,
      renderMessage: () => renderMessage(here ? d : { ...d, message: `${d.file}:${d.line}:${d.column}: ${d.message}` }),
      source: 'mnemo',
    });
  }
  return out;
}

export const setCore = StateEffect.define();
const recheckEffect = StateEffect.define();
const coreLine = Decoration.line({ class: 'cm-core-line', attributes: { 'data-testid': 'core-line' } });

const coreField = StateField.define({
  create: () => Decoration.none,
  update(deco, tr) {
    deco = deco.map(tr.changes);
    for (const e of tr.effects) {
      if (e.is(setCore)) {
        const doc = tr.state.doc;
        const lines = [...new Set(e.value)].filter((n) => n >= 1 && n <= doc.lines).sort((a, b) => a - b);
        deco = Decoration.set(lines.map((n) => coreLine.range(doc.line(n).from)));
      }
    }
    return deco;
  },
  provide: (f) => EditorView.decorations.from(f),
});

// check(text) -> Promise<lint diagnostics>; onDoc(text) on each change; onCursor(line) on each move.
export function createEditor(parent, { check, onDoc, onCursor }) {
  const lintCompartment = new Compartment();
  const view = new EditorView({
    parent,
    state: EditorState.create({
      doc: '',
      extensions: [
        basicSetup,
        EditorView.lineWrapping,
        structuredEnglish,
        coreField,
        lintGutter(),
        lintCompartment.of(linter((v) => check(v), {
          delay: kDebounceMs,
          // forceLinting only hurries a check already due; a changed map or switch needs a new one.
          needsRefresh: (u) => u.transactions.some((t) => t.effects.some((e) => e.is(recheckEffect))),
        })),
        EditorView.updateListener.of((u) => {
          if (u.docChanged) onDoc(u);
          if (u.selectionSet || u.docChanged) onCursor(u.state.doc.lineAt(u.state.selection.main.head).number);
        }),
      ],
    }),
  });
  return {
    view,
    text: () => view.state.doc.toString(),
    setText(text) {
      view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: text }, effects: setCore.of([]) });
    },
    // One undoable edit that changes only what differs (a repair's added lines), so undo restores the
    // text and the cursor stays where it was.
    replaceText(text) {
      const old = view.state.doc.toString();
      let from = 0;
      while (from < old.length && from < text.length && old[from] === text[from]) from++;
      let end = 0;
      while (end < old.length - from && end < text.length - from && old[old.length - 1 - end] === text[text.length - 1 - end]) end++;
      view.dispatch({ changes: { from, to: old.length - end, insert: text.slice(from, text.length - end) }, userEvent: 'input.repair' });
    },
    setNames: (names) => view.dispatch({ effects: setNames.of(names) }),
    setCore: (lines) => view.dispatch({ effects: setCore.of(lines) }),
    recheck: () => view.dispatch({ effects: recheckEffect.of(null) }),
  };
}
