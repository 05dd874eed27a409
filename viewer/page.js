// firetrack replay viewer, part 4 of 4: the page: controls, keys, the panel, the URL hash,
// the test hooks (window.firetrackReplay), and the start, which draws the first frame
// synchronously. See data.js for how the parts are put together.

// ---------------------------------------------------------------- the page
function el(id) { return document.getElementById(id); }

function showError(message) {
  const box = el('error');
  box.hidden = false;
  box.textContent = 'This replay cannot be shown: ' + message;
}

function start() {
  const tStart = performance.now();
  const raw = JSON.parse(dataText());
  const tParsed = performance.now();
  const run = decodeRun(raw);
  const tDecoded = performance.now();
  const state = {
    step: 0, playing: false, speed: 50, picked: 0,
    layers: {burnt: true, boundary: true, circles: true, tracks: true, uavs: true},
  };
  const hooks = {
    ready: false, firstFrameMs: null, steps: run.steps, scenario: run.scenario,
    step: () => state.step,
    setStep: (K) => setStep(K),
    play: () => play(),
    pause: () => pause(),
    playing: () => state.playing,
    pick: (u) => pick(u),
    picked: () => state.picked,
    // World [m] -> #map backing-store pixels (for getImageData) and -> client CSS px.
    worldToCanvas: (x, y) => map.toCanvas(x, y),
    worldToClient: (x, y) => {
      const c = map.toCanvas(x, y), r = map.canvas.getBoundingClientRect();
      return {x: r.left + c.x / map.dpr, y: r.top + c.y / map.dpr};
    },
    uavPosition: (u, K) => Array.from(positionAt(run, u, K, new Float32Array(3))),
  };
  window.firetrackReplay = hooks;

  // Header.
  el('hdr-scenario').textContent = run.title;
  const energyName = run.energyModel ? run.energyModel + ' energy' : '';
  el('hdr-run').textContent = [run.n + ' UAVs', run.steps + ' steps \u00d7 ' + run.dt + ' s', run.dynamics,
    energyName, run.airframe ? 'airframe ' + run.airframe : ''].filter(Boolean).join(' \u00b7 ');
  const s = run.summary;
  const parts = [];
  const num = (v) => typeof v === 'number' && Number.isFinite(v);
  if (num(s.coverage_final)) parts.push(['FC final', s.coverage_final.toFixed(3)]);
  if (num(s.coverage_mean)) parts.push(['FC mean', s.coverage_mean.toFixed(3)]);
  if (num(s.energy_remaining)) parts.push(['energy left', (100 * s.energy_remaining).toFixed(1) + ' %']);
  if (num(s.collisions)) parts.push(['collisions', String(s.collisions)]);
  if (num(s.crashed)) parts.push(['crashed', String(s.crashed)]);
  const summary = el('hdr-summary');
  parts.forEach(([k, v], i) => {
    if (i) summary.appendChild(document.createTextNode(' \u00b7 '));
    summary.appendChild(document.createTextNode(k + ' '));
    const b = document.createElement('b'); b.textContent = v; summary.appendChild(b);
  });
  if (run.crashed.some((c) => c >= 0)) el('legend-crashed').hidden = false;

  const map = new MapView(el('map'), run, state);
  const tMap = performance.now();
  const slider = el('slider');
  slider.max = String(run.steps);
  const playButton = el('play');
  const stepLabel = el('step-label');
  const readout = el('readout');

  // Fleet charts.
  const fc = stepSeries(run.fc, run.steps, NaN);
  const energy = stepSeries(run.energy, run.steps, run.energyInitial);
  const energyIdeal = run.energyIdeal ? stepSeries(run.energyIdeal, run.steps, run.energyInitial) : null;
  const fleet = el('fleet-charts');
  const charts = [];
  if (run.fc) {
    charts.push(new Chart(fleet, {key: 'fc', title: 'fire coverage FC', steps: run.steps, dt: run.dt, tall: true,
      yMin: 0, yMax: 1, yLabel: (v) => v.toFixed(1),
      series: [{values: fc, colour: '#14871a'}],
      valueText: (K) => fmtNum(fc[K], 3)}));
  }
  if (run.energy) {
    const physical = run.energyModel === 'physical';
    const series = [{values: energy, colour: '#1f66c8', label: physical ? 'physical (battery)' : (run.energyModel || 'energy') + ' (Table I rule)'}];
    if (energyIdeal) series.push({values: energyIdeal, colour: '#888888', dash: true, label: 'idealised (Table I rule, same flight)'});
    const pct = (v) => (run.energyInitial > 0 && Number.isFinite(v) ? ' (' + (100 * v / run.energyInitial).toFixed(1) + ' %)' : '');
    charts.push(new Chart(fleet, {key: 'energy', title: 'fleet energy [MJ]', steps: run.steps, dt: run.dt, tall: true,
      yMin: 0, yMax: niceCeil(Math.max(run.energyInitial || 0, seriesMax(energy), energyIdeal ? seriesMax(energyIdeal) : 0)),
      yLabel: (v) => compact(v / 1e6), series: series,
      valueText: (K) => energyIdeal ? fmtNum(energy[K] / 1e6, 2) + ' / ' + fmtMJ(energyIdeal[K]) : fmtMJ(energy[K]) + pct(energy[K])}));
  }

  // UAV picker and its charts.
  const picker = el('uav-picker');
  for (let u = 0; u < run.n; ++u) {
    const o = document.createElement('option');
    o.value = String(u);
    o.textContent = 'UAV ' + u + (run.crashed[u] >= 0 ? ' \u2715' : '');
    picker.appendChild(o);
  }
  const uavBox = el('uav-charts');
  const uavStatus = el('uav-status');
  let uavCharts = [];
  const tiltRecorded = run.tilt !== null && run.dynamics !== 'kinematic';

  function buildUavCharts(u) {
    for (const c of uavCharts) c.remove();
    uavCharts = [];
    uavBox.textContent = '';
    if (u < 0 || u >= run.n) return;
    const common = {steps: run.steps, dt: run.dt, yMin: 0};
    const alt = uavSeries(run, run.p, u, 3, 2, run.start[u * 3 + 2]);
    uavCharts.push(new Chart(uavBox, Object.assign({key: 'altitude', title: 'altitude = coverage radius [m]',
      series: [{values: alt, colour: '#1f66c8'}], valueText: (K) => fmtNum(alt[K], 1, 'm')}, common)));
    if (run.speed) {
      const sp = run.speedSp ? uavSeries(run, run.speedSp, u, 1, 0, NaN) : null;
      const v = uavSeries(run, run.speed, u, 1, 0, 0);
      const series = [{values: v, colour: '#005500', label: 'flown'}];
      if (sp) series.push({values: sp, colour: '#d07a20', dash: true, label: 'setpoint'});
      uavCharts.push(new Chart(uavBox, Object.assign({key: 'speed', title: 'speed [m/s]', series: series,
        valueText: (K) => fmtNum(v[K], 2) + (sp ? ' / ' + fmtNum(sp[K], 2) : '') + ' m/s'}, common)));
    }
    if (tiltRecorded) {
      const t = uavSeries(run, run.tilt, u, 1, 0, NaN);
      uavCharts.push(new Chart(uavBox, Object.assign({key: 'tilt', title: 'tilt [\u00b0]',
        series: [{values: t, colour: '#7a4bb0'}], valueText: (K) => fmtNum(t[K], 1, '\u00b0')}, common)));
    } else {
      const note = document.createElement('p');
      note.className = 'note';
      note.dataset.note = 'tilt';
      note.textContent = run.dynamics === 'kinematic'
        ? 'Tilt: none for a kinematic run (point-mass UAVs have no attitude).'
        : 'Tilt: not recorded for this run.';
      uavBox.appendChild(note);
    }
    if (run.power) {
      const pw = uavSeries(run, run.power, u, 1, 0, NaN);
      uavCharts.push(new Chart(uavBox, Object.assign({key: 'power', title: 'power (mean over the step) [W]',
        series: [{values: pw, colour: '#c4622a'}], valueText: (K) => fmtNum(pw[K], 1, 'W')}, common)));
    }
    if (run.soc) {
      const soc = uavSeries(run, run.soc, u, 1, 0, NaN);
      uavCharts.push(new Chart(uavBox, Object.assign({key: 'soc', title: 'state of charge [%]',
        series: [{values: soc, colour: '#14871a'}], yMax: 1, yLabel: (v) => String(Math.round(v * 100)),
        valueText: (K) => fmtNum(100 * soc[K], 1, '%')}, common)));
    }
    for (const c of uavCharts) c.resize();
  }

  // ---- drawing: everything that depends on the step, the view or the picked UAV.
  let framePending = false;
  let lastTs = null;
  let carry = 0;  // fractional steps owed by the playback clock
  const pos = new Float32Array(3);
  let tMapDrawn = 0;

  function drawAll() {
    const K = state.step;
    map.draw();
    if (!hooks.ready) tMapDrawn = performance.now();
    for (const c of charts) c.draw(K);
    for (const c of uavCharts) c.draw(K);
    stepLabel.textContent = 'step ' + K + '/' + run.steps;
    const pairs = [
      ['step', K + '/' + run.steps], ['t', fmtTime(K * run.dt)],
      ['FC', run.fc ? fmtNum(fc[K], 3) : '\u2013'],
    ];
    if (run.energy) {
      const left = run.energyInitial > 0 ? ' (' + (100 * energy[K] / run.energyInitial).toFixed(1) + ' %)' : '';
      pairs.push([energyIdeal ? 'energy (physical)' : 'energy', fmtMJ(energy[K]) + left]);
    }
    if (energyIdeal) pairs.push(['idealised', fmtMJ(energyIdeal[K])]);
    readout.textContent = '';
    for (const [k, v] of pairs) {
      const item = document.createElement('span');
      const a = document.createElement('span'); a.className = 'k'; a.textContent = k + ' ';
      const b = document.createElement('b'); b.textContent = v;
      item.appendChild(a); item.appendChild(b);
      readout.appendChild(item);
    }
    const u = state.picked;
    if (u >= 0) {
      positionAt(run, u, K, pos);
      const c = run.crashed[u];
      uavStatus.textContent = isDown(run, u, K) ? 'down since step ' + c
        : 'at (' + Math.round(pos[0]) + ', ' + Math.round(pos[1]) + ') m' + (c >= 0 ? ', down at step ' + c : '');
    }
  }

  function requestDraw() {
    if (framePending) return;
    framePending = true;
    requestAnimationFrame(frame);
  }

  function frame(ts) {
    framePending = false;
    if (state.playing) {
      if (lastTs !== null) {
        carry += Math.min(0.25, (ts - lastTs) / 1000) * state.speed / run.dt;
        const whole = Math.floor(carry);
        carry -= whole;
        if (whole > 0) applyStep(Math.min(run.steps, state.step + whole));
        if (state.step >= run.steps) pause();
      }
      lastTs = ts;
    }
    drawAll();
    if (state.playing) requestDraw();
  }

  // ---- the step, the title and the URL hash.
  let hashTimer = 0;
  function applyStep(K, keepHash) {
    state.step = K;
    slider.value = String(K);
    document.title = 'firetrack replay - ' + run.scenario + ' - step ' + K + '/' + run.steps;
    if (!state.playing && !keepHash) scheduleHash();
  }
  function setStep(K) {
    K = Math.round(Number(K));
    if (!Number.isFinite(K)) return;
    K = Math.min(run.steps, Math.max(0, K));
    if (K === state.step) return;
    applyStep(K);
    requestDraw();
  }
  function scheduleHash() {
    clearTimeout(hashTimer);
    hashTimer = setTimeout(() => {
      const want = '#t=' + state.step;
      if (location.hash === want) return;
      try { history.replaceState(null, '', want); } catch (e) { /* some file:// policies refuse; the hash is optional */ }
    }, 400);
  }
  function stepFromHash() {
    const m = /(?:^#|[#&])t=(-?\d+)/.exec(location.hash);
    return m ? Math.min(run.steps, Math.max(0, parseInt(m[1], 10))) : null;
  }

  // ---- playback.
  function play() {
    if (state.playing) return;
    if (state.step >= run.steps) applyStep(0);
    state.playing = true;
    lastTs = null;
    carry = 0;
    playButton.textContent = '\u275a\u275a pause';
    playButton.setAttribute('aria-pressed', 'true');
    requestDraw();
  }
  function pause() {
    if (!state.playing) return;
    state.playing = false;
    playButton.textContent = '\u25b6 play';
    playButton.setAttribute('aria-pressed', 'false');
    scheduleHash();
  }
  function pick(u) {
    u = Number(u);
    if (!Number.isInteger(u) || u < 0 || u >= run.n) return;
    state.picked = u;
    picker.value = String(u);
    buildUavCharts(u);
    requestDraw();
  }

  // ---- controls.
  playButton.addEventListener('click', () => (state.playing ? pause() : play()));
  el('step-back').addEventListener('click', () => setStep(state.step - 1));
  el('step-fwd').addEventListener('click', () => setStep(state.step + 1));
  slider.addEventListener('input', () => setStep(slider.value));
  const speedSelect = el('speed');
  speedSelect.value = String(state.speed);
  speedSelect.addEventListener('change', () => {
    const v = Number(speedSelect.value);
    if (kSpeeds.includes(v)) state.speed = v;
    speedSelect.blur();
  });
  for (const name of Object.keys(state.layers)) {
    const box = el('layer-' + name);
    box.checked = state.layers[name];
    box.addEventListener('change', () => { state.layers[name] = box.checked; requestDraw(); });
  }
  el('reset-view').addEventListener('click', () => { map.resetView(); requestDraw(); });
  picker.addEventListener('change', () => pick(picker.value));

  document.addEventListener('keydown', (e) => {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const tag = e.target && e.target.tagName;
    if (tag === 'SELECT' || tag === 'TEXTAREA' || (tag === 'INPUT' && e.target.type === 'text')) return;
    const big = e.shiftKey ? 10 : 1;
    switch (e.key) {
      case ' ': case 'Spacebar': if (!e.repeat) { if (state.playing) pause(); else play(); } break;
      case 'ArrowLeft': setStep(state.step - big); break;
      case 'ArrowRight': setStep(state.step + big); break;
      case 'Home': setStep(0); break;
      case 'End': setStep(run.steps); break;
      default: return;
    }
    e.preventDefault();
  });
  // A focused button or checkbox would also take the space bar's click on key-up.
  document.addEventListener('keyup', (e) => {
    const tag = e.target && e.target.tagName;
    if (e.key === ' ' && tag !== 'SELECT' && tag !== 'TEXTAREA') e.preventDefault();
  });

  // Zoom about the cursor, pan by dragging, click a UAV to pick it.
  const canvas = map.canvas;
  const canvasPoint = (e) => {
    const r = canvas.getBoundingClientRect();
    return {x: (e.clientX - r.left) * map.dpr, y: (e.clientY - r.top) * map.dpr};
  };
  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    const scale = e.deltaMode === 1 ? 0.05 : e.deltaMode === 2 ? 1 : 0.0015;
    const p = canvasPoint(e);
    map.zoomAbout(p.x, p.y, Math.exp(-e.deltaY * scale));
    requestDraw();
  }, {passive: false});
  let drag = null;
  canvas.addEventListener('pointerdown', (e) => {
    if (e.button !== 0) return;
    drag = {id: e.pointerId, x: e.clientX, y: e.clientY, moved: 0};
    canvas.setPointerCapture(e.pointerId);
  });
  canvas.addEventListener('pointermove', (e) => {
    if (!drag || e.pointerId !== drag.id) return;
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
    drag.moved += Math.hypot(dx, dy);
    drag.x = e.clientX; drag.y = e.clientY;
    if (drag.moved >= kClickSlopPx) {
      canvas.classList.add('dragging');
      map.panBy(dx * map.dpr, dy * map.dpr);
      requestDraw();
    }
  });
  const endDrag = (e) => {
    if (!drag || e.pointerId !== drag.id) return;
    if (drag.moved < kClickSlopPx && e.type === 'pointerup') {
      const p = canvasPoint(e);
      const u = map.uavNear(p.x, p.y, kPickRadiusPx * map.dpr);
      if (u >= 0) pick(u);
    }
    drag = null;
    canvas.classList.remove('dragging');
  };
  canvas.addEventListener('pointerup', endDrag);
  canvas.addEventListener('pointercancel', endDrag);

  // Resizes: canvases follow their boxes (their CSS size is fixed, so this never
  // changes the layout it observes). A resized canvas is blank, so it is redrawn here, before
  // the next paint: waiting for an animation frame showed blank canvases in between, and a
  // headless screenshot taken at load (chromium --screenshot) caught them so.
  const observer = new ResizeObserver(() => {
    let changed = map.resize();
    for (const c of charts.concat(uavCharts)) { c.resize(); changed = changed || c.dirty; }
    if (changed) drawAll();
  });
  observer.observe(el('map-wrap'));
  observer.observe(el('panel'));
  window.addEventListener('hashchange', () => { const K = stepFromHash(); if (K !== null) setStep(K); });

  // First frame, synchronously.
  buildUavCharts(run.n > 0 ? 0 : -1);
  if (run.n === 0) picker.disabled = true;
  for (const c of charts) c.resize();
  const K0 = stepFromHash();
  applyStep(K0 !== null ? K0 : 0, true);
  const tBuilt = performance.now();
  drawAll();
  hooks.firstFrameMs = performance.now();
  // Where the first frame's time went [ms since navigation start].
  hooks.timings = {scriptStart: tStart, jsonParsed: tParsed, decoded: tDecoded, mapBuilt: tMap, panelBuilt: tBuilt, mapDrawn: tMapDrawn, firstFrame: hooks.firstFrameMs};
  hooks.ready = true;
}

function boot() {
  try {
    start();
  } catch (e) {
    if (e instanceof DataError || e instanceof SyntaxError) showError(e.message);
    else showError('internal error: ' + (e && e.message ? e.message : String(e)));
    window.firetrackReplay = Object.assign(window.firetrackReplay || {}, {ready: false, error: String(e && e.message)});
  }
}

// The script sits at the end of <body>, after the data block: everything it needs exists.
boot();
