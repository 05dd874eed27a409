// firetrack replay viewer, part 2 of 4: the burnt-area raster and the map canvas (fire,
// boundary, coverage circles, tracks, UAVs; zoom and pan). See data.js for how the parts
// are put together.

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
