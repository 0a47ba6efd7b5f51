// Debian's Chromium, headless, with a fresh profile, as every browser test here starts it:
//
//     const { browser, close } = await launch({ width, height });
//
// CHROMIUM names the browser (default /usr/bin/chromium). `close` shuts it and removes the
// profile.

import { mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { chromium } from "playwright-core";

export async function launch(viewport) {
  const profile = mkdtempSync(join(tmpdir(), "toonbend-chromium-"));
  // A fresh profile for every run (playwright-core takes it as launchPersistentContext's).
  const browser = await chromium.launchPersistentContext(profile, {
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    headless: true,
    args: [
      "--no-sandbox",
      "--disable-gpu",
      "--disable-background-networking",
      "--disable-component-update",
      "--disable-sync",
      "--no-first-run",
    ],
    viewport,
    deviceScaleFactor: 1,
  });
  const close = async () => {
    await browser.close();
    rmSync(profile, { recursive: true, force: true });
  };
  return { browser, close };
}
