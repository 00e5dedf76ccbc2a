// Frame times of the web build in headless Chromium (SwiftShader WebGL2, as
// on a PC without a GPU driver): a report, never a test.
// Usage: node frametime.mjs DIST [W H]
// Prints, at W×H (default 1366×768):
//  - a new pose (setPose): from the call to the second animation frame after
//    it, and how many frames the app drew for it;
//  - a repaint of the panels only (showPlots(false));
//  - dragging in the 3D view (orbit): frames drawn per second while the
//    mouse moves, and the longest gap between two frames;
//  - an animation of β with the plots open: frames per second.
import { serveDist, launchChromium } from "./serve.mjs";

const dist = process.argv[2] || "dist";
const [W, H] = [Number(process.argv[3] || 1366), Number(process.argv[4] || 768)];
const { server, base } = await serveDist(dist);
const browser = await launchChromium();
const page = await browser.newPage({ viewport: { width: W, height: H } });
page.on("pageerror", (e) => console.log("pageerror", String(e)));
await page.goto(base + "#beta=0", { waitUntil: "load" });
await page.waitForFunction(() => document.body.dataset.neckloadReady === "1", null, { timeout: 30000 });
await page.waitForTimeout(1500);

const median = (a) => [...a].sort((x, y) => x - y)[Math.floor(a.length / 2)];
const timed = (what) => page.evaluate(async (what) => {
  const next = () => new Promise((r) => requestAnimationFrame(() => r()));
  const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
  const times = [];
  const frames = [];
  const cpu = [];
  for (let i = 0; i < 12; i++) {
    await sleep(250);
    const f0 = window.neckload.framesDrawn ? window.neckload.framesDrawn() : NaN;
    const t = performance.now();
    if (what === "pose") window.neckload.setPose(5 + i, 0, 0);
    else window.neckload.showPlots(false);
    await next();
    await next();
    times.push(performance.now() - t);
    cpu.push(window.neckload.lastFrameCpuMs());
    await sleep(400);
    frames.push(window.neckload.framesDrawn ? window.neckload.framesDrawn() - f0 : NaN);
  }
  return { times, frames, cpu };
}, what);

const pose = await timed("pose");
const panels = await timed("panels");
console.log(`${W}×${H} ${await page.evaluate(() => window.neckload.adapterInfo())}`);
console.log(`a new pose: median ${median(pose.times).toFixed(0)} ms, slowest ${Math.max(...pose.times).toFixed(0)} ms of 12, of which the app's CPU (update and tessellation) median ${median(pose.cpu).toFixed(1)} ms; frames drawn per change: ${median(pose.frames)}`);
console.log(`the panels only: median ${median(panels.times).toFixed(0)} ms of 12, CPU median ${median(panels.cpu).toFixed(1)} ms; frames drawn per change: ${median(panels.frames)}`);

// Dragging in the 3D view: the mouse moves for about two seconds.
const view = { x: Math.round(W * 0.5), y: Math.round(H * 0.5) };
// Frames drawn: the app's count, or (a build without framesDrawn) the
// animation frames, which eframe paints one each while it is busy.
await page.evaluate(() => {
  window.__ticks = 0;
  const count = () => { window.__ticks++; requestAnimationFrame(count); };
  requestAnimationFrame(count);
  window.__frames = () => (window.neckload.framesDrawn ? window.neckload.framesDrawn() : window.__ticks);
});
await page.evaluate(() => {
  window.__gaps = [];
  let last = performance.now();
  const tick = () => { const now = performance.now(); window.__gaps.push(now - last); last = now; if (window.__ticking) requestAnimationFrame(tick); };
  window.__ticking = true;
  requestAnimationFrame(tick);
});
const f0 = await page.evaluate(() => window.__frames());
const t0 = Date.now();
await page.mouse.move(view.x, view.y);
await page.mouse.down();
for (let i = 0; i < 40; i++) {
  await page.mouse.move(view.x + 4 * (i + 1), view.y + (i % 2));
  await page.waitForTimeout(50);
}
await page.mouse.up();
const dragS = (Date.now() - t0) / 1000;
const drag = await page.evaluate(() => { window.__ticking = false; return { frames: window.__frames(), gaps: window.__gaps }; });
console.log(`dragging in the 3D view: ${((drag.frames - f0) / dragS).toFixed(1)} frames drawn per second over ${dragS.toFixed(1)} s; longest gap between animation frames ${Math.max(...drag.gaps).toFixed(0)} ms, median ${median(drag.gaps).toFixed(0)} ms`);

await page.evaluate(() => { location.hash = "#beta=0&plots=1&play=beta"; });
await page.waitForTimeout(1500);
const fps = await page.evaluate(async () => {
  const f0 = window.__frames();
  const t0 = performance.now();
  await new Promise((r) => setTimeout(r, 3000));
  return (window.__frames() - f0) / ((performance.now() - t0) / 1000);
});
console.log(`an animation of β with the plots open: ${fps.toFixed(1)} frames per second`);
await browser.close();
server.close();
