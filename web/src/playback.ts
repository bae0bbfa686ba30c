// The mission playback: a time slider and play/pause over the plan shown (the server's result or
// a re-plan). At each moment, every UAV's position on the 2D map and in the 3D view, and its C2
// SINR there, with the UAVs in outage marked. Positions and SINR come from the WASM module (the
// simulation's own interpolation and channel), not from code here.

import type { PlaybackMarker } from './map2d';
import type { Scenario, UavOut, Vec3 } from './model';
import { $ } from './ui';
import { Playback, type PlaybackUav } from './wasm';

/** Simulated seconds per real second while playing. */
const SPEED = 60;

export interface PlaybackHooks {
  /** The UAVs to draw at the time shown (none: the playback is off). */
  show(markers: PlaybackMarker[]): void;
}

export class PlaybackPanel {
  private pb: Playback | null = null;
  private pending: { s: Scenario; bs: readonly Vec3[]; uavs: readonly UavOut[] } | null = null;
  private colours: string[] = [];
  private gammaDb = 14;
  private playing = false;
  private last = 0;
  private raf = 0;
  private slider = $<HTMLInputElement>('pb-slider');
  private button = $<HTMLButtonElement>('pb-play');
  /** The state last shown, for the browser test. */
  shown: { t: number; uavs: (PlaybackUav | null)[] } = { t: 0, uavs: [] };

  constructor(private hooks: PlaybackHooks) {
    this.slider.addEventListener('input', () => {
      this.pause();
      this.showAt(Number(this.slider.value));
    });
    this.button.addEventListener('click', () => (this.playing ? this.pause() : this.play()));
    this.setEnabled(false);
  }

  /**
   * A plan to play back: the scenario it was made for, its stations and its UAVs. The WASM
   * playback is built when the slider is first used (a drag re-plans many times a second).
   */
  load(s: Scenario, bs: readonly Vec3[], uavs: readonly UavOut[], colours: string[]): void {
    this.pb?.free();
    this.pb = null;
    this.pending = { s, bs, uavs };
    this.colours = colours;
    this.gammaDb = s.radio.ctrl_sinr_db;
    const end = Math.ceil(uavs.reduce((m, u) => Math.max(m, u.trajectory.at(-1)?.[3] ?? 0), 0));
    this.slider.max = String(end);
    const t = Math.min(Number(this.slider.value) || 0, end);
    this.slider.value = String(t);
    this.setEnabled(end > 0);
    if (t > 0) this.showAt(t);
    else this.hooks.show([]);
  }

  private ensure(): Playback | null {
    if (!this.pb && this.pending) {
      const { s, bs, uavs } = this.pending;
      this.pending = null;
      try {
        this.pb = new Playback(s, bs, uavs.map((u) => u.trajectory));
      } catch (e) {
        console.warn('Playback:', e);
      }
    }
    return this.pb;
  }

  /** No plan: the playback is off. */
  clear(): void {
    this.pause();
    this.pb?.free();
    this.pb = null;
    this.pending = null;
    this.slider.value = '0';
    this.setEnabled(false);
    this.hooks.show([]);
    $('pb-time').textContent = '–';
    $('pb-uavs').textContent = '';
  }

  /** Shows the mission at `t` s. */
  showAt(t: number): void {
    const pb = this.ensure();
    if (!pb) return;
    const uavs = pb.at(t);
    this.shown = { t, uavs };
    const markers: PlaybackMarker[] = [];
    uavs.forEach((u, k) => {
      if (u) markers.push({ pos: u.pos, colour: this.colours[k] ?? '#888', outage: u.sinrDb < this.gammaDb });
    });
    this.hooks.show(markers);
    const m = Math.floor(t / 60);
    $('pb-time').textContent = `${m}:${String(Math.floor(t % 60)).padStart(2, '0')} (${t.toFixed(0)} s)`;
    const list = $('pb-uavs');
    list.textContent = '';
    uavs.forEach((u, k) => {
      if (!u) return;
      const li = document.createElement('li');
      const out = u.sinrDb < this.gammaDb;
      li.dataset.uav = String(k);
      li.classList.toggle('outage', out);
      const sw = document.createElement('i');
      sw.style.background = this.colours[k] ?? '#888';
      li.append(sw, `UAV ${k}: ${Number.isFinite(u.sinrDb) ? u.sinrDb.toFixed(1) : '–'} dB, ${u.pos[2].toFixed(0)} m${out ? ' · C2 outage' : ''}`);
      list.append(li);
    });
  }

  private play(): void {
    if (!this.ensure()) return;
    if (Number(this.slider.value) >= Number(this.slider.max)) this.slider.value = '0';
    this.playing = true;
    this.button.textContent = 'Pause';
    this.last = performance.now();
    const step = (now: number) => {
      if (!this.playing) return;
      const t = Math.min(Number(this.slider.max), Number(this.slider.value) + ((now - this.last) / 1000) * SPEED);
      this.last = now;
      this.slider.value = String(t);
      this.showAt(t);
      if (t >= Number(this.slider.max)) this.pause();
      else this.raf = requestAnimationFrame(step);
    };
    this.raf = requestAnimationFrame(step);
  }

  private pause(): void {
    this.playing = false;
    cancelAnimationFrame(this.raf);
    this.button.textContent = 'Play';
  }

  private setEnabled(on: boolean): void {
    this.slider.disabled = !on;
    this.button.disabled = !on;
  }
}
