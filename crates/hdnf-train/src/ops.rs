//! Tensor operations that candle's CPU backend runs slowly here, as custom operations with
//! the same floats, forwards and backwards.
//!
//! candle reduces over a dimension that is not the last with a division per element and
//! dimension (`ReduceSum`'s strided path). Every bias of a layer over `[B, A, n]` reaches it
//! in the backward pass (the gradient of a broadcast is a sum over the broadcast dimensions), and
//! the critics' pooling over the agents in the forward pass: together 40 % of a training run's
//! time. [`bias_add`] and [`sum_dim`] compute what `broadcast_add` and `sum` compute, adding the
//! same numbers in the same order (candle's strided path adds each output's terms in the order
//! of the source's elements, and so do these), so a training run gives the same log and the same
//! weights to the last bit (`tests` below compare both against candle's own operations).
//!
//! [`dense`] is a whole layer, `x·W + b` and its ReLU. candle runs a layer as five operations
//! (reshape, product, bias, ReLU, reshape), and its backward pass fills a zeroed gradient for
//! each and adds into it. `dense` keeps candle's product, and makes the bias, the ReLU and the
//! reshape one operation, with candle's floats.
//!
//! ```
//! use candle_core::{Device, Tensor};
//! # fn main() -> candle_core::Result<()> {
//! let dev = Device::Cpu;
//! let x = Tensor::from_vec((0..24).map(|v| v as f32).collect::<Vec<_>>(), (2, 3, 4), &dev)?;
//! let b = Tensor::from_vec(vec![0.5f32, 1.0, 1.5, 2.0], 4, &dev)?;
//! let fast = hdnf_train::ops::bias_add(&x, &b)?;
//! assert_eq!(fast.to_vec3::<f32>()?, x.broadcast_add(&b)?.to_vec3::<f32>()?);
//! let pooled = hdnf_train::ops::sum_dim(&x, 1)?;
//! assert_eq!(pooled.to_vec2::<f32>()?, x.sum(1)?.to_vec2::<f32>()?);
//! # Ok(())
//! # }
//! ```

use std::sync::{Arc, OnceLock};

use candle_core::{CpuStorage, CustomOp1, CustomOp2, Layout, Result, Shape, Tensor};

/// `x + b`, `b` broadcast to `x`'s shape (as `broadcast_add`), for an `x` whose last dimension `b`
/// does not broadcast. Falls back to `broadcast_add` where the fast path does not apply (another
/// device or dtype, a strided layout, a broadcast last dimension).
pub fn bias_add(x: &Tensor, b: &Tensor) -> Result<Tensor> {
    match BiasAdd::plan(x, b) {
        Some(op) => x.apply_op2_arc(b, Arc::new(Box::new(op))),
        None => x.broadcast_add(b),
    }
}

/// `x.sum(dim)` (the dimension dropped), with the same floats. Falls back to `sum` where the fast
/// path does not apply.
pub fn sum_dim(x: &Tensor, dim: usize) -> Result<Tensor> {
    if fast(x) && dim < x.rank() {
        x.apply_op1(SumDim { dim })
    } else {
        x.sum(dim)
    }
}

/// The activation after a [`dense`] layer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Act {
    /// None: `x·W + b`.
    Identity,
    /// `max(x·W + b, 0)`, as candle's `relu`.
    Relu,
}

/// `act(x·W + b)` for `x: [.., in]`, `W: [in, out]` and `b: [out]`: the floats of
/// `x.reshape((rows, in)).matmul(W).reshape(..).broadcast_add(b)` (then `.relu()`), forwards and
/// backwards. The product is candle's; the bias, the ReLU and the reshape after them are one
/// operation. Falls back to those operations where the fast path does not apply (another device
/// or dtype, a strided layout, a weight per agent slot).
pub fn dense(x: &Tensor, w: &Tensor, b: &Tensor, act: Act) -> Result<Tensor> {
    let ok = fast(x)
        && fast(w)
        && fast(b)
        && x.rank() >= 2
        && w.rank() == 2
        && b.rank() == 1
        && x.dims()[x.rank() - 1] == w.dims()[0]
        && b.dims()[0] == w.dims()[1]
        && x.elem_count() > 0;
    if !ok {
        let y = bias_add(&crate::net::matmul(x, w)?, b)?;
        return match act {
            Act::Identity => Ok(y),
            Act::Relu => y.relu(),
        };
    }
    let mut dims = x.dims().to_vec();
    let inp = dims[dims.len() - 1];
    let rows = x.elem_count() / inp;
    let mm = x.reshape((rows, inp))?.matmul(w)?;
    let last = dims.len() - 1;
    dims[last] = w.dims()[1];
    let op = BiasAct {
        act,
        dims,
        mask: OnceLock::new(),
    };
    mm.apply_op2_arc(b, Arc::new(Box::new(op)))
}

/// The bias and the activation of a [`dense`] layer, on the product's `[rows, out]`, giving the
/// layer's shape; it keeps which outputs the ReLU passed for the backward pass (candle's ReLU
/// passes the gradient where its input is `≥ 0`).
struct BiasAct {
    act: Act,
    dims: Vec<usize>,
    mask: OnceLock<Vec<bool>>,
}

impl CustomOp2 for BiasAct {
    fn name(&self) -> &'static str {
        "hdnf-bias-act"
    }

    fn cpu_fwd(
        &self,
        s1: &CpuStorage,
        l1: &Layout,
        s2: &CpuStorage,
        l2: &Layout,
    ) -> Result<(CpuStorage, Shape)> {
        let (x, b) = (slice(s1, l1)?, slice(s2, l2)?);
        let mut y = x.to_vec();
        for row in y.chunks_exact_mut(b.len()) {
            for (v, bv) in row.iter_mut().zip(b) {
                *v += *bv;
            }
        }
        if self.act == Act::Relu {
            let _ = self.mask.set(y.iter().map(|v| *v >= 0.0).collect());
            for v in &mut y {
                *v = v.max(0f32);
            }
        }
        Ok((CpuStorage::F32(y), Shape::from(self.dims.clone())))
    }

    fn bwd(
        &self,
        mm: &Tensor,
        b: &Tensor,
        _res: &Tensor,
        grad: &Tensor,
    ) -> Result<(Option<Tensor>, Option<Tensor>)> {
        let mut g = grad.contiguous()?.flatten_all()?.to_vec1::<f32>()?;
        if self.act == Act::Relu {
            let mask = self
                .mask
                .get()
                .ok_or_else(|| candle_core::Error::Msg("dense: backward before forward".into()))?;
            // candle's ReLU backward: a zeroed gradient plus `grad · (input ≥ 0)`.
            for (v, m) in g.iter_mut().zip(mask) {
                *v = 0f32 + *v * if *m { 1f32 } else { 0f32 };
            }
        }
        // The bias: the column sums, in row order.
        let out = b.elem_count();
        let mut gb = vec![0f32; out];
        for row in g.chunks_exact(out) {
            for (d, v) in gb.iter_mut().zip(row) {
                *d += *v;
            }
        }
        Ok((
            Some(Tensor::from_vec(g, mm.shape(), mm.device())?),
            Some(Tensor::from_vec(gb, b.shape(), b.device())?),
        ))
    }
}

/// An f32 tensor on the CPU, stored contiguously.
fn fast(t: &Tensor) -> bool {
    t.device().is_cpu() && t.dtype() == candle_core::DType::F32 && t.is_contiguous()
}

/// The contiguous f32 slice of a storage.
fn slice<'a>(s: &'a CpuStorage, l: &Layout) -> Result<&'a [f32]> {
    let (o1, o2) = l
        .contiguous_offsets()
        .ok_or_else(|| candle_core::Error::Msg("a strided layout".into()))?;
    match s {
        CpuStorage::F32(v) => Ok(&v[o1..o2]),
        _ => Err(candle_core::Error::Msg("not f32".into())),
    }
}

/// `x`'s shape seen as `rows` rows of `inner` numbers, and, per row, where `b`'s row starts.
#[derive(Clone)]
struct BiasAdd {
    inner: usize,
    /// `x`'s dimensions but the last.
    outer_dims: Vec<usize>,
    /// `b`'s stride per outer dimension of `x` (0 where `b` broadcasts).
    b_strides: Vec<usize>,
    b_len: usize,
}

impl BiasAdd {
    fn plan(x: &Tensor, b: &Tensor) -> Option<BiasAdd> {
        if !fast(x) || !fast(b) || b.rank() > x.rank() || x.rank() == 0 {
            return None;
        }
        let xd = x.dims();
        let pad = x.rank() - b.rank();
        let bd: Vec<usize> = std::iter::repeat_n(1, pad)
            .chain(b.dims().iter().copied())
            .collect();
        let inner = *xd.last()?;
        if bd[bd.len() - 1] != inner || inner == 0 {
            return None;
        }
        if xd.iter().zip(&bd).any(|(&xn, &bn)| bn != xn && bn != 1) {
            return None;
        }
        // Row-major strides of `b` (padded), zero where it broadcasts.
        let mut strides = vec![0; bd.len()];
        let mut s = 1;
        for k in (0..bd.len()).rev() {
            strides[k] = if bd[k] == xd[k] && bd[k] != 1 { s } else { 0 };
            s *= bd[k];
        }
        let r = xd.len() - 1;
        Some(BiasAdd {
            inner,
            outer_dims: xd[..r].to_vec(),
            b_strides: strides[..r].to_vec(),
            b_len: b.elem_count(),
        })
    }

    /// Calls `f(x_offset, b_offset)` for every row of `x`, in order.
    fn rows(&self, mut f: impl FnMut(usize, usize)) {
        let rows: usize = self.outer_dims.iter().product();
        let mut idx = vec![0usize; self.outer_dims.len()];
        let mut boff = 0usize;
        for row in 0..rows {
            f(row * self.inner, boff);
            // Advance the multi-index, keeping `b`'s offset.
            for k in (0..idx.len()).rev() {
                idx[k] += 1;
                boff += self.b_strides[k];
                if idx[k] < self.outer_dims[k] {
                    break;
                }
                boff -= self.b_strides[k] * idx[k];
                idx[k] = 0;
            }
        }
    }

    /// `Σ` of `g`'s rows into `b`'s shape, each output's terms added in row order.
    fn reduce(&self, g: &[f32]) -> Vec<f32> {
        let mut dst = vec![0f32; self.b_len];
        let n = self.inner;
        self.rows(|xo, bo| {
            for (d, s) in dst[bo..bo + n].iter_mut().zip(&g[xo..xo + n]) {
                *d += *s;
            }
        });
        dst
    }
}

impl CustomOp2 for BiasAdd {
    fn name(&self) -> &'static str {
        "hdnf-bias-add"
    }

    fn cpu_fwd(
        &self,
        s1: &CpuStorage,
        l1: &Layout,
        s2: &CpuStorage,
        l2: &Layout,
    ) -> Result<(CpuStorage, Shape)> {
        let (x, b) = (slice(s1, l1)?, slice(s2, l2)?);
        let mut out = vec![0f32; x.len()];
        let n = self.inner;
        self.rows(|xo, bo| {
            for ((o, xv), bv) in out[xo..xo + n]
                .iter_mut()
                .zip(&x[xo..xo + n])
                .zip(&b[bo..bo + n])
            {
                *o = *xv + *bv;
            }
        });
        Ok((CpuStorage::F32(out), l1.shape().clone()))
    }

    fn bwd(
        &self,
        _x: &Tensor,
        b: &Tensor,
        _res: &Tensor,
        grad: &Tensor,
    ) -> Result<(Option<Tensor>, Option<Tensor>)> {
        let g = grad.contiguous()?.flatten_all()?.to_vec1::<f32>()?;
        let gb = Tensor::from_vec(self.reduce(&g), b.shape(), b.device())?;
        Ok((Some(grad.clone()), Some(gb)))
    }
}

/// The sum over one dimension, each output's terms added in the order of the source's elements.
struct SumDim {
    dim: usize,
}

impl CustomOp1 for SumDim {
    fn name(&self) -> &'static str {
        "hdnf-sum-dim"
    }

    fn cpu_fwd(&self, s: &CpuStorage, l: &Layout) -> Result<(CpuStorage, Shape)> {
        let x = slice(s, l)?;
        let dims = l.dims();
        let outer: usize = dims[..self.dim].iter().product();
        let n = dims[self.dim];
        let inner: usize = dims[self.dim + 1..].iter().product();
        let mut out = vec![0f32; outer * inner];
        for o in 0..outer {
            let dst = &mut out[o * inner..(o + 1) * inner];
            for k in 0..n {
                let src = &x[(o * n + k) * inner..(o * n + k + 1) * inner];
                for (d, s) in dst.iter_mut().zip(src) {
                    *d += *s;
                }
            }
        }
        let mut shape = dims.to_vec();
        shape.remove(self.dim);
        Ok((CpuStorage::F32(out), Shape::from(shape)))
    }

    fn bwd(&self, arg: &Tensor, _res: &Tensor, grad: &Tensor) -> Result<Option<Tensor>> {
        Ok(Some(grad.unsqueeze(self.dim)?.broadcast_as(arg.shape())?))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use candle_core::{Device, Var};

    fn data(n: usize, seed: u32) -> Vec<f32> {
        // Values of mixed sign and magnitude, so that the order of the additions shows.
        (0..n)
            .map(|i| {
                let h = (i as u32).wrapping_mul(2_654_435_761).wrapping_add(seed) >> 8;
                (h as f32 / 65_536.0 - 128.0) * if i % 3 == 0 { 1e3 } else { 1e-2 }
            })
            .collect()
    }

    fn bits(t: &Tensor) -> Vec<u32> {
        t.flatten_all()
            .unwrap()
            .to_vec1::<f32>()
            .unwrap()
            .iter()
            .map(|v| v.to_bits())
            .collect()
    }

    /// Forward values and both gradients against `broadcast_add`'s, bit for bit.
    #[test]
    fn bias_add_gives_broadcast_adds_floats_and_gradients() {
        let dev = Device::Cpu;
        let cases: [(&[usize], &[usize]); 6] = [
            (&[128, 35, 64], &[64]),
            (&[35, 128, 32], &[35, 1, 32]),
            (&[128, 35, 64], &[128, 1, 64]),
            (&[128, 32], &[32]),
            (&[7, 5, 3, 4], &[5, 1, 4]),
            (&[9, 4], &[1, 4]),
        ];
        for (k, (xs, bs)) in cases.into_iter().enumerate() {
            let n: usize = xs.iter().product();
            let m: usize = bs.iter().product();
            let x = Var::from_vec(data(n, k as u32), xs, &dev).unwrap();
            let b = Var::from_vec(data(m, 99 + k as u32), bs, &dev).unwrap();
            let w = Tensor::from_vec(data(n, 7 + k as u32), xs, &dev).unwrap();
            let run = |fast: bool| {
                let y = if fast {
                    bias_add(x.as_tensor(), b.as_tensor()).unwrap()
                } else {
                    x.as_tensor().broadcast_add(b.as_tensor()).unwrap()
                };
                let loss = y.mul(&w).unwrap().sum_all().unwrap();
                let g = loss.backward().unwrap();
                (
                    bits(&y),
                    bits(g.get(x.as_tensor()).unwrap()),
                    bits(g.get(b.as_tensor()).unwrap()),
                )
            };
            assert!(
                BiasAdd::plan(x.as_tensor(), b.as_tensor()).is_some(),
                "{xs:?} + {bs:?}"
            );
            assert_eq!(run(true), run(false), "{xs:?} + {bs:?}");
        }
    }

    #[test]
    fn sum_dim_gives_sums_floats_and_gradients() {
        let dev = Device::Cpu;
        for (k, (shape, dim)) in [
            (&[128usize, 35, 64][..], 1),
            (&[128, 35, 1], 1),
            (&[6, 5, 4], 0),
            (&[6, 5, 4], 2),
        ]
        .into_iter()
        .enumerate()
        {
            let n: usize = shape.iter().product();
            let x = Var::from_vec(data(n, k as u32), shape, &dev).unwrap();
            let mut out_shape = shape.to_vec();
            out_shape.remove(dim);
            let m: usize = out_shape.iter().product();
            let w = Tensor::from_vec(data(m, 5 + k as u32), out_shape, &dev).unwrap();
            let run = |fast: bool| {
                let y = if fast {
                    sum_dim(x.as_tensor(), dim).unwrap()
                } else {
                    x.as_tensor().sum(dim).unwrap()
                };
                let g = y.mul(&w).unwrap().sum_all().unwrap().backward().unwrap();
                (bits(&y), bits(g.get(x.as_tensor()).unwrap()))
            };
            assert_eq!(run(true), run(false), "{shape:?} over {dim}");
        }
    }

    /// A dense layer against candle's own operations, on an input that needs a gradient and on
    /// one that does not, bit for bit.
    #[test]
    fn dense_gives_candles_floats_and_gradients() {
        let dev = Device::Cpu;
        for (k, (xs, inp, out)) in [
            (&[128usize, 35, 26][..], 26, 64),
            (&[128, 300], 300, 32),
            (&[4480, 64], 64, 4),
            (&[3, 5, 7], 7, 1),
        ]
        .into_iter()
        .enumerate()
        {
            let n: usize = xs.iter().product();
            for act in [Act::Identity, Act::Relu] {
                for x_var in [true, false] {
                    let x = Var::from_vec(data(n, k as u32), xs, &dev).unwrap();
                    let xt = if x_var {
                        x.as_tensor().clone()
                    } else {
                        x.as_tensor().detach()
                    };
                    let w = Var::from_vec(
                        data(inp * out, 30 + k as u32)
                            .iter()
                            .map(|v| v * 1e-3)
                            .collect(),
                        (inp, out),
                        &dev,
                    )
                    .unwrap();
                    let b = Var::from_vec(data(out, 60 + k as u32), out, &dev).unwrap();
                    let mut ys = xs.to_vec();
                    *ys.last_mut().unwrap() = out;
                    let m: usize = ys.iter().product();
                    let up = Tensor::from_vec(data(m, 90 + k as u32), ys.as_slice(), &dev).unwrap();
                    let run = |fused: bool| {
                        let y = if fused {
                            dense(&xt, w.as_tensor(), b.as_tensor(), act).unwrap()
                        } else {
                            let rows = n / inp;
                            let y = xt
                                .reshape((rows, inp))
                                .unwrap()
                                .matmul(w.as_tensor())
                                .unwrap()
                                .reshape(ys.as_slice())
                                .unwrap()
                                .broadcast_add(b.as_tensor())
                                .unwrap();
                            if act == Act::Relu {
                                y.relu().unwrap()
                            } else {
                                y
                            }
                        };
                        let g = y.mul(&up).unwrap().sum_all().unwrap().backward().unwrap();
                        let gx = if x_var {
                            Some(bits(g.get(x.as_tensor()).unwrap()))
                        } else {
                            None
                        };
                        (
                            bits(&y),
                            gx,
                            bits(g.get(w.as_tensor()).unwrap()),
                            bits(g.get(b.as_tensor()).unwrap()),
                        )
                    };
                    assert_eq!(
                        run(true),
                        run(false),
                        "{xs:?}, {act:?}, input a variable: {x_var}"
                    );
                }
            }
        }
    }

    #[test]
    fn shapes_it_cannot_take_fall_back_to_candle() {
        let dev = Device::Cpu;
        let x = Tensor::zeros((3, 4), candle_core::DType::F32, &dev).unwrap();
        let col = Tensor::ones((3, 1), candle_core::DType::F32, &dev).unwrap();
        assert!(
            BiasAdd::plan(&x, &col).is_none(),
            "a broadcast last dimension"
        );
        assert!(
            BiasAdd::plan(&x.t().unwrap(), &col.t().unwrap()).is_none(),
            "strided"
        );
        let y = bias_add(&x, &col).unwrap();
        assert_eq!(y.to_vec2::<f32>().unwrap(), vec![vec![1.0; 4]; 3]);
    }
}
