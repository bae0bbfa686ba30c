//! The update rules of TD3 (Fujimoto et al. 2018) as MATD3 uses them (paper eqs. 34–36), and
//! of MADDPG for the baseline, on plain numbers and flat parameter slices.
//!
//! ```
//! use hdnf_train::td3::{Td3Config, smoothed_action, td3_target, soft_update};
//! let cfg = Td3Config::default();
//! // Target-policy smoothing: the noise is clipped to ±c, the action to [-1, 1].
//! assert_eq!(smoothed_action(0.9, 0.8, &cfg), 1.0);
//! assert_eq!(smoothed_action(0.0, -0.8, &cfg), -cfg.noise_clip);
//! // The target takes the smaller twin and stops at a terminal transition.
//! assert_eq!(td3_target(1.0, false, 0.99, 5.0, 3.0), 1.0 + 0.99 * 3.0);
//! assert_eq!(td3_target(1.0, true, 0.99, 5.0, 3.0), 1.0);
//! let mut target = vec![0.0f32, 1.0];
//! soft_update(&mut target, &[1.0, 1.0], 0.005);
//! assert_eq!(target, vec![0.005, 1.0]);
//! ```

/// Settings of the TD3 update (Table I where it gives them).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Td3Config {
    /// Discount γ (Table I: 0.99).
    pub gamma: f64,
    /// Soft-update rate τ (Table I: 0.005).
    pub tau: f64,
    /// Policy (actor and target) update period d (Table I: 2).
    pub policy_delay: u64,
    /// Standard deviation of the target-policy smoothing noise (TD3's 0.2; Table I's σ = 0.2
    /// is the exploration noise, the same value).
    pub target_noise: f64,
    /// The smoothing noise is clipped to `±noise_clip` (TD3's 0.5).
    pub noise_clip: f64,
    /// Actions are clipped to `[-action_limit, action_limit]`.
    pub action_limit: f64,
}

impl Default for Td3Config {
    fn default() -> Self {
        Td3Config {
            gamma: 0.99,
            tau: 0.005,
            policy_delay: 2,
            target_noise: 0.2,
            noise_clip: 0.5,
            action_limit: 1.0,
        }
    }
}

/// One component of the smoothed target action `clip(μ'(s') + clip(ε, −c, c), −a, a)`, with
/// `ε` already drawn from `N(0, target_noise²)`.
pub fn smoothed_action(mu_next: f64, eps: f64, cfg: &Td3Config) -> f64 {
    (mu_next + eps.clamp(-cfg.noise_clip, cfg.noise_clip))
        .clamp(-cfg.action_limit, cfg.action_limit)
}

/// The TD3 target `y = r + γ·(1 − done)·min(Q1'(s', ã'), Q2'(s', ã'))`.
pub fn td3_target(reward: f64, done: bool, gamma: f64, q1_next: f64, q2_next: f64) -> f64 {
    reward
        + if done {
            0.0
        } else {
            gamma * q1_next.min(q2_next)
        }
}

/// The MADDPG (DDPG) target with its single critic and no smoothing:
/// `y = r + γ·(1 − done)·Q'(s', μ'(s'))`.
pub fn ddpg_target(reward: f64, done: bool, gamma: f64, q_next: f64) -> f64 {
    reward + if done { 0.0 } else { gamma * q_next }
}

/// Whether the actor and the target networks are updated at critic step `step` (1, 2, …):
/// every `d`-th step (TD3's delayed update; `d = 1` for MADDPG).
pub fn policy_update_due(step: u64, policy_delay: u64) -> bool {
    step.is_multiple_of(policy_delay.max(1))
}

/// The importance-weighted critic loss of eq. 36: `Σ w_j (y_j − Q(s_j, a_j))² / Σ w_j`, and the
/// TD errors `y_j − Q(s_j, a_j)` that become the new priorities.
pub fn weighted_critic_loss(targets: &[f64], q: &[f64], weights: &[f64]) -> (f64, Vec<f64>) {
    let td: Vec<f64> = targets.iter().zip(q).map(|(y, q)| y - q).collect();
    let wsum: f64 = weights.iter().sum();
    let loss =
        td.iter().zip(weights).map(|(d, w)| w * d * d).sum::<f64>() / wsum.max(f64::MIN_POSITIVE);
    (loss, td)
}

/// The soft update `θ' ← τ·θ + (1 − τ)·θ'`, in place on the target's parameters.
pub fn soft_update(target: &mut [f32], online: &[f32], tau: f64) {
    let tau = tau as f32;
    for (t, &o) in target.iter_mut().zip(online) {
        *t += tau * (o - *t);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The target uses the smaller of the twin critics, whichever it is.
    #[test]
    fn target_takes_the_minimum_of_the_twins() {
        for (q1, q2) in [(2.0, 7.0), (7.0, 2.0), (-3.0, -1.0), (4.0, 4.0)] {
            let y = td3_target(0.5, false, 0.9, q1, q2);
            assert_eq!(y, 0.5 + 0.9 * f64::min(q1, q2));
            assert!(y <= ddpg_target(0.5, false, 0.9, f64::max(q1, q2)));
        }
    }

    /// The smoothing noise never moves the target action by more than the clip, and the action
    /// stays in range.
    #[test]
    fn smoothing_noise_is_clipped() {
        let cfg = Td3Config::default();
        for i in -40..=40 {
            let eps = i as f64 * 0.1;
            for mu in [-1.0, -0.3, 0.0, 0.45, 1.0] {
                let a = smoothed_action(mu, eps, &cfg);
                assert!(a.abs() <= cfg.action_limit);
                let unclipped_action = (mu + eps.clamp(-0.5, 0.5)).abs() <= 1.0;
                if unclipped_action {
                    assert!((a - mu).abs() <= cfg.noise_clip + 1e-12);
                }
            }
        }
    }

    /// The soft update moves every target parameter by exactly τ of its gap to the online one.
    #[test]
    fn soft_update_moves_targets_by_tau() {
        let online: Vec<f32> = (0..64).map(|i| (i as f32 * 0.37).sin() * 3.0).collect();
        let before: Vec<f32> = (0..64).map(|i| (i as f32 * 0.11).cos()).collect();
        for tau in [0.005, 0.1, 1.0, 0.0] {
            let mut target = before.clone();
            soft_update(&mut target, &online, tau);
            for ((t, b), o) in target.iter().zip(&before).zip(&online) {
                let want = b + tau as f32 * (o - b);
                assert!((t - want).abs() <= 1e-6, "τ = {tau}: {t} vs {want}");
            }
        }
    }

    #[test]
    fn delayed_policy_updates() {
        let due: Vec<u64> = (1..=8).filter(|&s| policy_update_due(s, 2)).collect();
        assert_eq!(due, vec![2, 4, 6, 8]);
        assert!((1..=5).all(|s| policy_update_due(s, 1)));
    }

    #[test]
    fn weighted_loss_and_td_errors() {
        let (loss, td) =
            weighted_critic_loss(&[1.0, 2.0, 3.0], &[0.0, 2.0, 5.0], &[1.0, 0.5, 0.25]);
        assert_eq!(td, vec![1.0, 0.0, -2.0]);
        assert!((loss - (1.0 + 0.0 + 0.25 * 4.0) / 1.75).abs() < 1e-12);
    }
}
