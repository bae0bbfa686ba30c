// The parameter forms of the sidebar: one input per scenario field, bound by path, each
// registered with its JSON pointer so that errors attach to it.

import { FieldErrors } from './errors';
import { ENERGY_MODELS, INTERFERENCE, LIMITS, type EnergyModel, type Interference } from './generated/contract';
import { getAt, type Scenario } from './model';

type Path = (string | number)[];

export type FieldSpec =
  | { kind: 'num'; path: Path; label: string; unit?: string; int?: boolean; step?: number; min?: number; max?: number; testid?: string; title?: string }
  | { kind: 'vec'; path: Path; n: number; label: string; unit?: string; step?: number; testid?: string; title?: string }
  | { kind: 'select'; path: Path; label: string; options: [string, string][]; testid?: string; title?: string }
  | { kind: 'bool'; path: Path; label: string; testid?: string; title?: string }
  | { kind: 'head'; label: string };

export function pointerOf(path: Path): string {
  return '/scenario/' + path.map((p) => String(p).replace(/~/g, '~0').replace(/\//g, '~1')).join('/');
}

function fmt(v: unknown): string {
  if (typeof v !== 'number' || !Number.isFinite(v)) return v === undefined || v === null ? '' : String(v);
  // Enough digits to round-trip what a person types, without float noise.
  return String(Number(v.toPrecision(12)));
}

interface Bound {
  sync(s: Scenario): void;
}

/** Parses a number input; null (with an error shown) when it is not a number. */
function readNumber(input: HTMLInputElement, errors: FieldErrors, pointer: string): number | null {
  const raw = input.value.trim();
  const v = raw === '' ? NaN : Number(raw);
  if (!Number.isFinite(v)) {
    errors.addInput(pointer, 'enter a number');
    return null;
  }
  errors.clearInput(pointer);
  return v;
}

export class Form {
  private bound: Bound[] = [];

  constructor(
    private errors: FieldErrors,
    private edit: (path: Path, value: unknown) => void,
  ) {}

  /** Builds the fields of `specs` into `host`; `reveal` opens the section that holds them. */
  build(host: HTMLElement, specs: FieldSpec[], reveal?: () => void): void {
    const grid = document.createElement('div');
    grid.className = 'form';
    host.appendChild(grid);
    for (const spec of specs) {
      if (spec.kind === 'head') {
        const h = document.createElement('div');
        h.className = 'subhead';
        h.textContent = spec.label;
        grid.appendChild(h);
        continue;
      }
      const field = document.createElement('div');
      field.className = 'field';
      const pointer = pointerOf(spec.path);
      field.dataset.pointer = pointer;
      const label = document.createElement('label');
      const id = 'f-' + spec.path.join('-');
      label.htmlFor = id;
      label.textContent = spec.label;
      if ('unit' in spec && spec.unit) {
        const u = document.createElement('span');
        u.className = 'unit';
        u.textContent = ` (${spec.unit})`;
        label.appendChild(u);
      }
      if (spec.title) label.title = spec.title;
      field.appendChild(label);
      grid.appendChild(field);

      if (spec.kind === 'num') {
        const input = document.createElement('input');
        input.type = 'number';
        input.id = id;
        input.step = String(spec.step ?? (spec.int ? 1 : 'any'));
        if (spec.min !== undefined) input.min = String(spec.min);
        if (spec.max !== undefined) input.max = String(spec.max);
        if (spec.testid) input.dataset.testid = spec.testid;
        input.addEventListener('change', () => {
          const v = readNumber(input, this.errors, pointer);
          if (v !== null) this.edit(spec.path, v);
        });
        field.appendChild(input);
        this.errors.register(pointer, field, [input], reveal);
        this.bound.push({ sync: (s) => { if (document.activeElement !== input) input.value = fmt(getAt(s, spec.path)); } });
      } else if (spec.kind === 'vec') {
        const box = document.createElement('div');
        box.className = 'inputs';
        const inputs: HTMLInputElement[] = [];
        for (let k = 0; k < spec.n; k++) {
          const input = document.createElement('input');
          input.type = 'number';
          input.step = String(spec.step ?? 'any');
          if (k === 0) input.id = id;
          if (spec.testid) input.dataset.testid = `${spec.testid}-${k}`;
          const sub = pointer + '/' + k;
          input.addEventListener('change', () => {
            const v = readNumber(input, this.errors, sub);
            if (v !== null) this.edit([...spec.path, k], v);
          });
          box.appendChild(input);
          inputs.push(input);
          this.errors.register(sub, field, [input], reveal);
        }
        if (spec.n > 2) field.classList.add('wide');
        field.appendChild(box);
        this.errors.register(pointer, field, inputs, reveal);
        this.bound.push({
          sync: (s) => {
            const arr = getAt(s, spec.path);
            inputs.forEach((inp, k) => {
              if (document.activeElement !== inp) inp.value = fmt(Array.isArray(arr) ? arr[k] : undefined);
            });
          },
        });
      } else if (spec.kind === 'select') {
        const sel = document.createElement('select');
        sel.id = id;
        if (spec.testid) sel.dataset.testid = spec.testid;
        for (const [value, text] of spec.options) sel.add(new Option(text, value));
        sel.addEventListener('change', () => this.edit(spec.path, sel.value));
        field.appendChild(sel);
        this.errors.register(pointer, field, [sel], reveal);
        this.bound.push({ sync: (s) => { sel.value = String(getAt(s, spec.path)); } });
      } else {
        field.classList.add('check');
        const box = document.createElement('input');
        box.type = 'checkbox';
        box.id = id;
        if (spec.testid) box.dataset.testid = spec.testid;
        box.addEventListener('change', () => this.edit(spec.path, box.checked));
        field.appendChild(box);
        this.errors.register(pointer, field, [box], reveal);
        this.bound.push({ sync: (s) => { box.checked = Boolean(getAt(s, spec.path)); } });
      }
    }
  }

  sync(s: Scenario): void {
    for (const b of this.bound) b.sync(s);
  }
}

/** The label of each value of the contract's enums (a new value fails the type check here). */
const ENERGY_MODEL_LABELS: Record<EnergyModel, string> = { carried_payload: 'carried payload', paper_linear: 'paper (linear)' };
const INTERFERENCE_LABELS: Record<Interference, string> = { orthogonal: 'orthogonal', co_channel: 'co-channel' };

function options<T extends string>(values: readonly T[], labels: Record<T, string>): [string, string][] {
  return values.map((v) => [v, labels[v]]);
}

export const SCENARIO_FIELDS: FieldSpec[] = [
  { kind: 'num', path: ['area_m', 0], label: 'area width W', unit: 'm', step: 100, min: 1, max: LIMITS.max_area_m, testid: 'area-input', title: 'East–west extent of the area' },
  { kind: 'num', path: ['area_m', 1], label: 'area height H', unit: 'm', step: 100, min: 1, max: LIMITS.max_area_m, testid: 'area-h-input', title: 'North–south extent of the area' },
  { kind: 'vec', path: ['depot_m'], n: 2, label: 'depot x, y', unit: 'm', testid: 'depot', title: 'The command centre; drag it on the map' },
  { kind: 'num', path: ['seed'], label: 'seed', int: true, min: 0 },
];

export const FLEET_FIELDS: FieldSpec[] = [
  { kind: 'num', path: ['fleet', 'uavs'], label: 'delivery UAVs', int: true, min: 1, max: LIMITS.max_uavs, testid: 'fleet-uavs' },
  { kind: 'num', path: ['fleet', 'speed_mps'], label: 'speed', unit: 'm/s', step: 1 },
  { kind: 'num', path: ['fleet', 'cruise_alt_m'], label: 'cruise altitude', unit: 'm', step: 10 },
  { kind: 'num', path: ['fleet', 'min_flight_alt_m'], label: 'min flight altitude', unit: 'm', step: 10 },
  { kind: 'num', path: ['fleet', 'max_payload_kg'], label: 'max payload', unit: 'kg', step: 1 },
  { kind: 'num', path: ['fleet', 'battery_kj'], label: 'battery', unit: 'kJ', step: 100 },
  { kind: 'num', path: ['fleet', 'energy_j_per_m_kg'], label: 'energy η', unit: 'J/(m·kg)', step: 10 },
  { kind: 'select', path: ['fleet', 'energy_model'], label: 'energy model', options: options(ENERGY_MODELS, ENERGY_MODEL_LABELS) },
  { kind: 'num', path: ['fleet', 'service_s'], label: 'service time', unit: 's', step: 1 },
];

export const RADIO_FIELDS: FieldSpec[] = [
  { kind: 'select', path: ['radio', 'interference'], label: 'interference', options: options(INTERFERENCE, INTERFERENCE_LABELS), testid: 'interference' },
  { kind: 'num', path: ['radio', 'ctrl_sinr_db'], label: 'Γ_ctrl (C2 threshold)', unit: 'dB', step: 1, testid: 'ctrl-sinr' },
  { kind: 'num', path: ['radio', 'backhaul_sinr_db'], label: 'Γ_bh (backhaul)', unit: 'dB', step: 1, testid: 'backhaul-sinr' },
  { kind: 'bool', path: ['radio', 'c2_end_to_end'], label: 'end-to-end C2 (only depot-connected stations relay)' },
];

export const ECSN_FIELDS: FieldSpec[] = [
  { kind: 'num', path: ['ecsn', 'max_bs'], label: 'max UAV-BSs', int: true, min: 0, max: LIMITS.max_bs, testid: 'max-bs' },
  { kind: 'vec', path: ['ecsn', 'alt_m'], n: 2, label: 'altitude min, max', unit: 'm', step: 10 },
  { kind: 'num', path: ['ecsn', 'tx_power_dbm'], label: 'transmit power', unit: 'dBm', step: 1 },
];

export const MORE_FIELDS: FieldSpec[] = [
  { kind: 'head', label: 'Channel' },
  { kind: 'num', path: ['radio', 'carrier_ghz'], label: 'carrier', unit: 'GHz', step: 0.1 },
  { kind: 'num', path: ['radio', 'bandwidth_mhz'], label: 'bandwidth', unit: 'MHz', step: 1 },
  { kind: 'num', path: ['radio', 'noise_dbm_per_hz'], label: 'noise N0', unit: 'dBm/Hz', step: 1 },
  { kind: 'num', path: ['radio', 'c_max_bps_per_hz'], label: 'C_max', unit: 'bit/s/Hz', step: 1 },
  { kind: 'num', path: ['radio', 'eta_los_db'], label: 'η_LoS', unit: 'dB', step: 0.5 },
  { kind: 'num', path: ['radio', 'eta_nlos_db'], label: 'η_NLoS', unit: 'dB', step: 0.5 },
  { kind: 'num', path: ['radio', 'env_alpha'], label: 'environment α', step: 0.01 },
  { kind: 'num', path: ['radio', 'env_beta'], label: 'environment β', step: 0.01 },
  { kind: 'head', label: 'Sampling' },
  { kind: 'num', path: ['sampling', 'grid_k'], label: 'A* grid K', int: true, min: LIMITS.min_grid_k, max: LIMITS.max_grid_k, testid: 'grid-k' },
  { kind: 'num', path: ['sampling', 'dh_m'], label: 'layer step Δh', unit: 'm', step: 1 },
  { kind: 'num', path: ['sampling', 'mv'], label: 'vertical samples M_v', int: true, min: 0, max: LIMITS.max_mv },
  { kind: 'num', path: ['sampling', 'corridor_density'], label: 'corridor samples I_t', int: true, min: 1, max: LIMITS.max_corridor_density },
  { kind: 'head', label: 'Weights' },
  { kind: 'vec', path: ['weights', 'phase'], n: 3, label: 'phase ω_t, ω_v, ω_c', step: 0.1 },
  { kind: 'vec', path: ['weights', 'coverage_reward'], n: 3, label: 'coverage reward', step: 0.5 },
  { kind: 'num', path: ['weights', 'lambda_req'], label: 'λ_req', step: 0.05 },
  { kind: 'num', path: ['weights', 'omega_e'], label: 'ω_e (energy)', step: 0.1 },
  { kind: 'num', path: ['weights', 'omega_wait'], label: 'ω_wait', step: 0.1 },
  { kind: 'num', path: ['weights', 'omega_d'], label: 'ω_d', step: 0.1 },
  { kind: 'num', path: ['weights', 'lambda_out'], label: 'λ_out (outage)', step: 100 },
  { kind: 'num', path: ['weights', 'prune_epsilon'], label: 'prune ε', step: 0.005 },
];
