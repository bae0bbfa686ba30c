// The plan on screen: the planned scenario and its result (server result, the streamed part of
// one, or a re-plan), drawn on the map, in 3D, in the tables and the metrics; the heatmap slice
// and its legend; the selected station.

import type { JobView } from './api';
import { lutCss, sinrRange, uavColour } from './colormap';
import type { MapView, RouteView } from './map2d';
import {
  clamp,
  type Assignment, type Metrics, type PlanResult, type PlanState, type ReplanResult, type Scenario, type UavOut, type Vec3,
} from './model';
import type { PlaybackPanel } from './playback';
import { renderUavTable, type MetricsPanel } from './results';
import type { ReplanSession } from './replanSession';
import { renderStationPane, syncStationPane } from './stationPane';
import { $, showTab } from './ui';
import type { View3D } from './view3d';
import { sinrSlice } from './wasm';

/** Resolution of the heatmap slice (n × n samples). */
export const SLICE_N = 100;

export type ChangeKind = 'structure' | 'tasks' | 'params';

export interface PlanViewDeps {
  map: MapView;
  view3d: View3D;
  metrics: MetricsPanel;
  replan: ReplanSession;
  playback: PlaybackPanel;
  /** The scenario being edited. */
  editing(): Scenario;
  /** Shows which UAV serves each task (in the task table). */
  showAssignment(a: Assignment): void;
}

export function assignmentFromRoutes(routes: number[][]): Assignment {
  const m: Assignment = new Map();
  routes.forEach((r, k) => r.forEach((id) => m.set(id, { colour: uavColour(k), uav: k })));
  return m;
}

export class PlanView {
  private _planned: Scenario | null = null;
  private _result: PlanResult | null = null;
  private view: PlanState | null = null;
  private streamBs: Vec3[] | null = null;
  private outage: boolean[][] = [];
  private stale = false;
  private selectedStation: number | null = null;
  private _sliceAlt = 100;

  constructor(private d: PlanViewDeps) {}

  /** The scenario of the plan shown (a snapshot taken when it was submitted). */
  get planned(): Scenario | null {
    return this._planned;
  }

  get result(): PlanResult | null {
    return this._result;
  }

  /** The altitude of the heatmap slice, m. */
  get sliceAlt(): number {
    return this._sliceAlt;
  }

  stationAt(i: number): Vec3 | undefined {
    return this.view?.deployment.bs[i];
  }

  stationCount(): number {
    return this.view?.deployment.bs.length ?? 0;
  }

  /** Stations drawn as pruned, and how many the result removed. */
  prunedCheck(): { drawn: number; removed: number } {
    return { drawn: this.d.map.pruned.length, removed: this._result?.deployment.pruned_bs?.length ?? 0 };
  }

  /** Outage slots in the result, and the segments marked for them. */
  outageCheck(): { slots: number; intervals: number; marked: number } {
    return {
      slots: this.view?.uavs.reduce((a, u) => a + u.outage_slots, 0) ?? 0,
      intervals: this.view?.uavs.reduce((a, u) => a + (u.outage_intervals_s ?? []).length, 0) ?? 0,
      marked: this.outageSegments(),
    };
  }

  outageSegments(): number {
    return this.outage.reduce((a, f) => a + f.filter(Boolean).length, 0);
  }

  assignment(): Assignment {
    return this.view ? assignmentFromRoutes(this.view.uavs.map((u) => u.tasks)) : new Map();
  }

  // ---- the scenario and the slice ----------------------------------------------------------

  /** After an edit of the scenario (`markStale`: the plan shown no longer matches it). */
  edited(kind: ChangeKind, markStale: boolean): void {
    if (markStale && this._planned) this.stale = true;
    $('stale-note').classList.toggle('hidden', !this.stale);
    const s = this.d.editing();
    const alt = $<HTMLInputElement>('alt-slider');
    alt.max = String(s.ecsn.alt_m?.[1] ?? 200);
    alt.step = String(s.sampling.dh_m || 10);
    // The contours belong to the slice: the planned scenario's thresholds while a plan is shown.
    const ref = this._planned ?? s;
    this.d.map.setThresholds(ref.radio.ctrl_sinr_db, ref.radio.backhaul_sinr_db);
    this.updateLegend();
    if (!this._planned && kind !== 'tasks') this.refreshSlice();
    this.d.map.request();
    this.update3d();
  }

  /** A new scenario: the slice goes to its cruise altitude. */
  resetSliceAlt(s: Scenario): void {
    const alt = $<HTMLInputElement>('alt-slider');
    alt.max = String(s.ecsn.alt_m?.[1] ?? 200);
    alt.step = String(s.sampling.dh_m || 10);
    this._sliceAlt = clamp(s.fleet.cruise_alt_m ?? 100, 0, Number(alt.max));
    alt.value = String(this._sliceAlt);
    $('alt-value').textContent = `${this._sliceAlt} m`;
  }

  setSliceAlt(v: number): void {
    this._sliceAlt = v;
    $('alt-value').textContent = `${v} m`;
    this.refreshSlice();
  }

  /** Recomputes the heatmap slice for the current stations and altitude. */
  refreshSlice(): void {
    let values: Float32Array | null;
    const s = this.d.replan.active && this._planned ? this._planned : this.d.editing();
    try {
      values = this.d.replan.slice(this._sliceAlt) ?? sinrSlice(s, this.streamBs ?? this.view?.deployment.bs ?? [], this._sliceAlt, SLICE_N);
    } catch (e) {
      // An invalid scenario (being edited): keep the last heatmap.
      console.debug('sinr_slice:', e);
      return;
    }
    this.setSlice(values, s);
  }

  private setSlice(values: Float32Array, s: Scenario): void {
    this.d.map.setThresholds(s.radio.ctrl_sinr_db, s.radio.backhaul_sinr_db);
    this.d.map.setSlice({ values, n: SLICE_N, W: s.area_m[0], H: s.area_m[1], alt: this._sliceAlt });
    this.d.view3d.setSlice(this.d.map.heatCanvas(), this._sliceAlt);
  }

  drawColorbar(): void {
    const cv = $<HTMLCanvasElement>('colorbar');
    const c = cv.getContext('2d')!;
    for (let i = 0; i < 256; i++) {
      c.fillStyle = lutCss(i / 255);
      c.fillRect(i, 0, 1, cv.height);
    }
  }

  private updateLegend(): void {
    const s = this._planned ?? this.d.editing();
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

  // ---- a plan's life -----------------------------------------------------------------------

  /** No plan any more (a new scenario, or a new job). */
  drop(): void {
    const map = this.d.map;
    this.d.replan.drop();
    this._result = null;
    this.view = null;
    this._planned = null;
    this.streamBs = null;
    this.stale = false;
    this.selectedStation = null;
    $('stale-note').classList.add('hidden');
    map.stations = [];
    map.pruned = [];
    map.reaches = [];
    map.links = [];
    map.routes = [];
    map.taskColour = new Map();
    map.failedTasks = new Set();
    map.provisional = false;
    map.selectedStation = null;
    this.d.metrics.show(null);
    renderUavTable($('uav-table') as HTMLTableElement, null, []);
    $('unassigned').textContent = '';
    $<HTMLButtonElement>('dl-result').disabled = true;
    $<HTMLButtonElement>('dl-replan').disabled = true;
    const rec = $<HTMLAnchorElement>('dl-recording');
    rec.removeAttribute('href');
    rec.classList.add('disabled');
    rec.setAttribute('aria-disabled', 'true');
    for (const id of ['dl-geojson', 'dl-missions']) {
      const a = $<HTMLAnchorElement>(id);
      a.removeAttribute('href');
      a.classList.add('disabled');
      a.setAttribute('aria-disabled', 'true');
    }
    this.d.playback.clear();
    this.renderStationPane();
  }

  /** Plays back the plan shown. */
  private loadPlayback(): void {
    const v = this.view;
    if (!v || !this._planned) return;
    this.d.playback.load(this._planned, v.deployment.bs, v.uavs, v.uavs.map((_, k) => uavColour(k)));
  }

  /** A job of `planned` was accepted: the previous plan goes. */
  accept(planned: Scenario): void {
    this.drop();
    this._planned = planned;
    this.stale = false;
    $('stale-note').classList.add('hidden');
  }

  /** Stage One's routes, before any trajectory: the tasks take their UAV's colour. */
  streamRoutes(routes: number[][], unassigned: { id: number }[]): void {
    const colour = new Map<number, string>();
    routes.forEach((r, k) => r.forEach((id) => colour.set(id, uavColour(k))));
    this.d.map.taskColour = colour;
    this.d.map.failedTasks = new Set(unassigned.map((u) => u.id));
    this.d.showAssignment(assignmentFromRoutes(routes));
    this.d.map.request();
  }

  streamStations(bs: Vec3[]): void {
    const map = this.d.map;
    this.streamBs = bs;
    map.stations = bs;
    map.reaches = [];
    map.links = [];
    map.provisional = true;
    this.refreshSlice();
    this.update3d();
  }

  /** The stations the pruning removed, as the job streams them. */
  streamPruned(removed: Vec3[]): void {
    this.d.map.pruned = removed;
    this.d.map.request();
  }

  /** One streamed trajectory; returns the number of UAVs with one. */
  streamTrajectory(u: UavOut): number {
    const view = this.view ?? { deployment: { bs: this.streamBs ?? [], reaches_depot: [], links: [] }, uavs: [], metrics: null };
    view.uavs = [...view.uavs.filter((x) => x.id !== u.id), u].sort((a, b) => a.id - b.id);
    this.view = view;
    this.showView();
    return view.uavs.length;
  }

  streamMetrics(m: Metrics): void {
    if (this.view) this.view.metrics = m;
    this.d.metrics.show(m);
  }

  /** The job's result, and a re-planner for it. */
  applyResult(result: PlanResult, job: JobView | null): void {
    this._result = result;
    this.streamBs = null;
    this.d.map.provisional = false;
    this.view = { deployment: result.deployment, uavs: result.uavs, metrics: result.metrics };
    try {
      this.d.replan.start(this._planned!, result);
    } catch (e) {
      console.warn('Replanner:', e);
      $('replan-stats').textContent = `(re-planning unavailable: ${String(e)})`;
    }
    this.selectedStation = null;
    this.renderStationPane();
    // The session's re-plan statistics are kept; "last" belongs to the previous plan.
    $('replan-ms').textContent = '–';
    this.showView();
    this.d.metrics.show(result.metrics);
    const unassigned = result.unassigned ?? [];
    $('unassigned').textContent = unassigned.length ? `Unassigned by Stage One: ${unassigned.map((u) => `${u.id} (${u.reason})`).join(', ')}` : '';
    $<HTMLButtonElement>('dl-result').disabled = false;
    const rec = $<HTMLAnchorElement>('dl-recording');
    if (job) rec.href = job.links.recording;
    rec.classList.remove('disabled');
    rec.removeAttribute('aria-disabled');
    // The field exports need the scenario on the Earth (geo_origin).
    const geo = this._planned?.geo_origin !== undefined;
    for (const [id, href] of [['dl-geojson', job?.links.geojson], ['dl-missions', job?.links.missions]] as const) {
      const a = $<HTMLAnchorElement>(id);
      if (job && geo && href) {
        a.href = href;
        a.classList.remove('disabled');
        a.removeAttribute('aria-disabled');
      }
      a.title = geo ? '' : 'needs the scenario\'s geo_origin (Scenario → latitude and longitude of the origin)';
    }
    this.loadPlayback();
    this.refreshSlice();
    showTab('uavs');
  }

  /** A re-plan of the re-planner. */
  replanned(r: ReplanResult, slice: Float32Array, ms: number, summary: string): void {
    if (!this._planned) return;
    $<HTMLButtonElement>('dl-replan').disabled = false;
    this.view = { deployment: r.deployment, uavs: r.uavs, metrics: r.metrics };
    this.setSlice(slice, this._planned);
    this.showView();
    this.d.metrics.show(r.metrics, this._result?.metrics ?? null);
    syncStationPane(this.selectedStation !== null ? this.stationAt(this.selectedStation) : undefined);
    $('replan-ms').textContent = ms.toFixed(1);
    $('replan-stats').textContent = summary;
    this.loadPlayback();
  }

  replanFailed(e: unknown): void {
    $('replan-stats').textContent = `(re-plan failed: ${String(e)})`;
  }

  // ---- drawing -----------------------------------------------------------------------------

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

  /** Draws the current plan (server result, streamed part, or re-plan). */
  private showView(): void {
    const v = this.view;
    if (!v) return;
    const map = this.d.map;
    this.outage = this.outageFlags();
    const colours = v.uavs.map((_, k) => uavColour(k));
    map.stations = v.deployment.bs;
    map.pruned = this._result?.deployment.pruned_bs ?? map.pruned;
    map.reaches = v.deployment.reaches_depot ?? [];
    map.links = v.deployment.links ?? [];
    map.routes = v.uavs.map<RouteView>((u, k) => ({
      colour: colours[k],
      pts: u.trajectory.map((p) => [p[0], p[1]] as [number, number]),
      outage: this.outage[k] ?? [],
    }));
    const colour = new Map<number, string>();
    const failed = new Set<number>((this._result?.unassigned ?? []).map((u) => u.id));
    v.uavs.forEach((u, k) => {
      u.tasks.forEach((id) => colour.set(id, colours[k]));
      u.failed.forEach((id) => failed.add(id));
    });
    if (colour.size) map.taskColour = colour;
    map.failedTasks = failed;
    map.selectedStation = this.selectedStation;
    map.request();
    renderUavTable($('uav-table') as HTMLTableElement, v.uavs, colours);
    this.d.showAssignment(this.assignment());
    this.update3d();
  }

  update3d(): void {
    const v = this.view;
    this.d.view3d.update({
      scenario: this._planned && !this.stale ? this._planned : this.d.editing(),
      stations: v?.deployment.bs ?? this.streamBs ?? [],
      reaches: v?.deployment.reaches_depot ?? [],
      links: v?.deployment.links ?? [],
      uavs: v?.uavs ?? [],
      colours: (v?.uavs ?? []).map((_, k) => uavColour(k)),
      outage: this.outage,
      taskColour: this.d.map.taskColour,
      selectedStation: this.selectedStation,
    });
  }

  // ---- the selected station ----------------------------------------------------------------

  selectStation(i: number | null): void {
    this.selectedStation = i;
    this.d.map.selectedStation = i;
    this.d.map.request();
    this.renderStationPane();
    if (i !== null) showTab('station');
    this.update3d();
  }

  private renderStationPane(): void {
    const i = this.selectedStation;
    const q = i !== null ? this.stationAt(i) : undefined;
    const data = i !== null && q && this._planned
      ? { i, q, alt: this._planned.ecsn.alt_m, reaches: this.view?.deployment.reaches_depot?.[i] !== false }
      : null;
    renderStationPane(data, () => (i !== null ? this.stationAt(i) : undefined), (m, done) => this.d.replan.request(m, done));
  }
}
