// The typed façade over the WASM module (wasm-core, built by scripts/build-web.sh into
// src/wasm/). The module takes and returns JSON text; every encoding and decoding of it is here,
// and no other module imports the package.

import init, { Playback as WasmPlayback, Replanner as WasmReplanner, crop_to_area, evaluate as wasmEvaluate, outlines_m, replay_session, resolve_degrees, sinr_slice, to_wgs84, validate_scenario } from './wasm/hdnf_wasm.js';
import type { Evaluation, FieldProblem, ReplanResult, Scenario, StationMove, Vec2, Vec3 } from './model';

/** Loads and instantiates the module; call once before anything else here. */
export async function initWasm(): Promise<void> {
  await init();
}

/**
 * Validates a scenario as the server does: the errors, with RFC 6901 pointers relative to the
 * scenario (none when it is valid).
 */
export function validateScenario(s: Scenario): FieldProblem[] {
  return JSON.parse(validate_scenario(JSON.stringify(s))) as FieldProblem[];
}

/**
 * The best C2 SINR (dB) on an `n × n` grid at `altM` over the depot and the stations `bs` the
 * backhaul joins to it: `value[iy·n + ix]` at the cell centres. Throws on an invalid scenario.
 */
export function sinrSlice(s: Scenario, bs: readonly Vec3[], altM: number, n: number): Float32Array {
  return sinr_slice(JSON.stringify(s), JSON.stringify(bs), altM, n);
}

/** SPEC §12's coverage evaluation of the stations `bs` on a scenario (`hdnf evaluate`). */
export function evaluate(s: Scenario, bs: readonly Vec3[]): Evaluation {
  return JSON.parse(wasmEvaluate(JSON.stringify(s), JSON.stringify({ bs }))) as Evaluation;
}

/** One step of a re-plan: a station move, a drag step (`S_max` held), or the end of a drag. */
export type ReplanOp = { kind: 'move' | 'drag'; move: StationMove } | { kind: 'end' };

export interface ReplanStep {
  result: ReplanResult;
  /** `sinrSlice` for the stations after the step. */
  slice: Float32Array;
  /** The time of the WASM calls (the step, then the slice), ms; decoding the result is not counted. */
  ms: number;
}

/** Fixed Stage One routes (task ids per UAV) on stations that move (`hdnf_core::replan`). */
export class Replanner {
  private inner: WasmReplanner;

  /** Plans every route on the stations `bs`; `routes` are task ids per UAV (`result.uavs[i].tasks`). */
  constructor(s: Scenario, bs: readonly Vec3[], routes: readonly (readonly number[])[]) {
    this.inner = new WasmReplanner(JSON.stringify(s), JSON.stringify(bs), JSON.stringify(routes));
  }

  /** The current state. */
  result(): ReplanResult {
    return JSON.parse(this.inner.result()) as ReplanResult;
  }

  /** Moves a station (clamped into the area and `ecsn.alt_m`) and re-plans. */
  moveStation(m: StationMove): ReplanResult {
    return JSON.parse(this.inner.move_station(m.i, m.x, m.y, m.h)) as ReplanResult;
  }

  /** One step of a drag: as `moveStation`, with eq. 33's `S_max` held from before the drag. */
  dragStation(m: StationMove): ReplanResult {
    return JSON.parse(this.inner.drag_station(m.i, m.x, m.y, m.h)) as ReplanResult;
  }

  /** Ends a drag: `S_max` again, and the legs that it changes re-planned (the result is exact). */
  endDrag(): ReplanResult {
    return JSON.parse(this.inner.end_drag()) as ReplanResult;
  }

  /** `sinrSlice` for the current stations (each source's grid is kept between calls). */
  sinrSlice(altM: number, n: number): Float32Array {
    return this.inner.sinr_slice(altM, n);
  }

  /** One timed step and the slice after it at `altM` (n × n). */
  step(op: ReplanOp, altM: number, n: number): ReplanStep {
    const t0 = performance.now();
    const json =
      op.kind === 'end'
        ? this.inner.end_drag()
        : op.kind === 'drag'
          ? this.inner.drag_station(op.move.i, op.move.x, op.move.y, op.move.h)
          : this.inner.move_station(op.move.i, op.move.x, op.move.y, op.move.h);
    const slice = this.inner.sinr_slice(altM, n);
    const ms = performance.now() - t0;
    return { result: JSON.parse(json) as ReplanResult, slice, ms };
  }

  free(): void {
    this.inner.free();
  }
}

/** One recorded step of a re-plan session (crates/hdnf-core/benches/replan_session_5000m.json). */
export interface SessionMove {
  kind: 'drag' | 'move' | 'end';
  move?: StationMove | null;
}

/**
 * The re-plan benchmark: the recorded `moves` replayed `rounds` times on fresh re-planners of the
 * stations `bs` and routes, each step timed as the page times a re-plan (the step, then the
 * heatmap slice at `altM`) with `performance.now()`; each step's fastest time and the legs it
 * re-planned (`hdnf_core::replan::RecordedSession::replay`, which the node and native benchmarks
 * run too).
 */
export function replaySession(s: Scenario, bs: readonly Vec3[], routes: readonly (readonly number[])[], moves: readonly SessionMove[], altM: number, rounds: number): { ms: number; legs: number }[] {
  const session = JSON.stringify({ slice_alt_m: altM, moves });
  return JSON.parse(replay_session(JSON.stringify(s), JSON.stringify(bs), JSON.stringify(routes), session, rounds, () => performance.now())) as { ms: number; legs: number }[];
}

/**
 * The scenario with positions given only in degrees (`pos_deg`, `depot_deg`) filled in in
 * metres, as the server does; the input itself when it cannot be read (validation says why).
 */
export function resolveDegrees(obj: unknown): unknown {
  try {
    return JSON.parse(resolve_degrees(JSON.stringify(obj)));
  } catch {
    return obj;
  }
}

/**
 * The scenario with its rectangle cut down to the drawn area's bounding box (and the depot), the
 * frame moved with it so that every place stays where it is on the Earth; unchanged when there
 * is nothing to cut or it cannot be read.
 */
export function cropToArea(s: Scenario): Scenario {
  try {
    return JSON.parse(crop_to_area(JSON.stringify(s))) as Scenario;
  } catch {
    return s;
  }
}

/** The drawn area's and the zones' outlines in metres (the zones in their order). */
export interface Outlines {
  area: Vec2[] | null;
  zones: (Vec2[] | null)[];
}

/** The outlines to draw: those in metres as given, those in degrees through `geo_origin`. */
export function outlinesM(s: Scenario): Outlines {
  const zones = s.no_fly ?? [];
  const inDegrees = 'area_polygon_deg' in s || zones.some((z) => z.polygon_deg && !z.polygon_m);
  if (inDegrees) {
    try {
      return JSON.parse(outlines_m(JSON.stringify(s))) as Outlines;
    } catch {
      /* not readable yet: the validation says why */
    }
  }
  return { area: s.area_polygon_m ?? null, zones: zones.map((z) => z.polygon_m ?? null) };
}

/** `[lon, lat]` in degrees of the local point (x, y) of a scenario with a `geo_origin`. */
export function toWgs84(s: Scenario, x: number, y: number): [number, number] {
  const p = to_wgs84(JSON.stringify(s), x, y, 0);
  return [p[0], p[1]];
}

/** One UAV at one moment of the playback. */
export interface PlaybackUav {
  pos: Vec3;
  sinrDb: number;
}

/** The mission played back: each UAV's position and C2 SINR at a time (`sim::position_at`). */
export class Playback {
  private inner: WasmPlayback;
  readonly endS: number;

  constructor(s: Scenario, bs: readonly Vec3[], trajectories: readonly (readonly number[][])[]) {
    this.inner = new WasmPlayback(JSON.stringify(s), JSON.stringify({ bs, trajectories }));
    this.endS = this.inner.end_s();
  }

  /** Per UAV (in order), its position and SINR at `tS`; `null` for a UAV that does not fly. */
  at(tS: number): (PlaybackUav | null)[] {
    const v = this.inner.at(tS);
    const out: (PlaybackUav | null)[] = [];
    for (let i = 0; i + 3 < v.length; i += 4) {
      out.push(Number.isNaN(v[i]) ? null : { pos: [v[i], v[i + 1], v[i + 2]], sinrDb: v[i + 3] });
    }
    return out;
  }

  free(): void {
    this.inner.free();
  }
}
