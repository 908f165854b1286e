// soilbin viewer: plays a run's frames (docs/viewer.md for the format).
// Everything is drawn on 2D canvases; the bonds of one state and the discs of
// one colour each go into a single path, so that a frame of the paper's bin
// (13,167 discs, ~25,000 bonds) is a handful of stroke calls; discs are
// copies of small pre-drawn bitmaps (discSprite).
// State for tests and the console: window.soilbinViewer.
(function () {
  "use strict";

  // ------------------------------------------------------------ the data
  const header = JSON.parse(document.getElementById("frames-json").textContent);
  const bytes = decodeBase64(document.getElementById("frames-bin").textContent.trim());
  const timeseries = parseCsv(JSON.parse(document.getElementById("timeseries").textContent));

  const F = header.frame_count, N = header.disc_count, B = header.bond_count, T = header.tool_count;
  const layout = header.binary;
  const quantum = layout.positions.quantum_m;
  const times = header.times_s;
  const radii = Float32Array.from(header.disc_radii_m);
  const ends = Int32Array.from(header.bond_ends);

  // Typed views into one frame; the buffer is aligned by construction (frames.json "binary").
  function frameViews(k) {
    const base = k * layout.frame_bytes;
    return {
      tools: new Float32Array(bytes.buffer, base + layout.tool_offsets_m.offset, 2 * T),
      positions: new Int16Array(bytes.buffer, base + layout.positions.offset, 2 * N),
      bonds: new Uint8Array(bytes.buffer, base + layout.bond_states.offset, B),
    };
  }

  function decodeBase64(text) {
    const raw = atob(text);
    const out = new Uint8Array(raw.length);
    for (let i = 0; i < raw.length; i++) out[i] = raw.charCodeAt(i);
    return out;
  }

  function parseCsv(text) {
    const lines = text.split("\n").filter((l) => l.length > 0);
    if (lines.length < 2) return null;
    const names = lines[0].split(",");
    const columns = names.map(() => new Float64Array(lines.length - 1));
    for (let r = 1; r < lines.length; r++) {
      const cells = lines[r].split(",");
      for (let c = 0; c < names.length; c++) columns[c][r - 1] = parseFloat(cells[c]);
    }
    const byName = {};
    names.forEach((n, c) => (byName[n] = columns[c]));
    return { names, byName, rows: lines.length - 1 };
  }

  // ------------------------------------------------------------ colours (src/pictures/colours.hpp)
  const INK = "#000", TOOL = "rgb(56,69,92)", SURFACE = "rgb(64,115,191)", WALL = "rgb(115,115,115)";
  const DISC = "rgb(222,214,196)";
  const MODE_COLOURS = [INK, "rgb(214,94,0)", "rgb(0,115,179)", "rgb(0,158,115)"];
  const MODE_NAMES = ["intact", "tensile", "shear-compression", "shear-tension"];
  // Viridis at 9 stops, interpolated into RAMP buckets: discs of one bucket share a path.
  const VIRIDIS = [[68,1,84],[71,44,122],[59,81,139],[44,113,142],[33,144,141],[39,173,129],[92,200,99],[170,220,50],[253,231,37]];
  const RAMP = 24;
  const rampColours = [];
  for (let b = 0; b < RAMP; b++) {
    const u = (b / (RAMP - 1)) * (VIRIDIS.length - 1), i = Math.min(Math.floor(u), VIRIDIS.length - 2), f = u - i;
    const c = VIRIDIS[i].map((v, j) => Math.round(v + f * (VIRIDIS[i + 1][j] - v)));
    rampColours.push(`rgb(${c[0]},${c[1]},${c[2]})`);
  }

  // Displacement scale: the 99th percentile of the last frame's displacements,
  // rounded up to 1, 2 or 5 times a power of ten (as `soilbin render`).
  const displacementMax = (function () {
    const first = frameViews(0).positions, last = frameViews(F - 1).positions;
    const d = new Float32Array(N);
    for (let k = 0; k < N; k++)
      d[k] = Math.hypot(last[2 * k] - first[2 * k], last[2 * k + 1] - first[2 * k + 1]) * quantum;
    d.sort();
    const p99 = N > 0 ? d[Math.min(N - 1, Math.floor(0.99 * N))] : 0;
    return niceCeil(p99 > 0 ? p99 : 1e-3);
  })();

  function niceCeil(v) {
    const p = Math.pow(10, Math.floor(Math.log10(v)));
    for (const m of [1, 2, 5, 10]) if (m * p >= v * (1 - 1e-9)) return m * p;
    return 10 * p;
  }

  // ------------------------------------------------------------ the view
  const ui = {
    play: document.getElementById("play"),
    slider: document.getElementById("slider"),
    frameLabel: document.getElementById("frame-label"),
    time: document.getElementById("time"),
    speed: document.getElementById("speed"),
    discs: document.getElementById("show-discs"),
    bonds: document.getElementById("show-bonds"),
    displacement: document.getElementById("show-displacement"),
    modes: document.getElementById("show-modes"),
    reset: document.getElementById("reset-view"),
    canvas: document.getElementById("bin"),
    legend: document.getElementById("legend"),
    plots: document.getElementById("plots"),
  };
  document.getElementById("title").textContent = `soilbin: ${header.scenario} (${N} discs, ${B} bonds, ${F} frames)`;
  ui.slider.max = String(F - 1);
  const ctx = ui.canvas.getContext("2d");

  // The highest point any frame reaches: the tools' tops at their highest offset, the discs' tops.
  const world = (function () {
    let top = 0.02;
    for (let f = 0; f < F; f++) {
      const v = frameViews(f);
      header.tools.forEach((tool, t) => {
        for (const piece of tool.pieces_m) for (const p of piece) top = Math.max(top, p[1] + v.tools[2 * t + 1]);
      });
    }
    const last = frameViews(F - 1).positions;
    for (let k = 0; k < N; k++) top = Math.max(top, last[2 * k + 1] * quantum + radii[k]);
    const halfW = header.bin.width_m / 2, depth = header.bin.depth_m, margin = 0.02 * header.bin.width_m;
    return { left: -halfW - margin, right: halfW + margin, bottom: -depth - margin, top: top + margin };
  })();

  // Screen = (x - view.x0) * scale, (view.y0 - y) * scale, in device pixels.
  const view = { scale: 1, x0: 0, y0: 0 };
  function fit() {
    const w = ui.canvas.width, h = ui.canvas.height;
    view.scale = Math.min(w / (world.right - world.left), h / (world.top - world.bottom));
    view.x0 = (world.left + world.right) / 2 - w / 2 / view.scale;
    view.y0 = (world.top + world.bottom) / 2 + h / 2 / view.scale;
    requestDraw();
  }

  const state = {
    frame: 0,
    playing: false,
    drawnFrame: -1,
    drawn: { discs: 0, intactBonds: 0, brokenBonds: 0, brokenByMode: [0, 0, 0, 0] },
    lastDrawMs: 0,
    drawTimesMs: [],
  };

  // ------------------------------------------------------------ drawing the bin
  const sx = new Float32Array(N), sy = new Float32Array(N);

  // Discs are rasterised here, span by span, into one ImageData that is put
  // on the canvas before the lines: filling a path of 13,000 arcs takes a
  // software rasteriser (headless Chromium, a machine without GPU canvas)
  // hundreds of milliseconds, and even 13,000 drawImage calls tens; this takes
  // a few. The discs lose their antialiasing, which at 2-3 px nobody sees.
  let layer = null, layerPixels = null;
  const rgba = (css) => { const [r, g, b] = css.match(/\d+/g).map(Number); return (255 << 24 | b << 16 | g << 8 | r) >>> 0; };
  const WHITE32 = 0xffffffff, DISC32 = rgba(DISC), RAMP32 = Uint32Array.from(rampColours.map(rgba));
  function discLayer(w, h) {
    if (!layer || layer.width !== w || layer.height !== h) {
      layer = new ImageData(w, h);
      layerPixels = new Uint32Array(layer.data.buffer);  // little-endian RGBA as one word per pixel
    }
    layerPixels.fill(WHITE32);
    return layerPixels;
  }
  function fillDisc(px, w, h, cx, cy, r, colour) {
    const y0 = Math.max(0, Math.ceil(cy - r - 0.5)), y1 = Math.min(h - 1, Math.floor(cy + r - 0.5));
    let any = false;
    for (let y = y0; y <= y1; y++) {
      const dy = y + 0.5 - cy, half = Math.sqrt(Math.max(0, r * r - dy * dy));
      const x0 = Math.max(0, Math.round(cx - half)), x1 = Math.min(w, Math.round(cx + half));
      if (x1 > x0) { px.fill(colour, y * w + x0, y * w + x1); any = true; }
    }
    // A disc smaller than a pixel still shows as one.
    if (!any && cx >= 0 && cx < w && cy >= 0 && cy < h) px[Math.floor(cy) * w + Math.floor(cx)] = colour;
  }

  function drawBin() {
    const t0 = performance.now();
    const w = ui.canvas.width, h = ui.canvas.height, s = view.scale, dpr = window.devicePixelRatio || 1;
    const v = frameViews(state.frame);
    const pos = v.positions, q = quantum * s;
    for (let k = 0; k < N; k++) {
      sx[k] = pos[2 * k] * q - view.x0 * s;
      sy[k] = view.y0 * s - pos[2 * k + 1] * q;
    }
    const X = (x) => (x - view.x0) * s, Y = (y) => (view.y0 - y) * s;
    ctx.setTransform(1, 0, 0, 1, 0, 0);

    // The bin's walls and floor, and the initial surface, over the discs.
    const drawBinOutline = () => {
      const halfW = header.bin.width_m / 2, depth = header.bin.depth_m;
      ctx.strokeStyle = WALL;
      ctx.lineWidth = 2 * dpr;
      ctx.beginPath();
      ctx.moveTo(X(-halfW), Y(world.top));
      ctx.lineTo(X(-halfW), Y(-depth));
      ctx.lineTo(X(halfW), Y(-depth));
      ctx.lineTo(X(halfW), Y(world.top));
      ctx.stroke();
      ctx.strokeStyle = SURFACE;
      ctx.lineWidth = 1 * dpr;
      ctx.setLineDash([6 * dpr, 4 * dpr]);
      ctx.beginPath();
      ctx.moveTo(X(-halfW), Y(0));
      ctx.lineTo(X(halfW), Y(0));
      ctx.stroke();
      ctx.setLineDash([]);
    };

    // Only what is on screen goes into the paths (it matters when zoomed in).
    const pad = 0.01 * s;
    const visible = (k) => sx[k] > -pad && sx[k] < w + pad && sy[k] > -pad && sy[k] < h + pad;

    let discsDrawn = 0;
    const px = discLayer(w, h);
    if (ui.discs.checked) {
      const first = ui.displacement.checked ? frameViews(0).positions : null;
      const dscale = (RAMP - 1) / displacementMax * quantum;
      for (let k = 0; k < N; k++) {
        if (!visible(k)) continue;
        let colour = DISC32;
        if (first) {
          const d = Math.hypot(pos[2 * k] - first[2 * k], pos[2 * k + 1] - first[2 * k + 1]) * dscale;
          colour = RAMP32[Math.min(RAMP - 1, Math.round(d))];
        }
        fillDisc(px, w, h, sx[k], sy[k], radii[k] * s, colour);
        discsDrawn++;
      }
    }
    ctx.putImageData(layer, 0, 0);
    drawBinOutline();

    // Bonds: one path per state. Intact ones when "intact bonds" is on, the
    // broken ones (coloured by how they failed) when "failure modes" is on.
    const states = v.bonds;
    const counts = [0, 0, 0, 0], drawnByMode = [0, 0, 0, 0];
    const bondPaths = [new Path2D(), new Path2D(), new Path2D(), new Path2D()];
    const wantIntact = ui.bonds.checked, wantBroken = ui.modes.checked;
    for (let b = 0; b < B; b++) {
      const m = states[b];
      counts[m]++;
      if (m === 0 ? !wantIntact : !wantBroken) continue;
      const i = ends[2 * b], j = ends[2 * b + 1];
      if (!visible(i) && !visible(j)) continue;
      bondPaths[m].moveTo(sx[i], sy[i]);
      bondPaths[m].lineTo(sx[j], sy[j]);
      drawnByMode[m]++;
    }
    ctx.lineWidth = Math.max(0.6 * dpr, Math.min(2 * dpr, 0.0006 * s));
    for (let m = 0; m < 4; m++) {
      if (drawnByMode[m] === 0) continue;
      ctx.strokeStyle = MODE_COLOURS[m];
      if (m > 0) ctx.lineWidth = Math.max(1.2 * dpr, Math.min(3 * dpr, 0.001 * s));
      ctx.stroke(bondPaths[m]);
    }

    // Tools at this frame's offsets.
    ctx.fillStyle = TOOL;
    header.tools.forEach((tool, t) => {
      const ox = v.tools[2 * t], oy = v.tools[2 * t + 1];
      const path = new Path2D();
      for (const piece of tool.pieces_m) {
        piece.forEach((p, n) => (n === 0 ? path.moveTo : path.lineTo).call(path, X(p[0] + ox), Y(p[1] + oy)));
        path.closePath();
      }
      ctx.fill(path);
    });

    drawScaleBar(w, s, dpr);

    state.drawnFrame = state.frame;
    state.drawn = {
      discs: discsDrawn,
      intactBonds: drawnByMode[0],
      brokenBonds: drawnByMode[1] + drawnByMode[2] + drawnByMode[3],
      brokenByMode: drawnByMode,
      frameBroken: counts[1] + counts[2] + counts[3],
      frameByMode: counts,
    };
    state.lastDrawMs = performance.now() - t0;
    state.drawTimesMs.push(state.lastDrawMs);
    if (state.drawTimesMs.length > 100) state.drawTimesMs.shift();
  }

  function drawScaleBar(w, s, dpr) {
    // About a tenth of the visible width, at 1, 2 or 5 times a power of ten.
    const target = (w / s) / 10, p = Math.pow(10, Math.floor(Math.log10(target)));
    const length = [5, 2, 1].map((m) => m * p).find((l) => l <= target * (1 + 1e-9)) || p;
    const px = length * s, x1 = w - 16 * dpr, y = 18 * dpr;
    ctx.strokeStyle = INK;
    ctx.lineWidth = 2 * dpr;
    ctx.beginPath();
    ctx.moveTo(x1 - px, y);
    ctx.lineTo(x1, y);
    ctx.stroke();
    ctx.fillStyle = INK;
    ctx.font = `${12 * dpr}px system-ui, sans-serif`;
    ctx.textAlign = "right";
    ctx.fillText(length >= 0.01 ? `${+(length * 100).toPrecision(3)} cm` : `${+(length * 1000).toPrecision(3)} mm`,
                 x1, y + 15 * dpr);
    ctx.textAlign = "left";
  }

  function updateLegend() {
    const parts = [];
    if (ui.bonds.checked) parts.push(`<span class="swatch" style="background:${INK}"></span>intact bond`);
    if (ui.modes.checked)
      for (let m = 1; m < 4; m++) parts.push(`<span class="swatch" style="background:${MODE_COLOURS[m]}"></span>${MODE_NAMES[m]}`);
    if (ui.discs.checked && ui.displacement.checked)
      parts.push(`displacement 0 <span class="ramp" style="background:linear-gradient(to right,${rampColours.join(",")})"></span> ` +
                 `${+(displacementMax * 1000).toPrecision(3)} mm`);
    ui.legend.innerHTML = parts.join(" &nbsp; ");
    ui.legend.style.display = parts.length ? "" : "none";
  }

  // ------------------------------------------------------------ the plots
  const plots = [];
  function makePlots() {
    if (!timeseries) {
      ui.plots.textContent = "no timeseries.csv";
      return;
    }
    const ts = timeseries.byName, groups = [];
    const modes = [["broken_tensile", 1], ["broken_shear_compression", 2], ["broken_shear_tension", 3]];
    if (modes.every(([n]) => ts[n])) {
      const total = ts[modes[0][0]].map((v, r) => v + ts[modes[1][0]][r] + ts[modes[2][0]][r]);
      groups.push({ title: "bonds broken", unit: "", series: [
        { name: "all", values: total, colour: INK },
        ...modes.map(([n, m]) => ({ name: MODE_NAMES[m], values: ts[n], colour: MODE_COLOURS[m] })) ] });
    }
    const palette = ["rgb(0,115,179)", "rgb(214,94,0)", "rgb(0,158,115)", "rgb(204,121,167)", "rgb(230,159,0)", "rgb(86,180,233)"];
    for (const [suffix, title] of [["_fy_N", "vertical force of the soil on the tools"], ["_fx_N", "horizontal force of the soil on the tools"]]) {
      const series = timeseries.names.filter((n) => n.endsWith(suffix))
        .map((n, k) => ({ name: n.slice(0, -suffix.length), values: ts[n], colour: palette[k % palette.length] }));
      if (series.length) groups.push({ title, unit: "N", series });
    }
    if (ts.kinetic_energy_J) groups.push({ title: "kinetic energy", unit: "J", series: [{ name: "discs", values: ts.kinetic_energy_J, colour: INK }] });
    for (const g of groups) {
      const canvas = document.createElement("canvas");
      canvas.title = "click or drag: go to that time";
      ui.plots.appendChild(canvas);
      const plot = { group: g, canvas, ctx: canvas.getContext("2d"), background: null };
      plots.push(plot);
      let dragging = false;
      const seek = (e) => {
        const rect = canvas.getBoundingClientRect(), dpr = window.devicePixelRatio || 1;
        const t = plot.t0 + ((e.clientX - rect.left) * dpr - plot.left) / plot.width * (plot.t1 - plot.t0);
        setFrame(nearestFrame(t));
      };
      canvas.addEventListener("pointerdown", (e) => { dragging = true; canvas.setPointerCapture(e.pointerId); seek(e); });
      canvas.addEventListener("pointermove", (e) => { if (dragging) seek(e); });
      canvas.addEventListener("pointerup", () => (dragging = false));
    }
  }

  function niceTicks(lo, hi, count) {
    const step = niceCeil((hi - lo) / count);
    const ticks = [];
    for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) ticks.push(Math.abs(v) < step * 1e-9 ? 0 : v);
    return ticks;
  }

  function tickText(v) { return Math.abs(v) >= 1e4 || (Math.abs(v) < 1e-2 && v !== 0) ? v.toExponential(0) : String(+v.toPrecision(4)); }

  // Each plot's axes and curves are drawn once per resize into an offscreen
  // canvas; a frame only copies it and draws the cursor.
  function drawPlotBackground(plot) {
    const c = plot.canvas, dpr = window.devicePixelRatio || 1;
    const w = c.width, h = c.height, g = plot.group, time = timeseries.byName.time_s;
    const bg = document.createElement("canvas");
    bg.width = w;
    bg.height = h;
    const p = bg.getContext("2d");
    let lo = Infinity, hi = -Infinity;
    for (const s of g.series) for (const v of s.values) { if (v < lo) lo = v; if (v > hi) hi = v; }
    if (!(hi > lo)) { lo -= 1; hi += 1; }
    const yt = niceTicks(lo, hi, 4);
    lo = Math.min(lo, yt[0]);
    hi = Math.max(hi, yt[yt.length - 1]);
    plot.t0 = time[0];
    plot.t1 = time[time.length - 1] > time[0] ? time[time.length - 1] : time[0] + 1;
    plot.left = 58 * dpr;
    plot.width = w - plot.left - 10 * dpr;
    const top = 20 * dpr, bottom = h - 22 * dpr;
    const X = (t) => plot.left + (t - plot.t0) / (plot.t1 - plot.t0) * plot.width;
    const Y = (v) => bottom - (v - lo) / (hi - lo) * (bottom - top);
    p.font = `${11 * dpr}px system-ui, sans-serif`;
    p.fillStyle = "#fff";
    p.fillRect(0, 0, w, h);
    p.strokeStyle = "rgb(224,224,224)";
    p.fillStyle = "#333";
    p.lineWidth = 1;
    p.textAlign = "right";
    for (const v of yt) {
      p.beginPath(); p.moveTo(plot.left, Y(v)); p.lineTo(plot.left + plot.width, Y(v)); p.stroke();
      p.fillText(tickText(v), plot.left - 4 * dpr, Y(v) + 4 * dpr);
    }
    p.textAlign = "center";
    for (const t of niceTicks(plot.t0, plot.t1, 5)) {
      p.beginPath(); p.moveTo(X(t), top); p.lineTo(X(t), bottom); p.stroke();
      p.fillText(tickText(t), X(t), bottom + 14 * dpr);
    }
    p.textAlign = "left";
    p.fillText(`${g.title}${g.unit ? " (" + g.unit + ")" : ""} against time (s)`, plot.left, 13 * dpr);
    let lx = plot.left + plot.width;
    p.textAlign = "right";
    for (let k = g.series.length - 1; k >= 0; k--) {
      const s = g.series[k];
      p.fillStyle = s.colour;
      p.fillText(s.name, lx, top + 12 * dpr);
      lx -= p.measureText(s.name).width + 10 * dpr;
    }
    for (const s of g.series) {
      p.strokeStyle = s.colour;
      p.lineWidth = 1.4 * dpr;
      p.beginPath();
      // At most about one point per pixel column.
      const stride = Math.max(1, Math.floor(s.values.length / plot.width));
      for (let r = 0; r < s.values.length; r += stride) (r === 0 ? p.moveTo : p.lineTo).call(p, X(time[r]), Y(s.values[r]));
      p.stroke();
    }
    plot.background = bg;
    plot.top = top;
    plot.bottom = bottom;
  }

  function drawPlots() {
    const t = times[state.frame];
    for (const plot of plots) {
      if (!plot.background) drawPlotBackground(plot);
      const p = plot.ctx, dpr = window.devicePixelRatio || 1;
      p.drawImage(plot.background, 0, 0);
      const x = plot.left + (t - plot.t0) / (plot.t1 - plot.t0) * plot.width;
      p.strokeStyle = "rgba(200,0,0,0.8)";
      p.lineWidth = 1.5 * dpr;
      p.beginPath(); p.moveTo(x, plot.top); p.lineTo(x, plot.bottom); p.stroke();
    }
  }

  // ------------------------------------------------------------ time and controls
  function nearestFrame(t) {
    let best = 0;
    for (let k = 1; k < F; k++) if (Math.abs(times[k] - t) < Math.abs(times[best] - t)) best = k;
    return best;
  }

  function setFrame(k) {
    state.frame = Math.max(0, Math.min(F - 1, Math.round(k)));
    ui.slider.value = String(state.frame);
    requestDraw();
  }

  let drawRequested = false;
  function requestDraw() {
    if (drawRequested) return;
    drawRequested = true;
    requestAnimationFrame(drawNow);
  }

  function drawNow() {
    drawRequested = false;
    drawBin();
    drawPlots();
    ui.time.textContent = `t = ${times[state.frame].toFixed(3)} s`;
    ui.frameLabel.textContent = `frame ${state.frame} / ${F - 1}`;
  }

  let playClock = 0, playStartFrame = 0;
  function tick(now) {
    if (!state.playing) return;
    const k = playStartFrame + Math.floor((now - playClock) / 1000 * Number(ui.speed.value));
    if (k >= F - 1) { setFrame(F - 1); setPlaying(false); return; }
    if (k !== state.frame) setFrame(k);
    requestAnimationFrame(tick);
  }

  function setPlaying(on) {
    state.playing = on && F > 1;
    ui.play.innerHTML = state.playing ? "&#10073;&#10073; pause" : "&#9654; play";
    if (!state.playing) return;
    if (state.frame >= F - 1) setFrame(0);
    playClock = performance.now();
    playStartFrame = state.frame;
    requestAnimationFrame(tick);
  }

  ui.play.addEventListener("click", () => setPlaying(!state.playing));
  ui.slider.addEventListener("input", () => { setPlaying(false); setFrame(Number(ui.slider.value)); });
  ui.speed.addEventListener("change", () => { if (state.playing) setPlaying(true); });
  for (const box of [ui.discs, ui.bonds, ui.displacement, ui.modes])
    box.addEventListener("change", () => { updateLegend(); requestDraw(); });
  ui.reset.addEventListener("click", fit);
  document.addEventListener("keydown", (e) => {
    // Buttons, check boxes and the speed menu keep their own keys (space clicks them).
    if (e.target instanceof HTMLSelectElement || e.target instanceof HTMLButtonElement ||
        (e.target instanceof HTMLInputElement && e.target !== ui.slider)) return;
    if (e.key === " ") { e.preventDefault(); setPlaying(!state.playing); }
    else if (e.target !== ui.slider && (e.key === "ArrowRight" || e.key === "ArrowLeft")) {
      setPlaying(false);
      setFrame(state.frame + (e.key === "ArrowRight" ? 1 : -1));
    }
  });

  // Zoom about the pointer, pan by dragging: both only move `view`.
  ui.canvas.addEventListener("wheel", (e) => {
    e.preventDefault();
    const dpr = window.devicePixelRatio || 1, rect = ui.canvas.getBoundingClientRect();
    const px = (e.clientX - rect.left) * dpr, py = (e.clientY - rect.top) * dpr;
    const wx = view.x0 + px / view.scale, wy = view.y0 - py / view.scale;
    view.scale *= Math.exp(-e.deltaY * 0.0015);
    view.x0 = wx - px / view.scale;
    view.y0 = wy + py / view.scale;
    requestDraw();
  }, { passive: false });
  let drag = null;
  ui.canvas.addEventListener("pointerdown", (e) => {
    drag = { x: e.clientX, y: e.clientY, x0: view.x0, y0: view.y0 };
    ui.canvas.setPointerCapture(e.pointerId);
    ui.canvas.classList.add("dragging");
  });
  ui.canvas.addEventListener("pointermove", (e) => {
    if (!drag) return;
    const dpr = window.devicePixelRatio || 1;
    view.x0 = drag.x0 - (e.clientX - drag.x) * dpr / view.scale;
    view.y0 = drag.y0 + (e.clientY - drag.y) * dpr / view.scale;
    requestDraw();
  });
  ui.canvas.addEventListener("pointerup", () => { drag = null; ui.canvas.classList.remove("dragging"); });
  ui.canvas.addEventListener("dblclick", fit);

  function resize() {
    const dpr = window.devicePixelRatio || 1;
    for (const c of [ui.canvas, ...plots.map((p) => p.canvas)]) {
      const rect = c.getBoundingClientRect();
      c.width = Math.max(1, Math.round(rect.width * dpr));
      c.height = Math.max(1, Math.round(rect.height * dpr));
    }
    for (const p of plots) p.background = null;
    fit();
  }
  window.addEventListener("resize", resize);

  makePlots();
  updateLegend();
  resize();

  window.soilbinViewer = {
    header,
    get frameCount() { return F; },
    get frameIndex() { return state.frame; },
    get drawnFrame() { return state.drawnFrame; },
    get time_s() { return times[state.frame]; },
    get drawn() { return state.drawn; },
    get lastDrawMs() { return state.lastDrawMs; },
    get drawTimesMs() { return state.drawTimesMs.slice(); },
    get playing() { return state.playing; },
    get view() { return { ...view }; },
    displacementMax_m: displacementMax,
    displacementColours: rampColours.slice(),  // the ramp's buckets, 0 to displacementMax_m
    setFrame,
    setPlaying,
    // Draws frame k now (not at the next animation frame) and returns its draw time, ms: for timing.
    drawFrameNow(k) { state.frame = k; ui.slider.value = String(k); drawNow(); return state.lastDrawMs; },
    worldToScreen(x, y) { return [(x - view.x0) * view.scale, (view.y0 - y) * view.scale]; },
    ready: true,
  };
})();
