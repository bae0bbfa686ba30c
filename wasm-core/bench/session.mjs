// Replays the browser test's 5000 m re-plan session (crates/hdnf-core/benches/replan_session_5000m.json,
// written by `HDNF_REPLAN_SESSION=… node tests/browser/run.mjs`) through the WASM bindings on node
// (V8, Chromium's engine), timing each step as the page does: the move, then the heatmap slice.
// Usage: node session.mjs BINDINGS_DIR SCENARIO.json RESULT.json SESSION.json [ROUNDS]
// (scripts/bench-replan-wasm.sh). Each step's time is the fastest of ROUNDS (default 5) replays.
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';

const [dir, scenarioPath, resultPath, sessionPath, roundsArg] = process.argv.slice(2);
const require = createRequire(import.meta.url);
const w = require(`${dir}/hdnf_wasm.js`);
const scenario = readFileSync(scenarioPath, 'utf8');
const result = JSON.parse(readFileSync(resultPath, 'utf8'));
const session = JSON.parse(readFileSync(sessionPath, 'utf8'));
const bsJson = JSON.stringify(result.deployment.bs);
const routes = JSON.stringify(result.uavs.map((u) => u.tasks));
const rounds = Number(roundsArg || 5);
const best = new Array(session.moves.length).fill(Infinity);
const legs = new Array(session.moves.length).fill(0);
for (let r = 0; r < rounds; r++) {
  const rp = new w.Replanner(scenario, bsJson, routes);
  rp.sinr_slice(session.slice_alt_m, 100);
  session.moves.forEach((s, k) => {
    const t = performance.now();
    const json = s.kind === 'end' ? rp.end_drag() : s.kind === 'drag' ? rp.drag_station(s.move.i, s.move.x, s.move.y, s.move.h) : rp.move_station(s.move.i, s.move.x, s.move.y, s.move.h);
    rp.sinr_slice(session.slice_alt_m, 100);
    const ms = performance.now() - t;
    legs[k] = JSON.parse(json).stats.legs_replanned;
    best[k] = Math.min(best[k], ms);
  });
  rp.free();
}
const sorted = [...best].sort((a, b) => a - b);
const order = best.map((ms, k) => [ms, k]).sort((a, b) => b[0] - a[0]).slice(0, 5);
console.log(`the browser's 5000 m session in WASM on node (${best.length} re-plans, fastest of ${rounds} rounds each): ` +
  `median ${sorted[sorted.length >> 1].toFixed(1)} ms, max ${sorted[sorted.length - 1].toFixed(1)} ms; slowest ` +
  order.map(([ms, k]) => `#${k} ${session.moves[k].kind} ${ms.toFixed(1)} ms ${legs[k]} legs`).join(', '));
