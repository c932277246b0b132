// The dashboard's camera view (loaded before dashboard.js, whose helpers and view it
// uses when called): off unless the "show" box is ticked or the page is opened with
// ?camera=1 (&camera_fps=1|2|5|10; the box and the rate are remembered in the browser).
// A picture is a JPEG the monitor encodes only while some page asks for one.
'use strict';

// The camera view, only while "show" is ticked and the tab is visible: each request asks
// for the picture after the last one shown, at most cam.fps a second.
const cam = { on: false, fps: 2, wake: null };
const CAMERA_OFF_TEXT = 'camera view off: tick “show” (the monitor encodes pictures only ' +
  'while a page asks for them)';
function wakeCamera() {
  const w = cam.wake;
  cam.wake = null;
  if (w) w();
}
function sleep(ms) { return new Promise(resolve => setTimeout(resolve, ms)); }

function cameraSettings() {
  const params = new URLSearchParams(location.search);
  let stored = {};
  try { stored = JSON.parse(localStorage.getItem('tweezers.camera') || '{}'); } catch (e) { stored = {}; }
  const on = params.has('camera') ? params.get('camera') !== '0' : stored.on === true;
  const fps = Number(params.get('camera_fps') || stored.fps || 2);
  cam.on = on;
  cam.fps = [1, 2, 5, 10].includes(fps) ? fps : 2;
  const toggle = $('camera-toggle'), select = $('camera-fps');
  toggle.checked = cam.on;
  select.value = String(cam.fps);
  const save = () => {
    try { localStorage.setItem('tweezers.camera', JSON.stringify({ on: cam.on, fps: cam.fps })); } catch (e) { /* private mode */ }
  };
  toggle.addEventListener('change', () => { cam.on = toggle.checked; save(); showCameraState(); wakeCamera(); });
  select.addEventListener('change', () => { cam.fps = Number(select.value); save(); });
  showCameraState();
}
function showCameraState() {
  if (cam.on) {
    if ($('camera').hidden) {
      setText('camera-info', 'waiting for frames');
      setText('camera-none', 'no frame yet');
    }
    return;
  }
  $('camera').hidden = true;
  $('camera-none').hidden = false;
  setText('camera-info', 'off');
  setText('camera-none', CAMERA_OFF_TEXT);
  setText('camera-rate', '');
}

async function cameraOnce(state) {
  const img = $('camera');
  let response = null, blob = null;
  try {
    response = await fetch('/camera.jpg?after=' + state.after, { cache: 'no-store' });
    blob = await response.blob();
  } catch (e) {
    response = null;
  }
  if (!response) {  // the monitor is gone: try again in a while
    $('camera-none').hidden = false;
    await sleep(1000);
    return;
  }
  if (!response.ok || !cam.on) return;  // no picture yet: the monitor waited a second already
  state.after = Number(response.headers.get('X-Image-Id')) || 0;
  const url = URL.createObjectURL(blob);
  await new Promise(resolve => { img.onload = resolve; img.onerror = resolve; img.src = url; });
  if (state.shown) URL.revokeObjectURL(state.shown);
  state.shown = url;
  $('camera-none').hidden = true;
  img.hidden = false;
  ++view.cameraLoads;
  const now = performance.now();
  view.cameraTimes.push(now);
  while (view.cameraTimes.length && now - view.cameraTimes[0] > 2000) view.cameraTimes.shift();
  setText('camera-rate', fmt(view.cameraTimes.length / 2, 1) + ' fps');
  setText('camera-info', img.naturalWidth + '×' + img.naturalHeight +
    ', downsampled · frame ' + (response.headers.get('X-Frame-Seq') || '?'));
  $('selfcheck').dataset.camera = String(view.cameraLoads);
}

async function camera() {
  const state = { after: 0, shown: null };
  for (;;) {
    if (!cam.on || document.hidden) {
      await new Promise(resolve => { cam.wake = resolve; });
      continue;
    }
    const started = performance.now();
    await cameraOnce(state);
    const wait = 1000 / cam.fps - (performance.now() - started);
    if (wait > 0) await sleep(wait);
  }
}
