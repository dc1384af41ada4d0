//! What the benchmarks share.

use criterion::Criterion;

/// The allocator's thresholds of the `elastocap` binary and the Python module
/// (`elastocap::numerics::allocator::tune`), unless `ELASTOCAP_UNTUNED_ALLOCATOR` is set (to
/// measure with glibc's defaults, as a library user who does not call it runs). The first
/// function of every benchmark group list.
pub fn allocator(_: &mut Criterion) {
    if std::env::var_os("ELASTOCAP_UNTUNED_ALLOCATOR").is_none() {
        elastocap::numerics::allocator::tune();
    }
}
