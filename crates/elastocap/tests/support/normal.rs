//! A deterministic random generator for the seeded tests (64-bit LCG, top 53 bits, and
//! Box–Muller normals): the same numbers on every machine.

/// The generator state (the seed).
pub struct Normal(pub u64);

#[allow(dead_code)] // each test binary uses what it needs
impl Normal {
    /// Uniform in `(0, 1)`.
    pub fn uniform(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        ((self.0 >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }

    /// Standard normal.
    pub fn sample(&mut self) -> f64 {
        let (a, b) = (self.uniform(), self.uniform());
        (-2.0 * a.ln()).sqrt() * (2.0 * std::f64::consts::PI * b).cos()
    }
}
