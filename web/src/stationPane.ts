// The station tab: the selected UAV-BS's position and altitude, editable (each change re-plans).

import type { StationMove, Vec2, Vec3 } from './model';
import { $ } from './ui';

export interface StationPaneData {
  i: number;
  /** Its position now, m. */
  q: Vec3;
  /** The altitude range (`ecsn.alt_m`) of the plan, m. */
  alt: Vec2;
  reaches: boolean;
}

/**
 * Builds the pane for a station, or the hint when none is selected. `current` gives the
 * station's position at the time of an edit; `move` asks for the re-plan.
 */
export function renderStationPane(d: StationPaneData | null, current: () => Vec3 | undefined, move: (m: StationMove, done: boolean) => void): void {
  const pane = $('station-pane');
  if (!d) {
    pane.innerHTML = '<p class="hint">After a plan, select a station on the map (or drag it) to move it. The mouse wheel over a station changes its altitude.</p>';
    return;
  }
  const { i, q, reaches } = d;
  const [hmin, hmax] = d.alt;
  pane.innerHTML = `
      <h2>Station S${i}</h2>
      <div class="field"><label for="st-x">x (m)</label><input id="st-x" data-testid="station-x" type="number" step="10" value="${q[0].toFixed(1)}"></div>
      <div class="field"><label for="st-y">y (m)</label><input id="st-y" data-testid="station-y" type="number" step="10" value="${q[1].toFixed(1)}"></div>
      <div class="field"><label for="st-h">altitude h (m)</label><input id="st-h" data-testid="station-h" type="number" step="5" min="${hmin}" max="${hmax}" value="${q[2].toFixed(1)}"></div>
      <div class="field"><label for="st-hr">altitude</label><input id="st-hr" data-testid="station-h-slider" type="range" step="1" min="${hmin}" max="${hmax}" value="${q[2]}"></div>
      <div class="facts">${reaches ? 'A backhaul path joins it to the depot.' : 'No backhaul path to the depot: it relays no C2.'}</div>`;
  const read = () => ({ x: Number($<HTMLInputElement>('st-x').value), y: Number($<HTMLInputElement>('st-y').value), h: Number($<HTMLInputElement>('st-h').value) });
  for (const id of ['st-x', 'st-y', 'st-h']) {
    $<HTMLInputElement>(id).addEventListener('change', () => {
      const p = read();
      if ([p.x, p.y, p.h].every(Number.isFinite)) move({ i, ...p }, true);
    });
  }
  const slider = $<HTMLInputElement>('st-hr');
  const fromSlider = (done: boolean) => {
    const cur = current();
    if (cur) move({ i, x: cur[0], y: cur[1], h: Number(slider.value) }, done);
  };
  slider.addEventListener('input', () => fromSlider(false));
  slider.addEventListener('change', () => fromSlider(true));
}

/** Updates the pane's values in place (it is not rebuilt while a station is dragged). */
export function syncStationPane(q: Vec3 | undefined): void {
  const x = document.getElementById('st-x') as HTMLInputElement | null;
  if (!q || !x) return;
  const set = (id: string, v: number) => {
    const el = $<HTMLInputElement>(id);
    if (document.activeElement !== el) el.value = v.toFixed(1);
  };
  set('st-x', q[0]);
  set('st-y', q[1]);
  set('st-h', q[2]);
  const r = $<HTMLInputElement>('st-hr');
  if (document.activeElement !== r) r.value = String(q[2]);
}
