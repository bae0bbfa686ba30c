// The HTTP API of `hdnf serve` (docs/SERVICE.md): JSON requests, problem+json errors, and the
// Server-Sent Events of a job.

import { JOB_EVENTS, type JobEventName, type PruneRule } from './generated/contract';
import type { FieldProblem, PlanResult, Scenario } from './model';

export interface Deployer {
  name: string;
  kind: string;
  default: boolean;
  uses_all_stations: boolean;
  /** One line for a planner (absent from an older server). */
  summary?: string;
}

export interface JobLinks {
  self: string;
  events: string;
  result: string;
  recording: string;
  geojson: string;
  missions: string;
  cancel: string;
}

export interface JobView {
  id: string;
  status: 'queued' | 'running' | 'done' | 'failed' | 'cancelled';
  error: string | null;
  last_stage: string;
  links: JobLinks;
}

export interface JobEvent {
  seq: number;
  job_id: string;
  event: JobEventName;
  data: Record<string, unknown>;
}

export interface PlanOptions {
  deployer?: string;
  strict?: boolean;
  local_search?: boolean;
  prune?: PruneRule;
}

/** An error answer of the API (RFC 9457), with its per-field errors. */
export class ProblemError extends Error {
  constructor(
    public status: number,
    public title: string,
    public detail: string,
    public errors: FieldProblem[],
  ) {
    super(detail || title || `HTTP ${status}`);
  }
}

async function problemOf(res: Response): Promise<ProblemError> {
  let body: Record<string, unknown> = {};
  try {
    body = await res.json();
  } catch {
    /* not JSON */
  }
  const errors = Array.isArray(body.errors) ? (body.errors as FieldProblem[]) : [];
  return new ProblemError(res.status, String(body.title ?? res.statusText), String(body.detail ?? ''), errors);
}

/** The question in flight, so that the calls refused at once ask the planner only once. */
let asking: Promise<boolean> | null = null;

/**
 * `fetch`, and on a 401 (a service started with `--auth-token-file`) the planner is asked for
 * the token once; it is kept in the `hdnf_token` cookie, which the event streams and the
 * download links send too, and the call is made again.
 */
async function apiFetch(url: string, init?: RequestInit): Promise<Response> {
  const res = await fetch(url, init);
  if (res.status !== 401) return res;
  asking ??= new Promise<boolean>((resolve) => {
    const token = window.prompt('This planning service asks for its access token:')?.trim();
    if (token) document.cookie = `hdnf_token=${token}; path=/; SameSite=Strict`;
    resolve(!!token);
  }).finally(() => {
    asking = null;
  });
  return (await asking) ? fetch(url, init) : res;
}

async function getJson<T>(url: string): Promise<T> {
  const res = await apiFetch(url, { headers: { accept: 'application/json' } });
  if (!res.ok) throw await problemOf(res);
  return (await res.json()) as T;
}

export function exampleScenario(areaM: number, seed: number, tasks?: number, maxBs?: number): Promise<Scenario> {
  const q = new URLSearchParams({ area_m: String(areaM), seed: String(seed) });
  if (tasks !== undefined) q.set('tasks', String(tasks));
  if (maxBs !== undefined) q.set('max_bs', String(maxBs));
  return getJson<Scenario>(`/api/v1/scenarios/example?${q}`);
}

export function deployers(): Promise<Deployer[]> {
  return getJson<Deployer[]>('/api/v1/deployers');
}

export async function submitJob(scenario: Scenario, options: PlanOptions): Promise<JobView> {
  const res = await apiFetch('/api/v1/jobs', {
    method: 'POST',
    headers: { 'content-type': 'application/json', accept: 'application/json' },
    body: JSON.stringify({ scenario, options }),
  });
  if (!res.ok) throw await problemOf(res);
  return (await res.json()) as JobView;
}

/** The scenario a GeoJSON FeatureCollection describes (`POST /api/v1/scenarios/from-geojson`). */
export async function scenarioFromGeojson(doc: unknown): Promise<Scenario> {
  const res = await apiFetch('/api/v1/scenarios/from-geojson', {
    method: 'POST',
    headers: { 'content-type': 'application/geo+json', accept: 'application/json' },
    body: JSON.stringify(doc),
  });
  if (!res.ok) throw await problemOf(res);
  return (await res.json()) as Scenario;
}

export function fetchResult(job: JobView): Promise<PlanResult> {
  return getJson<PlanResult>(job.links.result);
}

export function fetchJob(job: JobView): Promise<JobView> {
  return getJson<JobView>(job.links.self);
}

/** Asks the server to cancel; false when the job was already over (409). */
export async function cancelJob(job: JobView): Promise<boolean> {
  const res = await apiFetch(job.links.cancel, { method: 'POST' });
  if (res.status === 409) return false;
  if (!res.ok) throw await problemOf(res);
  return true;
}

/** The events after which a job's stream ends. */
export const TERMINAL: ReadonlySet<JobEventName> = new Set<JobEventName>(['done', 'failed', 'cancelled']);

/**
 * Follows a job's events. Each event is delivered once, in order (a reconnection replays the
 * past events; those already seen are dropped by `seq`). The stream is closed after the
 * terminal event. Returns a function that closes it early.
 */
export function followJob(job: JobView, onEvent: (e: JobEvent) => void, onLost: (why: string) => void): () => void {
  const es = new EventSource(job.links.events);
  let lastSeq = -1;
  let closed = false;
  const close = () => {
    closed = true;
    es.close();
  };
  const handle = (msg: MessageEvent) => {
    if (closed) return;
    let ev: JobEvent;
    try {
      ev = JSON.parse(msg.data) as JobEvent;
    } catch {
      return;
    }
    if (typeof ev.seq === 'number') {
      if (ev.seq <= lastSeq) return;
      lastSeq = ev.seq;
    }
    if (TERMINAL.has(ev.event)) close();
    onEvent(ev);
  };
  for (const name of JOB_EVENTS) es.addEventListener(name, handle as EventListener);
  es.onmessage = handle;
  es.onerror = () => {
    if (closed) return;
    // EventSource reconnects by itself while the server is up; report only a closed stream.
    if (es.readyState === EventSource.CLOSED) {
      close();
      onLost('the event stream was closed');
    }
  };
  return close;
}
