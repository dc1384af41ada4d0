//! Numerical building blocks, independent of the physics: the sinc grid in `ln(X − 1)`
//! ([`mesh`]), product integration of the singular kernels ([`kernel`]), special functions
//! ([`special`]: Si, Ci; [`elliptic`]: K, E near `m → 1`), the dense LU ([`linalg`]) and
//! scalar root finding and minimisation ([`roots`]), and independent work on threads with results in
//! order ([`parallel`]); the allocator's thresholds for the front ends ([`allocator`]).

pub mod allocator;
pub mod elliptic;
pub mod kernel;
pub mod linalg;
pub mod mesh;
pub mod parallel;
pub mod roots;
pub mod special;

/// `avx2_dispatch! { fn name(args…) { body } }`: defines `name`, whose `body` runs compiled
/// for AVX2 where the CPU has it, chosen at run time, and in the baseline build elsewhere (the
/// body is inlined into both; what it calls is inlined only if marked so). `target_feature`
/// neither fuses nor reorders operations, so both builds give the same values bit for bit; the
/// tests of each user check it on this machine's path.
macro_rules! avx2_dispatch {
    ($(#[$meta:meta])* $vis:vis fn $name:ident($($arg:ident: $ty:ty),* $(,)?) $body:block) => {
        $(#[$meta])*
        $vis fn $name($($arg: $ty),*) {
            #[inline(always)]
            fn body($($arg: $ty),*) $body
            #[cfg(target_arch = "x86_64")]
            {
                /// `body` compiled for AVX2.
                ///
                /// # Safety
                /// The CPU must support AVX2.
                #[target_feature(enable = "avx2")]
                unsafe fn avx2($($arg: $ty),*) {
                    body($($arg),*)
                }
                if std::is_x86_feature_detected!("avx2") {
                    // SAFETY: the CPU has AVX2 (checked just above)
                    return unsafe { avx2($($arg),*) };
                }
            }
            body($($arg),*)
        }
    };
}
pub(crate) use avx2_dispatch;
