// toonbend preview: each limb's bends over the clip (the numbers of `inspect`), its pops and
// the current frame marked, and the chosen bone's numbers for the frame. Reads the page's
// state (`P`, from page.js, loaded after this file).
"use strict";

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
