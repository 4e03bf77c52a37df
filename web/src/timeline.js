// The proposition timeline of a live run, drawn as the run grows (one row per column of the run:
// a bar where the proposition is true), with memory events lettered at their time, as timeline.svg
// draws it for `mnemo simulate`.
const NS = 'http://www.w3.org/2000/svg';
const kRow = 14, kLabel = 90, kWidth = 600;

function el(name, attrs, parent) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  parent?.appendChild(e);
  return e;
}

export class Timeline {
  constructor(svg) { this.svg = svg; this.reset([]); }

  reset(columns) {
    this.columns = columns;
    this.open = new Map();   // column -> the <rect> of its current true stretch
    this.t = 0;
    this.span = 30;          // seconds shown; doubles as the run goes past it
    this.svg.replaceChildren();
    this.svg.setAttribute('viewBox', `0 0 ${kWidth} ${(columns.length + 1) * kRow + 4}`);
    this.bars = el('g', {}, null);
    columns.forEach((c, i) => {
      el('text', { x: 2, y: (i + 1) * kRow, class: 'row-label' }, this.svg).textContent = c;
      el('line', { x1: kLabel, x2: kWidth, y1: (i + 1) * kRow + 2, y2: (i + 1) * kRow + 2, stroke: '#eee' }, this.svg);
    });
    this.svg.appendChild(this.bars);
    this.letters = el('g', {}, this.svg);
  }

  x(t) { return kLabel + (t / this.span) * (kWidth - kLabel - 4); }

  rescale() {
    for (const r of this.bars.children) {
      r.setAttribute('x', this.x(Number(r.dataset.t0)));
      r.setAttribute('width', Math.max(0.5, this.x(Number(r.dataset.t1)) - this.x(Number(r.dataset.t0))));
    }
    for (const l of this.letters.children) l.setAttribute('x', this.x(Number(l.dataset.t)));
  }

  step(t, props) {
    if (t > this.span) { while (t > this.span) this.span *= 2; this.rescale(); }
    this.columns.forEach((c, i) => {
      const on = !!props[c];
      let bar = this.open.get(c);
      if (on && !bar) {
        bar = el('rect', { y: i * kRow + 5, height: kRow - 4, class: 'on', 'data-column': c }, this.bars);
        bar.dataset.t0 = t;
        this.open.set(c, bar);
      }
      if (!on && bar) this.open.delete(c);
      if (bar) {
        bar.dataset.t1 = t;
        bar.setAttribute('x', this.x(Number(bar.dataset.t0)));
        bar.setAttribute('width', Math.max(0.5, this.x(t) - this.x(Number(bar.dataset.t0))));
      }
    });
    this.t = t;
  }

  letter(t, column, text, title) {
    const i = Math.max(0, this.columns.indexOf(column));
    const l = el('text', { x: this.x(t), y: i * kRow + 12, class: 'event-letter', 'data-testid': 'timeline-letter' }, this.letters);
    l.dataset.t = t;
    l.textContent = text;
    el('title', {}, l).textContent = title;
  }
}
