// Undo and redo of the scenario's edits, and the autosave that keeps the scenario across a
// reload (localStorage). Each state is the scenario's JSON text; the steps of one gesture (a
// drag: many moves within a moment) make one undo step.

const KEY = 'hdnf.scenario.v1';
/** Edits of one kind this close together are one undo step (a drag), ms. */
const COALESCE_MS = 600;
/** Undo steps kept. */
const DEPTH = 100;

export class History {
  private undoStack: string[] = [];
  private redoStack: string[] = [];
  private current: string | null = null;
  private lastKind = '';
  private lastAt = 0;

  constructor(private onChange: (canUndo: boolean, canRedo: boolean) => void) {}

  /** The scenario saved by an earlier visit, if any. */
  static saved(): unknown {
    try {
      const text = window.localStorage.getItem(KEY);
      return text ? JSON.parse(text) : null;
    } catch {
      return null;
    }
  }

  /** Forgets every step (a new scenario replaced the old one) and starts from `state`. */
  reset(state: unknown): void {
    this.undoStack = [];
    this.redoStack = [];
    this.current = JSON.stringify(state);
    this.lastKind = '';
    this.save();
    this.notify();
  }

  /** After an edit of `kind`: the state before it becomes an undo step (or joins the last). */
  record(state: unknown, kind: string): void {
    const next = JSON.stringify(state);
    if (next === this.current) return;
    const now = performance.now();
    const coalesce = kind === this.lastKind && kind !== 'structure' && now - this.lastAt < COALESCE_MS;
    if (this.current !== null && !coalesce) {
      this.undoStack.push(this.current);
      if (this.undoStack.length > DEPTH) this.undoStack.shift();
    }
    this.redoStack = [];
    this.current = next;
    this.lastKind = kind;
    this.lastAt = now;
    this.save();
    this.notify();
  }

  /** The state to go back to, or null. */
  undo(): unknown {
    const prev = this.undoStack.pop();
    if (prev === undefined || this.current === null) return null;
    this.redoStack.push(this.current);
    return this.moveTo(prev);
  }

  /** The state undone last, or null. */
  redo(): unknown {
    const next = this.redoStack.pop();
    if (next === undefined || this.current === null) return null;
    this.undoStack.push(this.current);
    return this.moveTo(next);
  }

  get canUndo(): boolean {
    return this.undoStack.length > 0;
  }

  get canRedo(): boolean {
    return this.redoStack.length > 0;
  }

  private moveTo(state: string): unknown {
    this.current = state;
    this.lastKind = '';
    this.save();
    this.notify();
    return JSON.parse(state);
  }

  private save(): void {
    try {
      if (this.current !== null) window.localStorage.setItem(KEY, this.current);
    } catch {
      // Storage full or disabled: the page works without it.
    }
  }

  private notify(): void {
    this.onChange(this.canUndo, this.canRedo);
  }
}
