//! Parity: candle (the trainer's forward pass) and tract (the server's inference) give the same
//! actions, within 1e-5, on 100 random inputs, for every shipped policy and for a fresh export
//! of each architecture.

use std::collections::BTreeMap;

use candle_core::{Device, Tensor};
use hdnf_policy::Policy;
use hdnf_train::net::Actor;
use hdnf_train::onnx;
use hdnf_train::train::{TrainConfig, Variant};
use rand::{Rng, SeedableRng};

const TOL: f64 = 1e-5;

/// The largest |candle − tract| over 100 random inputs of 1..=35 agents.
fn max_diff(actor: &Actor, policy: &Policy, seed: u64) -> f64 {
    let dev = Device::Cpu;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let d = actor.spec.obs_dim;
    let gl = actor.spec.grid_len;
    let slots = actor.spec.per_agent.unwrap_or(35);
    let mut worst = 0.0f64;
    for _ in 0..100 {
        let n = rng.random_range(1..=slots);
        let obs: Vec<Vec<f64>> = (0..n)
            .map(|_| {
                let mut o: Vec<f64> = (0..d).map(|_| rng.random::<f64>() * 2.0 - 1.0).collect();
                o[actor.spec.flag_index] = if rng.random::<bool>() { 1.0 } else { 0.0 };
                o
            })
            .collect();
        let grid: Vec<f64> = (0..gl).map(|_| rng.random::<f64>()).collect();
        let flat: Vec<f32> = obs.iter().flatten().map(|&x| x as f32).collect();
        let o = Tensor::from_vec(flat, (1, n, d), &dev).unwrap();
        let g = Tensor::from_vec(
            grid.iter().map(|&x| x as f32).collect::<Vec<_>>(),
            (1, gl),
            &dev,
        )
        .unwrap();
        let c: Vec<f32> = actor
            .forward(&o, &g)
            .unwrap()
            .flatten_all()
            .unwrap()
            .to_vec1()
            .unwrap();
        let t = policy.actions(&obs, &grid).unwrap();
        assert_eq!(t.len(), n);
        for (i, row) in t.iter().enumerate() {
            for k in 0..4 {
                worst = worst.max((row[k] - c[i * 4 + k] as f64).abs());
            }
        }
    }
    worst
}

#[test]
fn shipped_policies_agree_between_candle_and_tract() {
    for (name, bytes) in hdnf_policy::SHIPPED {
        let policy = Policy::from_bytes(name, bytes).unwrap_or_else(|e| panic!("{name}: {e}"));
        let actor = onnx::actor_from_onnx(bytes, &Device::Cpu).unwrap();
        let worst = max_diff(&actor, &policy, 7);
        println!("{name}: max |candle - tract| = {worst:.3e} over 100 random inputs");
        assert!(worst <= TOL, "{name}: {worst}");
    }
}

#[test]
fn fresh_exports_of_each_architecture_agree() {
    for name in ["hdnf", "hdnf_no_backbone", "matd3_2d"] {
        let cfg = TrainConfig::new(Variant::by_name(name).unwrap(), 1, 3);
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        let mut actor = Actor::new(cfg.actor_spec(), &mut rng, &Device::Cpu).unwrap();
        // Scale the output layers up so that the comparison is not between near-zero actions.
        let mut params = actor.params.deep_clone().unwrap();
        for (n, v) in params.vars.iter_mut() {
            if n.ends_with(".1.w") {
                *v = candle_core::Var::from_tensor(&v.as_tensor().affine(300.0, 0.0).unwrap())
                    .unwrap();
            }
        }
        actor = actor.with_params(params).unwrap();
        // The environment settings travel in the metadata: here `hdnf`'s export asks for the
        // end-to-end terms, the tether and the Voronoi guide, the others for the defaults.
        let e2e = name == "hdnf";
        let meta: BTreeMap<String, String> = [
            ("planar".to_string(), cfg.env.planar.to_string()),
            ("end_to_end".to_string(), e2e.to_string()),
            ("tether".to_string(), e2e.to_string()),
            (
                "guide".to_string(),
                if e2e { "voronoi" } else { "centroid" }.to_string(),
            ),
            (
                "start_pitch_m".to_string(),
                if e2e { "500" } else { "" }.to_string(),
            ),
        ]
        .into();
        let bytes = onnx::to_bytes(&onnx::export(&actor, &meta).unwrap());
        let policy = Policy::from_bytes(name, &bytes).unwrap();
        assert_eq!(policy.meta().env.planar, cfg.env.planar);
        assert_eq!(policy.meta().env.end_to_end, e2e);
        assert_eq!(policy.meta().env.tether, e2e);
        assert_eq!(
            policy.meta().env.guide == hdnf_core::env::Guide::Voronoi,
            e2e
        );
        assert_eq!(policy.meta().env.start_pitch_m, e2e.then_some(500.0));
        // The candle actor rebuilt from the file is the same network.
        let rebuilt = onnx::actor_from_onnx(&bytes, &Device::Cpu).unwrap();
        assert_eq!(rebuilt.spec, actor.spec);
        let worst = max_diff(&actor, &policy, 5);
        println!("{name} (fresh): max |candle - tract| = {worst:.3e}");
        assert!(worst <= TOL, "{name}: {worst}");
    }
}
