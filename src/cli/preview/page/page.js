// toonbend preview: builds its controls from /api/controls (one per look flag of the
// command line), asks the server for frames drawn as `toonbend still` draws them, plots each
// limb's bends, and watches /api/state for a new or broken rig file.
"use strict";

const $ = (id) => document.getElementById(id);

// What the page shows; `window.preview` lets a test read it.
const P = {
  controls: [],
  state: null, // /api/state
  generation: 0,
  settings: {}, // flag -> value, only the controls the user set
  clip: null,
  frame: 0,
  playing: false,
  bends: null, // /api/bends of what is on screen
  selected: null, // bone name
  shown: { straight: null, bent: null }, // {key, frame} drawn on each canvas
  latencies: [], // ms from a change to its bent frame on screen
  changedAt: null,
  reloads: 0,
  errors: 0,
};
window.preview = P;

async function api(path, body) {
  const init = body === undefined ? {} : {
    method: "POST",
    headers: { "Content-Type": "application/json" },
    body: JSON.stringify(body),
  };
  const r = await fetch(path, init);
  if (!r.ok) {
    let message = `${r.status} ${r.statusText}`;
    try { message = (await r.json()).error || message; } catch (_) { /* not JSON */ }
    const e = new Error(message);
    e.status = r.status;
    throw e;
  }
  return r;
}

function status(text) { $("status").textContent = text; }

function showError(text) {
  const box = $("error");
  box.hidden = !text;
  box.textContent = text || "";
}

// ---- settings ------------------------------------------------------------------------

// The settings as sent: a fixed order, so that equal settings give equal keys.
function sentSettings() {
  const out = {};
  for (const c of P.controls) if (c.flag in P.settings) out[c.flag] = P.settings[c.flag];
  return out;
}
function settingsKey() { return JSON.stringify(sentSettings()); }

function set(flag, value) {
  if (value === undefined || value === "" || value === false || (Array.isArray(value) && value.length === 0)) {
    delete P.settings[flag];
  } else {
    P.settings[flag] = value;
  }
  const row = document.querySelector(`.control[data-flag="${flag}"]`);
  if (row) row.classList.toggle("set", flag in P.settings);
  changed();
}

function rigValue(flag) {
  const v = P.state && P.state.rig_values ? P.state.rig_values[flag] : undefined;
  return v === undefined ? null : v;
}

function buildControls() {
  const box = $("controls");
  box.textContent = "";
  for (const c of P.controls) {
    const row = document.createElement("div");
    row.className = "control";
    row.dataset.flag = c.flag;
    row.title = c.help;
    const name = document.createElement("label");
    name.className = "name";
    name.textContent = c.flag;
    const value = document.createElement("span");
    value.className = "value";
    let input;
    // What the user set, else what the rig says, else the flag's default.
    const chosen = P.settings[c.flag];
    const initial = (Array.isArray(chosen) || typeof chosen === "boolean" ? null : chosen) ?? rigValue(c.flag) ?? c.default;
    row.classList.toggle("set", c.flag in P.settings);
    switch (c.kind) {
      case "range": {
        input = document.createElement("input");
        input.type = "range";
        input.min = c.min; input.max = c.max; input.step = c.step;
        input.value = initial ?? c.min;
        value.textContent = initial ?? "";
        input.addEventListener("input", () => { value.textContent = input.value; set(c.flag, input.value); });
        break;
      }
      case "switch": {
        input = document.createElement("input");
        input.type = "checkbox";
        input.checked = chosen === true;
        input.addEventListener("change", () => set(c.flag, input.checked));
        break;
      }
      case "several": {
        input = document.createElement("span");
        input.className = "several";
        for (const choice of c.choices) {
          const l = document.createElement("label");
          const box = document.createElement("input");
          box.type = "checkbox";
          box.value = choice;
          box.checked = Array.isArray(chosen) && chosen.includes(choice);
          box.addEventListener("change", () => {
            const on = [...input.querySelectorAll("input:checked")].map((b) => b.value);
            set(c.flag, on);
          });
          l.append(box, " " + choice);
          input.append(l);
        }
        break;
      }
      case "choice":
      case "word-and-parameter": {
        const select = document.createElement("select");
        for (const choice of c.choices) select.append(new Option(choice, choice));
        const word = String(initial ?? c.choices[0] ?? "").split(":")[0];
        select.value = word;
        if (c.kind === "choice") {
          input = select;
          select.addEventListener("change", () => set(c.flag, select.value));
        } else {
          // The word, and its parameter after a colon (gaussian:2).
          input = document.createElement("span");
          const param = document.createElement("input");
          param.type = "text";
          param.className = "param";
          param.placeholder = "param";
          param.value = String(initial ?? "").split(":")[1] ?? "";
          const send = () => set(c.flag, param.value.trim() ? `${select.value}:${param.value.trim()}` : select.value);
          select.addEventListener("change", send);
          param.addEventListener("change", send);
          input.append(select, " ", param);
          input.style.display = "flex";
        }
        break;
      }
      default: {
        input = document.createElement("input");
        input.type = "text";
        input.placeholder = rigValue(c.flag) ?? c.default ?? "";
        input.value = typeof chosen === "string" ? chosen : "";
        input.addEventListener("change", () => set(c.flag, input.value.trim()));
      }
    }
    input.classList.add("input");
    name.htmlFor = input.id = `control-${c.flag}`;
    row.append(name, input, value);
    box.append(row);
  }
}

// ---- frames ----------------------------------------------------------------------------

// Frames already decoded, for the settings on screen only (a change drops the rest).
const bitmaps = new Map();
let bitmapsFor = null;
const inFlight = new Map();

function frameKey(view, frame) {
  return `${P.generation}|${P.clip}|${view}|${settingsKey()}|${frame}`;
}

async function bitmap(view, frame) {
  const scope = `${P.generation}|${P.clip}|${settingsKey()}`;
  if (bitmapsFor !== scope) { bitmaps.clear(); bitmapsFor = scope; }
  const key = frameKey(view, frame);
  if (bitmaps.has(key)) return bitmaps.get(key);
  if (inFlight.has(key)) return inFlight.get(key);
  const promise = (async () => {
    const r = await api("/api/frame", { clip: P.clip, frame, view, settings: sentSettings() });
    const b = await createImageBitmap(await r.blob());
    if (bitmapsFor === scope) bitmaps.set(key, b);
    return b;
  })();
  inFlight.set(key, promise);
  try { return await promise; } finally { inFlight.delete(key); }
}

async function draw(view, frame) {
  const key = settingsKey();
  const generation = P.generation;
  const b = await bitmap(view, frame);
  // A newer frame or setting may have been drawn meanwhile.
  if (frame !== P.frame || key !== settingsKey() || generation !== P.generation) return false;
  const canvas = $(view);
  if (canvas.width !== b.width || canvas.height !== b.height) {
    canvas.width = b.width; canvas.height = b.height;
  }
  const ctx = canvas.getContext("2d");
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  ctx.drawImage(b, 0, 0);
  P.shown[view] = { key, frame, generation };
  return true;
}

async function showFrame() {
  const frame = P.frame;
  $("scrub").value = frame;
  $("frame-label").textContent = `frame ${frame} / ${frameCount() - 1}`;
  // The frames are asked for before the plots are drawn.
  const drawn = Promise.all([draw("straight", frame), draw("bent", frame)]);
  drawPlots();
  showNumbers();
  try {
    const [, bent] = await drawn;
    if (bent && P.changedAt !== null) {
      P.latencies.push(performance.now() - P.changedAt);
      P.changedAt = null;
    }
  } catch (e) {
    status(e.message);
  }
}

function frameCount() {
  const c = P.state && P.state.clips.find((c) => c.name === P.clip);
  return c ? c.frames : 1;
}

function seek(frame) {
  const n = frameCount();
  P.frame = ((frame % n) + n) % n;
  showFrame();
}

// Playing at the rig's fps: a frame not yet drawn holds the clock rather than skipping.
let lastTick = 0;
let busy = false;
function tick(now) {
  if (!P.playing) return;
  requestAnimationFrame(tick);
  if (busy || now - lastTick < 1000 / P.state.fps) return;
  lastTick = now;
  busy = true;
  P.frame = (P.frame + 1) % frameCount();
  showFrame().finally(() => { busy = false; });
}
function play(on) {
  P.playing = on;
  $("play").innerHTML = on ? "&#10074;&#10074;" : "&#9654;";
  if (on) requestAnimationFrame(tick);
}

// ---- bends and plots -------------------------------------------------------------------

let solving = 0;
async function solve() {
  const ticket = ++solving;
  const key = settingsKey();
  try {
    const r = await api("/api/bends", { clip: P.clip, settings: sentSettings() });
    const bends = await r.json();
    if (ticket !== solving) return;
    P.bends = bends;
    P.bendsKey = key;
    if (!P.selected || !bends.bones.some((b) => b.bone === P.selected)) {
      P.selected = bends.bones.length ? bends.bones[0].bone : null;
    }
    buildPlots();
    drawPlots();
    showNumbers();
    status("");
  } catch (e) {
    if (ticket === solving) status(e.message);
    throw e;
  }
}

// Limbs: each bendable bone whose parent does not bend starts one.
function limbs() {
  if (!P.bends) return [];
  const out = [];
  for (const b of P.bends.bones) {
    const limb = b.parent && out.find((l) => l.some((x) => x.bone === b.parent));
    if (limb) limb.push(b); else out.push([b]);
  }
  return out;
}

const COLOURS = ["#d9480f", "#1c7ed6"];
function buildPlots() {
  const box = $("plots");
  box.textContent = "";
  for (const limb of limbs()) {
    const div = document.createElement("div");
    div.className = "plot";
    const canvas = document.createElement("canvas");
    canvas.width = 420; canvas.height = 112;
    canvas.dataset.bones = limb.map((b) => b.bone).join(",");
    canvas.addEventListener("click", (ev) => {
      const r = canvas.getBoundingClientRect();
      const x = (ev.clientX - r.left) / r.width * canvas.width;
      const y = (ev.clientY - r.top) / r.height * canvas.height;
      const frame = Math.round((x - PAD_L) / (canvas.width - PAD_L - 6) * (frameCount() - 1));
      P.selected = closestBone(limb, frame, y, canvas) || P.selected;
      play(false);
      seek(Math.max(0, Math.min(frameCount() - 1, frame)));
    });
    div.append(canvas);
    box.append(div);
  }
}

const PAD_L = 30;
function plotScale(canvas) {
  // Scaled to the largest bend of the clip (every limb on the same scale), in steps of 15
  // degrees: the shape reads at any b-max, the axis says how large.
  let peak = 15;
  for (const b of P.bends.bones) for (const f of b.frames) if (f) peak = Math.max(peak, Math.abs(f.bend_deg));
  peak = Math.ceil(peak / 15) * 15;
  const n = Math.max(1, P.bends.frames - 1);
  const w = canvas.width - PAD_L - 6, h = canvas.height - 20;
  return {
    peak,
    x: (t) => PAD_L + t / n * w,
    y: (deg) => 14 + h / 2 - deg / peak * (h / 2),
  };
}

function closestBone(limb, frame, y, canvas) {
  const s = plotScale(canvas);
  let best = null, dist = Infinity;
  for (const b of limb) {
    const f = b.frames[Math.max(0, Math.min(b.frames.length - 1, frame))];
    if (!f) continue;
    const d = Math.abs(s.y(f.bend_deg) - y);
    if (d < dist) { dist = d; best = b.bone; }
  }
  return best;
}

function drawPlots() {
  if (!P.bends) return;
  const byName = new Map(P.bends.bones.map((b) => [b.bone, b]));
  for (const canvas of document.querySelectorAll("#plots canvas")) {
    const ctx = canvas.getContext("2d");
    const s = plotScale(canvas);
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    ctx.font = "11px system-ui, sans-serif";
    ctx.fillStyle = "#667";
    ctx.strokeStyle = "#e3e6ea";
    ctx.lineWidth = 1;
    for (const deg of [-s.peak, 0, s.peak]) {
      ctx.beginPath(); ctx.moveTo(PAD_L, s.y(deg)); ctx.lineTo(canvas.width - 6, s.y(deg)); ctx.stroke();
      ctx.fillText(`${deg}°`, 2, s.y(deg) + 4);
    }
    const bones = canvas.dataset.bones.split(",").map((n) => byName.get(n)).filter(Boolean);
    bones.forEach((b, i) => {
      ctx.strokeStyle = COLOURS[i % COLOURS.length];
      ctx.lineWidth = b.bone === P.selected ? 2.5 : 1.4;
      ctx.beginPath();
      b.frames.forEach((f, t) => {
        const y = s.y(f ? f.bend_deg : 0);
        if (t === 0) ctx.moveTo(s.x(t), y); else ctx.lineTo(s.x(t), y);
      });
      ctx.stroke();
      // A pop: the step from this frame to the next.
      ctx.fillStyle = "#e03131";
      for (const t of b.pops) {
        const f = b.frames[t];
        ctx.beginPath(); ctx.arc(s.x(t), s.y(f ? f.bend_deg : 0), 4, 0, 7); ctx.fill();
      }
    });
    // The legend.
    let lx = PAD_L + 4;
    bones.forEach((b, i) => {
      ctx.fillStyle = COLOURS[i % COLOURS.length];
      const label = b.bone + (b.pops.length ? ` (${b.pops.length} pop${b.pops.length > 1 ? "s" : ""})` : "");
      ctx.font = b.bone === P.selected ? "bold 11px system-ui, sans-serif" : "11px system-ui, sans-serif";
      ctx.fillText(label, lx, 11);
      lx += ctx.measureText(label).width + 14;
    });
    // The current frame.
    ctx.strokeStyle = "#222";
    ctx.lineWidth = 1;
    ctx.beginPath(); ctx.moveTo(s.x(P.frame), 13); ctx.lineTo(s.x(P.frame), canvas.height - 5); ctx.stroke();
  }
}

function showNumbers() {
  const box = $("bone-numbers");
  const b = P.bends && P.bends.bones.find((x) => x.bone === P.selected);
  const f = b && b.frames[P.frame];
  if (!f) { box.textContent = "click a plot to choose a bone"; return; }
  const n = (v, d = 1) => (v === null || v === undefined ? "-" : Number(v).toFixed(d));
  box.innerHTML = "";
  const name = document.createElement("b");
  name.textContent = `${b.bone} @ ${P.frame}: `;
  box.append(name, `bend ${n(f.bend_deg)}°  theta ${n(f.theta_deg)}°  phi ${n(f.phi_deg)}°  ` +
    `skew ${n(f.skew_deg)}°  gamma ${n(f.gamma_deg)}°  speed ${n(f.speed)}  factor ${n(f.factor, 3)}  ` +
    `raw ${n(f.raw, 3)}  ${f.kind}${f.hyperextended ? " hyperextended" : ""}`);
}

// ---- changes ---------------------------------------------------------------------------

// A control moved: the current frame first, then the plot (on two cores the solve for the
// plot would otherwise hold up the frame).
function changed() {
  P.changedAt = performance.now();
  showFrame().finally(() => solve().catch(() => {}));
}

async function loadState() {
  const s = await (await api("/api/state")).json();
  P.state = s;
  P.generation = s.generation;
  $("rig-name").textContent = s.rig;
  const clipSelect = $("clip");
  const wanted = P.clip || s.first_clip;
  clipSelect.textContent = "";
  for (const c of s.clips) clipSelect.append(new Option(`${c.name} (${c.frames})`, c.name));
  P.clip = s.clips.some((c) => c.name === wanted) ? wanted : s.first_clip;
  clipSelect.value = P.clip;
  $("scrub").max = frameCount() - 1;
  if (P.frame >= frameCount()) P.frame = 0;
  $("save").disabled = !s.allow_write;
  $("save").title = s.allow_write ? "write these settings into the rig file (a backup first)" :
    "start the preview with --allow-write to save into the rig file";
  // Built again on a reload: a slider not moved starts from the rig's new value.
  buildControls();
  showError(s.error ? `The rig file does not load; the last good version stays on screen.\n${s.error}` : "");
}

// The rig file, watched by the server: a new generation is a good save, an error a bad one.
async function watch() {
  try {
    const s = await (await api("/api/state")).json();
    if (s.generation !== P.generation) {
      await loadState();
      P.reloads += 1;
      status(`reloaded ${s.rig}`);
      await solve().catch(() => {});
      await showFrame();
    } else {
      showError(s.error ? `The rig file does not load; the last good version stays on screen.\n${s.error}` : "");
    }
  } catch (e) {
    status(`the preview server does not answer (${e.message})`);
  }
  setTimeout(watch, 300);
}

function copySettings() {
  if (!P.bends) return;
  const lines = [
    `flags: ${P.bends.flags || "(none: the rig's own settings)"}`,
    `toonbend still ${P.state.rig} --clip ${P.clip} --frame ${P.frame} ${P.bends.flags} -o frame.png`.replace(/ +/g, " "),
    `rig file: "bend": ${JSON.stringify(P.bends.rig_fields.bend)}`,
  ];
  if (P.bends.cli_only.length) lines.push(`flags only (no rig-file field): ${P.bends.cli_only.join(" ")}`);
  const text = lines.join("\n");
  const box = $("copied");
  box.hidden = false;
  box.textContent = text;
  if (navigator.clipboard) navigator.clipboard.writeText(text).catch(() => {});
}

async function saveToRig() {
  try {
    const r = await api("/api/save", { settings: sentSettings(), generation: P.generation });
    const out = await r.json();
    status(`saved into ${out.saved} (backup ${out.backup})`);
    const box = $("copied");
    box.hidden = false;
    box.textContent = `saved "bend": ${JSON.stringify(out.bend)}` +
      (out.not_saved.length ? `\nnot saved (flags only): ${out.not_saved.join(" ")}` : "");
  } catch (e) {
    status(`not saved: ${e.message}`);
  }
}

async function start() {
  P.controls = (await (await api("/api/controls")).json()).controls;
  await loadState();
  $("clip").addEventListener("change", async () => {
    P.clip = $("clip").value;
    P.frame = 0;
    $("scrub").max = frameCount() - 1;
    await solve().catch(() => {});
    showFrame();
  });
  $("play").addEventListener("click", () => play(!P.playing));
  $("step").addEventListener("click", () => { play(false); seek(P.frame + 1); });
  $("back").addEventListener("click", () => { play(false); seek(P.frame - 1); });
  $("scrub").addEventListener("input", () => { play(false); seek(Number($("scrub").value)); });
  $("copy").addEventListener("click", copySettings);
  $("save").addEventListener("click", saveToRig);
  $("reset").addEventListener("click", () => {
    P.settings = {};
    buildControls();
    changed();
  });
  document.addEventListener("keydown", (e) => {
    if (["INPUT", "SELECT", "TEXTAREA"].includes(e.target.tagName)) return;
    if (e.key === " ") { e.preventDefault(); play(!P.playing); }
    if (e.key === "ArrowRight") { play(false); seek(P.frame + 1); }
    if (e.key === "ArrowLeft") { play(false); seek(P.frame - 1); }
  });
  await solve().catch(() => {});
  await showFrame();
  P.ready = true;
  setTimeout(watch, 300);
}

start().catch((e) => { status(e.message); showError(e.message); });
