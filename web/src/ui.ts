// Small helpers of the page shared by its modules: element look-up, the status bar, tabs,
// downloads.

import { ProblemError } from './api';
import type { FieldErrors } from './errors';
import { clamp } from './model';

export const $ = <T extends HTMLElement = HTMLElement>(id: string) => document.getElementById(id) as T;

export function download(name: string, text: string, type = 'application/json'): void {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/** The status bar: the stage's name, the status badge and (when given) the progress, 0–1. */
export function setStage(stage: string, status: string, progress?: number): void {
  $('stage-name').textContent = stage;
  const st = $('status');
  st.textContent = status;
  st.className = `status ${status}`;
  if (progress !== undefined) {
    const pct = Math.round(clamp(progress, 0, 1) * 100);
    $('progress-fill').style.width = `${pct}%`;
    $('progress-bar').setAttribute('aria-valuenow', String(pct));
  }
  const bar = $('progress-bar');
  bar.classList.toggle('failed', status === 'failed');
  bar.classList.toggle('cancelled', status === 'cancelled');
}

/** Plan and Cancel while a job runs (or not). */
export function setRunning(on: boolean): void {
  $<HTMLButtonElement>('plan-button').disabled = on;
  $<HTMLButtonElement>('cancel-button').disabled = !on;
}

export function showTab(name: string): void {
  for (const b of document.querySelectorAll<HTMLButtonElement>('.tabs button')) b.classList.toggle('active', b.dataset.tab === name);
  for (const p of document.querySelectorAll<HTMLElement>('.tabpane')) p.classList.toggle('hidden', p.dataset.pane !== name);
}

/** An API error: its field errors where they belong, and the status bar. */
export function showProblem(errors: FieldErrors, e: unknown): void {
  if (e instanceof ProblemError) {
    if (e.errors.length) {
      errors.set('server', e.errors);
      errors.revealFirst();
    } else errors.set('server', [{ pointer: '/scenario', detail: `${e.status} ${e.title}: ${e.detail}` }]);
    setStage(`rejected: ${e.status} ${e.title}`, 'rejected', 0);
  } else {
    setStage(`error: ${String(e)}`, 'error', 0);
  }
}
