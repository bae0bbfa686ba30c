//! The critic's forward and backward pass on a training batch (128 joint states of 35 agent
//! slots, the shipped sizes), with hdnf-train's layers (`ops::dense`, `ops::sum_dim`: what
//! `Critic::forward` runs) against the same network in candle's own operations
//! (`broadcast_add`, `relu`, `sum`), in the same run. Both give the same floats; the bench
//! checks that before it times them.
//!
//! `cargo bench -p hdnf-train --bench layers` (docs/PERFORMANCE.md, "Training").

use candle_core::{D, Device, Result, Tensor};
use criterion::{Criterion, criterion_group, criterion_main};
use hdnf_train::net::{Critic, CriticSpec, matmul};
use rand::{Rng, SeedableRng};

const B: usize = 128;
const A: usize = 35;
const OBS: usize = 22;
const GRID: usize = 300;

/// The critic of `net::Critic::forward`, in candle's operations.
fn candle_critic(
    c: &Critic,
    obs: &Tensor,
    act: &Tensor,
    mask: &Tensor,
    grid: &Tensor,
) -> Result<Tensor> {
    let lin = |n: &str, x: &Tensor| -> Result<Tensor> {
        let l = c.params.linear(n)?;
        matmul(x, &l.w)?.broadcast_add(&l.b)
    };
    let x = Tensor::cat(&[obs, act], 2)?;
    let e = lin("l2", &lin("l1", &x)?.relu()?)?.relu()?;
    let count = mask.sum(1)?;
    let pooled = e
        .broadcast_mul(mask)?
        .sum(1)?
        .broadcast_div(&count.clamp(1.0, f64::MAX)?)?;
    let g = lin("grid_enc", grid)?.relu()?;
    let n = count.affine(1.0 / A as f64, 0.0)?;
    let z = Tensor::cat(&[pooled, g, n], D::Minus1)?;
    lin("l4", &lin("l3", &z)?.relu()?)
}

/// Every parameter's gradient of the mean of `q`, as bits.
fn grads(critic: &Critic, q: Result<Tensor>) -> Result<Vec<Vec<u32>>> {
    let g = q?.mean_all()?.backward()?;
    critic
        .params
        .vars
        .iter()
        .map(|(name, v)| {
            let t = g
                .get(v.as_tensor())
                .ok_or_else(|| candle_core::Error::Msg(format!("no gradient for {name}")))?;
            let t = t.flatten_all()?.to_vec1::<f32>()?;
            Ok(t.iter().map(|x| x.to_bits()).collect())
        })
        .collect()
}

/// A critic of the shipped sizes and a batch of random inputs.
fn setup() -> Result<(Critic, [Tensor; 4])> {
    let dev = Device::Cpu;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let spec = CriticSpec {
        obs_dim: OBS,
        grid_len: GRID,
        hidden: 64,
        grid_hidden: 32,
        slots: A,
    };
    let critic = Critic::new(spec, &mut rng, &dev)?;
    let mut data =
        |n: usize| -> Vec<f32> { (0..n).map(|_| rng.random::<f32>() * 2.0 - 1.0).collect() };
    let obs = Tensor::from_vec(data(B * A * OBS), (B, A, OBS), &dev)?;
    let act = Tensor::from_vec(data(B * A * 4), (B, A, 4), &dev)?;
    let grid = Tensor::from_vec(data(B * GRID), (B, GRID), &dev)?;
    // 15 to 35 agents present per joint state, as the five configurations give.
    let mask: Vec<f32> = (0..B)
        .flat_map(|b| (0..A).map(move |a| if a < 15 + 5 * (b % 5) { 1.0 } else { 0.0 }))
        .collect();
    let mask = Tensor::from_vec(mask, (B, A, 1), &dev)?;
    Ok((critic, [obs, act, mask, grid]))
}

fn bench(c: &mut Criterion) {
    let (critic, [obs, act, mask, grid]) = setup().expect("the bench's critic and batch");
    let ours = || grads(&critic, critic.forward(&obs, &act, &mask, &grid));
    let theirs = || grads(&critic, candle_critic(&critic, &obs, &act, &mask, &grid));
    assert_eq!(
        ours().expect("hdnf-train layers"),
        theirs().expect("candle operations"),
        "the same gradients, bit for bit"
    );

    let mut group = c.benchmark_group("critic forward + backward, 128 x 35 agents");
    group.sample_size(30);
    group.bench_function("hdnf-train layers", |b| b.iter(ours));
    group.bench_function("candle operations", |b| b.iter(theirs));
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
