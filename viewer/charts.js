// firetrack replay viewer, part 3 of 4: the time-series charts of the side panel, each
// with a cursor at the current step. See data.js for how the parts are put together.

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
