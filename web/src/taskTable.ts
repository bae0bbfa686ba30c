// The task table: one row per task (in scenario order, so row i is `/scenario/tasks/i`), with
// editable cells for id, position, payload and time window.

import { FieldErrors } from './errors';
import type { Scenario, Task } from './model';

export interface TaskTableEvents {
  /** Sets one value of task `index`, e.g. path ['window_s', 0]. */
  edit(index: number, path: (string | number)[], value: number): void;
  remove(index: number): void;
  select(index: number | null): void;
}

function num(v: number, digits: number): string {
  return Number.isFinite(v) ? String(Number(v.toFixed(digits))) : '';
}

export class TaskTable {
  private tbody: HTMLTableSectionElement;
  private rows: HTMLTableRowElement[] = [];
  private selected: number | null = null;

  constructor(
    private table: HTMLTableElement,
    private errors: FieldErrors,
    private events: TaskTableEvents,
    private reveal: () => void,
    private countEl: HTMLElement,
  ) {
    this.tbody = table.tBodies[0];
  }

  /** Rebuilds every row (after an added, deleted or imported task). */
  render(s: Scenario, assignment: Map<number, { colour: string; uav: number }>): void {
    this.errors.unregisterPrefix('/scenario/tasks');
    this.errors.register('/scenario/tasks', this.table.parentElement!.querySelector('.anchor') as HTMLElement, [], this.reveal);
    this.tbody.replaceChildren();
    this.rows = s.tasks.map((t, i) => this.row(t, i, assignment.get(t.id)));
    this.tbody.append(...this.rows);
    if (this.rows.length === 0) {
      const tr = document.createElement('tr');
      tr.className = 'empty';
      tr.innerHTML = '<td colspan="6">No task. Choose “Add task” and click the map.</td>';
      this.tbody.appendChild(tr);
    }
    this.countEl.textContent = String(s.tasks.length);
    this.setSelected(this.selected !== null && this.selected < this.rows.length ? this.selected : null);
  }

  /** Updates the values of one row in place (while its task is dragged). */
  updateRow(i: number, t: Task): void {
    const tr = this.rows[i];
    if (!tr) return;
    const [x, y] = tr.querySelectorAll<HTMLInputElement>('td.poscell input');
    if (x && document.activeElement !== x) x.value = num(t.pos_m[0], 1);
    if (y && document.activeElement !== y) y.value = num(t.pos_m[1], 1);
  }

  /** Colours of the UAV column, after a plan. */
  setAssignment(s: Scenario, assignment: Map<number, { colour: string; uav: number }>): void {
    s.tasks.forEach((t, i) => {
      const cell = this.rows[i]?.querySelector('td.uavcell');
      if (cell) this.fillUav(cell as HTMLElement, assignment.get(t.id));
    });
  }

  setSelected(i: number | null): void {
    if (this.selected !== null) this.rows[this.selected]?.classList.remove('selected');
    this.selected = i;
    if (i !== null && this.rows[i]) {
      this.rows[i].classList.add('selected');
      this.rows[i].scrollIntoView({ block: 'nearest' });
    }
  }

  private fillUav(cell: HTMLElement, a: { colour: string; uav: number } | undefined): void {
    cell.replaceChildren();
    if (!a) {
      cell.textContent = '–';
      return;
    }
    const sw = document.createElement('span');
    sw.className = 'swatch';
    sw.style.background = a.colour;
    cell.append(sw, String(a.uav));
  }

  private row(t: Task, i: number, a: { colour: string; uav: number } | undefined): HTMLTableRowElement {
    const tr = document.createElement('tr');
    tr.dataset.index = String(i);
    tr.dataset.taskId = String(t.id);
    const base = `/scenario/tasks/${i}`;
    const input = (value: string, step: string, onChange: (v: number) => void, pointer: string, label: string) => {
      const el = document.createElement('input');
      el.type = 'number';
      el.step = step;
      el.value = value;
      el.setAttribute('aria-label', label);
      el.addEventListener('focus', () => this.events.select(i));
      el.addEventListener('change', () => {
        const v = el.value.trim() === '' ? NaN : Number(el.value);
        if (!Number.isFinite(v)) {
          this.errors.addInput(pointer, 'enter a number');
          return;
        }
        this.errors.clearInput(pointer);
        onChange(v);
      });
      return el;
    };
    const cell = (cls: string, pointer: string | null, ...inputs: HTMLInputElement[]) => {
      const td = document.createElement('td');
      td.className = cls;
      if (inputs.length > 1) {
        const pair = document.createElement('div');
        pair.className = 'pair';
        pair.append(...inputs);
        td.appendChild(pair);
      } else td.append(...inputs);
      if (pointer) this.errors.register(pointer, td, inputs, () => this.revealRow(i));
      tr.appendChild(td);
      return td;
    };

    const id = input(String(t.id), '1', (v) => this.events.edit(i, ['id'], v), `${base}/id`, `task ${i} id`);
    const idTd = cell('idcell', `${base}/id`, id);
    // Errors about the task as a whole (an unknown key) go to its first cell.
    this.errors.register(base, idTd, [id], () => this.revealRow(i));

    const pos = t.pos_m ?? [NaN, NaN];
    const px = input(num(pos[0], 1), 'any', (v) => this.events.edit(i, ['pos_m', 0], v), `${base}/pos_m`, `task ${i} x (m)`);
    const py = input(num(pos[1], 1), 'any', (v) => this.events.edit(i, ['pos_m', 1], v), `${base}/pos_m`, `task ${i} y (m)`);
    cell('poscell', `${base}/pos_m`, px, py);

    const pay = input(num(t.payload_kg, 3), 'any', (v) => this.events.edit(i, ['payload_kg'], v), `${base}/payload_kg`, `task ${i} payload (kg)`);
    cell('paycell', `${base}/payload_kg`, pay);

    const win = t.window_s ?? [NaN, NaN];
    const wa = input(num(win[0], 1), 'any', (v) => this.events.edit(i, ['window_s', 0], v), `${base}/window_s`, `task ${i} window start (s)`);
    const wb = input(num(win[1], 1), 'any', (v) => this.events.edit(i, ['window_s', 1], v), `${base}/window_s`, `task ${i} window end (s)`);
    const winTd = cell('wincell', `${base}/window_s`, wa, wb);
    winTd.dataset.testid = 'window-cell';
    this.errors.register(`${base}/window_s/0`, winTd, [wa], () => this.revealRow(i));
    this.errors.register(`${base}/window_s/1`, winTd, [wb], () => this.revealRow(i));

    const uavTd = document.createElement('td');
    uavTd.className = 'uavcell';
    this.fillUav(uavTd, a);
    tr.appendChild(uavTd);

    const delTd = document.createElement('td');
    const del = document.createElement('button');
    del.type = 'button';
    del.className = 'del';
    del.title = `Delete task ${t.id}`;
    del.setAttribute('aria-label', `Delete task ${t.id}`);
    del.textContent = '×';
    del.addEventListener('click', () => this.events.remove(i));
    delTd.appendChild(del);
    tr.appendChild(delTd);
    tr.addEventListener('click', (e) => {
      if (e.target === del) return;
      this.events.select(i);
    });
    return tr;
  }

  private revealRow(i: number): void {
    this.reveal();
    this.rows[i]?.scrollIntoView({ block: 'center' });
  }
}
