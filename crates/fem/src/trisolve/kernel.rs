//! The dense kernels of one supernode, compiled twice: for the baseline x86-64 target and
//! with AVX2 + FMA, chosen at run time (the same bits either way: no fused multiply-adds
//! are formed without being asked for, and the partial sums are fixed in the source).
//!
//! Arithmetic: the right-hand side and all sums are in f64 whatever the precision of the
//! factor (an f32 value is widened when loaded). The solve is memory-bandwidth bound, so
//! f64 arithmetic costs nothing measurable, and the preconditioner applied is then
//! (L̃ L̃ᵀ)⁻¹ for the f32 factor L̃ to f64 round-off — a fixed linear operator, as GMRES
//! assumes — instead of an f32 substitution whose error grows with cond(K) · u₃₂.
//! Dot products use 8 fixed partial sums (vectorisable without reassociation), so the
//! vector width does not change the bits either.

/// An entry of a factor: f32 or f64, widened to f64 for the arithmetic.
pub trait Value: Copy + Send + Sync {
    fn wide(self) -> f64;
}

impl Value for f32 {
    #[inline(always)]
    fn wide(self) -> f64 {
        f64::from(self)
    }
}

impl Value for f64 {
    #[inline(always)]
    fn wide(self) -> f64 {
        self
    }
}

/// Lanes of a dot product's partial sums.
const LANES: usize = 8;

/// z ← [L_ss⁻¹ z_s; z_b − L_b L_ss⁻¹ z_s] for the column-major block `l` of z.len() rows
/// and w columns (z_b is zero on entry: the update of the pattern rows).
#[inline(always)]
fn forward_in<V: Value>(l: &[V], w: usize, z: &mut [f64]) {
    let m = z.len();
    for j in 0..w {
        let col = &l[j * m..(j + 1) * m];
        let zj = z[j] / col[j].wide();
        z[j] = zj;
        for (zi, &lij) in z[j + 1..].iter_mut().zip(&col[j + 1..]) {
            *zi -= lij.wide() * zj;
        }
    }
}

/// z_s ← L_ssᵀ⁻¹ (z_s − L_bᵀ z_b) for the block `l` (see [`forward_in`]): first the
/// off-diagonal rows, column after column in memory order (so that the hardware
/// prefetcher streams the block), then the triangle from its last column up.
#[inline(always)]
fn backward_in<V: Value, const SIMD: bool>(l: &[V], w: usize, z: &mut [f64]) {
    let m = z.len();
    let (zs, zb) = z.split_at_mut(w);
    for (j, zj) in zs.iter_mut().enumerate() {
        *zj -= dot::<V, SIMD>(&l[j * m + w..(j + 1) * m], zb);
    }
    for j in (0..w).rev() {
        let col = &l[j * m..j * m + w];
        let (head, tail) = zs.split_at_mut(j + 1);
        head[j] = (head[j] - dot::<V, SIMD>(&col[j + 1..], tail)) / col[j].wide();
    }
}

/// Σ a_i b_i in [`LANES`] partial sums (a_i into sum i mod 8), then
/// ((s₀ + s₄) + (s₂ + s₆)) + ((s₁ + s₅) + (s₃ + s₇)); `SIMD` computes the same sums
/// with AVX registers (the autovectoriser chose 128-bit ones here).
#[inline(always)]
fn dot<V: Value, const SIMD: bool>(a: &[V], b: &[f64]) -> f64 {
    let (ac, ar) = a.as_chunks::<LANES>();
    let (bc, br) = b.as_chunks::<LANES>();
    let mut acc = [0.0f64; LANES];
    #[cfg(target_arch = "x86_64")]
    if SIMD {
        use std::arch::x86_64::*;
        // SAFETY: SIMD is only set in the functions compiled with AVX2; the loads read
        // 4 f64 of a local array and of a chunk of 8.
        unsafe {
            let (mut lo, mut hi) = (_mm256_setzero_pd(), _mm256_setzero_pd());
            for (x, y) in ac.iter().zip(bc) {
                let xw: [f64; LANES] = std::array::from_fn(|k| x[k].wide());
                let p = y.as_ptr();
                lo = _mm256_add_pd(
                    lo,
                    _mm256_mul_pd(_mm256_loadu_pd(xw.as_ptr()), _mm256_loadu_pd(p)),
                );
                hi = _mm256_add_pd(
                    hi,
                    _mm256_mul_pd(
                        _mm256_loadu_pd(xw.as_ptr().add(4)),
                        _mm256_loadu_pd(p.add(4)),
                    ),
                );
            }
            _mm256_storeu_pd(acc.as_mut_ptr(), lo);
            _mm256_storeu_pd(acc.as_mut_ptr().add(4), hi);
        }
    }
    if !SIMD {
        for (x, y) in ac.iter().zip(bc) {
            for k in 0..LANES {
                acc[k] += x[k].wide() * y[k];
            }
        }
    }
    for (k, (x, y)) in ar.iter().zip(br).enumerate() {
        acc[k] += x.wide() * y;
    }
    let [a0, a1, a2, a3, a4, a5, a6, a7] = acc;
    ((a0 + a4) + (a2 + a6)) + ((a1 + a5) + (a3 + a7))
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn forward_avx2<V: Value>(l: &[V], w: usize, z: &mut [f64]) {
    forward_in(l, w, z)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn backward_avx2<V: Value>(l: &[V], w: usize, z: &mut [f64]) {
    backward_in::<V, true>(l, w, z)
}

pub fn forward<V: Value>(l: &[V], w: usize, z: &mut [f64]) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
        // SAFETY: the CPU has the features the function is compiled for.
        return unsafe { forward_avx2(l, w, z) };
    }
    forward_in(l, w, z)
}

pub fn backward<V: Value>(l: &[V], w: usize, z: &mut [f64]) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
        // SAFETY: the CPU has the features the function is compiled for.
        return unsafe { backward_avx2(l, w, z) };
    }
    backward_in::<V, false>(l, w, z)
}
