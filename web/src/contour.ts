// Marching squares on a SINR slice: the iso-lines of one threshold, chained into polylines so
// that a dashed stroke runs continuously along them.
//
// The grid is n × n values at cell centres, value[iy * n + ix]. The returned points are in grid
// units (ix, iy as real numbers, centre of cell 0 at 0); map them to metres with
// x = (gx + 0.5) * W / n.

export type Polyline = [number, number][];

// Edges of the square whose lower-left corner is (ix, iy): 0 bottom, 1 right, 2 top, 3 left.
// Per case (bit 0: lower-left ≥ t, bit 1: lower-right, bit 2: upper-right, bit 3: upper-left),
// the pairs of edges joined by a segment. The saddles (5, 10) are resolved by the centre value.
const CASES: number[][][] = [
  [], [[3, 0]], [[0, 1]], [[3, 1]], [[1, 2]], [], [[0, 2]], [[3, 2]],
  [[2, 3]], [[0, 2]], [], [[1, 2]], [[3, 1]], [[0, 1]], [[3, 0]], [],
];

export function contours(values: ArrayLike<number>, n: number, threshold: number): Polyline[] {
  if (n < 2) return [];
  const v = (ix: number, iy: number): number => {
    const x = values[iy * n + ix];
    return Number.isFinite(x) ? x : -1e9;
  };
  const m = n - 1;
  // Edge ids: horizontal edge from (ix, iy) to (ix+1, iy): iy * m + ix; vertical edge from
  // (ix, iy) to (ix, iy+1): n * m + iy * n + ix.
  const hEdge = (ix: number, iy: number) => iy * m + ix;
  const vEdge = (ix: number, iy: number) => n * m + iy * n + ix;
  const point = new Map<number, [number, number]>();
  const segs: [number, number][] = [];

  const edgePoint = (edge: number, ix: number, iy: number): number => {
    let id: number;
    let x0: number, y0: number, x1: number, y1: number;
    switch (edge) {
      case 0: id = hEdge(ix, iy); x0 = ix; y0 = iy; x1 = ix + 1; y1 = iy; break;
      case 1: id = vEdge(ix + 1, iy); x0 = ix + 1; y0 = iy; x1 = ix + 1; y1 = iy + 1; break;
      case 2: id = hEdge(ix, iy + 1); x0 = ix; y0 = iy + 1; x1 = ix + 1; y1 = iy + 1; break;
      default: id = vEdge(ix, iy); x0 = ix; y0 = iy; x1 = ix; y1 = iy + 1; break;
    }
    if (!point.has(id)) {
      const a = v(x0, y0);
      const b = v(x1, y1);
      const f = a === b ? 0.5 : Math.min(1, Math.max(0, (threshold - a) / (b - a)));
      point.set(id, [x0 + f * (x1 - x0), y0 + f * (y1 - y0)]);
    }
    return id;
  };

  for (let iy = 0; iy < m; iy++) {
    for (let ix = 0; ix < m; ix++) {
      const a = v(ix, iy);
      const b = v(ix + 1, iy);
      const c = v(ix + 1, iy + 1);
      const d = v(ix, iy + 1);
      const code = (a >= threshold ? 1 : 0) | (b >= threshold ? 2 : 0) | (c >= threshold ? 4 : 0) | (d >= threshold ? 8 : 0);
      let pairs = CASES[code];
      if (code === 5 || code === 10) {
        const centreIn = (a + b + c + d) / 4 >= threshold;
        // 5: lower-left and upper-right in. Centre in: they join, cutting off the other two.
        if (code === 5) pairs = centreIn ? [[0, 1], [2, 3]] : [[3, 0], [1, 2]];
        else pairs = centreIn ? [[3, 0], [1, 2]] : [[0, 1], [2, 3]];
      }
      for (const [e0, e1] of pairs) segs.push([edgePoint(e0, ix, iy), edgePoint(e1, ix, iy)]);
    }
  }

  // Chain the segments through their shared edge points.
  const byEdge = new Map<number, number[]>();
  segs.forEach(([p, q], i) => {
    for (const e of [p, q]) {
      const l = byEdge.get(e);
      if (l) l.push(i);
      else byEdge.set(e, [i]);
    }
  });
  const used = new Uint8Array(segs.length);
  const lines: Polyline[] = [];
  const walk = (start: number, from: number): number[] => {
    const ids: number[] = [];
    let edge = from;
    let seg = start;
    for (;;) {
      const [p, q] = segs[seg];
      const next = p === edge ? q : p;
      ids.push(next);
      const cand = (byEdge.get(next) ?? []).find((j) => !used[j]);
      if (cand === undefined) break;
      used[cand] = 1;
      seg = cand;
      edge = next;
    }
    return ids;
  };
  for (let i = 0; i < segs.length; i++) {
    if (used[i]) continue;
    used[i] = 1;
    const [p, q] = segs[i];
    const forward = walk(i, p); // from p through q onwards
    const backward = walk(i, q); // from q through p backwards
    const ids = [...backward.reverse(), ...forward];
    // backward ends with p's side reversed; forward starts at q: ids = [..., p, q, ...]
    lines.push(ids.map((e) => point.get(e)!));
  }
  return lines;
}
