// The SETTINGS part of an LTLMoP .spec text, read into plain values for the forms and written back
// into the same text. Only the bodies of the sections the forms edit are replaced; everything else
// (comments, the Spec, RegionMapping, unknown headers) is kept byte for byte, so the text the user
// saves is the text they see. Follows the layout mnemo's reader accepts (src/ltlmop/spec_file.cpp):
// `Header: # comment`, then one value a line up to the first blank line.

const kSettingsHeaders = ['Sensors', 'Actions', 'Customs', 'RegionFile', 'CompileOptions'];

function lineStarts(text) {
  const starts = [0];
  for (let i = 0; i < text.length; ++i) if (text[i] === '\n') starts.push(i + 1);
  return starts;
}

// Each settings section: its header line and the range [bodyFrom, bodyTo) of its value lines.
export function findSections(text) {
  const lines = text.split('\n');
  const starts = lineStarts(text);
  const sections = {};
  let current = null;
  for (let i = 0; i < lines.length; ++i) {
    const line = lines[i];
    if (/^=+\s*SPECIFICATION\s*=+/.test(line)) break;
    const m = /^([A-Za-z]+):(.*)$/.exec(line);
    if (m && kSettingsHeaders.includes(m[1])) {
      current = { name: m[1], headerLine: i, bodyFrom: starts[i + 1] ?? text.length, bodyTo: starts[i + 1] ?? text.length,
                  inline: m[2].trim() && !m[2].trim().startsWith('#') ? m[2].trim() : null, lines: [] };
      sections[m[1]] = current;
      continue;
    }
    if (!current) continue;
    if (line.trim() === '' || /^=+/.test(line)) { current = null; continue; }
    current.lines.push(line);
    current.bodyTo = starts[i + 1] ?? text.length;
  }
  return sections;
}

const isComment = (l) => l.trim().startsWith('#');

function readDeclared(section, withFlag) {
  if (!section) return [];
  const values = section.inline ? [section.inline, ...section.lines] : section.lines;
  return values.filter((l) => !isComment(l)).map((l) => {
    const [name, flag] = l.split(',').map((s) => s.trim());
    return { name, enabled: withFlag ? flag !== '0' : true };
  });
}

export function readSettings(text) {
  const s = findSections(text);
  const options = [];
  for (const l of s.CompileOptions?.lines ?? []) {
    if (isComment(l)) continue;
    const colon = l.indexOf(':');
    if (colon > 0) options.push([l.slice(0, colon).trim(), l.slice(colon + 1).trim()]);
  }
  const rf = s.RegionFile ? (s.RegionFile.inline ?? s.RegionFile.lines.find((l) => !isComment(l)) ?? '').trim() : '';
  return {
    sensors: readDeclared(s.Sensors, true),
    actions: readDeclared(s.Actions, true),
    customs: readDeclared(s.Customs, false),
    region_file: rf,
    compile_options: options,
  };
}

// Replaces one section's value lines (keeping its comment lines first) and returns the change as
// {from, to, insert} for the editor, or null when the section is missing.
function sectionChange(text, section, valueLines, keepComments = true) {
  if (!section) return null;
  const comments = keepComments ? section.lines.filter(isComment) : [];
  const body = [...comments, ...valueLines].map((l) => l + '\n').join('');
  let from = section.bodyFrom, to = section.bodyTo;
  if (section.inline) {  // `RegionFile: x`: rewrite the header line too
    const starts = lineStarts(text);
    from = starts[section.headerLine];
    return { from, to, insert: `${section.name}:\n${body}` };
  }
  return { from, to, insert: body };
}

// The changes that make `text` say `settings` (the forms' values); the caller dispatches them.
export function settingsChanges(text, settings) {
  const s = findSections(text);
  const changes = [];
  const add = (c) => { if (c) changes.push(c); };
  add(sectionChange(text, s.Sensors, settings.sensors.map((p) => `${p.name}, ${p.enabled ? 1 : 0}`)));
  add(sectionChange(text, s.Actions, settings.actions.map((p) => `${p.name}, ${p.enabled ? 1 : 0}`)));
  add(sectionChange(text, s.Customs, settings.customs.map((p) => p.name)));
  add(sectionChange(text, s.RegionFile, settings.region_file ? [settings.region_file] : []));
  if (s.CompileOptions) {
    // Options are edited in place, so comments between them stay where the author put them.
    const seen = new Set();
    const lines = s.CompileOptions.lines.map((l) => {
      if (isComment(l)) return l;
      const key = l.slice(0, l.indexOf(':')).trim();
      const opt = settings.compile_options.find(([k]) => k === key);
      if (!opt) return null;
      seen.add(key);
      return `${key}: ${opt[1]}`;
    }).filter((l) => l !== null);
    for (const [k, v] of settings.compile_options) if (!seen.has(k)) lines.push(`${k}: ${v}`);
    add(sectionChange(text, s.CompileOptions, lines, false));
  }
  // Changes must not overlap and are given in document order.
  return changes.filter((c) => text.slice(c.from, c.to) !== c.insert).sort((a, b) => a.from - b.from);
}

export const kNewTask = `# A new task in structured English (LTLMoP's .spec layout).

======== SETTINGS ========

Actions: # List of action propositions and their state (enabled = 1, disabled = 0)

CompileOptions:
parser: memory
use_region_bit_encoding: True

Customs: # List of custom propositions

RegionFile: # Relative path of region description file

Sensors: # List of sensor propositions and their state (enabled = 1, disabled = 0)


======== SPECIFICATION ========

Spec: # Specification in structured English
`;
