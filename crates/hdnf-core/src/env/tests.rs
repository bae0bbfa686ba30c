use super::*;
use crate::generator::{GenSpec, generate};

fn env() -> Env {
    let s = generate(&GenSpec {
        area_m: 3000.0,
        tasks: 12,
        max_bs: 6,
        seed: 2,
    });
    Env::new(&s, EnvConfig::default())
}

#[test]
fn kinematics_clip_to_the_area_and_the_altitude_range() {
    let mut e = env();
    let n = e.q.len();
    for _ in 0..40 {
        e.step(&vec![[1.0, -1.0, 5.0, 0.9]; n]);
    }
    for q in &e.q {
        assert_eq!(q[0], 3000.0);
        assert_eq!(q[1], 0.0);
        assert_eq!(q[2], e.s.ecsn.alt_m[1]);
    }
    // One step moves at most v_max·Δt per axis.
    let mut e = env();
    let before = e.q.clone();
    e.step(&vec![[0.5, 0.25, 0.0, 1.0]; n]);
    let vdt = e.s.fleet.speed_mps * e.config().dt_s;
    for (a, b) in before.iter().zip(&e.q) {
        assert!(((b[0] - a[0]) - 0.5 * vdt).abs() < 1e-9 || b[0] == 3000.0);
        assert!(((b[1] - a[1]) - 0.25 * vdt).abs() < 1e-9 || b[1] == 3000.0);
    }
}

#[test]
fn gates_choose_the_deployment() {
    let mut e = env();
    let n = e.q.len();
    let mut a = vec![[0.0, 0.0, 0.0, 0.2]; n];
    a[1][3] = 0.8;
    a[4][3] = 0.51;
    e.step(&a);
    assert_eq!(e.deployment(), vec![e.q[1], e.q[4]]);
}

#[test]
fn the_backhaul_observation_reads_each_agents_link_to_the_depot() {
    // Three open stations: one over the depot, one a link beyond it, one far out; and a closed
    // one next to the depot.
    let s = generate(&GenSpec {
        area_m: 3000.0,
        tasks: 12,
        max_bs: 4,
        seed: 2,
    });
    let [dx, dy, _] = s.depot_m;
    let h = s.ecsn.alt_m[1];
    let q = vec![
        [dx + 50.0, dy + 50.0, h],
        [dx + 350.0, dy + 50.0, h],
        [2900.0, 2900.0, h],
        [dx + 60.0, dy + 60.0, h],
    ];
    let cfg = EnvConfig {
        backhaul_obs: true,
        ..EnvConfig::default()
    };
    let e = Env::with_start(&s, cfg.clone(), q.clone(), vec![1.0, 1.0, 1.0, 0.0]);
    let bh = crate::backhaul::analyse(&s, &Channel::new(&s), &e.deployment());
    assert_eq!(bh.reaches_depot, [true, true, true, false], "the premise");
    let obs = e.observations();
    assert_eq!(
        cfg.observation_len(),
        EnvConfig::default().observation_len() + BACKHAUL_OBS_LEN
    );
    let tail = |i: usize| obs[i][obs[i].len() - BACKHAUL_OBS_LEN..].to_vec();
    for i in 0..4 {
        assert_eq!(obs[i].len(), e.observation_len());
        let t = tail(i);
        assert_eq!(t[2], (dx - q[i][0]) / OBS_SCALE_M);
        assert_eq!(t[3], (dy - q[i][1]) / OBS_SCALE_M);
        assert_eq!(t[5], 3000.0 / OBS_SCALE_M);
    }
    // Joined, and their hops (the second may reach the depot directly or through the first).
    assert_eq!(tail(0)[..2], [1.0, 1.0 / BACKHAUL_HOPS_SCALE]);
    assert_eq!(tail(1)[0], 1.0);
    assert!(tail(1)[1] <= 2.0 / BACKHAUL_HOPS_SCALE);
    // Cut off, and closed: not joined, hops 1.
    assert_eq!(tail(2)[..2], [0.0, 1.0]);
    assert_eq!(tail(3)[..2], [0.0, 1.0]);
    // The nearest joined node: for the first, the second or the depot; for the closed one,
    // the first, 10·√2 m away.
    assert!((tail(3)[4] - 200f64.sqrt() / OBS_SCALE_M).abs() < 1e-12);
    assert!(tail(2)[4] > 2000.0 / OBS_SCALE_M);
    // Off, the paper's layout.
    let plain = Env::with_start(&s, EnvConfig::default(), q, vec![1.0, 1.0, 1.0, 0.0]);
    assert_eq!(
        plain.observations()[0],
        obs[0][..obs[0].len() - BACKHAUL_OBS_LEN]
    );
}

#[test]
fn observations_have_the_documented_layout() {
    let e = env();
    let obs = e.observations();
    assert!(obs.iter().all(|o| o.len() == e.observation_len()));
    for o in &obs {
        assert!(o.iter().all(|x| x.is_finite()));
        let g = &o[o.len() - 3..];
        let norm = (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).sqrt();
        assert!(
            norm == 0.0 || (norm - 1.0).abs() < 1e-9,
            "v_guide is a unit vector"
        );
    }
    assert_eq!(e.grid().len(), 3 * 10 * 10);
    assert!(e.grid().iter().all(|v| (0.0..=1.0).contains(v)));
}

#[test]
fn v_guide_points_into_each_agents_own_cells() {
    // Outage in two corner cells only; three agents, one near each corner and one in the
    // third corner, at the middle altitude.
    let check = |guide: Guide, expect: [[f64; 3]; 3]| {
        let mut e = env();
        e.cfg.guide = guide;
        let [lo, hi] = e.s.ecsn.alt_m;
        let mid = 0.5 * (lo + hi);
        e.q = vec![
            [100.0, 100.0, mid],
            [2900.0, 2900.0, mid],
            [2900.0, 100.0, mid],
        ];
        e.gate = vec![1.0; 3];
        e.grid = vec![0.0; 300];
        e.grid[0] = 1.0; // terminal channel, row 0, column 0: centre (150, 150)
        e.grid[200 + 99] = 0.5; // vertical channel, row 9, column 9: centre (2850, 2850)
        for (i, o) in e.observations().iter().enumerate() {
            let g = &o[o.len() - 3..];
            for k in 0..3 {
                assert!(
                    (g[k] - expect[i][k]).abs() < 1e-9,
                    "{guide:?}, agent {i}: {g:?}, expected {:?}",
                    expect[i]
                );
            }
        }
    };
    let h = std::f64::consts::FRAC_1_SQRT_2;
    check(Guide::Voronoi, [[h, h, 0.0], [-h, -h, 0.0], [0.0; 3]]);
    // The centroid of the whole grid, (150·1 + 2850·0.5)/1.5 = 1050 on both axes.
    let to = |x: f64, y: f64| {
        let (dx, dy) = (1050.0 - x, 1050.0 - y);
        let n = (dx * dx + dy * dy).sqrt();
        [dx / n, dy / n, 0.0]
    };
    check(
        Guide::Centroid,
        [to(100.0, 100.0), to(2900.0, 2900.0), to(2900.0, 100.0)],
    );
}

#[test]
fn end_to_end_terms_count_only_the_stations_joined_to_the_depot() {
    let s = generate(&GenSpec {
        area_m: 5000.0,
        tasks: 12,
        max_bs: 35,
        seed: 2,
    });
    let link = Env::new(&s, EnvConfig::default());
    let e2e = Env::new(
        &s,
        EnvConfig {
            end_to_end: true,
            ..EnvConfig::default()
        },
    );
    // The starting lattice (833 m apart, beyond the ~600 m backhaul) joins one station to
    // the depot.
    let joined = crate::backhaul::analyse(&s, &Channel::new(&s), &link.deployment()).reaches_depot;
    assert_eq!(
        e2e.c2_stations().len(),
        joined.iter().skip(1).filter(|r| **r).count()
    );
    assert!(e2e.c2_stations().len() < link.c2_stations().len());
    assert_eq!(link.c2_stations(), link.deployment());
    let ev = coverage::evaluate(&s, &e2e.c2_stations());
    assert_eq!(e2e.metrics()[..3], [ev.c_term, ev.c_vert, ev.c_corr]);
    assert_eq!(
        e2e.metrics()[3],
        link.metrics()[3],
        "C_conn is every open station's"
    );
    assert!(
        e2e.metrics()[2] < link.metrics()[2] && e2e.reward_terms().vol < link.reward_terms().vol
    );
    // Under the link-level radio both agree.
    let mut ll = s.clone();
    ll.radio.c2_end_to_end = false;
    let e = Env::new(
        &ll,
        EnvConfig {
            end_to_end: true,
            ..EnvConfig::default()
        },
    );
    assert_eq!(e.metrics(), Env::new(&ll, EnvConfig::default()).metrics());
}

#[test]
fn a_start_over_the_depot_is_one_connected_cluster() {
    for (area, max_bs) in [(3000.0, 15), (5000.0, 35)] {
        let s = generate(&GenSpec {
            area_m: area,
            tasks: 12,
            max_bs,
            seed: 4,
        });
        let e = Env::new(
            &s,
            EnvConfig {
                start_pitch_m: Some(500.0),
                end_to_end: true,
                ..EnvConfig::default()
            },
        );
        assert_eq!(e.q.len(), max_bs);
        assert_eq!(e.q[0][..2], s.depot_m[..2]);
        assert!(
            e.q.iter()
                .all(|q| q[2] == 0.5 * (s.ecsn.alt_m[0] + s.ecsn.alt_m[1]))
        );
        assert_eq!(
            e.c2_stations().len(),
            max_bs,
            "{area} m: every station joins the depot"
        );
        assert!(e.metrics()[3] > 0.0);
        // The `depot_lattice` deployer is this start, unmoved.
        let ch = Channel::new(&s);
        let ctx = crate::deploy::DeployContext {
            scenario: &s,
            channel: &ch,
            routes: &[],
            energy_reserve: crate::plan::DEFAULT_ENERGY_RESERVE,
        };
        let q = crate::deploy::builtin("depot_lattice")
            .expect("built in")
            .deploy(&ctx, &mut |_| true)
            .expect("deploys");
        assert_eq!(q, e.deployment(), "{area} m");
    }
}

#[test]
fn the_planar_baseline_keeps_its_altitude_and_sees_the_ground_only() {
    let s = generate(&GenSpec {
        area_m: 3000.0,
        tasks: 12,
        max_bs: 6,
        seed: 2,
    });
    let mut e = Env::new(
        &s,
        EnvConfig {
            planar: true,
            ..EnvConfig::default()
        },
    );
    let n = e.q.len();
    for _ in 0..3 {
        e.step(&vec![[0.3, 0.2, 1.0, 1.0]; n]);
    }
    assert!(e.q.iter().all(|q| q[2] == planar_alt_m(&s)));
    let g = e.config().grid_side;
    assert!(e.grid()[g * g..].iter().all(|v| *v == 0.0));
    let [ct, cv, cc, _] = e.h_metric();
    assert_eq!((cv, cc), (0.0, 0.0));
    assert!((e.reward_terms().vol - 8.0 * ct).abs() < 1e-12);
}

#[test]
fn outage_grid_follows_eq_27() {
    let s = generate(&GenSpec {
        area_m: 3000.0,
        tasks: 5,
        max_bs: 0,
        seed: 1,
    });
    let smp = coverage::samples(&s);
    let ev = coverage::evaluate(&s, &[]);
    let g = outage_grid(&s, &smp, &ev.sinr_db, s.sampling.grid_k);
    // Full resolution: a terminal cell holds one task, so its value is 0 or 1.
    for t in 0..s.tasks.len() {
        let p = smp.terminal[t];
        let k = s.sampling.grid_k;
        let ix = ((p[0] / 3000.0 * k as f64).floor() as usize).min(k - 1);
        let iy = ((p[1] / 3000.0 * k as f64).floor() as usize).min(k - 1);
        let expect = if ev.sinr_db.terminal[t] >= s.radio.ctrl_sinr_db {
            0.0
        } else {
            1.0
        };
        assert_eq!(g[iy * k + ix], expect);
    }
    // Cells without samples carry no outage.
    assert!(g.iter().filter(|v| **v == 0.0).count() > g.len() / 2);
}

#[test]
fn reward_terms_follow_table_i() {
    let mut e = env();
    let n = e.q.len();
    let step = e.step(&vec![[0.0, 0.0, 0.0, 1.0]; n]);
    let [ct, cv, cc, conn] = e.h_metric();
    assert!((step.terms.vol - (2.0 * ct + 2.0 * cv + 4.0 * cc)).abs() < 1e-12);
    let c_syn = coverage::c_syn(&e.s, &e.ch, &e.smp, &e.deployment());
    assert!((step.terms.net - (5.0 * conn + (c_syn - 0.5))).abs() < 1e-12);
    assert!(step.terms.topo < 0.0);
    assert!((step.reward - (step.terms.vol + step.terms.net + step.terms.topo)).abs() < 1e-12);
    // The topology term counts every agent, whatever its gate.
    let closed = e.step(&vec![[0.0, 0.0, 0.0, 0.0]; n]);
    assert_eq!(closed.terms.topo, step.terms.topo);
    let h_max = e.s.ecsn.alt_m[1];
    let floor: f64 = e.q.iter().map(|q| 0.5 * q[2] / h_max).sum();
    assert!(closed.terms.topo <= -floor + 1e-12);
}

/// Runs `f` on a scenario, its channel and Stage One's routes.
fn with_stage_one(f: impl FnOnce(&crate::deploy::DeployContext<'_>)) {
    let s = generate(&GenSpec {
        area_m: 3000.0,
        tasks: 12,
        max_bs: 15,
        seed: 5,
    });
    let routes = crate::plan::stage_one_routes(&s, &Default::default()).expect("stage one");
    let ch = Channel::new(&s);
    f(&crate::deploy::DeployContext {
        scenario: &s,
        channel: &ch,
        routes: &routes,
        energy_reserve: crate::plan::DEFAULT_ENERGY_RESERVE,
    });
}

#[test]
fn a_greedy3d_start_is_its_deployment_with_the_spare_agents_closed() {
    with_stage_one(|ctx| {
        let s = ctx.scenario;
        let q = crate::deploy::builtin("greedy3d")
            .expect("built in")
            .deploy(ctx, &mut |_| true)
            .expect("deploys");
        let cfg = EnvConfig {
            start: Start::Greedy3d,
            end_to_end: true,
            ..EnvConfig::default()
        };
        let e = Env::start(ctx, cfg.clone()).expect("starts");
        assert_eq!(e.q.len(), 15);
        assert_eq!(e.deployment(), q);
        assert_eq!(e.gate.iter().filter(|g| **g == 0.0).count(), 15 - q.len());
        // The planar baseline starts at its one altitude.
        let p = Env::start(
            ctx,
            EnvConfig {
                planar: true,
                ..cfg
            },
        )
        .expect("starts");
        assert!(p.q.iter().all(|x| x[2] == planar_alt_m(s)));
    });
}

#[test]
fn the_plan_reward_pays_for_covered_columns_and_legs_and_charges_stations() {
    with_stage_one(|ctx| {
        let s = ctx.scenario;
        let cfg = EnvConfig {
            start: Start::Greedy3d,
            reward: RewardKind::Plan,
            end_to_end: true,
            delta_safe_m: 100.0,
            ..EnvConfig::default()
        };
        let mut e = Env::start(ctx, cfg).expect("starts");
        let n = e.q.len();
        let open = e.deployment().len();
        // Standing still with the start's gates.
        let hold: Vec<[f64; 4]> = e.gate.iter().map(|&g| [0.0, 0.0, 0.0, g]).collect();
        let r = e.step(&hold).terms;
        assert!(
            (r.net + PLAN_W_BS * open as f64 / n as f64).abs() < 1e-12,
            "{r:?}"
        );
        assert!(r.topo <= 0.0);
        assert!(
            r.vol > 0.9 * (PLAN_W_TASK + PLAN_W_LEG),
            "greedy3d covers most of its plan's demand: {r:?}"
        );
        // Every gate closed: no station cost, and only the depot's coverage.
        let mut closed = Env::start(ctx, e.config().clone()).expect("starts");
        let c = closed.step(&vec![[0.0, 0.0, 0.0, 0.0]; n]).terms;
        assert_eq!(c.net, 0.0);
        assert!(c.vol < 0.5 * r.vol, "{c:?} against {r:?}");
        // Another station cost charges the same stations at its own rate.
        let dear = EnvConfig {
            plan_station_cost: 7.0,
            ..e.config().clone()
        };
        let mut dear = Env::start(ctx, dear).expect("starts");
        let d = dear.step(&hold).terms;
        assert!(
            (d.net + 7.0 * open as f64 / n as f64).abs() < 1e-12,
            "{d:?}"
        );
        assert_eq!(d.vol, r.vol);
        // Without routes the legs count as covered.
        let bare = Env::new(s, e.config().clone());
        assert_eq!(bare.plan_cover[1], 1.0);
    });
}

#[test]
fn a_tethered_step_cuts_no_joined_station_off_the_depot() {
    let s = generate(&GenSpec {
        area_m: 5000.0,
        tasks: 12,
        max_bs: 12,
        seed: 4,
    });
    let cfg = |tether| EnvConfig {
        start_pitch_m: Some(500.0),
        end_to_end: true,
        tether,
        ..EnvConfig::default()
    };
    let n = s.ecsn.max_bs;
    // Every station flies away from the depot at full speed, and the depot's own neighbour
    // closes its gate: untethered, the cluster comes apart.
    let away = |e: &Env| -> Vec<[f64; 4]> {
        (0..n)
            .map(|i| {
                let q = e.q[i];
                let (dx, dy) = (q[0] - s.depot_m[0], q[1] - s.depot_m[1]);
                let r = (dx * dx + dy * dy).sqrt().max(1.0);
                let gate = if i == 0 { 0.0 } else { 1.0 };
                // Station i's speed grows with i, so the stations drift apart.
                let k = (i as f64 + 1.0) / n as f64;
                [k * dx / r, k * dy / r, 0.0, gate]
            })
            .collect()
    };
    let mut free = Env::new(&s, cfg(false));
    let mut tied = Env::new(&s, cfg(true));
    assert_eq!(tied.c2_stations().len(), n, "the start is joined");
    let mut free_min = n;
    for _ in 0..25 {
        let a = away(&free);
        free.step(&a);
        free_min = free_min.min(free.c2_stations().len());
        let a = away(&tied);
        tied.step(&a);
        assert_eq!(tied.deployment().len(), n, "the relay's gate stays open");
        assert_eq!(tied.c2_stations().len(), n, "every station stays joined");
    }
    assert!(
        free_min < n / 2,
        "untethered, the cluster breaks ({free_min} of {n} joined)"
    );
    // The tether holds them, but they still spread.
    let spread = |e: &Env| {
        e.q.iter()
            .map(|q| ((q[0] - s.depot_m[0]).powi(2) + (q[1] - s.depot_m[1]).powi(2)).sqrt())
            .fold(0.0f64, f64::max)
    };
    let start = spread(&Env::new(&s, cfg(true)));
    assert!(
        spread(&tied) > start + 200.0,
        "{} against {start}",
        spread(&tied)
    );
}
