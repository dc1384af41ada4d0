//! Discretisation of the half line `X > 1` outside the contact.
//!
//! The solution is smooth in the logarithmic gap variable `τ = ln(X − 1)`: the logarithmic
//! singularity of `u'` at the edge and the algebraic far field both become exponentials in τ, and
//! the boundary layer of width `~S` is only a shift, `τ ≈ ln S`. The solution `u(X)` is analytic
//! in the plane cut along `X ≤ 1`, i.e. in the strip `|Im τ| < π`.
//!
//! We place a uniform sinc grid `t_k = k h` in a computational variable `t` and map it by the
//! entire function
//!
//! $$ \tau = \varphi(t) = t + \beta\, e^{t-b} - \beta\, e^{a-t}, $$
//!
//! which is the identity on the physical window `[a, b] = [\min(\ln S,0) - c,\ \max(\ln S,0) + c]`
//! (up to `β e^{-c}`) and stretches the two tails double-exponentially, so that the density
//! decays like `exp(−e^{|t|})` there and the grid truncation costs only a few nodes.

/// Parameters of the grid: step, window margin, tail stretch and tail reach.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GridOptions {
    /// Sinc step `h` in the computational variable (the resolution: error ~ exp(−c/h)).
    pub step: f64,
    /// Margin `c` added on both sides of the window `[min(ln S,0), max(ln S,0)]` in τ.
    pub margin: f64,
    /// Tail stretch `β` of the double-exponential map.
    pub stretch: f64,
    /// How far beyond the window (in τ) the tails reach.
    pub reach: f64,
}

impl Default for GridOptions {
    fn default() -> Self {
        GridOptions {
            step: 0.3,
            margin: 5.0,
            stretch: 0.5,
            reach: 45.0,
        }
    }
}

/// The map `τ = φ(t) = t + β e^{t−b} − β e^{a−t}` from the computational to the gap variable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LogMap {
    /// Left end `a` of the window in τ.
    pub a: f64,
    /// Right end `b` of the window in τ.
    pub b: f64,
    /// Stretch `β`.
    pub beta: f64,
}

impl LogMap {
    /// `φ(t)`.
    pub fn tau(&self, t: f64) -> f64 {
        t + self.beta * ((t - self.b).exp() - (self.a - t).exp())
    }
    /// `φ'(t) = 1 + β e^{t−b} + β e^{a−t} ≥ 1`.
    pub fn dtau(&self, t: f64) -> f64 {
        1.0 + self.beta * ((t - self.b).exp() + (self.a - t).exp())
    }
    /// The inverse `t = φ⁻¹(τ)`, by safeguarded Newton iteration (φ is increasing, φ' ≥ 1).
    pub fn t_of_tau(&self, tau: f64) -> f64 {
        // Bracket: φ(t) − t has the sign of t − (a+b)/2 and |φ(t) − t| grows, so the root lies
        // between τ and the window end on the same side.
        let (mut lo, mut hi) = if tau > self.tau(self.b) {
            (self.b, tau)
        } else if tau < self.tau(self.a) {
            (tau, self.a)
        } else {
            (self.a, self.b)
        };
        let mut t = tau.clamp(lo, hi);
        for _ in 0..200 {
            let f = self.tau(t) - tau;
            if f == 0.0 {
                return t;
            }
            if f > 0.0 {
                hi = t;
            } else {
                lo = t;
            }
            let mut next = t - f / self.dtau(t);
            if !(next > lo && next < hi) {
                next = 0.5 * (lo + hi);
            }
            if (next - t).abs() <= 1e-15 * (1.0 + t.abs()) {
                return next;
            }
            t = next;
        }
        t
    }
}

/// A sinc grid on `X > 1`: nodes `t_k = k h`, `τ_k = φ(t_k)`, `X_k = 1 + e^{τ_k}`.
#[derive(Clone, Debug)]
pub struct Grid {
    /// Sinc step `h`.
    pub step: f64,
    /// Index of the first node: `t_k = (first + k) h`.
    pub first: i64,
    /// The map.
    pub map: LogMap,
    /// Computational nodes `t_k`.
    pub t: Vec<f64>,
    /// Gap variable `τ_k = ln(X_k − 1)`.
    pub tau: Vec<f64>,
    /// `φ'(t_k)`.
    pub dtau: Vec<f64>,
    /// Gap `X_k − 1 = e^{τ_k}`.
    pub gap: Vec<f64>,
}

impl Grid {
    /// The grid for surface tension number `tension` (S).
    pub fn new(tension: f64, options: &GridOptions) -> Grid {
        let ln_s = tension.ln();
        let a = ln_s.min(0.0) - options.margin;
        let b = ln_s.max(0.0) + options.margin;
        let map = LogMap {
            a,
            b,
            beta: options.stretch,
        };
        let h = options.step;
        let extra = (1.0 + options.reach / options.stretch).ln();
        let first = ((a - extra) / h).floor() as i64;
        let last = ((b + extra) / h).ceil() as i64;
        let t: Vec<f64> = (first..=last).map(|k| k as f64 * h).collect();
        let tau: Vec<f64> = t.iter().map(|&t| map.tau(t)).collect();
        let dtau = t.iter().map(|&t| map.dtau(t)).collect();
        let gap = tau.iter().map(|&tau| tau.exp()).collect();
        Grid {
            step: h,
            first,
            map,
            t,
            tau,
            dtau,
            gap,
        }
    }

    /// Number of nodes (unknowns).
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// Whether the grid has no nodes (never, for a valid grid).
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// Jacobian `dX/dt = e^{φ(t)} φ'(t)` at any `t`.
    pub fn map_jacobian(&self, t: f64) -> f64 {
        self.map.tau(t).exp() * self.map.dtau(t)
    }

    /// Jacobian `dX/dt = e^{τ_k} φ'(t_k)` at node k.
    pub fn jacobian(&self, k: usize) -> f64 {
        self.gap[k] * self.dtau[k]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_map_round_trips() {
        let g = Grid::new(1e-3, &GridOptions::default());
        for tau in [-80.0, -20.0, -6.9, 0.0, 3.0, 12.0, 60.0] {
            let t = g.map.t_of_tau(tau);
            assert!(
                (g.map.tau(t) - tau).abs() < 1e-12 * (1.0 + tau.abs()),
                "{tau}"
            );
        }
    }

    #[test]
    fn window_and_tails_cover_the_layers() {
        let o = GridOptions::default();
        for s in [1e-6, 1.0, 1e6] {
            let g = Grid::new(s, &o);
            assert!(g.tau[0] < s.ln().min(0.0) - o.reach);
            assert!(*g.tau.last().unwrap() > s.ln().max(0.0) + o.reach);
        }
    }
}
