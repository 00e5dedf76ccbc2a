import { chromium } from "playwright-core";
const [W, H] = [Number(process.argv[2] || 1280), Number(process.argv[3] || 720)];
const browser = await chromium.launch({ executablePath: "/usr/bin/chromium", headless: true,
  args: ["--headless", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"] });
const page = await browser.newPage({ viewport: { width: W, height: H } });
await page.goto("file:///tmp/plain/index.html");
await page.waitForFunction(() => window.ready);
const r = await page.evaluate(async () => {
  const next = () => new Promise((r) => requestAnimationFrame(() => r()));
  const t = [];
  for (let k = 0; k < 12; k++) { const t0 = performance.now(); window.frame(k); await next(); await next(); t.push(performance.now() - t0); }
  t.sort((a, b) => a - b);
  const idle = [];
  for (let k = 0; k < 12; k++) { const t0 = performance.now(); await next(); await next(); idle.push(performance.now() - t0); }
  idle.sort((a, b) => a - b);
  return { changed: t[6], idle: idle[6] };
});
console.log(`${W}×${H} plain WebGL clear: two frames ${r.changed.toFixed(0)} ms with a change, ${r.idle.toFixed(0)} ms idle`);
await browser.close();
