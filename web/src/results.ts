// The metrics panel and the per-UAV table.

import type { Metrics, UavOut } from './model';

interface MetricSpec {
  key: keyof Metrics;
  label: string;
  unit?: string;
  digits: number;
  /** Whether a larger value is better (for the colour of the change). */
  better: 'up' | 'down' | null;
  title: string;
}

const METRICS: MetricSpec[] = [
  { key: 'success_rate', label: 'success rate', digits: 3, better: 'up', title: 'Completed tasks / all tasks' },
  { key: 'completed', label: 'completed', digits: 0, better: 'up', title: 'Completed tasks' },
  { key: 'outage_slots', label: 'outage slots', unit: '1 s', digits: 0, better: 'down', title: 'Slots with S < Γ_ctrl, over every planned path' },
  { key: 'bs_count', label: 'UAV-BSs', digits: 0, better: null, title: 'Deployed stations' },
  { key: 'c_term', label: 'C_term', digits: 3, better: 'up', title: 'Terminal-layer coverage ratio' },
  { key: 'c_vert', label: 'C_vert', digits: 3, better: 'up', title: 'Vertical-layer coverage ratio' },
  { key: 'c_corr', label: 'C_corr', digits: 3, better: 'up', title: 'Corridor-layer coverage ratio' },
  { key: 'c_syn', label: 'c_syn', digits: 4, better: 'up', title: 'ω_t·cap_term + ω_v·cap_vert + ω_c·cap_corr' },
  { key: 'lambda2', label: 'λ2', digits: 4, better: 'up', title: 'Algebraic connectivity of the backhaul graph' },
  { key: 'c_conn', label: 'C_conn', digits: 4, better: 'up', title: 'min(1, λ2 / λ_req)' },
  { key: 'mean_delivery_s', label: 'mean delivery', unit: 's', digits: 1, better: 'down', title: 'Mean arrival time of the completed tasks' },
  { key: 'energy_kj', label: 'energy', unit: 'kJ', digits: 1, better: 'down', title: 'Energy of all UAVs' },
  { key: 'energy_per_success_kj', label: 'E / success', unit: 'kJ', digits: 1, better: 'down', title: 'Energy of all UAVs / completed tasks' },
];

function fmt(v: number | null | undefined, digits: number): string {
  if (typeof v !== 'number' || !Number.isFinite(v)) return '–';
  // No "-0.0000" for a λ2 of -1e-17.
  return (Math.abs(v) < 0.5 * 10 ** -digits ? 0 : v).toFixed(digits);
}

export class MetricsPanel {
  private values = new Map<string, HTMLElement>();
  private deltas = new Map<string, HTMLElement>();
  private boxes = new Map<string, HTMLElement>();

  constructor(host: HTMLElement) {
    for (const m of METRICS) {
      const box = document.createElement('div');
      box.className = 'metric';
      box.title = m.title;
      const label = document.createElement('span');
      label.className = 'mlabel';
      label.textContent = m.unit ? `${m.label} (${m.unit})` : m.label;
      const val = document.createElement('span');
      val.className = 'mval';
      val.dataset.metric = m.key;
      val.textContent = '–';
      const delta = document.createElement('span');
      delta.className = 'mdelta';
      box.append(label, val, delta);
      host.appendChild(box);
      this.values.set(m.key, val);
      this.deltas.set(m.key, delta);
      this.boxes.set(m.key, box);
    }
  }

  /** Shows `m`; with `base` (the server's plan), the change from it after a re-plan. */
  show(m: Metrics | null, base: Metrics | null = null): void {
    for (const spec of METRICS) {
      const v = m ? (m[spec.key] as number | null) : null;
      this.values.get(spec.key)!.textContent = fmt(v, spec.digits);
      const d = this.deltas.get(spec.key)!;
      d.className = 'mdelta';
      d.textContent = '';
      const b = base ? (base[spec.key] as number | null) : null;
      if (m && base && typeof v === 'number' && typeof b === 'number') {
        const diff = v - b;
        if (Math.abs(diff) >= 0.5 * 10 ** -spec.digits) {
          d.textContent = `${diff > 0 ? '+' : '−'}${Math.abs(diff).toFixed(spec.digits)}`;
          if (spec.better) d.classList.add((diff > 0) === (spec.better === 'up') ? 'up' : 'down');
        }
      }
      this.boxes.get(spec.key)!.classList.toggle('bad', spec.key === 'outage_slots' && typeof v === 'number' && v > 0);
    }
  }
}

export function renderUavTable(table: HTMLTableElement, uavs: UavOut[] | null, colours: string[]): void {
  const tbody = table.tBodies[0];
  tbody.replaceChildren();
  if (!uavs || uavs.length === 0) {
    const tr = document.createElement('tr');
    tr.className = 'empty';
    tr.innerHTML = '<td colspan="7">No plan yet.</td>';
    tbody.appendChild(tr);
    return;
  }
  for (const [k, u] of uavs.entries()) {
    const tr = document.createElement('tr');
    tr.dataset.uav = String(u.id);
    const cells: (string | HTMLElement)[] = [];
    const idCell = document.createElement('span');
    const sw = document.createElement('span');
    sw.className = 'swatch';
    sw.style.background = colours[k];
    idCell.append(sw, String(u.id));
    cells.push(idCell);
    cells.push(u.tasks.length ? u.tasks.join(', ') : '–');
    cells.push(u.distance_m.toFixed(0));
    cells.push(u.energy_kj.toFixed(1));
    cells.push(String(u.outage_slots));
    cells.push(String(u.completed.length));
    const failed = document.createElement('span');
    if (u.failed.length) {
      failed.className = 'failed-id';
      const reasons = new Map(u.deliveries.map((d) => [d.id, d.outcome]));
      failed.textContent = `${u.failed.length} (${u.failed.join(', ')})`;
      failed.title = u.failed.map((id) => `${id}: ${reasons.get(id) ?? 'failed'}`).join('\n');
    } else failed.textContent = '0';
    cells.push(failed);
    cells.forEach((c, j) => {
      const td = document.createElement('td');
      if (j >= 2) td.className = 'num';
      if (j === 4 && u.outage_slots > 0) td.classList.add('failed-id');
      td.append(c);
      tr.appendChild(td);
    });
    if (!u.c2_feasible) tr.title = 'No outage-free path was found for some leg: the fallback path was flown';
    tbody.appendChild(tr);
  }
}
