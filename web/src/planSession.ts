// A plan job on the server: submitted over the API, its Server-Sent Events followed and played
// back in order (each deployment snapshot a moment on screen), cancelled, and its result
// fetched and delivered. The status bar shows its stages.

import { cancelJob, fetchResult, followJob, submitJob, type JobEvent, type JobView, type PlanOptions } from './api';
import type { Metrics, PlanResult, Scenario, UavOut, Vec3 } from './model';
import { $, setRunning, setStage } from './ui';

/** Minimum time each deployment snapshot stays on screen while a plan streams, ms. */
const SNAPSHOT_MS = 45;

/** What a job shows as it goes. */
export interface PlanListener {
  /** The server took the job: the previous plan goes; `planned` is the scenario being planned. */
  accepted(planned: Scenario): void;
  /** The submission failed (an API error, or no answer). */
  rejected(e: unknown): void;
  /** Stage One's routes (task ids per UAV) and the tasks it left out. */
  stageOne(routes: number[][], unassigned: { id: number }[]): void;
  /** Stations of the deployment so far. */
  stations(bs: Vec3[]): void;
  /** The stations the pruning removed. */
  pruned(removed: Vec3[]): void;
  /** One UAV's trajectory; returns how many UAVs have one now. */
  trajectory(u: UavOut): number;
  metrics(m: Metrics): void;
  /** The job's result. */
  result(r: PlanResult, job: JobView): void;
}

/** Reports, at compile time, an event of the contract that the page does not handle. */
function unhandled(event: never): void {
  console.warn('job event not handled:', event);
}

export class PlanSession {
  private job: JobView | null = null;
  private planned: Scenario | null = null;
  private closeStream: (() => void) | null = null;
  private queue: JobEvent[] = [];
  private playing = false;
  private running = false;

  constructor(private listener: PlanListener) {}

  private setRunning(on: boolean): void {
    this.running = on;
    setRunning(on);
  }

  /** Submits a plan of `scenario` (a snapshot: it is not copied) and follows the job. */
  async start(scenario: Scenario, options: PlanOptions): Promise<void> {
    this.closeStream?.();
    this.queue = [];
    this.setRunning(true);
    setStage('submitting', 'submitting', 0.01);
    let job: JobView;
    try {
      job = await submitJob(scenario, options);
    } catch (e) {
      this.setRunning(false);
      this.listener.rejected(e);
      return;
    }
    this.job = job;
    this.planned = scenario;
    this.listener.accepted(scenario);
    setStage('queued', job.status, 0.02);
    this.closeStream = followJob(
      job,
      (ev) => {
        this.queue.push(ev);
        void this.play();
      },
      (why) => {
        this.setRunning(false);
        setStage(why, 'failed');
      },
    );
  }

  /** Asks the server to cancel the job; the stream then reports the end. */
  async cancel(): Promise<void> {
    if (!this.job) return;
    try {
      await cancelJob(this.job);
      $('stage-name').textContent = 'cancelling…';
    } catch (e) {
      console.warn('cancel:', e);
    }
  }

  /** Another scenario replaces the planned one: a running job is no longer followed, and cancelled. */
  abandon(): void {
    if (this.job && this.closeStream && this.running) {
      const job = this.job;
      this.closeStream();
      void cancelJob(job).catch(() => {});
      this.setRunning(false);
      setStage('previous plan cancelled', 'cancelled', 0);
    }
    this.job = null;
    this.planned = null;
    this.queue = [];
  }

  /** Plays the queued events in order; deployment snapshots stay on screen a moment each. */
  private async play(): Promise<void> {
    if (this.playing) return;
    this.playing = true;
    try {
      while (this.queue.length) {
        const ev = this.queue.shift()!;
        await this.onEvent(ev);
        if (ev.event === 'deploy_snapshot') {
          const left = this.queue.filter((q) => q.event === 'deploy_snapshot').length;
          await new Promise((r) => setTimeout(r, left > 40 ? SNAPSHOT_MS / 2 : SNAPSHOT_MS));
        }
      }
    } finally {
      this.playing = false;
    }
  }

  private async onEvent(ev: JobEvent): Promise<void> {
    const job = this.job;
    const s = this.planned;
    if (!job || ev.job_id !== job.id || !s) return;
    const d = ev.data;
    const l = this.listener;
    const name = ev.event;
    switch (name) {
      case 'accepted':
        setStage('Stage One: assigning tasks', 'running', 0.04);
        break;
      case 'stage_one':
        l.stageOne((d.routes as number[][]) ?? [], (d.unassigned as { id: number }[]) ?? []);
        setStage('Deploying UAV-BSs', 'running', 0.15);
        break;
      case 'deploy_snapshot': {
        const step = Number(d.step ?? 0);
        l.stations(d.bs as Vec3[]);
        setStage(`Deploying UAV-BSs: step ${step + 1}`, 'running', 0.15 + 0.45 * Math.min(1, (step + 1) / Math.max(1, s.ecsn.max_bs)));
        break;
      }
      case 'deployed':
        l.stations(d.bs as Vec3[]);
        setStage('Pruning stations (Algorithm 3)', 'running', 0.62);
        break;
      case 'pruned':
        l.stations(d.bs as Vec3[]);
        l.pruned((d.removed ?? []) as Vec3[]);
        setStage('3D A* trajectories', 'running', 0.66);
        break;
      case 'trajectory': {
        const n = l.trajectory(d.uav as UavOut);
        setStage(`3D A* trajectories: ${n}/${s.fleet.uavs}`, 'running', 0.66 + 0.28 * (n / Math.max(1, s.fleet.uavs)));
        break;
      }
      case 'metrics':
        l.metrics(d.metrics as Metrics);
        setStage('Fetching the result', 'running', 0.97);
        break;
      case 'done': {
        try {
          const result = await fetchResult(job);
          if (this.job !== job) return; // another scenario was loaded meanwhile
          l.result(result, job);
          setStage('Done', 'done', 1);
        } catch (e) {
          setStage(`result: ${String(e)}`, 'failed', 1);
        }
        this.setRunning(false);
        break;
      }
      case 'failed':
        this.setRunning(false);
        setStage(`failed: ${String(d.error ?? '')}`, 'failed', 1);
        break;
      case 'cancelled':
        this.setRunning(false);
        setStage('cancelled by request', 'cancelled');
        break;
      default:
        unhandled(name);
    }
  }
}
