// firetrack replay viewer, part 4 of 5: export. "PNG" saves the current frame, "record
// clip" records a WebM clip with the browser's MediaRecorder, both composed on an offscreen
// canvas from the page's own canvases: a caption strip on top, the map canvases side by
// side, and (checkbox "with charts") the chart canvases in columns to their right. Nothing
// is fetched and no library is used: canvas.toBlob, canvas.captureStream + MediaRecorder,
// and a download through an object URL and an <a download>. This part holds declarations
// only; the page calls installExport(env) once it has drawn its first frame. See data.js
// for how the parts are put together.
//
// ---- the contract: installExport(env) -> Exporter
// env, all functions, called synchronously:
//   mapCanvases()    -> [item, ...]  the maps, left to right (one per run on a comparison page)
//   chartCanvases()  -> [item, ...]  the charts, top to bottom ([] for none)
//       item: a <canvas>, or {canvas, label}; label is a string or () => string, read
//       after drawStep, drawn in a strip above the canvas (the charts' titles and values
//       are HTML, not in their canvases). Canvases are drawn at their backing-store size.
//   drawStep(K)      sets the page to step K (title and slider too) and draws every canvas
//                    synchronously; it must not start playback or touch the URL hash
//   step() -> K, steps() -> STEPS   the current step and the last one
//   stepsPerFrame(fps) -> number    steps one video frame advances at the page's playback
//                    speed (speed x real time: speed / (fps dt)); fractional is fine
//   caption(K) -> string            caption text at step K, lines separated by '\n'
//   fileStem() -> string            file name start, e.g. 'firetrack-train-1'
//   pausePlayback()                 stops the page's own playback (a no-op when paused)
//   hooks            object the test hooks are added to (window.firetrackReplay)
//   controls         optional {png, record, charts} elements; default the elements
//                    #export-png, #export-record and #export-charts (a checkbox), if present
// Test hooks added to env.hooks:
//   exportLayout({charts}) -> {width, height, scale, slots: [{kind, index, x, y, w, h, srcW, srcH}]}
//   exportPng({charts}) -> Promise<{dataUrl, width, height}>        (no download)
//   exportClip({from, to, fps, stepsPerFrame, charts}) ->
//       Promise<{base64, mimeType, frames, muxed, bytes, wallMs, width, height, from, to, stopped,
//                timing: {framesMs, startupMs, maxLateMs, waits, drawMs, composeMs}}>  (no download; frames:
//       requested, muxed: counted in the stream by the page, to: the last step recorded)
//   exportStop()  stops a recording early; exportRecording() -> bool
//
// ---- recording: deterministic in frame count
// captureStream(0) captures a frame only on track.requestFrame(), called once per composed
// frame. Frame i shows step min(to, from + floor(i s)) with s = max(1, stepsPerFrame): at
// least one step per frame (a clip never repeats a frame; for a slower clip pick a lower
// speed), s carried fractionally without drift, and the last frame shows `to`: 1 +
// ceil((to - from) / s) frames. Frames are paced by setTimeout on an absolute schedule,
// frame i at t0 + i 1000/fps ms, so late timers do not add up; a recording that fell
// behind catches up at most twice as fast. The clip's timestamps are MediaRecorder's
// capture times (less the time paused), so it lasts frames / fps when the machine keeps
// up, and longer when composing or encoding cannot.
// Frame 0 is composed before the stream exists and requested right after start(), so no
// blank frame leads the clip. Chromium's encoder muxes nothing for its first 0.3-0.8 s
// here, so the recorder pauses one frame interval after frame 0 until frame 0 is muxed
// (paused time is left out of the timestamps) and then starts the schedule. It drops
// frames handed to it while too many wait (after a stall, or when frames come faster
// than it encodes), and stopping at once after the last request loses those still in the
// encoder, so the recorder counts what it has muxed: requestData() hands out the stream so
// far, WebmBlockCounter counts its blocks. A frame waits while kExportInFlight earlier
// ones are unmuxed, and the recorder stops once all are muxed (each of these waits gives up
// after kExportDrainMs).

const kExportMaxWidth = 1920;     // composed canvas limits [px]: scaled down to fit
const kExportMaxHeight = 1440;
const kExportFps = 30;            // default frame rate of a clip
const kExportDrainMs = 8000;      // longest wait for the encoder's last frames
const kExportInFlight = 8;        // frames handed to the encoder and not yet muxed, at most
const kExportMimeTypes = ['video/webm;codecs=vp9', 'video/webm;codecs=vp8', 'video/webm'];
const kExportPad = 8;             // layout, in backing-store pixels before scaling
const kExportLineH = 20;
const kExportLabelH = 18;
const kExportChartGap = 4;

// The first WebM type this browser's MediaRecorder takes, or '' (with the reason in
// exportUnsupported()).
function exportMimeType() {
  if (typeof MediaRecorder === 'undefined' || typeof MediaRecorder.isTypeSupported !== 'function') return '';
  if (typeof HTMLCanvasElement.prototype.captureStream !== 'function') return '';
  for (const t of kExportMimeTypes) if (MediaRecorder.isTypeSupported(t)) return t;
  return '';
}
function exportUnsupported() {
  if (typeof MediaRecorder === 'undefined') return 'this browser has no MediaRecorder: clips cannot be recorded';
  if (typeof HTMLCanvasElement.prototype.captureStream !== 'function') return 'this browser cannot capture a canvas as a video stream';
  return 'this browser\'s MediaRecorder writes no WebM (' + kExportMimeTypes.join(', ') + ')';
}

// A file name part: letters, digits, '.', '_' and '-' only.
function exportSafeName(s) { return String(s).replace(/[^A-Za-z0-9._-]+/g, '-').replace(/^-+|-+$/g, '') || 'firetrack'; }

function exportDownload(blob, name) {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.hidden = true;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 60000);
}

function exportBase64(bytes) {
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
  return btoa(s);
}

// ---------------------------------------------------------------- composing
// The layout of one composed image, fixed when made (a clip keeps its size even if the
// window is resized meanwhile: a canvas whose size changed is scaled into its slot).
class ExportComposer {
  constructor(env, withCharts) {
    this.env = env;
    const items = (list, kind) => (list || []).map((it) => (it && it.canvas ? it : {canvas: it, label: null}))
      .filter((it) => it.canvas && it.canvas.width > 0 && it.canvas.height > 0).map((it, index) => Object.assign({kind, index}, it));
    this.maps = items(env.mapCanvases(), 'map');
    this.charts = withCharts ? items(env.chartCanvases(), 'chart') : [];
    const lines = String(env.caption(env.step())).split('\n').length;
    const pad = kExportPad;
    this.captionH = pad + lines * kExportLineH + 2;
    const slots = [];
    const labelH = (it) => (it.label ? kExportLabelH : 0);
    // The maps: one row.
    let x = pad, rowH = 0;
    for (const it of this.maps) {
      const h = labelH(it) + it.canvas.height;
      slots.push({item: it, x: x, y: this.captionH + labelH(it), w: it.canvas.width, h: it.canvas.height});
      x += it.canvas.width + pad;
      rowH = Math.max(rowH, h);
    }
    // The charts: columns to the right, each at most as tall as the maps (or 240 px).
    const colMax = Math.max(rowH, 240);
    let colX = x, colY = 0, colW = 0, chartsH = 0;
    for (const it of this.charts) {
      const h = labelH(it) + it.canvas.height;
      if (colY > 0 && colY + h > colMax) { colX += colW + pad; colY = 0; colW = 0; }
      slots.push({item: it, x: colX, y: this.captionH + colY + labelH(it), w: it.canvas.width, h: it.canvas.height});
      colY += h + kExportChartGap;
      colW = Math.max(colW, it.canvas.width);
      chartsH = Math.max(chartsH, colY - kExportChartGap);
    }
    if (this.charts.length) x = colX + colW + pad;
    const W = Math.max(x, 320), H = this.captionH + Math.max(rowH, chartsH) + pad;
    this.scale = Math.min(1, kExportMaxWidth / W, kExportMaxHeight / H);
    const even = (v) => Math.max(2, 2 * Math.floor(v / 2));
    this.canvas = document.createElement('canvas');
    this.canvas.width = even(W * this.scale);
    this.canvas.height = even(H * this.scale);
    this.ctx = this.canvas.getContext('2d', {alpha: false});  // opaque: no alpha plane to encode
    this.slots = slots;
    this.natural = {width: W, height: H};
  }
  layout() {
    const s = this.scale;
    return {width: this.canvas.width, height: this.canvas.height, scale: s,
      slots: this.slots.map((q) => ({kind: q.item.kind, index: q.item.index, x: q.x * s, y: q.y * s, w: q.w * s, h: q.h * s,
        srcW: q.item.canvas.width, srcH: q.item.canvas.height}))};
  }
  // Draws the composed frame of step K from the canvases as they are (drawStep(K) first).
  compose(K) {
    const ctx = this.ctx, s = this.scale, pad = kExportPad;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = '#ffffff';
    ctx.fillRect(0, 0, this.canvas.width, this.canvas.height);
    ctx.setTransform(s, 0, 0, s, 0, 0);
    ctx.fillStyle = '#f4f4f4';
    ctx.fillRect(0, 0, this.natural.width, this.captionH - 2);
    ctx.fillStyle = '#d8d8d8';
    ctx.fillRect(0, this.captionH - 2, this.natural.width, 1);
    ctx.textAlign = 'left';
    ctx.textBaseline = 'middle';
    String(this.env.caption(K)).split('\n').forEach((line, i) => {
      ctx.font = (i === 0 ? '600 15px' : '13px') + ' system-ui, sans-serif';
      ctx.fillStyle = i === 0 ? '#222222' : '#666666';
      ctx.fillText(line, pad, pad / 2 + (i + 0.5) * kExportLineH, this.natural.width - 2 * pad);
    });
    ctx.imageSmoothingEnabled = s < 1;  // at scale 1 a plain copy
    ctx.imageSmoothingQuality = 'high';
    for (const q of this.slots) {
      const it = q.item;
      ctx.drawImage(it.canvas, q.x, q.y, q.w, q.h);
      if (it.label) {
        const text = typeof it.label === 'function' ? it.label() : it.label;
        ctx.font = '12px system-ui, sans-serif';
        ctx.fillStyle = '#222222';
        ctx.fillText(String(text), q.x + 2, q.y - kExportLabelH / 2, q.w - 4);
      }
    }
    ctx.setTransform(1, 0, 0, 1, 0, 0);
  }
}

// ---------------------------------------------------------------- counting frames
// Counts the video frames (SimpleBlock and BlockGroup elements inside a Cluster) of a WebM
// stream fed in consecutive pieces, as MediaRecorder hands them out: only the Segment and
// its Clusters are entered (their sizes may be unknown while live), every other element
// is skipped by its size. The recorder uses it to know the encoder has delivered every
// frame before it stops.
class WebmBlockCounter {
  constructor() { this.buf = new Uint8Array(0); this.at = 0; this.skip = 0; this.frames = 0; this.broken = false; }
  push(bytes) {
    if (this.broken) return;
    if (this.skip >= bytes.length) { this.skip -= bytes.length; return; }
    bytes = bytes.subarray(this.skip);
    this.skip = 0;
    const rest = this.buf.subarray(this.at);
    const b = new Uint8Array(rest.length + bytes.length);
    b.set(rest, 0);
    b.set(bytes, rest.length);
    this.buf = b;
    this.at = 0;
    for (;;) {
      const id = this.vint(this.at, true);
      if (!id) return;
      const size = this.vint(this.at + id.n, false);
      if (!size) return;
      const body = this.at + id.n + size.n;
      if (id.v === 0x18538067 || id.v === 0x1F43B675) { this.at = body; continue; }  // Segment, Cluster: enter
      if (size.unknown) { this.broken = true; return; }
      if (id.v === 0xA3 || id.v === 0xA0) ++this.frames;  // SimpleBlock, BlockGroup
      if (body + size.v <= this.buf.length) { this.at = body + size.v; continue; }
      this.skip = body + size.v - this.buf.length;
      this.buf = new Uint8Array(0);
      this.at = 0;
      return;
    }
  }
  // An EBML variable-length integer at `at`: {v, n, unknown}, or null if not all there.
  vint(at, keepMarker) {
    if (at >= this.buf.length) return null;
    const first = this.buf[at];
    let n = 1;
    while (n <= 8 && !(first & (0x80 >> (n - 1)))) ++n;
    if (n > 8) { this.broken = true; return null; }
    if (at + n > this.buf.length) return null;
    const low = first & ((0x80 >> (n - 1)) - 1);
    let v = keepMarker ? first : low, unknown = low === (0x80 >> (n - 1)) - 1;
    for (let i = 1; i < n; ++i) { v = v * 256 + this.buf[at + i]; unknown = unknown && this.buf[at + i] === 0xFF; }
    return {v: v, n: n, unknown: unknown};
  }
}

// ---------------------------------------------------------------- the exporter
class Exporter {
  constructor(env) {
    this.env = env;
    this.mimeType = exportMimeType();
    this.recording = null;   // the running recording: {stop(), promise}
    const c = env.controls || {};
    const byId = (id) => document.getElementById(id);
    this.pngButton = c.png || byId('export-png');
    this.recordButton = c.record || byId('export-record');
    this.chartsBox = c.charts || byId('export-charts');
    if (this.recordButton) {
      this.recordLabel = this.recordButton.textContent;
      if (!this.mimeType) {
        this.recordButton.disabled = true;
        this.recordButton.title = exportUnsupported();
      } else {
        this.recordButton.title = 'record a WebM clip from the current step to the end at the playback speed (' + this.mimeType + ')';
      }
      this.recordButton.addEventListener('click', () => this.onRecordClick());
    }
    if (this.pngButton) this.pngButton.addEventListener('click', () => this.onPngClick());
    const hooks = env.hooks || {};
    hooks.exportLayout = (o) => new ExportComposer(env, !!(o && o.charts)).layout();
    hooks.exportPng = (o) => this.png(!!(o && o.charts)).then(async (r) => ({
      dataUrl: await new Promise((resolve) => { const f = new FileReader(); f.onload = () => resolve(f.result); f.readAsDataURL(r.blob); }),
      width: r.width, height: r.height}));
    hooks.exportClip = (o) => this.clip(Object.assign({}, o)).then(async (r) => ({
      base64: exportBase64(new Uint8Array(await r.blob.arrayBuffer())), mimeType: r.mimeType, frames: r.frames, muxed: r.muxed,
      bytes: r.blob.size, wallMs: r.wallMs, width: r.width, height: r.height, from: r.from, to: r.to, stopped: r.stopped,
      timing: r.timing}));
    hooks.exportStop = () => this.stop();
    hooks.exportRecording = () => this.recording !== null;
  }
  withCharts() { return !!(this.chartsBox && this.chartsBox.checked); }
  stop() { if (this.recording) this.recording.stop(); }
  setBusy(busy) {
    if (this.pngButton) this.pngButton.disabled = busy;
    if (this.chartsBox) this.chartsBox.disabled = busy;
    if (this.recordButton) {
      this.recordButton.textContent = busy ? '\u25a0 stop' : this.recordLabel;
      this.recordButton.setAttribute('aria-pressed', busy ? 'true' : 'false');
    }
  }

  // The current step as a PNG: {blob, width, height, step}.
  png(withCharts) {
    if (this.recording) return Promise.reject(new Error('recording a clip'));
    const K = this.env.step();
    this.env.drawStep(K);
    const comp = new ExportComposer(this.env, withCharts);
    comp.compose(K);
    return new Promise((resolve, reject) => comp.canvas.toBlob((blob) => (blob
      ? resolve({blob: blob, width: comp.canvas.width, height: comp.canvas.height, step: K})
      : reject(new Error('the canvas gave no PNG'))), 'image/png'));
  }
  onPngClick() {
    if (this.recording) return;
    this.png(this.withCharts()).then((r) => exportDownload(r.blob, exportSafeName(this.env.fileStem()) + '-step-' + r.step + '.png'),
      (e) => { if (this.pngButton) this.pngButton.title = 'PNG failed: ' + e.message; });
  }
  onRecordClick() {
    if (this.recording) { this.stop(); return; }
    this.clip({charts: this.withCharts()}).then((r) => {
      if (r.frames > 0) exportDownload(r.blob, exportSafeName(this.env.fileStem()) + '-steps-' + r.from + '-' + r.to + '.webm');
    }, (e) => { if (this.recordButton) this.recordButton.title = 'recording failed: ' + e.message; });
  }

  // Records steps `from`..`to` (default: the current step to the last) at `fps` frames a
  // second, `stepsPerFrame` steps a frame (default: the page's playback speed), with or
  // without the charts. Resolves {blob, mimeType, frames, muxed, wallMs, width, height,
  // from, to (the last step recorded), stopped (true when stopped early), timing}.
  clip(o) {
    if (this.recording) return Promise.reject(new Error('already recording'));
    if (!this.mimeType) return Promise.reject(new Error(exportUnsupported()));
    const env = this.env, steps = env.steps();
    const fps = o.fps > 0 ? Number(o.fps) : kExportFps;
    const clampStep = (v, d) => (v !== undefined && v !== null && Number.isFinite(Number(v))
      ? Math.min(steps, Math.max(0, Math.round(Number(v)))) : d);
    const from = clampStep(o.from, env.step());
    const to = Math.max(from, clampStep(o.to, steps));
    const spfRaw = o.stepsPerFrame !== undefined ? Number(o.stepsPerFrame) : Number(env.stepsPerFrame(fps));
    const spf = Number.isFinite(spfRaw) ? Math.max(1, spfRaw) : 1;
    const total = 1 + Math.ceil((to - from) / spf - 1e-9);
    const stepOf = (i) => Math.min(to, from + Math.floor(i * spf + 1e-9));
    const interval = 1000 / fps;

    env.pausePlayback();
    env.drawStep(from);
    const comp = new ExportComposer(env, !!o.charts);
    comp.compose(from);
    const stream = comp.canvas.captureStream(0);
    const track = stream.getVideoTracks()[0];
    const bps = Math.round(Math.min(16e6, Math.max(2e6, comp.canvas.width * comp.canvas.height * fps * 0.08)));
    const rec = new MediaRecorder(stream, {mimeType: this.mimeType, videoBitsPerSecond: bps});
    const counter = new WebmBlockCounter();
    const chunks = [];
    const t = {start: performance.now(), t0: performance.now(), lastFrame: 0, startupMs: 0, late: 0, drawMs: 0, composeMs: 0, waits: 0};
    let reading = Promise.resolve();  // the chunks' bytes, fed to the counter in order
    let asked = 0;                    // when the requestData() on its way was made (0: none)
    let waitUntil = Infinity;         // a frame waits for the encoder until then at most
    let stopRequested = false, lastStep = from, frames = 0, timer = 0, failed = null, finishing = false;
    // The muxed stream so far, counted: requestData() hands out what the muxer holds.
    const ask = () => {
      const now = performance.now();
      if ((!asked || now - asked > 1000) && rec.state !== 'inactive') { asked = now; rec.requestData(); }
    };
    rec.ondataavailable = (e) => {
      if (e.data && e.data.size) {
        chunks.push(e.data);
        const blob = e.data;
        reading = reading.then(() => blob.arrayBuffer()).then((b) => counter.push(new Uint8Array(b)));
      }
      reading.then(() => { asked = 0; });
    };
    this.setBusy(true);
    this.recording = {stop: () => { stopRequested = true; }};
    return new Promise((resolve, reject) => {
      const finish = () => {
        if (finishing) return;
        finishing = true;
        clearTimeout(timer);
        const done = () => {
          track.stop();
          this.recording = null;
          this.setBusy(false);
          if (failed) { reject(failed); return; }
          reading.then(() => resolve({blob: new Blob(chunks, {type: rec.mimeType || this.mimeType}),
            mimeType: rec.mimeType || this.mimeType, frames: frames, muxed: counter.broken ? null : counter.frames,
            wallMs: performance.now() - t.start, width: comp.canvas.width, height: comp.canvas.height,
            from: from, to: lastStep, stopped: stopRequested,
            timing: {framesMs: t.lastFrame - t.t0, startupMs: t.startupMs, maxLateMs: t.late, waits: t.waits,
              drawMs: t.drawMs / Math.max(1, frames - 1), composeMs: t.composeMs / Math.max(1, frames - 1)}}));
        };
        if (rec.state === 'inactive') { done(); return; }
        rec.onstop = done;
        try { rec.stop(); } catch (e) { done(); }
      };
      rec.onerror = (e) => { failed = new Error('MediaRecorder: ' + (e.error ? e.error.message || e.error.name : 'error')); finish(); };
      // After the last frame: wait until the muxed stream holds every frame.
      const drain = (deadline) => {
        if (failed || counter.broken || counter.frames >= frames || performance.now() > deadline) { finish(); return; }
        ask();
        timer = setTimeout(() => drain(deadline), 10);
      };
      const tick = (i) => {
        if (failed) return;
        if (stopRequested || i >= total) { drain(performance.now() + kExportDrainMs); return; }
        // Back-pressure: the encoder drops frames it is handed while too many wait (a
        // stalled machine lost 2 of 45; 16 of 60 frames requested 10 ms apart), so a frame
        // waits while kExportInFlight earlier ones are not yet muxed.
        if (!counter.broken && frames - counter.frames >= kExportInFlight && performance.now() < waitUntil) {
          if (waitUntil === Infinity) waitUntil = performance.now() + kExportDrainMs;
          ++t.waits;
          ask();
          timer = setTimeout(() => tick(i), 4);
          return;
        }
        waitUntil = Infinity;
        const K = stepOf(i);
        const now = performance.now();
        t.late = Math.max(t.late, now - (t.t0 + i * interval));
        env.pausePlayback();
        env.drawStep(K);
        const drawn = performance.now();
        comp.compose(K);
        t.drawMs += drawn - now;
        t.composeMs += performance.now() - drawn;
        track.requestFrame();
        frames = i + 1;
        lastStep = K;
        t.lastFrame = performance.now();
        ask();
        // Frame i + 1 at t0 + (i + 1) / fps; behind that, catching up at most twice as fast.
        const at = Math.max(t.t0 + (i + 1) * interval, t.lastFrame + interval / 2);
        timer = setTimeout(() => tick(i + 1), Math.max(0, at - performance.now()));
      };
      // Frame 0 (composed before the stream existed), then the encoder's start-up: Chromium
      // muxes nothing for the first 0.3-0.8 s (measured here), so the recorder pauses one
      // frame after frame 0 until frame 0 is muxed, and the paused time is left out of the
      // clip's timestamps; the schedule starts again at the resume, frame 1 at once.
      const prime = () => {
        if (failed) return;
        if (typeof rec.pause !== 'function') { t.t0 = performance.now() - interval; tick(1); return; }
        const deadline = performance.now() + kExportDrainMs;
        const tPause = performance.now();
        rec.pause();
        const wait = () => {
          if (failed) return;
          if (counter.frames < 1 && !counter.broken && performance.now() < deadline) { ask(); timer = setTimeout(wait, 5); return; }
          t.startupMs = performance.now() - tPause;
          rec.resume();
          t.t0 = performance.now() - interval;
          tick(1);
        };
        wait();
      };
      try {
        rec.start();
        track.requestFrame();
        frames = 1;
        t.lastFrame = performance.now();
        timer = setTimeout(prime, interval);
      } catch (e) {
        failed = e;
        finish();
      }
    });
  }
}

function installExport(env) { return new Exporter(env); }
