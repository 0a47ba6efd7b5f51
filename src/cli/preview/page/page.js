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
      await solve().catch(() => {});
      await showFrame();
      P.reloads += 1;
      status(`reloaded ${s.rig}`);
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
