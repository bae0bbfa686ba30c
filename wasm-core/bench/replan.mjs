// Times interactive re-planning in WASM on node (V8, the engine of Chromium), the way the page
// drives it: for every station of a planned 5000 m / 35-station / 30-task scenario (K = 100), a
// drag of 10 steps (`drag_station`, 13.7 m east and 7.1 m north per step) and then `end_drag`.
// Also times, on the same deployment, re-planning every route from scratch (a new Replanner).
// Usage: node replan.mjs BINDINGS_DIR SCENARIO.json RESULT.json  (scripts/bench-replan-wasm.sh)
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';

const [dir, scenarioPath, resultPath] = process.argv.slice(2);
const require = createRequire(import.meta.url);
const w = require(`${dir}/hdnf_wasm.js`);
const scenario = readFileSync(scenarioPath, 'utf8');
const result = JSON.parse(readFileSync(resultPath, 'utf8'));
const bsJson = JSON.stringify(result.deployment.bs);
const routes = JSON.stringify(result.uavs.map((u) => u.tasks));

const q = (a, p) => { const s = [...a].sort((x, y) => x - y); return s[Math.min(s.length - 1, Math.floor(p * s.length))]; };
const fmt = (x) => x.toFixed(1);

const scratch = [];
for (let i = 0; i < 5; i++) {
  const t = performance.now();
  new w.Replanner(scenario, bsJson, routes).free();
  scratch.push(performance.now() - t);
}
const rp = new w.Replanner(scenario, bsJson, routes);
const first = JSON.parse(rp.result());
if (JSON.stringify(first.metrics) !== JSON.stringify(result.metrics)) {
  console.error('the WASM re-planner does not reproduce the native plan\'s metrics');
  process.exit(1);
}
const steps = [], ends = [], slices = [], perStation = [], cut = [];
let legs = 0, replanned = 0;
const endRebuilds = [];
const bs = result.deployment.bs;
for (let i = 0; i < bs.length; i++) {
  let worst = 0;
  cut[i] = 0;
  for (let k = 1; k <= 10; k++) {
    const t = performance.now();
    const out = JSON.parse(rp.drag_station(i, bs[i][0] + 13.7 * k, bs[i][1] + 7.1 * k, bs[i][2]));
    const dt = performance.now() - t;
    steps.push(dt);
    if (dt > worst) { worst = dt; cut[i] = out.deployment.reaches_depot.filter((r) => !r).length; }
    legs += out.stats.legs_total;
    replanned += out.stats.legs_replanned;
    const t2 = performance.now();
    rp.sinr_slice(100, 100);
    slices.push(performance.now() - t2);
  }
  const t = performance.now();
  const e = JSON.parse(rp.end_drag());
  ends.push(performance.now() - t);
  if (e.stats.reason === 's_max') endRebuilds.push({ i, legs: e.stats.legs_replanned, total: e.stats.legs_total });
  perStation.push(worst);
}
const over = perStation.filter((x) => x > 100).length;
console.log(`stations ${bs.length}, drag steps ${steps.length}: median ${fmt(q(steps, 0.5))} ms, p90 ${fmt(q(steps, 0.9))}, p95 ${fmt(q(steps, 0.95))}, max ${fmt(q(steps, 1))}; ` +
  `legs re-planned ${replanned}/${legs} (${(100 * replanned / legs).toFixed(1)} %); stations whose worst step > 100 ms: ${over} ` +
  `(${perStation.map((x, i) => [i, x]).filter(([, x]) => x > 100).map(([i, x]) => `station ${i}: ${x.toFixed(0)} ms, ${cut[i]} stations cut off from the depot`).join('; ') || 'none'})`);
console.log(`end_drag: median ${fmt(q(ends, 0.5))} ms, max ${fmt(q(ends, 1))}; S_max changed at ${endRebuilds.length} of ${ends.length} (${endRebuilds.map((e) => `station ${e.i}: ${e.legs}/${e.total} legs re-planned`).join(', ') || '-'})`);
console.log(`sinr_slice 100x100: median ${fmt(q(slices, 0.5))} ms; from scratch (new Replanner): median ${fmt(q(scratch, 0.5))} ms; ` +
  `ratio from scratch / drag step median ${(q(scratch, 0.5) / q(steps, 0.5)).toFixed(0)}x`);
