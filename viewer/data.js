// firetrack replay viewer (docs/design.md section 18), part 1 of 5: constants, decoding the
// page (format 2: fires and runs, base64 little-endian typed arrays and quantised series,
// docs/replay.md), queries on a run, formatting. The five parts (data.js, map.js, charts.js,
// export.js, page.js) hold declarations, and page.js ends by starting the page;
// replay/replay.cpp inlines them, in that order, into one strict-mode function in one
// classic script after the data elements, so they share its scope.
// Nothing is fetched.

// ---------------------------------------------------------------- constants
const kNever = 4294967295;        // first_burn of a cell that never burns
const kTrackSteps = 300;          // tracks show the last kTrackSteps steps, fading with age
const kTrackChunkSteps = 20;      // a track is stroked in chunks of this many steps
const kPickRadiusPx = 14;         // a click this close [CSS px] to a UAV picks it
const kClickSlopPx = 4;           // a drag shorter than this [CSS px] is a click
const kZoomMin = 0.5;             // relative to the fit of the whole AOI
const kZoomMax = 80;
const kMargin = {left: 58, right: 16, top: 24, bottom: 38};  // map axes [CSS px]

// final.png's colours (plot/fire_figure.cpp).
const kFireRamp = [[254, 225, 170], [246, 160, 80], [196, 98, 42], [102, 42, 22]];
const kColour = {
  background: '#ffffff',
  outside: '#f3f3f3',                 // beyond the AOI
  grid: 'rgb(232,232,232)',
  frame: '#555555',
  axisText: '#444444',
  track: [31, 102, 200],              // alpha fades with age
  coverageFill: 'rgba(60,170,60,0.12)',
  coverageStroke: 'rgba(20,135,20,0.95)',
  uav: 'rgb(0,85,0)',
  halo: 'rgba(255,255,255,0.85)',
  crashed: '#000000',
  boundary: 'rgb(230,20,20)',
  picked: '#111111',
  uncovered: '#111111',               // ring around a boundary point no UAV covers
  unburnable: [190, 196, 204],        // cells that cannot burn (lakes, roads)
};
const kSpeeds = [1, 2, 5, 10, 20, 50, 100, 200, 500];  // playback multipliers of real time

// ---------------------------------------------------------------- decoding
class DataError extends Error {}

const kLittleEndian = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1;

function base64Bytes(text, name) {
  if (typeof text !== 'string') throw new DataError(name + ': expected a base64 string');
  try {
    if (typeof Uint8Array.fromBase64 === 'function') return Uint8Array.fromBase64(text);
    const bin = atob(text);
    const out = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; ++i) out[i] = bin.charCodeAt(i);
    return out;
  } catch (e) {
    throw new DataError(name + ': not valid base64 (' + e.message + ')');
  }
}

// A typed array of `Type` from a base64 string of little-endian values; `expected` is
// the value count it must have (or null for any); null/undefined stays null.
function typedArray(text, Type, expected, name, optional) {
  if (text === null || text === undefined) {
    if (optional) return null;
    throw new DataError(name + ': missing');
  }
  const bytes = base64Bytes(text, name);
  const size = Type.BYTES_PER_ELEMENT;
  if (bytes.byteLength % size !== 0) {
    throw new DataError(name + ': ' + bytes.byteLength + ' bytes is not a whole number of ' + size + '-byte values');
  }
  const count = bytes.byteLength / size;
  if (expected !== null && count !== expected) {
    throw new DataError(name + ': ' + count + ' values, expected ' + expected);
  }
  if (kLittleEndian && bytes.byteOffset % size === 0) return new Type(bytes.buffer, bytes.byteOffset, count);
  const out = new Type(count);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const get = {1: 'getUint8', 2: 'getUint16', 4: Type === Float32Array ? 'getFloat32' : 'getUint32'}[size];
  for (let i = 0; i < count; ++i) out[i] = view[get](i * size, true);
  return out;
}

function need(obj, key, path) {
  if (obj === null || typeof obj !== 'object' || !(key in obj)) throw new DataError((path ? path + '.' : '') + key + ': missing');
  return obj[key];
}

function positiveInt(v, name) {
  if (!Number.isInteger(v) || v < 0) throw new DataError(name + ': expected a non-negative integer, got ' + v);
  return v;
}

// A quantised series (docs/replay.md, "Quantisation"): Uint16 codes, value = offset[c] +
// scale[c] x code for component c = index % width, code 65535 not finite. `rows` x width
// values are expected; null/undefined stays null when optional.
function quantised(obj, rows, name, optional) {
  if (obj === null || obj === undefined) {
    if (optional) return null;
    throw new DataError(name + ': missing');
  }
  const width = positiveInt(need(obj, 'width', name), name + '.width');
  const offset = need(obj, 'offset', name), scale = need(obj, 'scale', name);
  if (width < 1 || !Array.isArray(offset) || !Array.isArray(scale) || offset.length !== width || scale.length !== width) {
    throw new DataError(name + ': width, offset and scale do not agree');
  }
  const codes = typedArray(need(obj, 'u16', name), Uint16Array, rows * width, name + '.u16');
  return {width: width, offset: Float64Array.from(offset, Number), scale: Float64Array.from(scale, Number), codes: codes};
}

function qValue(q, i) {
  const code = q.codes[i];
  if (code === 65535) return NaN;
  const c = q.width === 1 ? 0 : i % q.width;
  return q.offset[c] + q.scale[c] * code;
}

// One fire of the page: its grid and its boundary frames, shared by the runs of that fire.
function decodeFire(raw, index) {
  const path = 'fires[' + index + ']';
  const aoi = need(raw, 'aoi', path);
  const grid = need(raw, 'grid', path);
  const nx = positiveInt(need(grid, 'nx', path + '.grid'), path + '.grid.nx');
  const ny = positiveInt(need(grid, 'ny', path + '.grid'), path + '.grid.ny');
  const boundary = need(raw, 'boundary', path);
  const b = path + '.boundary';
  const frames = typedArray(need(boundary, 'frame_steps', b), Uint32Array, null, b + '.frame_steps');
  // Kept frames as cell indices (iy * nx + ix): every keyframe_every-th whole, the others
  // as the cells they lost, then those they gained, against the frame before.
  const counts = typedArray(need(boundary, 'counts', b), Uint32Array, 2 * frames.length, b + '.counts');
  const cells = typedArray(need(boundary, 'cells', b), Uint32Array, null, b + '.cells');
  const keyEvery = positiveInt(need(boundary, 'keyframe_every', b), b + '.keyframe_every');
  if (keyEvery < 1) throw new DataError(b + '.keyframe_every: must be at least 1');
  const offsets = new Uint32Array(frames.length + 1);
  for (let f = 0; f < frames.length; ++f) offsets[f + 1] = offsets[f] + counts[2 * f] + counts[2 * f + 1];
  if (offsets[frames.length] !== cells.length) {
    throw new DataError(b + '.cells: ' + cells.length + ' cells, the counts add up to ' + offsets[frames.length]);
  }
  for (let j = 0; j < cells.length; ++j) {
    if (cells[j] >= nx * ny) throw new DataError(b + '.cells: cell ' + cells[j] + ' is outside the ' + nx + ' x ' + ny + ' grid');
  }
  const fire = {
    index: index, scenario: String(need(raw, 'scenario', path)), steps: positiveInt(need(raw, 'steps', path), path + '.steps'),
    width: Number(need(aoi, 'width_m', path + '.aoi')), height: Number(need(aoi, 'height_m', path + '.aoi')),
    nx: nx, ny: ny, cell: Number(need(grid, 'cell_m', path + '.grid')),
    firstBurn: typedArray(need(grid, 'first_burn', path + '.grid'), Uint32Array, nx * ny, path + '.grid.first_burn'),
    fim: typedArray(need(grid, 'fim_final', path + '.grid'), Float32Array, nx * ny, path + '.grid.fim_final'),
    // FARSITE-grade fires only: the cells that cannot burn (ascending indices) and the ramp's name.
    unburnable: typedArray(grid.unburnable, Uint32Array, null, path + '.grid.unburnable', true) || new Uint32Array(0),
    burntLabel: grid.burnt_label === undefined ? null : String(grid.burnt_label),
    frames: frames, counts: counts, cells: cells, offsets: offsets, keyEvery: keyEvery,
    boundaryCache: {f: -1, set: null},
  };
  if (!(fire.width > 0) || !(fire.height > 0)) throw new DataError(path + '.aoi: width_m and height_m must be positive');
  for (let j = 0; j < fire.unburnable.length; ++j) {
    const c = fire.unburnable[j];
    if (c >= nx * ny || (j > 0 && c <= fire.unburnable[j - 1])) {
      throw new DataError(path + '.grid.unburnable: cell ' + c + ' is outside the grid or out of order');
    }
  }
  return fire;
}

// Colours of the runs of a comparison (a single run keeps final.png's colours).
const kRunColours = ['#1f66c8', '#d0501a', '#7a4bb0', '#0f8a7a', '#b5179e', '#6b6b00'];

function decodeRunEntry(raw, index, fires) {
  const path = 'runs[' + index + ']';
  const steps = positiveInt(need(raw, 'steps', path), path + '.steps');
  const n = positiveInt(need(raw, 'uav_count', path), path + '.uav_count');
  const fireIndex = positiveInt(need(raw, 'fire', path), path + '.fire');
  if (fireIndex >= fires.length) throw new DataError(path + '.fire: ' + fireIndex + ' names no fire');
  const fire = fires[fireIndex];
  if (fire.steps !== steps) throw new DataError(path + '.steps: ' + steps + ', its fire has ' + fire.steps);
  const uav = need(raw, 'uav', path);
  const series = need(raw, 'series', path);
  const stride = positiveInt(need(uav, 'series_stride', path + '.uav'), path + '.uav.series_stride');
  if (stride < 1) throw new DataError(path + '.uav.series_stride: must be at least 1');
  const kept = Math.ceil(steps / stride) * n;
  const crashedList = need(uav, 'crashed_step', path + '.uav');
  if (!Array.isArray(crashedList) || crashedList.length !== n) throw new DataError(path + '.uav.crashed_step: expected ' + n + ' entries');
  const u = path + '.uav.', sr = path + '.series.';
  const run = {
    index: index, colour: kRunColours[index % kRunColours.length],
    name: String(raw.name !== undefined ? raw.name : raw.scenario),
    scenario: String(need(raw, 'scenario', path)),
    steps: steps, dt: Number(need(raw, 'dt_s', path)), n: n, fire: fire,
    dynamics: String(raw.dynamics || ''), energyModel: String(raw.energy_model || ''),
    fieldMode: String(raw.field_mode || ''), gains: String(raw.gains || ''),
    airframe: raw.airframe ? String(raw.airframe) : '', maxSpeed: Number(raw.max_speed_mps) || 0,
    start: typedArray(need(uav, 'start', path + '.uav'), Float32Array, n * 3, u + 'start'),
    p: quantised(need(uav, 'p', path + '.uav'), steps * n, u + 'p'),
    seriesStride: stride,
    v: quantised(uav.v, kept, u + 'v', true),
    sp: quantised(uav.sp, kept, u + 'sp', true),
    shaped: quantised(uav.shaped, kept, u + 'shaped', true),
    tilt: quantised(uav.tilt_deg, kept, u + 'tilt_deg', true),
    power: quantised(uav.power_w, kept, u + 'power_w', true),
    soc: quantised(uav.soc, kept, u + 'soc', true),
    crashed: Int32Array.from(crashedList, (c) => (Number.isInteger(c) && c >= 0 ? c : -1)),
    fc: typedArray(series.fc, Float32Array, steps, sr + 'fc', true),
    energy: typedArray(series.energy_j, Float32Array, steps, sr + 'energy_j', true),
    energyIdeal: typedArray(series.energy_idealised_j, Float32Array, steps, sr + 'energy_idealised_j', true),
    energyInitial: Number(series.energy_initial_j),
    summary: raw.summary || {},
  };
  for (const q of [run.p, run.v, run.sp, run.shaped]) {
    if (q && q.width !== 3) throw new DataError(path + ': a position or velocity series needs width 3');
  }
  if (!(run.dt > 0)) throw new DataError(path + '.dt_s: must be positive');
  return run;
}

// The page, decoded: its fires and its runs (format 2, docs/replay.md). Series indexed by
// step K have steps + 1 entries (K = 0 is launch).
function decodePage(raw) {
  if (need(raw, 'format') !== 2) throw new DataError('format: ' + raw.format + ' is not supported (this viewer reads format 2)');
  const firesRaw = need(raw, 'fires'), runsRaw = need(raw, 'runs');
  if (!Array.isArray(firesRaw) || !firesRaw.length) throw new DataError('fires: expected a non-empty list');
  if (!Array.isArray(runsRaw) || !runsRaw.length) throw new DataError('runs: expected a non-empty list');
  const fires = firesRaw.map((f, i) => decodeFire(f, i));
  const runs = runsRaw.map((r, i) => decodeRunEntry(r, i, fires));
  return {title: String(raw.title !== undefined ? raw.title : runs.map((r) => r.name).join(' vs ')), fires: fires, runs: runs};
}

// The data JSON: the text of #replay-data, followed by that of any further JSON script
// blocks with the attribute data-replay-part, in document order (a writer
// may split the JSON into ~1 MB blocks: Chromium parses many small blocks much faster
// than one 20 MB one).
function dataText() {
  const parts = document.querySelectorAll('script[type="application/json"][data-replay-part]');
  const first = el('replay-data').textContent;
  return parts.length ? first + Array.from(parts, (p) => p.textContent).join('') : first;
}

// ---------------------------------------------------------------- run queries
function isDown(run, u, K) {
  const c = run.crashed[u];
  return c >= 0 && K >= c;
}

// Position of UAV u at step K (beyond the run: its last) into out[0..2].
function positionAt(run, u, K, out) {
  if (K <= 0) {
    out[0] = run.start[u * 3]; out[1] = run.start[u * 3 + 1]; out[2] = run.start[u * 3 + 2];
    return out;
  }
  const i = ((Math.min(K, run.steps) - 1) * run.n + u) * 3, q = run.p, c = q.codes;
  out[0] = q.offset[0] + q.scale[0] * c[i];
  out[1] = q.offset[1] + q.scale[1] * c[i + 1];
  out[2] = q.offset[2] + q.scale[2] * c[i + 2];
  return out;
}

// The row of a per-UAV series at step K (kept every seriesStride steps: the last kept at or
// before K), or -1 at launch.
function seriesRow(run, u, K) {
  if (K <= 0) return -1;
  return Math.floor((Math.min(K, run.steps) - 1) / run.seriesStride) * run.n + u;
}

// Vector series q (width 3) of UAV u at step K into out (NaN at launch or when absent).
function vectorAt(run, q, u, K, out) {
  const row = seriesRow(run, u, K);
  if (!q || row < 0) { out[0] = out[1] = out[2] = NaN; return out; }
  for (let c = 0; c < 3; ++c) out[c] = qValue(q, row * 3 + c);
  return out;
}

// The velocity flown (a kinematic fleet flies its setpoint: kept once) and the shaped
// setpoint (without setpoint shaping: the raw one).
function velocitySeries(run) { return run.v || run.sp; }
function shapedSeries(run) { return run.shaped || run.sp; }

// Index of the boundary frame shown at step K (last with frame_steps <= K), or -1.
function frameAt(fire, K) {
  let lo = 0, hi = fire.frames.length;  // first frame with frame_steps > K
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (fire.frames[mid] <= K) lo = mid + 1; else hi = mid;
  }
  return lo - 1;
}

// The cells of boundary frame f, as a Set: rebuilt from its keyframe, or carried on from
// the frame last asked for when that lies between them (playback asks in order).
function boundaryCells(fire, f) {
  const cache = fire.boundaryCache;
  if (cache.f === f) return cache.set;
  let g = f - f % fire.keyEvery;
  let set = new Set();
  if (cache.f >= g && cache.f < f) {
    g = cache.f + 1;
    set = cache.set;
  }
  for (; g <= f; ++g) {
    const o = fire.offsets[g], removed = fire.counts[2 * g], added = fire.counts[2 * g + 1];
    if (g % fire.keyEvery === 0) set.clear();
    for (let j = o; j < o + removed; ++j) set.delete(fire.cells[j]);
    for (let j = o + removed; j < o + removed + added; ++j) set.add(fire.cells[j]);
  }
  cache.f = f;
  cache.set = set;
  return set;
}

// The boundary cells at step K that no live UAV of `run` covers (a point is covered when it
// lies within the horizontal coverage radius = altitude of a UAV, sim::MeasureCoverage), and
// how many cells the boundary has. A Set of cell indices.
const kScratch64 = new Float64Array(3);
function uncoveredCells(run, K) {
  const fire = run.fire, out = new Set(), pos = kScratch64;
  const f = frameAt(fire, K);
  if (f < 0) return {cells: out, total: 0};
  const cells = boundaryCells(fire, f);
  const live = [];
  for (let u = 0; u < run.n; ++u) {
    if (isDown(run, u, K)) continue;
    positionAt(run, u, K, pos);
    if (Number.isFinite(pos[0]) && Number.isFinite(pos[1]) && pos[2] > 0) live.push(pos[0], pos[1], pos[2] * pos[2]);
  }
  const nx = fire.nx, cell = fire.cell;
  for (const c of cells) {
    const ix = c % nx, iy = (c - ix) / nx;
    const x = (ix + 0.5) * cell, y = (iy + 0.5) * cell;
    let covered = false;
    for (let j = 0; j < live.length; j += 3) {
      const dx = x - live[j], dy = y - live[j + 1];
      if (dx * dx + dy * dy <= live[j + 2]) { covered = true; break; }
    }
    if (!covered) out.add(c);
  }
  return {cells: out, total: cells.size};
}

// A per-step series (length steps + 1, NaN where unknown) of UAV u: f(run, u, K) for K >= 1,
// `at0` at launch.
function uavSeries(run, u, at0, f) {
  const out = new Float32Array(run.steps + 1);
  out[0] = at0;
  for (let K = 1; K <= run.steps; ++K) out[K] = f(K);
  return out;
}

// A quantised scalar series of UAV u per step.
function scalarSeries(run, q, u, at0) {
  return uavSeries(run, u, at0, (K) => qValue(q, seriesRow(run, u, K)));
}

// The 3-D norm of a vector series of UAV u per step.
function normSeries(run, q, u, at0) {
  const v = new Float64Array(3);
  return uavSeries(run, u, at0, (K) => { vectorAt(run, q, u, K, v); return Math.hypot(v[0], v[1], v[2]); });
}

function altitudeSeries(run, u) {
  const p = new Float32Array(3);
  return uavSeries(run, u, run.start[u * 3 + 2], (K) => positionAt(run, u, K, p)[2]);
}

function stepSeries(arr, steps, at0) {
  const out = new Float32Array(steps + 1);
  out[0] = at0;
  if (arr) out.set(arr, 1); else out.fill(NaN);
  return out;
}

// ---------------------------------------------------------------- formatting
function fmtTime(s) {
  const whole = Math.round(s);
  const h = Math.floor(whole / 3600), m = Math.floor((whole % 3600) / 60), sec = whole % 60;
  const clock = (h > 0 ? h + ':' + String(m).padStart(2, '0') : String(m)) + ':' + String(sec).padStart(2, '0');
  const secText = Number.isInteger(s) ? String(s) : s.toFixed(1);
  return secText + ' s (' + clock + ')';
}
function fmtNum(v, digits, unit) {
  return Number.isFinite(v) ? v.toFixed(digits) + (unit ? ' ' + unit : '') : '\u2013';
}
function fmtMJ(j) { return fmtNum(j / 1e6, 2, 'MJ'); }
function niceCeil(v) {
  if (!(v > 0) || !Number.isFinite(v)) return 1;
  const e = Math.pow(10, Math.floor(Math.log10(v)));
  for (const m of [1, 1.2, 1.5, 2, 2.5, 3, 4, 5, 6, 8, 10]) if (m * e >= v * 0.9999) return m * e;
  return 10 * e;
}
function seriesMax(arr) {
  let m = -Infinity;
  for (let i = 0; i < arr.length; ++i) if (arr[i] > m) m = arr[i];
  return m;
}
function compact(v) {
  if (v === 0) return '0';
  const a = Math.abs(v);
  if (a >= 1e6) return (v / 1e6).toPrecision(3).replace(/\.?0+$/, '') + 'M';
  if (a >= 1e4) return (v / 1e3).toPrecision(3).replace(/\.?0+$/, '') + 'k';
  return String(Number(v.toPrecision(3)));
}

// Tick values over [lo, hi]: multiples of the smallest step in {1, 2, 2.5, 5} x 10^k that
// gives at most maxTicks ticks (at least 2 when the range allows).
function niceStep(lo, hi, maxTicks) {
  const span = hi - lo;
  if (!(span > 0) || !Number.isFinite(span)) return 1;
  const raw = span / Math.max(1, maxTicks);
  const e = Math.pow(10, Math.floor(Math.log10(raw)));
  for (const m of [1, 2, 2.5, 5, 10]) if (m * e >= raw * (1 - 1e-9)) return m * e;
  return 10 * e;
}
function niceTicks(lo, hi, maxTicks) {
  const step = niceStep(lo, hi, maxTicks);
  const out = [];
  for (let i = Math.ceil(lo / step - 1e-9); i * step <= hi + step * 1e-9; ++i) out.push(Number((i * step).toPrecision(12)));
  return out;
}
// A tick's label: as many decimals as the step needs (2.5 x 10^k needs one more).
function tickLabel(v, step) {
  const decimals = Math.max(0, -Math.floor(Math.log10(step) + 1e-9) + (Math.abs(step / Math.pow(10, Math.floor(Math.log10(step) + 1e-9)) - 2.5) < 1e-9 ? 1 : 0));
  if (Math.abs(v) >= 1e4 && step >= 1000) return compact(v);
  return v.toFixed(Math.min(6, decimals));
}
