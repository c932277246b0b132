// The monitor's dashboard: one EventSource (/events) for the figures, /camera.jpg polled
// at most 10 times a second for the view. Everything is drawn by hand on canvases: no
// library, nothing from outside the monitor.
'use strict';

const HISTORY = 300;  // report periods kept, as the monitor does
const CAMERA_PERIOD_MS = 100;  // <= 10 fps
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

function renderTopics() {
  const body = $('topics');
  const report = view.report;
  if (!report) return;
  const rows = [];
  let missedNow = 0;
  report.topics.forEach((t, i) => {
    const tr = document.createElement('tr');
    cell(tr, t.topic);
    cell(tr, fmt(t.rate_hz, 1), 'num');
    cell(tr, t.deadline_ms ? fmt(t.deadline_ms, 1) + ' ms' : 'none', 'num');
    cell(tr, String(t.missed), 'num' + (t.missed > 0 ? ' bad' : ''));
    cell(tr, String(t.missed_total), 'num' + (t.missed_total > 0 ? ' warn' : ''));
    cell(tr, String(t.gap_missed), 'num');
    cell(tr, String(t.alive_writers), 'num' + (t.alive_writers === 0 ? ' warn' : ''));
    missedNow += t.missed;
    const rate = document.createElement('canvas');
    rate.className = 'spark';
    const miss = document.createElement('canvas');
    miss.className = 'spark';
    tr.appendChild(document.createElement('td')).appendChild(rate);
    tr.appendChild(document.createElement('td')).appendChild(miss);
    rows.push([tr, rate, miss, i]);
  });
  body.replaceChildren(...rows.map(r => r[0]));
  for (const [, rate, miss, i] of rows) {
    sparkline(rate, view.history.map(p => p.rate_hz[i] || 0), '#58a6ff', false);
    sparkline(miss, view.history.map(p => p.missed[i] || 0), '#f85149', true);
  }
  $('misses-now').textContent = String(missedNow);
  const span = view.history.length ? view.history[view.history.length - 1].uptime_s - view.history[0].uptime_s : 0;
  $('history-span').textContent = 'rate and deadline misses · last ' + fmtDuration(span);
}

function renderStages() {
  const report = view.report;
  for (const [key] of STAGES) {
    const s = report.stages.find(x => x.stage === key);
    if (!s) continue;
    if (s.count === 0 && s.total_count > 0) {  // a quiet period: show the whole run
      $('fig-' + key).innerHTML = 'none this period · since start n <b>' + s.total_count +
        '</b> · p99 <b>' + fmtUs(s.total_p99_us) + '</b>';
      histogram($('hist-' + key), s.total_buckets, report.bounds_us, 'since start');
      continue;
    }
    $('fig-' + key).innerHTML = 'n <b>' + s.count + '</b> · p50 <b>' + fmtUs(s.p50_us) +
      '</b> · p99 <b>' + fmtUs(s.p99_us) + '</b> · max <b>' + fmtUs(s.max_us) + '</b>';
    histogram($('hist-' + key), s.buckets, report.bounds_us, 'last period');
  }
}

// The monitor's latest misses one by one, newest first, in their trial's time.
function renderMisses() {
  const m = view.report.misses;
  if (!m) return;
  $('timer-floor').textContent = fmt(m.timer_floor_us, 0);
  $('misses-real').textContent = String(view.report.misses_beyond_timer_floor);
  const when = e => {
    if (e.in_trial) return 'trial ' + e.trial_id + ' +' + fmt(e.since_trial_start_ms, 1) + ' ms';
    if (e.since_trial_stop_ms >= 0) return 'after trial ' + e.trial_id + ' stop +' + fmt(e.since_trial_stop_ms, 1) + ' ms';
    return e.trial_id ? 'trial ' + e.trial_id + ' starting' : 'before any trial';
  };
  const rows = m.recent.slice().reverse().map(e => {
    const tr = document.createElement('tr');
    cell(tr, when(e));
    cell(tr, e.topic);
    cell(tr, e.reader);
    cell(tr, e.cause.replace(/_/g, ' '), 'cause');
    cell(tr, fmt(e.gap_ms, 2), 'num');
    cell(tr, fmt(e.excess_us, 0), 'num' + (e.within_timer_floor ? '' : ' warn'));
    return tr;
  });
  $('miss-events').replaceChildren(...rows);
}

function renderReaders() {
  const readers = view.report.readers.slice().sort((a, b) => b.missed - a.missed);
  const rows = readers.map(r => {
    const tr = document.createElement('tr');
    cell(tr, r.topic);
    cell(tr, r.reader);
    cell(tr, String(r.missed), 'num' + (r.missed > 0 ? ' warn' : ''));
    const causes = Object.entries(r.causes || {}).filter(([, n]) => n > 0)
      .map(([c, n]) => c.replace(/_/g, ' ') + ' ' + n);
    cell(tr, causes.length ? causes.join(' · ') : '–', 'cause');
    return tr;
  });
  $('readers').replaceChildren(...rows);
  renderMisses();
  const nodes = view.report.nodes.map(n => {
    const tr = document.createElement('tr');
    cell(tr, n.node);
    cell(tr, fmt(n.age_s, 1), 'num' + (n.age_s > 3 ? ' bad' : ''));
    cell(tr, String(n.loop_iterations), 'num');
    cell(tr, String(n.loop_overruns), 'num' + (n.loop_overruns > 0 ? ' warn' : ''));
    cell(tr, n.loop_iterations ? fmt(n.lateness_p99_us, 0) : '–', 'num');
    cell(tr, n.loop_iterations ? fmt(n.lateness_max_us, 0) : '–', 'num');
    return tr;
  });
  $('nodes').replaceChildren(...nodes);
}

function renderReport() {
  const r = view.report;
  if (!r) return;
  $('selfcheck').dataset.pageMs = String(Math.round(performance.now()));
  $('uptime').textContent = fmtDuration(r.uptime_s);
  $('time-base').textContent = r.time_base;
  renderTopics();
  renderStages();
  renderReaders();
  const check = $('selfcheck');
  if (view.firstUptime === null) view.firstUptime = r.uptime_s;
  check.dataset.reports = String(view.reports);
  check.dataset.firstUptime = String(view.firstUptime);
  check.dataset.lastUptime = String(r.uptime_s);
  check.dataset.samples = r.topics.map(t => t.topic + '=' + t.samples).join(',');
  $('selfcheck-text').textContent = view.reports + ' reports, ' + view.lives + ' live updates';
}

function renderLive() {
  const live = view.live;
  if (!live) return;
  const s = live.servo;
  if (s.samples > 0) {
    $('grasp').textContent = s.grasp;
    $('grasp').dataset.grasp = s.grasp;
    $('strategy').textContent = s.strategy;
    $('phase').textContent = String(s.phase);
    $('contact').textContent = s.contact;
    $('gain').textContent = fmt(s.gain, 3);
    $('error').textContent = fmt(s.error_u, 1) + ', ' + fmt(s.error_v, 1) + ' px';
    $('grip').textContent = fmt(s.grip_force, 3) + ' N';
    $('sigma').textContent = fmt(s.min_singular_value, 4);
    $('stale').textContent = s.stale_features + ' / ' + s.saturated;
    $('servo-trial').textContent = String(s.trial_id);
    $('reason').textContent = s.reason || '–';
    $('servo-age').textContent = 'updated ' + fmt(s.age_s, 1) + ' s ago';
  }
  const rows = live.trials.map(t => {
    const tr = document.createElement('tr');
    tr.title = 'trial ' + t.trial_id + ', seed ' + t.seed;
    cell(tr, String(t.trial_id), 'id');
    tr.appendChild(document.createElement('td')).appendChild(badge(t.outcome));
    cell(tr, fmt(t.outcome_time >= 0 ? t.outcome_time : t.sim_time, 2) + ' s', 'num');
    cell(tr, fmtDuration(t.ended_s >= 0 ? t.ended_s : t.started_s), 'num');
    return tr;
  });
  if (rows.length) $('trials').replaceChildren(...rows);
  const tally = $('tally');
  tally.replaceChildren(...Object.entries(live.outcomes).filter(([, n]) => n > 0).map(([k, n]) => {
    const b = badge(k);
    b.textContent = k + ' ' + n;
    return b;
  }));
  $('selfcheck').dataset.live = String(view.lives);
}

function onSnapshot(data) {
  view.topics = data.topics;
  view.history = data.history.slice(-HISTORY);
  if (data.report && data.report.topics) {
    view.report = data.report;
    ++view.reports;
    view.lastReportAt = Date.now();
  }
  view.live = data.live;
  renderReport();
  renderLive();
}

function onReport(data) {
  if (data.point) {
    if (JSON.stringify(data.topics) !== JSON.stringify(view.topics)) view.history = [];
    view.topics = data.topics;
    view.history.push(data.point);
    if (view.history.length > HISTORY) view.history.shift();
  }
  view.report = data.report;
  ++view.reports;
  view.lastReportAt = Date.now();
  renderReport();
}

function connect() {
  const source = new EventSource('/events');
  const conn = $('conn');
  source.addEventListener('open', () => { conn.dataset.state = 'live'; conn.textContent = 'live'; });
  source.addEventListener('error', () => { conn.dataset.state = 'down'; conn.textContent = 'reconnecting'; });
  source.addEventListener('snapshot', e => onSnapshot(JSON.parse(e.data)));
  source.addEventListener('report', e => onReport(JSON.parse(e.data)));
  source.addEventListener('live', e => { view.live = JSON.parse(e.data); ++view.lives; renderLive(); });
}

// The camera view: each request asks for the picture after the last one shown, and the
// monitor answers when it has it (at most 10 a second), so no timer paces this loop.
async function camera() {
  const img = $('camera');
  let after = 0;
  let shown = null;
  for (;;) {
    let response = null, blob = null;
    try {
      response = await fetch('/camera.jpg?after=' + after, { cache: 'no-store' });
      blob = await response.blob();
    } catch (e) {
      response = null;
    }
    if (!response) {  // the monitor is gone: try again in a while
      $('camera-none').hidden = false;
      await new Promise(resolve => setTimeout(resolve, 1000));
      continue;
    }
    if (!response.ok) continue;  // no picture yet: the monitor waited a second already
    after = Number(response.headers.get('X-Image-Id')) || 0;
    const url = URL.createObjectURL(blob);
    await new Promise(resolve => { img.onload = resolve; img.onerror = resolve; img.src = url; });
    if (shown) URL.revokeObjectURL(shown);
    shown = url;
    $('camera-none').hidden = true;
    img.hidden = false;
    ++view.cameraLoads;
    const now = performance.now();
    view.cameraTimes.push(now);
    while (view.cameraTimes.length && now - view.cameraTimes[0] > 2000) view.cameraTimes.shift();
    $('camera-rate').textContent = fmt(view.cameraTimes.length / 2, 1) + ' fps';
    $('camera-info').textContent = img.naturalWidth + '×' + img.naturalHeight +
      ', downsampled · frame ' + (response.headers.get('X-Frame-Seq') || '?');
    $('selfcheck').dataset.camera = String(view.cameraLoads);
  }
}

function ageTicker() {
  setInterval(() => {
    $('selfcheck').dataset.pageMs = String(Math.round(performance.now()));
    if (!view.lastReportAt) return;
    const age = (Date.now() - view.lastReportAt) / 1000;
    $('report-age').textContent = fmt(age, 1) + ' s ago';
    const conn = $('conn');
    if (age > 3 && conn.dataset.state === 'live') { conn.dataset.state = 'stale'; conn.textContent = 'stale'; }
    if (age <= 3 && conn.dataset.state === 'stale') { conn.dataset.state = 'live'; conn.textContent = 'live'; }
  }, 500);
}

buildStages();
connect();
camera();
ageTicker();
window.addEventListener('resize', () => { if (view.report) renderReport(); });
