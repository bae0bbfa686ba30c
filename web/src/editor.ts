// The scenario editor: the scenario being edited, its parameter forms, task table and map tools
// (add, select and drag, delete, the drawn area and no-fly zones), examples and import (JSON or
// GeoJSON), undo and redo, the autosave, and validation with the server's rules (in WASM) as it
// changes.

import { exampleScenario, scenarioFromGeojson } from './api';
import { scenarioPointer, type FieldErrors } from './errors';
import { ECSN_FIELDS, FLEET_FIELDS, Form, MORE_FIELDS, RADIO_FIELDS, SCENARIO_FIELDS } from './form';
import type { MapView, Tool } from './map2d';
import { History } from './history';
import { nextTaskId, nextZoneId, setAt, withDefaults, type Assignment, type FieldProblem, type Scenario, type Vec2 } from './model';
import type { ChangeKind } from './planView';
import { TaskTable } from './taskTable';
import { $, showProblem, showTab } from './ui';
import { cropToArea, outlinesM, resolveDegrees, validateScenario } from './wasm';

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
  private history = new History((canUndo, canRedo) => {
    $<HTMLButtonElement>('undo').disabled = !canUndo;
    $<HTMLButtonElement>('redo').disabled = !canRedo;
  });
  /** While an undo or redo applies a state, it is not recorded again. */
  private restoring = false;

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
      const o = obj as Record<string, unknown>;
      if (o && typeof o === 'object' && o.type === 'FeatureCollection') {
        // A GeoJSON drawn in a GIS, or a plan's own export: the server reads it (hdnf-geo).
        try {
          this.setScenario(await scenarioFromGeojson(obj));
        } catch (e) {
          showProblem(this.errors, e);
        }
        return;
      }
      // A file saved from a job request ({"scenario": ...}) is accepted too.
      this.setScenario(o && typeof o === 'object' && 'scenario' in o && !('tasks' in o) ? o.scenario : obj);
    } finally {
      input.value = '';
    }
  }

  /** Replaces the scenario; the previous plan is dropped. The replacement can be undone. */
  setScenario(obj: unknown): void {
    this.hooks.replacing();
    const o = obj as Scenario | null;
    const inDegrees = !!o && typeof o === 'object' && (('depot_deg' in o && !('depot_m' in o)) || (Array.isArray(o.tasks) && o.tasks.some((t) => t && !('pos_m' in t) && 'pos_deg' in t)));
    this.scenario = withDefaults(inDegrees ? resolveDegrees(obj) : obj);
    this.selectedTask = null;
    this.errors.set('server', []);
    this.errors.set('input', []);
    this.hooks.replaced(this.scenario);
    this.changed('structure', false);
  }

  /** Loads the scenario an earlier visit left (the autosave); false when there is none. */
  restoreSaved(): boolean {
    const saved = History.saved();
    if (!saved || typeof saved !== 'object' || !Array.isArray((saved as Scenario).tasks)) return false;
    this.setScenario(saved);
    this.history.reset(this.scenario);
    return true;
  }

  undo(): void {
    this.restore(this.history.undo());
  }

  redo(): void {
    this.restore(this.history.redo());
  }

  private restore(state: unknown): void {
    if (!state) return;
    this.restoring = true;
    try {
      const area = JSON.stringify(this.scenario.area_m);
      this.scenario = withDefaults(state);
      this.selectedTask = null;
      if (JSON.stringify(this.scenario.area_m) !== area) this.hooks.replaced(this.scenario);
      this.changed('structure');
    } finally {
      this.restoring = false;
    }
  }

  /** A drawn outline, in metres: the disaster area, or a new no-fly zone (ground to 2 000 m). */
  addOutline(kind: 'area' | 'nofly', pts: Vec2[]): void {
    const ring = pts.map(([x, y]) => [Math.round(x * 10) / 10, Math.round(y * 10) / 10] as Vec2);
    if (kind === 'area') {
      this.scenario.area_polygon_m = ring;
      delete this.scenario.area_polygon_deg;
      // The lattice, the heatmap and the A* span the drawn area's box: the rectangle shrinks.
      const before = JSON.stringify(this.scenario.area_m);
      const cropped = withDefaults(cropToArea(this.scenario));
      if (JSON.stringify(cropped.area_m) !== before) {
        this.scenario = cropped;
        this.hooks.replaced(this.scenario);
      }
    } else {
      const zones = this.scenario.no_fly ?? [];
      zones.push({ id: nextZoneId(this.scenario), polygon_m: ring, floor_m: 0, ceiling_m: 2000 });
      this.scenario.no_fly = zones;
    }
    this.changed('structure');
  }

  /** Removes no-fly zone `j`, or the drawn area (`j` = -1). */
  deleteOutline(j: number): void {
    if (j < 0) {
      delete this.scenario.area_polygon_m;
      delete this.scenario.area_polygon_deg;
    } else {
      this.scenario.no_fly?.splice(j, 1);
      if (this.scenario.no_fly?.length === 0) delete this.scenario.no_fly;
    }
    this.changed('structure');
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

  /** The map tool in use. */
  get tool(): Tool {
    return this.map.tool;
  }

  /**
   * Sets `geo_origin` from the origin fields (degrees; both empty: none). Bad values are left
   * to the validation, which names the field.
   */
  setOrigin(lat: string, lon: string): void {
    if (lat.trim() === '' && lon.trim() === '') delete this.scenario.geo_origin;
    else this.scenario.geo_origin = { lat_deg: Number(lat), lon_deg: Number(lon), alt_m: this.scenario.geo_origin?.alt_m ?? 0 };
    this.changed('params');
  }

  setTool(t: Tool): void {
    if (t !== this.map.tool) this.map.cancelOutline();
    this.map.tool = t;
    $('mapbox').dataset.tool = t;
    for (const b of document.querySelectorAll<HTMLButtonElement>('#tools button')) b.classList.toggle('active', b.dataset.tool === t);
  }

  /**
   * After an edit. `structure`: tasks added, removed or re-numbered (the table is rebuilt);
   * `tasks`: task values; `params`: anything else.
   */
  private changed(kind: ChangeKind, markStale = true): void {
    if (!this.restoring) this.history.record(this.scenario, kind);
    this.errors.set('server', []);
    this.form.sync(this.scenario);
    const o = this.scenario.geo_origin;
    $<HTMLInputElement>('geo-lat').value = o ? String(o.lat_deg) : '';
    $<HTMLInputElement>('geo-lon').value = o ? String(o.lon_deg) : '';
    if (kind === 'structure') this.table.render(this.scenario, this.hooks.assignment());
    this.map.scenario = this.scenario;
    this.map.outlines = outlinesM(this.scenario);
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
