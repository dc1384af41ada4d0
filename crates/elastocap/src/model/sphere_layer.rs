//! The sphere (axisymmetric) on an elastic layer of thickness `T = t/ℓ` on a rigid base
//! (docs/layers.md).
//!
//! The layer's stress is the half-space stress of [`Sphere`] plus the correction `Σ_R`, a dense
//! operator on the surface displacement `H(r)` ([`crate::model::layer_axisymmetric`]: the
//! Fourier–Bessel factorisation of its pair kernel). With the layer's gauge `H(∞) = 0` the
//! displacement outside is `H(r) = ∫_r^∞ (s − r) u'(s) ds`, inside `(r² − 1)/2 + H(1)` (as for
//! [`crate::model::cylinder_layer`]): at the nodes `H_m = Σ_k B[m, k] ρ_k` with
//! `B[m, k] = I_r[m, k](ξ_k − ξ_m)` (sinc indefinite integration from the right), and
//! `H(1) = h Σ_k ξ_k ρ_k`. So
//!
//! $$ \Sigma_R(r_j) = \sum_m C_{jm} H_m + c_j H(1) + d_j, \qquad
//!    F \mathrel{+}= -\tfrac34 \int_0^1 \Sigma_R\, r\,dr , $$
//!
//! the second from the sphere's load `F = (3/4) S u(1⁺) − (3/4)∫_0^1 Σ r dr` (force balance on
//! the indenter, whatever the substrate). The bonded incompressible layer conserves volume,
//! `V = ∫_0^∞ H r dr = 0`, a constraint balanced by a uniform pressure (its kernel acts on
//! `Ĥ − V`, see the module above).
//!
//! The grid is the cylinder's on a layer ([`CylinderOnLayer::grid`]): logarithmic at the edge,
//! uniform (`0.36 T` apart at step 0.3) beyond, cut where the surface has decayed; the decay rate
//! of the deflection is the same (`K₀(λr)` instead of `e^{−λx}`). The discretisation of `Σ_R` on
//! a grid (a table of `J₀` at `n × N` points and its `n × n` weights) is the costly part and is
//! cached for the last few grids (`discretisation`).

use crate::error::{Error, Result};
use crate::kernel::{Abscissa, SincTables};
use crate::mesh::{Grid, GridOptions};
use crate::model::cylinder_layer::CylinderOnLayer;
use crate::model::layer::{Base, LayerResponse};
use crate::model::layer_axisymmetric::{AxisymmetricLayer, Discretisation, NodeWeights};
use crate::problem::{Geometry, LoadFunctional};
use crate::sphere::Sphere;
use std::sync::{Arc, Mutex, OnceLock};

/// The largest number of grid nodes of a sphere on a layer: the operator's table has
/// `~24 n²` entries and its weights cost `~12 n³` multiply-adds.
pub const MAX_SPHERE_LAYER_NODES: usize = 450;

/// The sphere on a layer.
#[derive(Clone, Copy, Debug)]
pub struct SphereOnLayer {
    /// The plane-strain layer of the same thickness and material: its grid and decay rate serve
    /// the sphere.
    plane: CylinderOnLayer,
}

impl SphereOnLayer {
    /// The sphere on a layer of thickness number `T` with Poisson ratio `ν` and `base`.
    pub fn new(thickness: f64, poisson: f64, base: Base) -> Result<SphereOnLayer> {
        Ok(SphereOnLayer {
            plane: CylinderOnLayer::without_kernel_tables(thickness, poisson, base)?,
        })
    }

    /// `T = t/ℓ`.
    pub fn thickness(&self) -> f64 {
        self.plane.thickness
    }

    /// The layer's response.
    pub fn response(&self) -> &'static LayerResponse {
        self.plane.response
    }

    fn layer(&self) -> AxisymmetricLayer {
        AxisymmetricLayer {
            thickness: self.plane.thickness,
            response: self.plane.response,
        }
    }

    fn conserves_volume(&self) -> bool {
        self.plane.response.pole() != 0.0
    }

    /// The discretisation of `Σ_R` on `grid` (cached).
    fn cached(&self, grid: &Grid) -> Arc<Cached> {
        discretisation(self, grid)
    }

    /// `H_m` at the nodes and `H(1)`, with the sums of the magnitudes of their terms.
    fn heights(
        &self,
        grid: &Grid,
        cached: &Cached,
        density: &[f64],
        noise: &[f64],
    ) -> (Vec<f64>, Vec<f64>, f64, f64) {
        let n = grid.len();
        let mut h = vec![0.0; n];
        let mut hm = vec![0.0; n];
        for m in 0..n {
            let row = &cached.heights[m * n..(m + 1) * n];
            let (mut s, mut a) = (0.0, 0.0);
            for ((b, r), e) in row.iter().zip(density).zip(noise) {
                s += b * r;
                a += (b * e).abs();
            }
            h[m] = s;
            hm[m] = a;
        }
        let (mut h1, mut h1m) = (0.0, 0.0);
        for ((xi, r), e) in grid.gap.iter().zip(density).zip(noise) {
            h1 += grid.step * xi * r;
            h1m += (grid.step * xi * e).abs();
        }
        (h, hm, h1, h1m)
    }
}

/// What a grid needs of `Σ_R`, formed once per grid: the discretisation, its node weights, the
/// integration matrix `B` from the density to `H` and the weights of the load's moment.
struct Cached {
    key: Key,
    disc: Discretisation,
    nodes: NodeWeights,
    /// `B[m, k]`, row-major `n × n`.
    heights: Vec<f64>,
    /// `∫_0^1 Σ_R r dr = Σ_m g_m H_m + g_e H(1) + g_0`.
    moment: crate::model::layer_axisymmetric::PointWeights,
}

/// The identity of a layer and a grid (exact bits).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Key {
    thickness: u64,
    poisson: u64,
    base: Base,
    step: u64,
    len: usize,
    first: i64,
    ends: (u64, u64),
}

impl Key {
    fn new(g: &SphereOnLayer, grid: &Grid) -> Key {
        Key {
            thickness: g.plane.thickness.to_bits(),
            poisson: g.plane.response.poisson.to_bits(),
            base: g.plane.response.base,
            step: grid.step.to_bits(),
            len: grid.len(),
            first: grid.first,
            ends: (
                grid.gap.first().copied().unwrap_or(0.0).to_bits(),
                grid.gap.last().copied().unwrap_or(0.0).to_bits(),
            ),
        }
    }
}

/// How many discretisations are kept (a solve and its error estimate use two grids).
const CACHE_SIZE: usize = 6;

/// The discretisation of `Σ_R` of a layer on a grid, from a small cache (the same numbers
/// whether cached or not: every entry is a deterministic function of its key).
fn discretisation(g: &SphereOnLayer, grid: &Grid) -> Arc<Cached> {
    static CACHE: OnceLock<Mutex<Vec<Arc<Cached>>>> = OnceLock::new();
    let key = Key::new(g, grid);
    let cache = CACHE.get_or_init(|| Mutex::new(Vec::new()));
    if let Some(hit) = cache
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .iter()
        .find(|c| c.key == key)
    {
        return hit.clone();
    }
    let disc = g
        .layer()
        .on_grid(grid)
        .expect("the nodes of a grid are positive and finite");
    let nodes = disc.node_weights();
    let moment = disc.moment_weights();
    let n = grid.len();
    let tables = SincTables::new(n);
    let mut heights = vec![0.0; n * n];
    for m in 0..n {
        let xm = grid.gap[m];
        for k in 0..n {
            let ir = grid.step - tables.integral_weight(grid, grid.t[m], Some(m), k);
            heights[m * n + k] = ir * (grid.gap[k] - xm);
        }
    }
    let entry = Arc::new(Cached {
        key,
        disc,
        nodes,
        heights,
        moment,
    });
    let mut c = cache.lock().unwrap_or_else(|e| e.into_inner());
    if !c.iter().any(|e| e.key == key) {
        if c.len() >= CACHE_SIZE {
            c.remove(0);
        }
        c.push(entry.clone());
    }
    entry
}

impl Geometry for SphereOnLayer {
    fn name(&self) -> &'static str {
        "sphere"
    }

    fn equation(&self) -> &'static str {
        "axisymmetric local contact equation on an elastic layer (docs/layers.md)"
    }

    fn load_unit(&self) -> &'static str {
        Sphere.load_unit()
    }

    fn substrate(&self) -> crate::model::Substrate {
        self.plane.substrate()
    }

    /// The plane layer's check of the grid's size, and at most [`MAX_SPHERE_LAYER_NODES`].
    fn validate(&self, tension: f64) -> Result<()> {
        self.plane.validate(tension)?;
        let o = GridOptions {
            step: self.default_step(),
            ..Default::default()
        };
        let n = self.grid(tension, &o).len();
        if n > MAX_SPHERE_LAYER_NODES {
            return Err(Error::Unsupported(format!(
                "S (surface tension number) = {} on a layer of T = {}: S/T = {} makes the \
                 surface decay over {} contact sizes, which needs {} grid nodes for the sphere \
                 (at most {}); the layer is too thin for this surface tension",
                crate::format::exact(tension),
                crate::format::exact(self.thickness()),
                crate::format::number(tension / self.thickness()),
                crate::format::number(1.0 / self.plane.decay_rate(tension)),
                n,
                MAX_SPHERE_LAYER_NODES
            )));
        }
        Ok(())
    }

    /// The plane layer's grid ([`Grid::layered`]) with a linear scale 1.5 times larger: at the
    /// sphere's step 0.2 its nodes are `0.36 T` apart in the uniform part, as the cylinder's at
    /// 0.3.
    fn grid(&self, tension: f64, options: &GridOptions) -> Grid {
        Grid::layered(
            tension,
            self.plane.thickness,
            1.5 * self.plane.linear_scale(),
            self.plane.extent(tension, options),
            options,
        )
    }

    /// 0.2, as the sphere on the half-space.
    fn default_step(&self) -> f64 {
        Sphere.default_step()
    }

    fn curvature_weight(&self, x: f64) -> f64 {
        Sphere.curvature_weight(x)
    }

    /// The half-space's `Σ_c`: the layer's stress of the contact region is in
    /// [`Geometry::density_stress`] and [`Geometry::node_contact_terms`].
    fn contact_stress(&self, at: &Abscissa) -> f64 {
        Sphere.contact_stress(at)
    }

    fn edge_stress(&self, at: &Abscissa) -> f64 {
        Sphere.edge_stress(at)
    }

    fn contact_rule_stresses(&self) -> std::borrow::Cow<'static, [(f64, f64)]> {
        Sphere.contact_rule_stresses()
    }

    /// The half-space weights only: the layer's correction is a dense operator on the density
    /// ([`Geometry::density_stress`]).
    fn kernel_weights(
        &self,
        grid: &Grid,
        tables: &SincTables,
        at: &Abscissa,
        k: usize,
    ) -> (f64, f64) {
        Sphere.kernel_weights(grid, tables, at, k)
    }

    /// `[a, |a|, H, |H|, (H(1), |H(1)|)]`: the transform of the displacement on the rule
    /// ([`Discretisation::transform`]) and the displacement itself (for points beyond the rule's
    /// reach).
    fn density_potentials(
        &self,
        grid: &Grid,
        _tables: &SincTables,
        density: &[f64],
        noise: &[f64],
    ) -> Vec<Vec<f64>> {
        let cached = self.cached(grid);
        let (h, hm, h1, h1m) = self.heights(grid, &cached, density, noise);
        let (a, am) = cached.disc.transform(&h, &hm, h1, h1m);
        vec![a, am, h, hm, vec![h1, h1m]]
    }

    fn density_stress(
        &self,
        grid: &Grid,
        at: &Abscissa,
        potentials: &[Vec<f64>],
        _density: &[f64],
        _noise: &[f64],
    ) -> (f64, f64) {
        let r = at.x();
        let cached = self.cached(grid);
        if let Some(v) = cached
            .disc
            .stress_from_transform(r, &potentials[0], &potentials[1])
        {
            return v;
        }
        // beyond the rule's reach: a rule for this radius (costly, O(n N) Bessel functions)
        let wider = cached.disc.wider(r);
        let (h1, h1m) = (potentials[4][0], potentials[4][1]);
        let (a, am) = wider.transform(&potentials[2], &potentials[3], h1, h1m);
        wider
            .stress_from_transform(r, &a, &am)
            .unwrap_or((f64::NAN, f64::NAN))
    }

    /// The half-space weights plus the layer's: `C B + c (h ξ)ᵀ` on the density.
    fn node_kernel_weights(&self, grid: &Grid, tables: &SincTables, w: &mut [f64], v: &mut [f64]) {
        Sphere.node_kernel_weights(grid, tables, w, v);
        let n = grid.len();
        let cached = self.cached(grid);
        crate::linalg::matmul_add(n, w, &cached.nodes.matrix, &cached.heights);
        for (row, &c) in w.chunks_exact_mut(n).zip(&cached.nodes.edge) {
            for (m, &xi) in row.iter_mut().zip(&grid.gap) {
                *m += c * grid.step * xi;
            }
        }
    }

    /// The half-space's `Σ_c` plus the layer's stress of the contact region (`d_j`), and the load
    /// functional ([`Self::load_functional`]).
    fn node_contact_terms(&self, tension: f64, grid: &Grid) -> (Vec<f64>, LoadFunctional) {
        let (mut contact, mut f) = Sphere.node_contact_terms(tension, grid);
        let cached = self.cached(grid);
        for (c, d) in contact.iter_mut().zip(&cached.nodes.own) {
            *c += d;
        }
        self.add_layer_load(&mut f, grid, &cached);
        (contact, f)
    }

    /// The half-space functional plus `−(3/4)∫_0^1 Σ_R r dr`.
    fn load_functional(&self, tension: f64, grid: &Grid) -> LoadFunctional {
        let mut f = Sphere.load_functional(tension, grid);
        self.add_layer_load(&mut f, grid, &self.cached(grid));
        f
    }

    /// The bonded incompressible layer conserves volume: `V = Σ_m v_m H_m + H(1)/2 − 1/8 = 0`
    /// with the kernel's own quadrature ([`Discretisation::volume_weights`]), in the density.
    fn volume_constraint(&self, grid: &Grid) -> Option<(Vec<f64>, f64)> {
        if !self.conserves_volume() {
            return None;
        }
        let cached = self.cached(grid);
        let (v, half, eighth) = cached.disc.volume_weights();
        let n = grid.len();
        let row: Vec<f64> = (0..n)
            .map(|k| {
                let mut s = half * grid.step * grid.gap[k];
                for (m, vm) in v.iter().enumerate() {
                    s += vm * cached.heights[m * n + k];
                }
                s
            })
            .collect();
        let scale = row.iter().fold(1.0f64, |m, r| m.max(r.abs()));
        Some((row.iter().map(|r| r / scale).collect(), -eighth / scale))
    }

    /// `−(3/4)∫_0^1 Σ₀ r dr = −3/8`.
    fn load_per_pressure(&self) -> f64 {
        -0.375
    }

    fn height_from_slope(&self) -> Option<&'static str> {
        self.plane.height_from_slope()
    }

    /// A layer's surface decays exponentially: no far-field law (NaN).
    fn load_from_far_field(&self, _x: f64, _slope: f64) -> f64 {
        f64::NAN
    }
}

impl SphereOnLayer {
    /// `F += −(3/4)[Σ_m g_m H_m + g_e H(1) + g_0]` in the density.
    fn add_layer_load(&self, f: &mut LoadFunctional, grid: &Grid, cached: &Cached) {
        let n = grid.len();
        let c = -0.75;
        let g = &cached.moment;
        f.contact += c * g.own;
        for (k, wk) in f.weights.iter_mut().enumerate() {
            let mut s = g.edge * grid.step * grid.gap[k];
            for (m, gm) in g.row.iter().enumerate() {
                s += gm * cached.heights[m * n + k];
            }
            *wk += c * s;
        }
    }
}
