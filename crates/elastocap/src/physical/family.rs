//! The family of contacts of one material, `(S, A) = (s/ℓ, a/ℓ)`: a contact at a size, its
//! load, indentation and stability.

use super::*;

/// Step ratio of the scan grid of [`Family::scan_family`].
pub(super) const SCAN_STEP_RATIO: f64 = 2.0;

/// Reach ratio of the scan grid of the sphere on a layer ([`Family::scan_family`]): the layer's
/// grid is cut at `0.7 reach` decay lengths of its surface (`extent` of
/// [`crate::model::cylinder_layer`]), and both the node count and the Fourier–Bessel rule of the
/// layer's operator shrink with the cut (a 50-point layered `pulloff-sweep`: 0.80–0.85×). At 0.7
/// the scan grid is as accurate as at the full reach (test
/// `the_scan_grid_on_a_layer_is_accurate_to_its_margins`: the sphere's loads within 4.50e-6 of
/// their scale, 4.46e-6 at the full reach); at 0.5 the thinnest layers' (T ≈ 0.02) were off by
/// 1.7e-5 (the cylinder's by 1.8e-4, beyond [`SCAN_MARGIN`]). The cylinder keeps the full
/// reach: its layered values are smooth in `ℓ` only to ~1e-9 (its grid steps with `T`), and
/// from the shorter scan grid's location the pull-off's Newton-finished minimum moved by
/// 1.5e-10 in `ln ℓ` from the one the solver's grid finds, beyond the 2e-11 of
/// `the_scan_grid_location_finds_the_solver_search_minimum` (its layered scan grid is cheap:
/// no Fourier–Bessel rule).
pub(super) const SCAN_REACH_RATIO: f64 = 0.7;

/// A scan-grid value `v` of `g = f − P` decides the sign only where `|v| > SCAN_MARGIN (|f| +
/// |P|)`: 1000 times the largest relative error of the scan grid seen over `S ∈ [1e-6, 1e6]` on
/// the half-space; on a layer its load is within a fifth of it (measured 6.8e-6 of `|f|` plus
/// the Hertz load, `the_scan_grid_on_a_layer_is_accurate_to_its_margins`).
pub(super) const SCAN_MARGIN: f64 = 1e-4;

/// A contact in SI units, with its dimensionless numbers and stability.
///
/// Serialised (the `contact`/`curve` JSON and the Python `Branch`) with the keys `S`, `A`, `F`
/// for the dimensionless numbers.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, schemars::JsonSchema)]
pub struct Contact {
    /// Contact size `ℓ` (m): radius (sphere) or half-width (cylinder).
    pub contact_size: f64,
    /// Estimated absolute error of `ℓ` (m): zero where `ℓ` is given; where the load is given
    /// (a branch of [`crate::physical::contact_at_load`]), `|δf/(df/dℓ)|` plus the root's
    /// location tolerance (it grows without bound towards a turning point, where `df/dℓ → 0`).
    pub contact_size_error: f64,
    /// Indentation depth `δ` (m), positive into the solid; for the cylinder relative to the
    /// reference point of [`Options::reference_length`] or, without it, the library's gauge
    /// (reference at distance `ℓ` in the logarithmic far field).
    pub indentation: f64,
    /// Estimated absolute error of `δ` (m).
    pub indentation_error: f64,
    /// Load `f` (N, or N/m for the cylinder); negative = tensile.
    pub load: f64,
    /// Estimated absolute error of `f`.
    pub load_error: f64,
    /// `S = πγ/(2μℓ)`.
    #[serde(rename = "S")]
    pub tension_number: f64,
    /// `A = (2WR²/(γℓ²))^{1/2}`.
    #[serde(rename = "A")]
    pub adhesion_number: f64,
    /// `F`, the load in units of the Hertz load (`f R/(πμℓ²)` or `3fR/(16μℓ³)`).
    #[serde(rename = "F")]
    pub load_number: f64,
    /// `δ̂`, the indentation in units of `ℓ²/R` (library gauge).
    pub indentation_number: f64,
    /// `df/dℓ` (N/m, or N/m² for the cylinder).
    pub load_slope: f64,
    /// `dδ/dℓ` (dimensionless), in the gauge of [`Self::indentation`] (`None` for the cylinder
    /// without a reference length, whose reference moves with `ℓ`).
    pub indentation_slope: Option<f64>,
    /// Stable under load control: `df/dℓ > 0`.
    pub stable_load_control: bool,
    /// Stable under displacement control: `dδ/dℓ > 0` (`None` as for the slope).
    pub stable_displacement_control: Option<bool>,
    /// The regime ([`regime`]).
    pub regime: Regime,
    /// Unknowns of the discretisation.
    pub unknowns: usize,
}

/// One point of the family: the dimensionless solution at `ℓ` and its physical numbers.
#[derive(Clone, Copy, Debug)]
pub(super) struct Point {
    pub(super) tension: f64,
    pub(super) adhesion: f64,
    pub(super) load_number: f64,
    pub(super) load_number_error: f64,
    pub(super) indentation_number: f64,
    pub(super) indentation_number_error: f64,
    pub(super) unknowns: usize,
    /// The coarse reference's `F` and `δ̂` (the grid of the estimates), where this point was
    /// solved with it (`None`: read from a table or interpolated, or solved without it).
    pub(super) coarse: Option<(f64, f64)>,
}

/// The family of contacts of one indenter and material.
#[derive(Clone, Copy, Debug)]
pub(super) struct Family {
    pub(super) indenter: Indenter,
    pub(super) material: Material,
    pub(super) options: Options,
    /// Where the values come from.
    source: Source,
    /// The factor on the grid's reach ([`SCAN_REACH_RATIO`] for the scan family of the sphere
    /// on a layer, 1 otherwise).
    reach_ratio: f64,
    /// Without a given step, the factor on the model's default step at each `ℓ` (which on a
    /// thin layer depends on `T = t/ℓ`, `cylinder_layer::thin_layer_step`): 1, 4/3 for the
    /// coarse family of the error estimate, [`SCAN_STEP_RATIO`] for the scan family.
    step_ratio: f64,
}

/// Where a family's values come from.
#[derive(Clone, Copy, Debug)]
enum Source {
    /// The solver, at every contact size.
    Solver,
    /// The precomputed universal functions of the half-space ([`crate::universal`]), on the
    /// solver's grid or (`coarse`) on the coarse grid of its error estimate: the half-space at
    /// the default step (no `step` given).
    Table {
        table: crate::universal::Table,
        coarse: bool,
    },
}

impl Source {
    fn of(indenter: Indenter, options: &Options) -> Source {
        match (options.layer, options.step) {
            (None, None) => {
                crate::universal::half_space(indenter).map_or(Source::Solver, |table| {
                    Source::Table {
                        table,
                        coarse: false,
                    }
                })
            }
            _ => Source::Solver,
        }
    }
}

/// A load number with its error bound and whether the liquid asymptote gave it.
#[derive(Clone, Copy, Debug)]
pub(super) struct LoadValue {
    pub(super) load: f64,
    pub(super) bound: f64,
    pub(super) liquid: bool,
}

impl Family {
    pub(super) fn new(
        indenter: Indenter,
        material: &Material,
        options: &Options,
    ) -> Result<Family> {
        options.validate(indenter)?;
        material.check_scales()?;
        let family = Family {
            indenter,
            material: *material,
            options: *options,
            source: Source::of(indenter, options),
            reach_ratio: 1.0,
            step_ratio: 1.0,
        };
        if let Some(layer) = options.layer {
            // S/T = πγ/(2μt) is a constant of the material: so is the layer's grid
            let (lo, hi) = family.size_range();
            if lo >= hi {
                return Err(Error::Unsupported(format!(
                    "a layer of thickness t = {} m: the contact sizes it admits (T = t/l in [0.01, \
                     1e4]) and those of the material (S in [1e-6, 1e6], l in [{}, {}] m) do not \
                     overlap",
                    crate::format::number(layer.thickness),
                    crate::format::number(material.size_range().0),
                    crate::format::number(material.size_range().1)
                )));
            }
            let l = (lo * hi).sqrt();
            Problem::new(
                family.model_at(l),
                material.tension_number(l),
                Condition::Load(0.0),
            )
            .map_err(|e| match e {
                Error::Unsupported(m) => Error::Unsupported(format!(
                    "{m} (t = {} m, gamma/mu = {} m)",
                    crate::format::number(layer.thickness),
                    crate::format::number(material.tension_length())
                )),
                e => e,
            })?;
        }
        Ok(family)
    }

    /// The model at contact size `ℓ` (on a layer its thickness number `T = t/ℓ` varies with `ℓ`).
    pub(super) fn model_at(&self, l: f64) -> Model {
        Model {
            indenter: self.indenter,
            substrate: self
                .options
                .layer
                .map_or(crate::model::Substrate::HalfSpace, |layer| {
                    layer.substrate_at(l)
                }),
        }
    }

    /// The model at `T = 1` (what a given step is compared with: the default step there).
    pub(super) fn model(&self) -> Model {
        self.model_at(self.options.layer.map_or(1.0, |l| l.thickness))
    }

    /// The contact sizes of the family: the material's (`S ∈ [1e-6, 1e6]`), on a layer also
    /// `T = t/ℓ ∈ [0.01, 1e4]`.
    pub(super) fn size_range(&self) -> (f64, f64) {
        let (lo, hi) = self.material.size_range();
        match self.options.layer {
            None => (lo, hi),
            Some(layer) => {
                let (t_lo, t_hi) = crate::model::cylinder_layer::THICKNESS_RANGE;
                (
                    lo.max(layer.thickness / t_hi),
                    hi.min(layer.thickness / t_lo),
                )
            }
        }
    }

    pub(super) fn with_options(&self, options: Options) -> Family {
        Family {
            options,
            source: Source::of(self.indenter, &options),
            ..*self
        }
    }

    /// The same family on the coarse grid of the error estimate: from the table, its coarse
    /// series (the coarse grid of [`crate::solve::solve`]: step × 4/3, shorter tails, the
    /// coarser contact rule); from the solver, step × 4/3.
    pub(super) fn coarse(&self) -> Family {
        match self.source {
            Source::Table { table, .. } => Family {
                source: Source::Table {
                    table,
                    coarse: true,
                },
                ..*self
            },
            // the default step at each ℓ, times 4/3 (the coarse ratio of `SolverOptions`)
            Source::Solver if self.options.step.is_none() => Family {
                step_ratio: self.step_ratio * SolverOptions::default().coarse_ratio,
                ..*self
            },
            // a given step × 4/3
            Source::Solver => self.with_options(Options {
                step: self
                    .options
                    .step
                    .map(|h| h * SolverOptions::default().coarse_ratio),
                ..self.options
            }),
        }
    }

    /// Whether every point of the family is a solve (a layer, or a given step), not a reading
    /// of the precomputed half-space table.
    pub(super) fn solves(&self) -> bool {
        matches!(self.source, Source::Solver)
    }

    /// The tabulated functions at `ℓ` (with `(S, A)`), where the family is tabulated.
    fn tabulated(&self, l: f64) -> Result<Option<(crate::universal::Values, bool, f64, f64)>> {
        match self.source {
            Source::Solver => Ok(None),
            Source::Table { table, coarse } => {
                let (s, a) = self.numbers(l);
                Ok(Some((table.at(s)?, coarse, s, a)))
            }
        }
    }

    /// The number of unknowns of the solver's grid at `S` (what a solve would use).
    pub(super) fn unknowns_at(&self, l: f64, s: f64) -> usize {
        let grid = self.solver_at(l).grid;
        self.model_at(l).grid(s, &grid).len()
    }

    /// The family on the scan grid (step × [`SCAN_STEP_RATIO`]; for the sphere on a layer also
    /// reach × [`SCAN_REACH_RATIO`]), whose values (relative error ~1e-7 at the default step on
    /// the half-space, about 4× cheaper; on a layer the load within ~1e-5 and the indentation
    /// within ~2e-4 of their scales) only decide signs and brackets of scans and locate minima
    /// that the solver's grid finishes; `None` with a step coarser than the default, and for a
    /// tabulated family (whose values cost less than any scan grid's).
    pub(super) fn scan_family(&self) -> Option<Family> {
        if matches!(self.source, Source::Table { .. }) {
            return None;
        }
        let reach_ratio = if self.options.layer.is_some() && self.indenter == Indenter::Sphere {
            SCAN_REACH_RATIO
        } else {
            1.0
        };
        match self.options.step {
            // the default step at each ℓ, doubled; none for a family coarser than the default
            // (the coarse family of the estimate)
            None => (self.step_ratio <= 1.0).then_some(Family {
                step_ratio: self.step_ratio * SCAN_STEP_RATIO,
                reach_ratio,
                ..*self
            }),
            Some(step) => (step <= self.model().default_step()).then(|| Family {
                reach_ratio,
                ..self.with_options(Options {
                    step: Some(SCAN_STEP_RATIO * step),
                    ..self.options
                })
            }),
        }
    }

    /// The solver's options of this family at contact size `ℓ`: its step (the given one, or the
    /// model's default at `T = t/ℓ` times the family's ratio) and its reach
    /// ([`SCAN_REACH_RATIO`]).
    fn solver_at(&self, l: f64) -> SolverOptions {
        let mut options = match self.options.step {
            Some(step) => SolverOptions::with_step(step),
            None => SolverOptions::with_step(self.model_at(l).default_step() * self.step_ratio),
        };
        options.grid.reach *= self.reach_ratio;
        options
    }

    /// `l` if the family solves it, else [`Error::InvalidParameter`] named [`CONTACT_SIZE`].
    pub(super) fn check_size(&self, l: f64) -> Result<f64> {
        let (lo, hi) = self.size_range();
        if l.is_finite() && l >= lo * (1.0 - 1e-12) && l <= hi * (1.0 + 1e-12) {
            Ok(l)
        } else {
            Err(Error::InvalidParameter {
                name: CONTACT_SIZE,
                value: l,
                range: if self.options.layer.is_some() {
                    format!(
                        "finite and in [{}, {}] (S = pi gamma/(2 mu l) in [1e-6, 1e6] and the \
                         thickness number t/l in [0.01, 1e4], the solver's range)",
                        crate::format::number(lo),
                        crate::format::number(hi)
                    )
                } else {
                    format!(
                        "finite and in [{}, {}] (S = pi gamma/(2 mu l) in [1e-6, 1e6], the \
                         solver's range)",
                        crate::format::number(lo),
                        crate::format::number(hi)
                    )
                },
            })
        }
    }

    pub(super) fn numbers(&self, l: f64) -> (f64, f64) {
        let s = self
            .material
            .tension_number(l)
            .clamp(TENSION_RANGE.0, TENSION_RANGE.1);
        (s, self.material.adhesion_number(l))
    }

    /// `F(ℓ)` from one factorisation (fine grid), or the liquid asymptote beyond `S = 1e6` when
    /// `liquid` is allowed.
    pub(super) fn load_value(&self, l: f64, liquid: bool) -> Result<LoadValue> {
        let s_raw = self.material.tension_number(l);
        if liquid && s_raw > TENSION_RANGE.1 && self.options.layer.is_none() {
            let a = self.material.adhesion_number(l);
            let (fp, fh, b) = liquid_load(self.indenter, s_raw);
            return Ok(LoadValue {
                load: fp + a * fh,
                bound: b * (1.0 + a),
                liquid: true,
            });
        }
        self.check_size(l)?;
        if let Some((v, coarse, _, a)) = self.tabulated(l)? {
            return Ok(LoadValue {
                load: if coarse { v.coarse_load(a) } else { v.load(a) },
                bound: v.load_bound(a),
                liquid: false,
            });
        }
        let (s, a) = self.numbers(l);
        let grid = self.solver_at(l).grid;
        let r = Response::recent(self.model_at(l), s, &grid)?;
        let (load, roundoff) = (r.load(a), r.roundoff(a));
        Ok(LoadValue {
            load,
            bound: roundoff,
            liquid: false,
        })
    }

    /// Physical load `f(ℓ)`.
    pub(super) fn load(&self, l: f64, liquid: bool) -> Result<f64> {
        Ok(self.load_value(l, liquid)?.load * self.material.load_scale(self.indenter, l))
    }

    /// The point at `ℓ` from the table, where the family is tabulated; it counts its unknowns
    /// only when asked (0 otherwise). `ℓ` is assumed checked.
    fn tabulated_point(&self, l: f64, count: bool) -> Result<Option<Point>> {
        let Some((v, coarse, s, a)) = self.tabulated(l)? else {
            return Ok(None);
        };
        Problem::new(self.model_at(l), s, Condition::Adhesion(a))?;
        // on the coarse series the estimates are those of the fine one's difference (the
        // coarse grid's own estimate would need a third grid; only its values are used)
        let (f, d) = if coarse {
            (v.coarse_load(a), v.coarse_indentation(a))
        } else {
            (v.load(a), v.indentation(a))
        };
        Ok(Some(Point {
            tension: s,
            adhesion: a,
            load_number: f,
            load_number_error: v.load_error(a),
            indentation_number: d,
            indentation_number_error: v.indentation_error(a),
            unknowns: if count { self.unknowns_at(l, s) } else { 0 },
            coarse: None,
        }))
    }

    /// The full solution at `ℓ` (fine grid, with its coarse-grid error estimate).
    pub(super) fn point(&self, l: f64) -> Result<Point> {
        self.check_size(l)?;
        if let Some(p) = self.tabulated_point(l, true)? {
            return Ok(p);
        }
        let (s, a) = self.numbers(l);
        let opts = self.solver_at(l);
        let sol = crate::solve::solve_recent(
            &Problem::new(self.model_at(l), s, Condition::Adhesion(a))?,
            &opts,
        )?;
        let centre = sol.evaluate(0.0)?;
        let err = sol.evaluate_error(&centre);
        Ok(Point {
            tension: s,
            adhesion: a,
            load_number: sol.load,
            load_number_error: sol.error_estimate,
            indentation_number: sol.indentation(),
            indentation_number_error: err.height,
            unknowns: sol.unknowns(),
            coarse: sol.coarse_reference().map(|c| (c.load, c.indentation())),
        })
    }

    /// Whether the indentation is referenced to a fixed point (so that `dδ/dℓ` is physical).
    pub(super) fn fixed_reference(&self) -> bool {
        self.indenter == Indenter::Sphere
            || self.options.reference_length.is_some()
            || self.options.layer.is_some()
    }

    /// Physical indentation and its error from a point.
    pub(super) fn indentation(&self, l: f64, p: &Point) -> (f64, f64) {
        let m = &self.material;
        let unit = l * l / m.radius;
        let mut d = p.indentation_number * unit;
        let mut e = p.indentation_number_error * unit;
        if let (Indenter::Cylinder, Some(big_l)) = (self.indenter, self.options.reference_length) {
            let scale = m.load_scale(self.indenter, l) / (2.0 * PI * m.shear_modulus);
            let log = (big_l / l).ln();
            d += p.load_number * scale * log;
            e += p.load_number_error * scale * log.abs();
        }
        (d, e)
    }

    /// With a reference length: `ℓ ≤ L/10`, where the far-field law of `δ_L` holds.
    pub(super) fn check_reference(&self, l: f64) -> Result<()> {
        match self.options.reference_length {
            Some(big_l) if l * REFERENCE_RATIO_MIN > big_l * (1.0 + 1e-12) => {
                Err(Error::InvalidParameter {
                    name: "L (reference length, m)",
                    value: big_l,
                    range: format!(
                        "at least {REFERENCE_RATIO_MIN} times the contact size l = {l:e} m (the \
                         far-field law delta_L = delta + (f/(2 pi mu)) ln(L/l) needs L >> l)"
                    ),
                })
            }
            _ => Ok(()),
        }
    }

    /// `δ(ℓ)` in the fixed gauge.
    pub(super) fn indentation_at(&self, l: f64) -> Result<f64> {
        self.check_reference(l)?;
        Ok(self.load_and_indentation(l)?.1)
    }

    /// `f(ℓ)` (as [`Self::load`] without the liquid asymptote: the same numbers) and `δ(ℓ)`
    /// (as [`Self::indentation_at`], without its reference check) from one factorisation.
    pub(super) fn load_and_indentation(&self, l: f64) -> Result<(f64, f64)> {
        // the value only: the fine solution of `point` (the same numbers) without its coarse
        // error estimate
        self.check_size(l)?;
        if let Some(p) = self.tabulated_point(l, false)? {
            let load = p.load_number * self.material.load_scale(self.indenter, l);
            return Ok((load, self.indentation(l, &p).0));
        }
        let (s, a) = self.numbers(l);
        Problem::new(self.model_at(l), s, Condition::Adhesion(a))?;
        let opts = self.solver_at(l);
        let sol = crate::solve::solve_fine_at_adhesion(self.model_at(l), s, a, &opts)?;
        let p = Point {
            tension: s,
            adhesion: a,
            load_number: sol.load,
            load_number_error: 0.0,
            indentation_number: sol.indentation(),
            indentation_number_error: 0.0,
            unknowns: sol.unknowns(),
            coarse: None,
        };
        let load = sol.load * self.material.load_scale(self.indenter, l);
        Ok((load, self.indentation(l, &p).0))
    }

    /// The contact at `ℓ`, with slopes from central differences in `ln ℓ`.
    pub(super) fn contact(&self, l: f64) -> Result<Contact> {
        self.contact_with(l, true)
    }

    /// The contact at `ℓ`; with `slopes` the slopes from central differences in `ln ℓ`
    /// (otherwise zero, for the caller to fill in).
    pub(super) fn contact_with(&self, l: f64, slopes: bool) -> Result<Contact> {
        self.check_reference(l)?;
        let p = self.point(l)?;
        let (lo, hi) = self.size_range();
        let eta: f64 = 1e-4;
        // one-sided at the ends of the range
        let (l_minus, l_plus) = (
            (l * (-eta).exp()).max(lo),
            (l * eta.exp()).min(hi * (1.0 - 1e-15)),
        );
        let dl = l_plus - l_minus;
        // the load and the indentation of each neighbour from one factorisation
        let fixed = self.fixed_reference();
        let (load_slope, indentation_slope) = if slopes {
            let (f_plus, d_plus) = self.load_and_indentation(l_plus)?;
            let (f_minus, d_minus) = self.load_and_indentation(l_minus)?;
            if fixed {
                self.check_reference(l_plus)?;
                self.check_reference(l_minus)?;
            }
            (
                (f_plus - f_minus) / dl,
                fixed.then(|| (d_plus - d_minus) / dl),
            )
        } else {
            (0.0, fixed.then_some(0.0))
        };
        Ok(Contact {
            load_slope,
            indentation_slope,
            stable_load_control: load_slope > 0.0,
            stable_displacement_control: indentation_slope.map(|d| d > 0.0),
            ..self.contact_of(l, &p)
        })
    }

    /// The contact at `ℓ` of the point `p` (its numbers and their estimates), with zero slopes
    /// (for the caller to fill in). `ℓ` is assumed checked.
    pub(super) fn contact_of(&self, l: f64, p: &Point) -> Contact {
        let (load_slope, indentation_slope) = (0.0, self.fixed_reference().then_some(0.0));
        let scale = self.material.load_scale(self.indenter, l);
        let (indentation, indentation_error) = self.indentation(l, p);
        Contact {
            contact_size: l,
            contact_size_error: 0.0,
            indentation,
            indentation_error,
            load: p.load_number * scale,
            load_error: p.load_number_error * scale,
            tension_number: p.tension,
            adhesion_number: p.adhesion,
            load_number: p.load_number,
            indentation_number: p.indentation_number,
            load_slope,
            indentation_slope,
            stable_load_control: load_slope > 0.0,
            stable_displacement_control: indentation_slope.map(|d| d > 0.0),
            regime: regime(p.tension, p.adhesion),
            unknowns: p.unknowns,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::layer::Base;

    /// Without a given step a layered family takes the model's default step at each `ℓ` (on a
    /// thin compressible bonded layer, `T = t/ℓ < 0.02`, it depends on `T`), its coarse family
    /// 4/3 of it and its scan family twice it; neither the coarse nor the scan family has a scan
    /// family of its own (a step coarser than the default, as with a given step).
    #[test]
    fn families_take_the_default_step_at_each_size() {
        let material = Material::new(1e-3, 1e3, 0.03, 1e-3).unwrap();
        let options = Options {
            layer: Some(crate::physical::Layer {
                thickness: 2e-6,
                base: Base::Bonded,
                poisson: 0.3,
            }),
            ..Options::default()
        };
        let family = Family::new(Indenter::Cylinder, &material, &options).unwrap();
        let (coarse, scan) = (family.coarse(), family.scan_family().unwrap());
        let mut steps = Vec::new();
        for l in [1e-4, 1.4e-4, 2e-4] {
            let h = family.model_at(l).default_step();
            steps.push(h);
            assert_eq!(family.solver_at(l).grid.step, h);
            assert_eq!(coarse.solver_at(l).grid.step, h * (4.0 / 3.0));
            assert_eq!(scan.solver_at(l).grid.step, h * SCAN_STEP_RATIO);
        }
        // T = 0.02, 0.014, 0.01: the step falls with T below 0.02
        assert!(
            steps[0] == 0.3 && steps[1] < 0.3 && steps[1] > 0.25 && steps[2] == 0.25,
            "{steps:?}"
        );
        assert!(coarse.scan_family().is_none() && scan.scan_family().is_none());
    }

    /// The scan family's values on layers (step × [`SCAN_STEP_RATIO`], the sphere's reach ×
    /// [`SCAN_REACH_RATIO`]) against the solver's, on films from 1 µm to 1 cm (R = 1 mm,
    /// γ = 30 mN/m, W = 1 mJ/m², μ = 1 kPa and 100 kPa), both geometries, bonded (ν = 0.5, 0.3)
    /// and sliding, at 9 contact sizes across each family's range (T = t/ℓ from 0.02 to 5000):
    /// the load within `2e-5 (|f| + f_H)` (`f_H` the Hertz load at `ℓ`; measured 6.8e-6, a
    /// cylinder at T ≈ 0.5; the sphere 4.5e-6), a fifth of [`SCAN_MARGIN`], and the indentation
    /// within `3e-4 (|δ| + ℓ²/R)` (measured 1.6e-4, the cylinder on the thickest layers,
    /// T ≈ 5000): the scan grid only brackets and locates. Fails with the cylinder's reach × 0.5
    /// (1.8e-4).
    #[test]
    fn the_scan_grid_on_a_layer_is_accurate_to_its_margins() {
        let mut worst = [(0.0f64, String::new()), (0.0f64, String::new())];
        let mut checked = 0;
        for mu in [1e3, 1e5] {
            let material = Material::new(1e-3, mu, 0.03, 1e-3).unwrap();
            for thickness in [1e-6, 1e-5, 1e-4, 1e-3, 1e-2] {
                for (base, poisson) in [
                    (Base::Bonded, 0.5),
                    (Base::Bonded, 0.3),
                    (Base::Sliding, 0.3),
                ] {
                    for indenter in [Indenter::Cylinder, Indenter::Sphere] {
                        let options = Options {
                            layer: Some(Layer {
                                thickness,
                                base,
                                poisson,
                            }),
                            ..Options::default()
                        };
                        let Ok(family) = Family::new(indenter, &material, &options) else {
                            continue;
                        };
                        let scan = family.scan_family().expect("a layer has a scan grid");
                        let (lo, hi) = family.size_range();
                        for k in 0..9 {
                            let l = lo * (hi / lo).powf((k as f64 + 0.5) / 9.0);
                            // beyond the node limit at this S and T the solver refuses
                            let Ok((f, d)) = family.load_and_indentation(l) else {
                                continue;
                            };
                            let (fs, ds) = scan.load_and_indentation(l).unwrap();
                            let errors = [
                                (fs - f).abs() / (f.abs() + material.load_scale(indenter, l)),
                                (ds - d).abs() / (d.abs() + l * l / material.radius),
                            ];
                            checked += 1;
                            for (w, e) in worst.iter_mut().zip(errors) {
                                if e > w.0 {
                                    *w = (
                                        e,
                                        format!(
                                            "{} mu {mu} t {thickness} {base:?} nu {poisson} \
                                             l {l:e} (S {:e}, T {:e})",
                                            indenter.name(),
                                            family.numbers(l).0,
                                            thickness / l
                                        ),
                                    );
                                }
                            }
                        }
                    }
                }
            }
        }
        eprintln!(
            "scan grid on layers: {checked} contacts, worst relative error of f {:.2e} ({}), \
             of the indentation {:.2e} ({})",
            worst[0].0, worst[0].1, worst[1].0, worst[1].1
        );
        assert!(checked > 300, "{checked}");
        assert!(worst[0].0 <= 0.2 * SCAN_MARGIN, "{worst:?}");
        assert!(worst[1].0 <= 3e-4, "{worst:?}");
    }
}
