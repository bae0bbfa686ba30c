#!/usr/bin/env node
// Browser test of the web front-end, against the real server: edits tasks on the map, plans the
// 3000 m and 5000 m examples through the API and SSE, checks the heatmap, routes and 3D view by
// their pixels, drags stations (interactive re-planning in WASM at 5000 m / K = 100 / 35
// stations: every re-plan within a bound with room for a slower machine, the median and the 90th
// percentile within tight ones; the exact figures come from the replan benchmarks, one of which
// runs here: the recorded 5000 m session replayed in the page's module, fastest of 5 per step),
// and checks that errors attach to their fields.
//
//   scripts/setup-web.sh && (cd web && npm run build) && node tests/browser/run.mjs
//
// Environment: HDNF_BIN (default target/release/hdnf), HDNF_CHROMIUM (default
// /usr/bin/chromium), HDNF_SCREENSHOTS (default docs/screenshots; "" to skip),
// HDNF_REPLAN_BENCH_MS (this machine's speed: the slowest re-plan of the recorded 5000 m session in
// WASM on node, from `SESSION_ONLY=1 scripts/bench-replan-wasm.sh`, which scripts/test.sh runs
// just before this test; the three bounds below were set where it was REPLAN_BENCH_REF_MS, and
// grow in proportion on a slower machine, never shrink), HDNF_REPLAN_LIMIT_MS (default 120 × that
// scale: about twice the bench's slowest re-plan on the development machine; docs/UI.md),
// HDNF_REPLAN_TYPICAL_MS (default 20 × the scale: the median and the 90th percentile, about 8
// times the measured median), HDNF_REPLAN_STRICT (default 1: every re-plan within
// HDNF_REPLAN_LIMIT_MS; 0: only the median and the 90th percentile), HDNF_REPLAN_MINIMAL_LIMIT_MS
// (default 300 × the scale: every re-plan on the default deployer's minimal deployment). A
// session whose slowest re-plan misses its bound is dragged once more from a fresh plan; it
// fails if the second round misses too. HDNF_REPLAN_SESSION (a path: the 5000 m
// session's moves are written there, for the native replay of the replan bench).

import { spawn } from 'node:child_process';
import { createRequire } from 'node:module';
import { existsSync, mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const require = createRequire(path.join(root, 'web', 'package.json'));
const { chromium } = require('playwright-core');
const { PNG } = require('pngjs');

const BIN = process.env.HDNF_BIN || path.join(root, 'target', 'release', 'hdnf');
const CHROMIUM = process.env.HDNF_CHROMIUM || '/usr/bin/chromium';
const SHOTS = process.env.HDNF_SCREENSHOTS ?? path.join(root, 'docs', 'screenshots');
// The WASM session bench's slowest re-plan on the development machine (54.9–57.1 ms, docs/UI.md),
// rounded up: the bounds below hold there, and scale with this machine's own figure.
const REPLAN_BENCH_REF_MS = 60;
const REPLAN_BENCH_MS = Number(process.env.HDNF_REPLAN_BENCH_MS || 0);
const REPLAN_SCALE = Math.max(1, REPLAN_BENCH_MS / REPLAN_BENCH_REF_MS);
const scaled = (ms) => Math.round(ms * REPLAN_SCALE);
const REPLAN_LIMIT_MS = Number(process.env.HDNF_REPLAN_LIMIT_MS || scaled(120));
const REPLAN_TYPICAL_MS = Number(process.env.HDNF_REPLAN_TYPICAL_MS || scaled(20));
// On the default deployer's minimal deployment more drags re-plan many legs: its slowest
// re-plan was 142–158 ms over three runs here (docs/UI.md); the bound is about twice that.
const REPLAN_MINIMAL_LIMIT_MS = Number(process.env.HDNF_REPLAN_MINIMAL_LIMIT_MS || scaled(300));
const STATIC = path.join(root, 'static');

let passed = 0;
const failures = [];
const summary = [];

function check(ok, what, detail = '') {
  if (ok) {
    passed++;
    console.log(`  ok    ${what}${detail ? ` (${detail})` : ''}`);
  } else {
    failures.push(`${what}${detail ? `: ${detail}` : ''}`);
    console.log(`  FAIL  ${what}${detail ? `: ${detail}` : ''}`);
  }
  return ok;
}

function fatal(msg) {
  console.error(`browser test: ${msg}`);
  process.exit(1);
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

function freePort() {
  return new Promise((resolve, reject) => {
    const s = net.createServer();
    s.once('error', reject);
    s.listen(0, '127.0.0.1', () => {
      const { port } = s.address();
      s.close(() => resolve(port));
    });
  });
}

async function waitReady(base, proc, log, ms = 30000) {
  const end = Date.now() + ms;
  while (Date.now() < end) {
    if (proc.exitCode !== null) throw new Error(`the server exited (${proc.exitCode}):\n${log.join('')}`);
    try {
      const r = await fetch(`${base}/readyz`);
      if (r.ok) return;
    } catch {
      /* not yet */
    }
    await sleep(150);
  }
  throw new Error(`the server was not ready within ${ms} ms:\n${log.join('')}`);
}

/** Pixel statistics of a PNG (Node side, for the WebGL canvas). */
function pngStats(buf, background) {
  const png = PNG.sync.read(buf);
  const { width, height, data } = png;
  const colours = new Set();
  let nonBg = 0;
  for (let i = 0; i < data.length; i += 4) {
    const [r, g, b] = [data[i], data[i + 1], data[i + 2]];
    colours.add(((r >> 3) << 10) | ((g >> 3) << 5) | (b >> 3));
    if (Math.abs(r - background[0]) + Math.abs(g - background[1]) + Math.abs(b - background[2]) > 24) nonBg++;
  }
  return { width, height, distinct: colours.size, nonBgFraction: nonBg / (width * height) };
}

/** Pixel statistics of the 2D map, read in the page with getImageData. */
async function mapStats(page) {
  return page.evaluate(() => {
    const cv = document.querySelector('[data-testid=map-canvas]');
    const c = cv.getContext('2d');
    const { data, width, height } = c.getImageData(0, 0, cv.width, cv.height);
    const colours = new Set();
    let white = 0, red = 0, blue = 0, route = 0;
    const routeRgb = [[255, 152, 0], [255, 79, 216], [0, 229, 255], [179, 136, 255], [118, 255, 3]];
    for (let i = 0; i < data.length; i += 4) {
      const r = data[i], g = data[i + 1], b = data[i + 2];
      colours.add(((r >> 3) << 10) | ((g >> 3) << 5) | (b >> 3));
      if (r > 250 && g > 250 && b > 250) white++;
      if (r > 200 && g < 50 && b < 80) red++;
      if (b > 220 && r < 60 && g > 70 && g < 130) blue++;
      for (const [R, G, B] of routeRgb) {
        if (Math.abs(r - R) + Math.abs(g - G) + Math.abs(b - B) < 30) {
          route++;
          break;
        }
      }
    }
    const n = width * height;
    return { width, height, distinct: colours.size, nonWhite: 1 - white / n, red, blue, route };
  });
}

async function text(page, testid) {
  return (await page.locator(`[data-testid="${testid}"]`).first().textContent())?.trim() ?? '';
}

async function metricValues(page) {
  return page.evaluate(() => Object.fromEntries([...document.querySelectorAll('[data-metric]')].map((e) => [e.dataset.metric, e.textContent.trim()])));
}

async function waitStatus(page, ms) {
  await page.waitForFunction(
    () => ['done', 'failed', 'cancelled'].includes(document.querySelector('[data-testid=status]')?.textContent.trim()),
    null,
    { timeout: ms, polling: 100 },
  );
  return text(page, 'status');
}

async function waitTasks(page, n, ms = 15000) {
  await page.waitForFunction((k) => document.querySelectorAll('[data-testid=task-table] tbody tr[data-index]').length === k, n, { timeout: ms });
}

async function plan(page, label) {
  await page.evaluate(() => {
    window.__stages = [];
    const el = document.querySelector('[data-testid=stage-name]');
    new MutationObserver(() => window.__stages.push(el.textContent)).observe(el, { childList: true, characterData: true, subtree: true });
  });
  const t0 = Date.now();
  await page.click('[data-testid=plan-button]');
  const status = await waitStatus(page, 60000);
  const secs = (Date.now() - t0) / 1000;
  const stages = await page.evaluate(() => window.__stages);
  const progress = await page.getAttribute('[data-testid=progress-bar]', 'aria-valuenow');
  check(status === 'done', `${label}: the plan ends with status "done"`, `${status}, ${secs.toFixed(1)} s`);
  check(stages.some((s) => /Deploying/.test(s)) && stages.some((s) => /A\*/.test(s)), `${label}: the stage names streamed over SSE`, `${stages.length} updates`);
  check(progress === '100', `${label}: the progress bar reaches 100 %`, `${progress}`);
  summary.push(`${label}: plan in ${secs.toFixed(1)} s (SSE, ${stages.length} stage updates)`);
  return status;
}

/** Drags station i by (dx, dy) pixels in `steps` moves; returns the re-plan times it added. */
async function dragStation(page, i, dx, dy, steps) {
  const before = (await page.evaluate(() => window.hdnfTest.replanTimes())).length;
  const p = await page.evaluate((k) => window.hdnfTest.stationScreenPos(k), i);
  if (!p) throw new Error(`no station ${i}`);
  await page.mouse.move(p.x, p.y);
  await page.mouse.down();
  for (let k = 1; k <= steps; k++) {
    await page.mouse.move(p.x + (dx * k) / steps, p.y + (dy * k) / steps);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r())));
  }
  await page.mouse.up();
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));
  const times = await page.evaluate(() => window.hdnfTest.replanTimes());
  return times.slice(before);
}

/** Ray casting: whether (x, y) lies inside the ring. */
function insideRing(ring, x, y) {
  let inside = false;
  for (let i = 0, j = ring.length - 1; i < ring.length; j = i++) {
    const [xi, yi] = ring[i];
    const [xj, yj] = ring[j];
    if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

/** The `n` slowest re-plans of a log, as `#index kind ms legs/total (reason)`. */
function slowestOf(log, n) {
  return log.map((e, k) => ({ k, ...e })).sort((a, b) => b.ms - a.ms).slice(0, n)
    .map((e) => `#${e.k} ${e.kind} ${e.ms.toFixed(0)} ms ${e.legs_replanned}/${e.legs_total}${e.reason ? ` (${e.reason})` : ''}`).join(', ');
}

/** Drags the stations of `moves` ([station, dx, dy] in pixels, 15 steps each, clamped to the
 * stations there are); returns the re-plan times they added. */
async function dragRound(page, moves) {
  const n = await page.evaluate(() => window.hdnfTest.stationCount());
  const t = [];
  for (const [i, dx, dy] of moves) t.push(...(await dragStation(page, Math.min(i, n - 1), dx, dy, 15)));
  return t;
}

/**
 * Checks that the slowest re-plan of a drag session (`first`, its `stats`) is within `limit` ms.
 * If it is not, the same drags run once more from a fresh plan, and the check passes if that
 * round is within: a shared machine's noise passes one of two, a slower page misses both.
 */
async function checkSlowest(page, first, limit, moves, label, what) {
  let detail = `max ${first.max.toFixed(1)} ms over ${first.n}`;
  let within = first.max <= limit;
  if (!within) {
    await plan(page, `${label}, second round`);
    const again = stats(await dragRound(page, moves));
    within = again.max <= limit;
    detail += `; second round from a fresh plan: max ${again.max.toFixed(1)} ms over ${again.n}`;
    summary.push(`${label}, second round: median ${again.median.toFixed(1)} ms, max ${again.max.toFixed(1)} ms, n = ${again.n}`);
  }
  check(within, `${what} takes ≤ ${limit} ms`, detail);
}

function stats(xs) {
  const s = [...xs].sort((a, b) => a - b);
  const med = s.length ? (s.length % 2 ? s[s.length >> 1] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2) : NaN;
  return { n: s.length, median: med, max: s.length ? s[s.length - 1] : NaN };
}

async function pixelChecks(page, label) {
  const m = await mapStats(page);
  check(m.distinct > 60 && m.nonWhite > 0.5, `${label}: the heatmap is drawn`, `${m.distinct} distinct colours, ${(m.nonWhite * 100).toFixed(0)} % non-white`);
  check(m.red > 150, `${label}: the red Γ_ctrl contour is drawn`, `${m.red} red px`);
  check(m.blue > 150, `${label}: the dashed blue backhaul contour is drawn`, `${m.blue} blue px`);
  check(m.route > 300, `${label}: the routes are drawn`, `${m.route} route-coloured px`);
  const canvas = page.locator('[data-testid=view3d-canvas]');
  const box = await canvas.boundingBox();
  const shot = await page.screenshot({ clip: box });
  const g = pngStats(shot, [0x17, 0x20, 0x2e]);
  check(g.distinct > 40 && g.nonBgFraction > 0.15, `${label}: the 3D view is rendered`, `${g.width}×${g.height}, ${g.distinct} distinct colours, ${(g.nonBgFraction * 100).toFixed(0)} % non-background`);
  summary.push(`${label}: map ${m.distinct} colours, ${(m.nonWhite * 100).toFixed(0)} % non-white, ${m.red} red / ${m.blue} blue / ${m.route} route px; 3D ${g.distinct} colours, ${(g.nonBgFraction * 100).toFixed(0)} % non-background`);
}

async function shoot(page, name, opts = {}) {
  if (!SHOTS) return;
  mkdirSync(SHOTS, { recursive: true });
  const file = path.join(SHOTS, name);
  if (opts.locator) await opts.locator.screenshot({ path: file });
  else await page.screenshot({ path: file, fullPage: true });
  console.log(`  saved ${path.relative(root, file)}`);
}

async function main() {
  if (!existsSync(BIN)) fatal(`no server binary at ${BIN} (build it, or set HDNF_BIN)`);
  if (!existsSync(CHROMIUM)) fatal(`no Chromium at ${CHROMIUM} (run scripts/setup-web.sh)`);
  const index = path.join(STATIC, 'index.html');
  if (!existsSync(index) || !readFileSync(index, 'utf8').includes('map-canvas')) fatal(`${index} is not the built front-end (run: cd web && npm run build)`);

  const port = await freePort();
  const data = mkdtempSync(path.join(os.tmpdir(), 'hdnf-browser-'));
  const log = [];
  const server = spawn(BIN, ['serve', '--addr', `127.0.0.1:${port}`, '--data', data, '--static', STATIC], { stdio: ['ignore', 'pipe', 'pipe'] });
  server.stdout.on('data', (d) => log.push(String(d)));
  server.stderr.on('data', (d) => log.push(String(d)));
  const base = `http://127.0.0.1:${port}`;
  let browser;
  const cleanup = () => {
    if (server.exitCode === null) server.kill('SIGTERM');
    rmSync(data, { recursive: true, force: true });
  };
  process.on('exit', cleanup);
  try {
    await waitReady(base, server, log);
    browser = await chromium.launch({
      executablePath: CHROMIUM,
      headless: true,
      args: ['--headless', '--no-sandbox', '--enable-unsafe-swiftshader', '--disable-gpu-sandbox', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
    });
    const page = await browser.newPage({ viewport: { width: 1680, height: 1050 }, deviceScaleFactor: 1 });
    const pageErrors = [];
    const offsite = [];
    page.on('pageerror', (e) => pageErrors.push(String(e)));
    page.on('console', (m) => {
      // The 422 the test provokes on purpose (an unknown deployer) and the 409 of a cancel that comes
      // after the job's end are logged by the browser.
      if (m.type() === 'error' && !/status of (422|409)/.test(m.text())) pageErrors.push(m.text());
    });
    page.on('request', (r) => {
      const u = new URL(r.url());
      if (!['127.0.0.1', 'localhost'].includes(u.hostname) && !['data:', 'blob:'].includes(u.protocol)) offsite.push(r.url());
    });

    console.log('page and editing');
    await page.goto(base, { waitUntil: 'load' });
    await waitTasks(page, 30);
    await page.waitForFunction(() => document.querySelector('[data-testid=status]')?.textContent.trim() === 'idle', null, { timeout: 15000 });
    // The built bundle ships the module's .wasm; the development stub has none.
    const wasmStub = !readdirSync(path.join(STATIC, 'assets')).some((f) => f.endsWith('.wasm'));
    check((await page.inputValue('[data-testid=area-input]')) === '3000', 'the page starts from the server\'s 3000 m example');

    // Add three tasks on the map, delete one, drag one, edit a cell.
    await page.click('[data-testid=tool-add]');
    const spots = [[1500, 2950], [2950, 1500], [60, 2950]];
    for (const [x, y] of spots) {
      const p = await page.evaluate(([a, b]) => window.hdnfTest.mapClientPos(a, b), [x, y]);
      await page.mouse.click(p.x, p.y);
    }
    await waitTasks(page, 33);
    check(true, 'clicks on the map add tasks to the table', '30 → 33 rows');
    await page.click('[data-testid=tool-delete]');
    {
      const p = await page.evaluate(() => window.hdnfTest.mapClientPos(60, 2950));
      await page.mouse.click(p.x, p.y);
    }
    await waitTasks(page, 32);
    check(true, 'a click in delete mode removes a task', '33 → 32 rows');
    await page.click('[data-testid=tool-select]');
    {
      const p = await page.evaluate(() => window.hdnfTest.mapClientPos(2950, 1500));
      await page.mouse.move(p.x, p.y);
      await page.mouse.down();
      await page.mouse.move(p.x - 30, p.y + 20, { steps: 5 });
      await page.mouse.up();
      const t = await page.evaluate(() => window.hdnfTest.scenario().tasks.at(-1));
      check(t.pos_m[0] < 2900 && t.pos_m[1] < 1480, 'dragging a task moves it', `now (${t.pos_m.map((v) => v.toFixed(0)).join(', ')}) m`);
    }
    {
      const cell = page.locator('[data-testid=task-table] tbody tr[data-index="31"] td.paycell input');
      await cell.fill('1.25');
      await cell.press('Enter');
      const t = await page.evaluate(() => window.hdnfTest.scenario().tasks.at(-1));
      check(t.payload_kg === 1.25, 'editing a table cell changes the task', `payload_kg = ${t.payload_kg}`);
    }
    const editedTasks = await page.evaluate(() => window.hdnfTest.scenario().tasks.length);
    check(editedTasks === 32, 'the scenario holds the drawn tasks', `${editedTasks} tasks`);

    console.log('plan 3000 m');
    await plan(page, '3000 m');
    const uavRows = await page.locator('[data-testid=uav-table] tbody tr[data-uav]').count();
    check(uavRows === 7, 'the per-UAV table lists every UAV', `${uavRows} rows`);
    const m3 = await metricValues(page);
    check(/^\d+(\.\d+)?$/.test(m3.success_rate ?? '') && /^\d+$/.test(m3.bs_count ?? ''), 'the metrics panel shows numbers', `success_rate ${m3.success_rate}, bs_count ${m3.bs_count}, c_syn ${m3.c_syn}`);
    const oc = await page.evaluate(() => window.hdnfTest.outageCheck());
    check((oc.slots === 0) === (oc.marked === 0) && (oc.slots === 0) === (oc.intervals === 0), 'outage marks on the map follow the simulated outage slots', `${oc.slots} slots in ${oc.intervals} intervals, ${oc.marked} segments marked`);
    await pixelChecks(page, '3000 m');
    await shoot(page, 'ui-3000m.png');

    // Downloads: the result JSON, the scenario, and the recording's link.
    for (const [testid, sel, want] of [['result', '#dl-result', 'schema_version'], ['scenario', '[data-testid=export-scenario]', 'tasks']]) {
      const [dl] = await Promise.all([page.waitForEvent('download', { timeout: 10000 }), page.click(sel)]);
      const body = JSON.parse(readFileSync(await dl.path(), 'utf8'));
      check(want in body, `the ${testid} JSON downloads`, `${dl.suggestedFilename()}, ${Object.keys(body).length} keys`);
    }
    {
      const href = await page.getAttribute('#dl-recording', 'href');
      const rec = href ? await fetch(new URL(href, base)) : null;
      const size = rec && rec.ok ? (await rec.arrayBuffer()).byteLength : 0;
      check(size > 1000, 'the recording (.rrd) link serves the job\'s recording', `${href}, ${size} bytes`);
    }

    console.log('re-plan by dragging a station (3000 m)');
    const before = await metricValues(page);
    const t3 = await dragStation(page, 0, 140, -90, 12);
    const after = await metricValues(page);
    const changed = Object.keys(before).filter((k) => before[k] !== after[k]);
    check(t3.length > 0, 'dragging a station re-plans', `${t3.length} re-plans`);
    check(changed.length > 0, 'a metric changes after the drag', changed.map((k) => `${k} ${before[k]} → ${after[k]}`).join(', ') || 'none');
    const ms = await text(page, 'replan-ms');
    check(/^\d+(\.\d+)?$/.test(ms), 'replan-ms shows a number', `${ms} ms`);

    console.log('5000 m');
    await page.click('[data-testid=example-5000]');
    await page.waitForFunction(() => document.querySelector('[data-testid=area-input]').value === '5000', null, { timeout: 15000 });
    await waitTasks(page, 30);
    const s5 = await page.evaluate(() => window.hdnfTest.scenario());
    check(s5.ecsn.max_bs === 35 && s5.sampling.grid_k === 100 && s5.tasks.length === 30, 'the 5000 m example pairs max_bs = 35 (K = 100, 30 tasks)', `max_bs ${s5.ecsn.max_bs}, K ${s5.sampling.grid_k}`);
    // The re-plan timing below runs on greedy3d's deployment, the workload its bounds were set
    // on (docs/UI.md); the default deployer's sparser one is timed after it.
    const defaultDeployer = await page.evaluate(() => document.querySelector('[data-testid=deployer-select]').value);
    check(defaultDeployer === 'mincover', 'the page selects the default deployer (mincover)', defaultDeployer);
    await page.selectOption('[data-testid=deployer-select]', 'greedy3d');
    await plan(page, '5000 m');
    const nst = await page.evaluate(() => window.hdnfTest.stationCount());
    await pixelChecks(page, '5000 m');
    await shoot(page, 'ui-5000m.png');
    await page.click('[data-testid=expand-3d]');
    await sleep(300);
    await shoot(page, 'ui-3d-5000m.png', { locator: page.locator('.view3d-card') });
    await page.click('[data-testid=expand-3d]');
    await sleep(200);

    console.log(`re-plan timing (5000 m, ${nst} stations)`);
    const times = [];
    // Where this session starts in the page's log (a drag's last re-plan may land after its
    // times were read, so counting back from the end would shift the log by one).
    const log5Start = (await page.evaluate(() => window.hdnfTest.replanLog())).length;
    // Station 0 is away and back last, so that the final state (the screenshot) is a partial
    // loss of C2 rather than a backhaul cut at the depot.
    const moves = [[0, 120, 60], [Math.min(3, nst - 1), -100, 80], [Math.min(7, nst - 1), 90, -110], [Math.min(12, nst - 1), -80, -60], [0, -120, -60]];
    times.push(...(await dragRound(page, moves)));
    // The wheel over a station changes its altitude (and re-plans).
    {
      const p = await page.evaluate(() => window.hdnfTest.stationScreenPos(1));
      const n0 = (await page.evaluate(() => window.hdnfTest.replanTimes())).length;
      await page.mouse.move(p.x, p.y);
      for (let k = 0; k < 4; k++) {
        await page.mouse.wheel(0, 100);
        await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));
      }
      const all = await page.evaluate(() => window.hdnfTest.replanTimes());
      check(all.length > n0, 'the mouse wheel over a station changes its altitude and re-plans', `${all.length - n0} re-plans`);
      times.push(...all.slice(n0));
    }
    const st = stats(times);
    const all = await page.evaluate(() => window.hdnfTest.replanTimes());
    const sa = stats(all);
    check(st.n >= 20, 'enough re-plans were measured at 5000 m', `${st.n}`);
    // The slowest steps are those that re-plan most legs: dragging the depot's backhaul link
    // (station 0 here) changes C2 where every route starts and ends, and cutting or re-joining
    // the backhaul changes the C2 sources everywhere (docs/UI.md has the numbers). Every
    // re-plan must stay within the bound; HDNF_REPLAN_STRICT=0 asserts only the median and
    // the 90th percentile (for a loaded machine), and lists every re-plan over the bound.
    const p90 = [...times].sort((a, b) => a - b)[Math.min(times.length - 1, Math.floor(0.9 * times.length))];
    const over = times.filter((x) => x > REPLAN_LIMIT_MS).length;
    check(st.median <= REPLAN_TYPICAL_MS && p90 <= REPLAN_TYPICAL_MS, `re-plans at 5000 m: median and p90 ≤ ${REPLAN_TYPICAL_MS} ms`, `median ${st.median.toFixed(1)} ms, p90 ${p90.toFixed(1)} ms, max ${st.max.toFixed(1)} ms; ${over} of ${st.n} over ${REPLAN_LIMIT_MS} ms`);
    summary.push(`re-plan bounds: ${REPLAN_TYPICAL_MS} / ${REPLAN_LIMIT_MS} / ${REPLAN_MINIMAL_LIMIT_MS} ms (× ${REPLAN_SCALE.toFixed(2)}: this machine's WASM session bench, ${REPLAN_BENCH_MS ? `${REPLAN_BENCH_MS} ms` : 'not given'}, against ${REPLAN_BENCH_REF_MS} ms)`);
    summary.push(`re-plan (station move + sinr_slice, WASM) at 5000 m, ${nst} stations: median ${st.median.toFixed(1)} ms, p90 ${p90.toFixed(1)} ms, max ${st.max.toFixed(1)} ms, n = ${st.n}, over ${REPLAN_LIMIT_MS} ms: ${over}`);
    summary.push(`re-plan, whole session: median ${sa.median.toFixed(1)} ms, max ${sa.max.toFixed(1)} ms, n = ${sa.n}`);
    {
      // The WASM cost alone: station 0 dragged 15 steps out and back on a fresh re-planner,
      // nothing drawn in between (reported, not asserted).
      const b = await page.evaluate(() => window.hdnfTest.benchDrag(0, 15, 60, 30));
      const bs = stats(b.map((e) => e.ms));
      summary.push(`  station 0 out 900 m and back, WASM only (no drawing): median ${bs.median.toFixed(1)} ms, max ${bs.max.toFixed(1)} ms over ${bs.n} steps (legs re-planned at the max: ${b.reduce((m, e) => (e.ms > m.ms ? e : m), b[0]).legs}/37)`);
    }
    {
      // The re-plan benchmark in Chromium: the recorded session (the moves the native and node
      // benchmarks replay) on fresh re-planners of this plan, the fastest of 5 rounds per step,
      // nothing drawn in between. Its maximum is the figure docs/UI.md compares with the target;
      // the live session above keeps the wider bound.
      const rec = JSON.parse(readFileSync(path.join(root, 'crates/hdnf-core/benches/replan_session_5000m.json'), 'utf8'));
      const deployerNow = await page.evaluate(() => document.querySelector('[data-testid=deployer-select]').value);
      check(rec.deployer === deployerNow, 'the recorded 5000 m session was planned with the deployer of this page', `${rec.deployer} against ${deployerNow}`);
      if (rec.deployer === deployerNow) {
        const b = await page.evaluate(([m, alt]) => window.hdnfTest.replaySession(m, alt, 5), [rec.moves, rec.slice_alt_m]);
        const bs = stats(b.map((e) => e.ms));
        const order = b.map((e, k) => [e, k]).sort((x, y) => y[0].ms - x[0].ms).slice(0, 5);
        check(bs.n === rec.moves.length && bs.max <= REPLAN_LIMIT_MS, `the recorded 5000 m session replayed in the page: every step ≤ ${REPLAN_LIMIT_MS} ms`, `max ${bs.max.toFixed(1)} ms over ${bs.n}`);
        summary.push(`the browser's 5000 m session in WASM in Chromium (${bs.n} re-plans, fastest of 5 rounds each): median ${bs.median.toFixed(1)} ms, max ${bs.max.toFixed(1)} ms; slowest ` +
          order.map(([e, k]) => `#${k} ${rec.moves[k].kind} ${e.ms.toFixed(1)} ms ${e.legs} legs`).join(', '));
      }
    }
    const logAll = await page.evaluate(() => window.hdnfTest.replanLog());
    const log5 = logAll.slice(log5Start);
    if (process.env.HDNF_REPLAN_SESSION) {
      // The session's moves, in metres, for the native replay (`cargo bench -p hdnf-core --bench replan`).
      const moves = log5.map((e) => ({ kind: e.kind, move: e.move ?? null, ms: Number(e.ms.toFixed(2)), legs_replanned: e.legs_replanned }));
      const alt = await page.evaluate(() => window.hdnfTest.sliceAlt());
      // The benchmarks plan the scenario with the same deployer before they replay the moves.
      const sessionDeployer = await page.evaluate(() => document.querySelector('[data-testid=deployer-select]').value);
      const lines = moves.map((m) => `  ${JSON.stringify(m)}`).join(',\n');
      writeFileSync(process.env.HDNF_REPLAN_SESSION, `{\n "scenario": "hdnf scenario --area 5000 (the page example)",\n "deployer": ${JSON.stringify(sessionDeployer)},\n "slice_alt_m": ${alt},\n "moves": [\n${lines}\n ]\n}\n`);
    }
    {
      const slowest = slowestOf;
      const log3 = logAll.slice(0, log5Start);
      summary.push(`  3000 m re-plans: n = ${log3.length}, slowest: ${slowest(log3, 3)}`);
      summary.push(`  5000 m re-plans: n = ${log5.length}, slowest: ${slowest(log5, 5)}`);
    }
    for (const kind of ['drag', 'move', 'end']) {
      const xs = log5.filter((e) => e.kind === kind);
      if (!xs.length) continue;
      const k = stats(xs.map((e) => e.ms));
      summary.push(`  ${kind}: n = ${k.n}, median ${k.median.toFixed(1)} ms, max ${k.max.toFixed(1)} ms, legs re-run median ${stats(xs.map((e) => e.legs_replanned)).median}, full rebuilds ${xs.filter((e) => e.full_rebuild).length}`);
    }
    const slow = log5.map((e, k) => ({ k, ...e })).filter((e) => e.ms > REPLAN_LIMIT_MS);
    if (slow.length) {
      summary.push(`  over ${REPLAN_LIMIT_MS} ms: ${slow.length} re-plans (#index kind ms legs):`);
      summary.push(`    ${slow.slice(0, 24).map((e) => `#${e.k} ${e.kind} ${e.ms.toFixed(0)} ${e.legs_replanned}/${e.legs_total}${e.full_rebuild ? ` full(${e.reason ?? ''})` : ''}`).join(', ')}`);
    }
    {
      const oc5 = await page.evaluate(() => window.hdnfTest.outageCheck());
      check((oc5.slots === 0) === (oc5.marked === 0), 'after the drags, outage marks follow the re-planned outage slots', `${oc5.slots} slots in ${oc5.intervals} intervals, ${oc5.marked} segments marked`);
    }
    await page.mouse.move(2, 2);
    await shoot(page, 'ui-5000m-replanned.png');
    if (process.env.HDNF_REPLAN_STRICT !== '0') {
      await checkSlowest(page, st, REPLAN_LIMIT_MS, moves, '5000 m', 'every re-plan at 5000 m');
    }

    console.log('re-plan timing on the default deployer (5000 m)');
    {
      // A minimal deployment has few spare stations, so a drag changes C2 along more legs:
      // every re-plan must stay within REPLAN_MINIMAL_LIMIT_MS; the typical times are reported.
      await page.selectOption('[data-testid=deployer-select]', defaultDeployer);
      await page.click('[data-testid=example-5000]');
      await page.waitForFunction(() => document.querySelector('[data-testid=area-input]').value === '5000', null, { timeout: 15000 });
      await waitTasks(page, 30);
      await plan(page, `5000 m, ${defaultDeployer}`);
      const n = await page.evaluate(() => window.hdnfTest.stationCount());
      const lgStart = (await page.evaluate(() => window.hdnfTest.replanLog())).length;
      const t = await dragRound(page, moves);
      const d = stats(t);
      const q90 = [...t].sort((a, b) => a - b)[Math.min(t.length - 1, Math.floor(0.9 * t.length))];
      check(d.n >= 20, `enough re-plans were measured on ${defaultDeployer}'s deployment`, `${d.n}`);
      const lg = (await page.evaluate(() => window.hdnfTest.replanLog())).slice(lgStart);
      summary.push(`re-plan at 5000 m on ${defaultDeployer}'s deployment, ${n} stations: median ${d.median.toFixed(1)} ms, p90 ${q90.toFixed(1)} ms, max ${d.max.toFixed(1)} ms, n = ${d.n}, legs re-run median ${stats(lg.map((e) => e.legs_replanned)).median} of ${lg[0]?.legs_total ?? '?'}`);
      summary.push(`  slowest: ${slowestOf(lg, 5)}`);
      if (process.env.HDNF_REPLAN_STRICT !== '0') {
        await checkSlowest(page, d, REPLAN_MINIMAL_LIMIT_MS, moves, `5000 m, ${defaultDeployer}`, `every re-plan on ${defaultDeployer}'s deployment`);
      }
    }

    console.log('pruned stations');
    {
      // depot_lattice places all max_bs stations in one cluster; the pruning removes some, and
      // the map draws them where they were, hollow and dashed.
      await page.selectOption('[data-testid=deployer-select]', 'depot_lattice');
      await page.click('[data-testid=example-3000]');
      await page.waitForFunction(() => document.querySelector('[data-testid=area-input]').value === '3000', null, { timeout: 15000 });
      await waitTasks(page, 30);
      await plan(page, '3000 m, depot_lattice');
      const pc = await page.evaluate(() => window.hdnfTest.prunedCheck());
      check(pc.removed > 0 && pc.drawn === pc.removed, 'the stations the pruning removed are drawn as pruned', `${pc.drawn} drawn, ${pc.removed} removed`);
      await page.mouse.move(2, 2);
      await shoot(page, 'ui-pruned-3000m.png');
      await page.selectOption('[data-testid=deployer-select]', defaultDeployer);
    }

    console.log('errors at their fields');
    const ex = await (await fetch(`${base}/api/v1/scenarios/example?area_m=3000`)).json();
    const bad = structuredClone(ex);
    bad.tasks[3].window_s = [500, 100];
    bad.fleet.uavs = 0;
    await page.evaluate((s) => window.hdnfTest.setScenario(s), bad);
    await page.click('[data-testid=plan-button]');
    await page.waitForSelector('[data-testid=field-error][data-pointer="/scenario/tasks/3/window_s"]', { timeout: 5000 });
    const inRow = await page.locator('[data-testid=task-table] tr[data-index="3"] [data-testid=field-error][data-pointer="/scenario/tasks/3/window_s"]').count();
    const rowVisible = await page.locator('[data-testid=task-table] tr[data-index="3"] [data-testid=field-error]').first().isVisible();
    check(inRow === 1 && rowVisible, 'window_s [500, 100]: the error is shown in task 3\'s row', `${inRow} in row, visible ${rowVisible}`);
    const atUavs = await page.locator('.field:has([data-testid=fleet-uavs]) [data-testid=field-error][data-pointer="/scenario/fleet/uavs"]').count();
    check(atUavs === 1, 'fleet.uavs = 0: the error is shown at the fleet input', `${atUavs}`);
    check((await text(page, 'status')) === 'invalid', 'an invalid scenario is not submitted', await text(page, 'status'));

    // An edit in the table: window b below a.
    await page.evaluate((s) => window.hdnfTest.setScenario(s), ex);
    await waitTasks(page, 30);
    {
      const cell = page.locator('[data-testid=task-table] tbody tr[data-index="2"] td.wincell input').nth(1);
      await cell.fill('1');
      await cell.press('Enter');
      await page.waitForSelector('[data-testid=task-table] tr[data-index="2"] [data-testid=field-error][data-pointer="/scenario/tasks/2/window_s"]', { timeout: 5000 }).then(
        () => check(true, 'a window edited to b < a is flagged in its cell'),
        () => check(false, 'a window edited to b < a is flagged in its cell'),
      );
    }

    // The server's 422: an unknown deployer passes the scenario check and is refused there.
    await page.evaluate((s) => window.hdnfTest.setScenario(s), ex);
    await page.evaluate(() => {
      const sel = document.querySelector('[data-testid=deployer-select]');
      sel.add(new Option('no_such_deployer', 'no_such_deployer'));
      sel.value = 'no_such_deployer';
      sel.dispatchEvent(new Event('change'));
    });
    await page.click('[data-testid=plan-button]');
    await page.waitForSelector('[data-testid=field-error][data-pointer="/options/deployer"]', { timeout: 10000 }).then(
      () => check(true, 'a server 422 (/options/deployer) is shown at the deployer field'),
      () => check(false, 'a server 422 (/options/deployer) is shown at the deployer field', `status ${log.length}`),
    );
    const at422 = await page.locator('.field:has([data-testid=deployer-select]) [data-testid=field-error]').count();
    check(at422 === 1, 'the 422 error sits next to its field', `${at422}`);
    await page.evaluate(() => {
      const sel = document.querySelector('[data-testid=deployer-select]');
      sel.remove(sel.options.length - 1);
      sel.selectedIndex = 0;
      sel.dispatchEvent(new Event('change'));
    });

    console.log('import and cancel');
    const small = structuredClone(ex);
    small.tasks = small.tasks.slice(0, 5);
    await page.setInputFiles('[data-testid=import-input]', { name: 'small.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(small)) });
    await waitTasks(page, 5).then(() => check(true, 'importing a scenario file replaces the tasks', '5 rows'), () => check(false, 'importing a scenario file replaces the tasks'));
    await page.click('[data-testid=example-5000]');
    await page.waitForFunction(() => document.querySelector('[data-testid=area-input]').value === '5000', null, { timeout: 15000 });
    await page.click('[data-testid=plan-button]');
    await page.waitForFunction(() => !document.querySelector('[data-testid=cancel-button]').disabled, null, { timeout: 10000 }).catch(() => {});
    await page.click('[data-testid=cancel-button]').catch(() => {});
    const cs = await waitStatus(page, 60000);
    // A plan takes about half a second, so the cancel may come after its end.
    check(cs === 'cancelled' || cs === 'done', 'Cancel ends the job (cancelled, or done if it finished first)', cs);

    console.log('field planning: origin, drawn area, no-fly zone, playback, exports, undo and redo, reload');
    await page.click('[data-testid=example-3000]');
    await page.waitForFunction(() => document.querySelector('[data-testid=area-input]').value === '3000' && window.hdnfTest.scenario().tasks.length === 30, null, { timeout: 15000 });
    await page.fill('[data-testid=geo-lat]', '60');
    await page.fill('[data-testid=geo-lon]', '10');
    await page.press('[data-testid=geo-lon]', 'Tab');
    {
      const s = await page.evaluate(() => window.hdnfTest.scenario());
      check(s.geo_origin?.lat_deg === 60 && s.geo_origin?.lon_deg === 10, 'the origin fields set the scenario\'s geo_origin', JSON.stringify(s.geo_origin));
      const p = await page.evaluate(() => window.hdnfTest.mapClientPos(1500, 1500));
      await page.mouse.move(p.x, p.y);
      const ro = await text(page, 'pointer-readout');
      // 1500 m east and north of 60° N, 10° E: about 60.0135° N, 10.0269° E.
      const m = ro.match(/([\d.]+)° N, ([\d.]+)° E/);
      check(m && Math.abs(Number(m[1]) - 60.0135) < 0.002 && Math.abs(Number(m[2]) - 10.0269) < 0.003, 'the latitude and longitude under the pointer', ro);
    }
    // The drawn area: a corner with no task cut off.
    const s0 = await page.evaluate(() => window.hdnfTest.scenario());
    const corners = [[0, 3000, 1, -1], [3000, 3000, -1, -1], [3000, 0, -1, 1]];
    const cut = corners.find(([cx, cy, sx, sy]) => !s0.tasks.some((t) => sx * (t.pos_m[0] - cx) + sy * (t.pos_m[1] - cy) < 520));
    const ring = [[0, 0], [3000, 0], [3000, 3000], [0, 3000]];
    const area = cut ? ring.flatMap(([x, y]) => (x === cut[0] && y === cut[1] ? [[x + cut[2] * 450, y], [x, y + cut[3] * 450]] : [[x, y]])) : ring;
    const clickAt = async ([x, y]) => {
      const p = await page.evaluate(([a, b]) => window.hdnfTest.mapClientPos(a, b), [x, y]);
      await page.mouse.click(p.x, p.y);
    };
    await page.click('[data-testid=tool-area]');
    for (const v of area) await clickAt(v);
    await clickAt(area[0]);
    // A no-fly zone: a band with no task in it, across the middle.
    let band = null;
    for (let x = 700; x <= 2150 && !band; x += 50) {
      if (!s0.tasks.some((t) => t.pos_m[0] > x - 40 && t.pos_m[0] < x + 190 && t.pos_m[1] > 260 && t.pos_m[1] < 2640)) band = [x, 300, x + 150, 2600];
    }
    check(band !== null, 'a band free of tasks for the no-fly zone', JSON.stringify(band));
    band ??= [1400, 300, 1550, 2600];
    await page.click('[data-testid=tool-nofly]');
    const zoneRing = [[band[0], band[1]], [band[2], band[1]], [band[2], band[3]], [band[0], band[3]]];
    for (const v of zoneRing.slice(0, 3)) await clickAt(v);
    {
      const p = await page.evaluate(([a, b]) => window.hdnfTest.mapClientPos(a, b), zoneRing[3]);
      await page.mouse.dblclick(p.x, p.y);
    }
    await page.click('[data-testid=tool-select]');
    const drawn = await page.evaluate(() => window.hdnfTest.scenario());
    check((drawn.area_polygon_m?.length ?? 0) === area.length, 'clicking the corners draws the area polygon', `${drawn.area_polygon_m?.length} vertices`);
    const off = (got, want) => Math.max(...want.map((w, i) => (got?.[i] ? Math.hypot(got[i][0] - w[0], got[i][1] - w[1]) : Infinity)));
    check(drawn.no_fly?.length === 1 && off(drawn.no_fly[0].polygon_m, zoneRing) < 10, 'a double-click closes the no-fly zone, its vertices where they were clicked', `${JSON.stringify(drawn.no_fly?.map((z) => z.polygon_m))}`);
    check(off(drawn.area_polygon_m, area) < 10, 'the area\'s vertices are where they were clicked', `within ${off(drawn.area_polygon_m, area).toFixed(1)} m`);
    await plan(page, '3000 m, a drawn area and a no-fly zone');
    {
      const r = await page.evaluate(() => window.hdnfTest.result());
      const z = drawn.no_fly[0].polygon_m;
      const [x0, y0, x1, y1] = [Math.min(...z.map((p) => p[0])), Math.min(...z.map((p) => p[1])), Math.max(...z.map((p) => p[0])), Math.max(...z.map((p) => p[1]))];
      let inside = 0;
      let across = 0;
      let firstInside = '';
      const planned = await page.evaluate(() => window.hdnfTest.planned());
      for (const u of r.uavs) {
        const tr = u.trajectory;
        for (let i = 0; i + 1 < tr.length; i++) {
          const n = Math.max(1, Math.ceil(Math.hypot(tr[i + 1][0] - tr[i][0], tr[i + 1][1] - tr[i][1])));
          for (let k = 0; k <= n; k++) {
            const x = tr[i][0] + ((tr[i + 1][0] - tr[i][0]) * k) / n;
            const y = tr[i][1] + ((tr[i + 1][1] - tr[i][1]) * k) / n;
            if (x >= x0 && x <= x1 && y >= y0 && y <= y1 && insideRing(z, x, y)) {
              if (!inside) firstInside = `UAV ${u.id} at (${x.toFixed(0)}, ${y.toFixed(0)}, ${tr[i][2]}) m`;
              inside++;
            }
          }
        }
        if (tr.some((p) => p[0] < x0) && tr.some((p) => p[0] > x1)) across++;
      }
      check(inside === 0 && r.metrics.no_fly_slots === 0, 'the routes keep out of the no-fly zone', `${inside} route points inside (every metre), ${r.metrics.no_fly_slots} violation slots${inside ? `; first: ${firstInside}; the plan's zones ${JSON.stringify(planned.no_fly)}, drawn ${JSON.stringify(z)}` : ''}`);
      check(across > 0, 'some routes go round the zone from one side to the other', `${across} UAVs`);
      check(r.deployment.bs.every((q) => !(q[0] >= x0 && q[0] <= x1 && q[1] >= y0 && q[1] <= y1)), 'no station hovers in the zone', `${r.deployment.bs.length} stations`);
      summary.push(`field planning: ${across} UAVs round the no-fly zone, ${inside} route points inside it, success ${r.metrics.success_rate}`);
    }
    await shoot(page, 'ui-nofly-3000m.png');
    // The exports: GeoJSON and the QGroundControl missions, from the job.
    let geojsonText = '';
    {
      const [dl] = await Promise.all([page.waitForEvent('download', { timeout: 10000 }), page.click('[data-testid=dl-geojson]')]);
      geojsonText = readFileSync(await dl.path(), 'utf8');
      const fc = JSON.parse(geojsonText);
      const kinds = fc.features.map((f) => f.properties.kind);
      check(fc.type === 'FeatureCollection' && kinds.includes('no_fly') && kinds.includes('area_polygon') && kinds.includes('route'), 'the GeoJSON export downloads, with the zone, the drawn area and the routes', `${dl.suggestedFilename()}, ${fc.features.length} features`);
      const [dm] = await Promise.all([page.waitForEvent('download', { timeout: 10000 }), page.click('[data-testid=dl-missions]')]);
      const ms = JSON.parse(readFileSync(await dm.path(), 'utf8')).missions;
      const names = Object.keys(ms);
      const fenced = names.filter((n) => ms[n].geoFence.polygons.length === 1).length;
      check(names.some((n) => n.startsWith('delivery-')) && names.some((n) => n.startsWith('station-')) && fenced === names.length, 'the QGroundControl missions download, each with the zone as its fence', `${dm.suggestedFilename()}, ${names.length} missions, ${fenced} fenced`);
    }
    // Playback: the slider moves the UAVs and their SINR changes.
    {
      const max = Number(await page.getAttribute('[data-testid=pb-slider]', 'max'));
      const at = async (t) => {
        await page.evaluate((v) => {
          const el = document.querySelector('[data-testid=pb-slider]');
          el.value = String(v);
          el.dispatchEvent(new Event('input'));
        }, t);
        return page.evaluate(() => window.hdnfTest.playback());
      };
      const a = await at(Math.round(max * 0.2));
      const b = await at(Math.round(max * 0.35));
      const moved = a.uavs.filter((u, k) => u && b.uavs[k] && Math.hypot(u.pos[0] - b.uavs[k].pos[0], u.pos[1] - b.uavs[k].pos[1]) > 50).length;
      const changed = a.uavs.filter((u, k) => u && b.uavs[k] && Math.abs(u.sinrDb - b.uavs[k].sinrDb) > 0.5).length;
      check(max > 600 && moved > 0 && changed > 0, 'scrubbing the playback moves the UAV markers and changes their SINR', `end ${max} s; from ${a.t} s to ${b.t} s: ${moved} UAVs moved, ${changed} SINRs changed`);
      const rows = await page.locator('[data-testid=pb-uavs] li').count();
      check(rows === b.uavs.filter(Boolean).length, 'the playback lists each flying UAV\'s SINR', `${rows} rows, time ${await text(page, 'pb-time')}`);
      await shoot(page, 'ui-playback-3000m.png');
    }
    // Undo and redo: the zone goes and comes back.
    await page.click('[data-testid=undo]');
    const undone = await page.evaluate(() => window.hdnfTest.scenario());
    await page.click('[data-testid=redo]');
    const redone = await page.evaluate(() => window.hdnfTest.scenario());
    check((undone.no_fly?.length ?? 0) === 0 && undone.area_polygon_m && redone.no_fly?.length === 1, 'undo removes the zone drawn last, redo brings it back', `${undone.no_fly?.length ?? 0} → ${redone.no_fly?.length} zones`);
    await page.keyboard.press('Control+z');
    const undoneKey = await page.evaluate(() => (window.hdnfTest.scenario().no_fly ?? []).length);
    await page.keyboard.press('Control+Shift+z');
    const redoneKey = await page.evaluate(() => (window.hdnfTest.scenario().no_fly ?? []).length);
    check(undoneKey === 0 && redoneKey === 1, 'Ctrl+Z and Ctrl+Shift+Z undo and redo', `${undoneKey} → ${redoneKey} zones`);
    // A smaller drawn area cuts the rectangle down to its box (the depot in it): the lattice and
    // the heatmap span that box. An undo brings the whole rectangle back.
    {
      await page.click('[data-testid=tool-area]');
      for (const v of [[1000, 1000], [2000, 1200], [1500, 2000]]) await clickAt(v);
      await clickAt([1000, 1000]);
      await page.click('[data-testid=tool-select]');
      const c = await page.evaluate(() => window.hdnfTest.scenario());
      // The box from the depot (200, 100) to (2000, 2000): 1800 m × 1900 m, within the clicks' metre.
      check(Math.abs(c.area_m[0] - 1800) < 15 && Math.abs(c.area_m[1] - 1900) < 15 && Math.abs(c.depot_m[0]) < 1,
        'a drawn area cuts the rectangle down to its bounding box', `area ${c.area_m.map((v) => v.toFixed(1))}, depot at (${c.depot_m[0].toFixed(2)}, ${c.depot_m[1].toFixed(2)})`);
      await page.click('[data-testid=undo]');
      const u = await page.evaluate(() => window.hdnfTest.scenario());
      check(u.area_m[0] === 3000 && u.area_m[1] === 3000, 'undo gives the rectangle back', `${u.area_m}`);
    }
    // Import the exported GeoJSON: the same tasks, the zone and the drawn area come back.
    await page.click('[data-testid=example-5000]');
    await page.waitForFunction(() => document.querySelector('[data-testid=area-input]').value === '5000', null, { timeout: 15000 });
    await page.setInputFiles('[data-testid=import-input]', { name: 'plan.geojson', mimeType: 'application/geo+json', buffer: Buffer.from(geojsonText) });
    await page.waitForFunction(() => (window.hdnfTest.scenario().no_fly ?? []).length === 1, null, { timeout: 15000 }).catch(() => {});
    const imported = await page.evaluate(() => window.hdnfTest.scenario());
    check(imported.tasks.length === drawn.tasks.length && imported.no_fly?.length === 1 && imported.area_polygon_m?.length === area.length && Math.abs(imported.area_m[0] - 3000) < 0.01,
      'importing the GeoJSON brings back the tasks, the zone and the drawn area', `${imported.tasks.length} tasks, ${imported.no_fly?.length} zones, area ${imported.area_m}`);
    // A reload keeps the scenario (autosave).
    await page.reload({ waitUntil: 'load' });
    await page.waitForFunction(() => document.querySelector('[data-testid=status]')?.textContent.trim() === 'idle', null, { timeout: 15000 });
    const reloaded = await page.evaluate(() => window.hdnfTest.scenario());
    check(JSON.stringify(reloaded.no_fly) === JSON.stringify(imported.no_fly) && reloaded.tasks.length === imported.tasks.length && reloaded.geo_origin?.lat_deg === imported.geo_origin?.lat_deg,
      'a reload keeps the scenario', `${reloaded.tasks.length} tasks, ${reloaded.no_fly?.length} zones, origin ${JSON.stringify(reloaded.geo_origin)}`);

    // A scenario whose tasks are given in degrees only (from the GeoJSON's task points).
    {
      const fc = JSON.parse(geojsonText);
      const pts = new Map(fc.features.filter((f) => f.properties.kind === 'task').map((f) => [f.properties.id, f]));
      const deg = structuredClone(reloaded);
      for (const task of deg.tasks) {
        const f = pts.get(task.id);
        task.pos_deg = [f.geometry.coordinates[1], f.geometry.coordinates[0]];
        delete task.pos_m;
      }
      // The zone in degrees too (the GeoJSON's ring: [lon, lat], closed).
      const zf = fc.features.find((f) => f.properties.kind === 'no_fly');
      deg.no_fly = [{ id: zf.properties.id, polygon_deg: zf.geometry.coordinates[0].slice(0, -1).map(([lon, lat]) => [lat, lon]), floor_m: 0, ceiling_m: 2000 }];
      await page.setInputFiles('[data-testid=import-input]', { name: 'degrees.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(deg)) });
      await page.waitForFunction(() => window.hdnfTest.scenario().tasks.every((t) => Array.isArray(t.pos_m)), null, { timeout: 10000 }).catch(() => {});
      const got = await page.evaluate(() => window.hdnfTest.scenario());
      const worst = Math.max(...got.tasks.map((task) => {
        const want = pts.get(task.id)?.properties.pos_m;
        return want && task.pos_m ? Math.hypot(task.pos_m[0] - want[0], task.pos_m[1] - want[1]) : Infinity;
      }));
      const problems = await page.locator('[data-testid=field-error]').count();
      check(worst < 0.01 && problems === 0, 'a scenario with its tasks in degrees (pos_deg) imports onto the map', `${got.tasks.length} tasks within ${(worst * 1000).toFixed(2)} mm of their metres, ${problems} field errors`);
      const drawnZone = (await page.evaluate(() => window.hdnfTest.outlines())).zones[0] ?? [];
      const want = zf.properties.polygon_m;
      const zoneOff = Math.max(...want.map((w) => Math.min(...drawnZone.map((p) => Math.hypot(p[0] - w[0], p[1] - w[1])))));
      check(drawnZone.length === want.length && zoneOff < 0.01, 'a zone given in degrees is drawn where it lies', `${drawnZone.length} vertices, within ${(zoneOff * 1000).toFixed(2)} mm`);
    }

    console.log('a service with a token');
    {
      const tport = await freePort();
      const tdata = mkdtempSync(path.join(os.tmpdir(), 'hdnf-browser-token-'));
      const tokenFile = path.join(tdata, 'token');
      const token = 'browser-test-token-0123456789';
      writeFileSync(tokenFile, `${token}\n`);
      const tlog = [];
      const tserver = spawn(BIN, ['serve', '--addr', `127.0.0.1:${tport}`, '--data', path.join(tdata, 'data'), '--static', STATIC, '--auth-token-file', tokenFile], { stdio: ['ignore', 'pipe', 'pipe'] });
      tserver.stdout.on('data', (d) => tlog.push(String(d)));
      tserver.stderr.on('data', (d) => tlog.push(String(d)));
      try {
        const tbase = `http://127.0.0.1:${tport}`;
        await waitReady(tbase, tserver, tlog);
        const bare = await fetch(`${tbase}/api/v1/deployers`);
        check(bare.status === 401, 'without the token the API answers 401', `${bare.status} ${bare.headers.get('www-authenticate')}`);
        const ctx = await browser.newContext({ viewport: { width: 1680, height: 1050 } });
        const tpage = await ctx.newPage();
        const tErrors = [];
        tpage.on('pageerror', (e) => tErrors.push(String(e)));
        let asked = 0;
        tpage.on('dialog', async (d) => {
          asked++;
          await d.accept(token);
        });
        await tpage.goto(tbase, { waitUntil: 'load' });
        await tpage.waitForFunction(() => document.querySelector('[data-testid=status]')?.textContent.trim() === 'idle', null, { timeout: 20000 });
        await waitTasks(tpage, 30);
        check(asked === 1, 'the page asks for the token once, then loads the example', `${asked} prompt(s)`);
        await tpage.click('[data-testid=plan-button]');
        const st = await waitStatus(tpage, 60000);
        check(st === 'done', 'a plan runs with the token (the event stream sends its cookie)', `${st}, ${asked} prompt(s)`);
        const href = await tpage.getAttribute('#dl-recording', 'href');
        const rec = await tpage.evaluate(async (h) => (await fetch(h)).status, href);
        check(rec === 200, 'the download links send it too', `${href}: ${rec}`);
        check(tErrors.length === 0, 'no error in the page with a token', tErrors.slice(0, 2).join(' | '));
        await ctx.close();
      } finally {
        if (tserver.exitCode === null) tserver.kill('SIGTERM');
        rmSync(tdata, { recursive: true, force: true });
      }
    }

    check(pageErrors.length === 0, 'no error in the page console', pageErrors.slice(0, 3).join(' | '));
    check(offsite.length === 0, 'the page loads nothing from outside the server', offsite.slice(0, 3).join(' '));
    if (wasmStub) summary.push('NOTE: the WASM module is the development stub: re-plan times are not those of the real module');
  } catch (e) {
    failures.push(`aborted: ${e && e.stack ? e.stack : e}`);
    console.log(`  FAIL  aborted: ${e && e.message ? e.message : e}`);
  } finally {
    if (browser) await browser.close();
    cleanup();
  }

  console.log('\nsummary');
  for (const s of summary) console.log(`  ${s}`);
  if (failures.length) {
    console.log('\nfailures');
    for (const f of failures) console.log(`  - ${f}`);
    if (log.length) writeFileSync(path.join(os.tmpdir(), 'hdnf-browser-server.log'), log.join(''));
  }
  console.log(`\nbrowser: ${passed} passed, ${failures.length} failed`);
  process.exit(failures.length ? 1 : 0);
}

main();
