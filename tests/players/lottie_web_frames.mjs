// Renders frames of a Lottie JSON file with lottie-web (its SVG renderer) in Debian's
// Chromium, driven headless by playwright-core, into PNG files:
//
//     node lottie_web_frames.mjs FILE.json OUT_DIR FRAME [FRAME ...]
//
// Writes OUT_DIR/frame_N.png for each frame at the animation's own size, transparent where
// nothing is drawn. lottie-web is read from this directory's node_modules, never fetched.
// CHROMIUM names the browser (default /usr/bin/chromium).

import { mkdirSync, readFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { launch } from "./chromium.mjs";

const here = dirname(fileURLToPath(import.meta.url));
const [file, out, ...frames] = process.argv.slice(2);
if (!file || !out || frames.length === 0) {
  console.error("usage: node lottie_web_frames.mjs FILE.json OUT_DIR FRAME [FRAME ...]");
  process.exit(2);
}
const data = JSON.parse(readFileSync(file, "utf8"));
mkdirSync(out, { recursive: true });

const { browser, close } = await launch({ width: data.w, height: data.h });
try {
  const page = await browser.newPage();
  await page.setContent(
    `<!doctype html><html><body style="margin:0;background:transparent">` +
      `<div id="stage" style="width:${data.w}px;height:${data.h}px"></div></body></html>`,
  );
  await page.addScriptTag({ path: join(here, "node_modules/lottie-web/build/player/lottie.min.js") });
  await page.evaluate((animationData) => {
    window.anim = window.lottie.loadAnimation({
      container: document.getElementById("stage"),
      renderer: "svg",
      loop: false,
      autoplay: false,
      animationData,
    });
  }, data);
  const stage = await page.$("#stage");
  for (const f of frames) {
    await page.evaluate(
      (frame) =>
        new Promise((done) => {
          window.anim.goToAndStop(frame, true);
          requestAnimationFrame(() => requestAnimationFrame(done));
        }),
      Number(f),
    );
    await stage.screenshot({ path: join(out, `frame_${f}.png`), omitBackground: true });
  }
} finally {
  await close();
}
