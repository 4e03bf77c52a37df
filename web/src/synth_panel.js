// Synthesis from the page: POST /api/synthesize starts a job on the server (a child process, so the
// server keeps answering other tabs), polled until it ends; Cancel deletes it. An unrealizable task
// shows its cause, marks its core sentences in the editor and tells the environment's play.
import { api } from './api.js';

const $ = (id) => document.getElementById(id);
const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c]));
const kPollMs = 150;

export class SynthPanel {
  constructor({ request, editor, status }) {
    this.request = request;
    this.editor = editor;
    this.status = status;
    this.job = null;
    $('btn-synth').onclick = () => this.start();
    $('btn-synth-cancel').onclick = () => this.cancel();
  }

  async start() {
    await this.cancel();
    const box = $('synth-result');
    box.dataset.state = 'running';
    box.innerHTML = '<p class="muted">synthesizing…</p>';
    this.editor.setCore([]);
    let job;
    try {
      job = (await api.synthesize(this.request())).job;
    } catch (e) {
      box.dataset.state = 'failed';
      box.innerHTML = `<p class="bad">${esc(e.message)}</p>`;
      return;
    }
    this.job = job;
    $('btn-synth-cancel').disabled = false;
    $('btn-synth').disabled = true;
    while (this.job === job) {
      let r;
      try { r = await api.job(job); } catch (e) { this.finish(job, { state: 'failed', error: e.message }); return; }
      if (r.state !== 'running') { this.finish(job, r); return; }
      await new Promise((ok) => setTimeout(ok, kPollMs));
    }
  }

  async cancel() {
    const job = this.job;
    if (!job) return;
    this.job = null;
    try { await api.cancelJob(job); } catch { /* ended meanwhile */ }
    this.finish(job, { state: 'cancelled' }, true);
  }

  finish(job, r, cancelled = false) {
    if (this.job !== job && !cancelled) return;
    this.job = null;
    $('btn-synth-cancel').disabled = true;
    $('btn-synth').disabled = false;
    const box = $('synth-result');
    box.dataset.state = r.state;
    const res = r.result ?? {};
    if (r.state === 'cancelled') { box.innerHTML = '<p class="muted" data-testid="synth-cancelled">cancelled</p>'; return; }
    if (r.state !== 'done') {
      const msg = r.error ?? res.diagnostics?.map((d) => d.rendered ?? d.message).join('\n') ?? 'synthesis failed';
      box.innerHTML = `<pre class="bad" data-testid="synth-error">${esc(msg)}</pre>`;
      return;
    }
    box.dataset.realizable = res.realizable;
    if (res.realizable) {
      box.innerHTML = `<p class="ok" data-testid="synth-verdict">realizable</p>
        <p>${res.states} states, ${res.transitions} transitions, ${Number(res.seconds).toFixed(3)} s</p>`;
      this.status('realizable');
      return;
    }
    const core = res.core ?? [];
    this.editor.setCore(core.map((c) => c.line));
    box.innerHTML = `<p class="bad" data-testid="synth-verdict">unrealizable</p>
      <p data-testid="synth-cause">${esc(res.cause ?? '')}</p>
      <p>core sentences:</p><ol data-testid="synth-core">${core.map((c) => `<li>line ${c.line}: ${esc(c.text)}</li>`).join('')}</ol>
      ${res.play?.length ? `<p>the environment's play:</p><ol data-testid="synth-play">${res.play.map((s) => `<li>${esc(s)}</li>`).join('')}</ol>` : ''}`;
    this.status('unrealizable');
  }
}
