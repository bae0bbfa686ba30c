// The 3D view (three.js): the area's ground plane, the SINR slice as a translucent plane at its
// altitude, the stations with their stems and backhaul links, the depot, the tasks and the flown
// trajectories (outage segments in red). Orbit with the mouse; rendered on demand.

import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { Line2 } from 'three/examples/jsm/lines/Line2.js';
import { LineGeometry } from 'three/examples/jsm/lines/LineGeometry.js';
import { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import { LineSegments2 } from 'three/examples/jsm/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/examples/jsm/lines/LineSegmentsGeometry.js';
import type { Scenario, UavOut, Vec3 } from './model';

export interface Scene3DData {
  scenario: Scenario;
  stations: Vec3[];
  reaches: boolean[];
  links: [number, number][];
  uavs: UavOut[];
  colours: string[];
  outage: boolean[][];
  taskColour: Map<number, string>;
  selectedStation: number | null;
}

function disposeGroup(g: THREE.Object3D): void {
  g.traverse((o) => {
    const m = o as THREE.Mesh;
    if (m.geometry) m.geometry.dispose();
    const mat = m.material as THREE.Material | THREE.Material[] | undefined;
    if (Array.isArray(mat)) mat.forEach((x) => x.dispose());
    else if (mat && !(mat as { shared?: boolean }).shared) mat.dispose();
  });
  g.clear();
}

export class View3D {
  readonly canvas: HTMLCanvasElement;
  private renderer: THREE.WebGLRenderer | null = null;
  private scene = new THREE.Scene();
  private camera = new THREE.PerspectiveCamera(40, 1, 5, 1e6);
  private controls: OrbitControls | null = null;
  private staticGroup = new THREE.Group();
  private dynGroup = new THREE.Group();
  /** The UAVs of the mission playback. */
  private markerGroup = new THREE.Group();
  private markers: { pos: Vec3; colour: string; outage: boolean }[] = [];
  private sliceMesh: THREE.Mesh | null = null;
  private sliceTexture: THREE.CanvasTexture | null = null;
  private lineMaterials: LineMaterial[] = [];
  /**
   * Materials of the dynamic objects, kept across updates (marked `shared`, so `disposeGroup`
   * leaves them alone): three.js compiles a WebGL program per material kind, and disposing and
   * recreating them at every re-plan compiled the shaders again each time.
   */
  private materials = new Map<string, THREE.Material>();
  private data: Scene3DData | null = null;
  private areaKey = '';
  private sliceAlt = 100;
  exaggeration = 5;
  private frame = 0;
  readonly ok: boolean;

  constructor(private host: HTMLElement) {
    this.canvas = document.createElement('canvas');
    this.canvas.dataset.testid = 'view3d-canvas';
    this.canvas.setAttribute('aria-label', '3D view of the stations and trajectories');
    host.appendChild(this.canvas);
    let ok = true;
    try {
      this.renderer = new THREE.WebGLRenderer({ canvas: this.canvas, antialias: true, preserveDrawingBuffer: true });
      this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
      this.renderer.setClearColor(new THREE.Color('#17202e'));
    } catch (e) {
      ok = false;
      const msg = document.createElement('div');
      msg.className = 'hint';
      msg.textContent = `WebGL is not available: ${String(e)}`;
      host.appendChild(msg);
    }
    this.ok = ok;
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8090a0, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.4);
    sun.position.set(0.4, 1, 0.3);
    this.scene.add(sun);
    this.scene.add(this.staticGroup, this.dynGroup, this.markerGroup);
    if (this.renderer) {
      this.controls = new OrbitControls(this.camera, this.canvas);
      this.controls.addEventListener('change', () => this.request());
      this.controls.maxPolarAngle = Math.PI * 0.495;
    }
    new ResizeObserver(() => this.resize()).observe(host);
    this.resize();
  }

  private toThree(x: number, y: number, z: number): THREE.Vector3 {
    const s = this.data!.scenario;
    return new THREE.Vector3(x - s.area_m[0] / 2, z * this.exaggeration, -(y - s.area_m[1] / 2));
  }

  private resize(): void {
    if (!this.renderer) return;
    const r = this.host.getBoundingClientRect();
    const w = Math.max(1, Math.floor(r.width));
    const h = Math.max(1, Math.floor(r.height));
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    for (const m of this.lineMaterials) m.resolution.set(w, h);
    this.request();
  }

  resetCamera(): void {
    if (!this.data) return;
    const [W, H] = this.data.scenario.area_m;
    const span = Math.max(W, H);
    this.camera.position.set(-0.3 * span, 0.78 * span, 1.12 * span);
    this.camera.near = span / 1000;
    this.camera.far = span * 20;
    this.camera.updateProjectionMatrix();
    this.controls?.target.set(0, 0, 0);
    this.controls?.update();
    this.request();
  }

  setExaggeration(k: number): void {
    this.exaggeration = k;
    this.areaKey = '';
    if (this.data) this.update(this.data);
  }

  /** The heatmap canvas as a translucent plane at the slice altitude. */
  setSlice(heat: HTMLCanvasElement | null, altM: number): void {
    this.sliceAlt = altM;
    if (!heat) {
      if (this.sliceMesh) this.sliceMesh.visible = false;
      this.request();
      return;
    }
    if (!this.sliceTexture || this.sliceTexture.image !== heat) {
      this.sliceTexture?.dispose();
      this.sliceTexture = new THREE.CanvasTexture(heat);
      this.sliceTexture.colorSpace = THREE.SRGBColorSpace;
      this.sliceTexture.magFilter = THREE.LinearFilter;
      if (this.sliceMesh) (this.sliceMesh.material as THREE.MeshBasicMaterial).map = this.sliceTexture;
    }
    this.sliceTexture.needsUpdate = true;
    this.placeSlice();
    this.request();
  }

  private placeSlice(): void {
    if (!this.data) return;
    const [W, H] = this.data.scenario.area_m;
    if (!this.sliceMesh) {
      const mat = new THREE.MeshBasicMaterial({ map: this.sliceTexture, transparent: true, opacity: 0.42, side: THREE.DoubleSide, depthWrite: false });
      this.sliceMesh = new THREE.Mesh(new THREE.PlaneGeometry(1, 1), mat);
      this.sliceMesh.rotation.x = -Math.PI / 2;
      this.sliceMesh.renderOrder = 1;
      this.scene.add(this.sliceMesh);
    }
    this.sliceMesh.scale.set(W, H, 1);
    this.sliceMesh.position.set(0, this.sliceAlt * this.exaggeration, 0);
    this.sliceMesh.visible = Boolean(this.sliceTexture);
  }

  private buildStatic(s: Scenario): void {
    disposeGroup(this.staticGroup);
    const [W, H] = s.area_m;
    const ground = new THREE.Mesh(
      new THREE.PlaneGeometry(W, H),
      new THREE.MeshLambertMaterial({ color: '#2c3749' }),
    );
    ground.rotation.x = -Math.PI / 2;
    ground.position.y = -0.5;
    this.staticGroup.add(ground);
    const span = Math.max(W, H);
    const step = span <= 1500 ? 250 : span <= 4000 ? 500 : 1000;
    const pts: number[] = [];
    for (let x = 0; x <= W + 1e-6; x += step) pts.push(x - W / 2, 0, -H / 2, x - W / 2, 0, H / 2);
    for (let y = 0; y <= H + 1e-6; y += step) pts.push(-W / 2, 0, y - H / 2, W / 2, 0, y - H / 2);
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(pts, 3));
    this.staticGroup.add(new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: '#46556c' })));
    // The altitude range of the stations: a faint box outline at h_max.
    const top = s.ecsn.alt_m[1] * this.exaggeration;
    const box = new THREE.BufferGeometry();
    const c = [[-W / 2, -H / 2], [W / 2, -H / 2], [W / 2, H / 2], [-W / 2, H / 2]];
    const bp: number[] = [];
    for (let i = 0; i < 4; i++) {
      const [a, b] = [c[i], c[(i + 1) % 4]];
      bp.push(a[0], top, a[1], b[0], top, b[1], a[0], 0, a[1], a[0], top, a[1]);
    }
    box.setAttribute('position', new THREE.Float32BufferAttribute(bp, 3));
    this.staticGroup.add(new THREE.LineSegments(box, new THREE.LineBasicMaterial({ color: '#6c7d96', transparent: true, opacity: 0.6 })));
  }

  /** The material `key` names, made by `make` the first time. */
  private shared<T extends THREE.Material>(key: string, make: () => T): T {
    let m = this.materials.get(key) as T | undefined;
    if (!m) {
      m = make();
      (m as unknown as { shared: boolean }).shared = true;
      // Drawn after the translucent slice plane (see `update`).
      m.transparent = true;
      this.materials.set(key, m);
    }
    return m;
  }

  private fatLine(points: THREE.Vector3[], colour: string, widthPx: number, segments = false): THREE.Object3D {
    const flat: number[] = [];
    for (const p of points) flat.push(p.x, p.y, p.z);
    const mat = this.shared(`fat:${colour}:${widthPx}`, () => new LineMaterial({ color: new THREE.Color(colour).getHex(), linewidth: widthPx, worldUnits: false }));
    const r = this.host.getBoundingClientRect();
    mat.resolution.set(Math.max(1, r.width), Math.max(1, r.height));
    if (!this.lineMaterials.includes(mat)) this.lineMaterials.push(mat);
    if (segments) {
      const g = new LineSegmentsGeometry();
      g.setPositions(flat);
      return new LineSegments2(g, mat);
    }
    const g = new LineGeometry();
    g.setPositions(flat);
    const l = new Line2(g, mat);
    l.computeLineDistances();
    return l;
  }

  update(d: Scene3DData): void {
    const first = this.data === null;
    this.data = d;
    const s = d.scenario;
    const key = `${s.area_m[0]}x${s.area_m[1]}x${s.ecsn.alt_m[1]}x${this.exaggeration}`;
    if (key !== this.areaKey) {
      const areaChanged = !this.areaKey.startsWith(`${s.area_m[0]}x${s.area_m[1]}x`);
      this.areaKey = key;
      this.buildStatic(s);
      this.placeSlice();
      if (first || areaChanged) this.resetCamera();
    }
    disposeGroup(this.dynGroup);
    const span = Math.max(s.area_m[0], s.area_m[1]);
    const r = span / 150;

    // Depot.
    const lambert = (colour: string, emissive = '#000000') =>
      this.shared(`lambert:${colour}:${emissive}`, () => new THREE.MeshLambertMaterial({ color: colour, emissive }));
    const depot = new THREE.Mesh(new THREE.BoxGeometry(r * 1.6, r * 1.6, r * 1.6), lambert('#f5f5f5'));
    depot.position.copy(this.toThree(s.depot_m[0], s.depot_m[1], 0)).add(new THREE.Vector3(0, r * 0.8, 0));
    this.dynGroup.add(depot);

    // Tasks.
    const taskGeom = new THREE.CylinderGeometry(r * 0.55, r * 0.55, r * 0.5, 16);
    for (const t of s.tasks) {
      if (!Array.isArray(t.pos_m)) continue;
      const colour = d.taskColour.get(t.id) ?? '#ffffff';
      const mesh = new THREE.Mesh(taskGeom, lambert(colour));
      mesh.position.copy(this.toThree(t.pos_m[0], t.pos_m[1], 0)).add(new THREE.Vector3(0, r * 0.25, 0));
      this.dynGroup.add(mesh);
    }

    // Stations, stems, links.
    const stGeom = new THREE.OctahedronGeometry(r * 1.1);
    const stems: number[] = [];
    d.stations.forEach((q, i) => {
      const sel = i === d.selectedStation;
      const colour = sel ? '#ffd600' : d.reaches[i] === false ? '#8f8f8f' : '#ffffff';
      const m = new THREE.Mesh(stGeom, lambert(colour, sel ? '#554400' : '#000000'));
      const p = this.toThree(q[0], q[1], q[2]);
      m.position.copy(p);
      this.dynGroup.add(m);
      stems.push(p.x, 0, p.z, p.x, p.y, p.z);
    });
    if (stems.length) {
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.Float32BufferAttribute(stems, 3));
      this.dynGroup.add(new THREE.LineSegments(g, this.shared('basic:#8d9bb0', () => new THREE.LineBasicMaterial({ color: '#8d9bb0' }))));
    }
    const nodes: THREE.Vector3[] = [this.toThree(s.depot_m[0], s.depot_m[1], s.depot_m[2]), ...d.stations.map((q) => this.toThree(q[0], q[1], q[2]))];
    const linkPts: THREE.Vector3[] = [];
    for (const [a, b] of d.links) if (nodes[a] && nodes[b]) linkPts.push(nodes[a], nodes[b]);
    if (linkPts.length) this.dynGroup.add(this.fatLine(linkPts, '#9fb3cc', 1.5, true));

    // Trajectories.
    d.uavs.forEach((u, k) => {
      if (u.trajectory.length < 2) return;
      const pts = u.trajectory.map((p) => this.toThree(p[0], p[1], p[2]));
      this.dynGroup.add(this.fatLine(pts, d.colours[k], 3));
      const bad: THREE.Vector3[] = [];
      (d.outage[k] ?? []).forEach((o, j) => {
        if (o) bad.push(pts[j], pts[j + 1]);
      });
      if (bad.length) this.dynGroup.add(this.fatLine(bad, '#e8112d', 6, true));
    });
    // Drawn after the translucent slice plane, so that it does not tint what lies below it.
    this.dynGroup.traverse((o) => {
      o.renderOrder = 2;
      const mat = (o as THREE.Mesh).material as THREE.Material | undefined;
      if (mat) mat.transparent = true;
    });
    this.placeMarkers();
    this.request();
  }

  /** The playback's UAVs at the time shown: a sphere each, red in outage. */
  setMarkers(markers: { pos: Vec3; colour: string; outage: boolean }[]): void {
    this.markers = markers;
    this.placeMarkers();
  }

  private placeMarkers(): void {
    disposeGroup(this.markerGroup);
    if (!this.data) return;
    const s = this.data.scenario;
    const r = Math.max(s.area_m[0], s.area_m[1]) / 150;
    const geom = new THREE.SphereGeometry(r * 0.9, 16, 12);
    for (const m of this.markers) {
      const colour = m.outage ? '#e8112d' : m.colour;
      const mat = this.shared(`lambert:${colour}:#222222`, () => new THREE.MeshLambertMaterial({ color: colour, emissive: '#222222' }));
      const mesh = new THREE.Mesh(geom, mat);
      mesh.position.copy(this.toThree(m.pos[0], m.pos[1], m.pos[2]));
      mesh.renderOrder = 3;
      this.markerGroup.add(mesh);
    }
    this.request();
  }

  request(): void {
    if (!this.renderer || this.frame) return;
    this.frame = requestAnimationFrame(() => {
      this.frame = 0;
      this.renderer!.render(this.scene, this.camera);
    });
  }
}
