//! The C allocator's thresholds, for the front ends (the CLI, the Python module, the
//! benchmarks): [`tune`].
//!
//! A solve allocates a dozen dense `n × n` temporaries of 0.05–1 MB (the kernel, the slope
//! product and its scaled operands, the LU factors) and frees them when it returns. With
//! glibc's defaults a block of that size is either mapped and unmapped by the kernel
//! (`M_MMAP_THRESHOLD`, 128 KiB before its dynamic adjustment), or taken from the heap whose top
//! is returned to the kernel once more than `M_TRIM_THRESHOLD` is free, so that every solve
//! faults its pages in again and the kernel zeroes them: measured on the half-space sphere at
//! S = 1e-6 (a solve and its error estimate, 300 in a row), 3.1–3.4 ms per solve of wall time
//! of which 0.4–0.8 ms system time, against 2.2–2.5 ms and none with the thresholds of
//! [`tune`]. The library never changes them itself (they belong to the host process); the
//! `elastocap` binary, the Python module and the benchmarks call [`tune`] once at start.

/// Blocks below this size come from the heap (not mapped one by one).
pub const MMAP_THRESHOLD: usize = 32 << 20;

/// Free memory at the top of the heap is kept up to this size (not returned to the kernel).
pub const TRIM_THRESHOLD: usize = 64 << 20;

/// Sets glibc's `M_MMAP_THRESHOLD` to [`MMAP_THRESHOLD`] and `M_TRIM_THRESHOLD` to
/// [`TRIM_THRESHOLD`] (the process then keeps up to 64 MiB of freed memory for reuse instead of
/// returning it to the kernel after every solve); returns whether both were set. Elsewhere
/// than on Linux with glibc it does nothing and returns `false`. It changes no result: only
/// where the allocator takes memory from.
pub fn tune() -> bool {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    {
        // SAFETY: mallopt only sets two of the allocator's parameters; it is safe to call at
        // any time (glibc takes its own lock) and the values are within its documented ranges.
        unsafe {
            libc::mallopt(libc::M_MMAP_THRESHOLD, MMAP_THRESHOLD as libc::c_int) == 1
                && libc::mallopt(libc::M_TRIM_THRESHOLD, TRIM_THRESHOLD as libc::c_int) == 1
        }
    }
    #[cfg(not(all(target_os = "linux", target_env = "gnu")))]
    {
        false
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn tune_sets_the_thresholds_on_glibc() {
        // glibc accepts both values (mallopt returns 1); elsewhere nothing is set
        assert_eq!(
            super::tune(),
            cfg!(all(target_os = "linux", target_env = "gnu"))
        );
    }
}
