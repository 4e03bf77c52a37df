// The map (SVG) and its region editor: regions with names and colours, the decomposition's pieces
// faintly, locative areas outlined; the live robot, its path and memory events lettered. Editing:
// select and move a region, drag its vertices, draw a rectangle or a polygon (vertices snap to a
// 10-unit grid, so shared edges meet exactly as LTLMoP's adjacency needs), rename, recolour, delete.
// Every edit calls onChange(regions) so the page recompiles with the edited map.
const NS = 'http://www.w3.org/2000/svg';
const kSnap = 10;

function el(name, attrs = {}, parent = null) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}
const pts = (points) => points.map(([x, y]) => `${x},${y}`).join(' ');
const snap = (v) => Math.round(v / kSnap) * kSnap;
const centroid = (points) => {
  const n = points.length || 1;
  return [points.reduce((s, p) => s + p[0], 0) / n, points.reduce((s, p) => s + p[1], 0) / n];
};
export const isName = (s) => /^[A-Za-z_][A-Za-z0-9_]*$/.test(s);

export class MapView {
  constructor(svg, { onChange, onSelect }) {
    this.svg = svg;
    this.onChange = onChange;
    this.onSelect = onSelect;
    this.regions = [];      // [{name, color, points}] as the editor holds them
    this.overlay = { pieces: [], locatives: [], boundary: [] };
    this.selected = -1;
    this.tool = 'select';
    this.draft = null;
    this.drag = null;
    this.run = { path: [], letters: [], robot: null };
    this.layers = {};
    for (const name of ['regions', 'pieces', 'locatives', 'labels', 'path', 'letters', 'robot', 'handles', 'draft']) {
      this.layers[name] = el('g', { class: `layer-${name}` }, svg);
    }
    svg.addEventListener('pointerdown', (e) => this.pointerDown(e));
    svg.addEventListener('pointermove', (e) => this.pointerMove(e));
    svg.addEventListener('pointerup', (e) => this.pointerUp(e));
    svg.addEventListener('dblclick', (e) => { if (this.tool === 'poly') { e.preventDefault(); this.finishPolygon(); } });
    window.addEventListener('keydown', (e) => {
      if (e.key === 'Escape' && this.draft) { this.draft = null; this.drawDraft(); }
      if (e.key === 'Enter' && this.tool === 'poly' && this.draft) this.finishPolygon();
    });
  }

  setRegions(regions) {
    this.regions = regions.map((r) => ({ name: r.name, color: r.color, points: r.points.map(([x, y]) => [x, y]),
                                         ...(r.obstacle ? { obstacle: true } : {}) }));
    this.selected = -1;
    this.fit();
    this.draw();
    this.onSelect?.(null);
  }

  setOverlay(map) {
    this.overlay = { pieces: map?.pieces ?? [], locatives: map?.locatives ?? [], boundary: map?.boundary ?? [] };
    if (!this.regions.length && map?.regions) this.setRegions(map.regions);
    else this.draw();
  }

  fit() {
    const all = [...this.regions.flatMap((r) => r.points), ...this.overlay.boundary];
    if (!all.length) { this.svg.setAttribute('viewBox', '0 0 600 400'); return; }
    const xs = all.map((p) => p[0]), ys = all.map((p) => p[1]);
    const x0 = Math.min(...xs), y0 = Math.min(...ys), x1 = Math.max(...xs), y1 = Math.max(...ys);
    const m = 0.06 * Math.max(x1 - x0, y1 - y0, 1);
    this.svg.setAttribute('viewBox', `${x0 - m} ${y0 - m} ${x1 - x0 + 2 * m} ${y1 - y0 + 2 * m}`);
  }

  toMap(e) {
    const p = this.svg.createSVGPoint();
    p.x = e.clientX; p.y = e.clientY;
    const q = p.matrixTransform(this.svg.getScreenCTM().inverse());
    return [q.x, q.y];
  }

  draw() {
    const { regions, pieces, locatives, labels, handles } = this.layers;
    for (const g of [regions, pieces, locatives, labels, handles]) g.replaceChildren();
    this.regions.forEach((r, i) => {
      const boundary = r.name === 'boundary';
      const poly = el('polygon', {
        points: pts(r.points),
        class: `${boundary ? 'boundary' : 'region'}${r.obstacle ? ' obstacle' : ''}${i === this.selected ? ' selected' : ''}`,
        'data-region': r.name, 'data-testid': `region-${r.name}`,
      }, regions);
      if (!boundary) poly.setAttribute('fill', r.color);
      poly.dataset.index = i;
      if (!boundary) {
        const [cx, cy] = centroid(r.points);
        el('text', { x: cx, y: cy, class: 'label' }, labels).textContent = r.name;
      }
    });
    for (const p of this.overlay.pieces) el('polygon', { points: pts(p.points), class: 'piece' }, pieces).appendChild(
      Object.assign(el('title'), { textContent: `${p.label}: ${(p.names ?? []).join(', ')}` }));
    for (const l of this.overlay.locatives) {
      el('polygon', { points: pts(l.points), class: 'locative', 'data-testid': 'locative' }, locatives);
      const [cx, cy] = centroid(l.points);
      el('text', { x: cx, y: cy + 12, class: 'locative-label' }, labels).textContent = l.label;
    }
    const r = this.regions[this.selected];
    if (r) r.points.forEach(([x, y], k) => {
      const h = el('circle', { cx: x, cy: y, r: this.handleRadius(), class: 'vertex', 'data-testid': `vertex-${k}` }, handles);
      h.dataset.vertex = k;
    });
  }

  handleRadius() {
    const vb = this.svg.viewBox.baseVal;
    return Math.max(3, (vb?.width || 600) / 120);
  }

  select(i) {
    this.selected = i;
    this.draw();
    this.onSelect?.(i >= 0 ? this.regions[i] : null);
  }

  setTool(tool) {
    this.tool = tool;
    this.draft = null;
    this.drawDraft();
  }

  changed() {
    this.draw();
    this.onChange?.(this.regions);
  }

  pointerDown(e) {
    const [x, y] = this.toMap(e);
    if (this.tool === 'rect') {
      this.draft = { kind: 'rect', from: [snap(x), snap(y)], to: [snap(x), snap(y)] };
      this.svg.setPointerCapture(e.pointerId);
      return this.drawDraft();
    }
    if (this.tool === 'poly') {
      if (!this.draft) this.draft = { kind: 'poly', points: [] };
      const p = [snap(x), snap(y)];
      const first = this.draft.points[0];
      if (first && this.draft.points.length >= 3 && Math.hypot(first[0] - p[0], first[1] - p[1]) < 2 * this.handleRadius()) {
        return this.finishPolygon();
      }
      this.draft.points.push(p);
      return this.drawDraft();
    }
    const t = e.target;
    if (t.dataset.vertex !== undefined) {
      this.drag = { kind: 'vertex', k: Number(t.dataset.vertex), moved: false };
    } else if (t.dataset.index !== undefined) {
      const i = Number(t.dataset.index);
      if (i !== this.selected) this.select(i);
      this.drag = { kind: 'move', start: [x, y], orig: this.regions[i].points.map((p) => [...p]), moved: false };
    } else {
      this.select(-1);
      return;
    }
    this.svg.setPointerCapture(e.pointerId);
  }

  pointerMove(e) {
    const [x, y] = this.toMap(e);
    if (this.draft?.kind === 'rect') { this.draft.to = [snap(x), snap(y)]; return this.drawDraft(); }
    if (!this.drag) return;
    const r = this.regions[this.selected];
    if (!r) return;
    if (this.drag.kind === 'vertex') r.points[this.drag.k] = [snap(x), snap(y)];
    else {
      const dx = snap(x - this.drag.start[0]), dy = snap(y - this.drag.start[1]);
      r.points = this.drag.orig.map(([px, py]) => [px + dx, py + dy]);
    }
    this.drag.moved = true;
    this.draw();
  }

  pointerUp() {
    if (this.draft?.kind === 'rect') {
      const [[ax, ay], [bx, by]] = [this.draft.from, this.draft.to];
      this.draft = null;
      this.drawDraft();
      if (Math.abs(bx - ax) >= kSnap && Math.abs(by - ay) >= kSnap) {
        const x0 = Math.min(ax, bx), x1 = Math.max(ax, bx), y0 = Math.min(ay, by), y1 = Math.max(ay, by);
        this.addRegion([[x0, y0], [x1, y0], [x1, y1], [x0, y1]]);
      }
      return;
    }
    if (this.drag) {
      const moved = this.drag.moved;
      this.drag = null;
      if (moved) this.changed();
    }
  }

  finishPolygon() {
    const points = this.draft?.points ?? [];
    this.draft = null;
    this.drawDraft();
    if (points.length >= 3) this.addRegion(points);
  }

  addRegion(points) {
    let n = this.regions.length;
    while (this.regions.some((r) => r.name === `region${n}`)) ++n;
    const hue = (n * 67) % 360;
    this.regions.push({ name: `region${n}`, color: hslToHex(hue, 60, 65), points });
    this.selected = this.regions.length - 1;
    this.tool = 'select';
    this.changed();
    this.onSelect?.(this.regions[this.selected], { created: true });
  }

  drawDraft() {
    const g = this.layers.draft;
    g.replaceChildren();
    if (!this.draft) return;
    if (this.draft.kind === 'rect') {
      const [[ax, ay], [bx, by]] = [this.draft.from, this.draft.to];
      el('rect', { x: Math.min(ax, bx), y: Math.min(ay, by), width: Math.abs(bx - ax), height: Math.abs(by - ay), class: 'draft' }, g);
    } else {
      el('polyline', { points: pts(this.draft.points), class: 'draft' }, g);
      for (const [x, y] of this.draft.points) el('circle', { cx: x, cy: y, r: this.handleRadius(), class: 'vertex' }, g);
    }
  }

  renameSelected(name) {
    const r = this.regions[this.selected];
    if (!r) return 'no region selected';
    if (!isName(name)) return `'${name}' is not a region name (letters, digits and '_', not starting with a digit)`;
    if (this.regions.some((o, i) => i !== this.selected && o.name === name)) return `a region '${name}' exists already`;
    r.name = name;
    this.changed();
    return null;
  }

  recolourSelected(color) {
    const r = this.regions[this.selected];
    if (r) { r.color = color; this.changed(); }
  }

  deleteSelected() {
    if (this.selected < 0) return;
    this.regions.splice(this.selected, 1);
    this.selected = -1;
    this.changed();
    this.onSelect?.(null);
  }

  // The live run's drawing.
  clearRun() {
    this.run = { path: [], letters: [] };
    for (const g of [this.layers.path, this.layers.letters, this.layers.robot]) g.replaceChildren();
    this.pathEl = el('polyline', { class: 'path', points: '' }, this.layers.path);
    this.robotEl = null;
  }

  moveRobot(x, y) {
    if (!this.robotEl) this.robotEl = el('circle', { r: this.handleRadius() * 1.6, class: 'robot', 'data-testid': 'robot' }, this.layers.robot);
    this.robotEl.setAttribute('cx', x);
    this.robotEl.setAttribute('cy', y);
    this.run.path.push([x, y]);
    this.pathEl?.setAttribute('points', pts(this.run.path));
  }

  letter(x, y, text, title) {
    const t = el('text', { x: x + 6, y: y - 6, class: 'event-letter', 'data-testid': 'map-letter' }, this.layers.letters);
    t.textContent = text;
    el('title', {}, t).textContent = title;
  }
}

export function hslToHex(h, s, l) {
  s /= 100; l /= 100;
  const f = (n) => {
    const k = (n + h / 30) % 12;
    const c = l - s * Math.min(l, 1 - l) * Math.max(-1, Math.min(k - 3, 9 - k, 1));
    return Math.round(255 * c).toString(16).padStart(2, '0');
  };
  return `#${f(0)}${f(8)}${f(4)}`;
}

// The .regions text of an edited map, laid out as mnemo writes it (src/ltlmop/region_map_writer.cpp),
// for /api/compile's regions_text while the map is not saved yet. No Transitions section: the reader
// then finds the adjacency from the shared edges, as the server does when it saves the map.
export function regionsText(regions) {
  const rgb = (hex) => [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16) || 0);
  const json = regions.map((r) => {
    const xs = r.points.map((p) => p[0]), ys = r.points.map((p) => p[1]);
    const x0 = Math.min(...xs), y0 = Math.min(...ys);
    return {
      name: r.name, color: typeof r.color === 'string' ? rgb(r.color) : r.color, type: 'poly',
      position: [x0, y0], size: [Math.max(...xs) - x0, Math.max(...ys) - y0],
      points: r.points.map(([x, y]) => [x - x0, y - y0]), holeList: [],
    };
  });
  return '# This is a region definition file for the LTLMoP toolkit.\n\n'
    + 'Background: # Relative path of background image file\nNone\n\n'
    + 'CalibrationPoints: # Vertices to use for map calibration: (vertex_region_name, vertex_index)\n\n'
    + `Obstacles: # Names of regions to treat as obstacles\n${regions.filter((r) => r.obstacle).map((r) => `${r.name}\n`).join('')}\n`
    + `Regions: # Stored as JSON string\n${JSON.stringify(json, null, 4)}\n`;
}
