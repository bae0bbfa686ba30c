// Replays the browser test's 5000 m re-plan session (crates/hdnf-core/benches/replan_session_5000m.json,
// written by `HDNF_REPLAN_SESSION=… node tests/browser/run.mjs`) through the WASM bindings on node
// (V8, Chromium's engine): the bindings' `replay_session`, the replay the page's benchmark and the
// native one run too (hdnf_core::replan::RecordedSession::replay), each step timed as the page
// times a re-plan: the move, then the heatmap slice.
// Usage: node session.mjs BINDINGS_DIR SCENARIO.json RESULT.json SESSION.json [ROUNDS]
// (scripts/bench-replan-wasm.sh). Each step's time is the fastest of ROUNDS (default 5) replays.
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';

const [dir, scenarioPath, resultPath, sessionPath, roundsArg] = process.argv.slice(2);
const require = createRequire(import.meta.url);
const w = require(`${dir}/hdnf_wasm.js`);
const scenario = readFileSync(scenarioPath, 'utf8');
const result = JSON.parse(readFileSync(resultPath, 'utf8'));
const sessionText = readFileSync(sessionPath, 'utf8');
const session = JSON.parse(sessionText);
const rounds = Number(roundsArg || 5);
const steps = JSON.parse(w.replay_session(scenario, JSON.stringify(result.deployment.bs),
  JSON.stringify(result.uavs.map((u) => u.tasks)), sessionText, rounds, () => performance.now()));
const best = steps.map((s) => s.ms);
const sorted = [...best].sort((a, b) => a - b);
const order = best.map((ms, k) => [ms, k]).sort((a, b) => b[0] - a[0]).slice(0, 5);
console.log(`the browser's 5000 m session in WASM on node (${best.length} re-plans, fastest of ${rounds} rounds each): ` +
  `median ${sorted[sorted.length >> 1].toFixed(1)} ms, max ${sorted[sorted.length - 1].toFixed(1)} ms; slowest ` +
  order.map(([ms, k]) => `#${k} ${session.moves[k].kind} ${ms.toFixed(1)} ms ${steps[k].legs} legs`).join(', '));
