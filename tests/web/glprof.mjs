// Where a software rasteriser spends a frame: every WebGL call of the page
// timed with gl.finish() after it (slow, for a profile only, not a test).
// Usage: node glprof.mjs DIST [W H] [pose]
// (pose: each frame sets a new pose, so the 3D view is drawn again;
// otherwise only the panels change)
import { serveDist, launchChromium } from "./serve.mjs";
const dist = process.argv[2] || "dist";
const [W, H] = [Number(process.argv[3] || 1280), Number(process.argv[4] || 720)];
const pose = process.argv[5] === "pose";
const { server, base } = await serveDist(dist);
const browser = await launchChromium();
const page = await browser.newPage({ viewport: { width: W, height: H } });
await page.addInitScript(() => {
  const stats = (window.__glstats = { on: false, calls: {} });
  const orig = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function (type, attrs) {
    const gl = orig.call(this, type, attrs);
    if (!gl || type !== "webgl2" || gl.__wrapped) return gl;
    gl.__wrapped = true;
    window.__glattrs = JSON.stringify(gl.getContextAttributes());
    const proto = Object.getPrototypeOf(gl);
    const origRead = proto.readPixels;
    const wanted = ["drawElements", "drawArrays", "drawElementsInstanced", "drawArraysInstanced", "drawRangeElements", "clear", "clearBufferfv", "clearBufferfi", "blitFramebuffer", "texSubImage2D", "texImage2D", "bufferData", "bufferSubData", "invalidateFramebuffer", "useProgram", "bindFramebuffer", "flush", "clientWaitSync", "getError", "getParameter", "getSyncParameter", "getBufferSubData", "fenceSync", "deleteSync", "checkFramebufferStatus", "getQueryParameter", "getProgramParameter", "getShaderParameter", "framebufferTexture2D", "framebufferRenderbuffer", "viewport", "scissor", "bindTexture", "activeTexture", "uniform1i", "bindBufferRange", "bindVertexArray", "vertexAttribPointer", "enableVertexAttribArray", "colorMask", "depthMask", "enable", "disable", "blendFuncSeparate", "drawBuffers"];
    for (const name of wanted) {
      const f = proto[name];
      if (typeof f !== "function") continue;
      const px = new Uint8Array(16);
      // Chrome's WebGL finish() is a flush: a one-pixel readPixels is what
      // waits for the rasteriser.
      const sync = () => { try { origRead.call(gl, 0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px); } catch (e) {} };
      gl[name] = function (...args) {
        if (!stats.on) return f.apply(gl, args);
        sync();
        const t0 = performance.now();
        const r = f.apply(gl, args);
        sync();
        const dt = performance.now() - t0;
        let key = name;
        if (name.startsWith("draw")) key += ` n=${args[1] ?? ""}` + (args[1] <= 6 ? ` scissor ${Array.from(gl.getParameter(gl.SCISSOR_BOX)).join(",")} fb ${gl.getParameter(gl.DRAW_FRAMEBUFFER_BINDING) ? "off" : "canvas"}` : "");
        if (name === "blitFramebuffer") key += ` ${args.slice(0, 8).join(",")}`;
        if (name === "clear") key += ` ${args[0]}`;
        const s = (stats.calls[key] ||= { n: 0, ms: 0 });
        s.n++;
        s.ms += dt;
        return r;
      };
    }
    return gl;
  };
});
page.on("pageerror", (e) => console.log("pageerror", String(e)));
page.on("console", (m) => { if (m.type() === "error" || m.type() === "warning") console.log("console", m.text().slice(0, 300)); });
await page.goto(base + "#beta=0", { waitUntil: "load" });
await page.waitForFunction(() => document.body.dataset.neckloadReady === "1", null, { timeout: 20000 });
await page.waitForTimeout(1500);
const out = await page.evaluate(async (pose) => {
  const change = (i) => (pose ? window.neckload.setPose(5 + i, 0, 0) : window.neckload.showPlots(false));
  const next = () => new Promise((r) => requestAnimationFrame(() => r()));
  const frames = 6;
  const t0 = performance.now();
  for (let i = 0; i < frames; i++) { change(i); await next(); await next(); }
  const plain = (performance.now() - t0) / frames;
  window.__glstats.on = true;
  const t1 = performance.now();
  for (let i = 0; i < frames; i++) { change(i + frames); await next(); await next(); }
  const profiled = (performance.now() - t1) / frames;
  window.__glstats.on = false;
  const rows = Object.entries(window.__glstats.calls).map(([k, v]) => [k, v.n / frames, v.ms / frames]).sort((a, b) => b[2] - a[2]);
  return { plain, profiled, cpu: window.neckload.lastFrameCpuMs(), attrs: window.__glattrs, rows: rows.slice(0, 25) };
}, pose);
console.log(`${W}×${H}: ${pose ? "a new pose" : "a repaint"} ${out.plain.toFixed(0)} ms plain, ${out.profiled.toFixed(0)} ms profiled, last frame's CPU ${out.cpu.toFixed(1)} ms; context ${out.attrs}`);
for (const [k, n, ms] of out.rows) console.log(`${ms.toFixed(2).padStart(8)} ms  ${n.toFixed(1).padStart(6)}×  ${k}`);
await browser.close();
server.close();
