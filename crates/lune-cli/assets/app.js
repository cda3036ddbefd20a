// lune serve: the interactive page. Plain JavaScript, no framework, nothing
// fetched from the network except this server's own JSON API.
//
// One change (a click, a drag's end, a toggle) sends ONE request,
// POST /api/compute, with the whole point set and the options; the answer
// holds everything to draw. At most one request is in flight: a change made
// meanwhile is sent when the answer arrives (so a drag never piles up work).
//
// window.lune.state holds the points the page holds (exactly the numbers it
// sends and exports), the last answer, and `drawn`: for every layer the edge
// list the renderer actually stroked in its last frame. The browser test
// reads it.
"use strict";

(function () {
  // ---- layers ----------------------------------------------------------------
  // The layers are the server's method table (GET /api/info, "layers"); this
  // page only chooses how to draw them. A method without a style here gets
  // a colour of PALETTE, so a new row of the table shows up as a new layer.
  const STYLE = {
    delaunay: { label: "Delaunay", color: "#c8c8c8", width: 1 },
    voronoi: { label: "Voronoi (with rays)", color: "#e08a2c", width: 1 },
    gabriel: { label: "Gabriel", color: "#7fb3d5", width: 1.5 },
    rng: { label: "RNG", color: "#2a5db0", width: 1.5 },
    beta: { label: "beta-skeleton (lune)", color: "#8e44ad", width: 1.5 },
    "beta-circle": { label: "beta-skeleton (circle)", color: "#00acc1", width: 1.5 },
    nng: { label: "NNG", color: "#16a085", width: 2 },
    emst: { label: "EMST", color: "#27ae60", width: 2 },
    urquhart: { label: "Urquhart", color: "#7f8c8d", width: 1.5 },
    crust: { label: "crust", color: "#d35400", width: 2 },
    "nn-crust": { label: "NN-crust", color: "#b7950b", width: 2 },
    "conservative-crust": { label: "conservative crust", color: "#6c3483", width: 2 },
    cr: { label: "CR (Remove Edges)", color: "#111111", width: 2.5 },
    crwn: { label: "CRWN", color: "#0b6e4f", width: 2.5 },
    curve: { label: "curve (lune)", color: "#795548", width: 2 },
  };
  const PALETTE = ["#1abc9c", "#e67e22", "#9b59b6", "#34495e", "#f1c40f", "#e84393"];
  // Layers the page draws over its own points only (new points are CRWN's alone here).
  let LAYERS = [];
  function layersFromInfo(info) {
    let spare = 0;
    return (info.layers || [])
      .filter((l) => !l.new_points || l.name === "crwn")
      .map((l) => {
        const st = STYLE[l.name] || { label: l.name, color: PALETTE[spare++ % PALETTE.length], width: 2 };
        return { key: l.name, label: st.label, color: st.color, width: st.width, summary: l.summary };
      });
  }
  // CR's deleted edges: dashed red over a white underlay, so whatever layer
  // lies beneath (the RNG's blue, the Delaunay grey) the gaps stay white and
  // the dashes red.
  const DELETED_COLOR = "#e23b3b";
  const CIRCLE_COLOR = "#e08a2c";
  const FILTERED_COLOR = "#2a5db0";
  const HIT_PX = 7;
  const DEBOUNCE_MS = 60;

  const $ = (id) => document.getElementById(id);

  const state = {
    mode: "graphs",
    points: [], // [[x, y]] exactly as sent to the server and exported
    on: new Set(), // visible layer keys
    beta: 1.7,
    betaCircle: 1.7,
    hull: "finite",
    radius: null,
    noise: { eps: 0.2, copies: 3, seed: 1 },
    result: null, // last answer of /api/compute
    resultFor: null, // the points array object the answer belongs to
    drawn: {}, // layer -> [[i, j]] stroked in the last frame (main panel)
    drawnNoisy: {}, // the same for the noisy panel
    walkStep: 0, // how many prune circles are shown
    seq: 0, // number of requests sent
    answered: 0, // sequence number of the last answer applied
    inFlight: false,
    dirty: false,
    lastError: null,
    info: null,
    timing: null, // where the last request's time went
    hierarchy: false, // ask for the hierarchy certificate
    radiusError: null, // the radius box's text when it is not a positive number
    pending: 0, // presets and imports in flight (idle() waits for them)
    version: 0, // bumped on every change of what the main panel shows
    frames: [], // the last frames: {kind: "full" | "blit", ms}
    lastDrawAt: 0, // performance.now() at the end of the last full frame
    cache: null, // the layers answered for the current points and options
  };

  // ---- views: world <-> screen ---------------------------------------------
  // One view shared by both panels (the panels are linked). y points up.
  // `auto`: the view is the last fit (no pan or zoom since), so a window
  // resize fits again.
  const view = { cx: 0, cy: 0, scale: 1, fitted: false, auto: true };
  const panels = {
    main: { canvas: $("canvas-main"), w: 0, h: 0 },
    noisy: { canvas: $("canvas-noisy"), w: 0, h: 0 },
  };

  function toScreen(p, panel) {
    return [(p[0] - view.cx) * view.scale + panel.w / 2, panel.h / 2 - (p[1] - view.cy) * view.scale];
  }
  function toWorld(sx, sy, panel) {
    return [(sx - panel.w / 2) / view.scale + view.cx, (panel.h / 2 - sy) / view.scale + view.cy];
  }

  function resize() {
    const dpr = window.devicePixelRatio || 1;
    for (const panel of Object.values(panels)) {
      const r = panel.canvas.getBoundingClientRect();
      panel.w = r.width;
      panel.h = r.height;
      panel.canvas.width = Math.max(1, Math.round(r.width * dpr));
      panel.canvas.height = Math.max(1, Math.round(r.height * dpr));
    }
    if (!view.fitted && state.points.length === 0) {
      // Empty page: world coordinates are canvas pixels, origin bottom-left.
      view.cx = panels.main.w / 2;
      view.cy = panels.main.h / 2;
      view.scale = 1;
    }
    draw();
  }
  // A window resize: new canvas sizes, and the points fitted again unless the
  // view was panned or zoomed by hand.
  function onWindowResize() {
    resize();
    if (state.points.length && view.auto) fit();
  }

  function fit() {
    const pts = allShownPoints();
    if (pts.length === 0) return;
    let [x0, y0, x1, y1] = [Infinity, Infinity, -Infinity, -Infinity];
    for (const p of pts) {
      x0 = Math.min(x0, p[0]); x1 = Math.max(x1, p[0]);
      y0 = Math.min(y0, p[1]); y1 = Math.max(y1, p[1]);
    }
    const panel = panels.main;
    const w = Math.max(x1 - x0, 1e-300), h = Math.max(y1 - y0, 1e-300);
    view.cx = (x0 + x1) / 2;
    view.cy = (y0 + y1) / 2;
    view.scale = 0.9 * Math.min(panel.w / w, panel.h / h);
    if (!isFinite(view.scale) || view.scale <= 0) view.scale = 1;
    view.fitted = true;
    view.auto = true;
    draw();
  }

  function allShownPoints() {
    const pts = state.points.slice();
    const noisy = state.result && state.result.noisy;
    if (noisy) for (const p of noisy.points) pts.push(p);
    return pts;
  }

  // ---- the request -----------------------------------------------------------
  // Layers already answered for the current points and options are kept
  // (state.cache): switching a layer on asks the server for that layer only
  // (and the server reuses its triangulation of the same points).
  function layerNames() {
    const names = [];
    for (const key of state.on) {
      if (key === "beta") names.push("beta=" + state.beta);
      else if (key === "beta-circle") names.push("beta-circle=" + state.betaCircle);
      else if (key === "crwn" && state.mode === "crwn") continue; // computed on the noisy copy
      else names.push(key);
    }
    return names;
  }
  function responseKey(key) {
    if (key === "beta") return "beta=" + state.beta;
    if (key === "beta-circle") return "beta-circle=" + state.betaCircle;
    return key;
  }

  function requestBody(names, hierarchy) {
    const body = { points: state.points, layers: names, hull: state.hull, radius: state.radius, hierarchy, encoding: "base64" };
    if (state.mode === "crwn") {
      body.noise = { eps: state.noise.eps, copies: state.noise.copies, seed: state.noise.seed };
      body.noisy_layers = ["crwn"];
    }
    return body;
  }

  // ---- the answer's arrays: base64 little-endian -> typed arrays ----------
  const B64 = new Uint8Array(128);
  "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/".split("").forEach((c, i) => { B64[c.charCodeAt(0)] = i; });
  function bytesOf(text) {
    if (Uint8Array.fromBase64) return Uint8Array.fromBase64(text).buffer;
    const n = text.length;
    const pad = text.endsWith("==") ? 2 : text.endsWith("=") ? 1 : 0;
    const out = new Uint8Array((n / 4) * 3 - pad);
    const m = out.length;
    let j = 0;
    for (let i = 0; i < n; i += 4) {
      const v = (B64[text.charCodeAt(i)] << 18) | (B64[text.charCodeAt(i + 1)] << 12) |
        (B64[text.charCodeAt(i + 2)] << 6) | B64[text.charCodeAt(i + 3)];
      out[j++] = v >> 16;
      if (j < m) out[j++] = (v >> 8) & 255;
      if (j < m) out[j++] = v & 255;
    }
    return out.buffer;
  }
  // Flat Uint32Array of pairs, from base64 or from JSON [[i, j], ...].
  function flatU32(v) {
    if (typeof v === "string") return new Uint32Array(bytesOf(v));
    const out = new Uint32Array(v.length * 2);
    for (let k = 0; k < v.length; k++) { out[2 * k] = v[k][0]; out[2 * k + 1] = v[k][1]; }
    return out;
  }
  // Flat Float64Array of k-tuples (null: infinity), from base64 or JSON.
  function flatF64(v, k) {
    if (typeof v === "string") return new Float64Array(bytesOf(v));
    const out = new Float64Array(v.length * k);
    for (let i = 0; i < v.length; i++) for (let j = 0; j < k; j++) out[i * k + j] = v[i][j] === null ? Infinity : v[i][j];
    return out;
  }
  function normLayer(name, out) {
    const o = Object.assign({}, out);
    if ("edges" in o) o.edges = flatU32(o.edges);
    if (name === "voronoi") { o.vertices = flatF64(o.vertices, 2); o.rays = flatF64(o.rays, 3); }
    if (o.deleted) {
      o.deleted = flatF64(o.deleted, 5);
      o.deletedEdges = new Uint32Array(o.deleted.length / 5 * 2);
      for (let k = 0; k < o.deleted.length / 5; k++) { o.deletedEdges[2 * k] = o.deleted[5 * k]; o.deletedEdges[2 * k + 1] = o.deleted[5 * k + 1]; }
    }
    if (o.points) o.flat = flatF64(o.points, 2);
    return o;
  }
  function normAnswer(answer) {
    const layers = {};
    for (const [name, out] of Object.entries(answer.layers || {})) layers[name] = normLayer(name, out);
    const a = Object.assign({}, answer, { layers });
    if (answer.noisy) { a.noisy = normAnswer(answer.noisy); a.noisy.flat = flatF64(answer.noisy.points, 2); }
    return a;
  }

  // The points as a flat Float64Array, cached per points array.
  const flatCache = { of: null, flat: null };
  function flatPoints() {
    if (flatCache.of !== state.points) { flatCache.of = state.points; flatCache.flat = flatF64(state.points, 2); }
    return flatCache.flat;
  }
  function toFlat(pairs) { return flatF64(pairs, 2); }
  function pairsOf(flat) {
    const out = [];
    if (!flat) return out;
    for (let k = 0; k + 1 < flat.length; k += 2) out.push([flat[k], flat[k + 1]]);
    return out;
  }

  let debounceTimer = null;
  function changed(immediate) {
    state.dirty = true;
    state.version++;
    clearTimeout(debounceTimer);
    if (immediate) send();
    else debounceTimer = setTimeout(send, DEBOUNCE_MS);
    draw();
  }

  function setStatus(text, kind) {
    const s = $("status");
    s.textContent = text;
    s.dataset.state = kind;
  }

  function radiusMessage() {
    return "error: CRWN radius " + JSON.stringify(state.radiusError) + " is not a positive number (leave it blank for the default); nothing sent";
  }

  function optionsKey() {
    return JSON.stringify([state.mode, state.hull, state.radius]);
  }

  async function send() {
    if (state.inFlight || !state.dirty) return;
    state.dirty = false;
    if (state.radiusError !== null) { setStatus(radiusMessage(), "error"); return; }
    const points = state.points;
    let c = state.cache;
    if (!c || c.points !== points || c.key !== optionsKey() || state.mode === "crwn") {
      c = state.cache = { points, key: optionsKey(), layers: {}, table: {}, errors: {}, hierarchy: null, meta: null, noisy: null };
    }
    const names = layerNames().filter((n) => !(n in c.layers) && !(n in c.errors));
    const wantH = state.hierarchy && !c.hierarchy;
    if (c.meta && names.length === 0 && !wantH) { applyCache(c, null); return; }
    state.inFlight = true;
    const seq = ++state.seq;
    setStatus("computing… (" + points.length + " points)", "busy");
    try {
      const t0 = performance.now();
      // The server keeps the point sets it triangulated: name it instead of
      // sending 10^5 points again (409 if it has let it go: send them).
      const useRef = !!c.pointsId && state.mode !== "crwn";
      const req = requestBody(names, wantH);
      if (useRef) { delete req.points; req.points_ref = c.pointsId; }
      const body = JSON.stringify(req);
      const t1 = performance.now();
      const res = await fetch("/api/compute", { method: "POST", headers: { "Content-Type": "application/json" }, body });
      const text = await res.text();
      const t2 = performance.now();
      const raw = JSON.parse(text);
      if (res.status === 409 && useRef) { c.pointsId = null; state.dirty = true; return; }
      if (!res.ok) throw new Error(raw.error || res.statusText);
      const answer = normAnswer(raw);
      const t3 = performance.now();
      // Where the time of one change goes (shown in the summary line).
      state.timing = { encode_ms: t1 - t0, server_ms: t2 - t1, decode_ms: t3 - t2, bytes_sent: body.length, bytes_received: text.length, started: t0 };
      c.meta = { n: answer.n, distinct: answer.distinct, duplicates: answer.duplicates, triangulate_s: answer.triangulate_s, triangulation_cached: answer.triangulation_cached };
      Object.assign(c.layers, answer.layers);
      for (const row of answer.table || []) c.table[row.layer] = row;
      Object.assign(c.errors, answer.errors || {});
      if (answer.hierarchy) c.hierarchy = answer.hierarchy;
      if (answer.noisy) c.noisy = answer.noisy;
      if (answer.points_id) c.pointsId = answer.points_id;
      state.lastError = null;
      applyCache(c, t0);
    } catch (e) {
      state.lastError = String(e.message || e);
      setStatus("error: " + state.lastError, "error");
    } finally {
      state.answered = seq;
      state.inFlight = false;
      updateTable();
      draw();
      if (state.dirty) send();
    }
  }

  // The answer for the visible layers, from the cache.
  function applyCache(c, t0) {
    const names = layerNames();
    // A bounded cache: beyond 24 layers (a beta slider makes one per step),
    // only the visible ones are kept.
    if (Object.keys(c.layers).length > 24) {
      for (const n of Object.keys(c.layers)) if (!names.includes(n)) { delete c.layers[n]; delete c.table[n]; }
    }
    const errors = {};
    for (const n of names) if (n in c.errors) errors[n] = c.errors[n];
    state.result = Object.assign({}, c.meta, {
      layers: c.layers,
      table: names.filter((n) => n in c.table).map((n) => c.table[n]),
      errors,
      hierarchy: state.hierarchy ? c.hierarchy : null,
      noisy: state.mode === "crwn" ? c.noisy : null,
    });
    state.resultFor = c.points;
    state.version++;
    if (!walk.timer) state.walkStep = crwnCircles();
    updateWalkControls();
    updateTable();
    const ms = t0 === null ? "cached" : (performance.now() - t0).toFixed(0) + " ms";
    const errs = Object.entries(errors);
    setStatus(errs.length ? "done with errors" : "ready (" + ms + ")", errs.length ? "error" : "idle");
    draw();
  }

  // The answer belongs to the current points while nobody has changed them
  // since (edges index the points; after a move the indices still match, after
  // a delete they do not).
  function resultMatches() {
    return !!state.result && state.resultFor === state.points;
  }

  // ---- drawing -----------------------------------------------------------------
  // The main panel is drawn into an off-screen canvas (`base`) holding every
  // layer and the points; a frame copies it to the screen and adds the hover
  // ring. While the view is dragged (panning), frames only copy it shifted
  // (a few ms at any size); the full drawing is redone when the content, the
  // zoom or the size changes, and when the pan ends.
  const base = { canvas: document.createElement("canvas"), key: null, cx: 0, cy: 0 };

  function ctxOf(panel, canvas) {
    const dpr = window.devicePixelRatio || 1;
    const c = canvas || panel.canvas;
    if (canvas && (canvas.width !== panel.canvas.width || canvas.height !== panel.canvas.height)) {
      canvas.width = panel.canvas.width;
      canvas.height = panel.canvas.height;
    }
    const ctx = c.getContext("2d");
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, panel.w, panel.h);
    return ctx;
  }

  // Strokes every edge of the flat pair list `E` over the flat coordinates
  // `P` (one path) and returns `E`. No allocation per edge.
  function strokeEdges(ctx, panel, P, E, color, width, dash) {
    const s = view.scale, ox = panel.w / 2 - view.cx * s, oy = panel.h / 2 + view.cy * s;
    ctx.beginPath();
    for (let k = 0; k + 1 < E.length; k += 2) {
      const a = 2 * E[k], b = 2 * E[k + 1];
      ctx.moveTo(P[a] * s + ox, oy - P[a + 1] * s);
      ctx.lineTo(P[b] * s + ox, oy - P[b + 1] * s);
    }
    ctx.strokeStyle = color;
    ctx.lineWidth = width;
    ctx.setLineDash(dash || []);
    ctx.stroke();
    ctx.setLineDash([]);
    return E;
  }

  // Points given flat (Float64Array x0, y0, x1, y1, ...).
  function drawPoints(ctx, panel, P, color, r) {
    const s = view.scale, ox = panel.w / 2 - view.cx * s, oy = panel.h / 2 + view.cy * s;
    const W = panel.w + 5, H = panel.h + 5;
    ctx.fillStyle = color;
    ctx.beginPath();
    const n = P.length / 2;
    if (n > 20000) {
      for (let k = 0; k < P.length; k += 2) {
        const x = P[k] * s + ox, y = oy - P[k + 1] * s;
        if (x > -5 && y > -5 && x < W && y < H) ctx.rect(x - 1, y - 1, 2, 2);
      }
      ctx.fill();
      return;
    }
    for (let k = 0; k < P.length; k += 2) {
      const x = P[k] * s + ox, y = oy - P[k + 1] * s;
      if (x < -5 || y < -5 || x > W || y > H) continue;
      ctx.moveTo(x + r, y);
      ctx.arc(x, y, r, 0, 2 * Math.PI);
    }
    ctx.fill();
  }

  function drawVoronoi(ctx, panel, vor, raysOnly) {
    const s = view.scale, ox = panel.w / 2 - view.cx * s, oy = panel.h / 2 + view.cy * s;
    const far = (Math.hypot(panel.w, panel.h) / s) * 2;
    const V = vor.vertices, E = vor.edges, R = vor.rays;
    ctx.beginPath();
    for (let k = 0; k + 1 < E.length; k += 2) {
      const a = 2 * E[k], b = 2 * E[k + 1];
      ctx.moveTo(V[a] * s + ox, oy - V[a + 1] * s);
      ctx.lineTo(V[b] * s + ox, oy - V[b + 1] * s);
    }
    // A ray is drawn to a far point outside the view (for drawing only: the
    // data is a vertex and a direction, never a made-up vertex).
    for (let k = 0; k + 2 < R.length; k += 3) {
      const a = 2 * R[k], dx = R[k + 1], dy = R[k + 2];
      const vx = V[a], vy = V[a + 1];
      const t = (far + Math.hypot(vx - view.cx, vy - view.cy)) / (Math.hypot(dx, dy) || 1);
      ctx.moveTo(vx * s + ox, oy - vy * s);
      ctx.lineTo((vx + t * dx) * s + ox, oy - (vy + t * dy) * s);
    }
    for (const [px, py, dx, dy] of vor.lines || []) {
      const t = (far + Math.hypot(px - view.cx, py - view.cy)) / (Math.hypot(dx, dy) || 1);
      ctx.moveTo((px - t * dx) * s + ox, oy - (py - t * dy) * s);
      ctx.lineTo((px + t * dx) * s + ox, oy - (py + t * dy) * s);
    }
    ctx.strokeStyle = layerOf("voronoi").color;
    ctx.lineWidth = 1;
    ctx.stroke();
    if (!raysOnly) drawPoints(ctx, panel, V, layerOf("voronoi").color, 1.5);
  }

  function layerOf(key) {
    return LAYERS.find((l) => l.key === key);
  }

  // CR's deleted edges, last of all: a white underlay, then red dashes.
  function drawDeleted(ctx, panel, P, cr) {
    strokeEdges(ctx, panel, P, cr.deletedEdges, "#ffffff", 3.5);
    return strokeEdges(ctx, panel, P, cr.deletedEdges, DELETED_COLOR, 1.5, [5, 4]);
  }

  // Draws the graph layers of one answer (`layers`) on one panel; returns the
  // edge lists stroked (flat pairs).
  function drawLayers(ctx, panel, P, layers, keys) {
    const drawn = {};
    for (const l of LAYERS) {
      if (!keys.includes(l.key)) continue;
      const out = layers[responseKey(l.key)];
      if (!out) continue;
      if (l.key === "voronoi") { drawVoronoi(ctx, panel, out); drawn.voronoi = out.edges; continue; }
      if (l.key === "crwn") continue; // drawn by drawCrwn
      drawn[l.key] = strokeEdges(ctx, panel, P, out.edges, l.color, l.width);
    }
    const cr = keys.includes("cr") && layers.cr;
    if (cr) drawn["cr-deleted"] = drawDeleted(ctx, panel, P, cr);
    return drawn;
  }

  // The walk up to step k: discarded points fade, the current circle and the
  // points it discards are red, the filtered points appear as they are made;
  // after the last step, the reconstruction over the filtered points.
  function drawCrwn(ctx, panel, noisyPts, crwn, drawn) {
    const total = crwn.circles.length;
    const k = Math.min(state.walkStep, total);
    const done = [];
    for (let s = 0; s < k - 1; s++) for (const i of crwn.circles[s].inside) done.push(noisyPts[i]);
    drawPoints(ctx, panel, toFlat(done), "#e4e4e4", 2);
    if (k > 0 && k < total) {
      const cur = crwn.circles[k - 1];
      drawPoints(ctx, panel, toFlat(cur.inside.map((i) => noisyPts[i])), "#d00", 2.5);
    }
    ctx.lineWidth = 1;
    for (let s = 0; s < k; s++) {
      const c = crwn.circles[s];
      const [x, y] = toScreen(c.center, panel);
      ctx.beginPath();
      ctx.arc(x, y, c.radius * view.scale, 0, 2 * Math.PI);
      const current = s === k - 1 && k < total;
      ctx.strokeStyle = current ? "#d00" : CIRCLE_COLOR;
      ctx.globalAlpha = current ? 1 : 0.35;
      ctx.stroke();
      ctx.globalAlpha = 1;
    }
    if (k === total) {
      drawn.crwn = strokeEdges(ctx, panel, crwn.flat, crwn.edges, layerOf("crwn").color, 2.5);
      drawPoints(ctx, panel, crwn.flat, FILTERED_COLOR, 3);
    } else {
      drawPoints(ctx, panel, toFlat(crwn.circles.slice(0, k).map((c) => c.pick).filter((p) => p)), FILTERED_COLOR, 3);
    }
  }

  // Drawing is coalesced into animation frames: many changes, one frame.
  let frame = null;
  function draw() {
    if (frame === null) frame = requestAnimationFrame(() => { frame = null; drawNow(); });
  }

  function drawNow() {
    const started = performance.now();
    const kind = drawFrame();
    const ms = performance.now() - started;
    if (state.timing) state.timing.draw_ms = ms;
    state.frames.push({ kind, ms });
    if (state.frames.length > 400) state.frames.splice(0, state.frames.length - 400);
    if (kind === "full") state.lastDrawAt = performance.now();
  }

  // ---- large inputs: edges and points written into the pixels ------------
  // Above LARGE points the canvas's own stroking (antialiased, one path per
  // layer) takes a second per frame in a software-rendered browser; the
  // layers' edges and the points are then drawn by a plain line walk into an
  // ImageData (1 px lines, 2 px for layers of width >= 2; no antialiasing),
  // tens of milliseconds for 3 * 10^5 edges. The few things drawn on top
  // (Voronoi rays, CR's dashed deleted edges, CRWN) stay canvas strokes.
  const LARGE = 20000;

  function rgba(hex) {
    const v = parseInt(hex.slice(1), 16);
    return (0xff000000 | ((v & 0xff) << 16) | (v & 0xff00) | ((v >> 16) & 0xff)) >>> 0;
  }

  // Clips the segment to [0, W) x [0, H) (Liang–Barsky); null if outside.
  function clip(x0, y0, x1, y1, W, H) {
    let t0 = 0, t1 = 1;
    const dx = x1 - x0, dy = y1 - y0;
    for (const [p, q] of [[-dx, x0], [dx, W - 1 - x0], [-dy, y0], [dy, H - 1 - y0]]) {
      if (p === 0) { if (q < 0) return null; continue; }
      const r = q / p;
      if (p < 0) { if (r > t1) return null; if (r > t0) t0 = r; } else { if (r < t0) return null; if (r < t1) t1 = r; }
    }
    return [x0 + t0 * dx, y0 + t0 * dy, x0 + t1 * dx, y0 + t1 * dy];
  }

  // One line from (x0, y0) to (x1, y1), device pixels, clipped to the buffer.
  function rasterLine(buf, W, H, x0, y0, x1, y1, c, thick) {
    const W1 = W - 1, H1 = H - 1;
    if (!isFinite(x0 + y0 + x1 + y1)) return; // beyond float32 at this zoom
    if ((x0 < 0 && x1 < 0) || (y0 < 0 && y1 < 0) || (x0 > W1 && x1 > W1) || (y0 > H1 && y1 > H1)) return;
    if (x0 < 0 || y0 < 0 || x1 < 0 || y1 < 0 || x0 > W1 || y0 > H1 || x1 > W1 || y1 > H1) {
      const q = clip(x0, y0, x1, y1, W, H);
      if (!q) return;
      [x0, y0, x1, y1] = q;
    }
    // Inside [0, W - 1] x [0, H - 1] now: every step lands in the buffer.
    const n = Math.max(1, Math.ceil(Math.max(Math.abs(x1 - x0), Math.abs(y1 - y0))));
    const sx = (x1 - x0) / n, sy = (y1 - y0) / n;
    let x = x0 + 0.5, y = y0 + 0.5;
    if (!thick) {
      // (A float walk: faster in V8 than integer Bresenham's branches.)
      for (let i = 0; i <= n; i++, x += sx, y += sy) buf[(y | 0) * W + (x | 0)] = c;
      return;
    }
    for (let i = 0; i <= n; i++, x += sx, y += sy) {
      const xi = Math.min(x | 0, W1), yi = Math.min(y | 0, H1);
      const at = yi * W + xi;
      buf[at] = c;
      if (xi + 1 < W) buf[at + 1] = c;
      if (yi + 1 < H) { buf[at + W] = c; if (xi + 1 < W) buf[at + W + 1] = c; }
    }
  }

  // The line walk runs hot at 10^5 points; a first call on a few thousand
  // tiny lines when the page loads lets the engine compile it before the
  // first large layer (which otherwise pays a few hundred ms once).
  function warmRaster() {
    const buf = new Uint32Array(64 * 64);
    for (let k = 0; k < 20000; k++) {
      const a = (k * 7919) % 97, b = (k * 104729) % 89;
      rasterLine(buf, 64, 64, a - 16, b - 12, 80 - b, 70 - a, 0xff000000, k % 3 === 0);
    }
  }

  function rasterEdges(buf, W, H, X, Y, E, color, thick) {
    const c = rgba(color);
    for (let k = 0; k + 1 < E.length; k += 2) rasterLine(buf, W, H, X[E[k]], Y[E[k]], X[E[k + 1]], Y[E[k + 1]], c, thick);
  }

  // Voronoi rays (vertex, dx, dy in world units; y up), to beyond the buffer.
  function rasterRays(buf, W, H, VX, VY, R, color) {
    const c = rgba(color);
    for (let k = 0; k + 2 < R.length; k += 3) {
      const a = R[k], dx = R[k + 1], dy = -R[k + 2];
      const x0 = VX[a], y0 = VY[a];
      const t = (Math.hypot(x0 - W / 2, y0 - H / 2) + 2 * (W + H)) / (Math.hypot(dx, dy) || 1);
      rasterLine(buf, W, H, x0, y0, x0 + t * dx, y0 + t * dy, c, false);
    }
  }

  function rasterPoints(buf, W, H, X, Y, color) {
    const c = rgba(color);
    for (let i = 0; i < X.length; i++) {
      const xi = Math.round(X[i]) - 1, yi = Math.round(Y[i]) - 1;
      if (xi < 0 || yi < 0 || xi + 1 >= W || yi + 1 >= H) continue;
      const at = yi * W + xi;
      buf[at] = buf[at + 1] = buf[at + W] = buf[at + W + 1] = c;
    }
  }

  // Device-pixel coordinates of flat points under the current view.
  function screenOf(P, panel) {
    const dpr = window.devicePixelRatio || 1;
    const s = view.scale, ox = panel.w / 2 - view.cx * s, oy = panel.h / 2 + view.cy * s;
    const n = P.length / 2, X = new Float32Array(n), Y = new Float32Array(n);
    for (let i = 0; i < n; i++) { X[i] = (P[2 * i] * s + ox) * dpr; Y[i] = (oy - P[2 * i + 1] * s) * dpr; }
    return [X, Y];
  }

  function drawLarge(ctx, panel, canvas, P, layers, keys) {
    const W = canvas.width, H = canvas.height;
    const t0 = performance.now();
    const img = ctx.createImageData(W, H);
    const buf = new Uint32Array(img.data.buffer);
    const [X, Y] = screenOf(P, panel);
    const drawn = {};
    for (const l of LAYERS) {
      if (!keys.includes(l.key) || l.key === "crwn") continue;
      const out = layers && layers[responseKey(l.key)];
      if (!out) continue;
      if (l.key === "voronoi") {
        const [VX, VY] = screenOf(out.vertices, panel);
        rasterEdges(buf, W, H, VX, VY, out.edges, l.color, false);
        rasterRays(buf, W, H, VX, VY, out.rays, l.color);
        rasterPoints(buf, W, H, VX, VY, l.color);
      } else {
        rasterEdges(buf, W, H, X, Y, out.edges, l.color, l.width >= 2);
      }
      drawn[l.key] = out.edges;
    }
    rasterPoints(buf, W, H, X, Y, "#222222");
    const t1 = performance.now();
    ctx.putImageData(img, 0, 0);
    const t2 = performance.now();
    if (layers && keys.includes("voronoi") && layers.voronoi && (layers.voronoi.lines || []).length) {
      // Whole bisector lines (collinear input only; edges and rays are in the pixels).
      drawVoronoi(ctx, panel, Object.assign({}, layers.voronoi, { edges: new Uint32Array(0), rays: new Float64Array(0) }), true);
    }
    if (layers && keys.includes("cr") && layers.cr) drawn["cr-deleted"] = drawDeleted(ctx, panel, P, layers.cr);
    // Where a large frame's time goes (the browser test logs it).
    state.largeSplit = { pixels_ms: t1 - t0, put_ms: t2 - t1, strokes_ms: performance.now() - t2 };
    return drawn;
  }

  // The main panel's content, drawn into `base` at the current view.
  function drawBase() {
    const keys = [...state.on];
    const main = panels.main;
    const ctx = ctxOf(main, base.canvas);
    const ok = resultMatches();
    const res = state.result;
    const P = flatPoints();
    state.drawn = {};
    if (P.length / 2 > LARGE) {
      state.drawn = drawLarge(ctx, main, base.canvas, P, ok ? res.layers : null, keys);
      if (ok && state.mode !== "crwn" && state.on.has("crwn") && res.layers.crwn) {
        drawCrwn(ctx, main, state.points, res.layers.crwn, state.drawn);
      }
      return;
    }
    if (ok) state.drawn = drawLayers(ctx, main, P, res.layers, keys);
    if (ok && state.mode !== "crwn" && state.on.has("crwn") && res.layers.crwn) {
      drawCrwn(ctx, main, state.points, res.layers.crwn, state.drawn);
    }
    drawPoints(ctx, main, P, "#222", 3);
  }

  function drawFrame() {
    const main = panels.main;
    const dpr = window.devicePixelRatio || 1;
    const key = [state.version, view.scale, main.w, main.h, dpr, state.walkStep, state.mode].join(" ");
    const panning = !!drag && drag.kind === "pan";
    let kind = "blit";
    if (base.key !== key || (!panning && (base.cx !== view.cx || base.cy !== view.cy))) {
      drawBase();
      base.key = key;
      base.cx = view.cx;
      base.cy = view.cy;
      kind = "full";
    }
    const ctx = main.canvas.getContext("2d");
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, main.canvas.width, main.canvas.height);
    const dx = Math.round((base.cx - view.cx) * view.scale * dpr), dy = Math.round((view.cy - base.cy) * view.scale * dpr);
    ctx.drawImage(base.canvas, dx, dy);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    if (hover.point !== null && hover.panel === "main" && state.points[hover.point]) {
      const [x, y] = toScreen(state.points[hover.point], main);
      ctx.beginPath(); ctx.arc(x, y, 6, 0, 2 * Math.PI);
      ctx.strokeStyle = "#d00"; ctx.lineWidth = 1.5; ctx.stroke();
    }
    $("title-main").textContent = state.mode === "crwn"
      ? "reference sample (click here) and its CR reconstruction"
      : state.points.length + " points";
    const main_ds = main.canvas.dataset;
    main_ds.points = String(state.points.length);
    main_ds.crEdges = state.drawn.cr ? String(state.drawn.cr.length / 2) : "";

    if (state.mode !== "crwn") return kind;
    const ok = resultMatches();
    const res = state.result;
    const noisy = panels.noisy;
    const nctx = ctxOf(noisy);
    state.drawnNoisy = {};
    if (ok && res.noisy) {
      // The reference reconstruction, faint, for comparison.
      if (res.layers.cr) {
        nctx.globalAlpha = 0.25;
        strokeEdges(nctx, noisy, flatPoints(), res.layers.cr.edges, "#27ae60", 3);
        nctx.globalAlpha = 1;
      }
      const crwn = res.noisy.layers.crwn;
      const k = crwn ? Math.min(state.walkStep, crwn.circles.length) : 0;
      // Before the walk reaches a point it is grey; drawCrwn repaints the discarded ones.
      drawPoints(nctx, noisy, res.noisy.flat, "#888", 2);
      if (crwn) drawCrwn(nctx, noisy, res.noisy.points, crwn, state.drawnNoisy);
      $("walk-step-value").textContent = k + "/" + (crwn ? crwn.circles.length : 0);
    }
    return kind;
  }

  // ---- table --------------------------------------------------------------------
  function updateTable() {
    const tbody = $("table").querySelector("tbody");
    tbody.textContent = "";
    const res = state.result;
    if (!res) return;
    const order = (r) => LAYERS.findIndex((l) => l.key === r.layer.split("=")[0]);
    const byOrder = (t) => (t || []).slice().sort((a, b) => order(a) - order(b));
    const rows = byOrder(res.table).map((r) => [r, ""]);
    if (res.noisy) for (const r of byOrder(res.noisy.table)) rows.push([r, " (noisy)"]);
    for (const [r, suffix] of rows) {
      const tr = document.createElement("tr");
      const base = r.layer.split("=")[0];
      const l = layerOf(base);
      const sw = document.createElement("td");
      sw.innerHTML = '<span class="swatch"></span>';
      sw.firstChild.style.background = l ? l.color : "#000";
      tr.appendChild(sw);
      for (const v of [r.layer + suffix, r.edges, fmt(r.length), r.components, r.max_degree, (r.time_s * 1000).toFixed(2)]) {
        const td = document.createElement("td");
        td.textContent = String(v);
        tr.appendChild(td);
      }
      tbody.appendChild(tr);
    }
    const errs = Object.entries(res.errors || {}).concat(Object.entries((res.noisy && res.noisy.errors) || {}));
    let text = res.n + " points, " + res.distinct + " distinct (" + res.duplicates + " duplicate copies dropped); triangulation " +
      (res.triangulate_s * 1000).toFixed(2) + " ms.";
    if (res.noisy) text += " Noisy copy: " + res.noisy.points.length + " points.";
    const tm = state.timing;
    if (tm) text += " Last request: encode " + tm.encode_ms.toFixed(0) + " ms, server and transfer " + tm.server_ms.toFixed(0) +
      " ms, decode " + tm.decode_ms.toFixed(0) + " ms (" +
      (tm.bytes_sent / 1e6).toFixed(2) + " MB sent, " + (tm.bytes_received / 1e6).toFixed(2) + " MB received).";
    for (const [k, m] of errs) text += " " + k + ": " + m + ".";
    $("summary").textContent = text;
    // The radius CRWN used, as the server answers it.
    const cw = currentCrwn();
    $("radius-used").textContent = cw && typeof cw.radius === "number"
      ? "used: " + fmt(cw.radius) + (typeof cw.rho === "number" ? " (rho " + fmt(cw.rho) + ")" : "")
      : state.radius === null ? "default" : "";
    const list = $("hierarchy-list");
    list.textContent = "";
    const h = res.hierarchy;
    if (h && h.inclusions) {
      for (const i of h.inclusions) {
        const li = document.createElement("li");
        const why = i.holds ? "holds" : i.theorem ? "FAILS (a theorem: a bug)" :
          "fails by " + i.missing + " edge(s)" + (i.explained_by_ties ? ", explained by ties" : "");
        li.textContent = i.sub + " ⊆ " + i.sup + ": " + why;
        if (!i.holds) li.className = "fails";
        list.appendChild(li);
      }
    } else if (h && h.error) {
      list.textContent = "hierarchy: " + h.error;
    }
  }
  function fmt(x) {
    if (x === null || x === undefined || x === Infinity) return "∞";
    return Math.abs(x) >= 1e5 || (Math.abs(x) < 1e-3 && x !== 0) ? x.toExponential(4) : x.toFixed(4);
  }

  // ---- mouse and keys ----------------------------------------------------------
  const hover = { point: null, panel: null };
  let drag = null; // {kind: 'point'|'pan'|'click', index, x0, y0, moved}

  function nearestPoint(sx, sy, panel) {
    const s = view.scale, ox = panel.w / 2 - view.cx * s, oy = panel.h / 2 + view.cy * s;
    let best = null, bd = HIT_PX * HIT_PX;
    const pts = state.points;
    for (let i = 0; i < pts.length; i++) {
      const dx = pts[i][0] * s + ox - sx, dy = oy - pts[i][1] * s - sy;
      const d = dx * dx + dy * dy;
      if (d <= bd) { bd = d; best = i; }
    }
    return best;
  }

  function deletedEdgeNear(sx, sy, panel) {
    if (!resultMatches() || !state.on.has("cr")) return null;
    const cr = state.result.layers.cr;
    if (!cr) return null;
    let best = null, bd = 5 * 5;
    const D = cr.deleted;
    for (let k = 0; k + 4 < D.length; k += 5) {
      const a = toScreen(state.points[D[k]], panel), b = toScreen(state.points[D[k + 1]], panel);
      const vx = b[0] - a[0], vy = b[1] - a[1];
      const t = Math.max(0, Math.min(1, ((sx - a[0]) * vx + (sy - a[1]) * vy) / (vx * vx + vy * vy || 1)));
      const ex = a[0] + t * vx - sx, ey = a[1] + t * vy - sy;
      const dist = ex * ex + ey * ey;
      if (dist < bd) { bd = dist; best = Array.from(D.subarray(k, k + 5)); }
    }
    return best;
  }

  function pos(ev, panel) {
    const r = panel.canvas.getBoundingClientRect();
    return [ev.clientX - r.left, ev.clientY - r.top];
  }

  function attach(name) {
    const panel = panels[name];
    const canvas = panel.canvas;
    const editable = name === "main"; // points are entered on the main (reference) panel
    canvas.addEventListener("contextmenu", (ev) => {
      ev.preventDefault();
      if (!editable) return;
      const [sx, sy] = pos(ev, panel);
      const i = nearestPoint(sx, sy, panel);
      if (i !== null) removePoint(i);
    });
    canvas.addEventListener("mousedown", (ev) => {
      if (ev.button !== 0) return;
      const [sx, sy] = pos(ev, panel);
      const i = editable ? nearestPoint(sx, sy, panel) : null;
      drag = { kind: i !== null ? "point" : "click", index: i, x0: sx, y0: sy, moved: false, panel: name, cx: view.cx, cy: view.cy };
      ev.preventDefault();
    });
    canvas.addEventListener("mousemove", (ev) => {
      const [sx, sy] = pos(ev, panel);
      if (!drag) {
        const i = editable ? nearestPoint(sx, sy, panel) : null;
        if (i !== hover.point || hover.panel !== name) { hover.point = i; hover.panel = name; draw(); }
        showTooltip(ev, deletedEdgeNear(sx, sy, panel));
      }
    });
    canvas.addEventListener("mouseleave", () => { hover.point = null; showTooltip(null, null); draw(); });
    canvas.addEventListener("wheel", (ev) => {
      ev.preventDefault();
      const [sx, sy] = pos(ev, panel);
      const before = toWorld(sx, sy, panel);
      view.scale *= Math.exp(-ev.deltaY * 0.0015);
      const after = toWorld(sx, sy, panel);
      view.cx += before[0] - after[0];
      view.cy += before[1] - after[1];
      view.fitted = true;
      view.auto = false;
      draw();
    }, { passive: false });
  }

  window.addEventListener("mousemove", (ev) => {
    if (!drag) return;
    const panel = panels[drag.panel];
    const [sx, sy] = pos(ev, panel);
    if (Math.abs(sx - drag.x0) + Math.abs(sy - drag.y0) > 3) drag.moved = true;
    if (!drag.moved) return;
    if (drag.kind === "point") {
      // A new array: the answer of the old array stays valid for indices.
      const pts = state.points.slice();
      pts[drag.index] = toWorld(sx, sy, panel);
      state.points = pts;
      state.resultFor = state.result ? pts : null;
      changed(false); // debounced: one request when the drag pauses
    } else {
      if (drag.kind === "click") drag.kind = "pan";
      view.cx = drag.cx - (sx - drag.x0) / view.scale;
      view.cy = drag.cy + (sy - drag.y0) / view.scale;
      view.fitted = true;
      view.auto = false;
      draw();
    }
  });
  window.addEventListener("mouseup", (ev) => {
    if (!drag) return;
    const d = drag;
    drag = null;
    const panel = panels[d.panel];
    if (d.kind === "click" && !d.moved && d.panel === "main") {
      const [sx, sy] = pos(ev, panel);
      addPoint(toWorld(sx, sy, panel));
    } else if (d.kind === "point" && d.moved) {
      changed(true);
    } else if (d.kind === "pan") {
      draw(); // the full drawing at the new place
    }
  });

  window.addEventListener("keydown", (ev) => {
    if (ev.target.closest && ev.target.closest("input, textarea, select")) return;
    if ((ev.key === "Delete" || ev.key === "Backspace") && hover.point !== null && hover.panel === "main") {
      removePoint(hover.point);
      ev.preventDefault();
    } else if (ev.key === "v") toggle("voronoi");
    else if (ev.key === "r") toggle("rng");
    else if (ev.key === "e") toggle("cr");
    else if (ev.key === "f") fit();
  });

  function showTooltip(ev, d) {
    const tip = $("tooltip");
    if (!d || !ev) { tip.hidden = true; return; }
    tip.hidden = false;
    tip.textContent = "deleted edge " + d[0] + "–" + d[1] + "\n|p_i p_j| = " + fmt(d[2]) +
      "\nd_i = " + fmt(d[3]) + "\nd_j = " + fmt(d[4]) + "\nmax(d_i, d_j) < |p_i p_j|";
    // Beside the pointer, flipped to its other side where the window ends.
    const r = tip.getBoundingClientRect();
    const W = document.documentElement.clientWidth, H = document.documentElement.clientHeight;
    let x = ev.clientX + 14, y = ev.clientY + 10;
    if (x + r.width > W - 2) x = ev.clientX - 14 - r.width;
    if (y + r.height > H - 2) y = ev.clientY - 10 - r.height;
    tip.style.left = Math.max(2, Math.min(x, W - r.width - 2)) + "px";
    tip.style.top = Math.max(2, Math.min(y, H - r.height - 2)) + "px";
  }

  function addPoint(p) {
    state.points = state.points.concat([p]);
    changed(true);
  }
  function removePoint(i) {
    state.points = state.points.filter((_, k) => k !== i);
    hover.point = null;
    changed(true);
  }
  function setPoints(pts, refit) {
    state.points = pts;
    state.result = null;
    if (refit) { view.fitted = false; resize(); fit(); }
    changed(true);
  }

  // ---- controls ---------------------------------------------------------------------
  function toggle(key) {
    if (state.on.has(key)) state.on.delete(key);
    else state.on.add(key);
    syncControls();
    changed(true);
  }

  function syncControls() {
    for (const l of LAYERS) {
      const box = $("layer-" + l.key);
      if (box) box.checked = state.on.has(l.key);
    }
    $("btn-voronoi").classList.toggle("on", state.on.has("voronoi"));
    $("btn-rng").classList.toggle("on", state.on.has("rng"));
    $("btn-remove").classList.toggle("on", state.on.has("cr"));
  }

  function buildLayerBoxes() {
    const box = $("layers");
    for (const l of LAYERS) {
      const label = document.createElement("label");
      const input = document.createElement("input");
      input.type = "checkbox";
      input.id = "layer-" + l.key;
      input.addEventListener("change", () => toggle(l.key));
      const sw = document.createElement("span");
      sw.className = "swatch";
      sw.style.background = l.color;
      label.title = l.summary || "";
      label.append(input, sw, document.createTextNode(l.label));
      box.appendChild(label);
    }
  }

  function setMode(mode) {
    state.mode = mode;
    document.body.classList.toggle("crwn", mode === "crwn");
    for (const b of document.querySelectorAll("button.mode")) b.classList.toggle("active", b.dataset.mode === mode);
    if (mode === "crwn") { state.on.add("cr"); state.on.add("crwn"); syncControls(); }
    resize();
    if (state.points.length) fit();
    changed(true);
  }

  const walk = { timer: null };
  // The CRWN answer the walk controls step through: the noisy panel's in CRWN
  // mode, the main panel's otherwise.
  function currentCrwn() {
    const r = state.result;
    if (!r) return null;
    if (state.mode === "crwn") return (r.noisy && r.noisy.layers.crwn) || null;
    return r.layers.crwn || null;
  }
  function crwnCircles() {
    const c = currentCrwn();
    return c ? c.circles.length : 0;
  }
  function updateWalkControls() {
    const n = crwnCircles();
    const s = $("walk-step");
    s.max = String(n);
    state.walkStep = Math.min(state.walkStep, n);
    s.value = String(state.walkStep);
    $("walk-step-value").textContent = state.walkStep + "/" + n;
  }
  function setWalk(k) {
    state.walkStep = Math.max(0, Math.min(k, crwnCircles()));
    updateWalkControls();
    draw();
  }

  function download(name, type, text) {
    const url = URL.createObjectURL(new Blob([text], { type }));
    const a = document.createElement("a");
    a.href = url;
    a.download = name;
    document.body.appendChild(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 1000);
  }

  // The contract's text format; JavaScript prints the shortest decimal that
  // reads back to the same double, so the export is exact (and -0 stays -0).
  function num(x) { return Object.is(x, -0) ? "-0" : String(x); }
  function exportText() {
    return state.points.map((p) => num(p[0]) + " " + num(p[1])).join("\n") + (state.points.length ? "\n" : "");
  }

  async function importText(text) {
    setStatus("importing…", "busy");
    state.pending++;
    try {
      const res = await fetch("/api/import", { method: "POST", headers: { "Content-Type": "text/plain" }, body: text });
      const answer = await res.json();
      if (!res.ok) throw new Error(answer.error || res.statusText);
      setPoints(answer.points, true);
    } catch (e) {
      setStatus("import error: " + (e.message || e), "error");
    } finally {
      state.pending--;
    }
  }

  async function loadPreset() {
    const body = { curve: $("preset-curve").value, n: Number($("preset-n").value), seed: Number($("preset-seed").value) };
    const eps = $("preset-eps").value.trim();
    if (eps !== "") body.eps = Number(eps);
    setStatus("sampling…", "busy");
    state.pending++;
    try {
      const res = await fetch("/api/preset", { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body) });
      const answer = await res.json();
      if (!res.ok) throw new Error(answer.error || res.statusText);
      setPoints(answer.points, true);
    } catch (e) {
      setStatus("preset error: " + (e.message || e), "error");
    } finally {
      state.pending--;
    }
  }

  function exportSvg() {
    const panel = panels.main;
    const w = Math.round(panel.w), h = Math.round(panel.h);
    const out = ['<svg xmlns="http://www.w3.org/2000/svg" width="' + w + '" height="' + h + '" viewBox="0 0 ' + w + " " + h + '">',
      '<rect width="100%" height="100%" fill="#fff"/>'];
    const line = (a, b, color, width, dash) => {
      const p = toScreen(a, panel), q = toScreen(b, panel);
      out.push('<line x1="' + p[0].toFixed(2) + '" y1="' + p[1].toFixed(2) + '" x2="' + q[0].toFixed(2) + '" y2="' + q[1].toFixed(2) +
        '" stroke="' + color + '" stroke-width="' + width + '"' + (dash ? ' stroke-dasharray="5 4"' : "") + "/>");
    };
    const res = state.result;
    if (resultMatches()) {
      for (const l of LAYERS) {
        if (!state.on.has(l.key)) continue;
        const o = res.layers[responseKey(l.key)];
        if (!o) continue;
        if (l.key === "voronoi") {
          const V = pairsOf(o.vertices);
          for (const [a, b] of pairsOf(o.edges)) line(V[a], V[b], l.color, 1);
          continue;
        }
        if (l.key === "crwn") continue;
        if (o.edges) for (const [i, j] of pairsOf(o.edges)) line(state.points[i], state.points[j], l.color, l.width);
      }
      if (state.on.has("cr") && res.layers.cr) {
        for (const [i, j] of pairsOf(res.layers.cr.deletedEdges)) {
          line(state.points[i], state.points[j], "#ffffff", 3.5);
          line(state.points[i], state.points[j], DELETED_COLOR, 1.5, true);
        }
      }
    }
    for (const p of state.points) {
      const [x, y] = toScreen(p, panel);
      out.push('<circle cx="' + x.toFixed(2) + '" cy="' + y.toFixed(2) + '" r="2.5" fill="#222"/>');
    }
    out.push("</svg>");
    const svg = out.join("\n") + "\n";
    download("lune.svg", "image/svg+xml", svg);
    return svg;
  }

  async function loadInfo() {
    try {
      const res = await fetch("/api/info");
      state.info = await res.json();
      LAYERS = layersFromInfo(state.info);
      buildLayerBoxes();
      syncControls();
      const sel = $("preset-curve");
      for (const name of state.info.presets || []) {
        const o = document.createElement("option");
        o.value = o.textContent = name;
        sel.appendChild(o);
      }
    } catch (e) {
      setStatus("cannot read /api/info: " + e, "error");
    }
  }

  function wire() {
    attach("main");
    attach("noisy");
    $("btn-voronoi").addEventListener("click", () => toggle("voronoi"));
    $("btn-rng").addEventListener("click", () => toggle("rng"));
    $("btn-remove").addEventListener("click", () => toggle("cr"));
    $("btn-reset").addEventListener("click", () => { view.fitted = false; setPoints([], false); resize(); });
    for (const b of document.querySelectorAll("button.mode")) b.addEventListener("click", () => setMode(b.dataset.mode));
    const slider = (id, key, field) => {
      $(id).addEventListener("input", () => {
        state[field] = Number($(id).value);
        $(id + "-value").textContent = state[field].toFixed(2);
        if (state.on.has(key)) changed(false);
      });
    };
    slider("beta", "beta", "beta");
    slider("beta-circle", "beta-circle", "betaCircle");
    $("hierarchy").addEventListener("change", () => { state.hierarchy = $("hierarchy").checked; changed(true); });
    $("hull").addEventListener("change", () => { state.hull = $("hull").value; changed(true); });
    $("radius").addEventListener("change", () => {
      const t = $("radius").value.trim();
      const x = Number(t);
      if (t === "") {
        state.radius = null; // the server's default
        state.radiusError = null;
      } else if (/^\+?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(t) && isFinite(x) && x > 0) {
        state.radius = x;
        state.radiusError = null;
      } else {
        state.radiusError = t;
      }
      $("radius").classList.toggle("bad", state.radiusError !== null);
      changed(true);
    });
    const noiseField = (id, field) => $(id).addEventListener("change", () => { state.noise[field] = Number($(id).value); changed(true); });
    noiseField("noise-eps", "eps");
    noiseField("noise-copies", "copies");
    noiseField("noise-seed", "seed");
    $("walk-step").addEventListener("input", () => setWalk(Number($("walk-step").value)));
    $("walk-back").addEventListener("click", () => setWalk(state.walkStep - 1));
    $("walk-next").addEventListener("click", () => setWalk(state.walkStep + 1));
    $("walk-end").addEventListener("click", () => setWalk(crwnCircles()));
    $("walk-play").addEventListener("click", () => {
      clearInterval(walk.timer);
      setWalk(0);
      walk.timer = setInterval(() => {
        if (state.walkStep >= crwnCircles()) { clearInterval(walk.timer); walk.timer = null; return; }
        setWalk(state.walkStep + 1);
      }, 250);
    });
    $("preset-load").addEventListener("click", loadPreset);
    $("import-text").addEventListener("click", () => importText($("points-text").value));
    $("import-file").addEventListener("change", async () => {
      const f = $("import-file").files[0];
      if (f) importText(await f.text());
    });
    $("export-text").addEventListener("click", () => {
      const t = exportText();
      $("points-text").value = t;
      download("points.txt", "text/plain", t);
    });
    $("export-svg").addEventListener("click", exportSvg);
    window.addEventListener("resize", onWindowResize);
    resize();
    syncControls();
    loadInfo();
    setTimeout(warmRaster, 0);
  }

  // What the page exposes (the browser test reads it; a researcher may script it).
  window.lune = {
    state,
    view,
    exportText,
    exportSvg,
    setPoints: (pts) => setPoints(pts, true),
    toggle,
    fit,
    toScreen: (p) => toScreen(p, panels.main),
    // True when no request is pending and the last answer is drawn.
    // (A preset being sampled or a file being imported is not idle.)
    idle: () => state.info !== null && state.pending === 0 && !state.inFlight && !state.dirty &&
      state.answered === state.seq && frame === null,
    // The edges a layer was drawn with in the last full frame, as [i, j]
    // pairs (`cr-deleted` too); `noisy` for the CRWN panel.
    drawn: (key, noisy) => pairsOf((noisy ? state.drawnNoisy : state.drawn)[key]),
    // The layers and the colours they are drawn in (and CR's deleted edges').
    layers: () => LAYERS.map((l) => ({ key: l.key, color: l.color })).concat([{ key: "cr-deleted", color: DELETED_COLOR }]),
    // Draws now (not at the next animation frame).
    drawNow: () => drawNow(),
  };
  wire();
})();
