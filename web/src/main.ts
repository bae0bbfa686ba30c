// The HDNF planner page: scenario editor, plan jobs streamed over SSE, results (coverage
// heatmap, routes, 3D view, metrics) and interactive re-planning in WASM. This module only wires
// the parts together: editor.ts (the scenario), planSession.ts (a job on the server),
// planView.ts (the plan on screen), replanSession.ts (re-planning in WASM), plannerOptions.ts,
// testHooks.ts.

import './style.css';
import { Editor } from './editor';
import { FieldErrors } from './errors';
import { LIMITS } from './generated/contract';
import { MapView, type Tool } from './map2d';
import { PlannerOptions } from './plannerOptions';
import { PlanSession } from './planSession';
import { PlanView, SLICE_N } from './planView';
import { PlaybackPanel } from './playback';
import { ReplanSession } from './replanSession';
import { MetricsPanel } from './results';
import { installTestHooks, testHooks } from './testHooks';
import { $, download, setStage, showProblem, showTab } from './ui';
import { View3D } from './view3d';
import { initWasm, toWgs84 } from './wasm';

const errors = new FieldErrors($('problem-list'));
errors.onChange = (n) => {
  $('problems').classList.toggle('hidden', n === 0);
  $('problem-count').textContent = String(n);
};
errors.fallback = { anchor: $('problems'), inputs: [] };
errors.register('/scenario', $('problems'), []);

const map = new MapView($('map-canvas') as HTMLCanvasElement, $('map-tooltip'), {
  addTask: (x, y) => editor.addTask(x, y),
  moveTask: (i, x, y) => editor.moveTask(i, x, y),
  deleteTask: (i) => editor.deleteTask(i),
  selectTask: (i) => editor.selectTask(i),
  moveDepot: (x, y) => editor.moveDepot(x, y),
  moveStation: (i, x, y, done) => {
    const q = view.stationAt(i);
    if (q) replan.request({ i, x, y, h: q[2] }, done);
  },
  stationAltitude: (i, d) => {
    const cur = view.stationAt(i);
    const alt = view.planned?.ecsn.alt_m;
    if (cur && alt) replan.wheel(i, d, cur, alt);
  },
  selectStation: (i) => view.selectStation(i),
  outline: (kind, pts) => editor.addOutline(kind, pts),
  deleteOutline: (j) => editor.deleteOutline(j),
  pointer: (at) => showPointer(at),
});

/** The map point under the pointer, in metres and, with a geo_origin, in degrees. */
function showPointer(at: [number, number] | null): void {
  const out = $('pointer-readout');
  if (!at) {
    out.textContent = '';
    return;
  }
  let text = `x ${at[0].toFixed(0)} m, y ${at[1].toFixed(0)} m`;
  const s = editor.scenario;
  if (s.geo_origin) {
    try {
      const [lon, lat] = toWgs84(s, at[0], at[1]);
      text += ` · ${Math.abs(lat).toFixed(5)}° ${lat >= 0 ? 'N' : 'S'}, ${Math.abs(lon).toFixed(5)}° ${lon >= 0 ? 'E' : 'W'}`;
    } catch {
      /* an origin out of range: metres only */
    }
  }
  out.textContent = text;
}

const playback = new PlaybackPanel({
  show: (markers) => {
    map.playback = markers;
    map.request();
    view3d.setMarkers(markers);
  },
});

const replan: ReplanSession = new ReplanSession(() => view.sliceAlt, SLICE_N, {
  replanned: (r, slice, ms, summary) => view.replanned(r, slice, ms, summary),
  failed: (e) => view.replanFailed(e),
});

const plan = new PlanSession({
  accepted: (planned) => view.accept(planned),
  rejected: (e) => showProblem(errors, e),
  stageOne: (routes, unassigned) => view.streamRoutes(routes, unassigned),
  stations: (bs) => view.streamStations(bs),
  pruned: (removed) => view.streamPruned(removed),
  trajectory: (u) => view.streamTrajectory(u),
  metrics: (m) => view.streamMetrics(m),
  result: (r, job) => view.applyResult(r, job),
});

const editor = new Editor(errors, map, {
  assignment: () => view.assignment(),
  replacing: () => {
    plan.abandon();
    view.drop();
  },
  replaced: (s) => view.resetSliceAlt(s),
  changed: (kind, markStale) => view.edited(kind, markStale),
});

const options = new PlannerOptions(errors);

const view3d = new View3D($('view3d'));
const view: PlanView = new PlanView({
  map,
  view3d,
  metrics: new MetricsPanel($('metrics-panel')),
  replan,
  playback,
  editing: () => editor.scenario,
  showAssignment: (a) => editor.showAssignment(a),
});

/** Validates the scenario, then submits a snapshot of it. */
async function startPlan(): Promise<void> {
  if (errors.count('input') > 0) {
    errors.revealFirst();
    setStage('fix the highlighted fields', 'invalid', 0);
    return;
  }
  const problems = editor.validate();
  if (problems.length) {
    errors.revealFirst();
    setStage(`${problems.length} problem${problems.length > 1 ? 's' : ''} in the scenario`, 'invalid', 0);
    return;
  }
  await plan.start(structuredClone(editor.scenario), options.options());
}

function wire(): void {
  $('plan-button').addEventListener('click', () => void startPlan());
  $('cancel-button').addEventListener('click', () => void plan.cancel());
  $('ex-3000').addEventListener('click', () => void editor.loadExample(3000));
  $('ex-5000').addEventListener('click', () => void editor.loadExample(5000));
  $<HTMLInputElement>('ex-tasks').max = String(LIMITS.max_tasks);
  $('export-scenario').addEventListener('click', () => download('scenario.json', JSON.stringify(editor.scenario, null, 2) + '\n'));
  $<HTMLInputElement>('import-input').addEventListener('change', (e) => void editor.importFile(e.target as HTMLInputElement));
  $('dl-result').addEventListener('click', () => {
    if (view.result) download('hdnf-result.json', JSON.stringify(view.result, null, 2) + '\n');
  });
  $('dl-replan').addEventListener('click', () => {
    if (replan.last) download('hdnf-replan.json', JSON.stringify({ scenario: view.planned, ...replan.last }, null, 2) + '\n');
  });
  $('undo').addEventListener('click', () => editor.undo());
  $('redo').addEventListener('click', () => editor.redo());
  const origin = () => editor.setOrigin($<HTMLInputElement>('geo-lat').value, $<HTMLInputElement>('geo-lon').value);
  $('geo-lat').addEventListener('change', origin);
  $('geo-lon').addEventListener('change', origin);
  for (const b of document.querySelectorAll<HTMLButtonElement>('#tools button')) {
    b.addEventListener('click', () => editor.setTool(b.dataset.tool as Tool));
  }
  for (const c of document.querySelectorAll<HTMLInputElement>('#layers input')) {
    c.addEventListener('change', () => {
      (map.layers as unknown as Record<string, boolean>)[c.dataset.layer!] = c.checked;
      map.request();
    });
  }
  const alt = $<HTMLInputElement>('alt-slider');
  alt.addEventListener('input', () => view.setSliceAlt(Number(alt.value)));
  for (const b of document.querySelectorAll<HTMLButtonElement>('.tabs button')) {
    b.addEventListener('click', () => showTab(b.dataset.tab!));
  }
  $<HTMLSelectElement>('exaggeration').addEventListener('change', (e) => view3d.setExaggeration(Number((e.target as HTMLSelectElement).value)));
  $('reset-camera').addEventListener('click', () => view3d.resetCamera());
  $('expand-3d').addEventListener('click', () => {
    const card = document.querySelector('.view3d-card')!;
    const on = card.classList.toggle('expanded');
    $('expand-3d').textContent = on ? 'Close' : 'Enlarge';
  });
  window.addEventListener('keydown', (e) => {
    const t = e.target as HTMLElement;
    if (t.closest('input, select, textarea')) return;
    if ((e.ctrlKey || e.metaKey) && e.key.toLowerCase() === 'z') {
      e.preventDefault();
      if (e.shiftKey) editor.redo();
      else editor.undo();
      return;
    }
    if ((e.ctrlKey || e.metaKey) && e.key.toLowerCase() === 'y') {
      e.preventDefault();
      editor.redo();
      return;
    }
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    if (e.key === 'Enter' && (editor.tool === 'area' || editor.tool === 'nofly')) {
      map.finishOutline();
      return;
    }
    if (e.key === 'a') editor.setTool('add');
    else if (e.key === 's') editor.setTool('select');
    else if (e.key === 'd') editor.setTool('delete');
    else if ((e.key === 'Delete' || e.key === 'Backspace') && editor.selected !== null) {
      e.preventDefault();
      editor.deleteTask(editor.selected);
    } else if (e.key === 'Escape') {
      map.cancelOutline();
      document.querySelector('.view3d-card.expanded')?.classList.remove('expanded');
      $('expand-3d').textContent = 'Enlarge';
      editor.selectTask(null);
      view.selectStation(null);
    }
  });
  view.drawColorbar();
}

async function start(): Promise<void> {
  setStage('loading', 'loading');
  await initWasm();
  await options.load();
  // The scenario of the last visit (the autosave), or the 3000 m example.
  if (!editor.restoreSaved()) await editor.loadExample(3000);
  setStage('idle', 'idle');
}

wire();
installTestHooks(testHooks(map, editor, view, replan, playback));
start().catch((e) => {
  console.error(e);
  const st = document.getElementById('stage-name');
  if (st) st.textContent = `start-up failed: ${String(e)}`;
});
