// The browser test: serves dist/ on 127.0.0.1, loads it in headless Chromium
// (Debian's /usr/bin/chromium, driven by playwright-core), and checks that
//  - the first frame comes, the canvas is not blank;
//  - a #beta=… link sets the pose and changes the picture;
//  - window.neckload.solution() equals the native `neckload solve --json`;
//  - window.neckload.setPose() works, a bad hash is ignored with a notice;
//  - #model=hyoid12 shows HYOID 1.2, whose solution equals the native one;
//  - #model=ninebody shows the nine-body chain, its static torques the native ones;
//  - #model=hyoid12&scenario=rear8&t=0.12 opens motion mode, and
//    window.neckload.simulate("rear8") equals `neckload simulate --json`;
//  - #lesson=…&step=… opens a lesson, and answering through the JS API reveals;
//  - compare mode from a link, a dropped lesson file's error, #zoom=1.5,
//    the phone layout, and two-finger pan and pinch;
//  - a browser without WebGL gets a readable message, not a blank page.
// Usage: node browser-test.mjs [DIST_DIR] [NECKLOAD_BIN]
// Timings (first frame, frame times) are printed as "time" lines and never
// fail the test: this machine is shared and noisy, and a software rasteriser
// is slow. Only a generous smoke bound (a first frame within 30 s) is checked.
// Prints "N passed, N failed" last; exits 1 on any failure.

import { spawn, execFileSync } from "node:child_process";
import { readFileSync, readdirSync } from "node:fs";
import { join } from "node:path";
import { gzipSync } from "node:zlib";
import { serveDist, launchChromium } from "./serve.mjs";

const dist = process.argv[2] || "dist";
const bin = process.argv[3] || "target/debug/neckload";
const FIRST_FRAME_SMOKE_MS = 30000;
const report = (what, detail) => console.log(`time ${what} — ${detail}`);

let passed = 0;
let failed = 0;
const check = (ok, what, detail = "") => {
  if (ok) {
    passed++;
    console.log(`ok   ${what}${detail ? " — " + detail : ""}`);
  } else {
    failed++;
    console.log(`FAIL ${what}${detail ? " — " + detail : ""}`);
  }
};

const { server, base } = await serveDist(dist);

const wasm = readdirSync(dist).find((f) => f.endsWith(".wasm"));
const wasmBytes = readFileSync(join(dist, wasm));
const wasmMb = wasmBytes.length / 1e6;
const gzMb = gzipSync(wasmBytes, { level: 9 }).length / 1e6;
check(wasmMb < 6.0, "wasm under 6 MB", `${wasmMb.toFixed(2)} MB`);
// The ceiling moved from 2.5 MB for the lessons' second language (stop 34;
// docs/ci.md §Web build size).
check(gzMb < 2.55, "wasm under 2.55 MB gzipped", `${gzMb.toFixed(3)} MB`);

const launch = launchChromium;

// Pixels of a screenshot that differ from its top-left pixel, decoded in the page.
async function analyse(page, png) {
  return page.evaluate(async (b64) => {
    const img = new Image();
    img.src = "data:image/png;base64," + b64;
    await img.decode();
    const c = document.createElement("canvas");
    c.width = img.width;
    c.height = img.height;
    const g = c.getContext("2d");
    g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    let drawn = 0;
    const colours = new Set();
    for (let i = 0; i < d.length; i += 4) {
      if (Math.abs(d[i] - d[0]) + Math.abs(d[i + 1] - d[1]) + Math.abs(d[i + 2] - d[2]) > 24) drawn++;
      if (i % 64 === 0) colours.add((d[i] >> 4) * 256 + (d[i + 1] >> 4) * 16 + (d[i + 2] >> 4));
    }
    return { drawn, total: d.length / 4, colours: colours.size, data: Array.from(d.filter((_, i) => i % 97 === 0)) };
  }, png.toString("base64"));
}

function differ(a, b) {
  let n = 0;
  for (let i = 0; i < Math.min(a.data.length, b.data.length); i++) if (Math.abs(a.data[i] - b.data[i]) > 16) n++;
  return n / a.data.length;
}

// Compares two JSON values: equal structure, numbers to a relative `rel`
// (1e-9 unless given).
function sameJson(a, b, path = "$", rel = 1e-9) {
  if (typeof a === "number" && typeof b === "number") {
    const tol = rel * Math.max(1, Math.abs(a), Math.abs(b));
    return Math.abs(a - b) <= tol ? null : `${path}: ${a} vs ${b}`;
  }
  if (Array.isArray(a) !== Array.isArray(b) || typeof a !== typeof b) return `${path}: type`;
  if (a === null || b === null || typeof a !== "object") return a === b ? null : `${path}: ${a} vs ${b}`;
  const ka = Object.keys(a).sort();
  const kb = Object.keys(b).sort();
  if (ka.join() !== kb.join()) return `${path}: keys ${ka} vs ${kb}`;
  for (const k of ka) {
    const r = sameJson(a[k], b[k], `${path}.${k}`, rel);
    if (r) return r;
  }
  return null;
}

// Compares two JSON documents of series: equal structure, each number to
// `rel` of the largest magnitude in the series (array) it belongs to — a
// force component near zero is held to its series' scale, not its own.
function sameSeries(a, b, rel, path = "$", scale = 1) {
  if (typeof a === "number" && typeof b === "number") {
    return Math.abs(a - b) <= rel * Math.max(scale, Math.abs(a), Math.abs(b)) ? null : `${path}: ${a} vs ${b} (scale ${scale.toPrecision(3)})`;
  }
  if (Array.isArray(a) !== Array.isArray(b) || typeof a !== typeof b) return `${path}: type`;
  if (a === null || b === null || typeof a !== "object") return a === b ? null : `${path}: ${a} vs ${b}`;
  const ka = Object.keys(a).sort();
  const kb = Object.keys(b).sort();
  if (ka.join() !== kb.join()) return `${path}: keys ${ka} vs ${kb}`;
  const inner = Array.isArray(a) ? Math.max(scale, maxAbs(a)) : scale;
  for (const k of ka) {
    const r = sameSeries(a[k], b[k], rel, `${path}.${k}`, inner);
    if (r) return r;
  }
  return null;
}

function maxAbs(v) {
  if (typeof v === "number") return Math.abs(v);
  if (v === null || typeof v !== "object") return 0;
  return Object.values(v).reduce((m, x) => Math.max(m, maxAbs(x)), 0);
}

// The largest difference of two JSON values' numbers, relative to
// max(1, |a|, |b|).
function worstRel(a, b) {
  if (typeof a === "number" && typeof b === "number") return Math.abs(a - b) / Math.max(1, Math.abs(a), Math.abs(b));
  if (a === null || b === null || typeof a !== "object" || typeof b !== "object") return 0;
  return Object.keys(a).reduce((w, k) => Math.max(w, k in b ? worstRel(a[k], b[k]) : 0), 0);
}

const browser = await launch();
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  const errors = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  const t0 = Date.now();
  await page.goto(base, { waitUntil: "load" });
  await page.waitForFunction(() => document.body.dataset.neckloadReady === "1", null, { timeout: 60000 });
  const firstFrameMs = await page.evaluate(() => window.neckloadFirstFrameMs || performance.now());
  const wall = Date.now() - t0;
  report("first frame, cold (a new browser, nothing cached)", `${firstFrameMs.toFixed(0)} ms after navigation start (${wall} ms wall)`);
  check(firstFrameMs < FIRST_FRAME_SMOKE_MS, "a first frame within 30 s of page load (smoke bound; the time is reported above)");
  check((await page.$("#loading")) === null, "the loading text is gone after the first frame");
  await page.waitForTimeout(500);
  const a = await analyse(page, await page.screenshot());
  check(a.drawn > a.total * 0.3 && a.colours > 50, "the canvas is not blank", `${a.drawn} of ${a.total} pixels drawn, ${a.colours} colours`);
  check(await page.evaluate(() => location.hash.startsWith("#beta=0&alpha=0&gamma=0")), "the hash follows the pose", await page.evaluate(() => location.hash));

  // A link with a pose.
  await page.evaluate(() => { location.hash = "#beta=30&alpha=0&gamma=10"; });
  await page.waitForFunction(() => window.neckload && window.neckload.solution() && window.neckload.solution().pose.beta_deg === 30, null, { timeout: 10000 });
  await page.waitForTimeout(500);
  const b = await analyse(page, await page.screenshot());
  const d = differ(a, b);
  check(d > 0.02, "opening #beta=30 changes the picture", `${(d * 100).toFixed(1)} % of sampled pixels changed`);

  // The JS API against the native command line.
  const web = await page.evaluate(() => window.neckload.solution());
  const native = JSON.parse(execFileSync(bin, ["solve", "--beta", "30", "--alpha", "0", "--gamma", "10", "--json"]).toString());
  const diff = sameJson(web, native);
  check(diff === null, "window.neckload.solution() equals `neckload solve --json`", diff || "identical to 1e-9");

  // Frame times: a new pose each frame, timed from the call to the second
  // animation frame after it (the frame that shows it has been painted).
  const frames = await page.evaluate(async () => {
    const next = () => new Promise((r) => requestAnimationFrame(() => r()));
    const times = [];
    const cpu = [];
    for (let i = 0; i < 12; i++) {
      const t = performance.now();
      window.neckload.setPose(5 + i, 0, 0);
      await next();
      await next();
      times.push(performance.now() - t);
      cpu.push(window.neckload.lastFrameCpuMs());
    }
    cpu.sort((x, y) => x - y);
    times.sort((x, y) => x - y);
    // The same without a new pose: a repaint of the panels only (the 3D
    // view is not re-rendered when nothing in it changed).
    const panel = [];
    for (let i = 0; i < 12; i++) {
      const t = performance.now();
      window.neckload.showPlots(false);
      await next();
      await next();
      panel.push(performance.now() - t);
    }
    panel.sort((x, y) => x - y);
    // How many frames one change from the JS API draws, once all is still.
    const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
    const drawn = [];
    for (let i = 0; i < 5; i++) {
      await sleep(300);
      const f0 = window.neckload.framesDrawn();
      window.neckload.setPose(20 + i, 0, 0);
      await sleep(400);
      drawn.push(window.neckload.framesDrawn() - f0);
    }
    drawn.sort((x, y) => x - y);
    return { median: times[6], max: times[11], panelMedian: panel[6], cpuMedian: cpu[6], drawn, renderer: window.neckload.adapterInfo() };
  });
  report("a frame with a new pose at 1280×720", `median ${frames.median.toFixed(0)} ms, slowest ${frames.max.toFixed(0)} ms of 12, of which CPU (update + tessellation) median ${frames.cpuMedian.toFixed(1)} ms (${frames.renderer})`);
  report("a repaint without a new pose (panels only) at 1280×720", `median ${frames.panelMedian.toFixed(0)} ms of 12`);
  check(frames.drawn[2] === 1, "a new pose from the JS API draws one frame, not egui's two", `frames drawn per change: ${frames.drawn.join(", ")}`);

  const set = await page.evaluate(() => window.neckload.setPose(-40, 5, -20));
  await page.waitForTimeout(300);
  const pose = await page.evaluate(() => window.neckload.solution().pose);
  check(set === true && pose.beta_deg === -40 && pose.alpha_deg === 5 && pose.gamma_deg === -20, "window.neckload.setPose sets the pose", JSON.stringify(pose));
  await page.waitForFunction(() => location.hash.startsWith("#beta=-40&alpha=5&gamma=-20"), null, { timeout: 5000 }).then(
    () => check(true, "setPose updates the hash"),
    async () => check(false, "setPose updates the hash", await page.evaluate(() => location.hash)),
  );

  // A bad link: ignored, the app keeps running.
  await page.evaluate(() => { location.hash = "#beta=abc&alpha=999"; });
  await page.waitForTimeout(500);
  const after = await page.evaluate(() => window.neckload.solution());
  check(after.status === "ok" && after.pose.beta_deg === -40 && errors.length === 0, "a bad hash is ignored without a crash", errors.join("; "));

  // Screenshot button: a PNG download.
  const dl = page.waitForEvent("download", { timeout: 10000 }).catch(() => null);
  // The button's place in the top bar at 1280×720 (as in
  // tests/snapshots/ui_neutral.png: after "plots", "sensitivity", "strength").
  await page.mouse.click(741, 13);
  const download = await dl;
  check(download !== null && /^neckload-b.*\.png$/.test(download.suggestedFilename()), "the screenshot button downloads a PNG", download ? download.suggestedFilename() : "no download");

  // Every export button downloads its file (the same code as the buttons).
  // The plot panel's PNG is a screenshot of the window, taken on a later
  // frame; on a loaded machine with a software renderer it once came after
  // the wait. One retry, said in the output, keeps a slow frame from failing
  // the run while a missing export still does.
  const take = async (what, action, pattern, inspect, tries = 1) => {
    let started = false;
    let dl = null;
    let attempt = 0;
    while (dl === null && attempt < tries) {
      attempt++;
      const wait = page.waitForEvent("download", { timeout: 20000 }).catch(() => null);
      started = await page.evaluate(action);
      dl = await wait;
      if (!started) break;
    }
    if (!started || dl === null) {
      check(false, what, started ? "no download" : "the app refused");
      return;
    }
    if (attempt > 1) what += ` (on try ${attempt})`;
    const name = dl.suggestedFilename();
    const body = readFileSync(await dl.path());
    const detail = inspect(body);
    check(pattern.test(name) && detail !== null, what, `${name}, ${body.length} bytes${detail ? ", " + detail : ""}`);
  };
  await take("the JSON button downloads the solution", () => window.neckload.exportJson(), /^neckload-b-40-a5-g-20\.json$/, (b) => {
    const v = JSON.parse(b.toString());
    return v.schema === 2 && v.pose.beta_deg === -40 && v.capacity.length === 14 ? `criterion ${v.criterion}` : null;
  });
  await page.evaluate(() => window.neckload.showPlots(true));
  await page.waitForTimeout(1500);
  const p = await analyse(page, await page.screenshot());
  check(differ(b, p) > 0.05, "the plot panel opens with Figs. 7, 8, 10", `${(differ(b, p) * 100).toFixed(1)} % of sampled pixels changed`);
  await take("a plot's CSV button downloads its sweep", () => window.neckload.exportCsv(0), /^neckload-.*-sweep-beta\.csv$/, (b) => {
    const lines = b.toString().trim().split("\n");
    return lines[0].startsWith("beta_deg,") && lines.length === 136 ? `${lines.length - 1} poses` : null;
  });
  await take("the plot panel's PNG button downloads it", () => window.neckload.exportPlotPng(), /^neckload-.*-plots\.png$/, (b) =>
    b.subarray(1, 4).toString() === "PNG" && b.length > 5000 ? "a PNG image" : null, 2);

  // The sensitivity study in the browser: chunked between frames.
  await page.evaluate(() => window.neckload.showPlots(false));
  const started = await page.evaluate(() => window.neckload.runSensitivity(10000));
  const seen = new Set();
  let status = null;
  for (let i = 0; i < 600; i++) {
    status = await page.evaluate(() => window.neckload.sensitivityStatus());
    if (status) seen.add(status.samples);
    if (status && status.done) break;
    await page.waitForTimeout(200);
  }
  check(started && status && status.done && status.samples === 10000 && seen.size > 2,
    "10 000 sensitivity samples run in the browser with progress",
    status ? `${status.samples} samples in ${status.elapsed_s?.toFixed(2)} s, progress seen at ${seen.size} steps` : "no status");
  const compute = await page.evaluate(() => window.neckload.sensitivityComputeSeconds(10000));
  check(Number.isFinite(compute) && compute > 0, "10 000 sensitivity samples computed in the browser without drawing", `${compute.toFixed(2)} s`);
  // A link with the model settings: criterion, lines of action, plots open.
  await page.evaluate(() => {
    location.hash = "#beta=10.3&alpha=0&gamma=0&gz=2.3&helmet=1.2&helmet_at=130,0,170&criterion=min-stress2&paths=paper&stress=46&segments=1&plots=1";
  });
  const linked = await page.waitForFunction(() => {
    const s = window.neckload.solution();
    const h = s && s.loads.helmet;
    return s && s.criterion === "min-stress2" && s.paths === "paper" && s.pose.beta_deg === 10.3 && s.loads.acceleration_g[2] === 2.3
      && s.muscle_stress_n_per_cm2 === 46 && s.loads.segment_weights === true
      && h && h.mass_kg === 1.2 && h.com_head_mm[0] === 130 && h.com_head_mm[2] === 170 ? s : null;
  }, null, { timeout: 10000 }).then((h) => h.jsonValue(), () => null);
  await page.waitForTimeout(500);
  const kept = await page.evaluate(() => location.hash);
  check(linked !== null && ["beta=10.3&", "gz=2.3&", "criterion=min-stress2", "paths=paper", "plots=1", "stress=46", "segments=1", "helmet_at=130,0,170"].every((k) => kept.includes(k)),
    "a link sets the pose and +Gz between the sliders' steps, the criterion, the lines of action, the stress, the segment weights and the helmet's centre of mass, and opens the plots", kept);
  // HYOID 1.2: a link shows it; its solution is the native command line's.
  await page.evaluate(() => { location.hash = "#model=hyoid12&beta=20&gamma=10"; });
  const hyoid = await page.waitForFunction(() => {
    const s = window.neckload.model() === "hyoid12" && window.neckload.solution();
    return s && s.kind === "chain" && s.muscles.length === 72 ? s : null;
  }, null, { timeout: 20000 }).then((h) => h.jsonValue(), () => null);
  const hyoidNative = JSON.parse(execFileSync(bin, ["--model-name", "hyoid12", "solve", "--beta", "20", "--gamma", "10", "--json"]).toString());
  const hdiff = hyoid ? sameJson(hyoid, hyoidNative) : "no HYOID solution";
  check(hdiff === null, "#model=hyoid12 shows HYOID 1.2, and its window.neckload.solution() equals `neckload --model-name hyoid12 solve --json`", hdiff || "identical to 1e-9");
  await page.waitForTimeout(800);
  const hy = await analyse(page, await page.screenshot());
  check(differ(p, hy) > 0.05, "the HYOID view differs from the paper's model's", `${(differ(p, hy) * 100).toFixed(1)} % of sampled pixels changed`);
  if (process.env.NECKLOAD_SHOTS) {
    await page.screenshot({ path: join(process.env.NECKLOAD_SHOTS, "hyoid-1280x720.png") });
  }
  // Seed 001's nine-body chain: a link shows it; its static torques and
  // joint loads are the native command line's.
  await page.evaluate(() => { location.hash = "#model=ninebody&beta=-10"; });
  const nine = await page.waitForFunction(() => {
    const s = window.neckload.model() === "ninebody" && window.neckload.solution();
    return s && s.kind === "chain" && s.static_torque_nm && s.static_torque_nm.c7t1 !== undefined ? s : null;
  }, null, { timeout: 20000 }).then((h) => h.jsonValue(), () => null);
  const nineNative = JSON.parse(execFileSync(bin, ["--model-name", "ninebody", "solve", "--beta", "-10", "--json"]).toString());
  const ndiff = nine ? sameJson(nine, nineNative) : "no nine-body solution";
  check(ndiff === null, "#model=ninebody shows seed 001's nine-body chain, and its solution (static torques, joint loads) equals `neckload --model-name ninebody solve --json`", ndiff || `identical to 1e-9; C7–T1 needs ${nine.static_torque_nm.c7t1.toFixed(2)} N·m`);
  if (process.env.NECKLOAD_SHOTS) {
    await page.waitForTimeout(800);
    await page.screenshot({ path: join(process.env.NECKLOAD_SHOTS, "ninebody-1280x720.png") });
  }
  await page.evaluate(() => { location.hash = "#model=hyoid12&beta=20&gamma=10"; });
  await page.waitForFunction(() => window.neckload.model() === "hyoid12", null, { timeout: 20000 });
  // HYOID's solve time in the browser: setPose solves at once.
  const hyoidSolve = await page.evaluate(() => {
    const t0 = performance.now();
    for (let i = 0; i < 100; i++) window.neckload.setPose(-30 + 0.5 * i, 5, 10);
    return (performance.now() - t0) / 100;
  });
  report("one HYOID pose solved in the browser (72 paths, the QP, the reactions)", `${(hyoidSolve * 1000).toFixed(0)} µs per pose, mean of 100`);
  const coord = await page.evaluate(() => window.neckload.setCoordinate("pitch1", 10));
  const after1 = await page.evaluate(() => window.neckload.solution());
  check(coord === true && Math.abs(after1.coordinates_deg.pitch1 - 10) < 1e-9 && (await page.evaluate(() => location.hash)).includes("pitch1=10"),
    "window.neckload.setCoordinate sets one HYOID coordinate, and the link carries it", await page.evaluate(() => location.hash));
  await page.evaluate(() => window.neckload.showPlots(true));
  const tCsv = Date.now();
  await take("HYOID's plot CSV button downloads its sweep", () => window.neckload.exportCsv(0), /^neckload-hyoid12-sweep-beta\.csv$/, (b) => {
    const lines = b.toString().trim().split("\n");
    return lines[0].startsWith("beta_deg,") && lines[0].includes("C7-T1_shear_ap_n,C7-T1_shear_lateral_n") && lines.length === 62 && lines[0].split(",").length === 3 + 6 + 1 + 72 + 9 * 4 ? `${lines.length - 1} poses` : null;
  });
  report("HYOID's 61-pose sweep CSV in the browser", `${Date.now() - tCsv} ms from the call to the download`);
  await take("HYOID's JSON button downloads its solution", () => window.neckload.exportJson(), /^neckload-hyoid12-coordinates\.json$/, (b) => {
    const v = JSON.parse(b.toString());
    return v.kind === "chain" && v.muscles.length === 72 ? `${v.joints.length} joints` : null;
  });
  // Motion: a link opens a rear impact paused at 120 ms; the JS API's
  // series are the command line's; without t= it plays.
  await page.evaluate(() => { location.hash = "#model=hyoid12&scenario=rear8&t=0.12"; });
  const paused = await page.waitForFunction(() => {
    const m = window.neckload.motionState();
    return m && m.open && m.scenario === "rear8" && m.t_s === 0.12 && !m.playing && m.duration_s > 0 ? m : null;
  }, null, { timeout: 20000 }).then((h) => h.jsonValue(), () => null);
  await page.waitForTimeout(800);
  const crash = await analyse(page, await page.screenshot());
  check(paused !== null && differ(hy, crash) > 0.05, "#model=hyoid12&scenario=rear8&t=0.12 opens motion mode paused at 120 ms, the neck moved",
    paused ? `${(differ(hy, crash) * 100).toFixed(1)} % of sampled pixels changed from the static view` : "no motion state");
  if (process.env.NECKLOAD_SHOTS) {
    await page.screenshot({ path: join(process.env.NECKLOAD_SHOTS, "hyoid-rear8-1280x720.png") });
  }
  const sim = await page.evaluate(() => {
    const t0 = performance.now();
    const s = window.neckload.simulate("rear8");
    return { s, ms: performance.now() - t0 };
  });
  const simNative = JSON.parse(execFileSync(bin, ["--model-name", "hyoid12", "simulate", "--scenario", "rear8", "--json"]).toString());
  // The browser's trigonometry is not the native library's: a last-digit
  // difference, grown by the adaptive steps through the range limit's stop,
  // is what may differ — as much as the same native run read at another
  // output step differs from itself (5e-4°, 0.02 N of the head's force).
  const evals = [sim.s && sim.s.integrator.evaluations, simNative.integrator.evaluations];
  if (sim.s) delete sim.s.integrator;
  delete simNative.integrator;
  const sdiff = sim.s ? sameSeries(sim.s, simNative, 1e-3) : "no series";
  const worst = sim.s ? worstRel(sim.s, simNative) : NaN;
  check(sdiff === null, "window.neckload.simulate(\"rear8\") returns `neckload --model-name hyoid12 simulate --scenario rear8 --json` (each series to 1e-3 of its largest value)",
    sdiff || `worst relative difference ${worst.toExponential(1)}; ${evals[0]} evaluations in the browser, ${evals[1]} native; NIC max ${sim.s.nic.max.toFixed(2)} m²/s², Nkm max ${sim.s.nkm.max.toFixed(2)}, ${sim.s.time_s.length} times`);
  report("a 300 ms rear impact simulated in the browser (HYOID, Dormand–Prince, with the loads at every millisecond)", `${sim.ms.toFixed(0)} ms`);
  const badSim = await page.evaluate(() => [window.neckload.simulate("rear99"), window.neckload.notice()]);
  check(badSim[0] === null && badSim[1].includes("rear8"), "simulate with an unknown scenario returns null and the notice names them", badSim[1]);
  await page.evaluate(() => { location.hash = "#model=hyoid12&scenario=rear4&speed=1"; });
  const played = await page.waitForFunction(() => {
    const m = window.neckload.motionState();
    return m && m.scenario === "rear4" && m.t_s > 0.05 ? m : null;
  }, null, { timeout: 20000 }).then((h) => h.jsonValue(), () => null);
  check(played !== null, "a link without t= plays the motion", played ? `t = ${(played.t_s * 1000).toFixed(0)} ms, playing ${played.playing}` : "the instant did not move");
  await page.evaluate(() => window.neckload.showMotion(null));
  // A lesson from a link; answering through the JS API reveals.
  await page.evaluate(() => { location.hash = "#lesson=phone&step=2"; });
  const lesson = await page.waitForFunction(() => {
    const s = window.neckload.lessonState();
    return s && s.lesson === "phone" && s.step === 2 ? s : null;
  }, null, { timeout: 10000 }).then((h) => h.jsonValue(), () => null);
  const answered = await page.evaluate(() => window.neckload.answer("higher"));
  const revealed = await page.evaluate(() => window.neckload.lessonState());
  check(lesson !== null && answered && revealed.revealed === true && revealed.model_answer === "higher" && revealed.correct === true
    && (await page.evaluate(() => location.hash)) === "#lesson=phone&step=2",
    "#lesson=phone&step=2 opens the lesson at its step, and answering through the JS API reveals the model's answer", JSON.stringify(revealed).slice(0, 160));
  if (process.env.NECKLOAD_SHOTS) {
    await page.waitForTimeout(1000);
    await page.screenshot({ path: join(process.env.NECKLOAD_SHOTS, "lesson-1280x720.png") });
  }
  // Compare mode from a link: B (β 40°) against A (neutral), the numbers
  // of the native command line for both.
  await page.evaluate(() => { location.hash = "#beta=40&compare=beta:0"; });
  const cmp = await page.waitForFunction(() => {
    const s = window.neckload.compareState();
    return s && s.forces && window.neckload.solution().pose.beta_deg === 40 ? s : null;
  }, null, { timeout: 10000 }).then((h) => h.jsonValue(), () => null);
  const nativeFr = (beta) => JSON.parse(execFileSync(bin, ["solve", "--beta", String(beta), "--json"]).toString()).forces.find((f) => f.name === "FR").value_n;
  const [frA, frB] = [nativeFr(0), nativeFr(40)];
  const cfr = cmp && cmp.forces.find((f) => f.name === "FR");
  check(cfr && Math.abs(cfr.a_n - frA) < 1e-9 && Math.abs(cfr.b_n - frB) < 1e-9 && Math.abs(cfr.ratio - frB / frA) < 1e-9 && cmp.a === "beta:0,alpha:0,gamma:0"
    && (await page.evaluate(() => location.hash)).includes("&compare=beta:0,alpha:0,gamma:0"),
    "#…&compare=beta:0 pins A: FR of B against A and B/A equal the native solves, and the link keeps A",
    cfr ? `FR ${cfr.b_n.toFixed(1)} N against ${cfr.a_n.toFixed(1)} N, ×${cfr.ratio.toFixed(2)}; ${cmp.differences}` : "no compare state");
  await page.waitForTimeout(800);
  if (process.env.NECKLOAD_SHOTS) {
    await page.screenshot({ path: join(process.env.NECKLOAD_SHOTS, "compare-1280x720.png") });
  }
  const unpinned = await page.evaluate(() => window.neckload.unpin() && window.neckload.compareState() === null);
  const repinned = await page.evaluate(() => window.neckload.pinA() && window.neckload.compareState().differences.startsWith("A and B are the same"));
  check(unpinned && repinned, "window.neckload.unpin() ends compare mode and pinA() pins what is set");

  // A teacher's lesson file with an error, dropped on the page: its
  // FILE:LINE:COL in the notice, and the lesson shown stays.
  await page.evaluate(() => { location.hash = "#lesson=neutral&step=1"; });
  await page.waitForFunction(() => window.neckload.lessonState()?.lesson === "neutral", null, { timeout: 10000 }).catch(() => null);
  await page.evaluate(() => {
    const dt = new DataTransfer();
    dt.items.add(new File(['schema = 1\nid = "mine"\ntitle = "Mine"\ngoal = "g"\n[[step]]\ntext = "t"\nhighlight = ["FTRX"]\n'], "mine.toml", { type: "text/plain" }));
    const canvas = document.getElementById("neckload_canvas");
    for (const type of ["dragenter", "dragover", "drop"]) {
      canvas.dispatchEvent(new DragEvent(type, { dataTransfer: dt, bubbles: true, cancelable: true }));
    }
  });
  const dropNotice = await page.waitForFunction(() => {
    const n = window.neckload.notice();
    return n.includes("mine.toml") ? n : null;
  }, null, { timeout: 10000 }).then((h) => h.jsonValue(), () => page.evaluate(() => window.neckload.notice()));
  const still = await page.evaluate(() => window.neckload.lessonState()?.lesson);
  check(/mine\.toml:7:\d+: .*FTRX/.test(dropNotice) && still === "neutral",
    "a dropped lesson file with an unknown force is named at its line and column, and the lesson shown stays", dropNotice.slice(0, 140));

  // #zoom=1.5 scales the whole UI.
  await page.evaluate(() => { location.hash = "#beta=0"; });
  await page.waitForTimeout(800);
  const unzoomed = await analyse(page, await page.screenshot());
  await page.evaluate(() => { location.hash = "#beta=0&zoom=1.5"; });
  await page.waitForFunction(() => Math.abs(window.neckload.zoom() - 1.5) < 1e-3, null, { timeout: 10000 }).catch(() => null);
  await page.waitForTimeout(1000);
  const zoomed = await analyse(page, await page.screenshot());
  const z = await page.evaluate(() => window.neckload.zoom());
  check(Math.abs(z - 1.5) < 1e-3 && differ(unzoomed, zoomed) > 0.05, "#zoom=1.5 scales the UI", `zoom ${z}, ${(differ(unzoomed, zoomed) * 100).toFixed(1)} % of sampled pixels changed`);
  if (process.env.NECKLOAD_SHOTS) {
    await page.screenshot({ path: join(process.env.NECKLOAD_SHOTS, "zoom-1280x720.png") });
  }
  await page.evaluate(() => { location.hash = "#beta=0&zoom=1"; });
  await page.waitForTimeout(500);

  // An animation with the plots open: frames drawn per second (reported).
  await page.evaluate(() => { location.hash = "#beta=0&plots=1&play=beta&zoom=1.25"; });
  await page.waitForTimeout(1500);
  const fps = await page.evaluate(async () => {
    const t0 = performance.now();
    let n = 0;
    let lo = Infinity;
    let hi = -Infinity;
    while (performance.now() - t0 < 3000) {
      await new Promise((r) => requestAnimationFrame(() => r()));
      const b = window.neckload.solution().pose.beta_deg;
      lo = Math.min(lo, b);
      hi = Math.max(hi, b);
      n++;
    }
    return { n, s: (performance.now() - t0) / 1000, lo, hi };
  });
  report("an animation of β with the plots open at 1280×720", `${(fps.n / fps.s).toFixed(1)} frames per second (${fps.n} in ${fps.s.toFixed(1)} s)`);
  // β is read every frame: where the sweep is at one instant depends on the
  // frame rate (a slow machine can catch it passing 0°), its span does not.
  check(fps.hi - fps.lo > 5, "#play=beta animates the pose", `β swept ${fps.lo.toFixed(1)}° to ${fps.hi.toFixed(1)}° in ${fps.s.toFixed(1)} s`);
  if (process.env.NECKLOAD_SHOTS) {
    await page.screenshot({ path: join(process.env.NECKLOAD_SHOTS, "play-zoom-1280x720.png") });
  }
  await page.setViewportSize({ width: 390, height: 844 });
  await page.waitForTimeout(1500);
  if (process.env.NECKLOAD_SHOTS) {
    await page.screenshot({ path: join(process.env.NECKLOAD_SHOTS, "lesson-390x844.png") });
  }
  const wide = await page.evaluate(() => document.documentElement.scrollWidth);
  check(wide <= 390, "a 390×844 phone viewport has no horizontal scroll", `scroll width ${wide} px`);
  // The 3D view is visible there: bone-coloured pixels in the upper half.
  const bone = await page.evaluate(async (b64) => {
    const img = new Image();
    img.src = "data:image/png;base64," + b64;
    await img.decode();
    const c = document.createElement("canvas");
    [c.width, c.height] = [img.width, img.height];
    const g = c.getContext("2d");
    g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height / 2).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] > 140 && d[i + 1] > 120 && d[i + 2] > 80 && d[i] > d[i + 2] + 20) n++;
    return n / (d.length / 4);
  }, (await page.screenshot()).toString("base64"));
  // (About 5 % when it shows; a hidden or sliver view gives none.)
  check(bone > 0.02, "on a 390×844 phone the 3D view shows the body in the upper half", `${(bone * 100).toFixed(1)} % of its pixels bone-coloured`);
  await page.setViewportSize({ width: 1280, height: 720 });
  await page.evaluate(() => { location.hash = "#beta=5"; });
  const back = await page.waitForFunction(() => window.neckload.model() === "snijders1991" && window.neckload.solution().pose.beta_deg === 5, null, { timeout: 10000 }).then(() => true, () => false);
  check(back, "a link without model= shows the paper's model again");
  // Every exported function with every kind of value a caller might pass:
  // a wrong type is a TypeError naming the parameter, never a wasm trap
  // (RuntimeError), another error, or a solution gone missing.
  const battery = await page.evaluate(async () => {
    const big = "x".repeat(200 * 1024);
    const values = [0, 1.5, -1, NaN, Infinity, "x", "", null, undefined, {}, [], [1, 2], true, big];
    // Arity, and a valid argument list to pair junk with from the second on.
    const api = {
      setPose: [10, 0, 0], solution: [], solutionJson: [], showPlots: [false], setModel: ["snijders1991"],
      startLesson: ["pilot", 1], answer: ["higher"], lessonState: [], pinA: [], unpin: [], compareState: [],
      zoom: [], camera: [], notice: [], model: [], setCoordinate: ["pitch1", 5], exportJson: [], exportCsv: [0],
      exportPlotPng: [], runSensitivity: [10], sensitivityComputeSeconds: [1], sensitivityStatus: [],
      lastFrameCpuMs: [], adapterInfo: [], framesDrawn: [], ready: [],
      simulate: ["rear4"], showMotion: ["rear4"], motionState: [],
    };
    const out = { calls: 0, typeErrors: 0, traps: [], others: [], missing: [], unnamed: [] };
    const names = Object.getOwnPropertyNames(Object.getPrototypeOf(window.neckload)).filter((n) => n !== "constructor" && n !== "free" && !n.startsWith("__") && typeof window.neckload[n] === "function");
    out.missing = names.filter((n) => !(n in api));
    for (const [name, valid] of Object.entries(api)) {
      const lists = valid.length === 0 ? values.map((v) => [v]) : values.flatMap((v) => [valid.map(() => v), ...valid.slice(1).map((_, k) => valid.map((x, i) => (i === k + 1 ? v : x)))]);
      for (const args of lists) {
        out.calls++;
        try {
          window.neckload[name](...args);
        } catch (e) {
          if (e instanceof WebAssembly.RuntimeError) out.traps.push(`${name}(${args.map((a) => typeof a).join(", ")}): ${e.message}`);
          else if (e instanceof TypeError) {
            out.typeErrors++;
            if (!e.message.startsWith(`neckload.${name}:`)) out.unnamed.push(`${name}: ${e.message.slice(0, 120)}`);
          } else out.others.push(`${name}: ${String(e).slice(0, 120)}`);
        }
      }
    }
    window.neckload.unpin();
    window.neckload.setModel("snijders1991");
    window.neckload.setPose(5, 0, 0);
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    const sol = window.neckload.solution();
    out.solution = sol && sol.pose ? sol.pose.beta_deg : null;
    out.names = names.length;
    return out;
  });
  check(battery.traps.length === 0 && battery.others.length === 0 && battery.unnamed.length === 0 && battery.missing.length === 0,
    "every JS API function takes numbers, strings, null, undefined, objects, arrays and a 200 kB string without a wasm trap",
    `${battery.calls} calls to ${battery.names} functions, ${battery.typeErrors} TypeErrors naming their parameter` +
      (battery.traps.length ? `; traps: ${battery.traps.slice(0, 3).join("; ")}` : "") +
      (battery.others.length ? `; other errors: ${battery.others.slice(0, 3).join("; ")}` : "") +
      (battery.unnamed.length ? `; unnamed: ${battery.unnamed.slice(0, 3).join("; ")}` : "") +
      (battery.missing.length ? `; not in the battery: ${battery.missing.join(", ")}` : ""));
  // (A lesson the battery started may still be moving the pose: the check is
  // that a solution is there, not where the pose is.)
  check(Number.isFinite(battery.solution), "after them the app still solves", `solution().pose.beta_deg = ${battery.solution}`);
  const typed = await page.evaluate(() => { try { window.neckload.answer(null); return "no error"; } catch (e) { return `${e.constructor.name}: ${e.message}`; } });
  check(typed.startsWith("TypeError: neckload.answer: value must be"), "a wrong type says what the parameter takes", typed);
  check(errors.length === 0, "no page errors", errors.join("; "));
  // Touch: two fingers pan the 3D view, a pinch zooms it (Chromium's touch
  // events through the DevTools protocol, as a tablet sends them).
  const touchPage = await browser.newPage({ viewport: { width: 1280, height: 720 }, hasTouch: true });
  await touchPage.goto(base + "#beta=0", { waitUntil: "load" });
  await touchPage.waitForFunction(() => document.body.dataset.neckloadReady === "1", null, { timeout: 60000 });
  const cdp = await touchPage.context().newCDPSession(touchPage);
  const touch = async (type, points) => {
    await cdp.send("Input.dispatchTouchEvent", { type, touchPoints: points.map(([x, y], id) => ({ x, y, id })) });
    await touchPage.waitForTimeout(60);
  };
  const gesture = async (from, to, steps = 8) => {
    await touch("touchStart", from);
    for (let k = 1; k <= steps; k++) {
      await touch("touchMove", from.map(([x, y], i) => [x + ((to[i][0] - x) * k) / steps, y + ((to[i][1] - y) * k) / steps]));
    }
    await touch("touchEnd", []);
    await touchPage.waitForTimeout(300);
  };
  const cam0 = await touchPage.evaluate(() => window.neckload.camera());
  await gesture([[560, 360], [660, 360]], [[460, 360], [760, 360]]);
  const cam1 = await touchPage.evaluate(() => window.neckload.camera());
  await gesture([[560, 300], [660, 300]], [[560, 400], [660, 400]]);
  const cam2 = await touchPage.evaluate(() => window.neckload.camera());
  const moved = (a, b) => Math.hypot(...a.target_mm.map((v, i) => v - b.target_mm[i]));
  check(cam1.distance_mm < cam0.distance_mm * 0.9 && moved(cam1, cam2) > 5 && Math.abs(cam2.distance_mm - cam1.distance_mm) < 0.05 * cam1.distance_mm,
    "touch: a pinch out brings the camera closer and two fingers moving together pan it",
    `distance ${cam0.distance_mm.toFixed(0)} → ${cam1.distance_mm.toFixed(0)} mm, target moved ${moved(cam1, cam2).toFixed(0)} mm`);
  await touchPage.close();
  // Warm: the same page loaded again in this browser (its files cached).
  const warmPage = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  await warmPage.goto(base, { waitUntil: "load" });
  await warmPage.waitForFunction(() => document.body.dataset.neckloadReady === "1", null, { timeout: 60000 });
  report("first frame, warm (the page again, files cached)", `${(await warmPage.evaluate(() => window.neckloadFirstFrameMs)).toFixed(0)} ms after navigation start`);
  await warmPage.close();
} finally {
  await browser.close();
}

// A browser without WebGL.
const bare = await launch(["--disable-3d-apis", "--disable-webgl"]);
try {
  const page = await bare.newPage();
  await page.goto(base, { waitUntil: "load" });
  await page.waitForTimeout(1500);
  const text = await page.evaluate(() => document.body.innerText);
  check(/needs WebGL2/.test(text), "without WebGL the page says what is needed", text.trim().slice(0, 120));
} finally {
  await bare.close();
}

server.close();
console.log(`\n${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
