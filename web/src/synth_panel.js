// Synthesis from the page: POST /api/synthesize starts a job on the server (a child process, so the
// server keeps answering other tabs), polled until it ends; Cancel deletes it. An unrealizable task
// shows its cause, marks its core sentences in the editor, tells the environment's play and lists the
// repairs (`mnemo explain --fix`'s, each checked by the server): "Add" puts one into the editor as an
// undoable edit and synthesizes again.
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
    const request = this.request();
    this.synthesizedText = request.text;
    try {
      job = (await api.synthesize(request)).job;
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
      ${repairsHtml(res.repair)}
      ${res.play?.length ? `<p>the environment's play:</p><ol data-testid="synth-play">${res.play.map((s) => `<li>${esc(s)}</li>`).join('')}</ol>` : ''}`;
    box.querySelectorAll('button[data-repair]').forEach((b) => {
      b.onclick = () => this.addRepair(res.repair.repairs[Number(b.dataset.repair)]);
    });
    this.status('unrealizable');
  }

  addRepair(repair) {
    if (this.editor.text() !== this.synthesizedText) {
      this.status('the task changed since this synthesis: synthesize again for its repairs');
      return;
    }
    this.editor.replaceText(repair.text);
    this.start();
  }
}

function repairsHtml(repair) {
  if (!repair?.attempted) return '';
  const items = repair.repairs.map((r, k) => {
    const what = r.kind === 'assumption' ? 'assume of the environment' : 'weaken your goals: leave out';
    const lines = r.sentences.map((s) => `<code>line ${s.line}: ${esc(s.text)}</code>`).join('<br>');
    const checked = `checked: realizable, ${r.checked.already_not_well_separated ? 'not well separated before (the added sentences not to blame)' : 'well separated'}${r.kind === 'assumption' ? ', each assumption needed' : ''}`;
    return `<li data-testid="synth-repair">${what}<br>${lines}<br><span class="muted">${esc(checked)}</span>
      <button data-repair="${k}" data-testid="synth-repair-add">${r.kind === 'assumption' ? 'Add' : 'Leave out'}</button></li>`;
  }).join('');
  const none = repair.assumptions_cannot_help
    ? 'no assumption about the environment can make this possible: the robot\'s own sentences conflict (the core above)'
    : 'no assumption about the environment was found that makes this possible';
  return `<p>repairs${repair.repairs.length ? ', best first' : ''}:</p>
    ${repair.repairs.length && repair.repairs[0].kind === 'assumption' ? '' : `<p data-testid="synth-no-assumption">${esc(none)}</p>`}
    <ol data-testid="synth-repairs">${items}</ol>`;
}
