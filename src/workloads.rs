//! The benchmark workloads (issue: speed at scale), generated exactly and
//! reproducibly, shared by `cargo bench`, `aeropoly bench` and the tests.
//!
//! * **Chain**: the N-segment torsion chain, K_S = tridiag(−1, 2, −1) with
//!   K_S\[N\]\[N\] = 1 (free tip) and K_A = I. Its roots are
//!   `4 sin²((2k − 1)π/(4N + 2))`, k = 1..N; the lowest is the divergence.
//! * **Dense**: K_S = BᵀB + nI with B, and K_A, random integers in [−9, 9]
//!   from a seeded SplitMix64 generator (Steele, Lea & Flood, OOPSLA 2014).

use crate::domain::{Q, int};
use crate::matrix::Matrix;
use crate::model::Model;

/// `(K_S, K_A)` of the N-segment chain.
///
/// ```
/// let (ks, ka) = aeropoly::workloads::chain(3);
/// assert_eq!(ks.get(2, 2), &aeropoly::domain::int(1));
/// assert_eq!(ka.get(1, 1), &aeropoly::domain::int(1));
/// ```
pub fn chain(n: usize) -> (Matrix<Q>, Matrix<Q>) {
    let mut ks = Matrix::zeros(n, n);
    for i in 0..n {
        ks.set(i, i, int(if i + 1 == n { 1 } else { 2 }));
        if i + 1 < n {
            ks.set(i, i + 1, int(-1));
            ks.set(i + 1, i, int(-1));
        }
    }
    (ks, Matrix::identity(n))
}

/// The exact lowest root of the chain's Δ: `4 sin²(π/(4N + 2))`.
pub fn chain_lowest_root(n: usize) -> f64 {
    let s = (std::f64::consts::PI / (4 * n + 2) as f64).sin();
    4.0 * s * s
}

/// SplitMix64: a tiny, well-mixed, seeded generator.
pub struct SplitMix64(pub u64);

impl SplitMix64 {
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A uniform integer in `[-k, k]`.
    pub fn small(&mut self, k: i64) -> i64 {
        (self.next_u64() % (2 * k as u64 + 1)) as i64 - k
    }
}

/// `(K_S, K_A)` of the dense workload of size `n` with this seed.
pub fn dense(n: usize, seed: u64) -> (Matrix<Q>, Matrix<Q>) {
    let mut rng = SplitMix64(seed);
    let b: Vec<Vec<i64>> = (0..n).map(|_| (0..n).map(|_| rng.small(9)).collect()).collect();
    let mut ks = Matrix::zeros(n, n);
    for i in 0..n {
        for j in 0..n {
            let dot: i64 = (0..n).map(|k| b[k][i] * b[k][j]).sum::<i64>() + if i == j { n as i64 } else { 0 };
            ks.set(i, j, int(dot));
        }
    }
    let mut ka = Matrix::zeros(n, n);
    for i in 0..n {
        for j in 0..n {
            ka.set(i, j, int(rng.small(9)));
        }
    }
    (ks, ka)
}

/// A model from `(K_S, K_A)` with dofs `t1..tn`.
pub fn model(title: &str, parts: &(Matrix<Q>, Matrix<Q>)) -> Model {
    let names: Vec<String> = (1..=parts.0.rows()).map(|i| format!("t{i}")).collect();
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    Model::from_parts(title, &refs, &parts.0, &parts.1)
}

/// `K(q̄) = K_S − q̄ K_A` over ℚ[q̄].
pub fn pencil(parts: &(Matrix<Q>, Matrix<Q>)) -> Matrix<crate::poly::UPoly<Q>> {
    let (ks, ka) = parts;
    let mut k = Matrix::zeros(ks.rows(), ks.cols());
    for i in 0..ks.rows() {
        for j in 0..ks.cols() {
            k.set(
                i,
                j,
                crate::poly::UPoly::new(vec![ks.get(i, j).clone(), -ka.get(i, j).clone()]),
            );
        }
    }
    k
}
