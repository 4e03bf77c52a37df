// The studio's HTTP API (docs/studio-api.md): one function a call, errors thrown as ApiError with the
// server's message and located diagnostics.

export class ApiError extends Error {
  constructor(status, message, diagnostics = [], error = {}) {
    super(message);
    this.status = status;
    this.diagnostics = diagnostics;
    this.error = error;  // the whole error object (a robot's run: `confirm`, what to ask the user)
  }
}

async function call(method, url, body) {
  const init = { method, headers: {} };
  if (body !== undefined) {
    init.headers['Content-Type'] = 'application/json';
    init.body = JSON.stringify(body);
  }
  const res = await fetch(url, init);
  let data = null;
  try { data = await res.json(); } catch { /* an empty or non-JSON body */ }
  if (!res.ok) {
    const e = data?.error ?? {};
    throw new ApiError(res.status, e.message ?? `${method} ${url}: HTTP ${res.status}`, e.diagnostics ?? [], e);
  }
  return data;
}

const q = (p) => encodeURIComponent(p);

export const api = {
  files: () => call('GET', '/api/files'),
  readFile: (path) => call('GET', `/api/file?path=${q(path)}`),
  writeFile: (path, text, create = false) => call('PUT', '/api/file', { path, text, create }),
  compile: (req) => call('POST', '/api/compile', req),
  regions: (path) => call('GET', `/api/regions?path=${q(path)}`),
  writeRegions: (path, regions) => call('PUT', '/api/regions', { path, regions }),
  synthesize: (req) => call('POST', '/api/synthesize', req),
  job: (id) => call('GET', `/api/jobs/${q(id)}`),
  cancelJob: (id) => call('DELETE', `/api/jobs/${q(id)}`),
  startRun: (req) => call('POST', '/api/runs', req),
  stopRun: (id) => call('DELETE', `/api/runs/${q(id)}`),
  runFileUrl: (id, name) => `/api/runs/${q(id)}/${name}`,
  liveUrl: (id) => `${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}/api/runs/${q(id)}/live`,
};

// `dir/a.spec` + `b.regions` -> `dir/b.regions`: a spec names its region file relative to itself.
export function besideFile(specPath, relative) {
  const dir = specPath.includes('/') ? specPath.slice(0, specPath.lastIndexOf('/') + 1) : '';
  const parts = (dir + relative).split('/');
  const out = [];
  for (const p of parts) {
    if (p === '..') out.pop(); else if (p !== '.' && p !== '') out.push(p);
  }
  return out.join('/');
}
