//! The networks of Algorithm 2 on candle: the actor (the shared backbone `f_θ` and the
//! role-aware heads `g_φ`) and the centralised critics, pooled over agents.
//!
//! Every parameter is a named [`Var`] in a [`Params`] set, so the optimiser, the soft update, the
//! checkpoints and the ONNX export all walk the same list.
//!
//! Shapes: a batch holds `B` joint states of `A` agent slots (padded to the most agents a policy
//! serves, with a mask), each agent's observation of `D` numbers (`hdnf_core::env`'s layout),
//! and the downsampled outage grid flattened to `3·G·G`.

use candle_core::{D, Device, Result, Tensor, Var};

use crate::ops::{Act, bias_add, dense, sum_dim};
use rand::Rng;

/// A named, ordered set of trainable tensors.
#[derive(Clone, Default)]
pub struct Params {
    /// `(name, variable)`, in creation order.
    pub vars: Vec<(String, Var)>,
}

impl Params {
    /// A tensor of `shape` drawn from `U(−bound, bound)`.
    pub fn uniform(
        &mut self,
        name: &str,
        shape: &[usize],
        bound: f64,
        rng: &mut impl Rng,
        dev: &Device,
    ) -> Result<Tensor> {
        let n: usize = shape.iter().product();
        let data: Vec<f32> = (0..n)
            .map(|_| ((rng.random::<f64>() * 2.0 - 1.0) * bound) as f32)
            .collect();
        let v = Var::from_vec(data, shape, dev)?;
        let t = v.as_tensor().clone();
        self.vars.push((name.to_string(), v));
        Ok(t)
    }

    /// The tensor called `name`.
    pub fn get(&self, name: &str) -> Option<&Tensor> {
        self.vars
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.as_tensor())
    }

    /// A deep copy with fresh variables (a target network).
    pub fn deep_clone(&self) -> Result<Params> {
        let vars = self
            .vars
            .iter()
            .map(|(n, v)| Ok((n.clone(), Var::from_tensor(&v.as_tensor().copy()?)?)))
            .collect::<Result<_>>()?;
        Ok(Params { vars })
    }

    /// Number of scalars.
    pub fn len_scalars(&self) -> usize {
        self.vars.iter().map(|(_, v)| v.elem_count()).sum()
    }

    /// The layer `name` (its `name.w` and `name.b`).
    pub fn linear(&self, name: &str) -> Result<Linear> {
        let t = |n: String| {
            self.get(&n)
                .cloned()
                .ok_or_else(|| candle_core::Error::Msg(format!("missing parameter {n}")))
        };
        Ok(Linear {
            w: t(format!("{name}.w"))?,
            b: t(format!("{name}.b"))?,
        })
    }
}

/// A dense layer `x·W + b` with `W: [in, out]` (or `[A, in, out]` per agent slot).
#[derive(Clone)]
pub struct Linear {
    /// The weight.
    pub w: Tensor,
    /// The bias, `[out]` (or `[A, 1, out]`).
    pub b: Tensor,
}

/// The shape of a [`Linear`] layer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shape {
    /// One copy of the layer per agent slot (`[A, in, out]`), or one shared (`[in, out]`).
    pub slots: Option<usize>,
    /// Inputs.
    pub inp: usize,
    /// Outputs.
    pub out: usize,
    /// The initialisation's bound for an output layer (`U(±last)`), instead of `U(±1/√in)`.
    pub last: Option<f64>,
}

impl Linear {
    /// PyTorch's default initialisation, `U(±1/√in)`, or `U(±last)` for an output layer.
    pub fn new(
        p: &mut Params,
        name: &str,
        shape: Shape,
        rng: &mut impl Rng,
        dev: &Device,
    ) -> Result<Linear> {
        let Shape {
            slots,
            inp,
            out,
            last,
        } = shape;
        let bound = last.unwrap_or(1.0 / (inp as f64).sqrt());
        let (ws, bs): (Vec<usize>, Vec<usize>) = match slots {
            None => (vec![inp, out], vec![out]),
            Some(a) => (vec![a, inp, out], vec![a, 1, out]),
        };
        let w = p.uniform(&format!("{name}.w"), &ws, bound, rng, dev)?;
        let b = p.uniform(&format!("{name}.b"), &bs, bound, rng, dev)?;
        Ok(Linear { w, b })
    }

    /// `x·W + b`, broadcasting the leading dimensions of `x`.
    pub fn forward(&self, x: &Tensor) -> Result<Tensor> {
        dense(x, &self.w, &self.b, Act::Identity)
    }

    /// `max(x·W + b, 0)`.
    pub fn forward_relu(&self, x: &Tensor) -> Result<Tensor> {
        dense(x, &self.w, &self.b, Act::Relu)
    }
}

/// The sizes of the actor.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ActorSpec {
    /// `D`, one agent's observation length.
    pub obs_dim: usize,
    /// `3·G·G`.
    pub grid_len: usize,
    /// Index of the layer flag `l_i` in the observation.
    pub flag_index: usize,
    /// Width of the backbone.
    pub hidden: usize,
    /// Width of the grid encoder.
    pub grid_hidden: usize,
    /// Width of each head.
    pub head_hidden: usize,
    /// `Some(A)`: one encoder per agent slot (the `hdnf_no_backbone` ablation); `None`: one
    /// backbone shared by all agents.
    pub per_agent: Option<usize>,
}

/// The actor: `a_i = g_φ(f_θ(o_i, grid), l_i)`.
#[derive(Clone)]
pub struct Actor {
    /// Its sizes.
    pub spec: ActorSpec,
    /// Its parameters.
    pub params: Params,
    grid_enc: Linear,
    grid_proj: Linear,
    obs_in: Linear,
    hidden: Linear,
    heads: [[Linear; 2]; 2],
}

/// Parameter names of the actor, in the order the ONNX export reads them.
pub const ACTOR_LAYERS: [&str; 8] = [
    "grid_enc",
    "grid_proj",
    "obs_in",
    "hidden",
    "head0.0",
    "head0.1",
    "head1.0",
    "head1.1",
];

impl Actor {
    /// A freshly initialised actor.
    pub fn new(spec: ActorSpec, rng: &mut impl Rng, dev: &Device) -> Result<Actor> {
        let mut p = Params::default();
        let a = spec.per_agent;
        let grid_enc = Linear::new(
            &mut p,
            "grid_enc",
            Shape {
                slots: a,
                inp: spec.grid_len,
                out: spec.grid_hidden,
                last: None,
            },
            rng,
            dev,
        )?;
        let grid_proj = Linear::new(
            &mut p,
            "grid_proj",
            Shape {
                slots: a,
                inp: spec.grid_hidden,
                out: spec.hidden,
                last: None,
            },
            rng,
            dev,
        )?;
        let obs_in = Linear::new(
            &mut p,
            "obs_in",
            Shape {
                slots: a,
                inp: spec.obs_dim,
                out: spec.hidden,
                last: None,
            },
            rng,
            dev,
        )?;
        let hidden = Linear::new(
            &mut p,
            "hidden",
            Shape {
                slots: a,
                inp: spec.hidden,
                out: spec.hidden,
                last: None,
            },
            rng,
            dev,
        )?;
        let mut head = |p: &mut Params, r: usize| -> Result<[Linear; 2]> {
            Ok([
                Linear::new(
                    p,
                    &format!("head{r}.0"),
                    Shape {
                        slots: None,
                        inp: spec.hidden,
                        out: spec.head_hidden,
                        last: None,
                    },
                    rng,
                    dev,
                )?,
                Linear::new(
                    p,
                    &format!("head{r}.1"),
                    Shape {
                        slots: None,
                        inp: spec.head_hidden,
                        out: 4,
                        last: Some(3e-3),
                    },
                    rng,
                    dev,
                )?,
            ])
        };
        let heads = [head(&mut p, 0)?, head(&mut p, 1)?];
        Ok(Actor {
            spec,
            params: p,
            grid_enc,
            grid_proj,
            obs_in,
            hidden,
            heads,
        })
    }

    /// The same architecture over other parameters (a target network, a loaded checkpoint).
    pub fn with_params(&self, params: Params) -> Result<Actor> {
        Actor::from_params(self.spec, params)
    }

    /// An actor of `spec` over `params` (named as [`ACTOR_LAYERS`]).
    pub fn from_params(spec: ActorSpec, params: Params) -> Result<Actor> {
        let l = |n: &str| params.linear(n);
        Ok(Actor {
            spec,
            grid_enc: l("grid_enc")?,
            grid_proj: l("grid_proj")?,
            obs_in: l("obs_in")?,
            hidden: l("hidden")?,
            heads: [
                [l("head0.0")?, l("head0.1")?],
                [l("head1.0")?, l("head1.1")?],
            ],
            params,
        })
    }

    /// The backbone `f_θ`: `obs [B, A, D]`, `grid [B, 3G²]` → `[B, A, hidden]`.
    pub fn backbone(&self, obs: &Tensor, grid: &Tensor) -> Result<Tensor> {
        match self.spec.per_agent {
            None => {
                let g = self.grid_enc.forward_relu(grid)?;
                let gp = self.grid_proj.forward(&g)?.unsqueeze(1)?;
                let h1 = bias_add(
                    &bias_add(&matmul(obs, &self.obs_in.w)?, &gp)?,
                    &self.obs_in.b,
                )?
                .relu()?;
                self.hidden.forward_relu(&h1)
            }
            Some(slots) => {
                // One encoder per agent slot: agent-major batched products.
                let a = obs.dim(1)?;
                let sel = |t: &Tensor| t.narrow(0, 0, a.min(slots));
                let obs_t = obs.transpose(0, 1)?.contiguous()?; // [A, B, D]
                let g = bias_add(
                    &grid
                        .unsqueeze(0)?
                        .broadcast_matmul(&sel(&self.grid_enc.w)?)?,
                    &sel(&self.grid_enc.b)?,
                )?
                .relu()?;
                let gp = bias_add(
                    &g.matmul(&sel(&self.grid_proj.w)?)?,
                    &sel(&self.grid_proj.b)?,
                )?;
                let h1 = bias_add(
                    &obs_t.matmul(&sel(&self.obs_in.w)?)?.add(&gp)?,
                    &sel(&self.obs_in.b)?,
                )?
                .relu()?;
                let h =
                    bias_add(&h1.matmul(&sel(&self.hidden.w)?)?, &sel(&self.hidden.b)?)?.relu()?;
                h.transpose(0, 1)?.contiguous()
            }
        }
    }

    /// Actions `[B, A, 4]`: `tanh` for `v_cmd`, the logistic function for the gate; the head
    /// is chosen by the layer flag (`l_i = 1` → head 1).
    pub fn forward(&self, obs: &Tensor, grid: &Tensor) -> Result<Tensor> {
        let h = self.backbone(obs, grid)?;
        let z: Vec<Tensor> = self
            .heads
            .iter()
            .map(|[a, b]| b.forward(&a.forward_relu(&h)?))
            .collect::<Result<_>>()?;
        let l = obs.narrow(2, self.spec.flag_index, 1)?;
        let z = z[0].add(&z[1].sub(&z[0])?.broadcast_mul(&l)?)?;
        let v = z.narrow(2, 0, 3)?.tanh()?;
        let gate = sigmoid(&z.narrow(2, 3, 1)?)?;
        Tensor::cat(&[v, gate], 2)
    }
}

/// `x·W` for `x: [.., in]` and a 2D `W: [in, out]`, as one 2D product over the flattened
/// leading dimensions (`broadcast_matmul` would copy `W` once per batch row); other shapes
/// fall back to `broadcast_matmul`.
pub fn matmul(x: &Tensor, w: &Tensor) -> Result<Tensor> {
    if w.rank() == 2 && x.rank() >= 2 {
        let dims = x.dims().to_vec();
        let inp = dims[dims.len() - 1];
        let rows: usize = dims[..dims.len() - 1].iter().product();
        let y = x.contiguous()?.reshape((rows, inp))?.matmul(w)?;
        let mut out = dims;
        let last = out.len() - 1;
        out[last] = w.dim(1)?;
        y.reshape(out)
    } else {
        x.broadcast_matmul(w)
    }
}

/// `1 / (1 + e^−x)`, written as `(tanh(x/2) + 1)/2` (candle-core has no sigmoid op).
pub fn sigmoid(x: &Tensor) -> Result<Tensor> {
    x.affine(0.5, 0.0)?.tanh()?.affine(0.5, 0.5)
}

/// The sizes of a critic.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CriticSpec {
    /// `D`.
    pub obs_dim: usize,
    /// `3·G·G`.
    pub grid_len: usize,
    /// Width.
    pub hidden: usize,
    /// Width of the grid encoder.
    pub grid_hidden: usize,
    /// Agent slots (normalises the count feature).
    pub slots: usize,
}

/// A centralised critic `Q(s, a_1..a_N)`: each agent's `(o_i, a_i)` is embedded by one shared
/// two-layer network, the embeddings are mean-pooled over the agents present (the mask), and the pool,
/// the grid's encoding and `N / A` give the value. Pooling makes it independent of the number
/// and the order of the agents.
#[derive(Clone)]
pub struct Critic {
    /// Its sizes.
    pub spec: CriticSpec,
    /// Its parameters.
    pub params: Params,
    l1: Linear,
    l2: Linear,
    grid_enc: Linear,
    l3: Linear,
    l4: Linear,
}

impl Critic {
    /// A freshly initialised critic; `prefix` names its parameters.
    pub fn new(spec: CriticSpec, rng: &mut impl Rng, dev: &Device) -> Result<Critic> {
        let mut p = Params::default();
        let l1 = Linear::new(
            &mut p,
            "l1",
            Shape {
                slots: None,
                inp: spec.obs_dim + 4,
                out: spec.hidden,
                last: None,
            },
            rng,
            dev,
        )?;
        let l2 = Linear::new(
            &mut p,
            "l2",
            Shape {
                slots: None,
                inp: spec.hidden,
                out: spec.hidden,
                last: None,
            },
            rng,
            dev,
        )?;
        let grid_enc = Linear::new(
            &mut p,
            "grid_enc",
            Shape {
                slots: None,
                inp: spec.grid_len,
                out: spec.grid_hidden,
                last: None,
            },
            rng,
            dev,
        )?;
        let l3 = Linear::new(
            &mut p,
            "l3",
            Shape {
                slots: None,
                inp: spec.hidden + spec.grid_hidden + 1,
                out: spec.hidden,
                last: None,
            },
            rng,
            dev,
        )?;
        let l4 = Linear::new(
            &mut p,
            "l4",
            Shape {
                slots: None,
                inp: spec.hidden,
                out: 1,
                last: Some(3e-3),
            },
            rng,
            dev,
        )?;
        Ok(Critic {
            spec,
            params: p,
            l1,
            l2,
            grid_enc,
            l3,
            l4,
        })
    }

    /// The same architecture over other parameters.
    pub fn with_params(&self, params: Params) -> Result<Critic> {
        let l = |n: &str| params.linear(n);
        Ok(Critic {
            spec: self.spec,
            l1: l("l1")?,
            l2: l("l2")?,
            grid_enc: l("grid_enc")?,
            l3: l("l3")?,
            l4: l("l4")?,
            params,
        })
    }

    /// `obs [B, A, D]`, `act [B, A, 4]`, `mask [B, A, 1]` (1 for a present agent), `grid [B, 3G²]`
    /// → `Q [B, 1]`.
    pub fn forward(
        &self,
        obs: &Tensor,
        act: &Tensor,
        mask: &Tensor,
        grid: &Tensor,
    ) -> Result<Tensor> {
        let x = Tensor::cat(&[obs, act], 2)?;
        let e = self.l2.forward_relu(&self.l1.forward_relu(&x)?)?;
        let count = sum_dim(mask, 1)?; // [B, 1]
        let pooled =
            sum_dim(&e.broadcast_mul(mask)?, 1)?.broadcast_div(&count.clamp(1.0, f64::MAX)?)?;
        let g = self.grid_enc.forward_relu(grid)?;
        let n = count.affine(1.0 / self.spec.slots as f64, 0.0)?;
        let z = Tensor::cat(&[pooled, g, n], D::Minus1)?;
        self.l4.forward(&self.l3.forward_relu(&z)?)
    }
}

/// Adam (Kingma & Ba) over a [`Params`] set. Our own, not `candle-nn`'s, so that its moments can
/// be checkpointed and restored (resume is then exact).
pub struct Adam {
    /// Learning rate.
    pub lr: f64,
    /// First moments, one per parameter.
    pub m: Vec<Tensor>,
    /// Second moments.
    pub v: Vec<Tensor>,
    /// Steps taken.
    pub t: u64,
}

impl Adam {
    /// Zero moments for `p`.
    pub fn new(p: &Params, lr: f64) -> Result<Adam> {
        let z = |v: &Var| v.as_tensor().zeros_like();
        Ok(Adam {
            lr,
            m: p.vars.iter().map(|(_, v)| z(v)).collect::<Result<_>>()?,
            v: p.vars.iter().map(|(_, v)| z(v)).collect::<Result<_>>()?,
            t: 0,
        })
    }

    /// One step on the gradients of `loss` with respect to `p` (β1 0.9, β2 0.999, ε 1e-8).
    pub fn step(&mut self, p: &Params, loss: &Tensor) -> Result<()> {
        let grads = loss.backward()?;
        self.apply(p, &grads)
    }

    /// One step on gradients already computed (several optimisers may share one backward pass).
    pub fn apply(&mut self, p: &Params, grads: &candle_core::backprop::GradStore) -> Result<()> {
        self.t += 1;
        let (b1, b2, eps) = (0.9f64, 0.999f64, 1e-8);
        let c1 = 1.0 - b1.powi(self.t as i32);
        let c2 = 1.0 - b2.powi(self.t as i32);
        for (k, (_, var)) in p.vars.iter().enumerate() {
            let Some(g) = grads.get(var.as_tensor()) else {
                continue;
            };
            let g = g.detach();
            let m = self.m[k].affine(b1, 0.0)?.add(&g.affine(1.0 - b1, 0.0)?)?;
            let v = self.v[k]
                .affine(b2, 0.0)?
                .add(&g.sqr()?.affine(1.0 - b2, 0.0)?)?;
            let step = m
                .affine(1.0 / c1, 0.0)?
                .div(&v.affine(1.0 / c2, 0.0)?.sqrt()?.affine(1.0, eps)?)?;
            var.set(&var.as_tensor().sub(&step.affine(self.lr, 0.0)?)?)?;
            // Detached: the moments must not carry the autograd history of every step.
            self.m[k] = m.detach();
            self.v[k] = v.detach();
        }
        Ok(())
    }
}

/// `θ' ← τ·θ + (1 − τ)·θ'` for every parameter (through [`crate::td3::soft_update`]).
pub fn soft_update(target: &Params, online: &Params, tau: f64) -> Result<()> {
    for ((_, t), (_, o)) in target.vars.iter().zip(&online.vars) {
        let shape = t.shape().clone();
        let mut tv = t.as_tensor().flatten_all()?.to_vec1::<f32>()?;
        let ov = o.as_tensor().flatten_all()?.to_vec1::<f32>()?;
        crate::td3::soft_update(&mut tv, &ov, tau);
        t.set(&Tensor::from_vec(tv, shape, t.device())?)?;
    }
    Ok(())
}

/// A `[B, A, n]` f32 tensor from a flat slice.
pub fn tensor3(data: &[f32], b: usize, a: usize, n: usize, dev: &Device) -> Result<Tensor> {
    Tensor::from_slice(data, (b, a, n), dev)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    fn spec(per_agent: Option<usize>) -> ActorSpec {
        ActorSpec {
            obs_dim: 22,
            grid_len: 300,
            flag_index: 19,
            hidden: 32,
            grid_hidden: 16,
            head_hidden: 16,
            per_agent,
        }
    }

    #[test]
    fn actions_are_in_range_and_the_head_follows_the_flag() {
        let dev = Device::Cpu;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
        for per_agent in [None, Some(6)] {
            let actor = Actor::new(spec(per_agent), &mut rng, &dev).unwrap();
            let mut obs: Vec<f32> = (0..2 * 5 * 22)
                .map(|i| ((i * 37 % 11) as f32 / 5.0) - 1.0)
                .collect();
            for b in 0..2 {
                for a in 0..5 {
                    obs[(b * 5 + a) * 22 + 19] = (a % 2) as f32;
                }
            }
            let grid: Vec<f32> = (0..2 * 300).map(|i| (i % 7) as f32 / 7.0).collect();
            let o = tensor3(&obs, 2, 5, 22, &dev).unwrap();
            let g = Tensor::from_slice(&grid, (2, 300), &dev).unwrap();
            let act = actor.forward(&o, &g).unwrap().to_vec3::<f32>().unwrap();
            for row in act.iter().flatten() {
                assert!(row[..3].iter().all(|v| (-1.0..=1.0).contains(v)));
                assert!((0.0..=1.0).contains(&row[3]));
            }
        }
    }

    #[test]
    fn the_soft_update_moves_targets_by_exactly_tau() {
        let dev = Device::Cpu;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(2);
        let online = Actor::new(spec(None), &mut rng, &dev).unwrap();
        let target = Actor::new(spec(None), &mut rng, &dev).unwrap();
        let before: Vec<Vec<f32>> = target
            .params
            .vars
            .iter()
            .map(|(_, v)| v.flatten_all().unwrap().to_vec1().unwrap())
            .collect();
        soft_update(&target.params, &online.params, 0.005).unwrap();
        for (k, (_, v)) in target.params.vars.iter().enumerate() {
            let after: Vec<f32> = v.flatten_all().unwrap().to_vec1().unwrap();
            let on: Vec<f32> = online.params.vars[k]
                .1
                .flatten_all()
                .unwrap()
                .to_vec1()
                .unwrap();
            for ((a, b), o) in after.iter().zip(&before[k]).zip(&on) {
                let expect = b + 0.005 * (o - b);
                assert_eq!(*a, expect, "θ' + τ(θ − θ')");
                // The move is τ of the gap, to f32 rounding of the result.
                let (a, b, o) = (*a as f64, *b as f64, *o as f64);
                assert!(
                    ((a - b) - 0.005 * (o - b)).abs()
                        <= 2.0 * f32::EPSILON as f64 * b.abs().max(o.abs())
                );
            }
        }
    }

    #[test]
    fn the_critic_ignores_padding_and_agent_order() {
        let dev = Device::Cpu;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let c = Critic::new(
            CriticSpec {
                obs_dim: 22,
                grid_len: 300,
                hidden: 32,
                grid_hidden: 16,
                slots: 4,
            },
            &mut rng,
            &dev,
        )
        .unwrap();
        let obs: Vec<f32> = (0..4 * 22).map(|i| (i as f32 * 0.37).sin()).collect();
        let act: Vec<f32> = (0..4 * 4).map(|i| (i as f32 * 0.11).cos()).collect();
        let grid: Vec<f32> = (0..300).map(|i| (i % 5) as f32 / 5.0).collect();
        let q = |obs: &[f32], act: &[f32], mask: &[f32]| -> f32 {
            let o = tensor3(obs, 1, 4, 22, &dev).unwrap();
            let a = tensor3(act, 1, 4, 4, &dev).unwrap();
            let m = tensor3(mask, 1, 4, 1, &dev).unwrap();
            let g = Tensor::from_slice(&grid, (1, 300), &dev).unwrap();
            c.forward(&o, &a, &m, &g)
                .unwrap()
                .flatten_all()
                .unwrap()
                .to_vec1::<f32>()
                .unwrap()[0]
        };
        let base = q(&obs, &act, &[1.0, 1.0, 1.0, 0.0]);
        // Changing the padded slot changes nothing.
        let mut obs2 = obs.clone();
        obs2[3 * 22..].iter_mut().for_each(|x| *x = 9.0);
        assert_eq!(base, q(&obs2, &act, &[1.0, 1.0, 1.0, 0.0]));
        // Swapping two agents changes nothing (to rounding).
        let mut obs3 = obs.clone();
        let mut act3 = act.clone();
        for k in 0..22 {
            obs3.swap(k, 22 + k);
        }
        for k in 0..4 {
            act3.swap(k, 4 + k);
        }
        assert!((base - q(&obs3, &act3, &[1.0, 1.0, 1.0, 0.0])).abs() < 1e-6);
        // Counting the fourth agent changes the value.
        assert_ne!(base, q(&obs, &act, &[1.0, 1.0, 1.0, 1.0]));
    }
}
