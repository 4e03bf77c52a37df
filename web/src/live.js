// The live run: POST /api/runs, answered at once with the run "synthesizing", then the WebSocket
// /api/runs/ID/live, whose status says when it runs (with its columns and sensors) or failed (with
// the error). Steps are queued as they arrive
// and drawn once a frame (the server batches when fast), so a run at x50 does not redraw 1000 times a
// second. Sensors are buttons: a click is a pulse of the set length, or, with the sensor's switch on,
// toggles it. Memory events are lettered A, B, ... on the map and the timeline. With a robot picked
// (a ROBOT.json of the folder) the run is the robot's: its sensors (the buttons are disabled), real
// time (no speed, no single step), and the status line says what the robot is waited for or held by.
// A robot moves only once the user has confirmed it, its name and transport shown.
import { api } from './api.js';
import { Timeline } from './timeline.js';

const $ = (id) => document.getElementById(id);

export class LiveRun {
  constructor({ map, request, status, metrics }) {
    this.map = map;
    this.request = request;   // () => the compile request of the task being edited
    this.status = status;
    this.metrics = metrics;
    this.timeline = new Timeline($('timeline'));
    this.id = null;
    this.ws = null;
    this.queue = [];
    this.log = [];
    this.letterCount = 0;
    this.paused = false;
    this.restarting = false;
    $('btn-run').onclick = () => this.start();
    $('btn-stop').onclick = () => this.stop();
    $('btn-pause').onclick = () => this.send({ type: this.paused ? 'resume' : 'pause' });
    $('btn-step').onclick = () => this.send({ type: 'step' });
    $('btn-restart').onclick = () => this.restart({ type: 'restart' });
    $('speed').onchange = () => this.send({ type: 'speed', value: this.speed() });
    // A robot's sensors are its own: no scenario plays them.
    $('robot').onchange = () => { $('scenario').disabled = !!$('robot').value; };
    $('stay-there').addEventListener('change', () => {
      if (this.ws) this.restart({ type: 'stay_there', value: $('stay-there').checked });
    });
  }

  speed() { return Math.min(50, Math.max(1, Math.round(Number($('speed').value) || 1))); }
  pulseSeconds() { return Math.max(0.05, Number($('pulse-seconds').value) || 0.2); }

  send(msg) {
    if (this.ws?.readyState === WebSocket.OPEN) this.ws.send(JSON.stringify(msg));
  }

  // The server restarts the run from time 0 and then sends a status (it answers every command with
  // one, in order with the steps): the old run's steps still on the way are dropped until then.
  restart(msg) {
    this.restarting = true;
    this.resetDrawing();
    this.send(msg);
  }

  // `synthesizing`: only Stop (which kills the synthesis).
  setRunning(on, synthesizing = false) {
    for (const id of ['btn-stop', 'btn-pause', 'btn-step', 'btn-restart']) $(id).disabled = !on;
    $('btn-run').disabled = on || synthesizing;
    if (synthesizing) $('btn-stop').disabled = false;
    if (on && this.robot) $('btn-step').disabled = true;  // a real robot runs in real time
  }

  resetDrawing() {
    this.queue = [];
    this.log.length = 0;
    this.letterCount = 0;
    this.map.clearRun();
    this.timeline.reset(this.columns ?? []);
    $('run-events').replaceChildren();
  }

  async start() {
    await this.stop();
    const scenario = $('scenario').value;
    const robot = $('robot').value;
    let res;
    try {
      res = await this.launch({ ...this.request(), pulse_seconds: this.pulseSeconds(),
                                ...(robot ? { robot, speed: 1 } : { speed: this.speed(), ...(scenario ? { scenario } : {}) }) });
    } catch (e) {
      this.id = null;
      this.setRunning(false);
      this.status(`run: ${e.message}`, 'error');
      $('run-state').textContent = 'not started';
      return;
    }
    if (!res) return;  // not confirmed
    this.robot = res.robot ?? null;
    $('speed').disabled = !!this.robot;
    this.restarting = false;
    this.begun = false;
    this.columns = [];
    this.resetDrawing();
    $('sensor-buttons').replaceChildren();
    $('downloads').replaceChildren();
    this.setRunning(false, true);
    $('run-state').textContent = 'synthesizing…';
    $('run-state').dataset.state = 'synthesizing';
    this.status(`run ${this.id}: synthesizing…`);
    const ws = new WebSocket(api.liveUrl(this.id));
    this.ws = ws;
    ws.onmessage = (m) => this.receive(JSON.parse(m.data));
    ws.onclose = () => { if (this.ws === ws) { this.ws = null; this.setRunning(false); } };
  }

  // The run's description, once it runs (the first status that says "running" carries it).
  begin(run) {
    this.begun = true;
    this.columns = run.columns ?? [];
    this.resetDrawing();
    this.sensorButtons(run.sensors ?? [], !!this.robot);
    this.downloads();
    Object.assign(this.metrics.live, { messages: 0, steps: 0, frames: 0, started: performance.now() });
    this.setRunning(true);
    // A large task runs on the symbolic controller: say so, with the server's reason.
    const on = this.robot ? ` on the robot ${this.robot}` : '';
    this.status(run.controller === 'symbolic' ? `run ${this.id} started${on} on the symbolic controller${run.note ? ` (${run.note})` : ''}`
                                              : `run ${this.id} started${on}`);
    this.frame();
  }

  // POST /api/runs, asking the user first for a robot (the server wants `confirm_robot`). null: the
  // user said no.
  async launch(body) {
    let res;
    try {
      res = await api.startRun(body);
    } catch (e) {
      const robot = e.error?.confirm;
      if (e.status !== 428 || !robot) throw e;
      const where = robot.address ? `, ${robot.address}` : '';
      if (!window.confirm(`Start the robot ${robot.name} (${robot.transport}${where})? It will move as the controller says.`)) {
        this.status('run: not started (the robot was not confirmed)');
        return null;
      }
      res = await api.startRun({ ...body, confirm_robot: robot.file });
    }
    this.id = res.run;
    return res;
  }

  async stop() {
    const id = this.id, ws = this.ws;
    this.ws = null;
    this.id = null;
    ws?.close();
    this.setRunning(false);
    $('speed').disabled = false;
    if (id) { try { await api.stopRun(id); } catch { /* it may have ended already */ } }
  }

  receive(msg) {
    this.metrics.live.messages++;
    if (msg.type === 'step') {
      if (!this.restarting) this.queue.push(msg);
    } else if (msg.type === 'error') {
      this.restarting = false;
      this.status(`run: ${msg.message}`, 'error');
      $('run-state').textContent = `error: ${msg.message}`;
    } else if (msg.type === 'status' && msg.state === 'synthesizing') {
      $('run-state').textContent = 'synthesizing…';
      $('run-state').dataset.state = 'synthesizing';
    } else if (msg.type === 'status' && msg.state === 'failed') {
      // What the request would have answered: an unrealizable task, a start with no state, ...
      const message = msg.error?.message ?? 'the run failed';
      this.status(`run: ${message}`, 'error');
      $('run-state').textContent = `failed: ${message}`;
      $('run-state').dataset.state = 'failed';
      this.setRunning(false);
      $('btn-stop').disabled = true;
    } else if (msg.type === 'status') {
      if (!this.begun && msg.run) this.begin(msg.run);
      this.restarting = false;
      this.paused = !!msg.paused;
      $('btn-pause').textContent = this.paused ? 'Resume' : 'Pause';
      const state = !msg.running ? 'stopped' : msg.waiting ? 'waiting' : msg.holding ? 'holding' : msg.paused ? 'paused' : 'running';
      const what = { stopped: 'stopped', paused: 'paused', running: msg.robot ? 'running' : `running x${msg.speed}`,
                     waiting: `waiting for the robot: ${msg.waiting}`, holding: `holding: ${msg.holding}` }[state];
      $('run-state').textContent = msg.robot ? `robot ${msg.robot} · ${what}` : what;
      $('run-state').dataset.state = state;
    } else if (msg.type === 'events') {  // a robot's holds and log lines, between steps
      this.events(msg.t, msg.events ?? [], null);
    } else if (msg.type === 'end') {
      $('run-state').textContent = `${this.robot ? `robot ${this.robot} · ` : ''}ended: ${msg.reason}`;
      $('run-state').dataset.state = 'ended';
    }
  }

  frame() {
    if (!this.id) return;
    if (this.queue.length) {
      const steps = this.queue;
      this.queue = [];
      for (const s of steps) this.draw(s);
      this.show(steps[steps.length - 1]);
      this.metrics.live.frames++;
      this.metrics.live.steps += steps.length;
      this.metrics.live.last = performance.now();
    }
    requestAnimationFrame(() => this.frame());
  }

  draw(s) {
    this.log.push({ t: s.t, region: s.region, in: s.in, target: s.target, state: s.state, goal: s.goal, props: s.props,
                    events: s.events ?? [] });
    if (typeof s.x === 'number') this.map.moveRobot(s.x, s.y);
    this.timeline.step(s.t, s.props ?? {});
    this.events(s.t, s.events ?? [], s);
    for (const b of document.querySelectorAll('#sensor-buttons button[data-sensor]')) {
      b.classList.toggle('on', !!s.props?.[b.dataset.sensor]);
    }
  }

  // Lists the events (newest first); memory events of a step are lettered on the map and the timeline.
  events(t, events, s) {
    for (const e of events) {
      const li = document.createElement('div');
      li.className = `event ${e.kind}`;
      li.dataset.testid = 'run-event';
      let tag = '';
      if (e.kind === 'memory' && s) {
        tag = String.fromCharCode(65 + (this.letterCount++ % 26));
        this.map.letter(s.x, s.y, tag, `${e.name} = ${e.value} at ${s.t.toFixed(2)} s: ${e.text ?? ''}`);
        this.timeline.letter(s.t, e.name, tag, e.text ?? e.name);
      }
      li.textContent = `${(t ?? 0).toFixed(2)} s ${tag ? tag + ' ' : ''}${e.text ?? `${e.kind}: ${e.name} = ${e.value}`}`;
      $('run-events').prepend(li);
    }
  }

  show(s) {
    const box = $('live-state');
    box.dataset.region = s.region ?? '';
    box.dataset.target = s.target ?? '';
    box.dataset.waiting = s.waiting ?? '';
    // The controller stands still for the environment (an eager controller only where it must).
    const doing = s.waiting ? s.waiting : `in ${s.region} · going to ${s.target ?? '-'}`;
    box.textContent = `t ${s.t.toFixed(2)} s · ${doing} · state ${s.state} · goal ${s.goal}`;
  }

  // With a robot the sensors are its topics: the buttons only show them.
  sensorButtons(sensors, robot) {
    const box = $('sensor-buttons');
    box.replaceChildren();
    for (const name of sensors) {
      const row = document.createElement('div');
      row.className = 'sensor';
      const b = document.createElement('button');
      b.textContent = name;
      b.dataset.sensor = name;
      b.dataset.testid = `sensor-${name}`;
      const sw = document.createElement('input');
      sw.type = 'checkbox';
      sw.dataset.testid = `sensor-switch-${name}`;
      sw.title = 'switch: a click toggles the sensor instead of a pulse';
      b.disabled = sw.disabled = robot;
      if (robot) b.title = 'read from the robot (its ROBOT.json), not played by the page';
      b.onclick = () => {
        if (sw.checked) this.send({ type: 'set', sensor: name, value: !b.classList.contains('on') });
        else this.send({ type: 'pulse', sensor: name, seconds: this.pulseSeconds() });
      };
      const label = document.createElement('label');
      label.append(sw, ' switch');
      row.append(b, label);
      box.appendChild(row);
    }
  }

  downloads() {
    const box = $('downloads');
    box.replaceChildren();
    for (const name of ['trace.jsonl', 'summary.json', 'map.svg', 'timeline.svg']) {
      const a = document.createElement('a');
      a.href = api.runFileUrl(this.id, name);
      a.download = name;
      a.textContent = name;
      a.dataset.testid = `download-${name}`;
      box.appendChild(a);
    }
  }
}
