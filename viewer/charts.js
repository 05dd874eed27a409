// firetrack replay viewer, part 3 of 5: the time-series charts of the side panel. Every chart
// shows the same time range (the timeline: brush a range on any chart to zoom all of them,
// double-click to reset), its y axis fitted to the data in view (or the full range, a
// toggle), a cursor at the current step and, under the mouse, a hover line whose values the
// chart's header reads out. See data.js for how the parts are put together.

// ---------------------------------------------------------------- the timeline
// What the charts share: the range of steps in view [k0, k1], the hovered step (or null),
// whether y axes show their full range, and the listeners the page gives.
class Timeline {
  constructor(steps, dt, handlers) {
    this.steps = steps;
    this.dt = dt;
    this.k0 = 0;
    this.k1 = steps;
    this.hover = null;
    this.fullY = false;
    this.handlers = handlers;  // {changed(), hovered(K or null), clicked(K)}
  }
  setRange(k0, k1) {
    k0 = Math.max(0, Math.min(this.steps, Math.round(k0)));
    k1 = Math.max(0, Math.min(this.steps, Math.round(k1)));
    if (k1 < k0) [k0, k1] = [k1, k0];
    if (k1 - k0 < 2) {  // at least two steps in view
      k1 = Math.min(this.steps, k0 + 2);
      k0 = Math.max(0, k1 - 2);
    }
    if (k0 === this.k0 && k1 === this.k1) return;
    this.k0 = k0;
    this.k1 = k1;
    this.handlers.changed();
  }
  reset() { this.setRange(0, this.steps); }
  zoomed() { return this.k0 > 0 || this.k1 < this.steps; }
}

// ---------------------------------------------------------------- charts
const kChartPad = {left: 40, right: 6, top: 4, bottom: 14};  // [CSS px]
const kBrushMinPx = 4;  // a drag shorter than this is a click (set the step)

// A small time-series chart over the timeline's range with a cursor line at the current
// step. The axes and lines are drawn once per range and size into an offscreen canvas; a
// cursor or hover move copies it and adds them. The element carries data-series=key.
// opts: key, title, tall, series [{values (steps + 1), colour, label, dash, width}],
// valueText(K), yFull [lo, hi] (the full range; default [0, nice max]), yLabel(v, step),
// keys [{label, colour, dash}] (default: the labelled series).
class Chart {
  constructor(parent, opts, timeline) {
    this.opts = opts;
    this.timeline = timeline;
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
    // The keys: opts.keys if given (a comparison names its runs' colours and the line styles
    // once), else one per labelled series.
    const keyList = opts.keys || opts.series.filter((s) => s.label).map((s) => ({label: s.label, colour: s.colour, dash: s.dash}));
    if (keyList.length) {
      const keys = document.createElement('div');
      keys.className = 'chart-keys';
      for (const s of keyList) {
        const key = document.createElement('i');
        const dotted = s.dash && s.dash[0] < 2;
        key.className = 'key' + (s.dash ? (dotted ? ' dotted' : ' dashed') : '');
        key.style[s.dash ? 'borderTopColor' : 'background'] = s.colour;
        const item = document.createElement('span');
        item.className = 'key-item';
        item.appendChild(key);
        item.appendChild(document.createTextNode(s.label));
        keys.appendChild(item);
      }
      this.el.appendChild(keys);
    }
    this.canvas = document.createElement('canvas');
    this.canvas.title = 'drag: zoom to a time range · double-click: whole run · click: go to that step';
    this.el.appendChild(this.canvas);
    parent.appendChild(this.el);
    this.ctx = this.canvas.getContext('2d');
    this.back = document.createElement('canvas');
    this.backCtx = this.back.getContext('2d');
    this.dpr = 1;
    this.dirty = true;
    this.brush = null;
    this.listen();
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
  xOf(K) {
    const t = this.timeline;
    return this.px0 + (K - t.k0) / Math.max(1, t.k1 - t.k0) * (this.px1 - this.px0);
  }
  kOf(px) {
    const t = this.timeline;
    return t.k0 + (px - this.px0) / Math.max(1, this.px1 - this.px0) * (t.k1 - t.k0);
  }
  yOf(v) { return this.py1 - (v - this.yMin) / (this.yMax - this.yMin) * (this.py1 - this.py0); }

  // The y range: the full one, or the data in view [k0, k1] padded by 5 % and widened to
  // the nearest ticks.
  yRange() {
    const o = this.opts, t = this.timeline;
    let full = o.yFull;
    if (!full) {
      let hi = -Infinity;
      for (const s of o.series) hi = Math.max(hi, seriesMax(s.values));
      full = [0, niceCeil(hi)];
    }
    if (t.fullY) return full;
    let lo = Infinity, hi = -Infinity;
    for (const s of o.series) {
      const v = s.values;
      for (let K = t.k0; K <= t.k1 && K < v.length; ++K) {
        const y = v[K];
        if (Number.isFinite(y)) { if (y < lo) lo = y; if (y > hi) hi = y; }
      }
    }
    if (!(lo <= hi)) return full;
    const pad = hi > lo ? 0.05 * (hi - lo) : Math.max(1e-6, 0.01 * Math.abs(hi)) || 1e-6;
    lo -= pad; hi += pad;
    const step = niceStep(lo, hi, 4);
    return [Math.floor(lo / step) * step, Math.ceil(hi / step) * step];
  }

  renderBack() {
    const ctx = this.backCtx, dpr = this.dpr, o = this.opts, t = this.timeline;
    const w = this.back.width, h = this.back.height;
    this.px0 = kChartPad.left * dpr; this.px1 = w - kChartPad.right * dpr;
    this.py0 = kChartPad.top * dpr; this.py1 = h - kChartPad.bottom * dpr;
    [this.yMin, this.yMax] = this.yRange();
    if (!(this.yMax > this.yMin)) this.yMax = this.yMin + 1;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = '#ffffff';
    ctx.fillRect(0, 0, w, h);
    ctx.font = (10 * dpr) + 'px system-ui, sans-serif';
    ctx.fillStyle = '#666666';
    // y ticks at nice values, with grid lines.
    const yStep = niceStep(this.yMin, this.yMax, Math.max(2, Math.floor((this.py1 - this.py0) / (18 * dpr))));
    const yl = o.yLabel || tickLabel;
    ctx.strokeStyle = '#ececec';
    ctx.lineWidth = 1 * dpr;
    ctx.textAlign = 'right'; ctx.textBaseline = 'middle';
    ctx.beginPath();
    const yTicks = niceTicks(this.yMin, this.yMax, Math.max(2, Math.floor((this.py1 - this.py0) / (18 * dpr))));
    for (const v of yTicks) {
      const y = Math.round(this.yOf(v)) + 0.5;
      ctx.moveTo(this.px0, y); ctx.lineTo(this.px1, y);
      ctx.fillText(yl(v, yStep), this.px0 - 3 * dpr, Math.min(this.py1 - 3 * dpr, Math.max(this.py0 + 4 * dpr, y)));
    }
    // Time ticks [s] at nice values.
    const tMax = Math.floor((this.px1 - this.px0) / (46 * dpr));
    const t0 = t.k0 * t.dt, t1 = t.k1 * t.dt;
    const tStep = niceStep(t0, t1, Math.max(2, tMax));
    ctx.textAlign = 'center'; ctx.textBaseline = 'top';
    const ticks = niceTicks(t0, t1, Math.max(2, tMax));
    ticks.forEach((s, i) => {
      const x = Math.round(this.xOf(s / t.dt)) + 0.5;
      ctx.moveTo(x, this.py0); ctx.lineTo(x, this.py1);
      const label = tickLabel(s, tStep) + (i === ticks.length - 1 ? ' s' : '');
      ctx.textAlign = x - this.px0 < 12 * dpr ? 'left' : this.px1 - x < 12 * dpr ? 'right' : 'center';
      ctx.fillText(label, x, this.py1 + 2 * dpr);
    });
    ctx.stroke();
    ctx.strokeStyle = '#bbbbbb';
    ctx.strokeRect(this.px0 + 0.5, this.py0 + 0.5, this.px1 - this.px0 - 1, this.py1 - this.py0 - 1);
    ctx.save();
    ctx.beginPath();
    ctx.rect(this.px0, this.py0, this.px1 - this.px0, this.py1 - this.py0);
    ctx.clip();
    ctx.lineJoin = 'round';
    for (const s of o.series) {
      ctx.strokeStyle = s.colour;
      ctx.lineWidth = (s.width || 1.3) * dpr;
      ctx.setLineDash(s.dash ? s.dash.map((d) => d * dpr) : []);
      ctx.beginPath();
      this.tracePath(ctx, s.values);
      ctx.stroke();
    }
    ctx.restore();
    ctx.setLineDash([]);
    this.drawn = {k0: t.k0, k1: t.k1, fullY: t.fullY};
    this.ticks = {x: ticks, xStep: tStep, y: yTicks, yStep: yStep};
    this.dirty = false;
  }

  // The polyline of v over the range in view (NaN = gap). With more than two values per
  // device pixel column, each column is reduced to its first, lowest, highest and last
  // value, which looks the same and strokes far faster.
  tracePath(ctx, v) {
    const t = this.timeline;
    const a = Math.max(0, t.k0 - 1), b = Math.min(v.length - 1, t.k1 + 1);
    let pen = false;
    if (b - a <= 2 * (this.px1 - this.px0)) {
      for (let K = a; K <= b; ++K) {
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
    for (let K = a; K <= b; ++K) {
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

  // The range and y axis drawn (for the tests: firetrackReplay.chartRange).
  range() {
    return {k0: this.timeline.k0, k1: this.timeline.k1, yMin: this.yMin, yMax: this.yMax, ticks: this.ticks,
            value: this.value.textContent};
  }

  draw(K) {
    const t = this.timeline;
    if (this.dirty || !this.drawn || this.drawn.k0 !== t.k0 || this.drawn.k1 !== t.k1 || this.drawn.fullY !== t.fullY) this.renderBack();
    const ctx = this.ctx, dpr = this.dpr;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(this.back, 0, 0);
    const line = (k, colour, dash) => {
      if (k < t.k0 || k > t.k1) return;
      const x = Math.round(this.xOf(k)) + 0.5;
      ctx.strokeStyle = colour;
      ctx.lineWidth = 1 * dpr;
      ctx.setLineDash(dash ? [3 * dpr, 2 * dpr] : []);
      ctx.beginPath(); ctx.moveTo(x, this.py0); ctx.lineTo(x, this.py1); ctx.stroke();
      ctx.setLineDash([]);
      for (const s of this.opts.series) {
        const v = s.values[k];
        if (!Number.isFinite(v)) continue;
        const y = Math.min(this.py1, Math.max(this.py0, this.yOf(v)));
        ctx.fillStyle = s.colour;
        ctx.beginPath(); ctx.arc(x, y, 2.6 * dpr, 0, 2 * Math.PI); ctx.fill();
      }
    };
    line(K, 'rgba(200,20,20,0.85)', false);
    if (t.hover !== null && t.hover !== K) line(t.hover, 'rgba(60,60,60,0.8)', true);
    if (this.brush) {
      const x0 = Math.min(this.brush.x0, this.brush.x1), x1 = Math.max(this.brush.x0, this.brush.x1);
      ctx.fillStyle = 'rgba(31,102,200,0.15)';
      ctx.fillRect(x0, this.py0, x1 - x0, this.py1 - this.py0);
      ctx.strokeStyle = 'rgba(31,102,200,0.7)';
      ctx.strokeRect(x0 + 0.5, this.py0 + 0.5, x1 - x0 - 1, this.py1 - this.py0 - 1);
    }
    const shown = t.hover !== null ? t.hover : K;
    this.value.textContent = (t.hover !== null ? '@' + tickLabel(shown * t.dt, 1) + ' s: ' : '') + this.opts.valueText(shown);
  }

  // Mouse: hover reads out and moves the map; drag brushes a range; a click goes to that
  // step; a double-click shows the whole run.
  listen() {
    const c = this.canvas;
    const px = (e) => (e.clientX - c.getBoundingClientRect().left) * this.dpr;
    const stepAt = (e) => Math.max(this.timeline.k0, Math.min(this.timeline.k1, Math.round(this.kOf(px(e)))));
    c.addEventListener('pointerdown', (e) => {
      if (e.button !== 0 || this.px0 === undefined) return;
      this.brush = {id: e.pointerId, x0: px(e), x1: px(e)};
      c.setPointerCapture(e.pointerId);
    });
    c.addEventListener('pointermove', (e) => {
      if (this.px0 === undefined) return;
      if (this.brush && e.pointerId === this.brush.id) this.brush.x1 = Math.max(this.px0, Math.min(this.px1, px(e)));
      this.timeline.handlers.hovered(stepAt(e));
    });
    c.addEventListener('pointerup', (e) => {
      if (!this.brush || e.pointerId !== this.brush.id) return;
      const b = this.brush;
      this.brush = null;
      if (Math.abs(b.x1 - b.x0) >= kBrushMinPx * this.dpr) {
        this.timeline.setRange(this.kOf(Math.min(b.x0, b.x1)), this.kOf(Math.max(b.x0, b.x1)));
      } else {
        this.timeline.handlers.clicked(stepAt(e));
      }
      this.timeline.handlers.hovered(stepAt(e));
    });
    c.addEventListener('pointercancel', () => { this.brush = null; this.timeline.handlers.hovered(null); });
    c.addEventListener('pointerleave', () => { if (!this.brush) this.timeline.handlers.hovered(null); });
    c.addEventListener('dblclick', (e) => { e.preventDefault(); this.timeline.reset(); });
  }
}
