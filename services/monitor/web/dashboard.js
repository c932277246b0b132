// The monitor's dashboard: one EventSource (/events) for the figures, and /camera.jpg for
// the view only when asked for (the "show" box, or ?camera=1; at 1-10 fps, 2 by default).
// Everything is drawn by hand on canvases: no library, nothing from outside the monitor.
//
// A page open beside a real-time pipeline takes CPU from it, so it draws as little as it
// can: events mark what changed and one animation frame draws it (none while the tab is
// hidden); rows, cells and canvases are kept and touched only when their figures
// change; a hidden tab closes its event stream and stops the camera, and a visible one
// opens it again (a snapshot brings it up to date).
'use strict';

const HISTORY = 300;  // report periods kept, as the monitor does
const STAGES = [
  ['exposure_to_frame', 'camera', 'exposure → frame published'],
  ['frame_to_features', 'tracker', 'frame → features'],
  ['features_to_command', 'servo', 'features → command'],
  ['command_to_applied', 'command', 'command → applied'],
  ['end_to_end', 'end to end', 'exposure → command applied'],
];

const view = {
  topics: [], history: [], report: null, live: null, lastReportAt: 0,
  reports: 0, lives: 0, firstUptime: null, cameraLoads: 0, cameraTimes: [],
  historyVersion: 0, historyDrawn: -1,
};

function $(id) { return document.getElementById(id); }
function fmt(x, digits) {
  if (x === null || x === undefined || Number.isNaN(x)) return '–';
  return Number(x).toFixed(digits === undefined ? 1 : digits);
}
function fmtUs(us) {
  if (!us) return '–';
  return us >= 1000 ? fmt(us / 1000, 2) + ' ms' : fmt(us, us < 100 ? 1 : 0) + ' µs';
}
function fmtDuration(s) {
  const h = Math.floor(s / 3600), m = Math.floor((s % 3600) / 60), sec = Math.floor(s % 60);
  return (h ? h + 'h ' : '') + (h || m ? m + 'm ' : '') + sec + 's';
}
function cell(tr, text, cls) {
  const td = document.createElement('td');
  td.textContent = text;
  if (cls) td.className = cls;
  tr.appendChild(td);
  return td;
}
// Writes to the DOM only what differs: an unchanged cell costs no style or layout.
function setCell(td, text, cls) {
  if (td.textContent !== text) td.textContent = text;
  const c = cls || '';
  if (td.className !== c) td.className = c;
}
function setText(id, text) {
  const el = $(id);
  if (el.textContent !== text) el.textContent = text;
}
// Replaces a table's rows only when what they show changed.
const shown = new Map();
function replaceIfChanged(id, data, makeRows) {
  const key = JSON.stringify(data);
  if (shown.get(id) === key) return;
  shown.set(id, key);
  $(id).replaceChildren(...makeRows());
}
function badge(text) {
  const span = document.createElement('span');
  span.className = 'badge ' + text;
  span.textContent = text;
  return span;
}

// A canvas sized to its CSS box at the device's pixel ratio.
function context2d(canvas) {
  const ratio = window.devicePixelRatio || 1;
  const w = canvas.clientWidth || 260, h = canvas.clientHeight || 34;
  if (canvas.width !== Math.round(w * ratio) || canvas.height !== Math.round(h * ratio)) {
    canvas.width = Math.round(w * ratio);
    canvas.height = Math.round(h * ratio);
  }
  const ctx = canvas.getContext('2d');
  ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
  ctx.clearRect(0, 0, w, h);
  return { ctx, w, h };
}

function sparkline(canvas, values, color, asBars) {
  const { ctx, w, h } = context2d(canvas);
  ctx.fillStyle = '#111820';
  ctx.fillRect(0, 0, w, h);
  if (values.length === 0) return;
  const max = Math.max(1e-9, ...values);
  const step = w / Math.max(1, HISTORY - 1);
  const x0 = w - (values.length - 1) * step;
  ctx.strokeStyle = color;
  ctx.fillStyle = color;
  if (asBars) {
    values.forEach((v, i) => {
      if (v <= 0) return;
      const bh = Math.max(2, (v / max) * (h - 4));
      ctx.fillRect(x0 + i * step - 1, h - bh, Math.max(1.5, step), bh);
    });
  } else {
    ctx.lineWidth = 1.4;
    ctx.beginPath();
    values.forEach((v, i) => {
      const y = h - 2 - (v / max) * (h - 6);
      if (i === 0) ctx.moveTo(x0, y); else ctx.lineTo(x0 + i * step, y);
    });
    ctx.stroke();
  }
  ctx.fillStyle = '#7d8b99';
  ctx.font = '10px sans-serif';
  ctx.fillText(asBars ? 'max ' + max.toFixed(0) : fmt(max, 0) + ' Hz', 3, 11);
}

function histogram(canvas, buckets, bounds, what) {
  const { ctx, w, h } = context2d(canvas);
  ctx.fillStyle = '#111820';
  ctx.fillRect(0, 0, w, h);
  const n = buckets.length;
  const total = buckets.reduce((a, b) => a + b, 0);
  const max = Math.max(1, ...buckets);
  const bw = (w - 8) / n;
  const base = h - 16;
  for (let i = 0; i < n; ++i) {
    const bh = buckets[i] ? Math.max(2, (buckets[i] / max) * (base - 12)) : 0;
    ctx.fillStyle = i >= 6 ? '#d29922' : '#58a6ff';  // above 1 ms: the slow end
    if (i >= 9) ctx.fillStyle = '#f85149';
    ctx.fillRect(4 + i * bw + 1, base - bh, bw - 2, bh);
  }
  ctx.fillStyle = '#7d8b99';
  ctx.font = '9px sans-serif';
  ctx.textAlign = 'center';
  for (let i = 0; i < n; ++i) {
    const b = i < bounds.length ? bounds[i] : null;
    const label = b === null ? '∞' : b >= 1000 ? b / 1000 + 'm' : String(b);
    ctx.fillText(label, 4 + (i + 0.5) * bw, h - 4);
  }
  ctx.textAlign = 'left';
  ctx.fillText(total === 0 ? 'no samples yet' : what, 8, 12);
}

function buildStages() {
  const grid = $('stages');
  for (const [key, title, what] of STAGES) {
    const div = document.createElement('div');
    div.className = 'stage';
    div.innerHTML = '<h3>' + title + ' <span class="dim">' + what + '</span></h3>' +
      '<div class="figures" id="fig-' + key + '">–</div><canvas id="hist-' + key + '"></canvas>';
    grid.appendChild(div);
  }
}

// One row per topic, made once (again only when the topics change), its cells updated.
const topicRows = { names: '', rows: [] };
function topicRowsFor(topics) {
  const names = topics.map(t => t.topic).join(',');
  if (names === topicRows.names) return topicRows.rows;
  topicRows.names = names;
  topicRows.rows = topics.map(t => {
    const tr = document.createElement('tr');
    const cells = [t.topic, '', '', '', '', '', ''].map(text => cell(tr, text));
    const rate = document.createElement('canvas');
    rate.className = 'spark';
    const miss = document.createElement('canvas');
    miss.className = 'spark';
    tr.appendChild(document.createElement('td')).appendChild(rate);
    tr.appendChild(document.createElement('td')).appendChild(miss);
    return { tr, cells, rate, miss };
  });
  $('topics').replaceChildren(...topicRows.rows.map(r => r.tr));
  return topicRows.rows;
}

function renderTopics() {
  const report = view.report;
  if (!report) return;
  const rows = topicRowsFor(report.topics);
  let missedNow = 0;
  report.topics.forEach((t, i) => {
    const c = rows[i].cells;
    setCell(c[1], fmt(t.rate_hz, 1), 'num');
    setCell(c[2], t.deadline_ms ? fmt(t.deadline_ms, 1) + ' ms' : 'none', 'num');
    setCell(c[3], String(t.missed), 'num' + (t.missed > 0 ? ' bad' : ''));
    setCell(c[4], String(t.missed_total), 'num' + (t.missed_total > 0 ? ' warn' : ''));
    setCell(c[5], String(t.gap_missed), 'num');
    setCell(c[6], String(t.alive_writers), 'num' + (t.alive_writers === 0 ? ' warn' : ''));
    missedNow += t.missed;
  });
  // The sparklines move once per report period: drawn then, not on a resize-free redraw.
  if (view.historyDrawn !== view.historyVersion) {
    view.historyDrawn = view.historyVersion;
    rows.forEach(({ rate, miss }, i) => {
      sparkline(rate, view.history.map(p => p.rate_hz[i] || 0), '#58a6ff', false);
      sparkline(miss, view.history.map(p => p.missed[i] || 0), '#f85149', true);
    });
  }
  setText('misses-now', String(missedNow));
  const span = view.history.length ? view.history[view.history.length - 1].uptime_s - view.history[0].uptime_s : 0;
  setText('history-span', 'rate and deadline misses · last ' + fmtDuration(span));
}

const stageShown = new Map();  // stage -> what its figures and histogram show now
function renderStages(force) {
  const report = view.report;
  for (const [key] of STAGES) {
    const s = report.stages.find(x => x.stage === key);
    if (!s) continue;
    const quiet = s.count === 0 && s.total_count > 0;  // a quiet period: the whole run
    const html = quiet
      ? 'none this period · since start n <b>' + s.total_count + '</b> · p99 <b>' +
        fmtUs(s.total_p99_us) + '</b>'
      : 'n <b>' + s.count + '</b> · p50 <b>' + fmtUs(s.p50_us) + '</b> · p99 <b>' +
        fmtUs(s.p99_us) + '</b> · max <b>' + fmtUs(s.max_us) + '</b>';
    const buckets = quiet ? s.total_buckets : s.buckets;
    const state = html + '|' + buckets.join(',');
    if (!force && stageShown.get(key) === state) continue;
    stageShown.set(key, state);
    $('fig-' + key).innerHTML = html;
    histogram($('hist-' + key), buckets, report.bounds_us, quiet ? 'since start' : 'last period');
  }
}

// The monitor's latest misses one by one, newest first, in their trial's time.
function renderMisses() {
  const m = view.report.misses;
  if (!m) return;
  setText('timer-floor', fmt(m.timer_floor_us, 0));
  setText('misses-real', String(view.report.misses_beyond_timer_floor));
  setText('misses-cell', String(view.report.misses_cell));
  const when = e => {
    if (e.in_trial) return 'trial ' + e.trial_id + ' +' + fmt(e.since_trial_start_ms, 1) + ' ms';
    if (e.since_trial_stop_ms >= 0) return 'after trial ' + e.trial_id + ' stop +' + fmt(e.since_trial_stop_ms, 1) + ' ms';
    return e.trial_id ? 'trial ' + e.trial_id + ' starting' : 'before any trial';
  };
  replaceIfChanged('miss-events', m.recent, () => m.recent.slice().reverse().map(e => {
    const tr = document.createElement('tr');
    cell(tr, when(e));
    cell(tr, e.topic);
    cell(tr, e.reader);
    cell(tr, e.cause.replace(/_/g, ' '), 'cause');
    cell(tr, fmt(e.gap_ms, 2), 'num');
    cell(tr, fmt(e.excess_us, 0), 'num' + (e.within_timer_floor ? '' : ' warn'));
    return tr;
  }));
}

function renderReaders() {
  const readers = view.report.readers.slice().sort((a, b) => b.missed - a.missed);
  replaceIfChanged('readers', readers, () => readers.map(r => {
    const tr = document.createElement('tr');
    cell(tr, r.topic);
    cell(tr, r.reader);
    cell(tr, String(r.missed), 'num' + (r.missed > 0 ? ' warn' : ''));
    const causes = Object.entries(r.causes || {}).filter(([, n]) => n > 0)
      .map(([c, n]) => c.replace(/_/g, ' ') + ' ' + n);
    cell(tr, causes.length ? causes.join(' · ') : '–', 'cause');
    return tr;
  }));
  renderMisses();
  // age_s moves every report: rounded as shown, so a row changes when what it shows does.
  const nodeData = view.report.nodes.map(n => [n.node, fmt(n.age_s, 1), n.loop_iterations,
    n.loop_overruns, fmt(n.lateness_p99_us, 0), fmt(n.lateness_max_us, 0)]);
  replaceIfChanged('nodes', nodeData, () => view.report.nodes.map(n => {
    const tr = document.createElement('tr');
    cell(tr, n.node);
    cell(tr, fmt(n.age_s, 1), 'num' + (n.age_s > 3 ? ' bad' : ''));
    cell(tr, String(n.loop_iterations), 'num');
    cell(tr, String(n.loop_overruns), 'num' + (n.loop_overruns > 0 ? ' warn' : ''));
    cell(tr, n.loop_iterations ? fmt(n.lateness_p99_us, 0) : '–', 'num');
    cell(tr, n.loop_iterations ? fmt(n.lateness_max_us, 0) : '–', 'num');
    return tr;
  }));
}

function renderReport() {
  const r = view.report;
  if (!r) return;
  $('selfcheck').dataset.pageMs = String(Math.round(performance.now()));
  setText('uptime', fmtDuration(r.uptime_s));
  setText('time-base', r.time_base);
  renderTopics();
  renderStages(false);
  renderReaders();
  const check = $('selfcheck');
  if (view.firstUptime === null) view.firstUptime = r.uptime_s;
  check.dataset.reports = String(view.reports);
  check.dataset.firstUptime = String(view.firstUptime);
  check.dataset.lastUptime = String(r.uptime_s);
  check.dataset.samples = r.topics.map(t => t.topic + '=' + t.samples).join(',');
  setText('selfcheck-text', view.reports + ' reports, ' + view.lives + ' live updates');
}

function renderLive() {
  const live = view.live;
  if (!live) return;
  const s = live.servo;
  if (s.samples > 0) {
    setText('grasp', s.grasp);
    if ($('grasp').dataset.grasp !== s.grasp) $('grasp').dataset.grasp = s.grasp;
    setText('strategy', s.strategy);
    setText('phase', String(s.phase));
    setText('contact', s.contact);
    setText('gain', fmt(s.gain, 3));
    setText('error', fmt(s.error_u, 1) + ', ' + fmt(s.error_v, 1) + ' px');
    setText('grip', fmt(s.grip_force, 3) + ' N');
    setText('sigma', fmt(s.min_singular_value, 4));
    setText('stale', s.stale_features + ' / ' + s.saturated);
    setText('servo-trial', String(s.trial_id));
    setText('reason', s.reason || '–');
    setText('servo-age', 'updated ' + fmt(s.age_s, 1) + ' s ago');
  }
  if (live.trials.length) replaceIfChanged('trials', live.trials, () => live.trials.map(t => {
    const tr = document.createElement('tr');
    tr.title = 'trial ' + t.trial_id + ', seed ' + t.seed;
    cell(tr, String(t.trial_id), 'id');
    tr.appendChild(document.createElement('td')).appendChild(badge(t.outcome));
    cell(tr, fmt(t.outcome_time >= 0 ? t.outcome_time : t.sim_time, 2) + ' s', 'num');
    cell(tr, fmtDuration(t.ended_s >= 0 ? t.ended_s : t.started_s), 'num');
    return tr;
  }));
  const outcomes = Object.entries(live.outcomes).filter(([, n]) => n > 0);
  replaceIfChanged('tally', outcomes, () => outcomes.map(([k, n]) => {
    const b = badge(k);
    b.textContent = k + ' ' + n;
    return b;
  }));
  $('selfcheck').dataset.live = String(view.lives);
}

// Events only mark what changed; one animation frame draws it (rAF does not run in a
// hidden tab, and the timer is the fallback for a browser that throttles it).
const dirty = { report: false, live: false, frame: false };
function schedule(what) {
  dirty[what] = true;
  if (dirty.frame) return;
  dirty.frame = true;
  requestAnimationFrame(draw);
  setTimeout(draw, 1000);
}
function draw() {
  if (!dirty.frame) return;
  dirty.frame = false;
  if (dirty.report) { dirty.report = false; renderReport(); }
  if (dirty.live) { dirty.live = false; renderLive(); }
}

function onSnapshot(data) {
  view.topics = data.topics;
  view.history = data.history.slice(-HISTORY);
  ++view.historyVersion;
  if (data.report && data.report.topics) {
    view.report = data.report;
    ++view.reports;
    view.lastReportAt = Date.now();
  }
  view.live = data.live;
  schedule('report');
  schedule('live');
}

function onReport(data) {
  if (data.point) {
    if (JSON.stringify(data.topics) !== JSON.stringify(view.topics)) view.history = [];
    view.topics = data.topics;
    view.history.push(data.point);
    if (view.history.length > HISTORY) view.history.shift();
    ++view.historyVersion;
  }
  view.report = data.report;
  ++view.reports;
  view.lastReportAt = Date.now();
  schedule('report');
}

let source = null;
function connect() {
  if (source) return;
  source = new EventSource('/events');
  const conn = $('conn');
  source.addEventListener('open', () => { conn.dataset.state = 'live'; conn.textContent = 'live'; });
  source.addEventListener('error', () => { conn.dataset.state = 'down'; conn.textContent = 'reconnecting'; });
  source.addEventListener('snapshot', e => onSnapshot(JSON.parse(e.data)));
  source.addEventListener('report', e => onReport(JSON.parse(e.data)));
  source.addEventListener('live', e => { view.live = JSON.parse(e.data); ++view.lives; schedule('live'); });
}
function disconnect() {
  if (!source) return;
  source.close();
  source = null;
  $('conn').dataset.state = 'paused';
  $('conn').textContent = 'paused (tab hidden)';
}

function ageTicker() {
  setInterval(() => {
    if (document.hidden) return;
    $('selfcheck').dataset.pageMs = String(Math.round(performance.now()));
    if (!view.lastReportAt) return;
    const age = (Date.now() - view.lastReportAt) / 1000;
    setText('report-age', fmt(age, 1) + ' s ago');
    const conn = $('conn');
    if (age > 3 && conn.dataset.state === 'live') { conn.dataset.state = 'stale'; conn.textContent = 'stale'; }
    if (age <= 3 && conn.dataset.state === 'stale') { conn.dataset.state = 'live'; conn.textContent = 'live'; }
  }, 1000);
}

document.addEventListener('visibilitychange', () => {
  if (document.hidden) {
    disconnect();
  } else {
    connect();
    wakeCamera();
  }
});

buildStages();
cameraSettings();
if (!document.hidden) connect();
camera();
ageTicker();
window.addEventListener('resize', () => {
  if (!view.report) return;
  ++view.historyVersion;  // canvases resize: draw them all again
  renderReport();
  renderStages(true);
});
