//! The statistics of the report, each one function with its definition in its doc comment:
//! the Wilson interval of a success rate ([`wilson`]), the exact McNemar test of paired
//! successes ([`mcnemar_exact`]), and for paired metric differences the percentile bootstrap
//! interval of the mean ([`bootstrap_mean_interval`], seeded, so deterministic) and the
//! Wilcoxon signed-rank test ([`wilcoxon_signed_rank`]).

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// z for a two-sided 95 % interval.
pub const Z95: f64 = 1.959_963_984_540_054;

/// The Wilson score interval of k successes in n trials (95 %): `(centre ± half-width)` with
/// centre (p̂ + z²/2n)/(1 + z²/n) and half-width z·√(p̂(1−p̂)/n + z²/4n²)/(1 + z²/n). `(0, 1)`
/// for n = 0.
pub fn wilson(k: u64, n: u64) -> (f64, f64) {
    if n == 0 {
        return (0.0, 1.0);
    }
    let (k, n) = (k as f64, n as f64);
    let p = k / n;
    let z2 = Z95 * Z95;
    let d = 1.0 + z2 / n;
    let c = (p + z2 / (2.0 * n)) / d;
    let h = Z95 * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt() / d;
    ((c - h).max(0.0), (c + h).min(1.0))
}

/// The exact two-sided McNemar p-value for `b` and `c` discordant pairs: the binomial test of
/// b against Binomial(b + c, ½), p = min(1, 2·P[X ≤ min(b, c)]). 1 when there are none.
pub fn mcnemar_exact(b: u64, c: u64) -> f64 {
    let n = b + c;
    if n == 0 {
        return 1.0;
    }
    let k = b.min(c);
    // Σ_{i≤k} C(n, i) / 2ⁿ in logs (n can be a few hundred).
    let ln_half_n = -(n as f64) * std::f64::consts::LN_2;
    let mut ln_c = 0.0; // ln C(n, 0)
    let mut sum = 0.0;
    for i in 0..=k {
        if i > 0 {
            ln_c += ((n - i + 1) as f64).ln() - (i as f64).ln();
        }
        sum += (ln_c + ln_half_n).exp();
    }
    (2.0 * sum).min(1.0)
}

/// Resamples [`bootstrap_mean_interval`] draws.
pub const BOOTSTRAP_RESAMPLES: usize = 10_000;

/// The seed of every bootstrap in the report: one fixed stream (ChaCha8, which gives the same
/// numbers on every platform), so the same `trials.csv` always gives the same intervals.
pub const BOOTSTRAP_SEED: u64 = 0x6f62_6a72_6274_7374;

/// The percentile bootstrap 95 % interval of the mean of `x` (Efron & Tibshirani 1993, §13.3):
/// draw `resamples` samples of `x.len()` values with replacement (ChaCha8 seeded with `seed`),
/// take each one's mean, and return the 2.5 % and 97.5 % quantiles of those means (linear
/// interpolation between order statistics, Hyndman–Fan type 7). For paired trials `x` holds
/// the per-pair differences. `None` if `x` is empty or `resamples` is 0.
pub fn bootstrap_mean_interval(x: &[f64], seed: u64, resamples: usize) -> Option<(f64, f64)> {
    if x.is_empty() || resamples == 0 {
        return None;
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let n = x.len();
    let mut means: Vec<f64> = (0..resamples)
        .map(|_| (0..n).map(|_| x[rng.random_range(0..n)]).sum::<f64>() / n as f64)
        .collect();
    means.sort_by(f64::total_cmp);
    Some((quantile(&means, 0.025), quantile(&means, 0.975)))
}

/// The q-quantile of sorted values, type 7 (R's and NumPy's default): position (n − 1)·q,
/// linear between its neighbours.
fn quantile(sorted: &[f64], q: f64) -> f64 {
    let h = (sorted.len() - 1) as f64 * q;
    let (lo, hi) = (h.floor() as usize, h.ceil() as usize);
    sorted[lo] + (h - lo as f64) * (sorted[hi] - sorted[lo])
}

/// The two-sided Wilcoxon signed-rank test of paired differences `d` (Wilcoxon 1945) against
/// a distribution symmetric about 0. Zero differences are dropped (Wilcoxon's own treatment;
/// SciPy's `zero_method="wilcox"`); the rest are ranked by |d| with tied values given their mean
/// rank, and W⁺ is the sum of the positive differences' ranks.
/// - Without ties and with at most [`WILCOXON_EXACT_MAX`] differences, p is exact: the
///   distribution of W⁺ over all 2ⁿ sign assignments, counted by dynamic programming, and
///   p = min(1, 2·min(P[W⁺ ≤ w], P[W⁺ ≥ w])).
/// - Otherwise p uses the normal approximation with the tie correction: mean n(n+1)/4,
///   variance n(n+1)(2n+1)/24 − Σ(t³ − t)/48 over groups of t tied values, no continuity
///   correction (SciPy's default).
///
/// Returns `(n, W⁺, p)`; p = 1 when no difference is left.
pub fn wilcoxon_signed_rank(d: &[f64]) -> (usize, f64, f64) {
    let mut v: Vec<f64> = d.iter().copied().filter(|x| *x != 0.0).collect();
    let n = v.len();
    if n == 0 {
        return (0, 0.0, 1.0);
    }
    v.sort_by(|a, b| a.abs().total_cmp(&b.abs()));
    let mut w_plus = 0.0;
    let mut ties = false;
    let mut tie_term = 0.0;
    let mut i = 0;
    while i < n {
        let mut j = i;
        while j + 1 < n && v[j + 1].abs() == v[i].abs() {
            j += 1;
        }
        let t = (j - i + 1) as f64;
        if j > i {
            ties = true;
            tie_term += t * t * t - t;
        }
        let rank = (i + j) as f64 / 2.0 + 1.0;
        w_plus += v[i..=j].iter().filter(|x| **x > 0.0).count() as f64 * rank;
        i = j + 1;
    }
    let p = if !ties && n <= WILCOXON_EXACT_MAX {
        // counts[s] = number of subsets of {1..n} with rank sum s.
        let max = n * (n + 1) / 2;
        let mut counts = vec![0.0f64; max + 1];
        counts[0] = 1.0;
        for r in 1..=n {
            for s in (r..=max).rev() {
                counts[s] += counts[s - r];
            }
        }
        let total = 2f64.powi(n as i32);
        let w = w_plus as usize;
        let below: f64 = counts[..=w].iter().sum::<f64>() / total;
        let above: f64 = counts[w..].iter().sum::<f64>() / total;
        (2.0 * below.min(above)).min(1.0)
    } else {
        let nf = n as f64;
        let mean = nf * (nf + 1.0) / 4.0;
        let var = nf * (nf + 1.0) * (2.0 * nf + 1.0) / 24.0 - tie_term / 48.0;
        if var <= 0.0 {
            1.0
        } else {
            let z = (w_plus - mean) / var.sqrt();
            erfc(z.abs() / std::f64::consts::SQRT_2).min(1.0)
        }
    };
    (n, w_plus, p)
}

/// The largest number of non-zero, untied differences for which [`wilcoxon_signed_rank`]
/// computes the exact p (the counts stay exact integers in f64 up to 2⁵³ subsets).
pub const WILCOXON_EXACT_MAX: usize = 50;

/// The complementary error function, erfc(x) = 1 − erf(x), with fractional error below
/// 1.2·10⁻⁷ everywhere (the Chebyshev fit of Press et al., *Numerical Recipes*, 2nd ed., §6.2,
/// `erfcc`). Enough for a p-value reported to three decimals.
pub fn erfc(x: f64) -> f64 {
    let z = x.abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    let ans = t
        * (-z * z - 1.265_512_23
            + t * (1.000_023_68
                + t * (0.374_091_96
                    + t * (0.096_784_18
                        + t * (-0.186_288_06
                            + t * (0.278_868_07
                                + t * (-1.135_203_98
                                    + t * (1.488_515_87
                                        + t * (-0.822_152_23 + t * 0.170_872_77)))))))))
            .exp();
    if x >= 0.0 { ans } else { 2.0 - ans }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wilson_matches_the_computed_table() {
        // The n = 20 rows of the harness research report's computed table (3 decimals).
        for (k, lo, hi) in [
            (0, 0.000, 0.161),
            (4, 0.081, 0.416),
            (10, 0.299, 0.701),
            (14, 0.481, 0.855),
            (16, 0.584, 0.919),
            (18, 0.699, 0.972),
            (20, 0.839, 1.000),
        ] {
            let (a, b) = wilson(k, 20);
            assert!(
                (a - lo).abs() < 5e-4 && (b - hi).abs() < 5e-4,
                "{k}: {a} {b}"
            );
        }
        assert_eq!(wilson(0, 0), (0.0, 1.0));
    }

    #[test]
    fn mcnemar_exact_on_hand_computed_cases() {
        // b = 0, c = 5: 2 · (1/32) = 0.0625.
        assert!((mcnemar_exact(0, 5) - 0.0625).abs() < 1e-12);
        // b = 1, c = 6: 2 · (1 + 7)/128 = 0.125.
        assert!((mcnemar_exact(6, 1) - 0.125).abs() < 1e-12);
        // Balanced: 1.
        assert_eq!(mcnemar_exact(3, 3), 1.0);
        assert_eq!(mcnemar_exact(0, 0), 1.0);
        // Large n stays finite: b = 0, c = 200 → 2^-199.
        let p = mcnemar_exact(0, 200);
        assert!(p > 0.0 && (p.log2() + 199.0).abs() < 1e-9, "{p}");
    }

    #[test]
    fn wilcoxon_exact_on_hand_computed_cases() {
        // Five positive differences: W⁺ = 15 is the largest of 32 equally likely sums, so
        // p = 2/32.
        let (n, w, p) = wilcoxon_signed_rank(&[1.0, 2.0, 3.0, 4.0, 5.0]);
        assert_eq!((n, w), (5, 15.0));
        assert!((p - 0.0625).abs() < 1e-15, "{p}");
        // Signs flipped: the same p, W⁺ = 0.
        let (_, w, p2) = wilcoxon_signed_rank(&[-1.0, -2.0, -3.0, -4.0, -5.0]);
        assert_eq!((w, p2), (0.0, p));
        // Zeros are dropped.
        assert_eq!(
            wilcoxon_signed_rank(&[0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 0.0]).2,
            p
        );
        assert_eq!(wilcoxon_signed_rank(&[0.0, 0.0]), (0, 0.0, 1.0));
        // Symmetric signs: p = 1.
        assert_eq!(wilcoxon_signed_rank(&[1.0, -2.0, -3.0, 4.0]).2, 1.0);
    }

    /// The exact p against brute force over every sign assignment.
    #[test]
    fn wilcoxon_exact_matches_enumeration() {
        let d = [0.3, -1.1, 2.5, 0.7, -0.2, 1.9, 3.3, -0.05, 1.4, 0.9, 2.2];
        let (n, w, p) = wilcoxon_signed_rank(&d);
        let mut mags: Vec<f64> = d.iter().map(|x: &f64| x.abs()).collect();
        mags.sort_by(f64::total_cmp);
        let (mut le, mut ge) = (0u32, 0u32);
        for mask in 0u32..(1 << n) {
            let s: f64 = (0..n)
                .filter(|i| mask >> i & 1 == 1)
                .map(|i| (i + 1) as f64)
                .sum();
            le += (s <= w) as u32;
            ge += (s >= w) as u32;
        }
        let want = (2.0 * le.min(ge) as f64 / (1u32 << n) as f64).min(1.0);
        assert!((p - want).abs() < 1e-15, "{p} vs {want}");
        assert!(p < 0.1, "mostly positive differences: {p}");
    }

    #[test]
    fn wilcoxon_normal_approximation_with_ties() {
        // n = 8 with two tied pairs: W⁺ = 1.5 + 3.5 + 5 + 6 + 7 + 8 = 31 of mean 18 and
        // variance 8·9·17/24 − 2·6/48 = 50.75: z = 13/√50.75 = 1.824842, p = 0.068025.
        let d = [1.0, -1.0, 2.0, -2.0, 3.0, 4.0, 5.0, 6.0];
        let (n, w, p) = wilcoxon_signed_rank(&d);
        assert_eq!((n, w), (8, 31.0));
        let z: f64 = 13.0 / 50.75f64.sqrt();
        assert!((z - 1.824_842).abs() < 1e-6);
        assert!((p - 0.068_025).abs() < 1e-5, "{p}");
    }

    #[test]
    fn erfc_on_tabulated_values() {
        // Abramowitz & Stegun Table 7.1: erf(0.5) = 0.5204998778, erf(1) = 0.8427007929,
        // erf(2) = 0.9953222650.
        for (x, erf) in [
            (0.5, 0.520_499_877_8),
            (1.0, 0.842_700_792_9),
            (2.0, 0.995_322_265),
        ] {
            let got = erfc(x);
            assert!(((1.0 - got) - erf).abs() < 2e-7, "{x}: {got}");
            assert!(((1.0 + erf) - erfc(-x)).abs() < 2e-7);
        }
        assert!((erfc(0.0) - 1.0).abs() < 2e-7);
    }

    #[test]
    fn bootstrap_is_deterministic_and_degenerate_on_a_constant() {
        let x = [0.1, 0.4, -0.2, 0.3, 0.0, 0.25];
        let a = bootstrap_mean_interval(&x, 7, 2_000).unwrap();
        assert_eq!(a, bootstrap_mean_interval(&x, 7, 2_000).unwrap());
        assert_ne!(a, bootstrap_mean_interval(&x, 8, 2_000).unwrap());
        let mean = x.iter().sum::<f64>() / x.len() as f64;
        assert!(a.0 < mean && mean < a.1, "{a:?} around {mean}");
        let c = bootstrap_mean_interval(&[0.5; 9], 1, 500).unwrap();
        assert!(
            (c.0 - 0.5).abs() < 1e-15 && (c.1 - 0.5).abs() < 1e-15,
            "{c:?}"
        );
        assert_eq!(bootstrap_mean_interval(&[], 1, 500), None);
    }

    /// Paired differences drawn around a known mean: the interval covers it in about 95 % of
    /// constructed samples (percentile intervals of n = 20 under-cover slightly; Efron &
    /// Tibshirani 1993, §13.3), and a difference of 3 standard errors excludes 0.
    #[test]
    fn bootstrap_interval_covers_the_true_difference() {
        let truth = 0.03;
        let mut rng = ChaCha8Rng::seed_from_u64(42);
        let datasets = 300;
        let mut covered = 0;
        for k in 0..datasets {
            // Differences: truth + uniform noise of standard deviation 0.02 (half-width √3·σ).
            let x: Vec<f64> = (0..20)
                .map(|_| truth + 0.02 * 3f64.sqrt() * rng.random_range(-1.0..1.0))
                .collect();
            let (lo, hi) = bootstrap_mean_interval(&x, k, 2_000).unwrap();
            covered += (lo <= truth && truth <= hi) as usize;
        }
        let rate = covered as f64 / datasets as f64;
        assert!((0.88..=0.99).contains(&rate), "coverage {rate}");
        // σ/√n = 0.0045; a mean difference of 0.03 is 6.7 standard errors from 0.
        let x: Vec<f64> = (0..20)
            .map(|_| truth + 0.02 * 3f64.sqrt() * rng.random_range(-1.0..1.0))
            .collect();
        let (lo, _) = bootstrap_mean_interval(&x, 0, BOOTSTRAP_RESAMPLES).unwrap();
        assert!(lo > 0.0, "{lo}");
    }
}
