// firetrack replay viewer (DESIGN section 18). A classic script, inlined into replay.html
// after the data block (the JSON script element #replay-data): it decodes the
// run (format 1, base64 little-endian typed arrays), draws the map on a canvas and the
// time series in the side panel, and redraws only when the step, the view or a layer
// changes (a requestAnimationFrame loop while playing). Nothing is fetched.
(function () {
  'use strict';

  // ---------------------------------------------------------------- constants
  const kNever = 4294967295;        // first_burn of a cell that never burns
  const kTrackSteps = 300;          // tracks show the last kTrackSteps steps, fading with age
  const kTrackChunkSteps = 20;      // a track is stroked in chunks of this many steps
  const kPickRadiusPx = 14;         // a click this close [CSS px] to a UAV picks it
  const kClickSlopPx = 4;           // a drag shorter than this [CSS px] is a click
  const kZoomMin = 0.5;             // relative to the fit of the whole AOI
  const kZoomMax = 80;
  const kMargin = {left: 58, right: 16, top: 24, bottom: 38};  // map axes [CSS px]

  // final.png's colours (io/fire_figure.cpp).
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

  // ---------------------------------------------------------------- burnt-area raster
  // One nx x ny image (row 0 = north) rebuilt per step from per-cell first-burn steps and
  // colours precomputed in image order: pixel = colour if first_burn <= K else transparent.
  class BurntLayer {
    constructor(run) {
      const {nx, ny, fim, firstBurn} = run;
      this.canvas = document.createElement('canvas');
      this.canvas.width = Math.max(1, nx);
      this.canvas.height = Math.max(1, ny);
      this.ctx = this.canvas.getContext('2d');
      this.image = this.ctx.createImageData(this.canvas.width, this.canvas.height);
      this.pixels = new Uint32Array(this.image.data.buffer);
      this.first = new Uint32Array(nx * ny);
      this.colour = new Uint32Array(nx * ny);
      this.shownStep = -1;
      let lo = Infinity, hi = -Infinity;
      for (let i = 0; i < fim.length; ++i) {
        const v = fim[i];
        if (v > 0 && Number.isFinite(v)) { const l = Math.log(v); if (l < lo) lo = l; if (l > hi) hi = l; }
      }
      const span = hi - lo;
      const lut = new Uint32Array(256);  // ramp in 256 steps, as 0xAABBGGRR (little-endian RGBA)
      for (let j = 0; j < 256; ++j) {
        const u = (j / 255) * (kFireRamp.length - 1);
        const i = Math.min(Math.floor(u), kFireRamp.length - 2), f = u - i;
        const c = kFireRamp[i].map((x, ch) => Math.round(x + f * (kFireRamp[i + 1][ch] - x)));
        lut[j] = kLittleEndian ? ((255 << 24) | (c[2] << 16) | (c[1] << 8) | c[0]) >>> 0
                               : ((c[0] << 24) | (c[1] << 16) | (c[2] << 8) | 255) >>> 0;
      }
      const first = this.first, colour = this.colour;
      const scale = span > 0 ? 255 / span : 0;
      for (let iy = 0; iy < ny; ++iy) {
        const row = (ny - 1 - iy) * nx;
        for (let ix = 0, src = iy * nx; ix < nx; ++ix, ++src) {
          const v = fim[src];
          const j = !(v > 0) ? 0 : v === Infinity ? 255 : span > 0 ? Math.round((Math.log(v) - lo) * scale) : 128;
          first[row + ix] = firstBurn[src];
          colour[row + ix] = lut[j];
        }
      }
    }
    update(K) {
      if (K === this.shownStep) return;
      const {first, colour, pixels} = this;
      for (let i = 0; i < first.length; ++i) pixels[i] = first[i] <= K ? colour[i] : 0;
      this.ctx.putImageData(this.image, 0, 0);
      this.shownStep = K;
    }
  }

  // ---------------------------------------------------------------- map
  class MapView {
    constructor(canvas, run, state) {
      this.canvas = canvas;
      this.ctx = canvas.getContext('2d');
      this.run = run;
      this.state = state;
      this.burnt = new BurntLayer(run);
      this.dpr = 1;
      this.zoom = 1;
      this.cx = run.width / 2;   // world point at the plot centre [m]
      this.cy = run.height / 2;
      this.pos = new Float32Array(3);
      this.resize();
    }
    resize() {
      const dpr = window.devicePixelRatio || 1;
      const w = Math.max(1, Math.round(this.canvas.clientWidth * dpr));
      const h = Math.max(1, Math.round(this.canvas.clientHeight * dpr));
      const changed = w !== this.canvas.width || h !== this.canvas.height || dpr !== this.dpr;
      if (changed) { this.canvas.width = w; this.canvas.height = h; this.dpr = dpr; }
      const m = kMargin;
      this.plot = {x0: m.left * dpr, y0: m.top * dpr, x1: w - m.right * dpr, y1: h - m.bottom * dpr};
      const pw = Math.max(1, this.plot.x1 - this.plot.x0), ph = Math.max(1, this.plot.y1 - this.plot.y0);
      this.fitPpm = Math.min(pw / this.run.width, ph / this.run.height);
      this.updateTransform();
      return changed;
    }
    updateTransform() {
      this.ppm = this.fitPpm * this.zoom;
      const pcx = (this.plot.x0 + this.plot.x1) / 2, pcy = (this.plot.y0 + this.plot.y1) / 2;
      this.ox = pcx - this.cx * this.ppm;
      this.oy = pcy + this.cy * this.ppm;
    }
    // World [m] -> canvas backing-store pixels (y up in the world is up on screen).
    toCanvas(x, y) { return {x: this.ox + x * this.ppm, y: this.oy - y * this.ppm}; }
    toWorld(px, py) { return {x: (px - this.ox) / this.ppm, y: (this.oy - py) / this.ppm}; }
    resetView() { this.zoom = 1; this.cx = this.run.width / 2; this.cy = this.run.height / 2; this.updateTransform(); }
    zoomAbout(px, py, factor) {
      const w = this.toWorld(px, py);
      this.zoom = Math.min(kZoomMax, Math.max(kZoomMin, this.zoom * factor));
      this.ppm = this.fitPpm * this.zoom;
      const pcx = (this.plot.x0 + this.plot.x1) / 2, pcy = (this.plot.y0 + this.plot.y1) / 2;
      this.cx = w.x - (px - pcx) / this.ppm;
      this.cy = w.y + (py - pcy) / this.ppm;
      this.updateTransform();
    }
    panBy(dx, dy) { this.cx -= dx / this.ppm; this.cy += dy / this.ppm; this.updateTransform(); }

    // The UAV nearest to canvas point (px, py) within maxPx, or -1.
    uavNear(px, py, maxPx) {
      let best = -1, bestD = maxPx;
      for (let u = 0; u < this.run.n; ++u) {
        positionAt(this.run, u, this.state.step, this.pos);
        const c = this.toCanvas(this.pos[0], this.pos[1]);
        const d = Math.hypot(c.x - px, c.y - py);
        if (d <= bestD) { bestD = d; best = u; }
      }
      return best;
    }

    draw() {
      const {ctx, run, state, dpr, plot} = this;
      const K = state.step, L = state.layers;
      const W = this.canvas.width, H = this.canvas.height;
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.fillStyle = kColour.background;
      ctx.fillRect(0, 0, W, H);
      ctx.save();
      ctx.beginPath();
      ctx.rect(plot.x0, plot.y0, plot.x1 - plot.x0, plot.y1 - plot.y0);
      ctx.clip();
      ctx.fillStyle = kColour.outside;
      ctx.fillRect(plot.x0, plot.y0, plot.x1 - plot.x0, plot.y1 - plot.y0);
      const a0 = this.toCanvas(0, run.height), a1 = this.toCanvas(run.width, 0);
      ctx.fillStyle = kColour.background;
      ctx.fillRect(a0.x, a0.y, a1.x - a0.x, a1.y - a0.y);
      const tick = this.tickStep();
      this.drawGrid(tick, a0, a1);

      const pos = this.pos;
      // Coverage discs under the burnt cells (they tint only unburnt ground), as final.png.
      if (L.circles) {
        ctx.fillStyle = kColour.coverageFill;
        ctx.beginPath();
        for (let u = 0; u < run.n; ++u) this.coveragePath(u, K);
        ctx.fill();
      }
      if (L.burnt && K > 0) {
        this.burnt.update(K);
        ctx.imageSmoothingEnabled = false;
        const g0 = this.toCanvas(0, run.ny * run.cell), g1 = this.toCanvas(run.nx * run.cell, 0);
        ctx.drawImage(this.burnt.canvas, g0.x, g0.y, g1.x - g0.x, g1.y - g0.y);
      }
      if (L.tracks) this.drawTracks(K);
      if (L.circles) {
        ctx.strokeStyle = kColour.coverageStroke;
        ctx.lineWidth = 1.5 * dpr;
        ctx.beginPath();
        for (let u = 0; u < run.n; ++u) this.coveragePath(u, K);
        ctx.stroke();
      }
      if (L.boundary) this.drawBoundary(K);
      if (L.uavs) this.drawUavs(K);
      ctx.restore();

      // Frames: the plot's edge light, the AOI's dark; then ticks and labels.
      ctx.lineWidth = 1 * dpr;
      ctx.strokeStyle = '#cccccc';
      ctx.strokeRect(plot.x0 + 0.5, plot.y0 + 0.5, plot.x1 - plot.x0 - 1, plot.y1 - plot.y0 - 1);
      ctx.save();
      ctx.beginPath();
      ctx.rect(plot.x0, plot.y0, plot.x1 - plot.x0, plot.y1 - plot.y0);
      ctx.clip();
      ctx.strokeStyle = kColour.frame;
      ctx.strokeRect(Math.round(a0.x) + 0.5, Math.round(a0.y) + 0.5, Math.round(a1.x - a0.x) - 1, Math.round(a1.y - a0.y) - 1);
      ctx.restore();
      this.drawAxes(tick, a0, a1);
    }

    tickStep() {
      // 500 m as in final.png; finer when zoomed in so that ticks stay a few hundred px apart.
      const steps = [500, 250, 100, 50, 25, 10, 5, 2, 1];
      let s = steps[0];
      for (const c of steps) { s = c; if (c * this.ppm <= 260 * this.dpr) break; }
      return s;
    }

    drawGrid(tick, a0, a1) {
      const {ctx, run} = this;
      ctx.strokeStyle = kColour.grid;
      ctx.lineWidth = 1 * this.dpr;
      ctx.beginPath();
      for (let x = tick; x < run.width; x += tick) {
        const px = Math.round(this.ox + x * this.ppm) + 0.5;
        ctx.moveTo(px, a0.y); ctx.lineTo(px, a1.y);
      }
      for (let y = tick; y < run.height; y += tick) {
        const py = Math.round(this.oy - y * this.ppm) + 0.5;
        ctx.moveTo(a0.x, py); ctx.lineTo(a1.x, py);
      }
      ctx.stroke();
    }

    // Tick numbers [m] along the AOI's left and bottom edges (the plot's, when those are
    // out of view).
    drawAxes(tick, a0, a1) {
      const {ctx, run, dpr, plot} = this;
      const left = Math.min(plot.x1, Math.max(plot.x0, a0.x));
      const bottom = Math.max(plot.y0, Math.min(plot.y1, a1.y));
      ctx.fillStyle = kColour.axisText;
      ctx.strokeStyle = kColour.frame;
      ctx.font = (11 * dpr) + 'px system-ui, sans-serif';
      ctx.lineWidth = 1 * dpr;
      const label = (v) => String(Math.round(v * 100) / 100);
      const w0 = this.toWorld(plot.x0, plot.y1), w1 = this.toWorld(plot.x1, plot.y0);
      ctx.textAlign = 'center'; ctx.textBaseline = 'top';
      ctx.beginPath();
      for (let x = Math.max(0, Math.ceil(w0.x / tick) * tick); x <= Math.min(run.width, w1.x) + 1e-9; x += tick) {
        const px = Math.round(this.ox + x * this.ppm) + 0.5;
        ctx.moveTo(px, bottom); ctx.lineTo(px, bottom + 4 * dpr);
        ctx.fillText(label(x), px, bottom + 6 * dpr);
      }
      ctx.textAlign = 'right'; ctx.textBaseline = 'middle';
      for (let y = Math.max(0, Math.ceil(w0.y / tick) * tick); y <= Math.min(run.height, w1.y) + 1e-9; y += tick) {
        const py = Math.round(this.oy - y * this.ppm) + 0.5;
        ctx.moveTo(left, py); ctx.lineTo(left - 4 * dpr, py);
        ctx.fillText(label(y), left - 6 * dpr, py);
      }
      ctx.stroke();
      const midX = (Math.max(plot.x0, a0.x) + Math.min(plot.x1, a1.x)) / 2;
      const midY = (Math.max(plot.y0, a0.y) + Math.min(plot.y1, a1.y)) / 2;
      ctx.textAlign = 'center'; ctx.textBaseline = 'top';
      ctx.fillText('x [m]', midX, Math.min(this.canvas.height - 14 * dpr, bottom + 21 * dpr));
      ctx.save();
      ctx.translate(Math.max(10 * dpr, left - 46 * dpr), midY);
      ctx.rotate(-Math.PI / 2);
      ctx.textBaseline = 'middle';
      ctx.fillText('y [m]', 0, 0);
      ctx.restore();
    }

    coveragePath(u, K) {
      if (isDown(this.run, u, K)) return;
      const p = positionAt(this.run, u, K, this.pos);
      const r = p[2] * this.ppm;  // coverage radius = altitude
      if (!(r > 0) || !Number.isFinite(p[0]) || !Number.isFinite(p[1])) return;
      const c = this.toCanvas(p[0], p[1]);
      this.ctx.moveTo(c.x + r, c.y);
      this.ctx.arc(c.x, c.y, r, 0, 2 * Math.PI);
    }

    drawTracks(K) {
      const {ctx, run} = this;
      const first = Math.max(0, K - kTrackSteps);
      if (K <= first) return;
      ctx.lineWidth = 1.2 * this.dpr;
      ctx.lineJoin = 'round';
      const [r, g, b] = kColour.track;
      const p = this.pos;
      // Oldest chunk first; alpha falls linearly with the age of the chunk's newest step.
      for (let c0 = first; c0 < K; c0 += kTrackChunkSteps) {
        const c1 = Math.min(K, c0 + kTrackChunkSteps);
        const age = K - c1;
        ctx.strokeStyle = 'rgba(' + r + ',' + g + ',' + b + ',' + (0.8 * (1 - age / kTrackSteps)).toFixed(3) + ')';
        ctx.beginPath();
        for (let u = 0; u < run.n; ++u) {
          for (let k = c0; k <= c1; ++k) {
            positionAt(run, u, k, p);
            const x = this.ox + p[0] * this.ppm, y = this.oy - p[1] * this.ppm;
            if (k === c0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
          }
        }
        ctx.stroke();
      }
    }

    drawBoundary(K) {
      const {ctx, run, dpr} = this;
      const f = frameAt(run, K);
      if (f < 0) return;
      const cells = boundaryCells(run, f);
      const scale = run.cell * this.ppm;
      const dot = (radius) => {
        ctx.beginPath();
        for (const c of cells) {
          const ix = c % run.nx, iy = (c - ix) / run.nx;
          const x = this.ox + (ix + 0.5) * scale, y = this.oy - (iy + 0.5) * scale;
          ctx.moveTo(x + radius, y);
          ctx.arc(x, y, radius, 0, 2 * Math.PI);
        }
        ctx.fill();
      };
      // All halos first, so that a chain of dots reads as one outlined red line.
      ctx.fillStyle = kColour.halo; dot(3.4 * dpr);
      ctx.fillStyle = kColour.boundary; dot(2.4 * dpr);
    }

    drawUavs(K) {
      const {ctx, run, dpr, state} = this;
      const p = this.pos;
      for (let u = 0; u < run.n; ++u) {
        positionAt(run, u, K, p);
        if (!Number.isFinite(p[0]) || !Number.isFinite(p[1])) continue;
        const c = this.toCanvas(p[0], p[1]);
        if (isDown(run, u, K)) {
          const h = 5 * dpr;
          ctx.lineCap = 'round';
          ctx.strokeStyle = kColour.halo; ctx.lineWidth = 4 * dpr;
          ctx.beginPath();
          ctx.moveTo(c.x - h, c.y - h); ctx.lineTo(c.x + h, c.y + h);
          ctx.moveTo(c.x - h, c.y + h); ctx.lineTo(c.x + h, c.y - h);
          ctx.stroke();
          ctx.strokeStyle = kColour.crashed; ctx.lineWidth = 2 * dpr;
          ctx.stroke();
          ctx.lineCap = 'butt';
        } else {
          ctx.fillStyle = kColour.halo;
          ctx.beginPath(); ctx.arc(c.x, c.y, 4.5 * dpr, 0, 2 * Math.PI); ctx.fill();
          ctx.fillStyle = kColour.uav;
          ctx.beginPath(); ctx.arc(c.x, c.y, 3.5 * dpr, 0, 2 * Math.PI); ctx.fill();
        }
        if (u === state.picked) {
          ctx.strokeStyle = kColour.halo; ctx.lineWidth = 4 * dpr;
          ctx.beginPath(); ctx.arc(c.x, c.y, 9 * dpr, 0, 2 * Math.PI); ctx.stroke();
          ctx.strokeStyle = kColour.picked; ctx.lineWidth = 2 * dpr;
          ctx.stroke();
        }
      }
    }
  }

  // ---------------------------------------------------------------- charts
  // A small time-series chart over K = 0..steps with a cursor line at the current step.
  // The axes and lines are drawn once into an offscreen canvas; a cursor move copies it
  // and adds the cursor. The element carries data-series=key.
  class Chart {
    constructor(parent, opts) {
      this.opts = opts;
      this.el = document.createElement('div');
      this.el.className = 'chart' + (opts.tall ? ' tall' : '');
      this.el.dataset.series = opts.key;
      const head = document.createElement('div');
      head.className = 'chart-head';
      const title = document.createElement('span');
      title.className = 'title';
      title.textContent = opts.title;
      this.value = document.createElement('span');
      this.value.className = 'value mono';
      head.appendChild(title);
      head.appendChild(this.value);
      this.el.appendChild(head);
      if (opts.series.some((s) => s.label)) {
        const keys = document.createElement('div');
        keys.className = 'chart-keys';
        for (const s of opts.series) {
          if (!s.label) continue;
          const key = document.createElement('i');
          key.className = 'key' + (s.dash ? ' dashed' : '');
          key.style[s.dash ? 'borderTopColor' : 'background'] = s.colour;
          keys.appendChild(key);
          keys.appendChild(document.createTextNode(s.label));
        }
        this.el.appendChild(keys);
      }
      this.canvas = document.createElement('canvas');
      this.el.appendChild(this.canvas);
      parent.appendChild(this.el);
      this.ctx = this.canvas.getContext('2d');
      this.back = document.createElement('canvas');
      this.backCtx = this.back.getContext('2d');
      this.steps = opts.steps;
      this.dpr = 1;
      this.dirty = true;
    }
    remove() { this.el.remove(); }
    resize() {
      const dpr = window.devicePixelRatio || 1;
      const w = Math.max(1, Math.round(this.canvas.clientWidth * dpr));
      const h = Math.max(1, Math.round(this.canvas.clientHeight * dpr));
      if (w !== this.canvas.width || h !== this.canvas.height || dpr !== this.dpr) {
        this.canvas.width = this.back.width = w;
        this.canvas.height = this.back.height = h;
        this.dpr = dpr;
        this.dirty = true;
      }
    }
    xOf(K) { return this.px0 + (this.steps > 0 ? K / this.steps : 0) * (this.px1 - this.px0); }
    yOf(v) { return this.py1 - (v - this.yMin) / (this.yMax - this.yMin) * (this.py1 - this.py0); }
    renderBack() {
      const ctx = this.backCtx, dpr = this.dpr, o = this.opts;
      const w = this.back.width, h = this.back.height;
      this.px0 = 34 * dpr; this.px1 = w - 6 * dpr; this.py0 = 4 * dpr; this.py1 = h - 13 * dpr;
      this.yMin = o.yMin;
      this.yMax = o.yMax !== undefined ? o.yMax : niceCeil(Math.max(...o.series.map((s) => seriesMax(s.values))));
      if (!(this.yMax > this.yMin)) this.yMax = this.yMin + 1;
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.fillStyle = '#ffffff';
      ctx.fillRect(0, 0, w, h);
      ctx.strokeStyle = '#e6e6e6';
      ctx.lineWidth = 1 * dpr;
      ctx.beginPath();
      for (const f of [0.5]) { const y = Math.round(this.yOf(this.yMin + f * (this.yMax - this.yMin))) + 0.5; ctx.moveTo(this.px0, y); ctx.lineTo(this.px1, y); }
      ctx.stroke();
      ctx.strokeStyle = '#bbbbbb';
      ctx.strokeRect(this.px0 + 0.5, this.py0 + 0.5, this.px1 - this.px0 - 1, this.py1 - this.py0 - 1);
      ctx.fillStyle = '#666666';
      ctx.font = (10 * dpr) + 'px system-ui, sans-serif';
      ctx.textAlign = 'right'; ctx.textBaseline = 'middle';
      const yl = o.yLabel || compact;
      ctx.fillText(yl(this.yMax), this.px0 - 3 * dpr, this.py0 + 4 * dpr);
      ctx.fillText(yl(this.yMin), this.px0 - 3 * dpr, this.py1 - 3 * dpr);
      ctx.textBaseline = 'top';
      const T = this.steps * o.dt;
      for (const f of [0, 0.25, 0.5, 0.75, 1]) {
        ctx.textAlign = f === 0 ? 'left' : f === 1 ? 'right' : 'center';
        ctx.fillText(compact(f * T) + (f === 1 ? ' s' : ''), this.xOf(f * this.steps), this.py1 + 2 * dpr);
      }
      ctx.save();
      ctx.beginPath();
      ctx.rect(this.px0, this.py0, this.px1 - this.px0, this.py1 - this.py0);
      ctx.clip();
      ctx.lineJoin = 'round';
      for (const s of o.series) {
        ctx.strokeStyle = s.colour;
        ctx.lineWidth = (s.width || 1.3) * dpr;
        ctx.setLineDash(s.dash ? [4 * dpr, 3 * dpr] : []);
        ctx.beginPath();
        this.tracePath(ctx, s.values);
        ctx.stroke();
      }
      ctx.restore();
      ctx.setLineDash([]);
      this.dirty = false;
    }
    // The polyline of v (NaN = gap). With more than two values per device pixel column,
    // each column is reduced to its first, lowest, highest and last value, which looks the
    // same and strokes far faster.
    tracePath(ctx, v) {
      let pen = false;
      if (v.length <= 2 * (this.px1 - this.px0)) {
        for (let K = 0; K < v.length; ++K) {
          if (!Number.isFinite(v[K])) { pen = false; continue; }
          const x = this.xOf(K), y = this.yOf(v[K]);
          if (pen) ctx.lineTo(x, y); else { ctx.moveTo(x, y); pen = true; }
        }
        return;
      }
      let col = NaN, first = 0, lo = 0, hi = 0, last = 0;
      const flush = () => {
        if (Number.isNaN(col)) return;
        const x = col + 0.5;
        if (pen) ctx.lineTo(x, this.yOf(first)); else { ctx.moveTo(x, this.yOf(first)); pen = true; }
        if (hi > lo) { ctx.lineTo(x, this.yOf(lo)); ctx.lineTo(x, this.yOf(hi)); }
        ctx.lineTo(x, this.yOf(last));
        col = NaN;
      };
      for (let K = 0; K < v.length; ++K) {
        const y = v[K];
        if (!Number.isFinite(y)) { flush(); pen = false; continue; }
        const c = Math.floor(this.xOf(K));
        if (c !== col) { flush(); col = c; first = lo = hi = y; }
        if (y < lo) lo = y;
        if (y > hi) hi = y;
        last = y;
      }
      flush();
    }

    draw(K) {
      if (this.dirty) this.renderBack();
      const ctx = this.ctx, dpr = this.dpr;
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.drawImage(this.back, 0, 0);
      const x = Math.round(this.xOf(K)) + 0.5;
      ctx.strokeStyle = 'rgba(200,20,20,0.85)';
      ctx.lineWidth = 1 * dpr;
      ctx.beginPath(); ctx.moveTo(x, this.py0); ctx.lineTo(x, this.py1); ctx.stroke();
      for (const s of this.opts.series) {
        const v = s.values[K];
        if (!Number.isFinite(v)) continue;
        const y = Math.min(this.py1, Math.max(this.py0, this.yOf(v)));
        ctx.fillStyle = s.colour;
        ctx.beginPath(); ctx.arc(x, y, 2.6 * dpr, 0, 2 * Math.PI); ctx.fill();
      }
      this.value.textContent = this.opts.valueText(K);
    }
  }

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
    // changes the layout it observes).
    const observer = new ResizeObserver(() => {
      let changed = map.resize();
      for (const c of charts.concat(uavCharts)) { c.resize(); changed = changed || c.dirty; }
      if (changed) requestDraw();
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
})();
