// The 2D map: coverage heatmap (a SINR slice), its Γ_ctrl and backhaul-threshold contours, the
// backhaul links, the stations, the routes with their outage segments, the tasks and the depot.
// It edits by pointer: add, move and delete tasks, drag the depot, drag a station (re-planning),
// the wheel over a station changes its altitude; draw the disaster area and no-fly zones as
// polygons (click the vertices, click the first one or double-click to close, Escape to drop).
// It also draws the drawn area, the zones, and the UAVs of the mission playback.

import { paintSlice, sinrRange } from './colormap';
import { contours, type Polyline } from './contour';
import type { Scenario, Vec2, Vec3 } from './model';

export type Tool = 'select' | 'add' | 'delete' | 'area' | 'nofly';

/** A UAV of the mission playback, at one moment. */
export interface PlaybackMarker {
  pos: Vec3;
  colour: string;
  outage: boolean;
}

export interface Slice {
  values: Float32Array;
  n: number;
  W: number;
  H: number;
  alt: number;
}

export interface RouteView {
  colour: string;
  /** [x, y] per trajectory point. */
  pts: [number, number][];
  /** Per segment (pts[i] → pts[i+1]): C2 lost somewhere on it. */
  outage: boolean[];
}

export interface MapEvents {
  addTask(x: number, y: number): void;
  moveTask(index: number, x: number, y: number, done: boolean): void;
  deleteTask(index: number): void;
  selectTask(index: number | null): void;
  moveDepot(x: number, y: number, done: boolean): void;
  moveStation(i: number, x: number, y: number, done: boolean): void;
  stationAltitude(i: number, delta: number): void;
  selectStation(i: number | null): void;
  /** A drawn outline is closed: the area, or a new no-fly zone (m). */
  outline(kind: 'area' | 'nofly', pts: Vec2[]): void;
  /** Delete mode on no-fly zone `j`. */
  deleteOutline(j: number): void;
  /** The pointer is over the map at (x, y) m, or left it (null). */
  pointer(at: Vec2 | null): void;
}

/** Ray casting: whether (x, y) lies inside the ring (for hit tests on the screen only). */
function insideRing(ring: readonly Vec2[], x: number, y: number): boolean {
  let inside = false;
  for (let i = 0, j = ring.length - 1; i < ring.length; j = i++) {
    const [xi, yi] = ring[i];
    const [xj, yj] = ring[j];
    if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

export interface Layers {
  heatmap: boolean;
  contours: boolean;
  links: boolean;
  routes: boolean;
  labels: boolean;
}

const MARGIN = { l: 50, r: 14, t: 12, b: 32 };
const RED = '#e8112d';
const BLUE = '#1565ff';
const HIT_PX = 10;

type Hit = { kind: 'station'; i: number } | { kind: 'depot' } | { kind: 'task'; i: number } | null;

export class MapView {
  readonly canvas: HTMLCanvasElement;
  private ctx: CanvasRenderingContext2D;
  private heat = document.createElement('canvas');
  private tooltip: HTMLElement;
  private dpr = 1;
  private cssW = 0;
  private cssH = 0;
  private frame = 0;

  scenario: Scenario | null = null;
  stations: Vec3[] = [];
  /** Stations the pruning removed (SPEC §9): drawn hollow and dashed where they were placed. */
  pruned: Vec3[] = [];
  reaches: boolean[] = [];
  links: [number, number][] = [];
  routes: RouteView[] = [];
  taskColour = new Map<number, string>();
  failedTasks = new Set<number>();
  selectedTask: number | null = null;
  selectedStation: number | null = null;
  tool: Tool = 'select';
  layers: Layers = { heatmap: true, contours: true, links: true, routes: true, labels: true };
  /** While the deployer streams its snapshots, stations are drawn as provisional. */
  provisional = false;
  /** The UAVs of the mission playback at the time shown (none when it is off). */
  playback: PlaybackMarker[] = [];
  /** The drawn area's and the zones' outlines in metres (set with the scenario). */
  outlines: { area: Vec2[] | null; zones: (Vec2[] | null)[] } = { area: null, zones: [] };
  /** The outline being drawn, m. */
  private drawing: Vec2[] = [];
  private hover: Vec2 | null = null;

  private slice: Slice | null = null;
  private gammaDb = 14;
  private backhaulDb = 12;
  private lineGamma: Polyline[] = [];
  private lineBackhaul: Polyline[] = [];
  private drag: { hit: Exclude<Hit, null>; pointerId: number; moved: boolean; dx: number; dy: number } | null = null;

  constructor(canvas: HTMLCanvasElement, tooltip: HTMLElement, private events: MapEvents) {
    this.canvas = canvas;
    this.tooltip = tooltip;
    this.ctx = canvas.getContext('2d')!;
    new ResizeObserver(() => this.resize()).observe(canvas.parentElement!);
    this.resize();
    canvas.addEventListener('pointerdown', (e) => this.onDown(e));
    canvas.addEventListener('pointermove', (e) => this.onMove(e));
    canvas.addEventListener('pointerup', (e) => this.onUp(e));
    canvas.addEventListener('pointercancel', (e) => this.onUp(e));
    canvas.addEventListener('pointerleave', () => {
      this.tooltip.classList.add('hidden');
      this.events.pointer(null);
    });
    canvas.addEventListener('dblclick', (e) => {
      if (this.tool === 'area' || this.tool === 'nofly') {
        e.preventDefault();
        this.finishOutline();
      }
    });
    canvas.addEventListener('wheel', (e) => this.onWheel(e), { passive: false });
    canvas.addEventListener('contextmenu', (e) => {
      const hit = this.hitTest(e.offsetX, e.offsetY);
      if (hit?.kind === 'task') {
        e.preventDefault();
        this.events.deleteTask(hit.i);
      }
    });
  }

  // ---- coordinates -------------------------------------------------------------------------

  private layout(): { ox: number; oy: number; k: number; W: number; H: number } {
    const W = this.scenario?.area_m[0] || 1;
    const H = this.scenario?.area_m[1] || 1;
    const aw = Math.max(10, this.cssW - MARGIN.l - MARGIN.r);
    const ah = Math.max(10, this.cssH - MARGIN.t - MARGIN.b);
    const k = Math.min(aw / W, ah / H);
    return { ox: MARGIN.l + (aw - W * k) / 2, oy: MARGIN.t + (ah - H * k) / 2, k, W, H };
  }

  /** World metres → canvas CSS pixels. */
  toScreen(x: number, y: number): [number, number] {
    const { ox, oy, k, H } = this.layout();
    return [ox + x * k, oy + (H - y) * k];
  }

  toWorld(px: number, py: number): [number, number] {
    const { ox, oy, k, H } = this.layout();
    return [(px - ox) / k, H - (py - oy) / k];
  }

  /** Client coordinates of station i's marker (for the browser test). */
  stationClientPos(i: number): { x: number; y: number } | null {
    const q = this.stations[i];
    if (!q) return null;
    const r = this.canvas.getBoundingClientRect();
    const [sx, sy] = this.toScreen(q[0], q[1]);
    return { x: r.left + sx, y: r.top + sy };
  }

  // ---- data --------------------------------------------------------------------------------

  setThresholds(gammaDb: number, backhaulDb: number): void {
    if (gammaDb !== this.gammaDb || backhaulDb !== this.backhaulDb) {
      this.gammaDb = gammaDb;
      this.backhaulDb = backhaulDb;
      if (this.slice) this.setSlice(this.slice);
    }
  }

  setSlice(slice: Slice | null): void {
    this.slice = slice;
    if (!slice) {
      this.lineGamma = [];
      this.lineBackhaul = [];
      this.request();
      return;
    }
    const { n, values } = slice;
    if (this.heat.width !== n) {
      this.heat.width = n;
      this.heat.height = n;
    }
    const hctx = this.heat.getContext('2d')!;
    const img = hctx.createImageData(n, n);
    const [lo, hi] = sinrRange(this.gammaDb);
    paintSlice(values, n, lo, hi, img.data);
    hctx.putImageData(img, 0, 0);
    this.lineGamma = contours(values, n, this.gammaDb);
    this.lineBackhaul = contours(values, n, this.backhaulDb);
    this.request();
  }

  /** The heatmap image (north up), shared with the 3D view's slice plane. */
  heatCanvas(): HTMLCanvasElement | null {
    return this.slice ? this.heat : null;
  }

  currentSlice(): Slice | null {
    return this.slice;
  }

  // ---- drawing -----------------------------------------------------------------------------

  private resize(): void {
    const box = this.canvas.parentElement!.getBoundingClientRect();
    this.dpr = window.devicePixelRatio || 1;
    this.cssW = Math.max(1, Math.floor(box.width));
    this.cssH = Math.max(1, Math.floor(box.height));
    this.canvas.width = Math.round(this.cssW * this.dpr);
    this.canvas.height = Math.round(this.cssH * this.dpr);
    this.draw();
  }

  request(): void {
    if (this.frame) return;
    this.frame = requestAnimationFrame(() => {
      this.frame = 0;
      this.draw();
    });
  }

  draw(): void {
    const c = this.ctx;
    c.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    c.fillStyle = '#ffffff';
    c.fillRect(0, 0, this.cssW, this.cssH);
    const s = this.scenario;
    if (!s) return;
    const { ox, oy, k, W, H } = this.layout();
    const pw = W * k;
    const ph = H * k;

    // Heatmap, or a plain ground.
    if (this.slice && this.layers.heatmap && this.slice.W === W && this.slice.H === H) {
      c.imageSmoothingEnabled = true;
      c.imageSmoothingQuality = 'high';
      c.drawImage(this.heat, ox, oy, pw, ph);
    } else {
      c.fillStyle = '#f1f4f8';
      c.fillRect(ox, oy, pw, ph);
    }
    this.drawAxes(ox, oy, pw, ph, W, H);

    c.save();
    c.beginPath();
    c.rect(ox, oy, pw, ph);
    c.clip();
    if (this.slice && this.layers.contours && this.slice.W === W && this.slice.H === H) {
      this.drawContours(this.lineBackhaul, BLUE, [7, 5]);
      this.drawContours(this.lineGamma, RED, []);
    }
    this.drawAirspace(ox, oy, pw, ph);
    if (this.layers.links) this.drawLinks();
    if (this.layers.routes) this.drawRoutes();
    this.drawTasks();
    this.drawDepot();
    this.drawPruned();
    this.drawStations();
    this.drawPlayback();
    this.drawOutlineInProgress();
    c.restore();
  }

  /** The drawn area (the outside shaded, a dashed outline) and the no-fly zones (hatched red). */
  private drawAirspace(ox: number, oy: number, pw: number, ph: number): void {
    const s = this.scenario;
    if (!s) return;
    const c = this.ctx;
    const path = (ring: readonly Vec2[]) => {
      ring.forEach(([x, y], i) => {
        const [sx, sy] = this.toScreen(x, y);
        if (i === 0) c.moveTo(sx, sy);
        else c.lineTo(sx, sy);
      });
      c.closePath();
    };
    const area = this.outlines.area;
    if (Array.isArray(area) && area.length >= 3) {
      c.beginPath();
      c.rect(ox, oy, pw, ph);
      path(area);
      c.fillStyle = 'rgba(40, 46, 56, 0.28)';
      c.fill('evenodd');
      c.beginPath();
      path(area);
      c.setLineDash([8, 5]);
      c.strokeStyle = '#1d232c';
      c.lineWidth = 2;
      c.stroke();
      c.setLineDash([]);
    }
    for (const [j, z] of (s.no_fly ?? []).entries()) {
      const ring = this.outlines.zones[j];
      if (!Array.isArray(ring) || ring.length < 3) continue;
      c.save();
      c.beginPath();
      path(ring);
      c.fillStyle = 'rgba(200, 20, 40, 0.22)';
      c.fill();
      c.clip();
      // Hatching, 8 px apart.
      c.beginPath();
      for (let d = -ph; d < pw + ph; d += 8) {
        c.moveTo(ox + d, oy);
        c.lineTo(ox + d - ph, oy + ph);
      }
      c.strokeStyle = 'rgba(160, 0, 20, 0.45)';
      c.lineWidth = 1;
      c.stroke();
      c.restore();
      c.beginPath();
      path(ring);
      c.strokeStyle = '#a00014';
      c.lineWidth = 2;
      c.stroke();
      if (this.layers.labels) {
        const cx = ring.reduce((a, p) => a + p[0], 0) / ring.length;
        const cy = ring.reduce((a, p) => a + p[1], 0) / ring.length;
        const [sx, sy] = this.toScreen(cx, cy);
        c.textAlign = 'center';
        c.textBaseline = 'middle';
        this.label(`${z.id} · ${Math.round(z.floor_m ?? 0)}–${Math.round(z.ceiling_m ?? 2000)} m`, sx, sy, '#7a0010', 'rgba(255,255,255,0.85)');
      }
    }
  }

  /** The outline being drawn, with a rubber band to the pointer. */
  private drawOutlineInProgress(): void {
    if (!this.drawing.length) return;
    const c = this.ctx;
    const pts = this.hover ? [...this.drawing, this.hover] : this.drawing;
    c.beginPath();
    pts.forEach(([x, y], i) => {
      const [sx, sy] = this.toScreen(x, y);
      if (i === 0) c.moveTo(sx, sy);
      else c.lineTo(sx, sy);
    });
    c.strokeStyle = this.tool === 'nofly' ? '#a00014' : '#1d232c';
    c.lineWidth = 2;
    c.setLineDash([4, 3]);
    c.stroke();
    c.setLineDash([]);
    for (const [x, y] of this.drawing) {
      const [sx, sy] = this.toScreen(x, y);
      c.beginPath();
      c.arc(sx, sy, 4, 0, 2 * Math.PI);
      c.fillStyle = '#ffffff';
      c.fill();
      c.stroke();
    }
  }

  /** The playback's UAVs: a disc in the UAV's colour, ringed red in outage. */
  private drawPlayback(): void {
    const c = this.ctx;
    for (const m of this.playback) {
      const [sx, sy] = this.toScreen(m.pos[0], m.pos[1]);
      c.beginPath();
      c.arc(sx, sy, 7, 0, 2 * Math.PI);
      c.fillStyle = m.colour;
      c.fill();
      c.lineWidth = m.outage ? 4 : 2;
      c.strokeStyle = m.outage ? RED : '#111';
      c.stroke();
    }
  }

  /** Closes the outline being drawn (at least three vertices), or drops it. */
  finishOutline(): void {
    const pts = this.drawing;
    this.drawing = [];
    this.hover = null;
    if (pts.length >= 3 && (this.tool === 'area' || this.tool === 'nofly')) this.events.outline(this.tool, pts);
    this.request();
  }

  /** Drops the outline being drawn. */
  cancelOutline(): void {
    this.drawing = [];
    this.hover = null;
    this.request();
  }

  private drawAxes(ox: number, oy: number, pw: number, ph: number, W: number, H: number): void {
    const c = this.ctx;
    const span = Math.max(W, H);
    const step = span <= 1500 ? 250 : span <= 4000 ? 500 : 1000;
    c.strokeStyle = 'rgba(255,255,255,0.18)';
    c.lineWidth = 1;
    c.fillStyle = '#5d6878';
    c.font = '11px system-ui, sans-serif';
    c.textAlign = 'center';
    c.textBaseline = 'top';
    for (let x = 0; x <= W + 1e-6; x += step) {
      const [sx] = this.toScreen(x, 0);
      c.beginPath();
      c.moveTo(sx + 0.5, oy);
      c.lineTo(sx + 0.5, oy + ph);
      c.stroke();
      c.fillText(String(x), sx, oy + ph + 4);
    }
    c.textAlign = 'right';
    c.textBaseline = 'middle';
    for (let y = 0; y <= H + 1e-6; y += step) {
      const [, sy] = this.toScreen(0, y);
      c.beginPath();
      c.moveTo(ox, sy + 0.5);
      c.lineTo(ox + pw, sy + 0.5);
      c.stroke();
      c.fillText(String(y), ox - 5, sy);
    }
    c.textAlign = 'left';
    c.textBaseline = 'top';
    c.fillText('x (m) →', ox + pw - 44, oy + ph + 17);
    c.save();
    c.translate(12, oy + 40);
    c.rotate(-Math.PI / 2);
    c.textAlign = 'right';
    c.fillText('y (m) →', 0, 0);
    c.restore();
    c.strokeStyle = '#44505f';
    c.lineWidth = 1;
    c.strokeRect(ox + 0.5, oy + 0.5, pw - 1, ph - 1);
  }

  private polyPath(line: Polyline, toXY: (gx: number, gy: number) => [number, number]): void {
    const c = this.ctx;
    line.forEach(([gx, gy], j) => {
      const [x, y] = toXY(gx, gy);
      if (j === 0) c.moveTo(x, y);
      else c.lineTo(x, y);
    });
  }

  private drawContours(lines: Polyline[], colour: string, dash: number[]): void {
    if (!this.slice) return;
    const c = this.ctx;
    const { n, W, H } = this.slice;
    const toXY = (gx: number, gy: number) => this.toScreen(((gx + 0.5) * W) / n, ((gy + 0.5) * H) / n);
    c.lineJoin = 'round';
    c.lineCap = 'round';
    // A white halo under each line keeps it readable over any colour of the scale.
    for (const pass of [0, 1]) {
      c.beginPath();
      for (const l of lines) this.polyPath(l, toXY);
      if (pass === 0) {
        c.setLineDash([]);
        c.strokeStyle = 'rgba(255,255,255,0.85)';
        c.lineWidth = 5;
      } else {
        c.setLineDash(dash);
        c.strokeStyle = colour;
        c.lineWidth = 2.5;
      }
      c.stroke();
    }
    c.setLineDash([]);
  }

  private nodePos(j: number): [number, number] | null {
    const s = this.scenario!;
    if (j === 0) return this.toScreen(s.depot_m[0], s.depot_m[1]);
    const q = this.stations[j - 1];
    return q ? this.toScreen(q[0], q[1]) : null;
  }

  private drawLinks(): void {
    const c = this.ctx;
    const segs = this.links.map(([a, b]) => [this.nodePos(a), this.nodePos(b)]).filter((p) => p[0] && p[1]) as [number, number][][];
    for (const pass of [0, 1]) {
      c.beginPath();
      for (const [a, b] of segs) {
        c.moveTo(a[0], a[1]);
        c.lineTo(b[0], b[1]);
      }
      c.strokeStyle = pass === 0 ? 'rgba(255,255,255,0.7)' : '#111111';
      c.lineWidth = pass === 0 ? 4 : 1.6;
      c.stroke();
    }
  }

  private drawRoutes(): void {
    const c = this.ctx;
    c.lineJoin = 'round';
    c.lineCap = 'round';
    for (const r of this.routes) {
      if (r.pts.length < 2) continue;
      const scr = r.pts.map(([x, y]) => this.toScreen(x, y));
      c.beginPath();
      scr.forEach(([x, y], j) => (j === 0 ? c.moveTo(x, y) : c.lineTo(x, y)));
      c.strokeStyle = 'rgba(10,12,20,0.85)';
      c.lineWidth = 4.5;
      c.stroke();
      c.strokeStyle = r.colour;
      c.lineWidth = 2.2;
      c.stroke();
    }
    // Outage segments on top: thick red dashes (see channel.ts for how they are found).
    c.beginPath();
    let any = false;
    for (const r of this.routes) {
      r.outage.forEach((bad, j) => {
        if (!bad) return;
        const [ax, ay] = this.toScreen(r.pts[j][0], r.pts[j][1]);
        const [bx, by] = this.toScreen(r.pts[j + 1][0], r.pts[j + 1][1]);
        if (ax === bx && ay === by) {
          // A vertical segment (climb, descent) projects to a point: a red dot.
          c.moveTo(ax + 4, ay);
          c.arc(ax, ay, 4, 0, 2 * Math.PI);
        } else {
          c.moveTo(ax, ay);
          c.lineTo(bx, by);
        }
        any = true;
      });
    }
    if (any) {
      c.setLineDash([]);
      c.strokeStyle = 'rgba(255,255,255,0.9)';
      c.lineWidth = 7;
      c.stroke();
      c.setLineDash([6, 4]);
      c.strokeStyle = RED;
      c.lineWidth = 4.5;
      c.stroke();
      c.setLineDash([]);
    }
  }

  private drawTasks(): void {
    const c = this.ctx;
    const s = this.scenario!;
    c.font = '600 10.5px system-ui, sans-serif';
    c.textAlign = 'left';
    c.textBaseline = 'bottom';
    s.tasks.forEach((t, i) => {
      if (!Array.isArray(t.pos_m)) return;
      const [x, y] = this.toScreen(t.pos_m[0], t.pos_m[1]);
      const colour = this.taskColour.get(t.id);
      c.beginPath();
      c.arc(x, y, i === this.selectedTask ? 7 : 5.5, 0, 2 * Math.PI);
      c.fillStyle = colour ?? '#ffffff';
      c.fill();
      c.lineWidth = i === this.selectedTask ? 3 : 1.6;
      c.strokeStyle = i === this.selectedTask ? '#ff1744' : '#111';
      c.stroke();
      if (this.failedTasks.has(t.id)) {
        c.beginPath();
        c.moveTo(x - 6, y - 6);
        c.lineTo(x + 6, y + 6);
        c.moveTo(x + 6, y - 6);
        c.lineTo(x - 6, y + 6);
        c.strokeStyle = RED;
        c.lineWidth = 2.5;
        c.stroke();
      }
      if (this.layers.labels) this.label(String(t.id), x + 6, y - 4, '#111', 'rgba(255,255,255,0.85)');
    });
  }

  private label(text: string, x: number, y: number, fg: string, bg: string): void {
    const c = this.ctx;
    c.lineWidth = 3;
    c.strokeStyle = bg;
    c.lineJoin = 'round';
    c.strokeText(text, x, y);
    c.fillStyle = fg;
    c.fillText(text, x, y);
  }

  private drawDepot(): void {
    const c = this.ctx;
    const s = this.scenario!;
    const [x, y] = this.toScreen(s.depot_m[0], s.depot_m[1]);
    c.fillStyle = '#111';
    c.strokeStyle = '#fff';
    c.lineWidth = 2;
    c.beginPath();
    c.rect(x - 7, y - 7, 14, 14);
    c.fill();
    c.stroke();
    c.fillStyle = '#fff';
    c.font = '700 9px system-ui, sans-serif';
    c.textAlign = 'center';
    c.textBaseline = 'middle';
    c.fillText('C', x, y + 0.5);
    if (this.layers.labels) {
      c.font = '600 10.5px system-ui, sans-serif';
      c.textAlign = 'left';
      c.textBaseline = 'bottom';
      this.label('depot', x + 9, y - 5, '#111', 'rgba(255,255,255,0.85)');
    }
  }

  private drawPruned(): void {
    const c = this.ctx;
    c.font = '600 10px system-ui, sans-serif';
    this.pruned.forEach((q) => {
      const [x, y] = this.toScreen(q[0], q[1]);
      const r = 8;
      c.beginPath();
      c.moveTo(x, y - r);
      c.lineTo(x + r * 0.9, y + r * 0.6);
      c.lineTo(x - r * 0.9, y + r * 0.6);
      c.closePath();
      c.fillStyle = 'rgba(255,255,255,0.35)';
      c.fill();
      c.setLineDash([3, 2]);
      c.strokeStyle = '#555';
      c.lineWidth = 1.4;
      c.stroke();
      c.setLineDash([]);
      if (this.layers.labels) {
        c.textAlign = 'center';
        c.textBaseline = 'top';
        this.label('pruned', x, y + r * 0.6 + 2, '#555', 'rgba(255,255,255,0.7)');
      }
    });
  }

  private drawStations(): void {
    const c = this.ctx;
    c.font = '600 10px system-ui, sans-serif';
    this.stations.forEach((q, i) => {
      const [x, y] = this.toScreen(q[0], q[1]);
      const sel = i === this.selectedStation;
      const r = sel ? 10 : 8;
      if (sel) {
        c.beginPath();
        c.arc(x, y, r + 6, 0, 2 * Math.PI);
        c.strokeStyle = '#ffea00';
        c.lineWidth = 3;
        c.stroke();
      }
      c.beginPath();
      c.moveTo(x, y - r);
      c.lineTo(x + r * 0.9, y + r * 0.6);
      c.lineTo(x - r * 0.9, y + r * 0.6);
      c.closePath();
      const connected = this.reaches[i] !== false;
      c.fillStyle = this.provisional ? '#ffe082' : connected ? '#ffffff' : '#9e9e9e';
      c.fill();
      c.strokeStyle = '#111';
      c.lineWidth = 1.6;
      c.stroke();
      if (this.layers.labels) {
        c.textAlign = 'center';
        c.textBaseline = 'top';
        this.label(sel ? `S${i} · ${Math.round(q[2])} m` : `S${i}`, x, y + r * 0.6 + 2, '#111', 'rgba(255,255,255,0.85)');
      }
    });
  }

  // ---- interaction -------------------------------------------------------------------------

  private hitTest(px: number, py: number): Hit {
    const s = this.scenario;
    if (!s) return null;
    const near = (x: number, y: number, r = HIT_PX) => {
      const [sx, sy] = this.toScreen(x, y);
      return Math.hypot(sx - px, sy - py) <= r;
    };
    for (let i = this.stations.length - 1; i >= 0; i--) {
      if (near(this.stations[i][0], this.stations[i][1], HIT_PX + 2)) return { kind: 'station', i };
    }
    if (near(s.depot_m[0], s.depot_m[1])) return { kind: 'depot' };
    for (let i = s.tasks.length - 1; i >= 0; i--) {
      const t = s.tasks[i];
      if (Array.isArray(t.pos_m) && near(t.pos_m[0], t.pos_m[1])) return { kind: 'task', i };
    }
    return null;
  }

  private inside(px: number, py: number, marginPx = 0): boolean {
    const { ox, oy, k, W, H } = this.layout();
    const m = marginPx;
    return px >= ox - m && px <= ox + W * k + m && py >= oy - m && py <= oy + H * k + m;
  }

  private clampWorld(x: number, y: number): [number, number] {
    const s = this.scenario!;
    return [Math.min(s.area_m[0], Math.max(0, x)), Math.min(s.area_m[1], Math.max(0, y))];
  }

  private onDown(e: PointerEvent): void {
    if (e.button !== 0) return;
    const hit = this.hitTest(e.offsetX, e.offsetY);
    if (this.tool === 'area' || this.tool === 'nofly') {
      // A corner of the area is a natural vertex: a click just outside snaps to the edge.
      if (!this.inside(e.offsetX, e.offsetY, HIT_PX)) return;
      const at = this.clampWorld(...this.toWorld(e.offsetX, e.offsetY));
      const first = this.drawing[0];
      if (first && this.drawing.length >= 3) {
        const [fx, fy] = this.toScreen(first[0], first[1]);
        if (Math.hypot(fx - e.offsetX, fy - e.offsetY) <= HIT_PX) {
          this.finishOutline();
          return;
        }
      }
      // A double-click's second click lands on the vertex its first one added.
      const last = this.drawing[this.drawing.length - 1];
      if (last) {
        const [lx, ly] = this.toScreen(last[0], last[1]);
        if (Math.hypot(lx - e.offsetX, ly - e.offsetY) <= 3) return;
      }
      this.drawing.push(at);
      this.request();
      return;
    }
    if (this.tool === 'delete') {
      if (hit?.kind === 'task') this.events.deleteTask(hit.i);
      else if (!hit) {
        const [x, y] = this.toWorld(e.offsetX, e.offsetY);
        const j = this.outlines.zones.findIndex((ring) => Array.isArray(ring) && insideRing(ring, x, y));
        if (j >= 0) this.events.deleteOutline(j);
      }
      return;
    }
    // In add mode a click adds a task, except on a task or the depot, which still drag.
    if (this.tool === 'add' && hit?.kind !== 'task' && hit?.kind !== 'depot') {
      this.addAt(e);
      return;
    }
    if (!hit) {
      this.events.selectTask(null);
      this.events.selectStation(null);
      return;
    }
    const [wx, wy] = this.toWorld(e.offsetX, e.offsetY);
    const anchor = hit.kind === 'station' ? this.stations[hit.i] : hit.kind === 'depot' ? this.scenario!.depot_m : this.scenario!.tasks[hit.i].pos_m;
    this.drag = { hit, pointerId: e.pointerId, moved: false, dx: anchor[0] - wx, dy: anchor[1] - wy };
    this.canvas.setPointerCapture(e.pointerId);
    if (hit.kind === 'task') this.events.selectTask(hit.i);
    if (hit.kind === 'station') this.events.selectStation(hit.i);
  }

  private addAt(e: PointerEvent): void {
    if (!this.inside(e.offsetX, e.offsetY)) return;
    const [x, y] = this.clampWorld(...this.toWorld(e.offsetX, e.offsetY));
    this.events.addTask(Math.round(x * 10) / 10, Math.round(y * 10) / 10);
  }

  private onMove(e: PointerEvent): void {
    if (this.drag && e.pointerId === this.drag.pointerId) {
      const [wx, wy] = this.toWorld(e.offsetX, e.offsetY);
      const [x, y] = this.clampWorld(wx + this.drag.dx, wy + this.drag.dy);
      this.drag.moved = true;
      this.emitMove(this.drag.hit, x, y, false);
      return;
    }
    const hit = this.hitTest(e.offsetX, e.offsetY);
    this.canvas.style.cursor = hit && this.tool === 'select' ? 'grab' : this.tool === 'area' || this.tool === 'nofly' ? 'crosshair' : '';
    this.showTooltip(hit, e.offsetX, e.offsetY);
    if (this.inside(e.offsetX, e.offsetY)) {
      const at = this.toWorld(e.offsetX, e.offsetY);
      this.events.pointer(at);
      if (this.drawing.length) {
        this.hover = this.clampWorld(...at);
        this.request();
      }
    } else {
      this.events.pointer(null);
    }
  }

  private onUp(e: PointerEvent): void {
    if (!this.drag || e.pointerId !== this.drag.pointerId) return;
    const d = this.drag;
    this.drag = null;
    if (this.canvas.hasPointerCapture(e.pointerId)) this.canvas.releasePointerCapture(e.pointerId);
    if (d.moved) {
      const [wx, wy] = this.toWorld(e.offsetX, e.offsetY);
      const [x, y] = this.clampWorld(wx + d.dx, wy + d.dy);
      this.emitMove(d.hit, x, y, true);
    }
  }

  private emitMove(hit: Exclude<Hit, null>, x: number, y: number, done: boolean): void {
    const rx = Math.round(x * 10) / 10;
    const ry = Math.round(y * 10) / 10;
    if (hit.kind === 'task') this.events.moveTask(hit.i, rx, ry, done);
    else if (hit.kind === 'depot') this.events.moveDepot(rx, ry, done);
    else this.events.moveStation(hit.i, x, y, done);
  }

  private onWheel(e: WheelEvent): void {
    const hit = this.hitTest(e.offsetX, e.offsetY);
    const i = hit?.kind === 'station' ? hit.i : null;
    if (i === null) return;
    e.preventDefault();
    this.events.selectStation(i);
    this.events.stationAltitude(i, e.deltaY < 0 ? 5 : -5);
  }

  private showTooltip(hit: Hit, px: number, py: number): void {
    const s = this.scenario;
    let text = '';
    if (s && hit?.kind === 'task') {
      const t = s.tasks[hit.i];
      text = `task ${t.id}\n(${t.pos_m[0].toFixed(0)}, ${t.pos_m[1].toFixed(0)}) m · ${Number(t.payload_kg).toFixed(2)} kg\nwindow [${t.window_s[0].toFixed(0)}, ${t.window_s[1].toFixed(0)}] s`;
    } else if (s && hit?.kind === 'station') {
      const q = this.stations[hit.i];
      text = `UAV-BS S${hit.i}\n(${q[0].toFixed(0)}, ${q[1].toFixed(0)}) m, h = ${q[2].toFixed(0)} m\n${this.reaches[hit.i] === false ? 'no backhaul path to the depot' : 'joined to the depot'}\ndrag to move · wheel: altitude`;
    } else if (s && hit?.kind === 'depot') {
      text = `depot (command centre)\n(${s.depot_m[0].toFixed(0)}, ${s.depot_m[1].toFixed(0)}) m`;
    } else if (this.slice && this.inside(px, py)) {
      const [x, y] = this.toWorld(px, py);
      const { n, W, H, values, alt } = this.slice;
      const ix = Math.min(n - 1, Math.max(0, Math.floor((x / W) * n)));
      const iy = Math.min(n - 1, Math.max(0, Math.floor((y / H) * n)));
      const v = values[iy * n + ix];
      text = `(${x.toFixed(0)}, ${y.toFixed(0)}, ${alt.toFixed(0)}) m\nSINR ${v > -150 ? v.toFixed(1) + ' dB' : 'none'}`;
    }
    if (!text) {
      this.tooltip.classList.add('hidden');
      return;
    }
    this.tooltip.textContent = text;
    this.tooltip.classList.remove('hidden');
    const left = Math.min(px + 14, this.cssW - this.tooltip.offsetWidth - 4);
    const top = Math.min(py + 14, this.cssH - this.tooltip.offsetHeight - 4);
    this.tooltip.style.left = `${left}px`;
    this.tooltip.style.top = `${top}px`;
  }
}
