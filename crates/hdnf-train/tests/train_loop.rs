//! The training loop: deterministic for a seed, exact across a checkpoint and resume, and it
//! writes the documented CSV log and an ONNX policy that loads.

use hdnf_train::train::{self, CSV_HEADER, RunPaths, TrainConfig, Trainer, Variant};

/// A small run: one 3000 m configuration with 6 stations, small batches, so that updates start
/// after a few episodes.
fn small(name: &str, episodes: usize) -> TrainConfig {
    let mut c = TrainConfig::new(Variant::by_name(name).unwrap(), episodes, 5);
    c.configs = vec![(3000.0, 6)];
    c.tasks = 8;
    c.slots = 8;
    c.batch = 16;
    c.warmup = 40;
    c.env.t_steps = 10;
    c.validate_every = 3;
    c
}

fn log(paths: &RunPaths) -> Vec<String> {
    let text = std::fs::read_to_string(&paths.log).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some(CSV_HEADER));
    // Every column but the wall time (the 14th).
    lines
        .map(|l| {
            l.split(',')
                .enumerate()
                .filter(|(i, _)| *i != 13)
                .map(|(_, v)| v)
                .collect::<Vec<_>>()
                .join(",")
        })
        .collect()
}

fn weights(paths: &RunPaths) -> Vec<f32> {
    let bytes = std::fs::read(&paths.onnx).unwrap();
    let a = hdnf_train::onnx::actor_from_onnx(&bytes, &candle_core::Device::Cpu).unwrap();
    a.params
        .vars
        .iter()
        .flat_map(|(_, v)| v.flatten_all().unwrap().to_vec1::<f32>().unwrap())
        .collect()
}

#[test]
fn same_seed_same_run_and_resume_is_exact() {
    let dir = std::env::temp_dir().join(format!("hdnf-train-test-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    for name in ["hdnf", "maddpg", "hdnf_no_backbone"] {
        let a = RunPaths::beside(&dir.join(format!("a/{name}.onnx")));
        let b = RunPaths::beside(&dir.join(format!("b/{name}.onnx")));
        let c = RunPaths::beside(&dir.join(format!("c/{name}.onnx")));
        let s = train::run(small(name, 8), &a, false, 0, &mut |_| {}).unwrap();
        assert_eq!(s.episodes, 8);
        assert!(s.updates > 0, "{name}: the learner never updated");
        train::run(small(name, 8), &b, false, 0, &mut |_| {}).unwrap();
        assert_eq!(
            log(&a),
            log(&b),
            "{name}: the same seed gives the same episodes"
        );
        assert_eq!(weights(&a), weights(&b), "{name}: and the same policy");
        // A run of 6 episodes (the learner updates from the 5th; a checkpoint at the end),
        // resumed to 8: every schedule (σ, the actor's learning rate, PER's β) depends on the
        // episode index, not the run's length, so it equals the uninterrupted 8.
        train::run(small(name, 6), &c, false, 0, &mut |_| {}).unwrap();
        let mut seen = Vec::new();
        let s = train::run(small(name, 8), &c, true, 0, &mut |e| seen.push(e.episode)).unwrap();
        assert_eq!(
            seen,
            vec![7, 8],
            "{name}: resume starts after the checkpoint"
        );
        assert_eq!(s.episodes, 8);
        assert_eq!(
            log(&a),
            log(&c),
            "{name}: resuming gives the uninterrupted run"
        );
        assert_eq!(weights(&a), weights(&c), "{name}: and its policy");
        // A different seed gives a different run.
        let d = RunPaths::beside(&dir.join(format!("d/{name}.onnx")));
        let mut other = small(name, 8);
        other.seed = 6;
        train::run(other, &d, false, 0, &mut |_| {}).unwrap();
        assert_ne!(log(&a), log(&d));
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_checkpoint_of_another_run_is_refused() {
    let dir = std::env::temp_dir().join(format!("hdnf-train-test-refuse-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let p = RunPaths::beside(&dir.join("x.onnx"));
    train::run(small("hdnf", 2), &p, false, 0, &mut |_| {}).unwrap();
    let err = train::run(small("maddpg", 3), &p, true, 0, &mut |_| {})
        .expect_err("a checkpoint of hdnf cannot resume maddpg");
    assert!(err.to_string().contains("checkpoint"), "{err}");
    // Nor one whose actors were ranked otherwise: its best score would not compare.
    let mut by_return = small("hdnf", 3);
    by_return.select = hdnf_train::train::Select::Return;
    let err = train::run(by_return, &p, true, 0, &mut |_| {})
        .expect_err("a checkpoint ranked by task success cannot resume a run ranked by return");
    assert!(err.to_string().contains("--select"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_log_and_the_policy_follow_their_contracts() {
    let dir = std::env::temp_dir().join(format!("hdnf-train-test-log-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let p = RunPaths::beside(&dir.join("matd3_2d.onnx"));
    train::run(small("matd3_2d", 3), &p, false, 0, &mut |_| {}).unwrap();
    let text = std::fs::read_to_string(&p.log).unwrap();
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| {
            l.split(',')
                .map(|v| {
                    if v.is_empty() {
                        f64::NAN
                    } else {
                        v.parse().unwrap()
                    }
                })
                .collect()
        })
        .collect();
    assert_eq!(rows.len(), 3);
    for (i, r) in rows.iter().enumerate() {
        assert_eq!(r.len(), CSV_HEADER.split(',').count());
        assert_eq!(r[0], (i + 1) as f64);
        // reward = r_vol + r_net + r_topo
        assert!((r[3] - (r[4] + r[5] + r[6])).abs() < 1e-4, "{r:?}");
        // Planar: ground-only volume reward, 8·C_term per step at most.
        assert!(r[4] <= 8.0 * 10.0 + 1e-9);
    }
    // The last episode carries the validation return, and the task success and outage slots
    // of the validation plans (the actors are ranked by those by default).
    assert!(rows[2][14].is_finite() && rows[0][14].is_nan());
    assert!(
        (0.0..=1.0).contains(&rows[2][15]) && rows[0][15].is_nan(),
        "{:?}",
        rows[2]
    );
    assert!(rows[2][16] >= 0.0 && rows[0][16].is_nan(), "{:?}", rows[2]);
    let model = <tract_onnx::pb::ModelProto as prost::Message>::decode(
        &std::fs::read(&p.onnx).unwrap()[..],
    )
    .unwrap();
    let meta: std::collections::BTreeMap<String, String> = model
        .metadata_props
        .iter()
        .map(|e| (e.key.clone(), e.value.clone()))
        .collect();
    assert_eq!(
        meta.get("hdnf.best_validation_episode").map(String::as_str),
        Some("3")
    );
    assert!(
        meta.get("hdnf.selected_by")
            .is_some_and(|s| s.starts_with("validation task success")),
        "{meta:?}"
    );
    let policy =
        hdnf_policy::Policy::from_bytes("matd3_2d", &std::fs::read(&p.onnx).unwrap()).unwrap();
    assert!(policy.meta().env.planar);
    assert_eq!(policy.meta().env.t_steps, 10);
    assert_eq!(policy.meta().slots, Some(8));
    // The untrained twin: the same environment, the initial weights.
    let twin =
        hdnf_policy::Policy::from_bytes("matd3_2d@init", &std::fs::read(p.untrained()).unwrap())
            .unwrap();
    assert_eq!(twin.meta().env, policy.meta().env);
    let raw = |p: &hdnf_policy::Policy, k: &str| {
        p.meta()
            .raw
            .iter()
            .find(|(key, _)| key == k)
            .map(|(_, v)| v.clone())
    };
    assert_eq!(raw(&twin, "untrained").as_deref(), Some("true"));
    assert_eq!(raw(&twin, "episodes").as_deref(), Some("0"));
    let fresh = Trainer::new(small("matd3_2d", 3)).unwrap();
    let obs = vec![vec![0.1f64; 23]; 3];
    let grid = vec![0.2f64; 300];
    let want = fresh.act(&obs, &grid).unwrap();
    let got = twin.actions(&obs, &grid).unwrap();
    for (a, b) in want.iter().zip(&got) {
        for k in 0..4 {
            assert!((a[k] - b[k]).abs() < 1e-5, "{want:?} against {got:?}");
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The noise-free return of `t`'s actor on one fixed scenario of the tiny configuration.
fn held_out_return(t: &Trainer) -> f64 {
    let s = hdnf_core::generator::generate(&hdnf_core::generator::GenSpec {
        area_m: 3000.0,
        tasks: 8,
        max_bs: 6,
        seed: 777,
    });
    let mut env = hdnf_core::env::Env::new(&s, t.cfg.env.clone());
    let mut total = 0.0;
    loop {
        let a = t.act(&env.observations(), env.grid()).unwrap();
        let step = env.step(&a);
        total += step.reward;
        if step.done {
            return total;
        }
    }
}

#[test]
fn a_few_episodes_beat_the_untrained_actor_and_a_frozen_actor_does_not() {
    let train = |frozen: bool| {
        let mut cfg = small("hdnf", 40);
        cfg.validate_every = 0;
        if frozen {
            cfg.actor_warmup_updates = u64::MAX;
        }
        let untrained = held_out_return(&Trainer::new(cfg.clone()).unwrap());
        let mut t = Trainer::new(cfg).unwrap();
        let started = std::time::Instant::now();
        while t.episode < t.cfg.episodes {
            t.run_episode(started).unwrap();
        }
        (untrained, held_out_return(&t))
    };
    let (untrained, trained) = train(false);
    eprintln!("40 episodes: return {trained:.2}, untrained {untrained:.2}");
    assert!(
        trained > untrained + 0.1 * untrained.abs().max(1.0),
        "40 episodes: return {trained:.2} against the untrained {untrained:.2}"
    );
    // The control: with the actor's update switched off the same comparison fails.
    let (untrained, frozen) = train(true);
    assert_eq!(frozen, untrained, "a frozen actor is the untrained one");
}
