// elastocap explorer and calculator. Every number shown is from the server's JSON API, which
// is the CLI's own output (/api/v1/COMMAND?flag=value). The plots are SVG drawn here (no
// library): a line/point chart with linear or log axes, ticks, a legend and markers.
'use strict';

const $ = (id) => document.getElementById(id);
const SVGNS = 'http://www.w3.org/2000/svg';

// What the browser test reads: redraw count and latency, errors.
const probe = (window.elastocap = { redraws: 0, calcRedraws: 0, lastRedrawMs: NaN, redrawMs: [], calcMs: [], errors: [] });
window.addEventListener('error', (e) => probe.errors.push(String(e.message)));
window.addEventListener('unhandledrejection', (e) => probe.errors.push(String(e.reason)));

// ---------------------------------------------------------------------------------------------
// API

/** GET /api/v1/PATH?params; resolves to {ok, status, text, json, error, messages}. */
async function api(path, params) {
  const qs = new URLSearchParams();
  for (const [k, v] of Object.entries(params)) if (v !== undefined && v !== null) qs.append(k, v);
  const url = '/api/v1/' + path + '?' + qs.toString();
  $('last-request').textContent = 'GET ' + url;
  const r = await fetch(url, { cache: 'no-store' });
  const text = await r.text();
  let messages = [];
  const h = r.headers.get('x-elastocap-messages');
  if (h) { try { messages = JSON.parse(h); } catch (_) { messages = [h]; } }
  const out = { ok: r.ok, status: r.status, text, url, messages, json: null, error: null };
  if (text.startsWith('{')) { try { out.json = JSON.parse(text); } catch (_) { /* not JSON */ } }
  if (!r.ok) out.error = out.json && out.json.error ? out.json.error : text;
  return out;
}

/** A CSV document (the CLI's: no quoted commas) as an array of row objects. */
function parseCsv(text) {
  const lines = text.trim().split('\n');
  const head = lines[0].split(',');
  return lines.slice(1).map((l) => {
    const cells = l.split(',');
    const row = {};
    head.forEach((h, i) => {
      const c = cells[i];
      const v = Number(c);
      row[h] = c === '' || Number.isNaN(v) ? c : v;
    });
    return row;
  });
}

// ---------------------------------------------------------------------------------------------
// Numbers

/** The shortest round-trip text of a number (what JSON holds), or '—'. */
const exact = (v) => {
  if (v === null || v === undefined) return '—';
  const a = Math.abs(v);
  return a !== 0 && (a < 1e-3 || a >= 1e6) ? v.toExponential() : String(v);
};
/** A number to `d` significant digits (exponent form when small or large). */
const sig = (v, d = 4) => {
  if (v === null || v === undefined || !Number.isFinite(v)) return '—';
  const a = Math.abs(v);
  if (a !== 0 && (a < 1e-3 || a >= 1e6)) return Number(v.toPrecision(d)).toExponential();
  return Number(v.toPrecision(d)).toString();
};
const pm = (v) => (v === null || v === undefined ? '' : '± ' + v.toExponential(1));

// ---------------------------------------------------------------------------------------------
// Errors next to the fields

/** Clears the messages and marks of a form. */
function clearErrors(form, general) {
  form.querySelectorAll('.err').forEach((e) => { e.textContent = ''; });
  form.querySelectorAll('.bad').forEach((e) => e.classList.remove('bad'));
  $(general).textContent = '';
}

/**
 * The flag a message is about: `invalid --radius …`, clap's `… for '--tension <S>'`; of the
 * flags before the first colon (`--layer -1 --poisson 0.5: invalid T … = -1: …`) the one whose
 * value the message quotes after `= `, else the last; else the first named.
 */
function flagOf(message) {
  const direct = /invalid --([a-z][a-z-]*)/.exec(message) || /for '--([a-z][a-z-]*)/.exec(message);
  if (direct) return direct[1];
  const head = message.split(': ')[0];
  const before = head.match(/--[a-z][a-z-]*/g);
  if (before && head !== message) {
    const quoted = /= (\S+?):/.exec(message.slice(head.length));
    const pairs = Array.from(head.matchAll(/--([a-z][a-z-]*) (\S+)/g));
    const named = quoted ? pairs.find((m) => m[2] === quoted[1]) : null;
    return named ? named[1] : before[before.length - 1].slice(2);
  }
  const any = /--([a-z][a-z-]*)/.exec(message);
  return any ? any[1] : null;
}

/** Shows `message` (the CLI's words) next to the field of the flag it names, else generally. */
function showError(form, general, message) {
  const flag = flagOf(message);
  let slot = flag ? form.querySelector('.err[data-for="' + flag + '"]') : null;
  if (!slot) {
    // no flag named: a field whose alias the message names (e.g. "the sphere on a layer")
    slot = Array.from(form.querySelectorAll('.err[data-alias]')).find((e) => new RegExp('\\b' + e.dataset.alias + '\\b').test(message)) || null;
  }
  if (slot) {
    slot.textContent = message;
    const input = form.querySelector('[data-flag="' + flag + '"]');
    if (input) input.classList.add('bad');
  } else {
    $(general).textContent = message;
  }
}

// ---------------------------------------------------------------------------------------------
// SVG charts

function el(name, attrs, parent) {
  const e = document.createElementNS(SVGNS, name);
  for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}
function text(parent, x, y, s, attrs) {
  const t = el('text', Object.assign({ x, y, 'font-size': 11, fill: '#1d232b', 'font-family': 'DejaVu Sans, sans-serif' }, attrs || {}), parent);
  t.textContent = s;
  return t;
}

function niceStep(span, n) {
  const raw = span / n;
  const p = Math.pow(10, Math.floor(Math.log10(raw)));
  const f = raw / p;
  return (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * p;
}
function linTicks(lo, hi, n) {
  const s = niceStep(hi - lo || 1, n);
  const out = [];
  for (let v = Math.ceil(lo / s) * s; v <= hi + s * 1e-9; v += s) out.push(Math.abs(v) < s * 1e-9 ? 0 : v);
  return out;
}
function logTicks(lo, hi) {
  const a = Math.floor(Math.log10(lo)), b = Math.ceil(Math.log10(hi));
  const every = Math.max(1, Math.ceil((b - a) / 7));
  const mult = b - a <= 3 ? [1, 2, 5] : [1];
  const out = [];
  for (let e = a; e <= b; e += every) {
    for (const m of mult) { const v = m * Math.pow(10, e); if (v >= lo * 0.999 && v <= hi * 1.001) out.push(v); }
  }
  return out;
}
function tickLabel(v, log) {
  if (log) {
    const e = Math.floor(Math.log10(v) + 1e-9), m = Math.round(v / Math.pow(10, e));
    const p = e === 0 ? '1' : e === 1 ? '10' : '1e' + e;
    return m === 1 ? p : e === 0 ? String(m) : e === 1 ? String(m * 10) : m + 'e' + e;
  }
  const a = Math.abs(v);
  if (a !== 0 && (a < 1e-3 || a >= 1e5)) return v.toExponential(0);
  return Number(v.toPrecision(6)).toString();
}

/**
 * Draws a chart into `svg`: spec = {xlabel, ylabel, xlog, ylog, xrange?, yrange?, legend:
 * 'tl'|'tr'|'bl'|'br', series: [{name, points: [[x, y]], color, width, dash, marker}]}.
 * Returns the scales {sx, sy} for annotations. Each series is a <g data-series=NAME>.
 */
function chart(svg, spec) {
  while (svg.firstChild) svg.removeChild(svg.firstChild);
  const W = 560, H = 330, L = 64, R = 14, T = 12, B = 42;
  const ok = (p) => Number.isFinite(p[0]) && Number.isFinite(p[1]) && (!spec.xlog || p[0] > 0) && (!spec.ylog || p[1] > 0);
  const all = spec.series.flatMap((s) => (s.fit === false ? [] : s.points.filter(ok)));
  if (!all.length) { text(svg, W / 2, H / 2, 'no data', { 'text-anchor': 'middle' }); return null; }
  const ext = (i, log, given) => {
    if (given) return given;
    let lo = Math.min(...all.map((p) => p[i])), hi = Math.max(...all.map((p) => p[i]));
    if (log) { if (hi / lo < 10) { lo /= 2; hi *= 2; } return [lo, hi]; }
    if (hi === lo) { lo -= 1; hi += 1; }
    const pad = (hi - lo) * 0.05;
    return [lo - pad, hi + pad];
  };
  const [x0, x1] = ext(0, spec.xlog, spec.xrange), [y0, y1] = ext(1, spec.ylog, spec.yrange);
  const f = (v, lo, hi, log) => (log ? (Math.log(v) - Math.log(lo)) / (Math.log(hi) - Math.log(lo)) : (v - lo) / (hi - lo));
  const sx = (v) => L + f(v, x0, x1, spec.xlog) * (W - L - R);
  const sy = (v) => H - B - f(v, y0, y1, spec.ylog) * (H - T - B);
  el('rect', { x: 0, y: 0, width: W, height: H, fill: '#ffffff' }, svg);
  const grid = el('g', { stroke: '#e6e9ed', 'stroke-width': 1 }, svg);
  const xt = spec.xlog ? logTicks(x0, x1) : linTicks(x0, x1, 6);
  const yt = spec.ylog ? logTicks(y0, y1) : linTicks(y0, y1, 5);
  for (const v of xt) {
    el('line', { x1: sx(v), x2: sx(v), y1: T, y2: H - B }, grid);
    text(svg, sx(v), H - B + 14, tickLabel(v, spec.xlog), { 'text-anchor': 'middle', fill: '#5d6773' });
  }
  for (const v of yt) {
    el('line', { x1: L, x2: W - R, y1: sy(v), y2: sy(v) }, grid);
    text(svg, L - 5, sy(v) + 4, tickLabel(v, spec.ylog), { 'text-anchor': 'end', fill: '#5d6773' });
  }
  el('rect', { x: L, y: T, width: W - L - R, height: H - T - B, fill: 'none', stroke: '#8a939e' }, svg);
  text(svg, (L + W - R) / 2, H - 6, spec.xlabel, { 'text-anchor': 'middle' });
  text(svg, 14, (T + H - B) / 2, spec.ylabel, { 'text-anchor': 'middle', transform: 'rotate(-90 14 ' + (T + H - B) / 2 + ')' });
  const clipId = svg.id + '-clip';
  const clip = el('clipPath', { id: clipId }, el('defs', {}, svg));
  el('rect', { x: L, y: T, width: W - L - R, height: H - T - B }, clip);
  const plot = el('g', { 'clip-path': 'url(#' + clipId + ')' }, svg);
  for (const s of spec.series) {
    const g = el('g', { 'data-series': s.name, class: 'series' }, plot);
    const pts = s.points.filter(ok);
    if (s.marker) {
      for (const p of pts) el('circle', { cx: sx(p[0]), cy: sy(p[1]), r: s.size || 4, fill: s.fill || s.color, stroke: s.color, 'stroke-width': 1.5 }, g);
    } else if (pts.length) {
      const d = pts.map((p, i) => (i ? 'L' : 'M') + sx(p[0]).toFixed(2) + ' ' + sy(p[1]).toFixed(2)).join('');
      el('path', { d, fill: 'none', stroke: s.color, 'stroke-width': s.width || 2, 'stroke-dasharray': s.dash || 'none', 'stroke-linejoin': 'round' }, g);
    }
  }
  // legend
  const named = spec.series.filter((s) => s.legend !== false);
  if (named.length) {
    const lw = 14 + Math.max(...named.map((s) => s.name.length)) * 6.3, lh = 16 * named.length + 6;
    const pos = spec.legend || 'tr';
    const lx = pos.endsWith('r') ? W - R - lw - 6 : L + 6, ly = pos.startsWith('t') ? T + 6 : H - B - lh - 6;
    const lg = el('g', { class: 'legend' }, svg);
    el('rect', { x: lx, y: ly, width: lw + 18, height: lh, fill: '#ffffff', 'fill-opacity': 0.9, stroke: '#d6dbe1' }, lg);
    named.forEach((s, i) => {
      const y = ly + 13 + 16 * i;
      if (s.marker) el('circle', { cx: lx + 13, cy: y - 4, r: 4, fill: s.fill || s.color, stroke: s.color }, lg);
      else el('line', { x1: lx + 5, x2: lx + 22, y1: y - 4, y2: y - 4, stroke: s.color, 'stroke-width': s.width || 2, 'stroke-dasharray': s.dash || 'none' }, lg);
      text(lg, lx + 27, y, s.name);
    });
  }
  return { sx, sy, x0, x1, y0, y1, L, T, W, H, B, R };
}

function download(name, type, data) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(new Blob([data], { type }));
  a.download = name;
  document.body.appendChild(a);
  a.click();
  setTimeout(() => { URL.revokeObjectURL(a.href); a.remove(); }, 0);
}
function svgText(id) {
  const s = $(id).cloneNode(true);
  s.setAttribute('xmlns', SVGNS);
  s.setAttribute('width', '1120');
  s.setAttribute('height', '660');
  return '<?xml version="1.0" encoding="UTF-8"?>\n' + new XMLSerializer().serializeToString(s);
}

// ---------------------------------------------------------------------------------------------
// State in the URL

const X_KEYS = ['geometry', 'substrate', 'layer', 'base', 'poisson', 'S', 'given', 'value'];
const C_KEYS = ['geometry', 'radius', 'modulus', 'mu', 'E', 'nu', 'gamma', 'W', 'given', 'value', 'thickness', 'base', 'reflen'];
const xField = { geometry: 'x-geometry', substrate: 'x-substrate', layer: 'x-layer', base: 'x-base', poisson: 'x-poisson', S: 'x-S', value: 'x-value' };
const cField = { geometry: 'c-geometry', radius: 'c-radius', modulus: 'c-modulus', mu: 'c-mu', E: 'c-E', nu: 'c-nu', gamma: 'c-gamma', W: 'c-W', value: 'c-value', thickness: 'c-thickness', base: 'c-base', reflen: 'c-reflen' };
let view = 'explorer';

function getGiven(name) { return document.querySelector('input[name="' + name + '"]:checked').value; }
function setGiven(name, v) { const r = document.querySelector('input[name="' + name + '"][value="' + v + '"]'); if (r) r.checked = true; }

function writeUrl() {
  const p = new URLSearchParams();
  p.set('view', view);
  for (const k of X_KEYS) p.set('x.' + k, k === 'given' ? getGiven('given') : $(xField[k]).value);
  for (const k of C_KEYS) p.set('c.' + k, k === 'given' ? getGiven('c-given') : $(cField[k]).value);
  history.replaceState(null, '', '?' + p.toString());
}
function readUrl() {
  const p = new URLSearchParams(location.search);
  for (const k of X_KEYS) {
    const v = p.get('x.' + k);
    if (v === null) continue;
    if (k === 'given') setGiven('given', v); else $(xField[k]).value = v;
  }
  for (const k of C_KEYS) {
    const v = p.get('c.' + k);
    if (v === null) continue;
    if (k === 'given') setGiven('c-given', v); else $(cField[k]).value = v;
  }
  if (p.get('view') === 'calculator') view = 'calculator';
}

// ---------------------------------------------------------------------------------------------
// Explorer

const xForm = $('explorer-form');
const sweepCache = new Map();
let xInflight = false, xPending = false, xInputAt = null, xLast = null;
probe.busy = () => xInflight || xPending;

function explorerParams() {
  const p = { S: $('x-S').value.trim() };
  p[getGiven('given')] = $('x-value').value.trim();
  if ($('x-substrate').value === 'layer') {
    p.layer = $('x-layer').value.trim();
    p.base = $('x-base').value;
    p.poisson = $('x-poisson').value.trim();
  }
  return p;
}
function syncExplorerLabels() {
  const g = getGiven('given');
  $('x-value-label').textContent = g;
  $('x-value').setAttribute('data-flag', g === 'F' ? 'load' : 'adhesion');
  $('x-layer-fields').hidden = $('x-substrate').value !== 'layer';
}

function explorerInput() {
  syncExplorerLabels();
  if (xInputAt === null) xInputAt = performance.now();
  writeUrl();
  if (xInflight) { xPending = true; return; }
  runExplorer();
}

async function runExplorer() {
  xInflight = true;
  xPending = false;
  const t0 = xInputAt === null ? performance.now() : xInputAt;
  xInputAt = null;
  const geometry = $('x-geometry').value;
  const params = explorerParams();
  $('status').textContent = 'solving…';
  try {
    const [sol, prof] = await Promise.all([
      api(geometry, params),
      api(geometry + '/profile', Object.assign({ points: 161 }, params)),
    ]);
    clearErrors(xForm, 'x-error');
    if (!sol.ok) {
      showError(xForm, 'x-error', sol.error);
      $('status').textContent = 'error (' + sol.status + ')';
    } else {
      xLast = { geometry, params, sol: sol.json, solText: sol.text, profText: prof.ok ? prof.text : '', url: sol.url };
      drawNumbers(sol.json);
      if (prof.ok) {
        const rows = parseCsv(prof.text);
        drawProfile(rows, sol.json);
        drawStress(rows, sol.json.units);
      }
      await drawSweep(geometry, params, sol.json, false);
      const ms = performance.now() - t0;
      probe.lastRedrawMs = ms;
      probe.redrawMs.push(ms);
      probe.redraws += 1;
      document.body.setAttribute('data-redraws', String(probe.redraws));
      $('status').textContent = 'redrawn in ' + ms.toFixed(0) + ' ms';
    }
  } catch (e) {
    $('x-error').textContent = 'request failed: ' + e;
  }
  xInflight = false;
  if (xPending) runExplorer();
}

function drawNumbers(s) {
  const isA = s.given === 'A';
  $('out-S').textContent = exact(s.S);
  $('out-A').textContent = exact(s.A);
  $('out-F').textContent = exact(s.F);
  $('out-A-note').textContent = isA ? 'given' : pm(s.error_estimate) + ' (computed)';
  $('out-F-note').textContent = isA ? pm(s.error_estimate) + ' (computed)' : 'given';
  $('out-u').textContent = exact(s.u_edge);
  $('out-d').textContent = exact(s.indentation);
  $('out-d-err').textContent = pm(s.indentation_error);
  $('out-err').textContent = s.error_estimate.toExponential(2);
  $('out-rel').textContent = s.relative_error_estimate === null ? '' : 'relative ' + s.relative_error_estimate.toExponential(1);
  $('out-n').textContent = exact(s.unknowns);
  $('out-step').textContent = 'sinc step h = ' + s.step;
}

function drawProfile(rows, s) {
  const h0 = rows[0].H, c0 = rows[0].H2;
  const xmax = Math.min(3, rows[rows.length - 1].X);
  const surf = rows.filter((r) => r.X <= xmax).map((r) => [r.X, r.H]);
  const ind = [];
  for (let i = 0; i <= 80; i++) { const x = (1.6 * i) / 80; ind.push([x, h0 + (c0 * x * x) / 2]); }
  const hs = surf.map((p) => p[1]);
  const lo = Math.min(...hs), hi = Math.max(h0 + c0 * 1.28, ...hs);
  const pad = (hi - lo) * 0.08 || 0.1;
  const edge = rows.reduce((a, r) => (Math.abs(r.X - 1) < Math.abs(a.X - 1) ? r : a), rows[0]);
  const he = h0 + c0 / 2;
  const sc = chart($('plot-profile'), {
    xlabel: 'X = x/ℓ', ylabel: 'H = hR/ℓ²', legend: 'tl',
    yrange: [lo - pad, hi + pad], xrange: [0, xmax],
    series: [
      { name: 'indenter', points: ind, color: '#8a939e', width: 6 },
      { name: 'free surface H(X)', points: surf, color: '#1f5fa8', width: 2 },
      { name: 'edge X = 1', points: [[1, edge.X === 1 ? edge.H : he]], color: '#b3261e', marker: true },
    ],
  });
  if (!sc) return;
  // the wetting angle at the edge: the indenter's slope 1 against the free surface's 1 − A
  const g = el('g', { 'data-series': 'wetting angle', class: 'annotation' }, $('plot-profile'));
  const ex = sc.sx(1), ey = sc.sy(he);
  const dir = (slope) => { const dx = sc.sx(1.3) - ex, dy = sc.sy(he + slope * 0.3) - ey; const n = Math.hypot(dx, dy); return [dx / n, dy / n]; };
  const a = dir(c0), b = dir(s.u_edge);
  const len = 70;
  el('line', { x1: ex, y1: ey, x2: ex + a[0] * len, y2: ey + a[1] * len, stroke: '#5d6773', 'stroke-dasharray': '4 3', 'stroke-width': 1.2 }, g);
  el('line', { x1: ex, y1: ey, x2: ex + b[0] * len, y2: ey + b[1] * len, stroke: '#b3261e', 'stroke-width': 1.2 }, g);
  const r = 40, sweep = a[0] * b[1] - a[1] * b[0] > 0 ? 1 : 0;
  el('path', { d: 'M' + (ex + a[0] * r) + ' ' + (ey + a[1] * r) + ' A ' + r + ' ' + r + ' 0 0 ' + sweep + ' ' + (ex + b[0] * r) + ' ' + (ey + b[1] * r), fill: 'none', stroke: '#b3261e', 'stroke-width': 1.5 }, g);
  text(g, ex + 46, ey + 16, 'wetting angle: slope jump A = ' + sig(s.A), { fill: '#b3261e' });
  text(g, ex + 46, ey + 30, 'u(1⁻) = 1, u(1⁺) = 1 − A = ' + sig(s.u_edge), { fill: '#b3261e' });
}

function drawStress(rows, units) {
  const unit = units && units.stress ? units.stress.replace('mu', 'μ').replace(' l', ' ℓ').replace('l/', 'ℓ/') : 'μℓ/R';
  const inside = rows.filter((r) => r.region === 'inside');
  const outside = rows.filter((r) => r.region === 'outside');
  const xmax = 2;
  chart($('plot-stress'), {
    xlabel: 'X = x/ℓ', ylabel: 'stress (units of ' + unit + ')', legend: 'br', xrange: [0, xmax],
    series: [
      { name: 'inside', points: inside.map((r) => [r.X, r.stress]), color: '#1f5fa8' },
      { name: 'outside', points: outside.filter((r) => r.X <= xmax).map((r) => [r.X, r.stress]), color: '#c76b00' },
    ],
  });
  chart($('plot-stress-log'), {
    xlabel: '|X − 1|', ylabel: '|stress| (units of ' + unit + ')', xlog: true, ylog: true, legend: 'bl',
    series: [
      { name: 'inside |σ|', points: inside.map((r) => [Math.abs(r.X_minus_1), Math.abs(r.stress)]), color: '#1f5fa8' },
      { name: 'outside |σ|', points: outside.map((r) => [Math.abs(r.X_minus_1), Math.abs(r.stress)]), color: '#c76b00' },
    ],
  });
}

async function drawSweep(geometry, params, s, force) {
  const key = JSON.stringify([geometry, params.layer, params.base, params.poisson]);
  let rows = sweepCache.get(key);
  if (!rows || force) {
    const q = { F: 0, 'tension-min': '1e-6', 'tension-max': '1e6', points: geometry === 'sphere' ? 25 : 49 };
    if (params.layer !== undefined) Object.assign(q, { layer: params.layer, base: params.base, poisson: params.poisson });
    const r = await api('sweep/' + geometry, q);
    if (!r.ok) { rows = []; $('x-error').textContent = 'zero-load curve: ' + r.error; } else rows = parseCsv(r.text);
    sweepCache.set(key, rows);
    if (xLast) xLast.sweepText = r.text;
  }
  const Ss = [1e-6, 1e6];
  const jkrC = geometry === 'sphere' ? Math.sqrt(9 / 8) : Math.pow(2, 1.5) / Math.PI;
  const jkr = [];
  for (let e = -6; e <= 6; e += 0.25) { const S = Math.pow(10, e); jkr.push([S, jkrC * Math.sqrt(S)]); }
  const pts = rows.map((r) => [r.S, 1 / r.A]);
  const ys = pts.map((p) => p[1]).filter((v) => v > 0);
  chart($('plot-sweep'), {
    xlabel: 'S = πγ/(2μℓ)', ylabel: '1/A at F = 0', xlog: true, ylog: true, legend: 'br',
    xrange: Ss, yrange: [Math.min(0.3, ...ys) / 1.5, Math.max(3, ...ys) * 1.5],
    series: [
      { name: (params.layer !== undefined ? 'layer T = ' + params.layer : 'half-space') + ', F = 0', points: pts, color: '#1f5fa8' },
      { name: 'JKR ' + (geometry === 'sphere' ? '(9S/8)^1/2' : '2^3/2 S^1/2/π') + ' (half-space)', points: jkr, color: '#5d6773', dash: '6 4', width: 1.5, fit: false },
      { name: 'liquid 1/A = 1', points: [[1e-6, 1], [1e6, 1]], color: '#2e7d32', dash: '2 3', width: 1.5, fit: false },
      { name: 'current (S, 1/A)' + (s.F === 0 ? '' : ' at F = ' + sig(s.F, 3)), points: [[s.S, 1 / s.A]], color: '#b3261e', marker: true },
    ],
  });
}

// ---------------------------------------------------------------------------------------------
// Calculator

const cForm = $('calc-form');
let cTimer = null, cSeq = 0, cDone = 0, cLast = null, cInputAt = null;
probe.calcBusy = () => cTimer !== null || cDone !== cSeq;

function calcParams() {
  const p = {
    geometry: $('c-geometry').value,
    radius: $('c-radius').value.trim(),
    'surface-tension': $('c-gamma').value.trim(),
    'work-of-adhesion': $('c-W').value.trim(),
  };
  if ($('c-modulus').value === 'mu') p['shear-modulus'] = $('c-mu').value.trim();
  else { p['youngs-modulus'] = $('c-E').value.trim(); p.poisson = $('c-nu').value.trim(); }
  const t = $('c-thickness').value.trim();
  if (t) { p.thickness = t; p.base = $('c-base').value; }
  const L = $('c-reflen').value.trim();
  if (L) p['reference-length'] = L;
  return p;
}
function syncCalcLabels() {
  const g = getGiven('c-given');
  const unit = $('c-geometry').value === 'sphere' ? 'N' : 'N/m';
  $('c-value-label').textContent = g === 'load' ? 'load (' + unit + ')' : 'contact size (m)';
  $('c-value').setAttribute('data-flag', g);
  const E = $('c-modulus').value === 'E';
  $('c-E-rows').hidden = !E;
  $('c-mu-row').hidden = E;
}
function calcInput() {
  syncCalcLabels();
  if (cInputAt === null) cInputAt = performance.now();
  writeUrl();
  clearTimeout(cTimer);
  cTimer = setTimeout(() => { cTimer = null; runCalc(); }, 60);
}

const materialCache = new Map();

/** The load curve and the two pull-offs of a material (cached: they do not depend on the load). */
async function materialResults(base) {
  const key = JSON.stringify(base);
  if (materialCache.has(key)) return materialCache.get(key);
  const dispOk = base.geometry === 'sphere' || base['reference-length'] !== undefined;
  const [pl, pd, curve] = await Promise.all([
    api('pulloff', Object.assign({ control: 'load' }, base)),
    dispOk ? api('pulloff', Object.assign({ control: 'displacement' }, base)) : Promise.resolve(null),
    api('curve', Object.assign({ points: 121 }, base)),
  ]);
  const out = { pl, pd, curve };
  if (materialCache.size > 50) materialCache.clear();
  if (pl.ok && curve.ok) materialCache.set(key, out);
  return out;
}

async function runCalc() {
  const seq = ++cSeq;
  const t0 = cInputAt === null ? performance.now() : cInputAt;
  cInputAt = null;
  const base = calcParams();
  const contactQ = Object.assign({}, base);
  contactQ[getGiven('c-given')] = $('c-value').value.trim();
  $('status').textContent = 'solving…';
  try {
    const [contact, { pl, pd, curve }] = await Promise.all([api('contact', contactQ), materialResults(base)]);
    if (seq !== cSeq) return; // a newer input is on its way
    cDone = seq;
    clearErrors(cForm, 'c-error');
    const warnings = new Set();
    for (const r of [contact, pl, pd, curve]) if (r && r.ok) r.messages.forEach((m) => warnings.add(m));
    if (!contact.ok) {
      showError(cForm, 'c-error', contact.error);
      $('status').textContent = 'error (' + contact.status + ')';
    } else {
      (contact.json.validity_warnings || []).forEach((w) => warnings.add('warning: ' + w));
      drawContact(contact.json);
    }
    $('c-out-pull-load').textContent = pl.ok ? pullText(pl.json) : pl.error;
    $('c-out-pull-disp').textContent = pd === null ? 'needs the reference length L (cylinder)' : pd.ok ? pullText(pd.json) : pd.error;
    const wbox = $('c-warnings');
    wbox.textContent = '';
    for (const w of warnings) { const d = document.createElement('div'); d.textContent = w; wbox.appendChild(d); }
    const rows = curve.ok ? parseCsv(curve.text) : [];
    if (!curve.ok && contact.ok) showError(cForm, 'c-error', 'load curve: ' + curve.error);
    drawCurve(rows, contact.ok ? contact.json : null, pl.ok ? pl.json : null, pd && pd.ok ? pd.json : null);
    cLast = { contact: contact.text, curve: curve.ok ? curve.text : '' };
    if (contact.ok) {
      const ms = performance.now() - t0;
      probe.calcMs.push(ms);
      probe.calcRedraws += 1;
      document.body.setAttribute('data-calc-redraws', String(probe.calcRedraws));
      $('status').textContent = 'computed in ' + ms.toFixed(0) + ' ms';
    }
  } catch (e) {
    if (seq === cSeq) cDone = seq;
    $('c-error').textContent = 'request failed: ' + e;
  }
}

function pullText(p) {
  return sig(p.pull_off_force, 10) + ' ' + p.load_unit + ' ' + pm(p.pull_off_force_error) + ' at ℓ = ' + sig(p.contact_size_at_pull_off, 6) +
    ' m (JKR ratio ' + sig(p.ratio_to_jkr, 5) + ')';
}

function drawContact(c) {
  const unit = c.units ? c.units.load : '';
  $('c-out-size').textContent = exact(c.contact_size);
  $('c-out-delta').textContent = exact(c.indentation);
  $('c-out-load').textContent = exact(c.load);
  $('c-out-load-err').textContent = unit + ' ' + pm(c.load_error);
  $('c-out-SAF').textContent = 'S = ' + sig(c.S, 6) + ', A = ' + sig(c.A, 6) + ', F = ' + sig(c.F, 6);
  $('c-out-omega').textContent = exact(c.omega);
  $('c-out-theta').textContent = sig(c.wetting_angle_degrees, 6);
  $('c-out-regime').textContent = c.regime_description || '';
  const tb = $('c-branches').querySelector('tbody');
  tb.textContent = '';
  for (const b of c.branches) {
    const tr = document.createElement('tr');
    const sel = b.contact_size === c.contact_size;
    const disp = b.stable_displacement_control === null || b.stable_displacement_control === undefined ? 'undefined' : b.stable_displacement_control ? 'stable' : 'unstable';
    for (const v of [(sel ? '* ' : '') + sig(b.contact_size, 8), sig(b.indentation, 6), sig(b.load, 6), b.branch, disp]) {
      const td = document.createElement('td');
      td.textContent = v;
      tr.appendChild(td);
    }
    tb.appendChild(tr);
  }
}

function drawCurve(rows, c, pl, pd) {
  const runs = [];
  let cur = null;
  for (const r of rows) {
    if (r.marker) continue; // the pull-off points are drawn as markers
    const st = r.load_control;
    if (!cur || cur.st !== st) { cur = { st, pts: cur ? [cur.pts[cur.pts.length - 1]] : [] }; runs.push(cur); }
    cur.pts.push([r.contact_size, r.load]);
  }
  const series = [];
  let seenS = false, seenU = false;
  for (const run of runs) {
    const stable = run.st === 'stable';
    series.push({ name: stable ? 'stable (load control)' : 'unstable', points: run.pts, color: '#1f5fa8', dash: stable ? 'none' : '6 4', legend: stable ? !seenS : !seenU });
    if (stable) seenS = true; else seenU = true;
  }
  if (pl) series.push({ name: 'pull-off, load control', points: [[pl.contact_size_at_pull_off, pl.pull_off_force]], color: '#2e7d32', marker: true, fill: '#ffffff' });
  if (pd) series.push({ name: 'pull-off, displacement control', points: [[pd.contact_size_at_pull_off, pd.pull_off_force]], color: '#7b1fa2', marker: true, fill: '#ffffff' });
  if (c) series.push({ name: 'current', points: [[c.contact_size, c.load]], color: '#b3261e', marker: true, size: 5 });
  const unit = c && c.units ? c.units.load : $('c-geometry').value === 'sphere' ? 'N' : 'N/m';
  // the adhesive range in view: from below the pull-off to a few pull-off forces (or the current load)
  const loads = rows.map((r) => r.load);
  let yrange;
  if (loads.length) {
    const lo = Math.min(...loads, c ? c.load : 0), hi = Math.max(...loads);
    const top = Math.min(hi, Math.max(-3 * lo, c ? c.load + 0.5 * Math.abs(c.load) : 0, -lo));
    const pad = 0.08 * (top - lo);
    yrange = [lo - pad, top + pad];
  }
  chart($('plot-curve'), { xlabel: 'contact size ℓ (m)', ylabel: 'load f (' + unit + ')', xlog: true, legend: 'tl', yrange, series });
}

// ---------------------------------------------------------------------------------------------
// Wiring

function setView(v) {
  view = v;
  $('view-explorer').hidden = v !== 'explorer';
  $('view-calculator').hidden = v !== 'calculator';
  $('tab-explorer').classList.toggle('active', v === 'explorer');
  $('tab-calculator').classList.toggle('active', v === 'calculator');
  writeUrl();
  if (v === 'calculator' && cLast === null) runCalc();
}

function init() {
  readUrl();
  const s = Number($('x-S').value);
  if (s > 0) $('x-logS').value = String(Math.log10(s));
  document.querySelectorAll('.tab').forEach((b) => b.addEventListener('click', () => setView(b.dataset.view)));
  $('x-logS').addEventListener('input', () => {
    const v = Math.pow(10, Number($('x-logS').value));
    $('x-S').value = String(Number(v.toPrecision(4)));
    explorerInput();
  });
  $('x-S').addEventListener('input', () => {
    const v = Number($('x-S').value);
    if (v > 0) $('x-logS').value = String(Math.log10(v));
    explorerInput();
  });
  for (const id of ['x-value', 'x-layer', 'x-poisson']) $(id).addEventListener('input', explorerInput);
  for (const id of ['x-geometry', 'x-substrate', 'x-base']) $(id).addEventListener('change', explorerInput);
  document.querySelectorAll('input[name="given"]').forEach((r) => r.addEventListener('change', explorerInput));
  xForm.addEventListener('submit', (e) => e.preventDefault());
  cForm.addEventListener('submit', (e) => e.preventDefault());
  cForm.querySelectorAll('input:not([type=radio])').forEach((i) => i.addEventListener('input', calcInput));
  cForm.querySelectorAll('select, input[type=radio]').forEach((i) => i.addEventListener('change', calcInput));
  $('x-dl-json').addEventListener('click', () => xLast && download('elastocap-' + xLast.geometry + '.json', 'application/json', xLast.solText));
  $('x-dl-csv').addEventListener('click', () => xLast && download('elastocap-' + xLast.geometry + '-profile.csv', 'text/csv', xLast.profText));
  $('x-dl-sweep').addEventListener('click', () => xLast && download('elastocap-' + xLast.geometry + '-zero-load.csv', 'text/csv', xLast.sweepText || ''));
  $('c-dl-json').addEventListener('click', () => cLast && download('elastocap-contact.json', 'application/json', cLast.contact));
  $('c-dl-csv').addEventListener('click', () => cLast && download('elastocap-curve.csv', 'text/csv', cLast.curve));
  document.querySelectorAll('.svgdl').forEach((b) => b.addEventListener('click', () => download(b.dataset.svg + '.svg', 'image/svg+xml', svgText(b.dataset.svg))));
  const copyLink = () => {
    writeUrl();
    if (navigator.clipboard) navigator.clipboard.writeText(location.href).then(() => { $('status').textContent = 'link copied'; }, () => { $('status').textContent = location.href; });
    else $('status').textContent = location.href;
  };
  $('x-link').addEventListener('click', copyLink);
  $('c-link').addEventListener('click', copyLink);
  syncExplorerLabels();
  syncCalcLabels();
  setView(view);
  explorerInput();
}

init();
