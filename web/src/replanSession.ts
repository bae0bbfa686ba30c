// Interactive re-planning: the WASM re-planner of the plan on screen, the coalescing of station
// moves (one re-plan per animation frame, a drag's steps then its end), and the session's
// timings.

import { clamp, type PlanResult, type ReplanResult, type Scenario, type StationMove, type Vec2, type Vec3 } from './model';
import { Replanner, replaySession as replayInWasm, type ReplanStep, type SessionMove } from './wasm';

export type ReplanKind = 'drag' | 'move' | 'end';

export interface ReplanLogEntry {
  kind: ReplanKind;
  /** The move (station and position, m); none for the end of a drag. */
  move?: StationMove;
  ms: number;
  legs_total: number;
  legs_replanned: number;
  full_rebuild: boolean;
  reason?: string;
}

export interface ReplanEvents {
  /** A re-plan: its result, the heatmap slice after it, its time and the session's summary line. */
  replanned(r: ReplanResult, slice: Float32Array, ms: number, summary: string): void;
  failed(e: unknown): void;
}

function median(xs: number[]): number {
  if (!xs.length) return NaN;
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
}

export class ReplanSession {
  private replanner: Replanner | null = null;
  /** The last re-plan of the current plan. */
  last: ReplanResult | null = null;
  private times: number[] = [];
  private log: ReplanLogEntry[] = [];
  private pendingMove: StationMove | null = null;
  private pendingEnd = false;
  private dragActive = false;
  private wheelTimer = 0;
  private frame = 0;

  /** `sliceAlt` gives the heatmap's altitude at the time of each re-plan; the slice is n × n. */
  constructor(
    private sliceAlt: () => number,
    private sliceN: number,
    private events: ReplanEvents,
  ) {}

  get active(): boolean {
    return this.replanner !== null;
  }

  /** A re-planner for a new result (the previous one goes; the session's timings are kept). Throws. */
  start(planned: Scenario, result: PlanResult): void {
    this.replanner?.free();
    this.replanner = null;
    this.dragActive = false;
    this.replanner = new Replanner(planned, result.deployment.bs, result.uavs.map((u) => u.tasks));
  }

  /** No plan any more. */
  drop(): void {
    this.dragActive = false;
    this.replanner?.free();
    this.replanner = null;
    this.last = null;
  }

  /** The heatmap slice of the re-planner's stations; null without one. */
  slice(altM: number): Float32Array | null {
    return this.replanner ? this.replanner.sinrSlice(altM, this.sliceN) : null;
  }

  /**
   * Coalesces moves to one re-plan per animation frame. While a drag goes on (`done` false)
   * each step is a `dragStation` (eq. 33's S_max is held from before the drag); `done` ends the
   * drag (`endDrag`, which makes the result exact). A lone move is a `moveStation`.
   */
  request(m: StationMove, done: boolean): void {
    if (!this.replanner) return;
    this.pendingMove = m;
    if (done) this.pendingEnd = true;
    this.schedule();
  }

  /**
   * A wheel step of `d` m over station `i` (now at `cur`), within the altitude range `alt`.
   * Steps within one frame add up; a run of steps is one drag, which ends when the wheel rests.
   */
  wheel(i: number, d: number, cur: Vec3, alt: Vec2): void {
    const p = this.pendingMove?.i === i ? this.pendingMove : { i, x: cur[0], y: cur[1], h: cur[2] };
    this.request({ ...p, h: clamp(p.h + d, alt[0], alt[1]) }, false);
    clearTimeout(this.wheelTimer);
    this.wheelTimer = window.setTimeout(() => this.requestEnd(), 350);
  }

  private requestEnd(): void {
    if (!this.replanner || !this.dragActive) return;
    this.pendingEnd = true;
    this.schedule();
  }

  private schedule(): void {
    if (this.frame) return;
    this.frame = requestAnimationFrame(() => {
      this.frame = 0;
      const next = this.pendingMove;
      const end = this.pendingEnd;
      this.pendingMove = null;
      this.pendingEnd = false;
      if (next) this.run(end && !this.dragActive ? 'move' : 'drag', next);
      if (end && this.dragActive) this.run('end', null);
    });
  }

  /** One timed re-plan: the WASM work (the station move, then the slice). */
  private run(kind: ReplanKind, m: StationMove | null): void {
    const rp = this.replanner;
    if (!rp) return;
    let step: ReplanStep;
    try {
      step = rp.step(kind === 'end' || !m ? { kind: 'end' } : { kind, move: m }, this.sliceAlt(), this.sliceN);
    } catch (e) {
      this.dragActive = false;
      this.events.failed(e);
      return;
    }
    if (kind === 'end') this.dragActive = false;
    else if (kind === 'drag') this.dragActive = true;
    const { result: r, slice, ms } = step;
    this.times.push(ms);
    this.log.push({ kind, move: m ? { ...m } : undefined, ms, ...r.stats });
    this.last = r;
    const t = this.times;
    const st = r.stats;
    const summary =
      `session: last ${ms.toFixed(1)} · median ${median(t).toFixed(1)} · max ${Math.max(...t).toFixed(1)} ms over ${t.length} re-plans` +
      ` · last re-ran ${st.legs_replanned}/${st.legs_total} legs${st.full_rebuild ? ` (full rebuild${st.reason ? ': ' + st.reason : ''})` : ''}`;
    this.events.replanned(r, slice, ms, summary);
  }

  /** Every re-plan time of the session, ms. */
  replanTimes(): number[] {
    return [...this.times];
  }

  /** Each re-plan of the session: its kind, move, time and the module's stats. */
  replanLog(): ReplanLogEntry[] {
    return this.log.map((e) => ({ ...e }));
  }
}

/**
 * Times a drag of station `i` out by `steps` steps of (dx, dy) m and back, on a fresh re-planner
 * of a plan, with nothing drawn in between: the WASM cost alone.
 */
export function benchDrag(planned: Scenario, r: PlanResult, i: number, steps: number, dx: number, dy: number): { ms: number; legs: number }[] {
  const rp = new Replanner(planned, r.deployment.bs, r.uavs.map((u) => u.tasks));
  const q = r.deployment.bs[i];
  const ks = [...Array(steps).keys()].map((k) => k + 1);
  const out: { ms: number; legs: number }[] = [];
  for (const k of [...ks, ...ks.reverse().slice(1), 0]) {
    const t0 = performance.now();
    const st = rp.dragStation({ i, x: q[0] + dx * k, y: q[1] + dy * k, h: q[2] }).stats;
    out.push({ ms: performance.now() - t0, legs: st.legs_replanned });
  }
  rp.free();
  return out;
}

export type { SessionMove };

/**
 * Replays a recorded session's moves on fresh re-planners of the plan `r`, `rounds` times, and
 * gives each step's fastest time (the move, then the heatmap slice at `altM`, as the page times
 * a re-plan) and its legs re-planned: the re-plan benchmark, in the page's own module, with
 * nothing drawn in between (the module's `replay_session`, which wasm-core/bench/session.mjs
 * runs on node).
 */
export function replaySession(planned: Scenario, r: PlanResult, moves: readonly SessionMove[], altM: number, rounds: number): { ms: number; legs: number }[] {
  return replayInWasm(planned, r.deployment.bs, r.uavs.map((u) => u.tasks), moves, altM, Math.max(1, rounds));
}
