// firetrack replay viewer (docs/design.md section 18), part 1 of 4: constants, decoding the run
// (format 1: base64 little-endian typed arrays, docs/replay.md), queries on it, formatting.
// The four parts (data.js, map.js, charts.js, page.js) hold declarations, and page.js ends
// by starting the page; replay/replay.cpp inlines them, in that order, into one strict-mode
// function in one classic script after the data elements, so they share its scope.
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

// The run, decoded. Series indexed by step K have steps + 1 entries (K = 0 is launch).
function decodeRun(raw) {
  if (need(raw, 'format') !== 1) throw new DataError('format: ' + raw.format + ' is not supported (this viewer reads format 1)');
  const steps = positiveInt(need(raw, 'steps'), 'steps');
  const n = positiveInt(need(raw, 'uav_count'), 'uav_count');
  const dt = Number(need(raw, 'dt_s'));
  const aoi = need(raw, 'aoi');
  const grid = need(raw, 'grid');
  const nx = positiveInt(need(grid, 'nx', 'grid'), 'grid.nx');
  const ny = positiveInt(need(grid, 'ny', 'grid'), 'grid.ny');
  const boundary = need(raw, 'boundary');
  const uav = need(raw, 'uav');
  const series = need(raw, 'series');
  const frames = typedArray(need(boundary, 'frame_steps', 'boundary'), Uint32Array, null, 'boundary.frame_steps');
  // Kept frames as cell indices (iy * nx + ix): every keyframe_every-th whole, the others
  // as the cells they lost, then those they gained, against the frame before.
  const counts = typedArray(need(boundary, 'counts', 'boundary'), Uint32Array, 2 * frames.length, 'boundary.counts');
  const cells = typedArray(need(boundary, 'cells', 'boundary'), Uint32Array, null, 'boundary.cells');
  const keyEvery = positiveInt(need(boundary, 'keyframe_every', 'boundary'), 'boundary.keyframe_every');
  if (keyEvery < 1) throw new DataError('boundary.keyframe_every: must be at least 1');
  const offsets = new Uint32Array(frames.length + 1);
  for (let f = 0; f < frames.length; ++f) offsets[f + 1] = offsets[f] + counts[2 * f] + counts[2 * f + 1];
  if (offsets[frames.length] !== cells.length) {
    throw new DataError('boundary.cells: ' + cells.length + ' cells, the counts add up to ' + offsets[frames.length]);
  }
  for (let j = 0; j < cells.length; ++j) {
    if (cells[j] >= nx * ny) throw new DataError('boundary.cells: cell ' + cells[j] + ' is outside the ' + nx + ' x ' + ny + ' grid');
  }
  const crashedList = need(uav, 'crashed_step', 'uav');
  if (!Array.isArray(crashedList) || crashedList.length !== n) throw new DataError('uav.crashed_step: expected ' + n + ' entries');
  const perStep = steps * n;
  const run = {
    title: String(raw.title !== undefined ? raw.title : raw.scenario),
    scenario: String(need(raw, 'scenario')),
    steps: steps, dt: dt, n: n,
    dynamics: String(raw.dynamics || ''),
    energyModel: String(raw.energy_model || ''),
    airframe: raw.airframe ? String(raw.airframe) : '',
    width: Number(need(aoi, 'width_m', 'aoi')),
    height: Number(need(aoi, 'height_m', 'aoi')),
    nx: nx, ny: ny, cell: Number(need(grid, 'cell_m', 'grid')),
    firstBurn: typedArray(need(grid, 'first_burn', 'grid'), Uint32Array, nx * ny, 'grid.first_burn'),
    fim: typedArray(need(grid, 'fim_final', 'grid'), Float32Array, nx * ny, 'grid.fim_final'),
    frames: frames, counts: counts, cells: cells, offsets: offsets, keyEvery: keyEvery,
    boundaryCache: {f: -1, set: null},
    start: typedArray(need(uav, 'start', 'uav'), Float32Array, n * 3, 'uav.start'),
    p: typedArray(need(uav, 'p', 'uav'), Float32Array, perStep * 3, 'uav.p'),
    speed: typedArray(uav.speed_mps, Float32Array, perStep, 'uav.speed_mps', true),
    speedSp: typedArray(uav.speed_sp_mps, Float32Array, perStep, 'uav.speed_sp_mps', true),
    tilt: typedArray(uav.tilt_deg, Float32Array, perStep, 'uav.tilt_deg', true),
    power: typedArray(uav.power_w, Float32Array, perStep, 'uav.power_w', true),
    soc: typedArray(uav.soc, Float32Array, perStep, 'uav.soc', true),
    crashed: Int32Array.from(crashedList, (c) => (Number.isInteger(c) && c >= 0 ? c : -1)),
    fc: typedArray(series.fc, Float32Array, steps, 'series.fc', true),
    energy: typedArray(series.energy_j, Float32Array, steps, 'series.energy_j', true),
    energyIdeal: typedArray(series.energy_idealised_j, Float32Array, steps, 'series.energy_idealised_j', true),
    energyInitial: Number(series.energy_initial_j),
    summary: raw.summary || {},
  };
  if (!(run.width > 0) || !(run.height > 0)) throw new DataError('aoi: width_m and height_m must be positive');
  if (!(run.dt > 0)) throw new DataError('dt_s: must be positive');
  return run;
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

// Position of UAV u at step K into out[0..2].
function positionAt(run, u, K, out) {
  const a = K === 0 ? run.start : run.p;
  const i = K === 0 ? u * 3 : ((K - 1) * run.n + u) * 3;
  out[0] = a[i]; out[1] = a[i + 1]; out[2] = a[i + 2];
  return out;
}

// Index of the boundary frame shown at step K (last with frame_steps <= K), or -1.
function frameAt(run, K) {
  let lo = 0, hi = run.frames.length;  // first frame with frame_steps > K
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (run.frames[mid] <= K) lo = mid + 1; else hi = mid;
  }
  return lo - 1;
}

// The cells of boundary frame f, as a Set: rebuilt from its keyframe, or carried on from
// the frame last asked for when that lies between them (playback asks in order).
function boundaryCells(run, f) {
  const cache = run.boundaryCache;
  if (cache.f === f) return cache.set;
  let g = f - f % run.keyEvery;
  let set = new Set();
  if (cache.f >= g && cache.f < f) {
    g = cache.f + 1;
    set = cache.set;
  }
  for (; g <= f; ++g) {
    const o = run.offsets[g], removed = run.counts[2 * g], added = run.counts[2 * g + 1];
    if (g % run.keyEvery === 0) set.clear();
    for (let j = o; j < o + removed; ++j) set.delete(run.cells[j]);
    for (let j = o + removed; j < o + removed + added; ++j) set.add(run.cells[j]);
  }
  cache.f = f;
  cache.set = set;
  return set;
}

// A per-step series (length steps + 1, NaN where unknown) from an array laid out
// [k][uav] with `width` values per UAV, taking component `c`; `at0` is K = 0's value.
function uavSeries(run, arr, u, width, c, at0) {
  const out = new Float32Array(run.steps + 1);
  out[0] = at0;
  const stride = run.n * width;
  for (let k = 0, i = u * width + c; k < run.steps; ++k, i += stride) out[k + 1] = arr[i];
  return out;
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
