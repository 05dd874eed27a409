// firetrack replay viewer, part 2 of 5: the burnt-area raster and the map canvases (fire,
// boundary with its uncovered points, coverage circles, tracks, UAVs, the picked UAV's
// velocity and setpoints; zoom and pan shared by every map). See data.js for how the parts
// are put together.

// ---------------------------------------------------------------- burnt-area raster
// One nx x ny image (row 0 = north) rebuilt per step from per-cell first-burn steps and
// colours precomputed in image order: pixel = colour if first_burn <= K, else grey where the
// cell cannot burn (a FARSITE-grade fire's lakes and roads), else transparent.
class BurntLayer {
  constructor(fire) {
    const {nx, ny, fim, firstBurn, unburnable} = fire;
    this.canvas = document.createElement('canvas');
    this.canvas.width = Math.max(1, nx);
    this.canvas.height = Math.max(1, ny);
    this.ctx = this.canvas.getContext('2d');
    this.image = this.ctx.createImageData(this.canvas.width, this.canvas.height);
    this.pixels = new Uint32Array(this.image.data.buffer);
    this.first = new Uint32Array(nx * ny);
    this.colour = new Uint32Array(nx * ny);
    this.unburnt = new Uint32Array(nx * ny);  // the pixel before the cell burns
    this.hasUnburnable = unburnable.length > 0;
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
    const first = this.first, colour = this.colour, unburnt = this.unburnt;
    const g = kColour.unburnable;
    const grey = kLittleEndian ? ((255 << 24) | (g[2] << 16) | (g[1] << 8) | g[0]) >>> 0
                               : ((g[0] << 24) | (g[1] << 16) | (g[2] << 8) | 255) >>> 0;
    for (const src of unburnable) unburnt[(ny - 1 - Math.floor(src / nx)) * nx + (src % nx)] = grey;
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
    const {first, colour, unburnt, pixels} = this;
    for (let i = 0; i < first.length; ++i) pixels[i] = first[i] <= K ? colour[i] : unburnt[i];
    this.ctx.putImageData(this.image, 0, 0);
    this.shownStep = K;
  }
}

// ---------------------------------------------------------------- map
// The view every map shares: zoom (relative to the fit of the AOI) and the world point at
// the plot's centre [m], so that maps side by side stay aligned.
class MapViewState {
  constructor(width, height) { this.width = width; this.height = height; this.reset(); }
  reset() { this.zoom = 1; this.cx = this.width / 2; this.cy = this.height / 2; }
}

const kVectorPx = 60;  // a vector of the run's maximum speed is this long [CSS px]
const kVectors = [     // the picked UAV's vectors: velocity flown, raw and shaped setpoints
  {key: 'v', colour: 'rgb(0,85,0)', width: 2.6, dash: []},
  {key: 'sp', colour: 'rgb(232,120,20)', width: 2.2, dash: [5, 3]},
  {key: 'shaped', colour: 'rgb(150,60,200)', width: 2.2, dash: [2, 2]},
];

class MapView {
  // Draws `run`'s fire and UAVs; in overlay mode (state.overlay) also the UAVs of `others`
  // (runs of the same fire), each in its run's colour.
  constructor(canvas, run, others, state, view) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.run = run;
    this.fire = run.fire;
    this.others = others;
    this.state = state;
    this.view = view;
    this.burnt = new BurntLayer(run.fire);
    this.dpr = 1;
    this.pos = new Float32Array(3);
    this.vec = new Float64Array(3);
    this.uncovered = {cells: new Set(), total: 0, K: -1};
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
    this.updateTransform();
    return changed;
  }
  updateTransform() {
    const pw = Math.max(1, this.plot.x1 - this.plot.x0), ph = Math.max(1, this.plot.y1 - this.plot.y0);
    this.ppm = Math.min(pw / this.view.width, ph / this.view.height) * this.view.zoom;
    const pcx = (this.plot.x0 + this.plot.x1) / 2, pcy = (this.plot.y0 + this.plot.y1) / 2;
    this.ox = pcx - this.view.cx * this.ppm;
    this.oy = pcy + this.view.cy * this.ppm;
  }
  // World [m] -> canvas backing-store pixels (y up in the world is up on screen).
  toCanvas(x, y) { return {x: this.ox + x * this.ppm, y: this.oy - y * this.ppm}; }
  toWorld(px, py) { return {x: (px - this.ox) / this.ppm, y: (this.oy - py) / this.ppm}; }
  zoomAbout(px, py, factor) {
    const w = this.toWorld(px, py), v = this.view;
    v.zoom = Math.min(kZoomMax, Math.max(kZoomMin, v.zoom * factor));
    const pw = Math.max(1, this.plot.x1 - this.plot.x0), ph = Math.max(1, this.plot.y1 - this.plot.y0);
    const ppm = Math.min(pw / v.width, ph / v.height) * v.zoom;
    const pcx = (this.plot.x0 + this.plot.x1) / 2, pcy = (this.plot.y0 + this.plot.y1) / 2;
    v.cx = w.x - (px - pcx) / ppm;
    v.cy = w.y + (py - pcy) / ppm;
  }
  panBy(dx, dy) { this.view.cx -= dx / this.ppm; this.view.cy += dy / this.ppm; }
  drawnRuns() { return this.state.overlay ? [this.run].concat(this.others) : [this.run]; }

  // The UAV nearest to canvas point (px, py) within maxPx, or -1.
  uavNear(px, py, maxPx) {
    let best = -1, bestD = maxPx;
    for (const run of this.drawnRuns()) {
      for (let u = 0; u < run.n; ++u) {
        positionAt(run, u, this.state.shown, this.pos);
        const c = this.toCanvas(this.pos[0], this.pos[1]);
        const d = Math.hypot(c.x - px, c.y - py);
        if (d <= bestD) { bestD = d; best = u; }
      }
    }
    return best;
  }

  // The boundary cells not covered at step K by this map's run (cached per step).
  uncoveredAt(K) {
    if (this.uncovered.K !== K) {
      const u = uncoveredCells(this.run, K);
      this.uncovered = {cells: u.cells, total: u.total, K: K};
    }
    return this.uncovered;
  }

  draw() {
    this.updateTransform();
    const {ctx, fire, state, dpr, plot} = this;
    const K = state.shown, L = state.layers;
    const W = this.canvas.width, H = this.canvas.height;
    const runs = this.drawnRuns(), multi = runs.length > 1;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = kColour.background;
    ctx.fillRect(0, 0, W, H);
    ctx.save();
    ctx.beginPath();
    ctx.rect(plot.x0, plot.y0, plot.x1 - plot.x0, plot.y1 - plot.y0);
    ctx.clip();
    ctx.fillStyle = kColour.outside;
    ctx.fillRect(plot.x0, plot.y0, plot.x1 - plot.x0, plot.y1 - plot.y0);
    const a0 = this.toCanvas(0, fire.height), a1 = this.toCanvas(fire.width, 0);
    ctx.fillStyle = kColour.background;
    ctx.fillRect(a0.x, a0.y, a1.x - a0.x, a1.y - a0.y);
    const tick = this.tickStep();
    this.drawGrid(tick, a0, a1);

    // Coverage discs under the burnt cells (they tint only unburnt ground), as final.png.
    if (L.circles) {
      ctx.fillStyle = kColour.coverageFill;
      ctx.beginPath();
      for (const run of runs) for (let u = 0; u < run.n; ++u) this.coveragePath(run, u, K);
      ctx.fill();
    }
    if (L.burnt && (K > 0 || this.burnt.hasUnburnable)) {
      this.burnt.update(K);
      ctx.imageSmoothingEnabled = false;
      const g0 = this.toCanvas(0, fire.ny * fire.cell), g1 = this.toCanvas(fire.nx * fire.cell, 0);
      ctx.drawImage(this.burnt.canvas, g0.x, g0.y, g1.x - g0.x, g1.y - g0.y);
    }
    if (L.tracks) for (const run of runs) this.drawTracks(run, K, multi ? run.colour : null);
    if (L.circles) {
      ctx.lineWidth = 1.5 * dpr;
      for (const run of runs) {
        ctx.strokeStyle = multi ? run.colour : kColour.coverageStroke;
        ctx.beginPath();
        for (let u = 0; u < run.n; ++u) this.coveragePath(run, u, K);
        ctx.stroke();
      }
    }
    if (L.boundary) this.drawBoundary(K, L.uncovered && !multi);
    if (L.uavs) for (const run of runs) this.drawUavs(run, K, multi ? run.colour : null);
    if (L.vectors && state.picked >= 0) for (const run of runs) this.drawVectors(run, state.picked, K);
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
    const {ctx, fire} = this;
    ctx.strokeStyle = kColour.grid;
    ctx.lineWidth = 1 * this.dpr;
    ctx.beginPath();
    for (let x = tick; x < fire.width; x += tick) {
      const px = Math.round(this.ox + x * this.ppm) + 0.5;
      ctx.moveTo(px, a0.y); ctx.lineTo(px, a1.y);
    }
    for (let y = tick; y < fire.height; y += tick) {
      const py = Math.round(this.oy - y * this.ppm) + 0.5;
      ctx.moveTo(a0.x, py); ctx.lineTo(a1.x, py);
    }
    ctx.stroke();
  }

  // Tick numbers [m] along the AOI's left and bottom edges (the plot's, when those are
  // out of view).
  drawAxes(tick, a0, a1) {
    const {ctx, fire, dpr, plot} = this;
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
    for (let x = Math.max(0, Math.ceil(w0.x / tick) * tick); x <= Math.min(fire.width, w1.x) + 1e-9; x += tick) {
      const px = Math.round(this.ox + x * this.ppm) + 0.5;
      ctx.moveTo(px, bottom); ctx.lineTo(px, bottom + 4 * dpr);
      ctx.fillText(label(x), px, bottom + 6 * dpr);
    }
    ctx.textAlign = 'right'; ctx.textBaseline = 'middle';
    for (let y = Math.max(0, Math.ceil(w0.y / tick) * tick); y <= Math.min(fire.height, w1.y) + 1e-9; y += tick) {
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

  coveragePath(run, u, K) {
    if (isDown(run, u, K)) return;
    const p = positionAt(run, u, K, this.pos);
    const r = p[2] * this.ppm;  // coverage radius = altitude
    if (!(r > 0) || !Number.isFinite(p[0]) || !Number.isFinite(p[1])) return;
    const c = this.toCanvas(p[0], p[1]);
    this.ctx.moveTo(c.x + r, c.y);
    this.ctx.arc(c.x, c.y, r, 0, 2 * Math.PI);
  }

  drawTracks(run, K, colour) {
    const {ctx} = this;
    K = Math.min(K, run.steps);
    const first = Math.max(0, K - kTrackSteps);
    if (K <= first) return;
    ctx.lineWidth = 1.2 * this.dpr;
    ctx.lineJoin = 'round';
    const [r, g, b] = colour ? [1, 3, 5].map((i) => parseInt(colour.substr(i, 2), 16)) : kColour.track;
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

  // The boundary's points; those no UAV covers ringed in black when `markUncovered`.
  drawBoundary(K, markUncovered) {
    const {ctx, fire, dpr} = this;
    const f = frameAt(fire, K);
    if (f < 0) return;
    const cells = boundaryCells(fire, f);
    const scale = fire.cell * this.ppm;
    const dot = (set, radius, stroke) => {
      ctx.beginPath();
      for (const c of set) {
        const ix = c % fire.nx, iy = (c - ix) / fire.nx;
        const x = this.ox + (ix + 0.5) * scale, y = this.oy - (iy + 0.5) * scale;
        ctx.moveTo(x + radius, y);
        ctx.arc(x, y, radius, 0, 2 * Math.PI);
      }
      if (stroke) ctx.stroke(); else ctx.fill();
    };
    // All halos first, so that a chain of dots reads as one outlined red line.
    ctx.fillStyle = kColour.halo; dot(cells, 3.4 * dpr);
    ctx.fillStyle = kColour.boundary; dot(cells, 2.4 * dpr);
    if (markUncovered) {
      const un = this.uncoveredAt(K).cells;
      if (un.size) {
        ctx.strokeStyle = kColour.halo; ctx.lineWidth = 3.5 * dpr; dot(un, 5 * dpr, true);
        ctx.strokeStyle = kColour.uncovered; ctx.lineWidth = 1.6 * dpr; dot(un, 5 * dpr, true);
      }
    }
  }

  drawUavs(run, K, colour) {
    const {ctx, dpr, state} = this;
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
        ctx.strokeStyle = colour || kColour.crashed; ctx.lineWidth = 2 * dpr;
        ctx.stroke();
        ctx.lineCap = 'butt';
      } else {
        ctx.fillStyle = kColour.halo;
        ctx.beginPath(); ctx.arc(c.x, c.y, 4.5 * dpr, 0, 2 * Math.PI); ctx.fill();
        ctx.fillStyle = colour || kColour.uav;
        ctx.beginPath(); ctx.arc(c.x, c.y, 3.5 * dpr, 0, 2 * Math.PI); ctx.fill();
      }
      if (u === state.picked) {
        ctx.strokeStyle = kColour.halo; ctx.lineWidth = 4 * dpr;
        ctx.beginPath(); ctx.arc(c.x, c.y, 9 * dpr, 0, 2 * Math.PI); ctx.stroke();
        ctx.strokeStyle = colour || kColour.picked; ctx.lineWidth = 2 * dpr;
        ctx.stroke();
      }
    }
  }

  // The picked UAV's horizontal velocity, raw setpoint and shaped setpoint as arrows from
  // its position, kVectorPx long at the run's maximum speed.
  drawVectors(run, u, K) {
    if (u >= run.n || K <= 0 || isDown(run, u, K)) return;
    const {ctx, dpr} = this;
    const p = positionAt(run, u, K, this.pos);
    const c = this.toCanvas(p[0], p[1]);
    const perMps = kVectorPx * dpr / (run.maxSpeed > 0 ? run.maxSpeed : 5);
    // Without setpoint shaping the shaped setpoint is the raw one: drawn once.
    const series = {v: velocitySeries(run), sp: run.sp, shaped: run.shaped};
    for (const vector of kVectors) {
      if (!series[vector.key]) continue;
      const v = vectorAt(run, series[vector.key], u, K, this.vec);
      if (!Number.isFinite(v[0]) || !Number.isFinite(v[1])) continue;
      const x = c.x + v[0] * perMps, y = c.y - v[1] * perMps;
      const len = Math.hypot(x - c.x, y - c.y);
      if (len < 1) continue;
      const ux = (x - c.x) / len, uy = (y - c.y) / len, head = Math.min(9 * dpr, 0.45 * len);
      for (const [style, width] of [[kColour.halo, vector.width + 2.5], [vector.colour, vector.width]]) {
        ctx.strokeStyle = style;
        ctx.lineWidth = width * dpr;
        ctx.setLineDash(vector.dash.map((d) => d * dpr));
        ctx.beginPath(); ctx.moveTo(c.x, c.y); ctx.lineTo(x, y); ctx.stroke();
        ctx.setLineDash([]);
        ctx.beginPath();
        ctx.moveTo(x - head * (ux - 0.5 * uy), y - head * (uy + 0.5 * ux));
        ctx.lineTo(x, y);
        ctx.lineTo(x - head * (ux + 0.5 * uy), y - head * (uy - 0.5 * ux));
        ctx.stroke();
      }
    }
  }
}
