//! The run-time choice between a kernel compiled for AVX2 and the same kernel compiled for
//! baseline x86-64: the one place that calls a function built with `#[target_feature]`, and so
//! the crate's only `unsafe`.
//!
//! A kernel is an `#[inline(always)]` body, wrapped twice: as it is, and in a function compiled
//! with `#[target_feature(enable = "avx2")]`. Neither build enables FMA, and Rust never contracts
//! a multiply and an add, so both do the same IEEE operations in the same order and give the same
//! bits (each kernel's unit test compares them; `.ci/run` runs the golden runs under both).

/// `$avx2` (a call of a function compiled with `#[target_feature(enable = "avx2")]` and nothing
/// else) where the kernels built for AVX2 run (`avx2()`), else `$baseline`: the one place that
/// calls such a function.
macro_rules! avx2_or_baseline {
    ($avx2:expr, $baseline:expr) => {{
        #[cfg(target_arch = "x86_64")]
        let out = if $crate::dispatch::avx2() {
            // SAFETY: the CPU has AVX2 (detected at run time by `avx2()`), the only feature the
            // called function is compiled with.
            #[allow(unsafe_code)]
            let out = unsafe { $avx2 };
            out
        } else {
            $baseline
        };
        #[cfg(not(target_arch = "x86_64"))]
        let out = $baseline;
        out
    }};
}
pub(crate) use avx2_or_baseline;

/// Whether the kernels compiled for AVX2 run: the CPU has it, and `SEQASUB_BASELINE_KERNELS` is
/// not set (which runs the baseline x86-64 builds instead, to check that they give the same bits:
/// `.ci/run` runs the golden runs so). Read once.
#[cfg(target_arch = "x86_64")]
pub(crate) fn avx2() -> bool {
    static AVX2: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *AVX2.get_or_init(|| {
        std::arch::is_x86_feature_detected!("avx2") && std::env::var_os("SEQASUB_BASELINE_KERNELS").is_none()
    })
}

/// For the tests that compare a kernel's AVX2 build with its baseline build: whether the CPU has
/// AVX2, saying so loudly when it has not (the test then has nothing to compare).
#[cfg(all(test, target_arch = "x86_64"))]
pub(crate) fn avx2_to_compare() -> bool {
    let has = std::arch::is_x86_feature_detected!("avx2");
    if !has {
        eprintln!("no AVX2 on this CPU: nothing to compare");
    }
    has
}
