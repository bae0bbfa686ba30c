//! The learned deployers as the pipeline meets them: within `max_bs`, deterministic, one
//! snapshot per decision step, cancellable, and a broken model is refused at load time.

use std::sync::Arc;

use hdnf_core::channel::Channel;
use hdnf_core::deploy::{DeployContext, DeployError, Deployer};
use hdnf_core::generator::{GenSpec, generate};
use hdnf_policy::{LearnedDeployer, Policy, PolicyError};

#[test]
fn every_shipped_policy_deploys_within_max_bs_and_deterministically() {
    let policies = hdnf_policy::shipped().expect("the shipped models load");
    assert_eq!(policies.len(), 5);
    for p in policies {
        let d = LearnedDeployer::new(p.clone());
        for (area_m, max_bs) in [(3000.0, 15), (5000.0, 35), (3000.0, 3)] {
            let s = generate(&GenSpec {
                area_m,
                tasks: 30,
                max_bs,
                seed: 104,
            });
            let ch = Channel::new(&s);
            let ctx = DeployContext {
                scenario: &s,
                channel: &ch,
                routes: &[],
                energy_reserve: hdnf_core::plan::DEFAULT_ENERGY_RESERVE,
            };
            let mut steps = 0;
            let a = d.deploy(&ctx, &mut |_| {
                steps += 1;
                true
            });
            let a = a.unwrap();
            assert!(a.len() <= max_bs, "{}: {} > {max_bs}", p.name(), a.len());
            assert_eq!(
                steps,
                p.meta().env.t_steps,
                "{}: one snapshot per step",
                p.name()
            );
            for q in &a {
                assert!((0.0..=area_m).contains(&q[0]) && (0.0..=area_m).contains(&q[1]));
                assert!((s.ecsn.alt_m[0]..=s.ecsn.alt_m[1]).contains(&q[2]));
                if p.meta().env.planar {
                    assert_eq!(
                        q[2],
                        hdnf_core::env::planar_alt_m(&s),
                        "{}: one altitude",
                        p.name()
                    );
                }
            }
            let b = d.deploy(&ctx, &mut |_| true).unwrap();
            assert_eq!(a, b, "{}: deterministic", p.name());
        }
    }
}

#[test]
fn a_deployment_can_be_cancelled() {
    let p = hdnf_policy::shipped().unwrap().remove(0);
    let s = generate(&GenSpec {
        area_m: 3000.0,
        tasks: 10,
        max_bs: 15,
        seed: 1,
    });
    let ch = Channel::new(&s);
    let ctx = DeployContext {
        scenario: &s,
        channel: &ch,
        routes: &[],
        energy_reserve: hdnf_core::plan::DEFAULT_ENERGY_RESERVE,
    };
    let mut n = 0;
    let r = LearnedDeployer::new(Arc::clone(&p)).deploy(&ctx, &mut |_| {
        n += 1;
        n < 3
    });
    assert_eq!(r, Err(DeployError::Cancelled));
    assert_eq!(n, 3);
}

#[test]
fn broken_models_are_refused_with_a_reason() {
    let e = Policy::from_bytes("junk", b"not a model").unwrap_err();
    assert!(matches!(e, PolicyError::Load { .. }), "{e}");
    assert!(e.to_string().contains("junk"));
    // A real model with its bytes cut short.
    let (_, bytes) = hdnf_policy::SHIPPED[0];
    let e = Policy::from_bytes("cut", &bytes[..bytes.len() / 2]).unwrap_err();
    assert!(e.to_string().contains("cut"), "{e}");
}

#[test]
fn every_shipped_policy_has_an_untrained_twin_by_name() {
    use hdnf_policy::registry;
    let listed: Vec<String> = registry::names().into_iter().map(|(n, _)| n).collect();
    assert!(listed.iter().all(|n| !n.ends_with("@init")), "{listed:?}");
    let s = generate(&GenSpec {
        area_m: 3000.0,
        tasks: 10,
        max_bs: 15,
        seed: 104,
    });
    let ch = Channel::new(&s);
    let ctx = DeployContext {
        scenario: &s,
        channel: &ch,
        routes: &[],
        energy_reserve: hdnf_core::plan::DEFAULT_ENERGY_RESERVE,
    };
    for (name, _) in hdnf_policy::SHIPPED {
        let twin = format!("{name}@init");
        let d = registry::deployer(&twin).unwrap_or_else(|| panic!("{twin} is a deployer"));
        assert_eq!(d.name(), twin);
        let trained = registry::deployer(name).expect("shipped");
        // Same environment, other weights: the trained actor moves the stations elsewhere.
        let a = d.deploy(&ctx, &mut |_| true).expect("deploys");
        let b = trained.deploy(&ctx, &mut |_| true).expect("deploys");
        assert_ne!(a, b, "{twin} deploys as {name}");
    }
    assert!(registry::deployer("nothing@init").is_none());
}
