// The scenario (SPEC §2) and plan result (docs/PLAN_SCHEMA.md) types, the Table I defaults (from
// the server's generated contract), and small helpers to read and write a scenario by JSON pointer.

import { DEFAULTS, type EnergyModel, type Interference } from './generated/contract';

export type Vec2 = [number, number];
export type Vec3 = [number, number, number];

export interface Task {
  id: number;
  pos_m: Vec2;
  payload_kg: number;
  window_s: Vec2;
  [extra: string]: unknown;
}

export interface Fleet {
  uavs: number;
  speed_mps: number;
  cruise_alt_m: number;
  min_flight_alt_m: number;
  max_payload_kg: number;
  battery_kj: number;
  energy_j_per_m_kg: number;
  energy_model: EnergyModel;
  service_s: number;
}

export interface Ecsn {
  max_bs: number;
  alt_m: Vec2;
  tx_power_dbm: number;
}

export interface Radio {
  carrier_ghz: number;
  noise_dbm_per_hz: number;
  bandwidth_mhz: number;
  ctrl_sinr_db: number;
  backhaul_sinr_db: number;
  c_max_bps_per_hz: number;
  eta_los_db: number;
  eta_nlos_db: number;
  env_alpha: number;
  env_beta: number;
  interference: Interference;
  c2_end_to_end: boolean;
}

export interface Sampling {
  dh_m: number;
  mv: number;
  corridor_density: number;
  grid_k: number;
}

export interface Weights {
  phase: Vec3;
  coverage_reward: Vec3;
  lambda_req: number;
  omega_e: number;
  omega_wait: number;
  omega_d: number;
  lambda_out: number;
  prune_epsilon: number;
}

/** A closed airspace (SPEC §2): a prism over a polygon. */
export interface NoFlyZone {
  id: string;
  polygon_m?: Vec2[];
  polygon_deg?: Vec2[];
  floor_m?: number;
  ceiling_m?: number;
}

/** A scenario with every section present (the editor fills in the defaults). */
export interface Scenario extends TableI {
  area_m: Vec2;
  depot_m: Vec3;
  tasks: Task[];
  geo_origin?: { lat_deg: number; lon_deg: number; alt_m?: number };
  area_polygon_m?: Vec2[];
  no_fly?: NoFlyZone[];
  [extra: string]: unknown;
}

/** A free id for a new no-fly zone: `zone-1`, `zone-2`, … */
export function nextZoneId(s: Scenario): string {
  const used = new Set((s.no_fly ?? []).map((z) => z.id));
  let k = 1;
  while (used.has(`zone-${k}`)) k++;
  return `zone-${k}`;
}

export interface Deployment {
  bs: Vec3[];
  initial_bs?: Vec3[];
  pruned_bs?: Vec3[];
  reaches_depot: boolean[];
  links: [number, number][];
}

export interface Delivery {
  id: number;
  arrival_s: number;
  drop_s: number;
  outcome: 'completed' | 'failed_outage' | 'failed_late' | 'failed_energy' | string;
}

export interface UavOut {
  id: number;
  tasks: number[];
  trajectory: [number, number, number, number][];
  energy_kj: number;
  distance_m: number;
  outage_slots: number;
  /** Outage slots as runs [first, last] of slot times, s. */
  outage_intervals_s?: [number, number][];
  completed: number[];
  failed: number[];
  deliveries: Delivery[];
  c2_feasible: boolean;
  payload_kg: number;
}

export interface Metrics {
  outage_slots: number;
  bs_count: number;
  success_rate: number;
  completed: number;
  mean_delivery_s: number | null;
  energy_per_success_kj: number | null;
  energy_kj: number;
  c_term: number;
  c_vert: number;
  c_corr: number;
  c_syn: number;
  lambda2: number;
  c_conn: number;
}

export interface PlanResult {
  schema_version: number;
  deployment: Deployment;
  uavs: UavOut[];
  unassigned: { id: number; reason: string }[];
  metrics: Metrics;
  models: Record<string, unknown>;
  timings_ms: Record<string, number>;
}

export interface ReplanResult {
  deployment: Deployment;
  uavs: UavOut[];
  metrics: Metrics;
  stats: { legs_total: number; legs_replanned: number; full_rebuild: boolean; reason?: string };
}

/** The output of `hdnf evaluate` (SPEC §12), also the WASM module's `evaluate`. */
export interface Evaluation {
  c_term: number;
  c_vert: number;
  c_corr: number;
  cap_term: number;
  cap_vert: number;
  cap_corr: number;
  c_syn: number;
  lambda2: number;
  c_conn: number;
  /** SINR per sample, dB, in sample order. */
  sinr_db: { terminal: number[]; vertical: number[]; corridor: number[] };
}

/** A station moved to (x, y, h), m, for a re-plan. */
export interface StationMove {
  i: number;
  x: number;
  y: number;
  h: number;
}

/** The deployment and routes on screen: a server result, the streamed part of one, or a re-plan. */
export interface PlanState {
  deployment: Deployment;
  uavs: UavOut[];
  metrics: Metrics | null;
}

/** Task id → the colour and index of the UAV that serves it. */
export type Assignment = Map<number, { colour: string; uav: number }>;

/** One error of a problem+json body or of `validate_scenario`. */
export interface FieldProblem {
  pointer: string;
  detail: string;
}

/** The sections of a scenario that Table I gives defaults for. */
export interface TableI {
  fleet: Fleet;
  ecsn: Ecsn;
  radio: Radio;
  sampling: Sampling;
  weights: Weights;
  seed: number;
}

type Mutable<T> = { -readonly [K in keyof T]: Mutable<T[K]> };

/**
 * A fresh, mutable copy of the server's Table I defaults (SPEC §2). The assignment also checks
 * that the generated contract still has every field of the interfaces above.
 */
export function tableI(): TableI {
  return structuredClone(DEFAULTS) as Mutable<typeof DEFAULTS>;
}

const SECTIONS = ['fleet', 'ecsn', 'radio', 'sampling', 'weights'] as const;

function isObject(v: unknown): v is Record<string, unknown> {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

/**
 * Fills in the sections an imported scenario leaves out, so that the editor can show every
 * field. Keys the schema does not know are kept (validation reports them with their pointer).
 */
export function withDefaults(input: unknown): Scenario {
  const src = isObject(input) ? structuredClone(input) : {};
  const out: Record<string, unknown> = { ...src };
  const defaults = tableI();
  for (const sec of SECTIONS) {
    const given = src[sec];
    out[sec] = isObject(given) ? { ...defaults[sec], ...given } : defaults[sec];
  }
  if (!('seed' in out)) out.seed = defaults.seed;
  if (!Array.isArray(out.tasks)) out.tasks = [];
  if (!Array.isArray(out.area_m)) out.area_m = [3000, 3000];
  if (!Array.isArray(out.depot_m)) out.depot_m = [200, 100, 0];
  return out as Scenario;
}

/** RFC 6901 pointer → path segments. */
export function parsePointer(pointer: string): string[] {
  if (pointer === '' || pointer === '/') return [];
  return pointer
    .replace(/^\//, '')
    .split('/')
    .map((s) => s.replace(/~1/g, '/').replace(/~0/g, '~'));
}

export function getAt(obj: unknown, path: (string | number)[]): unknown {
  let cur: unknown = obj;
  for (const k of path) {
    if (cur === null || typeof cur !== 'object') return undefined;
    cur = (cur as Record<string, unknown>)[k as string];
  }
  return cur;
}

export function setAt(obj: unknown, path: (string | number)[], value: unknown): void {
  let cur = obj as Record<string, unknown>;
  for (let i = 0; i < path.length - 1; i++) {
    const k = path[i] as string;
    if (cur[k] === null || typeof cur[k] !== 'object') cur[k] = {};
    cur = cur[k] as Record<string, unknown>;
  }
  cur[path[path.length - 1] as string] = value;
}

/** The smallest task id not in use above every existing one. */
export function nextTaskId(s: Scenario): number {
  let max = -1;
  for (const t of s.tasks) if (typeof t.id === 'number' && t.id > max) max = t.id;
  return max + 1;
}

export function clamp(v: number, lo: number, hi: number): number {
  return Math.min(hi, Math.max(lo, v));
}
