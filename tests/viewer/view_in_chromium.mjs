// The viewer as a user meets it, in a real headless Chromium (Debian's
// `chromium`, driven by playwright-core): run a small scenario with frames,
// write its page with `soilbin view`, load it from file://, move the slider,
// and check that what is drawn is the frame's, from the page's own state and
// from screenshots, against counts read here from frames.bin independently.
//
//   node tests/viewer/view_in_chromium.mjs SOILBIN_BINARY   (from the source root)
//
// `make test` installs chromium and playwright-core (npm ci in tests/viewer/).
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";

const here = path.dirname(fileURLToPath(import.meta.url));
const sourceDir = path.resolve(here, "../..");
const soilbin = process.argv[2];
const chromiumPath = process.env.SOILBIN_CHROMIUM || "/usr/bin/chromium";

function fail(message) {
  console.error(`view_in_chromium: ${message}`);
  process.exit(1);
}
if (!soilbin || !fs.existsSync(soilbin)) fail(`usage: node view_in_chromium.mjs SOILBIN_BINARY (got ${soilbin})`);
if (!fs.existsSync(chromiumPath))
  fail(`no Chromium at ${chromiumPath}: install Debian's chromium (make test does), or set SOILBIN_CHROMIUM`);
let chromium;
try {
  ({ chromium } = await import(path.join(here, "node_modules/playwright-core/index.mjs")));
} catch (e) {
  fail(`playwright-core is not installed in ${here}: run \`npm ci\` there (make test does) (${e.message})`);
}

// ------------------------------------------------------------ a small run and its page
const scratch = fs.mkdtempSync(path.join(os.tmpdir(), "soilbin-view-test-"));
const results = path.join(scratch, "run");
const sh = (args) => execFileSync(soilbin, args, { cwd: sourceDir, encoding: "utf8", stdio: ["ignore", "pipe", "inherit"] });
sh(["run", "scenarios/tests/small-bin.toml", "--quiet", "--no-pictures", "--set", "run.duration_s=0.06",
    "--set", "run.frames_every_s=0.005", "--out", results]);
console.log(sh(["view", results]).trim());
const page_file = path.join(results, "view.html");
assert.ok(fs.existsSync(page_file), "soilbin view wrote view.html");

// Without frames, `soilbin view` says which key to set.
const empty = path.join(scratch, "empty");
fs.mkdirSync(empty);
try {
  execFileSync(soilbin, ["view", empty], { encoding: "utf8", stdio: "pipe" });
  assert.fail("soilbin view of a folder without frames should fail");
} catch (e) {
  assert.equal(e.status, 2, "exit code 2 without frames");
  assert.match(e.stderr, /run\.frames_every_s/);
}

// ------------------------------------------------------------ frames.bin read here, not by the page
const header = JSON.parse(fs.readFileSync(path.join(results, "frames.json"), "utf8"));
const bin = fs.readFileSync(path.join(results, "frames.bin"));
const F = header.frame_count, B = header.bond_count, L = header.binary;
assert.equal(F, Math.floor(0.06 / 0.005 + 1e-9) + 1, "frame count");
assert.equal(bin.length, F * L.frame_bytes, "frames.bin holds whole frames");
function stateCounts(k) {
  const counts = [0, 0, 0, 0];
  const start = k * L.frame_bytes + L.bond_states.offset;
  for (let b = 0; b < B; b++) counts[bin[start + b]]++;
  return counts;
}
const last = F - 1;
const atLast = stateCounts(last), atStart = stateCounts(0);
assert.equal(atStart[0], B, "every bond intact at t = 0");
assert.ok(atLast[1] + atLast[2] + atLast[3] > 0, "the shank broke bonds by the last frame (else the test proves little)");

// ------------------------------------------------------------ the page in Chromium
// As root (CI containers) Chromium needs --no-sandbox; a small /dev/shm needs the other.
const browser = await chromium.launch({ executablePath: chromiumPath, args: ["--no-sandbox", "--disable-dev-shm-usage"] });
let exitCode = 0;
try {
  const page = await browser.newPage({ viewport: { width: 1400, height: 800 }, deviceScaleFactor: 1 });
  const errors = [];
  page.on("pageerror", (e) => errors.push(e.message));
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  await page.goto("file://" + page_file);
  await page.waitForFunction(() => window.soilbinViewer && window.soilbinViewer.ready && window.soilbinViewer.drawnFrame === 0);
  const viewer = () => page.evaluate(() => ({
    frameIndex: soilbinViewer.frameIndex, drawnFrame: soilbinViewer.drawnFrame, frameCount: soilbinViewer.frameCount,
    drawn: soilbinViewer.drawn, time: document.getElementById("time").textContent,
  }));
  let v = await viewer();
  assert.equal(v.frameCount, F);
  assert.equal(v.drawn.discs, header.disc_count, "every disc drawn at frame 0");
  assert.equal(v.drawn.intactBonds, B, "every bond drawn intact at frame 0");

  await page.check("#show-modes");  // broken bonds drawn, coloured by failure mode
  await page.waitForFunction(() => soilbinViewer.drawn.brokenBonds === 0 && soilbinViewer.drawnFrame === 0);
  const shotStart = await page.locator("#bin").screenshot({ path: path.join(scratch, "frame-start.png") });

  // Move the slider: to the end by filling it, then one step back with the keyboard.
  await page.locator("#slider").fill(String(last));
  await page.waitForFunction((k) => soilbinViewer.drawnFrame === k, last);
  v = await viewer();
  assert.equal(v.frameIndex, last);
  assert.deepEqual(v.drawn.brokenByMode, [atLast[0], atLast[1], atLast[2], atLast[3]], "bonds drawn per state at the last frame");
  assert.equal(v.drawn.brokenBonds, atLast[1] + atLast[2] + atLast[3]);
  assert.equal(v.time, `t = ${header.times_s[last].toFixed(3)} s`);
  const shotEnd = await page.locator("#bin").screenshot({ path: path.join(scratch, "frame-end.png") });

  await page.locator("#slider").focus();
  await page.keyboard.press("ArrowLeft");
  await page.waitForFunction((k) => soilbinViewer.drawnFrame === k, last - 1);
  const before = stateCounts(last - 1);
  v = await viewer();
  assert.equal(v.frameIndex, last - 1);
  assert.equal(v.drawn.brokenBonds, before[1] + before[2] + before[3], "broken bonds drawn one frame before the end");

  // The screenshots: they differ, and the broken-bond colours appear only where the frame has broken bonds.
  // The legend's swatches carry the mode colours too: leave its box out.
  const legend = await page.evaluate(() => {
    const l = document.getElementById("legend").getBoundingClientRect(), c = document.getElementById("bin").getBoundingClientRect();
    return { x0: l.left - c.left, y0: l.top - c.top, x1: l.right - c.left, y1: l.bottom - c.top };
  });
  // A screenshot (PNG, base64) decoded in the page: its RGBA bytes and its width in pixels.
  await page.evaluate(() => {
    window.pngPixels = async (b64) => {
      const img = new Image();
      img.src = "data:image/png;base64," + b64;
      await img.decode();
      const c = document.createElement("canvas");
      c.width = img.width;
      c.height = img.height;
      const g = c.getContext("2d");
      g.drawImage(img, 0, 0);
      return { data: g.getImageData(0, 0, c.width, c.height).data, width: c.width };
    };
  });
  const pixels = await page.evaluate(async ([a, b, legend]) => {
    const shotA = await window.pngPixels(a), shotB = await window.pngPixels(b);
    const pa = shotA.data, pb = shotB.data, imageWidth = shotA.width;
    // Vermilion, blue and green of src/pictures/colours.hpp, within a little antialiasing.
    const modes = [[214, 94, 0], [0, 115, 179], [0, 158, 115]];
    const isMode = (p, i) => modes.some((m) => Math.abs(p[i] - m[0]) + Math.abs(p[i + 1] - m[1]) + Math.abs(p[i + 2] - m[2]) < 30);
    let differ = 0, modeA = 0, modeB = 0;
    for (let i = 0; i < pa.length; i += 4) {
      const x = (i / 4) % imageWidth, y = Math.floor(i / 4 / imageWidth);
      if (x >= legend.x0 && x < legend.x1 && y >= legend.y0 && y < legend.y1) continue;
      if (pa[i] !== pb[i] || pa[i + 1] !== pb[i + 1] || pa[i + 2] !== pb[i + 2]) differ++;
      if (isMode(pa, i)) modeA++;
      if (isMode(pb, i)) modeB++;
    }
    return { differ, modeA, modeB, total: pa.length / 4 };
  }, [shotStart.toString("base64"), shotEnd.toString("base64"), legend]);
  console.log(`screenshots: ${pixels.differ} of ${pixels.total} pixels differ; failure-mode pixels ${pixels.modeA} at the start, ${pixels.modeB} at the end`);
  assert.ok(pixels.differ > 500, "the first and last frames look different");
  assert.equal(pixels.modeA, 0, "no failure-mode colour at t = 0");
  assert.ok(pixels.modeB > 20, "failure-mode colours at the last frame");

  // Each disc where the last frame puts it, in the colour of its displacement
  // since frame 0: the colour at its centre, bonds and broken bonds hidden.
  await page.locator("#slider").fill(String(last));
  await page.uncheck("#show-bonds");
  await page.uncheck("#show-modes");
  await page.check("#show-displacement");
  await page.waitForFunction((k) => soilbinViewer.drawnFrame === k && soilbinViewer.drawn.intactBonds === 0, last);
  const shotColours = await page.locator("#bin").screenshot({ path: path.join(scratch, "frame-end-displacement.png") });
  const ramp = await page.evaluate(() => ({ max: soilbinViewer.displacementMax_m, colours: soilbinViewer.displacementColours }));
  const q = L.positions.quantum_m, N = header.disc_count;
  const posAt = (k, d) => bin.readInt16LE(k * L.frame_bytes + L.positions.offset + 2 * d);
  const centres = [];
  for (let d = 0; d < N; d++) {
    const x = posAt(last, 2 * d) * q, y = posAt(last, 2 * d + 1) * q;
    const moved = Math.hypot(posAt(last, 2 * d) - posAt(0, 2 * d), posAt(last, 2 * d + 1) - posAt(0, 2 * d + 1)) * q;
    const bucket = Math.min(ramp.colours.length - 1, Math.round(moved / ramp.max * (ramp.colours.length - 1)));
    centres.push({ x, y, colour: ramp.colours[bucket].match(/\d+/g).map(Number), bucket });
  }
  const screen = await page.evaluate((cs) => cs.map((c) => soilbinViewer.worldToScreen(c.x, c.y)), centres);
  const colourCheck = await page.evaluate(async ([b64, centres, screen]) => {
    const { data: px, width } = await window.pngPixels(b64);
    let match = 0, moved = 0, movedMatch = 0;
    centres.forEach((d, k) => {
      const i = 4 * (Math.floor(screen[k][1]) * width + Math.floor(screen[k][0]));
      const ok = Math.abs(px[i] - d.colour[0]) + Math.abs(px[i + 1] - d.colour[1]) + Math.abs(px[i + 2] - d.colour[2]) <= 6;
      match += ok;
      if (d.bucket > 0) { moved++; movedMatch += ok; }
    });
    return { match, moved, movedMatch, total: centres.length };
  }, [shotColours.toString("base64"), centres, screen]);
  console.log(`disc centres in their displacement colour: ${colourCheck.match} of ${colourCheck.total} ` +
              `(${colourCheck.movedMatch} of the ${colourCheck.moved} that moved)`);
  // A few centres lie under a tool, the surface line or a wall.
  assert.ok(colourCheck.match >= 0.95 * colourCheck.total, "disc centres drawn in their displacement colour");
  assert.ok(colourCheck.moved > 20 && colourCheck.movedMatch >= 0.9 * colourCheck.moved, "moved discs drawn where and as they moved");
  await page.check("#show-bonds");
  await page.uncheck("#show-displacement");

  // Play runs forward; pause stops.
  await page.locator("#slider").fill("0");
  await page.waitForFunction(() => soilbinViewer.drawnFrame === 0);
  await page.selectOption("#speed", "10");  // 13 frames last 1.3 s: time to pause before the end
  await page.click("#play");
  await page.waitForFunction(() => soilbinViewer.drawnFrame > 2);
  await page.click("#play");
  assert.equal(await page.evaluate(() => soilbinViewer.playing), false);

  // Zoom in on the bin's centre: fewer discs on screen.
  const box = await page.locator("#bin").boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.wheel(0, -1500);
  await page.waitForFunction((n) => soilbinViewer.drawn.discs < n, header.disc_count);

  const drawMs = await page.evaluate(() => { const t = soilbinViewer.drawTimesMs.sort((a, b) => a - b); return t[t.length >> 1]; });
  console.log(`median frame draw ${drawMs.toFixed(1)} ms (${header.disc_count} discs, ${B} bonds)`);
  assert.deepEqual(errors, [], "no errors in the page");
  console.log(`view_in_chromium: pass${process.env.SOILBIN_VIEWER_KEEP ? ` (screenshots in ${scratch})` : ""}`);
} catch (e) {
  console.error(e);
  exitCode = 1;
} finally {
  await browser.close();
}
// On failure the run, its page and the screenshots stay for a look; on
// success too with SOILBIN_VIEWER_KEEP=1.
if (exitCode === 0 && !process.env.SOILBIN_VIEWER_KEEP) fs.rmSync(scratch, { recursive: true, force: true });
else console.error(`view_in_chromium: the run, its page and the screenshots are in ${scratch}`);
process.exit(exitCode);
