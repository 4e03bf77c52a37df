// What `mnemo compile --explain` says of the sentence under the cursor: its form (Table I type), its
// formulas, the memory propositions it made and what each remembers, its stay-there conditions.
const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c]));

export function renderSentence(box, sentence) {
  if (!sentence) {
    box.innerHTML = '<p class="muted">No compiled sentence on this line.</p>';
    box.dataset.line = '';
    return;
  }
  box.dataset.line = sentence.line;
  const formulas = (sentence.formulas ?? []).map((f) =>
    `<tr data-testid="formula"><th>${esc(f.part)}</th><td><code>${esc(f.ltl)}</code></td></tr>`).join('');
  const memory = (sentence.memory ?? []).map((m) =>
    `<tr data-testid="memory"><th><code>${esc(m.name)}</code></th><td>${esc(m.remembers)}</td></tr>`).join('');
  const stay = (sentence.stay_there ?? []).map((s) => `<tr data-testid="stay-there-condition"><td colspan="2"><code>${esc(s)}</code></td></tr>`).join('');
  box.innerHTML = `<p><b>line ${sentence.line}</b>: ${esc(sentence.text)}</p>
    <p data-testid="sentence-form">form: <b>${esc(sentence.form ?? '')}</b></p>
    <table>
      ${formulas}
      ${memory ? `<tr><th colspan="2">memory propositions</th></tr>${memory}` : ''}
      ${stay ? `<tr><th colspan="2">stay there</th></tr>${stay}` : ''}
    </table>`;
}
