//! The critic's forward and backward pass on a training batch (128 joint states of 35 agent
//! slots, the shipped sizes), with hdnf-train's layers (`ops::dense`, `ops::sum_dim`: what
//! `Critic::forward` runs) against the same network in candle's own operations
//! (`broadcast_add`, `relu`, `sum`), in the same run. Both give the same floats; the bench
//! checks that before it times them.
//!
//! `cargo bench -p hdnf-train --bench layers` (docs/PERFORMANCE.md, "Training").

use candle_core::{D, Device, Tensor};
use criterion::{Criterion, criterion_group, criterion_main};
use hdnf_train::net::{Critic, CriticSpec, matmul};
use rand::{Rng, SeedableRng};

const B: usize = 128;
const A: usize = 35;
const OBS: usize = 22;
const GRID: usize = 300;

/// The critic of `net::Critic::forward`, in candle's operations.
fn candle_critic(c: &Critic, obs: &Tensor, act: &Tensor, mask: &Tensor, grid: &Tensor) -> Tensor {
    let lin = |n: &str, x: &Tensor| {
        let l = c.params.linear(n).unwrap();
        matmul(x, &l.w).unwrap().broadcast_add(&l.b).unwrap()
    };
    let x = Tensor::cat(&[obs, act], 2).unwrap();
    let e = lin("l2", &lin("l1", &x).relu().unwrap()).relu().unwrap();
    let count = mask.sum(1).unwrap();
    let pooled = e
        .broadcast_mul(mask)
        .unwrap()
        .sum(1)
        .unwrap()
        .broadcast_div(&count.clamp(1.0, f64::MAX).unwrap())
        .unwrap();
    let g = lin("grid_enc", grid).relu().unwrap();
    let n = count.affine(1.0 / A as f64, 0.0).unwrap();
    let z = Tensor::cat(&[pooled, g, n], D::Minus1).unwrap();
    lin("l4", &lin("l3", &z).relu().unwrap())
}

fn bench(c: &mut Criterion) {
    let dev = Device::Cpu;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let critic = Critic::new(
        CriticSpec {
            obs_dim: OBS,
            grid_len: GRID,
            hidden: 64,
            grid_hidden: 32,
            slots: A,
        },
        &mut rng,
        &dev,
    )
    .unwrap();
    let mut data =
        |n: usize| -> Vec<f32> { (0..n).map(|_| rng.random::<f32>() * 2.0 - 1.0).collect() };
    let obs = Tensor::from_vec(data(B * A * OBS), (B, A, OBS), &dev).unwrap();
    let act = Tensor::from_vec(data(B * A * 4), (B, A, 4), &dev).unwrap();
    let grid = Tensor::from_vec(data(B * GRID), (B, GRID), &dev).unwrap();
    // 15 to 35 agents present per joint state, as the five configurations give.
    let mask: Vec<f32> = (0..B)
        .flat_map(|b| (0..A).map(move |a| if a < 15 + 5 * (b % 5) { 1.0 } else { 0.0 }))
        .collect();
    let mask = Tensor::from_vec(mask, (B, A, 1), &dev).unwrap();
    let grads = |q: Tensor| -> Vec<Vec<u32>> {
        let g = q.mean_all().unwrap().backward().unwrap();
        critic
            .params
            .vars
            .iter()
            .map(|(_, v)| {
                let t = g.get(v.as_tensor()).unwrap();
                let t = t.flatten_all().unwrap().to_vec1::<f32>().unwrap();
                t.iter().map(|x| x.to_bits()).collect()
            })
            .collect()
    };
    let ours = || critic.forward(&obs, &act, &mask, &grid).unwrap();
    let theirs = || candle_critic(&critic, &obs, &act, &mask, &grid);
    assert_eq!(
        grads(ours()),
        grads(theirs()),
        "the same gradients, bit for bit"
    );

    let mut group = c.benchmark_group("critic forward + backward, 128 x 35 agents");
    group.sample_size(30);
    group.bench_function("hdnf-train layers", |b| b.iter(|| grads(ours())));
    group.bench_function("candle operations", |b| b.iter(|| grads(theirs())));
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
