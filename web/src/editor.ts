// The scenario editor: the scenario being edited, its parameter forms, task table and map tools
// (add, select and drag, delete), examples and import, and validation with the server's rules
// (in WASM) as it changes.

import { exampleScenario } from './api';
import { scenarioPointer, type FieldErrors } from './errors';
import { ECSN_FIELDS, FLEET_FIELDS, Form, MORE_FIELDS, RADIO_FIELDS, SCENARIO_FIELDS } from './form';
import type { MapView, Tool } from './map2d';
import { nextTaskId, setAt, withDefaults, type Assignment, type FieldProblem, type Scenario } from './model';
import type { ChangeKind } from './planView';
import { TaskTable } from './taskTable';
import { $, showProblem, showTab } from './ui';
import { validateScenario } from './wasm';

export interface EditorHooks {
  /** Which UAV serves each task in the plan shown. */
  assignment(): Assignment;
  /** A new scenario is about to replace the current one. */
  replacing(): void;
  /** A new scenario replaced the current one. */
  replaced(s: Scenario): void;
  /** After an edit (`markStale`: it makes the plan shown out of date). */
  changed(kind: ChangeKind, markStale: boolean): void;
}

export class Editor {
  scenario: Scenario = withDefaults({});
  private selectedTask: number | null = null;
  private validateTimer = 0;
  private form: Form;
  private table: TaskTable;

  constructor(
    private errors: FieldErrors,
    private map: MapView,
    private hooks: EditorHooks,
  ) {
    this.form = new Form(errors, (path, value) => this.edit(path, value));
    const open = (id: string) => () => {
      const el = $(id);
      if (el instanceof HTMLDetailsElement) el.open = true;
    };
    this.form.build($('form-scenario'), SCENARIO_FIELDS);
    this.form.build($('form-fleet'), FLEET_FIELDS);
    this.form.build($('form-radio'), RADIO_FIELDS);
    this.form.build($('form-ecsn'), ECSN_FIELDS);
    this.form.build($('form-more'), MORE_FIELDS, open('sec-more'));
    this.table = new TaskTable($('task-table') as HTMLTableElement, errors, {
      edit: (i, path, v) => {
        setAt(this.scenario.tasks[i], path, v);
        this.changed(path[0] === 'id' ? 'structure' : 'tasks');
      },
      remove: (i) => this.deleteTask(i),
      select: (i) => this.selectTask(i),
    }, () => showTab('tasks'), $('task-count'));
  }

  /** The selected task (row index), if any. */
  get selected(): number | null {
    return this.selectedTask;
  }

  /** Shows which UAV serves each task. */
  showAssignment(a: Assignment): void {
    this.table.setAssignment(this.scenario, a);
  }

  async loadExample(area: number): Promise<void> {
    const seed = Math.max(0, Math.floor(Number($<HTMLInputElement>('ex-seed').value) || 0));
    const tasks = Math.max(1, Math.floor(Number($<HTMLInputElement>('ex-tasks').value) || 30));
    try {
      this.setScenario(await exampleScenario(area, seed, tasks));
    } catch (e) {
      showProblem(this.errors, e);
    }
  }

  async importFile(input: HTMLInputElement): Promise<void> {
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
    this.hooks.replacing();
    this.scenario = withDefaults(obj);
    this.selectedTask = null;
    this.errors.set('server', []);
    this.errors.set('input', []);
    this.hooks.replaced(this.scenario);
    this.changed('structure', false);
  }

  private edit(path: (string | number)[], value: unknown): void {
    setAt(this.scenario, path, value);
    this.changed('params');
  }

  addTask(x: number, y: number): void {
    const id = nextTaskId(this.scenario);
    this.scenario.tasks.push({ id, pos_m: [x, y], payload_kg: 1.0, window_s: [0, 2700] });
    this.selectedTask = this.scenario.tasks.length - 1;
    this.changed('structure');
  }

  moveTask(i: number, x: number, y: number): void {
    const t = this.scenario.tasks[i];
    t.pos_m = [x, y];
    this.table.updateRow(i, t);
    this.changed('tasks');
  }

  moveDepot(x: number, y: number): void {
    this.scenario.depot_m = [x, y, this.scenario.depot_m[2] ?? 0];
    this.changed('params');
  }

  deleteTask(i: number): void {
    if (i < 0 || i >= this.scenario.tasks.length) return;
    this.scenario.tasks.splice(i, 1);
    if (this.selectedTask !== null) this.selectedTask = this.selectedTask === i ? null : this.selectedTask > i ? this.selectedTask - 1 : this.selectedTask;
    this.changed('structure');
  }

  selectTask(i: number | null): void {
    this.selectedTask = i;
    this.map.selectedTask = i;
    this.table.setSelected(i);
    if (i !== null) showTab('tasks');
    this.map.request();
  }

  setTool(t: Tool): void {
    this.map.tool = t;
    $('mapbox').dataset.tool = t;
    for (const b of document.querySelectorAll<HTMLButtonElement>('#tools button')) b.classList.toggle('active', b.dataset.tool === t);
  }

  /**
   * After an edit. `structure`: tasks added, removed or re-numbered (the table is rebuilt);
   * `tasks`: task values; `params`: anything else.
   */
  private changed(kind: ChangeKind, markStale = true): void {
    this.errors.set('server', []);
    this.form.sync(this.scenario);
    if (kind === 'structure') this.table.render(this.scenario, this.hooks.assignment());
    this.map.scenario = this.scenario;
    this.map.selectedTask = this.selectedTask;
    if (kind === 'structure') this.table.setSelected(this.selectedTask);
    this.hooks.changed(kind, markStale);
    this.scheduleValidate();
  }

  private scheduleValidate(): void {
    clearTimeout(this.validateTimer);
    this.validateTimer = window.setTimeout(() => this.validate(), 120);
  }

  /** Validates with the server's rules (WASM); returns the errors, also shown at their fields. */
  validate(): FieldProblem[] {
    clearTimeout(this.validateTimer);
    let list: FieldProblem[];
    try {
      list = validateScenario(this.scenario).map((p) => ({ pointer: scenarioPointer(p.pointer), detail: p.detail }));
    } catch (e) {
      list = [{ pointer: '/scenario', detail: String(e) }];
    }
    this.errors.set('local', list);
    return list;
  }
}
