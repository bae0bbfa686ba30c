// The HDNF planner page: scenario editor, plan jobs streamed over SSE, results (coverage
// heatmap, routes, 3D view, metrics) and interactive re-planning in WASM.

import './style.css';
import init, { Replanner, sinr_slice, validate_scenario } from './wasm/hdnf_wasm.js';
import {
  cancelJob, deployers as fetchDeployers, exampleScenario, fetchResult, followJob, ProblemError, submitJob,
  type Deployer, type JobEvent, type JobView,
} from './api';
import { lutCss, sinrRange, uavColour } from './colormap';
import { FieldErrors, scenarioPointer } from './errors';
import { ECSN_FIELDS, FLEET_FIELDS, Form, MORE_FIELDS, RADIO_FIELDS, SCENARIO_FIELDS } from './form';
import { MapView, type RouteView, type Tool } from './map2d';
import {
  clamp, nextTaskId, scenarioJson, setAt, withDefaults,
  type Deployment, type FieldProblem, type Metrics, type PlanResult, type ReplanResult, type Scenario, type UavOut, type Vec3,
} from './model';
import { MetricsPanel, renderUavTable } from './results';
import { TaskTable } from './taskTable';
import { View3D } from './view3d';

/** Resolution of the heatmap slice (n × n samples). */
const SLICE_N = 100;
/** Minimum time each deployment snapshot stays on screen while a plan streams, ms. */
const SNAPSHOT_MS = 45;

const $ = <T extends HTMLElement = HTMLElement>(id: string) => document.getElementById(id) as T;

interface StationMove {
  i: number;
  x: number;
  y: number;
  h: number;
}

type ReplanKind = 'drag' | 'move' | 'end';

interface ReplanLogEntry {
  kind: ReplanKind;
  /** The move (station and position, m); none for the end of a drag. */
  move?: StationMove;
  ms: number;
  legs_total: number;
  legs_replanned: number;
  full_rebuild: boolean;
  reason?: string;
}

/** The drag steps of newer builds of the module (detected at run time). */
interface DragApi {
  drag_station?(i: number, x: number, y: number, h: number): string;
  end_drag?(): string;
}

interface PlanView {
  deployment: Deployment;
  uavs: UavOut[];
  metrics: Metrics | null;
}

function download(name: string, text: string, type = 'application/json'): void {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

function median(xs: number[]): number {
  if (!xs.length) return NaN;
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
}

class App {
  scenario: Scenario = withDefaults({});
  private errors: FieldErrors;
  private form: Form;
  private table: TaskTable;
  private map: MapView;
  private view3d: View3D;
  private metrics: MetricsPanel;
  private deployerList: Deployer[] = [];
  private deployer = '';
  private strict = false;
  private localSearch = true;

  private job: JobView | null = null;
  private closeStream: (() => void) | null = null;
  private queue: JobEvent[] = [];
  private playing = false;
  private streamBs: Vec3[] | null = null;

  private planned: Scenario | null = null;
  private result: PlanResult | null = null;
  private view: PlanView | null = null;
  private replanner: Replanner | null = null;
  private lastReplan: ReplanResult | null = null;
  private replanTimes: number[] = [];
  private replanLog: ReplanLogEntry[] = [];
  private pendingMove: StationMove | null = null;
  private pendingEnd = false;
  private dragActive = false;
  private wheelTimer = 0;
  private replanFrame = 0;
  private stale = false;

  private selectedTask: number | null = null;
  private selectedStation: number | null = null;
  private sliceAlt = 100;
  private validateTimer = 0;

  constructor() {
    this.errors = new FieldErrors($('problem-list'));
    this.errors.onChange = (n) => {
      $('problems').classList.toggle('hidden', n === 0);
      $('problem-count').textContent = String(n);
    };
    this.errors.fallback = { anchor: $('problems'), inputs: [] };
    this.errors.register('/scenario', $('problems'), []);

    this.form = new Form(this.errors, (path, value) => this.edit(path, value));
    const open = (id: string) => () => {
      const el = $(id);
      if (el instanceof HTMLDetailsElement) el.open = true;
    };
    this.form.build($('form-scenario'), SCENARIO_FIELDS);
    this.form.build($('form-fleet'), FLEET_FIELDS);
    this.form.build($('form-radio'), RADIO_FIELDS);
    this.form.build($('form-ecsn'), ECSN_FIELDS);
    this.form.build($('form-more'), MORE_FIELDS, open('sec-more'));
    this.buildPlannerForm();

    this.table = new TaskTable($('task-table') as HTMLTableElement, this.errors, {
      edit: (i, path, v) => {
        setAt(this.scenario.tasks[i], path, v);
        this.changed(path[0] === 'id' ? 'structure' : 'tasks');
      },
      remove: (i) => this.deleteTask(i),
      select: (i) => this.selectTask(i),
    }, () => this.showTab('tasks'), $('task-count'));

    this.map = new MapView($('map-canvas') as HTMLCanvasElement, $('map-tooltip'), {
      addTask: (x, y) => this.addTask(x, y),
      moveTask: (i, x, y) => {
        const t = this.scenario.tasks[i];
        t.pos_m = [x, y];
        this.table.updateRow(i, t);
        this.changed('tasks');
      },
      deleteTask: (i) => this.deleteTask(i),
      selectTask: (i) => this.selectTask(i),
      moveDepot: (x, y) => {
        this.scenario.depot_m = [x, y, this.scenario.depot_m[2] ?? 0];
        this.changed('params');
      },
      moveStation: (i, x, y, done) => {
        const q = this.view?.deployment.bs[i];
        if (q) this.requestReplan({ i, x, y, h: q[2] }, done);
      },
      stationAltitude: (i, d) => {
        const cur = this.view?.deployment.bs[i];
        if (!cur || !this.planned) return;
        // Wheel steps within one frame add up.
        const p = this.pendingMove?.i === i ? this.pendingMove : { i, x: cur[0], y: cur[1], h: cur[2] };
        this.requestReplan({ ...p, h: clamp(p.h + d, this.planned.ecsn.alt_m[0], this.planned.ecsn.alt_m[1]) }, false);
        // A run of wheel steps is one drag: it ends when the wheel rests.
        clearTimeout(this.wheelTimer);
        this.wheelTimer = window.setTimeout(() => this.requestEndDrag(), 350);
      },
      selectStation: (i) => this.selectStation(i),
    });
    this.view3d = new View3D($('view3d'));
    this.metrics = new MetricsPanel($('metrics-panel'));
    this.wire();
  }

  // ---- set-up ------------------------------------------------------------------------------

  private buildPlannerForm(): void {
    const host = $('form-planner');
    host.innerHTML = `
      <div class="form">
        <div class="field wide" data-pointer="/options/deployer">
          <label for="deployer-select">deployer</label>
          <select id="deployer-select" data-testid="deployer-select"></select>
        </div>
        <div class="deployer-note" id="deployer-note"></div>
        <div class="field check"><label for="opt-local-search">local search (relocate, exchange, 2-opt*)</label><input type="checkbox" id="opt-local-search" checked></div>
        <div class="field check"><label for="opt-strict">strict Stage One (all or nothing)</label><input type="checkbox" id="opt-strict"></div>
      </div>`;
    const sel = $<HTMLSelectElement>('deployer-select');
    this.errors.register('/options/deployer', sel.parentElement!, [sel]);
    this.errors.register('/options', host, []);
    sel.addEventListener('change', () => {
      this.deployer = sel.value;
      this.describeDeployer();
      this.errors.set('server', []);
    });
    $<HTMLInputElement>('opt-local-search').addEventListener('change', (e) => (this.localSearch = (e.target as HTMLInputElement).checked));
    $<HTMLInputElement>('opt-strict').addEventListener('change', (e) => (this.strict = (e.target as HTMLInputElement).checked));
  }

  private describeDeployer(): void {
    const d = this.deployerList.find((x) => x.name === this.deployer);
    $('deployer-note').textContent = d
      ? `${d.kind}${d.default ? ', default' : ''}${d.uses_all_stations ? '; places all max UAV-BSs' : '; places up to max UAV-BSs'}`
      : '';
  }

  private wire(): void {
    $('plan-button').addEventListener('click', () => void this.plan());
    $('cancel-button').addEventListener('click', () => void this.cancel());
    $('ex-3000').addEventListener('click', () => void this.loadExample(3000));
    $('ex-5000').addEventListener('click', () => void this.loadExample(5000));
    $('export-scenario').addEventListener('click', () => download('scenario.json', JSON.stringify(this.scenario, null, 2) + '\n'));
    $<HTMLInputElement>('import-input').addEventListener('change', (e) => void this.importFile(e.target as HTMLInputElement));
    $('dl-result').addEventListener('click', () => {
      if (this.result) download('hdnf-result.json', JSON.stringify(this.result, null, 2) + '\n');
    });
    $('dl-replan').addEventListener('click', () => {
      if (this.lastReplan) download('hdnf-replan.json', JSON.stringify({ scenario: this.planned, ...this.lastReplan }, null, 2) + '\n');
    });
    for (const b of document.querySelectorAll<HTMLButtonElement>('#tools button')) {
      b.addEventListener('click', () => this.setTool(b.dataset.tool as Tool));
    }
    for (const c of document.querySelectorAll<HTMLInputElement>('#layers input')) {
      c.addEventListener('change', () => {
        (this.map.layers as unknown as Record<string, boolean>)[c.dataset.layer!] = c.checked;
        this.map.request();
      });
    }
    const alt = $<HTMLInputElement>('alt-slider');
    alt.addEventListener('input', () => {
      this.sliceAlt = Number(alt.value);
      $('alt-value').textContent = `${this.sliceAlt} m`;
      this.refreshSlice();
    });
    for (const b of document.querySelectorAll<HTMLButtonElement>('.tabs button')) {
      b.addEventListener('click', () => this.showTab(b.dataset.tab!));
    }
    $<HTMLSelectElement>('exaggeration').addEventListener('change', (e) => this.view3d.setExaggeration(Number((e.target as HTMLSelectElement).value)));
    $('reset-camera').addEventListener('click', () => this.view3d.resetCamera());
    $('expand-3d').addEventListener('click', () => {
      const card = document.querySelector('.view3d-card')!;
      const on = card.classList.toggle('expanded');
      $('expand-3d').textContent = on ? 'Close' : 'Enlarge';
    });
    window.addEventListener('keydown', (e) => {
      const t = e.target as HTMLElement;
      if (t.closest('input, select, textarea') || e.ctrlKey || e.metaKey || e.altKey) return;
      if (e.key === 'a') this.setTool('add');
      else if (e.key === 's') this.setTool('select');
      else if (e.key === 'd') this.setTool('delete');
      else if ((e.key === 'Delete' || e.key === 'Backspace') && this.selectedTask !== null) {
        e.preventDefault();
        this.deleteTask(this.selectedTask);
      } else if (e.key === 'Escape') {
        document.querySelector('.view3d-card.expanded')?.classList.remove('expanded');
        $('expand-3d').textContent = 'Enlarge';
        this.selectTask(null);
        this.selectStation(null);
      }
    });
    this.drawColorbar();
  }

  async start(): Promise<void> {
    this.setStage('loading', 'loading');
    await init();
    try {
      this.deployerList = await fetchDeployers();
    } catch (e) {
      this.deployerList = [{ name: 'greedy3d', kind: 'builtin', default: true, uses_all_stations: false }];
      console.warn('deployers:', e);
    }
    const sel = $<HTMLSelectElement>('deployer-select');
    sel.replaceChildren();
    for (const d of this.deployerList) sel.add(new Option(d.name + (d.default ? ' (default)' : ''), d.name));
    this.deployer = (this.deployerList.find((d) => d.default) ?? this.deployerList[0])?.name ?? '';
    sel.value = this.deployer;
    this.describeDeployer();
    await this.loadExample(3000);
    this.setStage('idle', 'idle');
  }

  // ---- scenario editing --------------------------------------------------------------------

  async loadExample(area: number): Promise<void> {
    const seed = Math.max(0, Math.floor(Number($<HTMLInputElement>('ex-seed').value) || 0));
    const tasks = Math.max(1, Math.floor(Number($<HTMLInputElement>('ex-tasks').value) || 30));
    try {
      this.setScenario(await exampleScenario(area, seed, tasks));
    } catch (e) {
      this.showProblem(e);
    }
  }

  private async importFile(input: HTMLInputElement): Promise<void> {
    const file = input.files?.[0];
    if (!file) return;
    try {
      const text = await file.text();
      let obj: unknown;
      try {
        obj = JSON.parse(text);
      } catch (e) {
        this.errors.set('input', [{ pointer: '/scenario', detail: `${file.name} is not JSON: ${(e as Error).message}` }]);
        return;
      }
      // A file saved from a job request ({"scenario": ...}) is accepted too.
      const o = obj as Record<string, unknown>;
      this.setScenario(o && typeof o === 'object' && 'scenario' in o && !('tasks' in o) ? o.scenario : obj);
    } finally {
      input.value = '';
    }
  }

  /** Replaces the scenario; the previous plan is dropped. */
  setScenario(obj: unknown): void {
    if (this.job && this.closeStream && !$<HTMLButtonElement>('cancel-button').disabled) {
      // A plan of the previous scenario is still running: stop following it, and cancel it.
      const job = this.job;
      this.closeStream();
      void cancelJob(job).catch(() => {});
      this.running(false);
      this.setStage('previous plan cancelled', 'cancelled', 0);
    }
    this.job = null;
    this.queue = [];
    this.scenario = withDefaults(obj);
    this.dropPlan();
    this.selectedTask = null;
    this.errors.set('server', []);
    this.errors.set('input', []);
    const alt = $<HTMLInputElement>('alt-slider');
    alt.max = String(this.scenario.ecsn.alt_m?.[1] ?? 200);
    alt.step = String(this.scenario.sampling.dh_m || 10);
    this.sliceAlt = clamp(this.scenario.fleet.cruise_alt_m ?? 100, 0, Number(alt.max));
    alt.value = String(this.sliceAlt);
    $('alt-value').textContent = `${this.sliceAlt} m`;
    this.changed('structure', false);
  }

  private edit(path: (string | number)[], value: unknown): void {
    setAt(this.scenario, path, value);
    const key = String(path[0]);
    if (key === 'ecsn' || key === 'sampling') {
      const alt = $<HTMLInputElement>('alt-slider');
      alt.max = String(this.scenario.ecsn.alt_m?.[1] ?? 200);
      alt.step = String(this.scenario.sampling.dh_m || 10);
    }
    this.changed('params');
  }

  private addTask(x: number, y: number): void {
    const id = nextTaskId(this.scenario);
    this.scenario.tasks.push({ id, pos_m: [x, y], payload_kg: 1.0, window_s: [0, 2700] });
    this.selectedTask = this.scenario.tasks.length - 1;
    this.changed('structure');
  }

  private deleteTask(i: number): void {
    if (i < 0 || i >= this.scenario.tasks.length) return;
    this.scenario.tasks.splice(i, 1);
    if (this.selectedTask !== null) this.selectedTask = this.selectedTask === i ? null : this.selectedTask > i ? this.selectedTask - 1 : this.selectedTask;
    this.changed('structure');
  }

  private selectTask(i: number | null): void {
    this.selectedTask = i;
    this.map.selectedTask = i;
    this.table.setSelected(i);
    if (i !== null) this.showTab('tasks');
    this.map.request();
  }

  private setTool(t: Tool): void {
    this.map.tool = t;
    $('mapbox').dataset.tool = t;
    for (const b of document.querySelectorAll<HTMLButtonElement>('#tools button')) b.classList.toggle('active', b.dataset.tool === t);
  }

  /**
   * After an edit. `structure`: tasks added, removed or re-numbered (the table is rebuilt);
   * `tasks`: task values; `params`: anything else.
   */
  private changed(kind: 'structure' | 'tasks' | 'params', markStale = true): void {
    if (markStale && this.planned) this.stale = true;
    $('stale-note').classList.toggle('hidden', !this.stale);
    this.errors.set('server', []);
    this.form.sync(this.scenario);
    if (kind === 'structure') this.table.render(this.scenario, this.assignment());
    this.map.scenario = this.scenario;
    this.map.selectedTask = this.selectedTask;
    // The contours belong to the slice: the planned scenario's thresholds while a plan is shown.
    const ref = this.planned ?? this.scenario;
    this.map.setThresholds(ref.radio.ctrl_sinr_db, ref.radio.backhaul_sinr_db);
    if (kind === 'structure') this.table.setSelected(this.selectedTask);
    this.updateLegend();
    if (!this.planned && kind === 'params') this.refreshSlice();
    else if (!this.planned && kind === 'structure') this.refreshSlice();
    this.map.request();
    this.update3d();
    this.scheduleValidate();
  }

  private scheduleValidate(): void {
    clearTimeout(this.validateTimer);
    this.validateTimer = window.setTimeout(() => this.validate(), 120);
  }

  /** Validates with the server's rules (WASM); returns the errors, also shown at their fields. */
  private validate(): FieldProblem[] {
    clearTimeout(this.validateTimer);
    let list: FieldProblem[];
    try {
      list = (JSON.parse(validate_scenario(scenarioJson(this.scenario))) as FieldProblem[]).map((p) => ({
        pointer: scenarioPointer(p.pointer),
        detail: p.detail,
      }));
    } catch (e) {
      list = [{ pointer: '/scenario', detail: String(e) }];
    }
    this.errors.set('local', list);
    return list;
  }

  // ---- planning ----------------------------------------------------------------------------

  private setStage(stage: string, status: string, progress?: number): void {
    $('stage-name').textContent = stage;
    const st = $('status');
    st.textContent = status;
    st.className = `status ${status}`;
    if (progress !== undefined) {
      const pct = Math.round(clamp(progress, 0, 1) * 100);
      $('progress-fill').style.width = `${pct}%`;
      $('progress-bar').setAttribute('aria-valuenow', String(pct));
    }
    const bar = $('progress-bar');
    bar.classList.toggle('failed', status === 'failed');
    bar.classList.toggle('cancelled', status === 'cancelled');
  }

  private running(on: boolean): void {
    $<HTMLButtonElement>('plan-button').disabled = on;
    $<HTMLButtonElement>('cancel-button').disabled = !on;
  }

  async plan(): Promise<void> {
    if (this.errors.count('input') > 0) {
      this.errors.revealFirst();
      this.setStage('fix the highlighted fields', 'invalid', 0);
      return;
    }
    const problems = this.validate();
    if (problems.length) {
      this.errors.revealFirst();
      this.setStage(`${problems.length} problem${problems.length > 1 ? 's' : ''} in the scenario`, 'invalid', 0);
      return;
    }
    this.closeStream?.();
    this.queue = [];
    this.running(true);
    this.setStage('submitting', 'submitting', 0.01);
    const snapshot = structuredClone(this.scenario);
    let job: JobView;
    try {
      job = await submitJob(snapshot, { deployer: this.deployer || undefined, strict: this.strict, local_search: this.localSearch });
    } catch (e) {
      this.running(false);
      this.showProblem(e);
      return;
    }
    this.job = job;
    this.dropPlan();
    this.planned = snapshot;
    this.stale = false;
    $('stale-note').classList.add('hidden');
    this.setStage('queued', job.status, 0.02);
    this.closeStream = followJob(
      job,
      (ev) => {
        this.queue.push(ev);
        void this.play();
      },
      (why) => {
        this.running(false);
        this.setStage(why, 'failed');
      },
    );
  }

  private showProblem(e: unknown): void {
    if (e instanceof ProblemError) {
      if (e.errors.length) {
        this.errors.set('server', e.errors);
        this.errors.revealFirst();
      } else this.errors.set('server', [{ pointer: '/scenario', detail: `${e.status} ${e.title}: ${e.detail}` }]);
      this.setStage(`rejected: ${e.status} ${e.title}`, 'rejected', 0);
    } else {
      this.setStage(`error: ${String(e)}`, 'error', 0);
    }
  }

  private async cancel(): Promise<void> {
    if (!this.job) return;
    try {
      await cancelJob(this.job);
      $('stage-name').textContent = 'cancelling…';
    } catch (e) {
      console.warn('cancel:', e);
    }
  }

  /** Plays the queued events in order; deployment snapshots stay on screen a moment each. */
  private async play(): Promise<void> {
    if (this.playing) return;
    this.playing = true;
    try {
      while (this.queue.length) {
        const ev = this.queue.shift()!;
        await this.onEvent(ev);
        if (ev.event === 'deploy_snapshot') {
          const left = this.queue.filter((q) => q.event === 'deploy_snapshot').length;
          await new Promise((r) => setTimeout(r, left > 40 ? SNAPSHOT_MS / 2 : SNAPSHOT_MS));
        }
      }
    } finally {
      this.playing = false;
    }
  }

  private async onEvent(ev: JobEvent): Promise<void> {
    const job = this.job;
    if (!job || ev.job_id !== job.id || !this.planned) return;
    const s = this.planned;
    const d = ev.data;
    switch (ev.event) {
      case 'accepted':
        this.setStage('Stage One: assigning tasks', 'running', 0.04);
        break;
      case 'stage_one': {
        const routes = (d.routes as number[][]) ?? [];
        this.streamRoutes(routes, (d.unassigned as { id: number }[]) ?? []);
        this.setStage('Deploying UAV-BSs', 'running', 0.15);
        break;
      }
      case 'deploy_snapshot': {
        const step = Number(d.step ?? 0);
        this.showStreamStations(d.bs as Vec3[]);
        this.setStage(`Deploying UAV-BSs: step ${step + 1}`, 'running', 0.15 + 0.45 * Math.min(1, (step + 1) / Math.max(1, s.ecsn.max_bs)));
        break;
      }
      case 'deployed':
        this.showStreamStations(d.bs as Vec3[]);
        this.setStage('Pruning stations (Algorithm 3)', 'running', 0.62);
        break;
      case 'pruned':
        this.showStreamStations(d.bs as Vec3[]);
        this.setStage('3D A* trajectories', 'running', 0.66);
        break;
      case 'trajectory': {
        const u = d.uav as UavOut;
        const view = this.view ?? { deployment: { bs: this.streamBs ?? [], reaches_depot: [], links: [] }, uavs: [], metrics: null };
        view.uavs = [...view.uavs.filter((x) => x.id !== u.id), u].sort((a, b) => a.id - b.id);
        this.view = view;
        this.showView();
        this.setStage(`3D A* trajectories: ${view.uavs.length}/${s.fleet.uavs}`, 'running', 0.66 + 0.28 * (view.uavs.length / Math.max(1, s.fleet.uavs)));
        break;
      }
      case 'metrics':
        if (this.view) this.view.metrics = d.metrics as Metrics;
        this.metrics.show(d.metrics as Metrics);
        this.setStage('Fetching the result', 'running', 0.97);
        break;
      case 'done': {
        try {
          const result = await fetchResult(job);
          if (this.job !== job) return; // another scenario was loaded meanwhile
          this.applyResult(result);
          this.setStage('Done', 'done', 1);
        } catch (e) {
          this.setStage(`result: ${String(e)}`, 'failed', 1);
        }
        this.running(false);
        break;
      }
      case 'failed':
        this.running(false);
        this.setStage(`failed: ${String(d.error ?? '')}`, 'failed', 1);
        break;
      case 'cancelled':
        this.running(false);
        this.setStage('cancelled by request', 'cancelled');
        break;
    }
  }

  /** Stage One's routes, before any trajectory: the tasks take their UAV's colour. */
  private streamRoutes(routes: number[][], unassigned: { id: number }[]): void {
    const colour = new Map<number, string>();
    routes.forEach((r, k) => r.forEach((id) => colour.set(id, uavColour(k))));
    this.map.taskColour = colour;
    this.map.failedTasks = new Set(unassigned.map((u) => u.id));
    this.table.setAssignment(this.scenario, this.assignmentFromRoutes(routes));
    this.map.request();
  }

  private showStreamStations(bs: Vec3[]): void {
    this.streamBs = bs;
    this.map.stations = bs;
    this.map.reaches = [];
    this.map.links = [];
    this.map.provisional = true;
    this.refreshSlice();
    this.update3d();
  }

  private applyResult(result: PlanResult): void {
    this.result = result;
    this.streamBs = null;
    this.map.provisional = false;
    this.view = { deployment: result.deployment, uavs: result.uavs, metrics: result.metrics };
    this.replanner?.free();
    this.replanner = null;
    this.dragActive = false;
    try {
      this.replanner = new Replanner(
        scenarioJson(this.planned!),
        JSON.stringify(result.deployment.bs),
        JSON.stringify(result.uavs.map((u) => u.tasks)),
      );
    } catch (e) {
      console.warn('Replanner:', e);
      $('replan-stats').textContent = `(re-planning unavailable: ${String(e)})`;
    }
    this.selectedStation = null;
    this.renderStationPane();
    // The session's re-plan statistics are kept; "last" belongs to the previous plan.
    $('replan-ms').textContent = '–';
    this.showView();
    this.metrics.show(result.metrics);
    const unassigned = result.unassigned ?? [];
    $('unassigned').textContent = unassigned.length ? `Unassigned by Stage One: ${unassigned.map((u) => `${u.id} (${u.reason})`).join(', ')}` : '';
    $<HTMLButtonElement>('dl-result').disabled = false;
    const rec = $<HTMLAnchorElement>('dl-recording');
    if (this.job) rec.href = this.job.links.recording;
    rec.classList.remove('disabled');
    rec.removeAttribute('aria-disabled');
    this.refreshSlice();
    this.showTab('uavs');
  }

  private dropPlan(): void {
    this.dragActive = false;
    this.replanner?.free();
    this.replanner = null;
    this.result = null;
    this.view = null;
    this.planned = null;
    this.streamBs = null;
    this.lastReplan = null;
    this.stale = false;
    this.selectedStation = null;
    $('stale-note').classList.add('hidden');
    this.map.stations = [];
    this.map.reaches = [];
    this.map.links = [];
    this.map.routes = [];
    this.map.taskColour = new Map();
    this.map.failedTasks = new Set();
    this.map.provisional = false;
    this.map.selectedStation = null;
    this.metrics.show(null);
    renderUavTable($('uav-table') as HTMLTableElement, null, []);
    $('unassigned').textContent = '';
    $<HTMLButtonElement>('dl-result').disabled = true;
    $<HTMLButtonElement>('dl-replan').disabled = true;
    const rec = $<HTMLAnchorElement>('dl-recording');
    rec.removeAttribute('href');
    rec.classList.add('disabled');
    rec.setAttribute('aria-disabled', 'true');
    this.renderStationPane();
  }

  // ---- views -------------------------------------------------------------------------------

  private assignmentFromRoutes(routes: number[][]): Map<number, { colour: string; uav: number }> {
    const m = new Map<number, { colour: string; uav: number }>();
    routes.forEach((r, k) => r.forEach((id) => m.set(id, { colour: uavColour(k), uav: k })));
    return m;
  }

  private assignment(): Map<number, { colour: string; uav: number }> {
    return this.view ? this.assignmentFromRoutes(this.view.uavs.map((u) => u.tasks)) : new Map();
  }

  /**
   * Outage marks per UAV and trajectory segment, from the simulation itself: a segment is marked
   * when one of the UAV's outage slots (`outage_intervals_s`, slot k at t = k s) falls within
   * its time span. The model is not re-implemented here.
   */
  private outageFlags(): boolean[][] {
    if (!this.view) return [];
    return this.view.uavs.map((u) => {
      const iv = u.outage_intervals_s ?? [];
      const flags: boolean[] = [];
      for (let i = 0; i + 1 < u.trajectory.length; i++) {
        const t0 = u.trajectory[i][3];
        const t1 = u.trajectory[i + 1][3];
        flags.push(iv.some(([a, b]) => a <= t1 && b >= t0 && Math.ceil(Math.max(a, t0)) <= Math.min(b, t1)));
      }
      return flags;
    });
  }

  private outage: boolean[][] = [];

  /** Draws the current plan (server result, streamed part, or re-plan). */
  private showView(): void {
    const v = this.view;
    if (!v) return;
    this.outage = this.outageFlags();
    const colours = v.uavs.map((_, k) => uavColour(k));
    this.map.stations = v.deployment.bs;
    this.map.reaches = v.deployment.reaches_depot ?? [];
    this.map.links = v.deployment.links ?? [];
    this.map.routes = v.uavs.map<RouteView>((u, k) => ({
      colour: colours[k],
      pts: u.trajectory.map((p) => [p[0], p[1]] as [number, number]),
      outage: this.outage[k] ?? [],
    }));
    const colour = new Map<number, string>();
    const failed = new Set<number>((this.result?.unassigned ?? []).map((u) => u.id));
    v.uavs.forEach((u, k) => {
      u.tasks.forEach((id) => colour.set(id, colours[k]));
      u.failed.forEach((id) => failed.add(id));
    });
    if (colour.size) this.map.taskColour = colour;
    this.map.failedTasks = failed;
    this.map.selectedStation = this.selectedStation;
    this.map.request();
    renderUavTable($('uav-table') as HTMLTableElement, v.uavs, colours);
    this.table.setAssignment(this.scenario, this.assignment());
    this.update3d();
  }

  private update3d(): void {
    const v = this.view;
    this.view3d.update({
      scenario: this.planned && !this.stale ? this.planned : this.scenario,
      stations: v?.deployment.bs ?? this.streamBs ?? [],
      reaches: v?.deployment.reaches_depot ?? [],
      links: v?.deployment.links ?? [],
      uavs: v?.uavs ?? [],
      colours: (v?.uavs ?? []).map((_, k) => uavColour(k)),
      outage: this.outage,
      taskColour: this.map.taskColour,
      selectedStation: this.selectedStation,
    });
  }

  /** Recomputes the heatmap slice for the current stations and altitude. */
  private refreshSlice(): void {
    let values: Float32Array | null = null;
    const s = this.replanner && this.planned ? this.planned : this.scenario;
    try {
      if (this.replanner) values = this.replanner.sinr_slice(this.sliceAlt, SLICE_N);
      else values = sinr_slice(scenarioJson(s), JSON.stringify(this.streamBs ?? this.view?.deployment.bs ?? []), this.sliceAlt, SLICE_N);
    } catch (e) {
      // An invalid scenario (being edited): keep the last heatmap.
      console.debug('sinr_slice:', e);
      return;
    }
    this.setSlice(values, s);
  }

  private setSlice(values: Float32Array, s: Scenario): void {
    this.map.setThresholds(s.radio.ctrl_sinr_db, s.radio.backhaul_sinr_db);
    this.map.setSlice({ values, n: SLICE_N, W: s.area_m[0], H: s.area_m[1], alt: this.sliceAlt });
    this.view3d.setSlice(this.map.heatCanvas(), this.sliceAlt);
  }

  private drawColorbar(): void {
    const cv = $<HTMLCanvasElement>('colorbar');
    const c = cv.getContext('2d')!;
    for (let i = 0; i < 256; i++) {
      c.fillStyle = lutCss(i / 255);
      c.fillRect(i, 0, 1, cv.height);
    }
  }

  private updateLegend(): void {
    const s = this.planned ?? this.scenario;
    const g = s.radio.ctrl_sinr_db;
    const bh = s.radio.backhaul_sinr_db;
    const [lo, hi] = sinrRange(g);
    const ticks = $('colorbar-ticks');
    ticks.replaceChildren();
    const pos = (v: number) => `${((v - lo) / (hi - lo)) * 256}px`;
    for (let v = Math.ceil(lo / 10) * 10; v <= hi; v += 10) {
      const t = document.createElement('span');
      t.style.left = pos(v);
      t.textContent = String(v);
      ticks.appendChild(t);
    }
    $('cb-gamma').style.left = pos(g);
    $('cb-bh').style.left = pos(bh);
    $('key-gamma').textContent = `${g} dB`;
    $('key-backhaul').textContent = `${bh} dB`;
  }

  private showTab(name: string): void {
    for (const b of document.querySelectorAll<HTMLButtonElement>('.tabs button')) b.classList.toggle('active', b.dataset.tab === name);
    for (const p of document.querySelectorAll<HTMLElement>('.tabpane')) p.classList.toggle('hidden', p.dataset.pane !== name);
  }

  // ---- interactive re-planning ---------------------------------------------------------------

  private selectStation(i: number | null): void {
    this.selectedStation = i;
    this.map.selectedStation = i;
    this.map.request();
    this.renderStationPane();
    if (i !== null) this.showTab('station');
    this.update3d();
  }

  private renderStationPane(): void {
    const pane = $('station-pane');
    const i = this.selectedStation;
    const q = i !== null ? this.view?.deployment.bs[i] : undefined;
    if (i === null || !q || !this.planned) {
      pane.innerHTML = '<p class="hint">After a plan, select a station on the map (or drag it) to move it. The mouse wheel over a station changes its altitude.</p>';
      return;
    }
    const [hmin, hmax] = this.planned.ecsn.alt_m;
    const reaches = this.view?.deployment.reaches_depot?.[i] !== false;
    pane.innerHTML = `
      <h2>Station S${i}</h2>
      <div class="field"><label for="st-x">x (m)</label><input id="st-x" data-testid="station-x" type="number" step="10" value="${q[0].toFixed(1)}"></div>
      <div class="field"><label for="st-y">y (m)</label><input id="st-y" data-testid="station-y" type="number" step="10" value="${q[1].toFixed(1)}"></div>
      <div class="field"><label for="st-h">altitude h (m)</label><input id="st-h" data-testid="station-h" type="number" step="5" min="${hmin}" max="${hmax}" value="${q[2].toFixed(1)}"></div>
      <div class="field"><label for="st-hr">altitude</label><input id="st-hr" data-testid="station-h-slider" type="range" step="1" min="${hmin}" max="${hmax}" value="${q[2]}"></div>
      <div class="facts">${reaches ? 'A backhaul path joins it to the depot.' : 'No backhaul path to the depot: it relays no C2.'}</div>`;
    const read = () => ({ x: Number($<HTMLInputElement>('st-x').value), y: Number($<HTMLInputElement>('st-y').value), h: Number($<HTMLInputElement>('st-h').value) });
    for (const id of ['st-x', 'st-y', 'st-h']) {
      $<HTMLInputElement>(id).addEventListener('change', () => {
        const p = read();
        if ([p.x, p.y, p.h].every(Number.isFinite)) this.requestReplan({ i, ...p }, true);
      });
    }
    const slider = $<HTMLInputElement>('st-hr');
    const fromSlider = (done: boolean) => {
      const cur = this.view!.deployment.bs[i];
      this.requestReplan({ i, x: cur[0], y: cur[1], h: Number(slider.value) }, done);
    };
    slider.addEventListener('input', () => fromSlider(false));
    slider.addEventListener('change', () => fromSlider(true));
  }

  /** Updates the station pane's values in place (the pane is not rebuilt while dragging). */
  private syncStationPane(): void {
    const i = this.selectedStation;
    const q = i !== null ? this.view?.deployment.bs[i] : undefined;
    const x = document.getElementById('st-x') as HTMLInputElement | null;
    if (!q || !x) return;
    const set = (id: string, v: number) => {
      const el = $<HTMLInputElement>(id);
      if (document.activeElement !== el) el.value = v.toFixed(1);
    };
    set('st-x', q[0]);
    set('st-y', q[1]);
    set('st-h', q[2]);
    const r = $<HTMLInputElement>('st-hr');
    if (document.activeElement !== r) r.value = String(q[2]);
  }

  /**
   * Coalesces moves to one re-plan per animation frame. While a drag goes on (`done` false)
   * the module's drag step is used where it has one (`drag_station`: eq. 33's S_max is held
   * from before the drag); `done` ends the drag (`end_drag`, which makes the result exact).
   * Without those, every step is a `move_station`.
   */
  private requestReplan(m: StationMove, done: boolean): void {
    if (!this.replanner) return;
    this.pendingMove = m;
    if (done) this.pendingEnd = true;
    this.scheduleReplan();
  }

  private requestEndDrag(): void {
    if (!this.replanner || !this.dragActive) return;
    this.pendingEnd = true;
    this.scheduleReplan();
  }

  private scheduleReplan(): void {
    if (this.replanFrame) return;
    this.replanFrame = requestAnimationFrame(() => {
      this.replanFrame = 0;
      const next = this.pendingMove;
      const end = this.pendingEnd;
      this.pendingMove = null;
      this.pendingEnd = false;
      if (next) this.replanNow(end && !this.dragActive ? 'move' : 'drag', next);
      if (end && this.dragActive) this.replanNow('end', null);
    });
  }

  /** One timed re-plan: the WASM work (the station move, then `sinr_slice`). */
  private replanNow(kind: ReplanKind, m: StationMove | null): void {
    const rp = this.replanner;
    if (!rp || !this.planned) return;
    const drag = rp as unknown as DragApi;
    const canDrag = typeof drag.drag_station === 'function' && typeof drag.end_drag === 'function';
    let json: string;
    let values: Float32Array;
    const t0 = performance.now();
    try {
      if (kind === 'end') {
        json = drag.end_drag!();
        this.dragActive = false;
      } else if (kind === 'drag' && canDrag) {
        json = drag.drag_station!(m!.i, m!.x, m!.y, m!.h);
        this.dragActive = true;
      } else {
        json = rp.move_station(m!.i, m!.x, m!.y, m!.h);
      }
      values = rp.sinr_slice(this.sliceAlt, SLICE_N);
    } catch (e) {
      this.dragActive = false;
      $('replan-stats').textContent = `(re-plan failed: ${String(e)})`;
      return;
    }
    const ms = performance.now() - t0;
    const r = JSON.parse(json) as ReplanResult;
    this.replanTimes.push(ms);
    this.replanLog.push({ kind: kind === 'drag' && !canDrag ? 'move' : kind, move: m ? { ...m } : undefined, ms, ...r.stats });
    this.lastReplan = r;
    $<HTMLButtonElement>('dl-replan').disabled = false;
    this.view = { deployment: r.deployment, uavs: r.uavs, metrics: r.metrics };
    this.setSlice(values, this.planned);
    this.showView();
    this.metrics.show(r.metrics, this.result?.metrics ?? null);
    this.syncStationPane();
    $('replan-ms').textContent = ms.toFixed(1);
    const t = this.replanTimes;
    const st = r.stats as ReplanResult['stats'] & { reason?: string };
    $('replan-stats').textContent =
      `session: last ${ms.toFixed(1)} · median ${median(t).toFixed(1)} · max ${Math.max(...t).toFixed(1)} ms over ${t.length} re-plans` +
      ` · last re-ran ${st.legs_replanned}/${st.legs_total} legs${st.full_rebuild ? ` (full rebuild${st.reason ? ': ' + st.reason : ''})` : ''}`;
  }

  // ---- test hooks ----------------------------------------------------------------------------

  testHooks() {
    return {
      stationScreenPos: (i: number) => this.map.stationClientPos(i),
      /** Client coordinates of the map point (x, y) in metres. */
      mapClientPos: (x: number, y: number) => {
        const r = this.map.canvas.getBoundingClientRect();
        const [sx, sy] = this.map.toScreen(x, y);
        return { x: r.left + sx, y: r.top + sy };
      },
      replanTimes: () => [...this.replanTimes],
      /** Each re-plan: its kind (drag step, move, end of drag), time and the module's stats. */
      replanLog: () => this.replanLog.map((e) => ({ ...e })),
      /** The altitude of the heatmap slice, m. */
      sliceAlt: () => this.sliceAlt,
      scenario: () => structuredClone(this.scenario),
      setScenario: (obj: unknown) => this.setScenario(obj),
      /** Outage slots in the result, and the segments marked for them. */
      outageCheck: () => ({
        slots: this.view?.uavs.reduce((a, u) => a + u.outage_slots, 0) ?? 0,
        intervals: this.view?.uavs.reduce((a, u) => a + (u.outage_intervals_s ?? []).length, 0) ?? 0,
        marked: this.outage.reduce((a, f) => a + f.filter(Boolean).length, 0),
      }),
      outageSegments: () => this.outage.reduce((a, f) => a + f.filter(Boolean).length, 0),
      stationCount: () => this.view?.deployment.bs.length ?? 0,
      /**
       * Times a drag of station `i` out by `steps` steps of (dx, dy) m and back, on a fresh
       * re-planner of the current plan, with nothing drawn in between: the WASM cost alone, for
       * comparison with the times measured while the page redraws.
       */
      benchDrag: (i: number, steps: number, dx: number, dy: number) => {
        if (!this.planned || !this.result) return [];
        const r = this.result;
        const rp = new Replanner(scenarioJson(this.planned), JSON.stringify(r.deployment.bs), JSON.stringify(r.uavs.map((u) => u.tasks)));
        const q = r.deployment.bs[i];
        const ks = [...Array(steps).keys()].map((k) => k + 1);
        const out: { ms: number; legs: number }[] = [];
        for (const k of [...ks, ...ks.reverse().slice(1), 0]) {
          const t0 = performance.now();
          const st = JSON.parse(rp.drag_station(i, q[0] + dx * k, q[1] + dy * k, q[2])).stats;
          out.push({ ms: performance.now() - t0, legs: st.legs_replanned });
        }
        rp.free();
        return out;
      },
    };
  }
}

const app = new App();
(window as unknown as { hdnfTest: ReturnType<App['testHooks']> }).hdnfTest = app.testHooks();
app.start().catch((e) => {
  console.error(e);
  const st = document.getElementById('stage-name');
  if (st) st.textContent = `start-up failed: ${String(e)}`;
});
