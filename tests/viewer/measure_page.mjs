// How fast a page of `soilbin view` loads and draws, in headless Chromium:
//   node tests/viewer/measure_page.mjs results/two-curved-shanks/view.html
// Prints the time to the first drawn frame and the median and largest time
// to draw a frame (bin and plots, rasterised), over every frame, with the default toggles and with
// everything on (displacement colour, failure modes). Not a test: the numbers
// depend on the machine (docs/viewer.md quotes them).
import fs from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";

const here = path.dirname(fileURLToPath(import.meta.url));
const { chromium } = await import(path.join(here, "node_modules/playwright-core/index.mjs"));
const pageFile = path.resolve(process.argv[2] || "");
if (!fs.existsSync(pageFile)) throw new Error(`usage: node measure_page.mjs VIEW.html (no ${pageFile})`);

const browser = await chromium.launch({ executablePath: process.env.SOILBIN_CHROMIUM || "/usr/bin/chromium", args: ["--no-sandbox"] });
const page = await browser.newPage({ viewport: { width: 1600, height: 900 }, deviceScaleFactor: 1 });
const start = Date.now();
await page.goto("file://" + pageFile);
await page.waitForFunction(() => window.soilbinViewer && window.soilbinViewer.drawnFrame === 0, null, { timeout: 120000 });
const loadMs = Date.now() - start;
const sweep = () => page.evaluate(() => {
  const v = window.soilbinViewer, t = [], ctx = document.getElementById("bin").getContext("2d");
  for (let k = 0; k < v.frameCount; k++) {
    // Reading a pixel back makes Chromium rasterise the recorded canvas
    // commands now, so that the time is the whole draw, not just the recording.
    const t0 = performance.now();
    v.drawFrameNow(k);
    ctx.getImageData(0, 0, 1, 1);
    t.push(performance.now() - t0);
  }
  t.sort((a, b) => a - b);
  return { median: t[t.length >> 1], max: t[t.length - 1], frames: t.length, drawn: v.drawn };
});
const plain = await sweep();
await page.check("#show-displacement");
await page.check("#show-modes");
const all = await sweep();
console.log(`${path.basename(path.dirname(pageFile))}: ${(fs.statSync(pageFile).size / 1e6).toFixed(1)} MB page, ` +
            `first frame drawn ${loadMs} ms after opening`);
console.log(`  discs + intact bonds: median ${plain.median.toFixed(1)} ms, max ${plain.max.toFixed(1)} ms per frame (${plain.frames} frames)`);
console.log(`  + displacement colour + failure modes: median ${all.median.toFixed(1)} ms, max ${all.max.toFixed(1)} ms ` +
            `(${all.drawn.discs} discs, ${all.drawn.intactBonds} intact and ${all.drawn.brokenBonds} broken bonds at the last frame)`);
await browser.close();
