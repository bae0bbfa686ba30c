// The scenario (SPEC §2) and plan result (docs/PLAN_SCHEMA.md) types, the Table I defaults, and
// small helpers to read and write a scenario by JSON pointer.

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
  energy_model: 'carried_payload' | 'paper_linear';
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
  interference: 'orthogonal' | 'co_channel';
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

/** A scenario with every section present (the editor fills in the defaults). */
export interface Scenario {
  area_m: Vec2;
  depot_m: Vec3;
  tasks: Task[];
  fleet: Fleet;
  ecsn: Ecsn;
  radio: Radio;
  sampling: Sampling;
  weights: Weights;
  seed: number;
  [extra: string]: unknown;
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

/** One error of a problem+json body or of `validate_scenario`. */
export interface FieldProblem {
  pointer: string;
  detail: string;
}

/** The Table I defaults of SPEC §2. */
export const DEFAULTS = {
  fleet: {
    uavs: 7, speed_mps: 20, cruise_alt_m: 100, min_flight_alt_m: 30, max_payload_kg: 15,
    battery_kj: 10000, energy_j_per_m_kg: 500, energy_model: 'carried_payload', service_s: 0,
  } as Fleet,
  ecsn: { max_bs: 15, alt_m: [30, 200], tx_power_dbm: 23 } as Ecsn,
  radio: {
    carrier_ghz: 2.4, noise_dbm_per_hz: -174, bandwidth_mhz: 10, ctrl_sinr_db: 14,
    backhaul_sinr_db: 12, c_max_bps_per_hz: 8, eta_los_db: 1, eta_nlos_db: 20, env_alpha: 9.61,
    env_beta: 0.16, interference: 'orthogonal', c2_end_to_end: true,
  } as Radio,
  sampling: { dh_m: 10, mv: 15, corridor_density: 20, grid_k: 100 } as Sampling,
  weights: {
    phase: [0.3, 0.3, 0.4], coverage_reward: [2, 2, 4], lambda_req: 0.5, omega_e: 1.0,
    omega_wait: 0.5, omega_d: 0.5, lambda_out: 1000, prune_epsilon: 0.01,
  } as Weights,
  seed: 0,
};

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
  for (const sec of SECTIONS) {
    const given = src[sec];
    out[sec] = isObject(given) ? { ...structuredClone(DEFAULTS[sec]), ...given } : structuredClone(DEFAULTS[sec]);
  }
  if (!('seed' in out)) out.seed = DEFAULTS.seed;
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

/** The scenario as the server and the WASM module want it: plain JSON. */
export function scenarioJson(s: Scenario): string {
  return JSON.stringify(s);
}
