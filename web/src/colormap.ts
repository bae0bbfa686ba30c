// The heatmap's colour scale (viridis, interpolated from its published anchor colours) and the
// per-UAV route colours.

const VIRIDIS: [number, number, number][] = [
  [68, 1, 84], [72, 36, 117], [65, 68, 135], [53, 95, 141], [42, 120, 142], [33, 145, 140],
  [34, 168, 132], [68, 191, 112], [122, 209, 81], [189, 223, 38], [253, 231, 37],
];

/** 256 RGB entries, flattened. */
export const LUT: Uint8ClampedArray = (() => {
  const lut = new Uint8ClampedArray(256 * 3);
  const m = VIRIDIS.length - 1;
  for (let i = 0; i < 256; i++) {
    const f = (i / 255) * m;
    const k = Math.min(m - 1, Math.floor(f));
    const t = f - k;
    for (let c = 0; c < 3; c++) lut[i * 3 + c] = Math.round(VIRIDIS[k][c] * (1 - t) + VIRIDIS[k + 1][c] * t);
  }
  return lut;
})();

/** Where nothing is heard (the slice's -200 dB). */
export const NO_SIGNAL: [number, number, number] = [38, 38, 46];

/** The dB range of the colour scale for a control threshold Γ. */
export function sinrRange(gammaDb: number): [number, number] {
  return [gammaDb - 24, gammaDb + 36];
}

/** Paints an n × n slice (row iy = 0 at the south edge) into RGBA pixels, north up. */
export function paintSlice(values: ArrayLike<number>, n: number, lo: number, hi: number, out: Uint8ClampedArray): void {
  const span = hi - lo;
  for (let iy = 0; iy < n; iy++) {
    const row = n - 1 - iy;
    for (let ix = 0; ix < n; ix++) {
      const v = values[iy * n + ix];
      const o = (row * n + ix) * 4;
      if (!(v > -150)) {
        out[o] = NO_SIGNAL[0];
        out[o + 1] = NO_SIGNAL[1];
        out[o + 2] = NO_SIGNAL[2];
      } else {
        const k = Math.max(0, Math.min(255, Math.round(((v - lo) / span) * 255))) * 3;
        out[o] = LUT[k];
        out[o + 1] = LUT[k + 1];
        out[o + 2] = LUT[k + 2];
      }
      out[o + 3] = 255;
    }
  }
}

export function lutCss(f: number): string {
  const k = Math.max(0, Math.min(255, Math.round(f * 255))) * 3;
  return `rgb(${LUT[k]}, ${LUT[k + 1]}, ${LUT[k + 2]})`;
}

// Route colours: light and saturated, distinct from the red of Γ_ctrl and outages and from the
// blue of the backhaul threshold; drawn with a dark casing so that they read over the whole
// viridis scale.
const ROUTE_COLOURS = ['#ff9800', '#ff4fd8', '#ffffff', '#00e5ff', '#b388ff', '#76ff03', '#ffd600', '#ffab91', '#bcaaa4', '#80cbc4'];

export function uavColour(i: number): string {
  return ROUTE_COLOURS[i % ROUTE_COLOURS.length];
}
