// The SETTINGS of the task as forms. The forms are drawn from the text (readSettings) and each edit
// is written back into the text (settingsChanges), so the editor's text stays the one truth.
import { readSettings } from './spec_text.js';
import { isName } from './map.js';

function h(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else if (k === 'checked' || k === 'value') e[k] = v;
    else e.setAttribute(k, v);
  }
  e.append(...children);
  return e;
}

export class SettingsForm {
  constructor(form, onEdit) {
    this.form = form;
    this.onEdit = onEdit;    // (settings) => write them into the text
    this.settings = null;
  }

  // Redraws unless the user is typing in the form (the text then follows the form, not the reverse).
  fromText(text) {
    const next = readSettings(text);
    if (JSON.stringify(next) === JSON.stringify(this.settings)) return;
    this.settings = next;
    if (this.form.contains(document.activeElement) && document.activeElement.type === 'text') return;
    this.draw();
  }

  edit() { this.onEdit(structuredClone(this.settings)); }

  list(kind, title, withFlag) {
    const items = this.settings[kind];
    const box = h('fieldset', { 'data-testid': `settings-${kind}` }, h('legend', {}, title));
    items.forEach((p, i) => {
      const row = h('div', { class: 'item' });
      if (withFlag) {
        row.append(h('input', { type: 'checkbox', checked: p.enabled, 'data-testid': `enabled-${kind}-${p.name}`,
                                title: 'enabled', onchange: (e) => { p.enabled = e.target.checked; this.edit(); } }));
      }
      row.append(h('input', { type: 'text', value: p.name, 'data-testid': `name-${kind}-${i}`, 'aria-label': `${title} name`,
        onchange: (e) => { if (isName(e.target.value)) { p.name = e.target.value; this.edit(); } else e.target.value = p.name; } }));
      row.append(h('button', { type: 'button', title: 'remove', onclick: () => { items.splice(i, 1); this.edit(); this.draw(); } }, '×'));
      box.append(row);
    });
    const add = h('input', { type: 'text', placeholder: 'add…', 'data-testid': `add-${kind}`, 'aria-label': `new ${title}` });
    add.addEventListener('change', () => {
      const name = add.value.trim();
      if (!isName(name) || items.some((p) => p.name === name)) return;
      items.push({ name, enabled: true });
      this.edit();
      this.draw();
    });
    box.append(add);
    return box;
  }

  draw() {
    const s = this.settings;
    const rf = h('input', { type: 'text', class: 'wide', value: s.region_file, 'data-testid': 'settings-region-file',
                            onchange: (e) => { s.region_file = e.target.value.trim(); this.edit(); } });
    const opts = h('fieldset', { 'data-testid': 'settings-compile-options' }, h('legend', {}, 'Compile options'));
    const parser = s.compile_options.find(([k]) => k === 'parser');
    opts.append(h('div', { class: 'item' }, 'grammar ',
      h('select', { 'data-testid': 'settings-parser', onchange: (e) => {
        if (parser) parser[1] = e.target.value; else s.compile_options.push(['parser', e.target.value]);
        this.edit();
      } }, ...['memory', 'structured'].map((g) => h('option', g === (parser?.[1] ?? 'structured') ? { value: g, selected: '' } : { value: g }, g)))));
    for (const opt of s.compile_options) {
      if (opt[0] === 'parser') continue;
      opts.append(h('div', { class: 'item' }, `${opt[0]} `,
        h('input', { type: 'text', value: opt[1], 'data-testid': `option-${opt[0]}`, onchange: (e) => { opt[1] = e.target.value.trim(); this.edit(); } })));
    }
    this.form.replaceChildren(
      this.list('sensors', 'Sensors', true),
      this.list('actions', 'Actions', true),
      this.list('customs', 'Customs', false),
      h('fieldset', {}, h('legend', {}, 'Region file'), rf),
      opts);
  }
}
