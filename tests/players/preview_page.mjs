// Drives `toonbend preview`'s page in Debian's Chromium, headless, with playwright-core:
//
//     node preview_page.mjs URL RIG_FILE OUT_DIR
//
// URL is the running preview, RIG_FILE the rig it watches (this script edits it, then breaks
// it). Plays, scrubs to frame 8, moves b-max through several values ending at 30 (timing each
// change until its bent frame is on the canvas), tries a bad --size and the clip chooser,
// writes the bent canvas to OUT_DIR/bent_8.png
// and the page to OUT_DIR/page.png (1280x800; page-rig.png before any change), checks the bend plot changed, that an edit of
// the rig file reloads the page and that a broken one shows the loader's error. Prints one
// JSON line: {"latencies_ms": [...], "median_ms": N}. Exits 1 with the reason on a failure.
// CHROMIUM names the browser (default /usr/bin/chromium).

import { readFileSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { launch } from "./chromium.mjs";

const [url, rigFile, out] = process.argv.slice(2);
if (!url || !rigFile || !out) {
  console.error("usage: node preview_page.mjs URL RIG_FILE OUT_DIR");
  process.exit(2);
}

function fail(why) {
  throw new Error(why);
}

const { browser, close } = await launch({ width: 1280, height: 800 });
const problems = [];
try {
  const page = await browser.newPage();
  page.on("console", (m) => {
    if (m.type() === "error") problems.push(`console error: ${m.text()}`);
  });
  page.on("pageerror", (e) => problems.push(`page error: ${e.message}`));
  await page.goto(url);
  await page.waitForFunction(() => window.preview && window.preview.ready, null, { timeout: 20000 });

  // Plays: the frame moves on by itself.
  const before = await page.evaluate(() => window.preview.frame);
  await page.click("#play");
  await page.waitForFunction((f) => window.preview.frame !== f && window.preview.shown.bent.frame !== f,
    before, { timeout: 10000 });
  await page.click("#play");
  if (await page.evaluate(() => window.preview.playing)) fail("the pause button did not pause");

  // Scrubs to frame 8.
  await page.$eval("#scrub", (s) => { s.value = "8"; s.dispatchEvent(new Event("input", { bubbles: true })); });
  await page.waitForFunction(() => window.preview.shown.bent && window.preview.shown.bent.frame === 8 &&
    window.preview.shown.straight.frame === 8);
  // The rig's own settings, for the README.
  await page.screenshot({ path: join(out, "page-rig.png") });
  const plotsBefore = await page.$$eval("#plots canvas", (cs) => cs.map((c) => c.toDataURL()));
  if (plotsBefore.length === 0) fail("no bend plot");

  // b-max through several values, each change timed until its bent frame is drawn; 30 last.
  const latencies = [];
  for (const v of [50, 20, 60, 25, 70, 35, 45, 55, 65, 30]) {
    await page.$eval("#control-b-max", (s, v) => {
      s.value = String(v);
      s.dispatchEvent(new Event("input", { bubbles: true }));
    }, v);
    await page.waitForFunction((v) => {
      const p = window.preview;
      return p.changedAt === null && p.shown.bent && p.shown.bent.frame === 8 &&
        JSON.parse(p.shown.bent.key)["b-max"] === String(v);
    }, v, { timeout: 10000 });
    latencies.push(await page.evaluate(() => window.preview.latencies.at(-1)));
    // As a hand lets go of a slider and looks: the clip's other frames are drawn meanwhile.
    await page.waitForTimeout(150);
  }
  // The plot of b-max 30.
  await page.waitForFunction(() => window.preview.bendsKey === JSON.stringify({ "b-max": "30" }));
  const bent = await page.$eval("#bent", (c) => c.toDataURL("image/png"));
  writeFileSync(join(out, "bent_8.png"), Buffer.from(bent.split(",")[1], "base64"));
  const plotsAfter = await page.$$eval("#plots canvas", (cs) => cs.map((c) => c.toDataURL()));
  if (plotsAfter.every((p, i) => p === plotsBefore[i])) fail("the bend plot did not change with b-max");
  await page.click("#copy");
  const copied = await page.textContent("#copied");
  if (!copied.includes("--b-max 30") || !copied.includes('"b_max_deg":30')) {
    fail(`Copy settings gave: ${copied}`);
  }
  await page.screenshot({ path: join(out, "page.png") });

  // A bad value gets the command line's message, and the last good frame stays. The server
  // answers it with 400, which Chromium logs as a failed load: those lines alone, and only
  // here, are expected.
  const before400 = problems.length;
  await page.fill("#control-size", "0x9");
  await page.dispatchEvent("#control-size", "change");
  await page.waitForFunction(() => document.getElementById("status").textContent.includes("--size"));
  const refused = await page.textContent("#status");
  if (!refused.includes("width must be at least 1 pixel")) fail(`a bad --size says "${refused}"`);
  await page.fill("#control-size", "");
  await page.dispatchEvent("#control-size", "change");
  await page.waitForFunction(() => window.preview.changedAt === null && window.preview.shown.bent.key ===
    JSON.stringify({ "b-max": "30" }) && window.preview.bendsKey === JSON.stringify({ "b-max": "30" }));
  const expected400 = "console error: Failed to load resource: the server responded with a status of 400 (Bad Request)";
  const during = problems.splice(before400);
  if (during.length === 0) fail("the bad --size was not sent to the server");
  problems.push(...during.filter((p) => p !== expected400));

  // The clip chooser: the run has 16 frames.
  await page.selectOption("#clip", "run");
  await page.waitForFunction(() => window.preview.bends && window.preview.bends.clip === "run" &&
    document.getElementById("scrub").max === "15");
  await page.selectOption("#clip", "walk");
  await page.waitForFunction(() => window.preview.bends && window.preview.bends.clip === "walk");

  // An edit of the rig file on disk reloads the page.
  const generation = await page.evaluate(() => window.preview.generation);
  const text = readFileSync(rigFile, "utf8");
  const edited = text.replace(/"v_max":\s*[0-9.]+/, '"v_max": 150');
  if (edited === text) fail("the rig has no bend.v_max to edit");
  writeFileSync(rigFile, edited);
  await page.waitForFunction((g) => window.preview.generation > g && window.preview.reloads >= 1 &&
    document.getElementById("status").textContent.includes("reloaded"), generation, { timeout: 10000 });

  // A broken save shows the loader's error and keeps the view.
  const good = await page.evaluate(() => window.preview.generation);
  writeFileSync(rigFile, edited.slice(0, edited.length / 2));
  await page.waitForFunction(() => !document.getElementById("error").hidden, null, { timeout: 10000 });
  const error = await page.textContent("#error");
  if (!error.includes(rigFile) || !/line \d+/.test(error)) fail(`the error shown does not name the file and line: ${error}`);
  if ((await page.evaluate(() => window.preview.generation)) !== good) fail("a broken rig replaced the view");
  const stillThere = await page.$eval("#bent", (c) => {
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    let ink = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] < 80) ink++;
    return ink;
  });
  if (stillThere === 0) fail("the bent canvas went blank after a broken save");
  await page.screenshot({ path: join(out, "page-broken.png") });
  // And a good save again clears it.
  writeFileSync(rigFile, edited);
  await page.waitForFunction(() => document.getElementById("error").hidden, null, { timeout: 10000 });

  if (problems.length) fail(problems.join("\n"));
  const sorted = [...latencies].sort((a, b) => a - b);
  const median = sorted[Math.floor(sorted.length / 2)];
  console.log(JSON.stringify({ latencies_ms: latencies.map((l) => Math.round(l * 10) / 10), median_ms: Math.round(median * 10) / 10 }));
} catch (e) {
  console.error(e.message);
  if (problems.length) console.error(problems.join("\n"));
  process.exitCode = 1;
} finally {
  await close();
}
