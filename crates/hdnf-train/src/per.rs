//! Prioritised experience replay (PER) on a sum-tree.
//!
//! ```
//! use hdnf_train::per::{PerConfig, PrioritizedReplay};
//! use rand::SeedableRng;
//! let mut buf = PrioritizedReplay::new(PerConfig { capacity: 8, ..PerConfig::default() });
//! for i in 0..5 {
//!     buf.push(i);
//! }
//! let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0);
//! let batch = buf.sample(4, 0, &mut rng);
//! assert_eq!(batch.len(), 4);
//! // Every item entered with the same (maximal) priority, so every weight is 1.
//! assert!(batch.iter().all(|s| (s.weight - 1.0).abs() < 1e-12));
//! buf.update_priorities(&[batch[0].index], &[3.0]);
//! ```

use rand::Rng;

/// A binary tree whose leaves are priorities and whose inner nodes are the sums of their
/// children: `O(log n)` update and prefix-sum search.
#[derive(Debug, Clone)]
pub struct SumTree {
    capacity: usize,
    /// `tree[1]` is the root; leaf `i` is `tree[capacity + i]`.
    tree: Vec<f64>,
    /// The same tree with `min` instead of `+`, for the largest importance weight.
    min_tree: Vec<f64>,
}

impl SumTree {
    /// A tree of `capacity` leaves (rounded up to a power of two), all 0.
    pub fn new(capacity: usize) -> SumTree {
        let capacity = capacity.max(1).next_power_of_two();
        SumTree {
            capacity,
            tree: vec![0.0; 2 * capacity],
            min_tree: vec![f64::INFINITY; 2 * capacity],
        }
    }

    /// Sets leaf `i` to `p` (≥ 0).
    pub fn set(&mut self, i: usize, p: f64) {
        let mut k = self.capacity + i;
        self.tree[k] = p;
        self.min_tree[k] = p;
        while k > 1 {
            k /= 2;
            self.tree[k] = self.tree[2 * k] + self.tree[2 * k + 1];
            self.min_tree[k] = self.min_tree[2 * k].min(self.min_tree[2 * k + 1]);
        }
    }

    /// Leaf `i`.
    pub fn get(&self, i: usize) -> f64 {
        self.tree[self.capacity + i]
    }

    /// The sum of all leaves.
    pub fn total(&self) -> f64 {
        self.tree[1]
    }

    /// The smallest leaf that was ever set (`INFINITY` when none was).
    pub fn min(&self) -> f64 {
        self.min_tree[1]
    }

    /// The leaf `i` with `Σ_{j<i} p_j ≤ mass < Σ_{j≤i} p_j` (clamped into the set leaves).
    pub fn find(&self, mass: f64) -> usize {
        let mut mass = mass.max(0.0);
        let mut k = 1;
        while k < self.capacity {
            let left = self.tree[2 * k];
            if mass < left || self.tree[2 * k + 1] <= 0.0 {
                k *= 2;
            } else {
                mass -= left;
                k = 2 * k + 1;
            }
        }
        k - self.capacity
    }
}

/// Settings of the replay buffer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PerConfig {
    /// Most transitions kept; the oldest is replaced first (Table I: 10⁶).
    pub capacity: usize,
    /// Priority exponent α (0: uniform replay).
    pub alpha: f64,
    /// β at step 0; it grows linearly to 1.
    pub beta0: f64,
    /// Steps over which β reaches 1.
    pub beta_steps: u64,
    /// Added to |δ| so that no transition gets priority 0.
    pub eps: f64,
    /// |δ| is capped at this before it becomes a priority (∞: Schaul et al.'s `|δ| + ε`).
    /// With a Huber loss of threshold δ_H, an error beyond δ_H gives no larger gradient, so a
    /// cap of δ_H stops a few huge errors from taking over the sampling.
    pub priority_cap: f64,
}

impl Default for PerConfig {
    /// α = 0.6 and β₀ = 0.4, the values of Schaul et al. (the paper gives none).
    fn default() -> Self {
        PerConfig {
            capacity: 1_000_000,
            alpha: 0.6,
            beta0: 0.4,
            beta_steps: 100_000,
            eps: 1e-6,
            priority_cap: f64::INFINITY,
        }
    }
}

/// One sampled transition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sampled {
    /// Its slot, for [`PrioritizedReplay::update_priorities`].
    pub index: usize,
    /// Its importance-sampling weight, in (0, 1].
    pub weight: f64,
}

/// A replay buffer that samples transitions in proportion to `p^α`.
#[derive(Debug, Clone)]
pub struct PrioritizedReplay<T> {
    cfg: PerConfig,
    tree: SumTree,
    items: Vec<T>,
    next: usize,
    /// The largest raw priority seen (new transitions enter with it).
    max_priority: f64,
}

impl<T> PrioritizedReplay<T> {
    /// An empty buffer.
    pub fn new(cfg: PerConfig) -> PrioritizedReplay<T> {
        let cap = cfg.capacity.max(1);
        PrioritizedReplay {
            cfg: PerConfig {
                capacity: cap,
                ..cfg
            },
            tree: SumTree::new(cap),
            items: Vec::new(),
            next: 0,
            max_priority: 1.0,
        }
    }

    /// Transitions stored.
    pub fn len(&self) -> usize {
        self.items.len()
    }

    /// True when empty.
    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    /// The transition in slot `i`.
    pub fn get(&self, i: usize) -> Option<&T> {
        self.items.get(i)
    }

    /// β at training step `step`.
    pub fn beta(&self, step: u64) -> f64 {
        let f = if self.cfg.beta_steps == 0 {
            1.0
        } else {
            (step as f64 / self.cfg.beta_steps as f64).min(1.0)
        };
        self.cfg.beta0 + (1.0 - self.cfg.beta0) * f
    }

    /// The sampling probability of slot `i`.
    pub fn probability(&self, i: usize) -> f64 {
        self.tree.get(i) / self.tree.total()
    }

    /// Stores a transition with the largest priority seen so far, replacing the oldest when full.
    pub fn push(&mut self, item: T) -> usize {
        let i = self.next;
        if self.items.len() < self.cfg.capacity {
            self.items.push(item);
        } else {
            self.items[i] = item;
        }
        self.tree.set(i, self.max_priority.powf(self.cfg.alpha));
        self.next = (self.next + 1) % self.cfg.capacity;
        i
    }

    /// Samples `batch` transitions: one from each of `batch` equal slices of the priority mass
    /// (stratified), each with its importance weight `(N·P(i))^−β`, divided by the largest
    /// possible one so that weights are at most 1.
    pub fn sample(&self, batch: usize, step: u64, rng: &mut impl Rng) -> Vec<Sampled> {
        let n = self.items.len();
        if n == 0 || batch == 0 {
            return Vec::new();
        }
        let total = self.tree.total();
        let beta = self.beta(step);
        let max_w = (n as f64 * self.tree.min() / total).powf(-beta);
        let seg = total / batch as f64;
        (0..batch)
            .map(|k| {
                let mass = seg * (k as f64 + rng.random::<f64>());
                let index = self.tree.find(mass).min(n - 1);
                let p = self.tree.get(index) / total;
                Sampled {
                    index,
                    weight: (n as f64 * p).powf(-beta) / max_w,
                }
            })
            .collect()
    }

    /// Everything the buffer holds, for a checkpoint: the items, each slot's tree leaf
    /// (`p^α`), the next slot to write and the largest priority seen.
    pub fn parts(&self) -> (&[T], Vec<f64>, usize, f64) {
        let leaves = (0..self.items.len()).map(|i| self.tree.get(i)).collect();
        (&self.items, leaves, self.next, self.max_priority)
    }

    /// A buffer restored from [`PrioritizedReplay::parts`].
    pub fn from_parts(
        cfg: PerConfig,
        items: Vec<T>,
        leaves: &[f64],
        next: usize,
        max_priority: f64,
    ) -> PrioritizedReplay<T> {
        let mut r = PrioritizedReplay::new(cfg);
        for (i, &l) in leaves.iter().enumerate().take(items.len()) {
            r.tree.set(i, l);
        }
        r.items = items;
        r.next = next % r.cfg.capacity;
        r.max_priority = max_priority;
        r
    }

    /// Sets the priorities of sampled slots from their TD errors: `p = min(|δ|, cap) + ε`.
    pub fn update_priorities(&mut self, indices: &[usize], td_errors: &[f64]) {
        for (&i, &d) in indices.iter().zip(td_errors) {
            if i >= self.items.len() || !d.is_finite() {
                continue;
            }
            let p = d.abs().min(self.cfg.priority_cap) + self.cfg.eps;
            self.max_priority = self.max_priority.max(p);
            self.tree.set(i, p.powf(self.cfg.alpha));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    fn filled(alpha: f64, priorities: &[f64]) -> PrioritizedReplay<usize> {
        let mut b = PrioritizedReplay::new(PerConfig {
            capacity: priorities.len(),
            alpha,
            beta0: 0.4,
            beta_steps: 1000,
            eps: 0.0,
            priority_cap: f64::INFINITY,
        });
        for i in 0..priorities.len() {
            b.push(i);
        }
        let idx: Vec<usize> = (0..priorities.len()).collect();
        b.update_priorities(&idx, priorities);
        b
    }

    /// With a cap, an error beyond it gets the cap's priority, and so does the next insertion
    /// (the largest priority so far).
    #[test]
    fn priorities_are_capped() {
        let mut b = PrioritizedReplay::new(PerConfig {
            capacity: 4,
            alpha: 1.0,
            beta0: 0.4,
            beta_steps: 10,
            eps: 0.0,
            priority_cap: 1.0,
        });
        for i in 0..3 {
            b.push(i);
        }
        b.update_priorities(&[0, 1, 2], &[-50.0, 0.25, 1.0]);
        b.push(3);
        let p: Vec<f64> = (0..4).map(|i| b.probability(i)).collect();
        assert_eq!(p, [1.0 / 3.25, 0.25 / 3.25, 1.0 / 3.25, 1.0 / 3.25]);
    }

    /// Sampling frequencies match `p^α / Σ p^α`: a χ² goodness-of-fit test.
    #[test]
    fn sampling_frequencies_match_priorities_chi_squared() {
        let priorities = [0.5, 1.0, 2.0, 3.0, 4.0, 6.0, 8.0, 10.0];
        for alpha in [0.6, 1.0, 0.0] {
            let b = filled(alpha, &priorities);
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
            let mut counts = [0usize; 8];
            let draws = 200_000;
            for _ in 0..draws / 32 {
                for s in b.sample(32, 0, &mut rng) {
                    counts[s.index] += 1;
                }
            }
            let n: usize = counts.iter().sum();
            let z: f64 = priorities.iter().map(|p: &f64| p.powf(alpha)).sum();
            let chi2: f64 = priorities
                .iter()
                .zip(counts)
                .map(|(p, c)| {
                    let e = n as f64 * p.powf(alpha) / z;
                    (c as f64 - e).powi(2) / e
                })
                .sum();
            // χ²(7 degrees of freedom) exceeds 24.32 with probability 0.001. Stratified
            // sampling only lowers the statistic.
            assert!(
                chi2 < 24.32,
                "α = {alpha}: χ² = {chi2:.2}, counts {counts:?}"
            );
        }
    }

    /// The importance weights are `(N·P(i))^−β / max_j (N·P(j))^−β`, β annealed linearly to 1.
    #[test]
    fn importance_weights_match_their_formula() {
        let priorities = [1.0, 2.0, 4.0, 8.0];
        let b = filled(0.6, &priorities);
        let z: f64 = priorities.iter().map(|p: &f64| p.powf(0.6)).sum();
        let n = priorities.len() as f64;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
        for step in [0u64, 250, 500, 1000, 5000] {
            let beta = 0.4 + 0.6 * (step as f64 / 1000.0).min(1.0);
            assert!((b.beta(step) - beta).abs() < 1e-15);
            let max_w = (n * 1.0f64.powf(0.6) / z).powf(-beta);
            for s in b.sample(64, step, &mut rng) {
                let p = priorities[s.index].powf(0.6) / z;
                let want = (n * p).powf(-beta) / max_w;
                assert!(
                    (s.weight - want).abs() < 1e-12,
                    "step {step}, slot {}: {} vs {want}",
                    s.index,
                    s.weight
                );
                assert!(s.weight <= 1.0 + 1e-12);
            }
        }
        assert_eq!(b.beta(10_000), 1.0);
    }

    /// New transitions enter with the largest priority seen, and replace the oldest when full.
    #[test]
    fn max_priority_insertion_and_ring_order() {
        let mut b = filled(1.0, &[1.0, 5.0, 2.0]);
        assert_eq!(b.push(99), 0); // the oldest slot
        assert_eq!(b.get(0), Some(&99));
        assert!((b.tree.get(0) - 5.0).abs() < 1e-12);
        assert!((b.probability(0) - 5.0 / 12.0).abs() < 1e-12);
    }

    #[test]
    fn sum_tree_find_and_total() {
        let mut t = SumTree::new(5);
        for (i, p) in [1.0, 0.0, 2.0, 3.0, 4.0].into_iter().enumerate() {
            t.set(i, p);
        }
        assert_eq!(t.total(), 10.0);
        assert_eq!(t.min(), 0.0);
        assert_eq!(t.find(0.0), 0);
        assert_eq!(t.find(0.999), 0);
        assert_eq!(t.find(1.0), 2); // leaf 1 has no mass
        assert_eq!(t.find(2.999), 2);
        assert_eq!(t.find(3.0), 3);
        assert_eq!(t.find(9.999), 4);
        assert_eq!(t.find(50.0), 4);
    }
}
