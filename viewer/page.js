// firetrack replay viewer, part 5 of 5: the page: the runs' header, the maps (side by side, or
// overlaid), controls, keys, the panel's charts, the URL hash, the test hooks
// (window.firetrackReplay), and the start, which draws the first frame synchronously. See
// data.js for how the parts are put together.

// ---------------------------------------------------------------- the page
function el(id) { return document.getElementById(id); }

function showError(message) {
  const box = el('error');
  box.hidden = false;
  box.textContent = 'This replay cannot be shown: ' + message;
}

function appendText(parent, tag, text, className) {
  const e = document.createElement(tag);
  if (className) e.className = className;
  e.textContent = text;
  parent.appendChild(e);
  return e;
}

// One line per run: its name in its colour, then what it is and what it scored.
function runFacts(run) {
  const facts = [run.scenario, run.n + ' UAVs', run.steps + ' steps \u00d7 ' + run.dt + ' s', run.dynamics,
    run.energyModel ? run.energyModel + ' energy' : '', run.fieldMode ? run.fieldMode + ' field' : '',
    run.gains ? 'gains ' + run.gains : '', run.airframe ? 'airframe ' + run.airframe : ''];
  return facts.filter(Boolean).join(' \u00b7 ');
}

function runSummary(run) {
  const s = run.summary, parts = [];
  const num = (v) => typeof v === 'number' && Number.isFinite(v);
  if (num(s.coverage_final)) parts.push(['FC final', s.coverage_final.toFixed(3)]);
  if (num(s.coverage_mean)) parts.push(['FC mean', s.coverage_mean.toFixed(3)]);
  if (num(s.energy_remaining)) parts.push(['energy left', (100 * s.energy_remaining).toFixed(1) + ' %']);
  if (num(s.collisions)) parts.push(['collisions', String(s.collisions)]);
  if (num(s.crashed)) parts.push(['crashed', String(s.crashed)]);
  return parts;
}

function buildHeader(page, multi) {
  el('hdr-scenario').textContent = page.title;
  const list = el('runs');
  for (const run of page.runs) {
    const li = document.createElement('li');
    li.dataset.run = String(run.index);
    if (multi) {
      const sw = appendText(li, 'i', '', 'run-sw');
      sw.style.background = run.colour;
      appendText(li, 'b', run.name);
      li.appendChild(document.createTextNode(': '));
    }
    li.appendChild(document.createTextNode(runFacts(run)));
    for (const [k, v] of runSummary(run)) {
      li.appendChild(document.createTextNode(' \u00b7 ' + k + ' '));
      appendText(li, 'b', v);
    }
    list.appendChild(li);
  }
  if (page.fires.length > 1) {
    const note = el('fires-note');
    note.hidden = false;
    note.textContent = 'These runs have different fires (' + page.fires.map((f) => f.scenario).join(', ') +
      '): each map shows its own run\u2019s fire, and the maps cannot be overlaid.';
  }
}

function start() {
  const tStart = performance.now();
  const raw = JSON.parse(dataText());
  const tParsed = performance.now();
  const page = decodePage(raw);
  const tDecoded = performance.now();
  const runs = page.runs, first = runs[0], multi = runs.length > 1;
  const steps = Math.max(...runs.map((r) => r.steps));
  const dt = first.dt;
  const state = {
    step: 0, shown: 0, playing: false, speed: 50, picked: 0, overlay: false,
    layers: {burnt: true, boundary: true, uncovered: true, circles: true, tracks: true, uavs: true, vectors: true},
  };
  const hooks = {
    ready: false, firstFrameMs: null, steps: steps, scenario: first.scenario, title: page.title,
    runs: runs.length, runNames: runs.map((r) => r.name),
    step: () => state.step,
    setStep: (K) => setStep(K),
    play: () => play(),
    pause: () => pause(),
    playing: () => state.playing,
    pick: (u) => pick(u),
    picked: () => state.picked,
    overlay: () => state.overlay,
    setOverlay: (on) => setOverlay(on),
    // World [m] -> a map's backing-store pixels (for getImageData) and -> client CSS px.
    worldToCanvas: (x, y, r) => mapOf(r).toCanvas(x, y),
    worldToClient: (x, y, r) => {
      const m = mapOf(r), c = m.toCanvas(x, y), b = m.canvas.getBoundingClientRect();
      return {x: b.left + c.x / m.dpr, y: b.top + c.y / m.dpr};
    },
    mapCanvas: (r) => mapOf(r).canvas,
    mapStep: (r) => mapOf(r).drawnStep,
    uavPosition: (u, K, r) => Array.from(positionAt(runs[r || 0], u, K, new Float32Array(3))),
    uavVector: (key, u, K, r) => {
      const run = runs[r || 0];
      const q = {v: velocitySeries(run), sp: run.sp, shaped: shapedSeries(run)}[key];
      return Array.from(vectorAt(run, q, u, K, new Float64Array(3)));
    },
    // The boundary points of run r at step K that no UAV covers: their count, the boundary's,
    // and the points [m] (the first 200).
    uncovered: (r, K) => {
      const run = runs[r || 0], u = uncoveredCells(run, K === undefined ? state.step : K);
      const nx = run.fire.nx, cell = run.fire.cell;
      const points = Array.from(u.cells).slice(0, 200).map((c) => [(c % nx + 0.5) * cell, (Math.floor(c / nx) + 0.5) * cell]);
      return {uncovered: u.cells.size, total: u.total, points: points};
    },
    view: () => [timeline.k0, timeline.k1],
    setView: (k0, k1) => { timeline.setRange(k0, k1); },
    resetView: () => timeline.reset(),
    setFullY: (on) => { const box = el('y-full'); if (box.checked !== !!on) box.click(); },
    chartRange: (key) => { const c = allCharts().find((x) => x.opts.key === key); return c ? c.range() : null; },
    hover: (K) => hovered(K === null || K === undefined ? null : Number(K)),
  };
  window.firetrackReplay = hooks;

  buildHeader(page, multi);
  if (runs.some((r) => r.crashed.some((c) => c >= 0))) el('legend-crashed').hidden = false;
  if (runs.some((r) => r.fire.unburnable.length > 0)) el('legend-unburnable').hidden = false;
  const labels = new Set(runs.map((r) => r.fire.burntLabel).filter((l) => l !== null));
  if (labels.size === 1) el('legend-burnt-label').textContent = [...labels][0];
  if (!runs.some((r) => r.shaped)) el('legend-shaped').title = 'no setpoint shaping in ' + (multi ? 'these runs' : 'this run') + ': the shaped setpoint is the raw one';

  // Maps: one per run, side by side, sharing one view.
  const view = new MapViewState(Math.max(...page.fires.map((f) => f.width)), Math.max(...page.fires.map((f) => f.height)));
  const mapsBox = el('maps');
  const maps = runs.map((run, r) => {
    const cell = document.createElement('div');
    cell.className = 'map-cell';
    cell.dataset.run = String(r);
    const canvas = document.createElement('canvas');
    canvas.className = 'map';
    canvas.tabIndex = -1;
    canvas.dataset.run = String(r);
    if (r === 0) canvas.id = 'map';
    cell.appendChild(canvas);
    if (multi) {
      const title = appendText(cell, 'div', '', 'map-title');
      appendText(title, 'i', '').style.background = run.colour;
      title.appendChild(document.createTextNode(run.name + (page.fires.length > 1 ? ' (' + run.scenario + ')' : '')));
    }
    mapsBox.appendChild(cell);
    const others = r === 0 ? runs.slice(1).filter((o) => o.fire === run.fire) : [];
    const m = new MapView(canvas, run, others, state, view);
    m.cell = cell;
    return m;
  });
  const mapOf = (r) => maps[Math.max(0, Math.min(maps.length - 1, Number(r) || 0))];
  const tMap = performance.now();
  if (multi) {
    const label = el('overlay-label'), box = el('overlay');
    label.hidden = false;
    if (page.fires.length > 1) {
      box.disabled = true;
      label.title = 'overlay needs runs of one fire; these have ' + page.fires.length;
    }
    box.addEventListener('change', () => setOverlay(box.checked));
  }
  function setOverlay(on) {
    on = !!on && multi && page.fires.length === 1;
    state.overlay = on;
    el('overlay').checked = on;
    for (let r = 1; r < maps.length; ++r) maps[r].cell.hidden = on;
    el('legend-uncovered').title = on ? 'marked in the side-by-side view only (each run covers other points)' : '';
    for (const m of maps) m.resize();
    requestDraw();
  }

  const slider = el('slider');
  slider.max = String(steps);
  const playButton = el('play');
  const stepLabel = el('step-label');
  const readout = el('readout');

  // ---- charts, all on one timeline.
  const timeline = new Timeline(steps, dt, {
    changed: () => { updateZoomLabel(); requestDraw(); },
    hovered: (K) => hovered(K),
    clicked: (K) => setStep(K),
  });
  const colourOf = (run, own) => (multi ? run.colour : own);
  const labelOf = (run, what) => (multi ? run.name + (what ? ' ' + what : '') : what);
  const perRun = (f) => runs.map(f).join(' | ');
  const fleet = el('fleet-charts');
  const charts = [];
  const fcs = runs.map((run) => stepSeries(run.fc, run.steps, NaN));
  const energies = runs.map((run) => stepSeries(run.energy, run.steps, run.energyInitial));
  const ideals = runs.map((run) => (run.energyIdeal ? stepSeries(run.energyIdeal, run.steps, run.energyInitial) : null));
  if (runs.some((run) => run.fc)) {
    charts.push(new Chart(fleet, {key: 'fc', title: 'fire coverage FC', tall: true, yFull: [0, 1],
      series: runs.map((run, r) => ({values: fcs[r], colour: colourOf(run, '#14871a'), label: multi ? run.name : ''})),
      valueText: (K) => perRun((run) => fmtNum(fcs[run.index][K], 3))}, timeline));
  }
  if (runs.some((run) => run.energy)) {
    const series = [];
    runs.forEach((run, r) => {
      const physical = run.energyModel === 'physical';
      series.push({values: energies[r], colour: colourOf(run, '#1f66c8'),
        label: labelOf(run, physical ? 'physical (battery)' : (run.energyModel || 'energy') + ' (Table I rule)')});
      if (ideals[r]) series.push({values: ideals[r], colour: multi ? run.colour : '#888888', dash: [4, 3], label: labelOf(run, 'idealised (Table I rule, same flight)')});
    });
    const top = niceCeil(Math.max(...runs.map((run, r) => Math.max(run.energyInitial || 0, seriesMax(energies[r]), ideals[r] ? seriesMax(ideals[r]) : 0))));
    const runKeys = runs.map((run) => ({label: run.name, colour: run.colour}));
    const energyKeys = runKeys.concat(ideals.some(Boolean)
      ? [{label: 'the run\u2019s energy model', colour: '#666'}, {label: 'idealised (Table I rule, same flight)', colour: '#666', dash: [4, 3]}] : []);
    charts.push(new Chart(fleet, {key: 'energy', title: 'fleet energy [MJ]', tall: true, yFull: [0, top],
      keys: multi ? energyKeys : undefined,
      yLabel: (v, step) => tickLabel(v / 1e6, step / 1e6), series: series,
      valueText: (K) => perRun((run) => {
        const e = energies[run.index][K], i = ideals[run.index];
        return i ? fmtNum(e / 1e6, 2) + ' / ' + fmtMJ(i[K]) : fmtMJ(e) + (run.energyInitial > 0 && Number.isFinite(e) ? ' (' + (100 * e / run.energyInitial).toFixed(1) + ' %)' : '');
      })}, timeline));
  }

  // ---- the UAV picker and its charts (UAV u of every run).
  const picker = el('uav-picker');
  const nMax = Math.max(...runs.map((r) => r.n));
  for (let u = 0; u < nMax; ++u) {
    const o = document.createElement('option');
    o.value = String(u);
    o.textContent = 'UAV ' + u + (runs.some((run) => u < run.n && run.crashed[u] >= 0) ? ' \u2715' : '');
    picker.appendChild(o);
  }
  const uavBox = el('uav-charts');
  const uavStatus = el('uav-status');
  let uavCharts = [];
  const tilted = (run) => run.tilt !== null && run.dynamics !== 'kinematic';

  function buildUavCharts(u) {
    for (const c of uavCharts) c.remove();
    uavCharts = [];
    uavBox.textContent = '';
    const have = runs.filter((run) => u >= 0 && u < run.n);
    if (!have.length) return;
    const chart = (opts) => uavCharts.push(new Chart(uavBox, opts, timeline));
    const text = (series, digits, unit) => (K) => have.map((run) => fmtNum(series.get(run)[K], digits, unit)).join(' | ');
    const alt = new Map(have.map((run) => [run, altitudeSeries(run, u)]));
    chart({key: 'altitude', title: 'altitude = coverage radius [m]',
      series: have.map((run) => ({values: alt.get(run), colour: colourOf(run, '#1f66c8'), label: multi ? run.name : ''})),
      valueText: text(alt, 1, 'm')});
    if (have.some((run) => run.sp)) {
      const flown = new Map(have.map((run) => [run, normSeries(run, velocitySeries(run), u, 0)]));
      const raw = new Map(have.map((run) => [run, normSeries(run, run.sp, u, NaN)]));
      const shaped = new Map(have.filter((run) => run.shaped).map((run) => [run, normSeries(run, run.shaped, u, NaN)]));
      const series = [];
      for (const run of have) {
        series.push({values: flown.get(run), colour: colourOf(run, '#005500'), label: labelOf(run, 'flown')});
        series.push({values: raw.get(run), colour: multi ? run.colour : '#e87814', dash: [4, 3], label: labelOf(run, 'raw setpoint')});
        if (shaped.has(run)) series.push({values: shaped.get(run), colour: multi ? run.colour : '#963cc8', dash: [1.5, 2], label: labelOf(run, 'shaped setpoint')});
      }
      const styles = [{label: 'flown', colour: '#666'}, {label: 'raw setpoint', colour: '#666', dash: [4, 3]}];
      if (shaped.size) styles.push({label: 'shaped setpoint', colour: '#666', dash: [1.5, 2]});
      chart({key: 'speed', title: 'speed [m/s]', series: series,
        keys: multi ? have.map((run) => ({label: run.name, colour: run.colour})).concat(styles) : undefined,
        valueText: (K) => have.map((run) => fmtNum(flown.get(run)[K], 2) + ' / ' + fmtNum(raw.get(run)[K], 2) +
          (shaped.has(run) ? ' / ' + fmtNum(shaped.get(run)[K], 2) : '')).join(' | ') + ' m/s'});
    }
    const tiltRuns = have.filter(tilted);
    if (tiltRuns.length) {
      const t = new Map(tiltRuns.map((run) => [run, scalarSeries(run, run.tilt, u, NaN)]));
      chart({key: 'tilt', title: 'tilt [\u00b0]',
        series: tiltRuns.map((run) => ({values: t.get(run), colour: colourOf(run, '#7a4bb0'), label: multi ? run.name : ''})),
        valueText: (K) => tiltRuns.map((run) => fmtNum(t.get(run)[K], 1, '\u00b0')).join(' | ')});
    }
    if (tiltRuns.length < have.length) {
      const note = document.createElement('p');
      note.className = 'note';
      note.dataset.note = 'tilt';
      const kinematic = have.filter((run) => !tilted(run)).every((run) => run.dynamics === 'kinematic');
      note.textContent = (multi ? 'Tilt of ' + have.filter((run) => !tilted(run)).map((run) => run.name).join(', ') + ': ' : 'Tilt: ') +
        (kinematic ? 'none for a kinematic run (point-mass UAVs have no attitude).' : 'not recorded for this run.');
      uavBox.appendChild(note);
    }
    const powerRuns = have.filter((run) => run.power);
    if (powerRuns.length) {
      const pw = new Map(powerRuns.map((run) => [run, scalarSeries(run, run.power, u, NaN)]));
      chart({key: 'power', title: 'power (mean over the step) [W]',
        series: powerRuns.map((run) => ({values: pw.get(run), colour: colourOf(run, '#c4622a'), label: multi ? run.name : ''})),
        valueText: (K) => powerRuns.map((run) => fmtNum(pw.get(run)[K], 1, 'W')).join(' | ')});
    }
    const socRuns = have.filter((run) => run.soc);
    if (socRuns.length) {
      const soc = new Map(socRuns.map((run) => [run, scalarSeries(run, run.soc, u, NaN)]));
      chart({key: 'soc', title: 'state of charge [%]', yFull: [0, 1], yLabel: (v, step) => tickLabel(100 * v, 100 * step),
        series: socRuns.map((run) => ({values: soc.get(run), colour: colourOf(run, '#14871a'), label: multi ? run.name : ''})),
        valueText: (K) => socRuns.map((run) => fmtNum(100 * soc.get(run)[K], 1, '%')).join(' | ')});
    }
    for (const c of uavCharts) c.resize();
  }
  const allCharts = () => charts.concat(uavCharts);

  // ---- drawing: everything that depends on the step, the view or the picked UAV.
  let framePending = false;
  let lastTs = null;
  let carry = 0;  // fractional steps owed by the playback clock
  const pos = new Float32Array(3);
  let tMapDrawn = 0;

  function drawAll() {
    const K = state.step;
    state.shown = timeline.hover !== null ? timeline.hover : K;
    for (const m of maps) {
      if (m.cell.hidden) continue;
      m.draw();
      m.drawnStep = state.shown;
    }
    if (!hooks.ready) tMapDrawn = performance.now();
    for (const c of allCharts()) c.draw(K);
    stepLabel.textContent = 'step ' + K + '/' + steps + (state.shown !== K ? ' (map: ' + state.shown + ')' : '');
    const S = state.shown;
    // One line for the time, then per run (a comparison: one line each, in its colour).
    const lines = [{pairs: [['step', S + '/' + steps], ['t', fmtTime(S * dt)]]}];
    for (const run of runs) {
      const k = Math.min(S, run.steps), pairs = [];
      pairs.push(['FC', run.fc ? fmtNum(fcs[run.index][k], 3) : '\u2013']);
      if (run.energy) {
        const e = energies[run.index][k];
        const left = run.energyInitial > 0 ? ' (' + (100 * e / run.energyInitial).toFixed(1) + ' %)' : '';
        pairs.push([ideals[run.index] ? 'energy (physical)' : 'energy', fmtMJ(e) + left]);
      }
      if (ideals[run.index]) pairs.push(['idealised', fmtMJ(ideals[run.index][k])]);
      if (!state.overlay && state.layers.uncovered) {
        const un = maps[run.index].uncoveredAt(S);
        pairs.push(['not covered', un.cells.size + ' of ' + un.total + ' points']);
      }
      if (multi) lines.push({run: run, pairs: pairs}); else lines[0].pairs.push(...pairs);
    }
    readout.textContent = '';
    for (const line of lines) {
      const row = document.createElement('div');
      row.className = 'readout-line';
      if (line.run) {
        const sw = appendText(row, 'i', '', 'run-sw');
        sw.style.background = line.run.colour;
        appendText(row, 'span', line.run.name, 'run-name');
      }
      for (const [k, v] of line.pairs) {
        const item = document.createElement('span');
        appendText(item, 'span', k + ' ', 'k');
        appendText(item, 'b', v);
        row.appendChild(item);
      }
      readout.appendChild(row);
    }
    const u = state.picked;
    if (u >= 0) {
      uavStatus.textContent = runs.filter((run) => u < run.n).map((run) => {
        positionAt(run, u, S, pos);
        const c = run.crashed[u];
        const where = isDown(run, u, S) ? 'down since step ' + c
          : 'at (' + Math.round(pos[0]) + ', ' + Math.round(pos[1]) + ') m' + (c >= 0 ? ', down at step ' + c : '');
        return (multi ? run.name + ': ' : '') + where;
      }).join('; ');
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
        carry += Math.min(0.25, (ts - lastTs) / 1000) * state.speed / dt;
        const whole = Math.floor(carry);
        carry -= whole;
        if (whole > 0) applyStep(Math.min(steps, state.step + whole));
        if (state.step >= steps) pause();
      }
      lastTs = ts;
    }
    drawAll();
    if (state.playing) requestDraw();
  }

  function hovered(K) {
    K = K === null ? null : Math.max(0, Math.min(steps, Math.round(K)));
    if (K === timeline.hover) return;
    timeline.hover = K;
    requestDraw();
  }

  function updateZoomLabel() {
    el('zoom-label').textContent = timeline.zoomed()
      ? 'showing ' + tickLabel(timeline.k0 * dt, 1) + '\u2013' + tickLabel(timeline.k1 * dt, 1) + ' s' : '';
    el('zoom-reset').disabled = !timeline.zoomed();
  }

  // ---- the step, the title and the URL hash.
  let hashTimer = 0;
  function applyStep(K, keepHash) {
    state.step = K;
    slider.value = String(K);
    document.title = 'firetrack replay - ' + page.title + ' - step ' + K + '/' + steps;
    if (!state.playing && !keepHash) scheduleHash();
  }
  function setStep(K) {
    K = Math.round(Number(K));
    if (!Number.isFinite(K)) return;
    K = Math.min(steps, Math.max(0, K));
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
    return m ? Math.min(steps, Math.max(0, parseInt(m[1], 10))) : null;
  }

  // ---- playback.
  function play() {
    if (state.playing) return;
    if (state.step >= steps) applyStep(0);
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
    if (!Number.isInteger(u) || u < 0 || u >= nMax) return;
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
  el('reset-view').addEventListener('click', () => { view.reset(); requestDraw(); });
  picker.addEventListener('change', () => pick(picker.value));
  el('y-full').addEventListener('change', () => { timeline.fullY = el('y-full').checked; requestDraw(); });
  el('zoom-reset').addEventListener('click', () => timeline.reset());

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
      case 'End': setStep(steps); break;
      default: return;
    }
    e.preventDefault();
  });
  // A focused button or checkbox would also take the space bar's click on key-up.
  document.addEventListener('keyup', (e) => {
    const tag = e.target && e.target.tagName;
    if (e.key === ' ' && tag !== 'SELECT' && tag !== 'TEXTAREA') e.preventDefault();
  });

  // Zoom about the cursor, pan by dragging, click a UAV to pick it: on any map, for all.
  for (const m of maps) {
    const canvas = m.canvas;
    const canvasPoint = (e) => {
      const r = canvas.getBoundingClientRect();
      return {x: (e.clientX - r.left) * m.dpr, y: (e.clientY - r.top) * m.dpr};
    };
    canvas.addEventListener('wheel', (e) => {
      e.preventDefault();
      const scale = e.deltaMode === 1 ? 0.05 : e.deltaMode === 2 ? 1 : 0.0015;
      const p = canvasPoint(e);
      m.zoomAbout(p.x, p.y, Math.exp(-e.deltaY * scale));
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
        m.panBy(dx * m.dpr, dy * m.dpr);
        requestDraw();
      }
    });
    const endDrag = (e) => {
      if (!drag || e.pointerId !== drag.id) return;
      if (drag.moved < kClickSlopPx && e.type === 'pointerup') {
        const p = canvasPoint(e);
        const u = m.uavNear(p.x, p.y, kPickRadiusPx * m.dpr);
        if (u >= 0) pick(u);
      }
      drag = null;
      canvas.classList.remove('dragging');
    };
    canvas.addEventListener('pointerup', endDrag);
    canvas.addEventListener('pointercancel', endDrag);
  }

  // Resizes: canvases follow their boxes (their CSS size is fixed, so this never
  // changes the layout it observes). A resized canvas is blank, so it is redrawn here, before
  // the next paint: waiting for an animation frame showed blank canvases in between, and a
  // headless screenshot taken at load (chromium --screenshot) caught them so.
  const observer = new ResizeObserver(() => {
    let changed = false;
    for (const m of maps) changed = m.resize() || changed;
    for (const c of allCharts()) { c.resize(); changed = changed || c.dirty; }
    if (changed) drawAll();
  });
  observer.observe(el('map-wrap'));
  observer.observe(el('panel'));
  window.addEventListener('hashchange', () => { const K = stepFromHash(); if (K !== null) setStep(K); });

  // First frame, synchronously.
  buildUavCharts(nMax > 0 ? 0 : -1);
  if (nMax === 0) picker.disabled = true;
  for (const c of charts) c.resize();
  updateZoomLabel();
  const K0 = stepFromHash();
  applyStep(K0 !== null ? K0 : 0, true);
  const tBuilt = performance.now();
  drawAll();
  hooks.firstFrameMs = performance.now();
  // Where the first frame's time went [ms since navigation start].
  hooks.timings = {scriptStart: tStart, jsonParsed: tParsed, decoded: tDecoded, mapBuilt: tMap, panelBuilt: tBuilt, mapDrawn: tMapDrawn, firstFrame: hooks.firstFrameMs};
  hooks.ready = true;
  // The PNG and clip export (viewer/export.js has the contract): every visible map, labelled
  // with its run in a comparison, and the panel's charts.
  installExport({
    mapCanvases: () => maps.filter((m) => !m.cell.hidden).map((m) => (multi ? {canvas: m.canvas, label: m.run.name} : m.canvas)),
    chartCanvases: () => allCharts().map((c) => ({canvas: c.canvas, label: () => c.opts.title + '   ' + c.value.textContent})),
    drawStep: (K) => { applyStep(K, true); drawAll(); },
    step: () => state.step, steps: () => steps,
    stepsPerFrame: (fps) => state.speed / (fps * dt),
    caption: (K) => 'firetrack replay - ' + page.title + ' - step ' + K + '/' + steps + ' - t = ' + fmtTime(K * dt) + '\n' +
      runs.map((run) => (multi ? run.name + ': ' : '') + runFacts(run)).join('\n'),
    fileStem: () => 'firetrack-' + (multi ? 'compare-' : '') + first.scenario,
    pausePlayback: () => pause(),
    hooks: hooks,
  });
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
