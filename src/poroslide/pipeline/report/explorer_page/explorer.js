// poroslide explorer: the steady sliding contact and friction of a sphere on a thin poroelastic
// film, computed in the browser from the numbers the library ships (DATA, written into the page
// by poroslide.pipeline.report.explorer). The formulas mirror poroslide.indentation.static_scales,
// poroslide.indentation.depth_fraction, poroslide.branch_interp.BranchInterpolant and
// poroslide.api.predict_sliding; tests/test_explorer.py compares them in headless Chromium.
"use strict";

const DATA = JSON.parse(document.getElementById("explorer-data").textContent);
const B = DATA.branch;
const COLOURS = ["#1b6ca8", "#d1495b", "#2e8b57", "#8e5ea2", "#e69f00", "#555555", "#00a2c7", "#b8860b"];
const MAX_LOADS = DATA.max_loads;  // one colour each (COLOURS has as many)
const MAX_VELOCITIES = 5000;

// ---- the model --------------------------------------------------------------------------------

/** Static scales at load Fn (indentation.static_scales): δ∞, a0, τ, v_c. */
function scales(R, e0, E, kappa, Fn) {
  const delta_inf = Math.sqrt(Fn * e0 / (Math.PI * R * E));
  const a0 = Math.sqrt(2 * R * delta_inf);
  return {delta_inf, a0, tau: a0 ** 2 / (4 * kappa * E), v_c: 4 * E * kappa / a0};
}

/** The three Chebyshev series at v̄ in (1, VBAR_MAX] (branch_interp.BranchInterpolant.__call__). */
function branchAt(vbar) {
  const u = Math.log(vbar);
  const x = 2 * Math.min(Math.max(u, 0), B.u_max) / B.u_max - 1;
  const th = Math.acos(Math.min(Math.max(x, -1), 1));
  let w = 0, lna = 0, lns = 0;
  for (let k = 0; k < B.coef_w.length; k++) {
    const T = Math.cos(th * k);
    w += T * B.coef_w[k];
    lna += T * B.coef_lna[k];
    lns += T * B.coef_lns[k];
  }
  return {abar: Math.exp(lna), zeta: 1 - w * w, shear: Math.exp(lns)};
}

/** One row of predict_sliding (α ≡ 0): the disk for v̄ ≤ 1, the interpolant above. */
function slidingPoint(Fn, v, sc) {
  const vbar = v / sc.v_c;
  let abar = 1, zeta = 1, shear = 2 * vbar / 9;
  const on = vbar > 1;
  if (on) ({abar, zeta, shear} = branchAt(vbar));
  const ratio = Math.sqrt(shear);
  const a = sc.a0 * abar;
  return {Fn_N: Fn, v_m_s: v, Pe: vbar / abar, regime: on ? "Pe>1" : "Pe<=1", a_m: a, b_m: a * zeta,
          a_over_a0: abar, zeta, Ft_over_Fn: ratio, Ft_N: Fn * ratio, vbar};
}

/** Series of artanh u − u (no cancellation for small u). */
function creepSeries(u) {
  const u2 = u * u;
  let term = u * u2, sum = 0;
  for (let k = 1; k < 60; k++) {
    const t = term / (2 * k + 1);
    sum += t;
    if (t < 1e-17 * sum) break;
    term *= u2;
  }
  return sum;
}

/** u = δ/δ∞ at s = t/τ ≥ 0: the inverse of the creep law s = artanh u − u (indentation.depth_fraction). */
function depthFraction(s) {
  if (!(s > 0)) return 0;
  if (!isFinite(s)) return 1;
  if (s < 0.05) {  // u < ~0.52: Newton in u on the series
    let u = Math.cbrt(3 * s);
    u = u * (1 - u * u / 5);
    for (let i = 0; i < 20; i++) {
      const step = (creepSeries(u) - s) * (1 - u * u) / (u * u);
      u -= step;
      if (Math.abs(step) <= 4 * Number.EPSILON * u) break;
    }
    return u;
  }
  let x = Math.max(Math.cbrt(3 * s) + s / (1 + s), Math.atanh(0.5));  // x = artanh u: x − tanh x = s
  for (let i = 0; i < 40; i++) {
    const t = Math.tanh(x);
    const step = (x - t - s) / (t * t);
    x -= step;
    if (Math.abs(step) <= 4 * Number.EPSILON * x) break;
  }
  return Math.tanh(x);
}

// ---- input ------------------------------------------------------------------------------------

const FIELDS = {
  R_m: {label: "R", what: "sphere radius", unit: "m"},
  e0_m: {label: "e0", what: "film thickness", unit: "m"},
  E_tilde_Pa: {label: "E_tilde", what: "oedometric modulus Ẽ", unit: "Pa"},
  kappa_m4_per_N_s: {label: "kappa", what: "κ = permeability/viscosity", unit: "m⁴/(N s)"},
  Fn_N: {label: "Fn", what: "loads", unit: "N"},
  v_min_m_s: {label: "v_min", what: "slowest velocity", unit: "m/s"},
  v_max_m_s: {label: "v_max", what: "fastest velocity", unit: "m/s"},
  n_v: {label: "n", what: "number of velocities", unit: ""},
  v_m_s: {label: "v", what: "velocities", unit: "m/s"},
};

class InputError extends Error {}

function number(key, text) {
  const s = String(text).trim();
  const x = s === "" ? NaN : Number(s);
  if (!isFinite(x) || x <= 0) {
    const f = FIELDS[key];
    throw new InputError(`${f.label} (${f.what}, ${f.unit}) must be a number > 0, got "${s}"`);
  }
  return x;
}

function numbers(key, text) {
  const parts = String(text).split(/[\s,;]+/).filter(p => p !== "");
  if (parts.length === 0) {
    const f = FIELDS[key];
    throw new InputError(`${f.label} (${f.what}, ${f.unit}) needs at least one value > 0`);
  }
  return parts.map(p => number(key, p));
}

/** x to `digits` significant digits, trailing zeros dropped; powers of ten below 1e-3 and from 1e5. */
function fmt(x, digits = 4) {
  const a = Math.abs(x);
  if (a !== 0 && (a < 1e-3 || a >= 1e5)) {
    const [m, e] = x.toExponential(digits - 1).split("e");
    return `${Number(m)}e${Number(e)}`;
  }
  return Number(x.toPrecision(digits)).toString();
}

/** The material checks of poroslide.material.Material.check, with its messages. */
function checkMaterial(m, loads, plausible) {
  const P = DATA.plausible;
  if (plausible) {
    for (const [key, name, x] of [["Ẽ", "E_tilde", m.E], ["κ", "kappa", m.kappa]]) {
      const [lo, hi, unit] = P[key];
      if (!(lo <= x && x <= hi)) {
        throw new InputError(`${name} = ${x.toPrecision(3)} ${unit} is outside what a hydrogel film gives, ` +
                             `[${lo}, ${hi}]: ${DATA.hints[key]} (if this range is intended: tick ` +
                             `"accept values outside these ranges")`);
      }
    }
  }
  const sc = loads.map(F => scales(m.R, m.e0, m.E, m.kappa, F));
  sc.forEach((s, k) => {
    if (s.delta_inf / m.e0 >= 1) {
      throw new InputError(`at Fn = ${loads[k]} N the equilibrium depth δ∞ = ${s.delta_inf.toPrecision(3)} m ` +
                           `reaches the film thickness e0 = ${m.e0.toPrecision(3)} m: the thin-film model does ` +
                           `not apply (${DATA.hints["δ∞/e0"]})`);
    }
  });
  if (plausible) {
    const [lo, hi] = P["a0/R"];
    sc.forEach((s, k) => {
      const r = s.a0 / m.R;
      if (!(lo <= r && r <= hi)) {
        throw new InputError(`a0/R = ${r.toPrecision(3)} at Fn = ${loads[k]} N is outside what a hydrogel ` +
                             `film gives, [${lo}, ${hi}]: ${DATA.hints["a0/R"]}`);
      }
    });
  }
  return sc;
}

function logspace(lo, hi, n) {
  if (n === 1) return [lo];
  const a = Math.log10(lo), b = Math.log10(hi);
  return Array.from({length: n}, (_, i) => 10 ** (a + (b - a) * i / (n - 1)));
}

/** Everything the inputs ask for, checked; throws InputError with one line. */
function readInputs(form) {
  const m = {R: number("R_m", form.R_m.value), e0: number("e0_m", form.e0_m.value),
             E: number("E_tilde_Pa", form.E_tilde_Pa.value),
             kappa: number("kappa_m4_per_N_s", form.kappa_m4_per_N_s.value)};
  const loads = numbers("Fn_N", form.Fn_N.value);
  if (loads.length > MAX_LOADS) throw new InputError(`Fn (loads, N): at most ${MAX_LOADS} loads, got ${loads.length}`);
  let v;
  if (form.v_list.value.trim() !== "") {
    v = numbers("v_m_s", form.v_list.value);
  } else {
    const lo = number("v_min_m_s", form.v_min_m_s.value), hi = number("v_max_m_s", form.v_max_m_s.value);
    if (!(hi > lo)) throw new InputError(`v_max (fastest velocity, m/s) must exceed v_min, got ${hi} ≤ ${lo}`);
    const n = Number(form.n_v.value);
    if (!Number.isInteger(n) || n < 2 || n > MAX_VELOCITIES) {
      throw new InputError(`n (number of velocities) must be a whole number in [2, ${MAX_VELOCITIES}], got "${form.n_v.value}"`);
    }
    v = logspace(lo, hi, n);
  }
  if (v.length > MAX_VELOCITIES) throw new InputError(`v (velocities): at most ${MAX_VELOCITIES}, got ${v.length}`);
  const sc = checkMaterial(m, loads, !form.any_range.checked);
  return {m, loads, v, sc};
}

// ---- computing --------------------------------------------------------------------------------

function compute(inp) {
  const rows = [], skipped = [];
  inp.loads.forEach((F, k) => {
    for (const v of inp.v) {
      const vbar = v / inp.sc[k].v_c;
      if (vbar > B.vbar_max) { skipped.push({F, v, vbar}); continue; }
      const row = slidingPoint(F, v, inp.sc[k]);
      row.load = k;  // the load's position (a load given twice is two loads)
      rows.push(row);
    }
  });
  return {rows, skipped};
}

// ---- drawing ----------------------------------------------------------------------------------

const PREFIX = [[1e-9, "n"], [1e-6, "µ"], [1e-3, "m"], [1, ""], [1e3, "k"], [1e6, "M"], [1e9, "G"]];
const SUP = {"-": "⁻", "0": "⁰", "1": "¹", "2": "²", "3": "³", "4": "⁴", "5": "⁵", "6": "⁶", "7": "⁷", "8": "⁸", "9": "⁹"};

function esc(s) {
  return String(s).replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;").replace(/"/g, "&quot;");
}

function prefixFor(maxAbs) {
  let best = PREFIX[3];
  for (const p of PREFIX) if (maxAbs >= p[0] * 0.999) best = p;
  return best;
}

function niceTicks(lo, hi, n = 5) {
  const span = hi - lo || Math.abs(hi) || 1;
  const raw = span / n, mag = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 2.5, 5, 10].map(f => f * mag).find(s => s >= raw);
  const out = [];
  for (let t = Math.ceil(lo / step) * step; t <= hi + step * 1e-9; t += step) out.push(Math.abs(t) < step * 1e-9 ? 0 : t);
  return out;
}

/**
 * A line plot as an SVG string. spec: {xlog, ylog, xlabel, ylabel, xunit, yunit, series: [{x, y, colour,
 * dash, width, label}], vlines: [{x, colour, label}], xlim, ylim, legend}.
 */
function plot(spec) {
  const W = 560, H = 360, L = 70, Rm = 16, T = 28, Bm = 50;
  const pw = W - L - Rm, ph = H - T - Bm;
  const xs = spec.series.flatMap(s => s.x).concat((spec.vlines || []).map(l => l.x)).filter(isFinite);
  const ys = spec.series.flatMap(s => s.y).filter(isFinite);
  const xpos = spec.xlog ? xs.filter(x => x > 0) : xs;
  const ypos = spec.ylog ? ys.filter(y => y > 0) : ys;
  if (xpos.length === 0 || ypos.length === 0) return `<svg viewBox="0 0 ${W} ${H}"></svg>`;
  let [x0, x1] = spec.xlim || [Math.min(...xpos), Math.max(...xpos)];
  let [y0, y1] = spec.ylim || [Math.min(...ypos), Math.max(...ypos)];
  const tx = spec.xlog ? Math.log10 : (x => x), ty = spec.ylog ? Math.log10 : (y => y);
  let X0 = tx(x0), X1 = tx(x1), Y0 = ty(y0), Y1 = ty(y1);
  if (X1 === X0) { X0 -= 0.5; X1 += 0.5; }
  if (Y1 === Y0) { const d = spec.ylog ? 0.5 : Math.abs(Y0) * 0.05 || 1; Y0 -= d; Y1 += d; }
  const pad = (Y1 - Y0) * 0.05; Y0 -= pad; Y1 += pad;
  const px = x => L + (tx(x) - X0) / (X1 - X0) * pw;
  const py = y => T + ph - (ty(y) - Y0) / (Y1 - Y0) * ph;
  const parts = [`<svg viewBox="0 0 ${W} ${H}" role="img" aria-label="${esc(spec.title)}">`,
                 `<text x="${L}" y="18" class="ptitle">${esc(spec.title)}</text>`,
                 `<rect x="${L}" y="${T}" width="${pw}" height="${ph}" class="frame"/>`,
                 `<clipPath id="c${spec.id}"><rect x="${L}" y="${T}" width="${pw}" height="${ph}"/></clipPath>`];
  // ticks
  const axisTicks = (log, A0, A1, lin0, lin1, unit) => {
    if (log) {
      const out = [];
      for (let e = Math.ceil(A0 - 1e-9); e <= Math.floor(A1 + 1e-9); e++) {
        out.push({v: 10 ** e, text: "10" + String(e).split("").map(c => SUP[c]).join("")});
      }
      if (out.length > 7) return out.filter((_, i) => i % Math.ceil(out.length / 6) === 0);
      if (out.length >= 2) return out;
      // less than a decade: 1-2-5 steps, or plain ticks, labelled as numbers
      const lo = 10 ** A0, hi = 10 ** A1;
      let ticks = [];
      for (let e = Math.floor(A0) - 1; e <= Math.ceil(A1); e++) {
        for (const f of [1, 2, 5]) { const v = f * 10 ** e; if (v >= lo && v <= hi) ticks.push(v); }
      }
      if (ticks.length < 3) ticks = niceTicks(lo, hi, 4).filter(v => v > 0);
      return ticks.map(v => ({v, text: fmt(v, 3)}));
    }
    const [f, p] = prefixFor(Math.max(Math.abs(lin0), Math.abs(lin1)));
    unit.prefix = p;
    return niceTicks(lin0 / f, lin1 / f).map(t => ({v: t * f, text: fmt(t, 6)}));
  };
  const xu = {prefix: ""}, yu = {prefix: ""};
  const linx0 = spec.xlog ? 0 : X0, linx1 = spec.xlog ? 0 : X1;
  for (const t of axisTicks(spec.xlog, X0, X1, linx0, linx1, xu)) {
    const x = px(t.v);
    if (x < L - 0.5 || x > L + pw + 0.5) continue;
    parts.push(`<line x1="${x}" y1="${T + ph}" x2="${x}" y2="${T + ph + 5}" class="tick"/>`,
               `<line x1="${x}" y1="${T}" x2="${x}" y2="${T + ph}" class="grid"/>`,
               `<text x="${x}" y="${T + ph + 18}" text-anchor="middle">${t.text}</text>`);
  }
  for (const t of axisTicks(spec.ylog, Y0, Y1, spec.ylog ? 0 : Y0, spec.ylog ? 0 : Y1, yu)) {
    const y = py(t.v);
    if (y < T - 0.5 || y > T + ph + 0.5) continue;
    parts.push(`<line x1="${L - 5}" y1="${y}" x2="${L}" y2="${y}" class="tick"/>`,
               `<line x1="${L}" y1="${y}" x2="${L + pw}" y2="${y}" class="grid"/>`,
               `<text x="${L - 8}" y="${y + 4}" text-anchor="end">${t.text}</text>`);
  }
  const unitText = (u, p) => u ? ` [${p}${u}]` : "";
  parts.push(`<text x="${L + pw / 2}" y="${H - 8}" text-anchor="middle" class="alabel">${esc(spec.xlabel + unitText(spec.xunit, xu.prefix))}</text>`,
             `<text transform="translate(16 ${T + ph / 2}) rotate(-90)" text-anchor="middle" class="alabel">${esc(spec.ylabel + unitText(spec.yunit, yu.prefix))}</text>`);
  parts.push(`<g clip-path="url(#c${spec.id})">`);
  for (const l of spec.vlines || []) {
    const x = px(l.x);
    parts.push(`<line x1="${x}" y1="${T}" x2="${x}" y2="${T + ph}" stroke="${l.colour}" class="vline"><title>${esc(l.label)}</title></line>`);
  }
  for (const s of spec.series) {
    const d = [];
    let pen = false;
    for (let i = 0; i < s.x.length; i++) {
      const ok = isFinite(s.y[i]) && (!spec.ylog || s.y[i] > 0) && (!spec.xlog || s.x[i] > 0);
      if (!ok) { pen = false; continue; }
      d.push((pen ? "L" : "M") + Math.round(px(s.x[i]) * 10) / 10 + " " + Math.round(py(s.y[i]) * 10) / 10);
      pen = true;
    }
    if (d.length) parts.push(`<path d="${d.join("")}" fill="none" stroke="${s.colour}" stroke-width="${s.width || 2}"${s.dash ? ` stroke-dasharray="${s.dash}"` : ""}/>`);
  }
  parts.push("</g>");
  if (spec.legend) {
    spec.legend.forEach((e, i) => {
      const n = spec.legend.length;  // bottom right: a(t) rises to its plateau, leaving that corner free
      const y = T + ph - 10 - 16 * (n - 1 - i), x = L + pw - 120;
      parts.push(`<line x1="${x}" y1="${y - 4}" x2="${x + 22}" y2="${y - 4}" stroke="${e.colour}" stroke-width="2.5"${e.dash ? ` stroke-dasharray="${e.dash}"` : ""}/>`,
                 `<text x="${x + 28}" y="${y}" class="legend">${esc(e.label)}</text>`);
    });
  }
  parts.push("</svg>");
  return parts.join("");
}

/** Split one load's rows into its Pe ≤ 1 part (dashed) and Pe > 1 part (solid), joined at v_c. */
function regimeSeries(rows, key, colour, scale = 1) {
  const lo = rows.filter(r => r.regime === "Pe<=1"), hi = rows.filter(r => r.regime === "Pe>1");
  const out = [];
  if (lo.length) out.push({x: lo.map(r => r.v_m_s), y: lo.map(r => r[key] * scale), colour, dash: "6 4"});
  if (hi.length) {
    const join = lo.length ? [lo[lo.length - 1]] : [];
    out.push({x: join.concat(hi).map(r => r.v_m_s), y: join.concat(hi).map(r => r[key] * scale), colour});
  }
  return out;
}

/** The contact seen from above at one (load, velocity): the disk of radius a0, the contact, the lost crescent. */
function sketch(row, sc) {
  const W = 560, H = 380, cx = W / 2, cy = 205, Rpx = 140;
  const s = Rpx / sc.a0;
  const a = row.a_m * s, b = row.b_m * s, a0 = sc.a0 * s;
  const arc = (rx, ry, from, to, n = 48) => Array.from({length: n + 1}, (_, i) => {
    const t = from + (to - from) * i / n;
    return [cx + rx * Math.cos(t), cy - ry * Math.sin(t)];
  });
  const pts = p => p.map(([x, y]) => x.toFixed(2) + " " + y.toFixed(2)).join(" L");
  // contact: front half-circle of radius a (x ≥ 0), rear half-ellipse with semi-axis b along x
  const front = arc(a, a, -Math.PI / 2, Math.PI / 2), rear = arc(b, a, Math.PI / 2, 3 * Math.PI / 2);
  const contact = "M" + pts(front) + " L" + pts(rear) + "Z";
  const circRear = arc(a, a, Math.PI / 2, 3 * Math.PI / 2);
  const crescent = "M" + pts(circRear) + " L" + pts(rear.slice().reverse()) + "Z";
  const scaleLen = niceTicks(0, sc.a0, 2)[1] || sc.a0 / 2;
  const [f, p] = prefixFor(scaleLen);
  return [`<svg viewBox="0 0 ${W} ${H}" role="img" aria-label="contact sketch">`,
          `<text x="16" y="20" class="ptitle">Contact at Fn = ${fmt(row.Fn_N)} N, v = ${fmt(row.v_m_s)} m/s, Pe = ${fmt(row.Pe, 3)}</text>`,
          `<text x="16" y="38" class="legend">a/a0 = ${fmt(row.a_over_a0, 4)}, ζ = b/a = ${fmt(row.zeta, 4)}; ` +
          `a = ${fmt(row.a_m)} m, b = ${fmt(row.b_m)} m</text>`,
          `<circle cx="${cx}" cy="${cy}" r="${a0}" class="static"/>`,
          `<path d="${crescent}" class="crescent"/>`,
          `<path d="${contact}" class="contact"/>`,
          `<line x1="${cx}" y1="${cy}" x2="${cx + a}" y2="${cy}" class="dim"/><text x="${cx + a / 2}" y="${cy - 6}" text-anchor="middle" class="dimtext">a</text>`,
          `<line x1="${cx}" y1="${cy}" x2="${cx - b}" y2="${cy}" class="dim"/><text x="${cx - b / 2}" y="${cy - 6}" text-anchor="middle" class="dimtext">b</text>`,
          `<line x1="${W - 230}" y1="${H - 22}" x2="${W - 180}" y2="${H - 22}" class="arrow" marker-end="url(#head)"/>`,
          `<text x="${W - 172}" y="${H - 18}" class="legend">the sphere slides this way</text>`,
          `<defs><marker id="head" markerWidth="8" markerHeight="8" refX="6" refY="4" orient="auto"><path d="M0 0 L8 4 L0 8z" fill="#333"/></marker></defs>`,
          `<line x1="16" y1="${H - 22}" x2="${16 + scaleLen * s}" y2="${H - 22}" class="scalebar"/>`,
          `<text x="16" y="${H - 30}" class="legend">${fmt(scaleLen / f, 3)} ${p}m</text>`,
          `<rect x="${W - 190}" y="52" width="14" height="10" class="contact"/><text x="${W - 170}" y="61" class="legend">contact</text>`,
          `<rect x="${W - 190}" y="70" width="14" height="10" class="crescent"/><text x="${W - 170}" y="79" class="legend">lost at the rear</text>`,
          `<line x1="${W - 190}" y1="93" x2="${W - 176}" y2="93" class="static"/><text x="${W - 170}" y="97" class="legend">static contact (a0)</text>`,
          "</svg>"].join("");
}

// ---- the page ---------------------------------------------------------------------------------

//: the table's columns (id="predictions"); the CSV has these and the dimensionless ones.
const COLUMNS = ["Fn_N", "v_m_s", "Pe", "a_m", "b_m", "zeta", "Ft_N"];
const CSV_COLUMNS = ["Fn_N", "v_m_s", "vbar", "Pe", "regime", "a_m", "b_m", "a_over_a0", "zeta", "Ft_over_Fn", "Ft_N"];
let last = null;

function showMessage(text) {
  const el = document.getElementById("messages");
  el.textContent = text;
  el.hidden = !text;
}

function render(inp, res) {
  const {m, loads, sc} = inp;
  const byLoad = loads.map((_, k) => res.rows.filter(r => r.load === k));
  const colour = k => COLOURS[k % COLOURS.length];
  const legend = loads.map((F, k) => ({label: `Fn = ${fmt(F)} N`, colour: colour(k)}));
  const vlines = loads.map((F, k) => ({x: sc[k].v_c, colour: colour(k), label: `v_c = ${fmt(sc[k].v_c)} m/s at Fn = ${fmt(F)} N`}));
  const vspec = (id, title, key, ylabel, extra = {}) => ({
    id, title, xlog: true, xlabel: "v", xunit: "m/s", ylabel, yunit: "",
    series: byLoad.flatMap((rows, k) => regimeSeries(rows, key, colour(k), extra.scale || 1)),
    vlines, ...extra});
  const tmax = 4 * Math.max(...sc.map(s => s.tau));
  const tgrid = Array.from({length: 241}, (_, i) => tmax * i / 240);
  const plots = {
    "plot-at": plot({id: "at", title: "Contact radius after a step load", xlabel: "t", xunit: "s",
                     ylabel: "a", yunit: "m", xlim: [0, tmax], legend,
                     series: loads.map((F, k) => ({x: tgrid, y: tgrid.map(t => sc[k].a0 * Math.sqrt(depthFraction(t / sc[k].tau))), colour: colour(k)}))}),
    "plot-abar": plot(vspec("abar", "Contact width a/a0", "a_over_a0", "a/a0")),
    "plot-zeta": plot(vspec("zeta", "Contact shape ζ = b/a", "zeta", "ζ")),
    "plot-ratio": plot(vspec("ratio", "Friction coefficient Ft/Fn", "Ft_over_Fn", "Ft/Fn", {ylog: true})),
    "plot-ft": plot(vspec("ft", "Friction force Ft", "Ft_N", "Ft", {ylog: true, yunit: "N"})),
  };
  for (const [id, svg] of Object.entries(plots)) document.getElementById(id).innerHTML = svg;
  // per-load scales
  document.getElementById("scales").innerHTML =
    "<tr><th>Fn [N]</th><th>a0 [m]</th><th>δ∞/e0</th><th>τ [s]</th><th>v_c [m/s]</th><th>largest Ft/Fn in range</th></tr>" +
    loads.map((F, k) => {
      const rows = byLoad[k];
      const peak = rows.length ? rows.reduce((p, r) => (r.Ft_over_Fn > p.Ft_over_Fn ? r : p)) : null;
      return `<tr><td><span class="swatch" style="background:${colour(k)}"></span>${fmt(F)}</td><td>${fmt(sc[k].a0)}</td>` +
             `<td>${fmt(sc[k].delta_inf / m.e0, 3)}</td><td>${fmt(sc[k].tau)}</td><td>${fmt(sc[k].v_c)}</td>` +
             `<td>${peak ? `${fmt(peak.Ft_over_Fn)} at v = ${fmt(peak.v_m_s)} m/s` : "—"}</td></tr>`;
    }).join("");
  // the sketch's choices
  const sl = document.getElementById("sketch_load"), sv = document.getElementById("sketch_v");
  const keepLoad = Math.min(Number(sl.value) || 0, loads.length - 1);
  sl.innerHTML = loads.map((F, k) => `<option value="${k}"${k === keepLoad ? " selected" : ""}>Fn = ${fmt(F)} N</option>`).join("");
  sv.max = String(Math.max(inp.v.length - 1, 0));
  if (sv.dataset.init !== "1") { sv.value = sv.max; sv.dataset.init = "1"; }  // the fastest velocity first
  drawSketch();
  // the numbers, at full precision
  fillTable(res.rows);
  document.getElementById("nrows").textContent = `${res.rows.length} rows`;
  // shortest decimals that read back as the same doubles (as poroslide.api.Table.to_csv writes them)
  const csv = CSV_COLUMNS.join(",") + "\n" + res.rows.map(r => CSV_COLUMNS.map(c => String(r[c])).join(",")).join("\n") + "\n";
  const link = document.getElementById("csv");
  link.href = "data:text/csv;charset=utf-8," + encodeURIComponent(csv);
  // a link that recreates this set-up
  const q = new URLSearchParams({R_m: String(m.R), e0_m: String(m.e0), E_tilde_Pa: String(m.E),
                                 kappa_m4_per_N_s: String(m.kappa), Fn_N: loads.join(",")});
  const form = document.getElementById("inputs");
  if (form.v_list.value.trim() !== "") q.set("v_m_s", inp.v.join(","));
  else { q.set("v_min_m_s", form.v_min_m_s.value.trim()); q.set("v_max_m_s", form.v_max_m_s.value.trim()); q.set("n_v", form.n_v.value.trim()); }
  if (form.any_range.checked) q.set("any_range", "1");
  document.getElementById("share").href = "?" + q.toString();
}

/** The table of numbers: its rows kept and their text nodes rewritten (a recomputation over the same
 * velocities creates no element), rows added or removed only when their number changes. */
function fillTable(rows) {
  const table = document.getElementById("predictions");
  if (!table.tHead) {
    table.createTHead().innerHTML = "<tr>" + COLUMNS.map(c => `<th>${c}</th>`).join("") + "</tr>";
    table.createTBody();
  }
  const body = table.tBodies[0];
  while (body.rows.length > rows.length) body.deleteRow(-1);
  if (body.rows.length < rows.length) {
    const more = document.createElement("tbody");
    more.innerHTML = ("<tr>" + "<td> </td>".repeat(COLUMNS.length) + "</tr>").repeat(rows.length - body.rows.length);
    body.append(...more.rows);
  }
  for (let i = 0; i < rows.length; i++) {
    const cells = body.rows[i].cells, r = rows[i];
    for (let j = 0; j < COLUMNS.length; j++) cells[j].firstChild.nodeValue = r[COLUMNS[j]].toPrecision(17);
  }
}

function drawSketch() {
  if (!last) return;
  const {inp} = last;
  const k = Number(document.getElementById("sketch_load").value) || 0;
  const i = Math.min(Number(document.getElementById("sketch_v").value) || 0, inp.v.length - 1);
  const v = inp.v[i], sc = inp.sc[k];
  document.getElementById("sketch_v_text").textContent = `v = ${fmt(v)} m/s`;
  const el = document.getElementById("sketch");
  if (v / sc.v_c > B.vbar_max) {
    el.innerHTML = `<p>v = ${fmt(v)} m/s is beyond this page's branch at this load (v/v_c > ${B.vbar_max}).</p>`;
    return;
  }
  el.innerHTML = sketch(slidingPoint(inp.loads[k], v, sc), sc);
}

function recompute() {
  const t0 = performance.now();
  const form = document.getElementById("inputs");
  let inp;
  try {
    inp = readInputs(form);
  } catch (e) {
    if (!(e instanceof InputError)) throw e;
    last = null;
    showMessage(e.message);
    document.getElementById("results").hidden = true;
    fillTable([]);
    return;
  }
  const res = compute(inp);
  last = {inp, res};
  showMessage(res.skipped.length ?
    `${res.skipped.length} of ${inp.v.length * inp.loads.length} points left out: v/v_c above ${B.vbar_max} ` +
    `(first: v = ${fmt(res.skipped[0].v)} m/s at Fn = ${fmt(res.skipped[0].F)} N, v/v_c = ${fmt(res.skipped[0].vbar, 3)}), ` +
    `beyond the shipped branch; the command line's solver goes further (poroslide predict --method solver)` : "");
  document.getElementById("results").hidden = false;
  render(inp, res);
  void document.body.offsetHeight;  // the layout too, in the time below
  const ms = performance.now() - t0;
  const el = document.getElementById("recompute-ms");
  el.dataset.ms = String(ms);
  el.dataset.points = String(inp.v.length * inp.loads.length);
  el.textContent = `Computed and drawn in ${ms.toFixed(1)} ms (${inp.v.length * inp.loads.length} points).`;
}

function fill(form, params) {
  const d = DATA.defaults;
  const get = (k, def) => (params.has(k) ? params.get(k) : def);
  form.R_m.value = get("R_m", String(d.R_m));
  form.e0_m.value = get("e0_m", String(d.e0_m));
  form.E_tilde_Pa.value = get("E_tilde_Pa", String(d.E_tilde_Pa));
  form.kappa_m4_per_N_s.value = get("kappa_m4_per_N_s", String(d.kappa_m4_per_N_s));
  form.Fn_N.value = get("Fn_N", d.Fn_N.join(", "));
  form.v_min_m_s.value = get("v_min_m_s", String(d.v_min_m_s));
  form.v_max_m_s.value = get("v_max_m_s", String(d.v_max_m_s));
  form.n_v.value = get("n_v", String(d.n_v));
  form.v_list.value = get("v_m_s", "");
  form.any_range.checked = params.get("any_range") === "1";
}

function start() {
  const form = document.getElementById("inputs");
  const params = new URLSearchParams(window.location.search);
  const given = [...params.keys()].filter(k => k in FIELDS || k === "any_range");
  document.getElementById("source").textContent = given.length ?
    `The values below come from this page's address (${given.join(", ")}); "back to this run's set-up" ` +
    `restores the run's. ${DATA.source}` : DATA.source;
  fill(form, params);
  form.addEventListener("input", e => { if (!e.target.id.startsWith("sketch")) recompute(); });
  form.addEventListener("submit", e => e.preventDefault());
  document.getElementById("sketch_load").addEventListener("change", drawSketch);
  document.getElementById("sketch_v").addEventListener("input", drawSketch);
  document.getElementById("reset").addEventListener("click", () => {
    document.getElementById("source").textContent = DATA.source;
    fill(form, new URLSearchParams());
    recompute();
  });
  recompute();
}

start();
