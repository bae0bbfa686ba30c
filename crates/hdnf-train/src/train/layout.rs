//! The layout of a transition in the replay buffer, and batches of them as tensors.

use super::*;

/// Where each part of a packed transition sits.
pub(super) struct Layout {
    a: usize,
    d: usize,
    g: usize,
}

/// A batch as tensors.
pub(super) struct Batch {
    pub(super) obs: Tensor,
    pub(super) act: Tensor,
    pub(super) mask: Tensor,
    pub(super) grid: Tensor,
    pub(super) r: Vec<f32>,
    pub(super) done: Vec<bool>,
    pub(super) obs2: Tensor,
    pub(super) grid2: Tensor,
}

impl Layout {
    pub(super) fn new(a: usize, d: usize, g: usize) -> Layout {
        Layout { a, d, g }
    }

    pub(super) fn len(&self) -> usize {
        2 * self.a * self.d + 4 * self.a + self.a + 2 * self.g + 2
    }

    #[allow(clippy::too_many_arguments)]
    pub(super) fn pack(
        &self,
        obs: &[Vec<f64>],
        act: &[[f64; 4]],
        grid: &[f64],
        r: f64,
        done: bool,
        obs2: &[Vec<f64>],
        grid2: &[f64],
    ) -> Transition {
        let mut t = vec![0f32; self.len()];
        let mut off = 0;
        let put_obs = |t: &mut [f32], off: usize, obs: &[Vec<f64>]| {
            for (i, o) in obs.iter().enumerate().take(self.a) {
                for (k, &x) in o.iter().enumerate().take(self.d) {
                    t[off + i * self.d + k] = x as f32;
                }
            }
        };
        put_obs(&mut t, off, obs);
        off += self.a * self.d;
        for (i, a) in act.iter().enumerate().take(self.a) {
            for k in 0..4 {
                t[off + i * 4 + k] = a[k] as f32;
            }
        }
        off += self.a * 4;
        for i in 0..obs.len().min(self.a) {
            t[off + i] = 1.0;
        }
        off += self.a;
        for (k, &x) in grid.iter().enumerate().take(self.g) {
            t[off + k] = x as f32;
        }
        off += self.g;
        t[off] = r as f32;
        t[off + 1] = if done { 1.0 } else { 0.0 };
        off += 2;
        put_obs(&mut t, off, obs2);
        off += self.a * self.d;
        for (k, &x) in grid2.iter().enumerate().take(self.g) {
            t[off + k] = x as f32;
        }
        t.into_boxed_slice()
    }

    pub(super) fn unpack(&self, items: &[&[f32]], dev: &Device) -> candle_core::Result<Batch> {
        let b = items.len();
        let (a, d, g) = (self.a, self.d, self.g);
        let mut obs = Vec::with_capacity(b * a * d);
        let mut act = Vec::with_capacity(b * a * 4);
        let mut mask = Vec::with_capacity(b * a);
        let mut grid = Vec::with_capacity(b * g);
        let mut obs2 = Vec::with_capacity(b * a * d);
        let mut grid2 = Vec::with_capacity(b * g);
        let (mut r, mut done) = (Vec::with_capacity(b), Vec::with_capacity(b));
        for t in items {
            let mut off = 0;
            obs.extend_from_slice(&t[off..off + a * d]);
            off += a * d;
            act.extend_from_slice(&t[off..off + a * 4]);
            off += a * 4;
            mask.extend_from_slice(&t[off..off + a]);
            off += a;
            grid.extend_from_slice(&t[off..off + g]);
            off += g;
            r.push(t[off]);
            done.push(t[off + 1] > 0.5);
            off += 2;
            obs2.extend_from_slice(&t[off..off + a * d]);
            off += a * d;
            grid2.extend_from_slice(&t[off..off + g]);
        }
        Ok(Batch {
            obs: Tensor::from_vec(obs, (b, a, d), dev)?,
            act: Tensor::from_vec(act, (b, a, 4), dev)?,
            mask: Tensor::from_vec(mask, (b, a, 1), dev)?,
            grid: Tensor::from_vec(grid, (b, g), dev)?,
            r,
            done,
            obs2: Tensor::from_vec(obs2, (b, a, d), dev)?,
            grid2: Tensor::from_vec(grid2, (b, g), dev)?,
        })
    }
}
