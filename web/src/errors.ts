// Field errors: every error of `validate_scenario` or of a 422 answer is attached to the field
// its JSON pointer names (or to the nearest enclosing field the editor shows), and listed in the
// problems panel. Pointers are shown in the request's form, `/scenario/tasks/3/window_s`;
// `validate_scenario` gives them relative to the scenario and is prefixed here.

import type { FieldProblem } from './model';

interface FieldSlot {
  /** Where the error message goes (after the input, inside the field's box or table cell). */
  anchor: HTMLElement;
  /** The inputs to mark as invalid. */
  inputs: HTMLElement[];
  /** Makes the field visible (opens its section or tab, scrolls to it). */
  reveal?: () => void;
}

export type ErrorSource = 'local' | 'server' | 'input';

export class FieldErrors {
  private slots = new Map<string, FieldSlot>();
  private problems: (FieldProblem & { source: ErrorSource })[] = [];
  private shown: HTMLElement[] = [];
  private marked: HTMLElement[] = [];
  /** The pointer of the field an unattached error falls back to (the problems panel). */
  fallback: FieldSlot | null = null;
  onChange: (count: number) => void = () => {};

  constructor(private listEl: HTMLElement) {}

  register(pointer: string, anchor: HTMLElement, inputs: HTMLElement[], reveal?: () => void): void {
    this.slots.set(pointer, { anchor, inputs, reveal });
  }

  /** Forgets the slots whose pointer starts with `prefix` (a re-rendered table). */
  unregisterPrefix(prefix: string): void {
    for (const k of [...this.slots.keys()]) if (k === prefix || k.startsWith(prefix + '/')) this.slots.delete(k);
  }

  /** Replaces the errors of one source and shows them all. */
  set(source: ErrorSource, list: FieldProblem[]): void {
    this.problems = this.problems.filter((p) => p.source !== source).concat(list.map((p) => ({ ...p, source })));
    this.render();
  }

  /** Drops the input-format errors (a field that holds no number) of one pointer. */
  clearInput(pointer: string): void {
    const before = this.problems.length;
    this.problems = this.problems.filter((p) => !(p.source === 'input' && p.pointer === pointer));
    if (this.problems.length !== before) this.render();
  }

  addInput(pointer: string, detail: string): void {
    this.problems = this.problems.filter((p) => !(p.source === 'input' && p.pointer === pointer));
    this.problems.push({ pointer, detail, source: 'input' });
    this.render();
  }

  count(source?: ErrorSource): number {
    return source ? this.problems.filter((p) => p.source === source).length : this.problems.length;
  }

  all(): FieldProblem[] {
    return this.problems.map(({ pointer, detail }) => ({ pointer, detail }));
  }

  /** The slot for a pointer: itself, or its nearest registered ancestor. */
  private slotFor(pointer: string): FieldSlot | null {
    for (let p = pointer; p.length > 0; p = p.slice(0, p.lastIndexOf('/'))) {
      const s = this.slots.get(p);
      if (s) return s;
    }
    return null;
  }

  /** Reveals the first error's field. */
  revealFirst(): void {
    const first = this.problems[0];
    if (!first) return;
    const slot = this.slotFor(first.pointer);
    slot?.reveal?.();
    (slot?.inputs[0] ?? slot?.anchor)?.scrollIntoView({ block: 'nearest' });
  }

  /** Shows the errors again (after a re-render of the fields). */
  render(): void {
    for (const el of this.shown) el.remove();
    for (const el of this.marked) el.classList.remove('invalid');
    this.shown = [];
    this.marked = [];
    this.listEl.replaceChildren();
    for (const p of this.problems) {
      const slot = this.slotFor(p.pointer) ?? this.fallback;
      if (slot) {
        const el = document.createElement('div');
        el.className = 'field-error';
        el.dataset.testid = 'field-error';
        el.dataset.pointer = p.pointer;
        el.setAttribute('role', 'alert');
        el.textContent = p.detail;
        slot.anchor.appendChild(el);
        this.shown.push(el);
        for (const inp of slot.inputs) {
          inp.classList.add('invalid');
          this.marked.push(inp);
        }
      }
      const li = document.createElement('li');
      const code = document.createElement('code');
      code.textContent = p.pointer || '/';
      const text = document.createElement('span');
      text.textContent = ` ${p.detail}`;
      li.append(code, text);
      li.dataset.problemPointer = p.pointer;
      li.title = 'Show the field';
      li.addEventListener('click', () => {
        const s = this.slotFor(p.pointer);
        s?.reveal?.();
        const target = s?.inputs[0] ?? s?.anchor;
        target?.scrollIntoView({ block: 'center' });
        if (target instanceof HTMLInputElement || target instanceof HTMLSelectElement) target.focus();
      });
      this.listEl.appendChild(li);
    }
    this.onChange(this.problems.length);
  }
}

/** `validate_scenario`'s pointers are relative to the scenario; the request's are not. */
export function scenarioPointer(p: string): string {
  return p === '' ? '/scenario' : `/scenario${p.startsWith('/') ? p : '/' + p}`;
}
