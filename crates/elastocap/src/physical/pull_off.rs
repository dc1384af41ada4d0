//! The pull-off force under load or displacement control (the one pull-off search of the
//! library), and against the elastocapillary number ω.

use super::*;
use crate::numerics::roots::Chebyshev;

/// The pull-off point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PullOff {
    /// The control.
    pub control: Control,
    /// The pull-off force (N, or N/m); negative = tensile.
    pub force: f64,
    /// Estimated absolute error of the force: the difference to the coarse grid's pull-off (one
    /// Newton step from the fine one, or the search repeated: [`pull_off`]), the round-off
    /// floor, the location tolerance and, where used, the bound of the liquid asymptote.
    pub force_error: f64,
    /// The contact size at pull-off (m); 0 when the pull-off is at a vanishing contact.
    pub contact_size: f64,
    /// Estimated absolute error of the contact size (m).
    pub contact_size_error: f64,
    /// Indentation at pull-off (m), in the gauge of [`Contact::indentation`] (`None` where it
    /// was not computed: outside the solver's range).
    pub indentation: Option<f64>,
    /// Estimated absolute error of [`Self::indentation`] (m): the pointwise estimate of `δ` at
    /// the fine grid's pull-off size plus the difference to the coarse grid's `δ` at its own
    /// pull-off size (as for the force).
    pub indentation_error: Option<f64>,
    /// `S` at pull-off.
    pub tension_number: f64,
    /// `A` at pull-off.
    pub adhesion_number: f64,
    /// `F` at pull-off.
    pub load_number: f64,
    /// The elastocapillary number ω.
    pub omega: f64,
    /// The JKR value under load control, [`Material::jkr_pull_off_force`].
    pub jkr_force: f64,
    /// Whether the pull-off lies beyond `S = 1e6`, where the liquid asymptote
    /// ([`liquid_load`]) gives the load.
    pub liquid_asymptote: bool,
}

/// The pull-off force (module docs): under load control the minimum of `f(ℓ)` over the family,
/// under displacement control the load at the minimum of `δ(ℓ)` (the point where `dδ/dℓ = 0`).
///
/// Method: a log-spaced scan in `ln ℓ` (4 per e-fold, on the cheaper scan grid of step × 2,
/// which only brackets; 2 per e-fold where that grid locates the minimum too, below) around
/// the JKR and liquid estimates, extended until the minimum is interior; Brent's minimiser (golden section + parabolic
/// steps) on the bracketing triple; then the root of the five-point derivative
/// `[g(t−2η) − 8g(t−η) + 8g(t+η) − g(t+2η)]/(12η)`, `η = 2·10⁻³`, by Brent's root finder, which
/// locates the minimum to ~1e-11 in `ln ℓ` (the minimiser alone stops at ~1e-8, where `g` is
/// flat to rounding). Where the family has a scan grid (a layer, or a step given), the
/// minimisation and the derivative root run on the scan grid's Chebyshev interpolant over the
/// bracket and one third-order Newton step on the solver's five-point derivatives finishes
/// them (6 solver factorisations: the five and their midpoint, whose residual bounds the
/// five-point derivative's truncation, `FIVE_POINT_TRUNCATION`; that bound and the step's
/// residual bound added to the location tolerance; docs/physical-units.md); the five values
/// (load and indentation of each) are kept, and give the force and the indentation at the
/// minimum by quartic interpolation, the slope
/// `df/d ln ℓ` there, and the coarse grid's optimum below, without solving the minimum or its
/// neighbours again. Otherwise, or where that step is not possible, they run on a
/// local Chebyshev interpolant of the solver's `g` over the scan's bracket (only to locate:
/// the solver's five-point derivative must then bracket the root within `±10⁻⁶`, and one
/// secant step across that bracket gives it), falling back to the solver itself where the
/// interpolant does not resolve `g`. Under displacement control `force_error` also carries
/// `|df/d ln ℓ|` times the location tolerance. On the coarse grid of the error estimate (step ×
/// 4/3) the pull-off is found from the fine grid's `t = ln ℓ` by one Newton step, corrected by
/// the third derivative (the coarse optimum to third order in the step, ~1e-7 or less, the
/// models' remainder bounded and added): where the fine search kept its five values, on the
/// coarse grid's differences to them at the three inner points (`coarse_by_difference`, 3
/// factorisations), otherwise on the coarse grid's five-point derivatives at `t`
/// (`coarse_by_newton`, 5 factorisations). Where that step is not possible (`g'' ≤ 0`, a step above 1e-4, the liquid asymptote) the search
/// is repeated from `t`: the interpolant over `ln ℓ ± 0.2` with its minimisation, derivative
/// root and confirming five-point derivatives (or the derivative root from that point), and
/// where that fails the whole search. `force_error` is the difference of the two grids'
/// forces plus the round-off floor, `contact_size_error` the difference of the sizes plus the
/// location tolerance and the location's sensitivity to rounding (`1.5·16ε|g|/(η g'')`: large
/// where the minimum is flat, near the liquid limit), `indentation_error` the pointwise
/// estimate of `δ` plus the difference of the two grids' `δ` at their own pull-off sizes.
/// Under load control
/// the pull-off of a soft cylinder (large ω) lies at `S ≫ 1e6`: `f` is then given by the liquid
/// asymptote, whose minimum lies at `ln S* ≈ S/(2A) + 1 − c/2` and is `−2(2γW)^{1/2}(1 + 2/S*)`
/// to relative `O(1/S*²)`; the contact size there is reported (it underflows to 0 when `S*` is
/// astronomically large). Displacement control needs the indentation, known only in the
/// solver's range, and for the cylinder a reference length ([`Options::reference_length`]).
pub fn pull_off(
    indenter: Indenter,
    material: &Material,
    control: Control,
    options: &Options,
) -> Result<PullOff> {
    let family = Family::new(indenter, material, options)?;
    if control == Control::Displacement && !family.fixed_reference() {
        return Err(Error::NoSolution(
            "displacement control of the cylinder is undefined without a reference length L: \
             the 2-D indentation grows like (f/(2 pi mu)) ln(L/l) and is defined only relative \
             to a far-field reference point at a fixed distance L (e.g. the layer thickness)"
                .into(),
        ));
    }
    let fine = search(&family, control, None)?;
    // the full solution there before the coarse grid's pull-off: its fine grid is the one just
    // solved for the search's value (`Response::recent`, not solved again); where the search
    // kept its stencil, the values at the minimum from the stencil
    let fine_point = if fine.liquid {
        None
    } else {
        Some(match &fine.stencil {
            Some(stencil) => stencil_point(&family, &fine, stencil)?,
            None => {
                let p = family.point(fine.contact_size)?;
                let (d, e) = family.indentation(fine.contact_size, &p);
                FinePoint {
                    indentation: d,
                    indentation_error: e,
                    tension: p.tension,
                    adhesion: p.adhesion,
                    load_number: p.load_number,
                }
            }
        })
    };
    let coarse_family = family.coarse();
    // the coarse grid's pull-off: one Newton step from the fine one, on the coarse grid's
    // differences to the fine stencil where there is one, otherwise on the coarse grid's
    // five-point derivatives; where that is not possible (the liquid asymptote, a step that is
    // not small), the search repeated from the fine minimum, and where that local search fails
    // the whole search (scan, bracket, minimisation); without it there is no error estimate
    let newton = if fine.liquid || fine.contact_size <= 0.0 {
        None
    } else {
        let by_difference = match (&fine.stencil, &fine_point) {
            (Some(stencil), Some(p)) => coarse_by_difference(
                &coarse_family,
                control,
                stencil,
                (fine.force, p.indentation),
            )
            .ok()
            .flatten(),
            _ => None,
        };
        by_difference.or_else(|| {
            coarse_by_newton(&coarse_family, control, fine.contact_size.ln())
                .ok()
                .flatten()
        })
    };
    let coarse = match newton {
        Some(c) => c,
        None => {
            let hint = (fine.contact_size > 0.0).then(|| fine.contact_size.ln());
            let c = match search(&coarse_family, control, hint) {
                Ok(c) => c,
                Err(_) => search(&coarse_family, control, None).map_err(|e| {
                    Error::Numerical(format!(
                        "the pull-off search on the coarse grid of the error estimate failed \
                         ({e}): the force has no error estimate"
                    ))
                })?,
            };
            CoarseOptimum {
                force: c.force,
                contact_size: c.contact_size,
                liquid: c.liquid,
                indentation: None,
                force_remainder: 0.0,
                indentation_remainder: 0.0,
                location_noise: 0.0,
            }
        }
    };
    let m = material;
    let l = fine.contact_size;
    let scale = if l > 0.0 {
        m.load_scale(indenter, l)
    } else {
        0.0
    };
    let mut force_error = fine.bound + (coarse.force - fine.force).abs() + coarse.force_remainder;
    // under displacement control the noise of δ measured at the stencil's midpoint, through the
    // five-point derivatives of both grids as `location_noise` carries its 16ε
    let measured = match &fine.stencil {
        Some(stencil) if control == Control::Displacement => {
            let curvature = stencil.derivatives_at_minimum(&stencil.indentation)[1];
            if curvature > 0.0 {
                3.5 * MIDPOINT_NOISE_FACTOR * stencil.midpoint_residual / (ETA * curvature)
            } else {
                0.0
            }
        }
        _ => 0.0,
    };
    let noise = coarse.location_noise + measured;
    let size_error = (fine.size_tolerance + noise) * l + (coarse.contact_size - l).abs();
    if control == Control::Displacement && !fine.liquid && l > 0.0 {
        // the force is not stationary at the minimum of δ: the location tolerance (the
        // rounding of the five-point derivative, ~1e-11 in ln ℓ) enters through df/d ln ℓ
        let slope = match &fine.stencil {
            Some(stencil) => stencil.derivatives_at_minimum(&stencil.load)[0],
            None => {
                let eta: f64 = 1e-4;
                (family.load(l * eta.exp(), false)? - family.load(l * (-eta).exp(), false)?)
                    / (2.0 * eta)
            }
        };
        force_error += slope.abs() * (fine.size_tolerance + noise);
    }
    let (indentation, indentation_error, tension, adhesion, load_number) = if fine.liquid {
        let (s, a) = if l > 0.0 {
            (m.tension_number(l), m.adhesion_number(l))
        } else {
            (f64::INFINITY, f64::INFINITY)
        };
        let f_num = if scale > 0.0 {
            fine.force / scale
        } else {
            f64::NEG_INFINITY
        };
        (None, None, s, a, f_num)
    } else {
        let p = fine_point.expect("solved above where not liquid");
        let (d, e) = (p.indentation, p.indentation_error);
        let lc = coarse.contact_size;
        let d_coarse = if let Some(d) = coarse.indentation {
            d
        } else if coarse.liquid || lc <= 0.0 {
            f64::NAN
        } else {
            let pc = coarse_family.point(lc)?;
            coarse_family.indentation(lc, &pc).0
        };
        if !d_coarse.is_finite() {
            return Err(Error::Numerical(
                "the indentation at pull-off on the coarse grid of the error estimate is not \
                 defined: it has no error estimate"
                    .into(),
            ));
        }
        // under load control δ is not stationary at the minimum: its slope times the location
        // tolerance
        let moved = match &fine.stencil {
            Some(stencil) if control == Control::Load => {
                stencil.derivatives_at_minimum(&stencil.indentation)[0].abs()
                    * (fine.size_tolerance + noise)
            }
            _ => 0.0,
        };
        (
            Some(d),
            Some(e + (d - d_coarse).abs() + coarse.indentation_remainder + moved),
            p.tension,
            p.adhesion,
            p.load_number,
        )
    };
    Ok(PullOff {
        control,
        force: fine.force,
        force_error,
        contact_size: l,
        contact_size_error: size_error,
        indentation,
        indentation_error,
        tension_number: tension,
        adhesion_number: adhesion,
        load_number,
        omega: omega(indenter, material),
        jkr_force: m.jkr_pull_off_force(indenter),
        liquid_asymptote: fine.liquid,
    })
}

/// The pull-off read from the interpolants of a family's table (a layered load curve's,
/// `physical::family_table`) instead of searched with solves: the minimum of the physical load
/// (load control) or indentation (displacement control) on the fine grid's interpolant, with
/// its location error from the coarse grid's interpolant (the same two grids' optima as
/// [`pull_off`]'s estimate) and the interpolation bounds ([`FamilyTable::optimum`]); the
/// force, the contact size and the indentation with their estimates, `S`, `A`, `F` there.
/// `None` where the table does not hold the minimum inside one panel.
pub(super) fn from_table(
    family: &Family,
    table: &super::family_table::FamilyTable,
    control: Control,
) -> Option<PullOff> {
    use super::family_table::Number;
    let number = match control {
        Control::Load => Number::Load,
        Control::Displacement => Number::Indentation,
    };
    let o = table.optimum(family, number)?;
    let l = o.t.exp();
    let m = &family.material;
    let (tension, adhesion) = family.numbers(l);
    Some(PullOff {
        control,
        force: o.load.0,
        force_error: o.load.1,
        contact_size: l,
        contact_size_error: l * o.location_error.exp_m1(),
        indentation: Some(o.indentation.0),
        indentation_error: Some(o.indentation.1),
        tension_number: tension,
        adhesion_number: adhesion,
        load_number: o.load.0 / m.load_scale(family.indenter, l),
        omega: omega(family.indenter, m),
        jkr_force: m.jkr_pull_off_force(family.indenter),
        liquid_asymptote: false,
    })
}

/// The fine grid's numbers at its pull-off: the indentation (m) with its pointwise estimate,
/// and `S`, `A`, `F` there.
#[derive(Clone, Copy, Debug)]
struct FinePoint {
    indentation: f64,
    indentation_error: f64,
    tension: f64,
    adhesion: f64,
    load_number: f64,
}

/// [`FinePoint`] from a search's [`Stencil`]: the indentation at the minimum is the quartic
/// through the stencil's five values (with its remainder), and its pointwise estimate is the
/// full solution's at the stencil's centre `ℓ_s` (the fine grid there is the one solved last,
/// not solved again; the coarse grid of [`crate::solve::solve`] is solved there), scaled by
/// `e^{3|Δ|}` for the change of the unit `ℓ²/R` (and of the cylinder's logarithm) over the
/// distance `|Δ| ≤ 1e-4` to the minimum: both grids at `ℓ_s` are those at `ℓ_f` moved by
/// `|Δ|` in `ln ℓ`, whose difference changes by as little.
fn stencil_point(family: &Family, fine: &Search, stencil: &Stencil) -> Result<FinePoint> {
    let centre = stencil.centre.exp();
    let p = family.point(centre)?;
    let (_, e) = family.indentation(centre, &p);
    let (d, remainder) = stencil.at_minimum(&stencil.indentation);
    let l = fine.contact_size;
    let (tension, adhesion) = family.numbers(l);
    Ok(FinePoint {
        indentation: d,
        indentation_error: e * (3.0 * stencil.step.abs()).exp() + remainder,
        tension,
        adhesion,
        load_number: fine.force / family.material.load_scale(family.indenter, l),
    })
}

/// The pull-off on the coarse grid of the error estimate (physical units).
#[derive(Clone, Copy, Debug)]
struct CoarseOptimum {
    force: f64,
    contact_size: f64,
    liquid: bool,
    /// The indentation there (`None`: to be solved at `contact_size`).
    indentation: Option<f64>,
    /// Bounds of the cubic models' remainders in the force and the indentation.
    force_remainder: f64,
    indentation_remainder: f64,
    /// The location's sensitivity to the rounding of the values (relative, in `ln ℓ`; 0 where
    /// not computed): the five-point derivative moves by up to `1.5 b/η` for values rounded by
    /// `b` (16ε of `|g|` here), its root by that over `g''`. Negligible where the minimum is
    /// curved (1e-13 on the sphere at JKR-like ω), it is what limits the location where the
    /// minimum is flat (near the liquid limit `g''/|g| ~ 1/S`: 3e-8 at S = 1e5, where the
    /// grids' optima scatter by ~4e-9).
    location_noise: f64,
}

/// Largest Newton step (in `ln ℓ`) from the fine grid's pull-off that [`coarse_by_newton`]
/// takes: the two grids' optima differ by ~1e-7 or less (their functions by ~1e-8 relative),
/// so a larger step means the coarse grid is not resolved and the search is repeated instead.
const NEWTON_STEP_MAX: f64 = 1e-4;

/// The coarse grid's pull-off from the fine grid's at `t = ln ℓ_f` by one Newton step on the
/// coarse grid's five-point derivatives there: with `g = f` (load control) or `δ` (displacement
/// control), `Δ₁ = −g'/g''`, corrected to the root of the quadratic model of `g'`,
/// `Δ = Δ₁ − g'''Δ₁²/(2g'')` (third order in `Δ₁`), and `t_c = t + Δ`; the force and the
/// indentation at `t_c` from their cubic models `v + v'Δ + v''Δ²/2 + v'''Δ³/6`, with `|v''|Δ²`
/// as the bound of their remainders (the quartic term is smaller by `Δ² ≤ 1e-8`). This is the
/// search repeated on the coarse grid to third order in `Δ₁`: the same optimum, from five
/// factorisations (`f` and `δ` of each from one) instead of the ~25 of a search. `None` where
/// `g'' ≤ 0` or `|Δ| >` [`NEWTON_STEP_MAX`].
fn coarse_by_newton(coarse: &Family, control: Control, t: f64) -> Result<Option<CoarseOptimum>> {
    let eta = ETA;
    let values = [-2.0, -1.0, 0.0, 1.0, 2.0]
        .iter()
        .map(|&k| coarse.load_and_indentation((t + k * eta).exp()))
        .collect::<Result<Vec<(f64, f64)>>>()?;
    let pick = |j: usize| -> [f64; 5] {
        std::array::from_fn(|i| if j == 0 { values[i].0 } else { values[i].1 })
    };
    let (f, d) = (pick(0), pick(1));
    let g = if control == Control::Load { &f } else { &d };
    let Some(NewtonStep {
        step, curvature, ..
    }) = newton_step(g, eta)
    else {
        return Ok(None);
    };
    let model = |v: &[f64; 5]| cubic_model(v[2], stencil_derivatives(v, eta), step);
    let ((force, force_remainder), (indentation, indentation_remainder)) = (model(&f), model(&d));
    Ok(Some(CoarseOptimum {
        force,
        contact_size: (t + step).exp(),
        liquid: false,
        indentation: Some(indentation),
        force_remainder,
        indentation_remainder,
        location_noise: 1.5 * 16.0 * f64::EPSILON * g[2].abs() / (eta * curvature),
    }))
}

/// The coarse grid's pull-off from the fine grid's [`Stencil`]: the coarse grid's `f` and `δ`
/// at the stencil's three inner points `t_s + kη` (`k = −1, 0, 1`), whose differences `D` to
/// the fine grid's values are small and smooth; their quadratic gives `D`, `D'` and `D''` at
/// the fine minimum `t_f = t_s + Δ`, where the coarse grid's derivatives are the fine grid's
/// ([`Stencil::derivatives_at_minimum`]) plus those of `D`. One Newton step from `t_f` on
/// them, corrected to third order as in [`coarse_by_newton`], gives the coarse optimum
/// `t_c = t_f + δt`, and the values there are the cubic models
/// `v_c + v_c'δt + v_c''δt²/2 + v'''δt³/6`, with `v_c` the fine value at the minimum (`fine`:
/// the force and the indentation) plus `D`. Bounds: `|v_c''|δt²` for each model's remainder
/// (as [`coarse_by_newton`]'s); in the location, the rounding of the values (16ε of `|g|`
/// each, through the fine five-point derivative and the coarse central difference:
/// `3.5·16ε|g|/(η g'')`) and the quadratic's error in `D'` (`|D'''|η²/6`, with
/// `|D'''| ≤ 100 max|D|/`[`VARIATION_SCALE`]`³`, over `g''`). Three factorisations of the
/// coarse grid instead of [`coarse_by_newton`]'s five. `None` where the coarse `g'' ≤ 0` or
/// the step exceeds [`NEWTON_STEP_MAX`].
fn coarse_by_difference(
    coarse: &Family,
    control: Control,
    stencil: &Stencil,
    fine: (f64, f64),
) -> Result<Option<CoarseOptimum>> {
    let eta = ETA;
    let mut values = [(0.0, 0.0); 3];
    for (i, v) in values.iter_mut().enumerate() {
        *v = coarse.load_and_indentation((stencil.centre + (i as f64 - 1.0) * eta).exp())?;
    }
    let x = stencil.offset();
    // D, D', D'' at the fine minimum from the differences at k = −1, 0, 1
    let difference = |fine: &[f64; 5], pick: fn(&(f64, f64)) -> f64| {
        let d: [f64; 3] = std::array::from_fn(|i| pick(&values[i]) - fine[i + 1]);
        let (first, second) = (0.5 * (d[2] - d[0]), d[2] - 2.0 * d[1] + d[0]);
        let largest = d.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        (
            [
                d[1] + x * first + 0.5 * x * x * second,
                (first + x * second) / eta,
                second / (eta * eta),
            ],
            largest,
        )
    };
    let (load_difference, load_largest) = difference(&stencil.load, |v| v.0);
    let (indentation_difference, indentation_largest) = difference(&stencil.indentation, |v| v.1);
    let coarse_derivatives = |v: &[f64; 5], d: &[f64; 3]| {
        let [v1, v2, v3] = stencil.derivatives_at_minimum(v);
        [v1 + d[1], v2 + d[2], v3]
    };
    let load = coarse_derivatives(&stencil.load, &load_difference);
    let indentation = coarse_derivatives(&stencil.indentation, &indentation_difference);
    let (g, g_values, g_largest) = if control == Control::Load {
        (&load, &stencil.load, load_largest)
    } else {
        (&indentation, &stencil.indentation, indentation_largest)
    };
    let Some(NewtonStep {
        step, curvature, ..
    }) = newton_from(*g)
    else {
        return Ok(None);
    };
    let (force, force_remainder) = cubic_model(fine.0 + load_difference[0], load, step);
    let (indentation_value, indentation_remainder) =
        cubic_model(fine.1 + indentation_difference[0], indentation, step);
    let rounding = 3.5 * 16.0 * f64::EPSILON * g_values[2].abs() / (eta * curvature);
    let interpolation = 100.0 * g_largest / VARIATION_SCALE.powi(3) * eta * eta / 6.0 / curvature;
    Ok(Some(CoarseOptimum {
        force,
        contact_size: (stencil.centre + stencil.step + step).exp(),
        liquid: false,
        indentation: Some(indentation_value),
        force_remainder,
        indentation_remainder,
        location_noise: rounding + interpolation,
    }))
}

/// The first, second and third derivatives at the centre of five values `g(t + kη)`,
/// `k = −2 … 2`, by the five-point stencils (truncation `O(η⁴)`, `O(η⁴)`, `O(η²)`).
fn stencil_derivatives(v: &[f64; 5], eta: f64) -> [f64; 3] {
    [
        five_point(v[0], v[1], v[3], v[4], eta),
        (-v[0] + 16.0 * v[1] - 30.0 * v[2] + 16.0 * v[3] - v[4]) / (12.0 * eta * eta),
        (-v[0] + 2.0 * v[1] - 2.0 * v[3] + v[4]) / (2.0 * eta.powi(3)),
    ]
}

/// The cubic model `v + v'Δ + v''Δ²/2 + v'''Δ³/6` of a value at the step `Δ` from the point of
/// `value` and the derivatives `[v', v'', v''']`, with `|v''|Δ²` as the bound of its remainder
/// ([`coarse_by_newton`]).
fn cubic_model(value: f64, [v1, v2, v3]: [f64; 3], step: f64) -> (f64, f64) {
    (
        value + v1 * step + 0.5 * v2 * step * step + v3 * step.powi(3) / 6.0,
        v2.abs() * step * step,
    )
}

/// One Newton step towards the minimum of `g` from the centre of five values `g(t + kη)`.
#[derive(Clone, Copy, Debug)]
struct NewtonStep {
    /// The Newton step `Δ₁ = −g'/g''` corrected to the root of the quadratic model of `g'`,
    /// `g' + g''Δ + g'''Δ²/2 = 0`, to third order: `Δ = Δ₁ − g'''Δ₁²/(2g'')` (the plain step
    /// alone leaves `g'''Δ₁²/(2g'')`: 3e-10 for a bonded film's cylinder, whose grids' optima
    /// lie 1e-5 apart).
    step: f64,
    /// `g''` at the centre.
    curvature: f64,
    /// A bound of the distance from `t + Δ` to the root of the five-point derivative: the
    /// corrected step's residual is third order, `(g'''²/(2g''²) − g''''/(6g''))Δ₁³`, and
    /// `g''''` is not known from five values (their fourth difference is rounding, ~1e-3 of
    /// `|g|` at `η = 2·10⁻³`): bounded by `100(1 + (g'''/g'')²)|Δ₁|³`, a hundredfold margin on
    /// the first term and on the second for a `g` that varies on scales of `ln ℓ` above ~0.3
    /// (measured on a bonded film: `g'''/g''` = 1.5 … 5.7, `g` varying over ~1).
    residual: f64,
}

/// The Newton step of [`NewtonStep`] from five values `g(t + kη)`; `None` where `g'' ≤ 0` (no
/// minimum nearby) or `|Δ₁| >` [`NEWTON_STEP_MAX`] (the start is not close enough for the
/// third-order step).
fn newton_step(g: &[f64; 5], eta: f64) -> Option<NewtonStep> {
    newton_from(stencil_derivatives(g, eta))
}

/// The Newton step of [`NewtonStep`] from the derivatives `g'`, `g''`, `g'''` at the start;
/// `None` as for [`newton_step`].
fn newton_from([g1, g2, g3]: [f64; 3]) -> Option<NewtonStep> {
    if !(g2 > 0.0 && g1.is_finite() && g3.is_finite()) {
        return None;
    }
    let newton = -g1 / g2;
    let ratio = g3 / g2;
    (newton.abs() <= NEWTON_STEP_MAX).then(|| NewtonStep {
        step: newton - 0.5 * ratio * newton * newton,
        curvature: g2,
        residual: 100.0 * (1.0 + ratio * ratio) * newton.abs().powi(3),
    })
}

/// The fine search's minimum located on the scan grid and finished by one Newton step on the
/// solver's grid. The Chebyshev interpolant of the scan grid's `g` (relative error ~1e-7, ~4×
/// cheaper) over the padded bracket `(a, c)` locates the minimum as [`interpolated`] does (the
/// root of its five-point derivative); the solver's `g` at the five points `t_s + kη` gives
/// the third-order step `Δ` of [`newton_step`] to the root of the solver's five-point
/// derivative, the minimum that [`interpolated`] and [`refine`] locate; the location tolerance
/// is [`LOCATION_TOLERANCE`] plus the step's residual bound ([`NewtonStep::residual`]: 1e-11 …
/// 7e-11 on a bonded film, where `Δ₁` = 3e-7 … 6e-5). The force at the minimum is the quartic
/// through the five values ([`Stencil::at_minimum`]), which are kept ([`Search::stencil`]).
/// Six factorisations of the solver's grid (the five and the midpoint that measures the noise
/// of `δ`, [`Stencil::midpoint_residual`], and the truncation of `f`'s five-point derivative,
/// [`FIVE_POINT_TRUNCATION`]) and twelve of the scan
/// grid's, instead of the twenty of the solver's that [`interpolated`] takes and the one more
/// at the minimum.
/// `None` (the caller searches on the solver's grid) where the padded bracket leaves the
/// range, the scan grid's interpolant does not resolve `g`, a point lies outside the solver's
/// range or the Newton step is not possible.
fn scan_located(
    family: &Family,
    scanner: &Family,
    control: Control,
    liquid: bool,
    (a, c): (f64, f64),
    t_ceil: f64,
) -> Result<Option<Search>> {
    let mut h = |t: f64| objective(scanner, control, liquid, t);
    let Some(t_s) = interpolant_minimum(family, &mut h, (a, c), t_ceil, SCAN_TAIL_MAX)? else {
        return Ok(None);
    };
    let eta = ETA;
    // the load and the indentation of each point from one factorisation (the values `g`
    // gives), the centre last: its response is then the most recent, for the point at the
    // minimum ([`pull_off`]); outside the solver's range (the liquid asymptote) the search
    // runs on the solver's grid instead
    let at = |x: f64| -> Result<Option<(f64, f64)>> {
        let l = (t_s + x * eta).exp();
        if control == Control::Displacement {
            family.check_reference(l)?;
        }
        Ok(family.load_and_indentation(l).ok())
    };
    let (mut load, mut indentation) = ([0.0; 5], [0.0; 5]);
    for k in [0, 1, 3, 4] {
        let Some(v) = at(k as f64 - 2.0)? else {
            return Ok(None);
        };
        (load[k], indentation[k]) = v;
    }
    // one more value, at `t_s + η/2` (before the centre): its difference to the quartic of the
    // five measures the noise of `δ` ([`Stencil::midpoint_residual`]) and the fifth derivative
    // of `f` ([`FIVE_POINT_TRUNCATION`])
    let Some(midpoint) = at(0.5)? else {
        return Ok(None);
    };
    let Some(v) = at(0.0)? else {
        return Ok(None);
    };
    (load[2], indentation[2]) = v;
    let v = if control == Control::Load {
        &load
    } else {
        &indentation
    };
    let Some(n) = newton_step(v, eta) else {
        return Ok(None);
    };
    let midpoint_residual = if control == Control::Displacement {
        (midpoint.1 - quartic_at(&indentation, 0.5)).abs()
    } else {
        0.0
    };
    // under load control the root of the five-point derivative lies `η⁴ f⁽⁵⁾/(30 f'')` from the
    // minimum (5e-11 in `ln ℓ` on a 20 µm film, above the location tolerance): bounded from
    // the load's own midpoint residual (under displacement control the noise term of `δ`'s,
    // [`pull_off`], bounds it)
    let truncation = if control == Control::Load {
        MIDPOINT_NOISE_FACTOR * FIVE_POINT_TRUNCATION * (midpoint.0 - quartic_at(&load, 0.5)).abs()
            / (eta * n.curvature)
    } else {
        0.0
    };
    let stencil = Stencil {
        centre: t_s,
        step: n.step,
        load,
        indentation,
        midpoint_residual,
    };
    // the force at the minimum from the five values (not solved again): their quartic, its
    // remainder and the round-off floor of the values (the centre's; the interpolation weights
    // sum to at most 1.12 in magnitude for |Δ| ≤ 1e-4, i.e. |Δ/η| ≤ 0.05)
    let (force, remainder) = stencil.at_minimum(&load);
    let centre = t_s.exp();
    let floor = family.load_value(centre, false)?.bound
        * family.material.load_scale(family.indenter, centre);
    Ok(Some(Search {
        force,
        contact_size: (t_s + n.step).exp(),
        size_tolerance: LOCATION_TOLERANCE + n.residual + truncation,
        bound: 1.5 * floor + remainder,
        liquid: false,
        stencil: Some(stencil),
    }))
}

/// The largest tail of the scan grid's interpolant in [`scan_located`]: it only locates (the
/// Newton step on the solver's grid decides the result and must be small), so it need resolve
/// only the shape of `g` near its minimum, not its values (whose variation over the bracket is
/// small: the scan grid's error and the steps of a layer's grid with `T` make tails of ~1e-5 on
/// a bonded film's cylinder).
const SCAN_TAIL_MAX: f64 = 1e-3;

/// The location tolerance (relative in `ℓ`) of the root of the solver's five-point derivative
/// once bracketed within `±10⁻⁶` (the rounding of the values, where the minimum is flat, is the
/// separate `location_noise`). The root itself lies `η⁴g⁽⁵⁾/(30g'')` from the minimum: up to
/// 6e-11 on layers, where the stencil's midpoint bounds it ([`FIVE_POINT_TRUNCATION`]); up to
/// 2.3e-11 on the half-space, within the size estimate there (which carries the coarse grid's
/// optimum: 1.7e-11 … 3.7e-11).
const LOCATION_TOLERANCE: f64 = 1e-11;

/// The result of one pull-off search on one grid.
#[derive(Clone, Copy, Debug)]
struct Search {
    force: f64,
    contact_size: f64,
    /// Relative location tolerance in `ℓ`.
    size_tolerance: f64,
    /// Round-off and asymptote bound of the force.
    bound: f64,
    liquid: bool,
    /// The solver's values around the minimum, where a Newton step on them located it
    /// ([`scan_located`]; `None` otherwise).
    stencil: Option<Stencil>,
}

/// The solver's load `f` and indentation `δ` at the five points `t_s + kη` (`k = −2 … 2`,
/// `η` = [`ETA`]) of the Newton step that located a fine search's minimum at `t_s + Δ`
/// ([`scan_located`]). They give the values at the minimum by quartic interpolation, the slope
/// `df/d ln ℓ` there, and the fine grid's side of the coarse grid's Newton step
/// ([`coarse_by_difference`]), so that neither the minimum nor its neighbours are solved again.
#[derive(Clone, Copy, Debug)]
struct Stencil {
    /// `t_s`.
    centre: f64,
    /// `Δ`.
    step: f64,
    load: [f64; 5],
    indentation: [f64; 5],
    /// Under displacement control, `|δ(t_s + η/2) − Q(1/2)|` (`Q` the quartic through the five
    /// indentations; 0 under load control): the noise of `δ` in `ℓ`, which on a thick layer is
    /// far above the 16ε of [`CoarseOptimum::location_noise`] ([`MIDPOINT_NOISE_FACTOR`]).
    midpoint_residual: f64,
}

/// The factor from [`Stencil::midpoint_residual`] to the noise of the stencil's indentations
/// in the location bound of the displacement-controlled pull-off ([`pull_off`]). On a thick
/// layer `δ(ℓ)` is noisy: 1.9e-12 of `|δ|` off a smooth quartic over 41 solves on a 1 cm sliding
/// film at T ≈ 1500, where `f` is smooth to 1.7e-15 (growing about like T, 1.9e-13 at T ≈ 150,
/// and in the density itself: a compensated sum for `H(1)` leaves it). The noise varies from
/// point to point: single residuals at x = 0.5, −0.5 and 1.5 measured 1.9, 2.4 and 1.7e-12 of
/// `|δ|` there and 2.4, 1.1 and 0.15e-12 on the bonded film (T ≈ 4000). Ten times the residual
/// at 0.5 exceeds the largest of the three on both; the residual of one value bounds the noise
/// only from below (`|r| ≤ 2.39 ν` for values of noise `ν`: 1 + Σ|L_k(1/2)|). On the README's
/// 100 µm film the residual is ~1e-15 of `|δ|` (the quartic's own remainder), and the term
/// ~1e-11 in `ln ℓ`.
const MIDPOINT_NOISE_FACTOR: f64 = 10.0;

/// From a midpoint residual `r = |g(t_s + η/2) − Q(1/2)|` to the shift of the root of the
/// five-point derivative: the quartic's remainder at `x = 1/2` is `g⁽⁵⁾η⁵ Π_k(1/2 − k)/120`
/// (`Π = 1.40625`), and the five-point derivative's truncation `−η⁴g⁽⁵⁾/30` moves its root by
/// `η⁴|g⁽⁵⁾|/(30 g'')`, i.e. by `(120/(1.40625·30)) r/(η g'')`; with the residual's factor
/// [`MIDPOINT_NOISE_FACTOR`] (a single residual bounds the fifth derivative only from below).
/// Measured: the searched load-controlled pull-off of a 20 µm bonded ν = 0.3 film lay 5.5e-11
/// (in `ln ℓ`) from the finer grid's minimum, its location tolerance then 1.6e-11
/// (`tests/physical_layer.rs`, `searched_pull_offs_hold_their_location_estimates`).
const FIVE_POINT_TRUNCATION: f64 = 120.0 / (1.40625 * 30.0);

/// The shortest scale (in `ln ℓ`) on which a pull-off's `f` and `δ` vary, for the bounds of
/// the interpolation remainders of [`Stencil`] (as [`NewtonStep::residual`]'s: measured
/// `g'''/g''` = 1.5 … 5.7 on a bonded film).
const VARIATION_SCALE: f64 = 0.3;

impl Stencil {
    /// `x = Δ/η`, the minimum's offset from the centre in stencil steps.
    fn offset(&self) -> f64 {
        self.step / ETA
    }

    /// The quartic through the five values at the minimum, and a bound of its remainder
    /// `|v⁽⁵⁾| η⁵ |Π_k (x − k)|/120`, with `|v⁽⁵⁾| ≤ 100 max|v_k| /` [`VARIATION_SCALE`]`⁵`.
    fn at_minimum(&self, v: &[f64; 5]) -> (f64, f64) {
        let x = self.offset();
        let value = quartic_at(v, x);
        let product: f64 = (0..5).map(|j| x - (j as f64 - 2.0)).product();
        let largest = v.iter().fold(0.0_f64, |m, vk| m.max(vk.abs()));
        let remainder = 100.0 * (ETA / VARIATION_SCALE).powi(5) * product.abs() / 120.0 * largest;
        (value, remainder)
    }

    /// The first and second derivatives in `ln ℓ` at the minimum, from the five-point
    /// derivatives at the centre carried by `Δ` (`v' + v''Δ + v'''Δ²/2`, `v'' + v'''Δ`), and the
    /// third at the centre.
    fn derivatives_at_minimum(&self, v: &[f64; 5]) -> [f64; 3] {
        let [v1, v2, v3] = stencil_derivatives(v, ETA);
        let d = self.step;
        [v1 + v2 * d + 0.5 * v3 * d * d, v2 + v3 * d, v3]
    }
}

/// The quartic through five values at `k = −2 … 2` (Lagrange's form), at `x`.
fn quartic_at(v: &[f64; 5], x: f64) -> f64 {
    let mut value = 0.0;
    for (k, vk) in v.iter().enumerate() {
        let mut w = 1.0;
        for j in 0..5 {
            if j != k {
                w *= (x - (j as f64 - 2.0)) / (k as f64 - j as f64);
            }
        }
        value += w * vk;
    }
    value
}

/// The function a search minimises at `t = ln ℓ`: the load `f(ℓ)` under load control (with the
/// liquid asymptote where `liquid` allows it), the indentation `δ(ℓ)` under displacement
/// control.
fn objective(family: &Family, control: Control, liquid: bool, t: f64) -> Result<f64> {
    let l = t.exp();
    match control {
        Control::Load => family.load(l, liquid),
        Control::Displacement => family.indentation_at(l),
    }
}

/// The five-point derivative `[g(t−2η) − 8g(t−η) + 8g(t+η) − g(t+2η)]/(12η)` from the four
/// values.
fn five_point(m2: f64, m1: f64, p1: f64, p2: f64, eta: f64) -> f64 {
    (m2 - 8.0 * m1 + 8.0 * p1 - p2) / (12.0 * eta)
}

/// Five-point derivative of `g` at `t`.
fn derivative(g: &mut dyn FnMut(f64) -> Result<f64>, t: f64, eta: f64) -> Result<f64> {
    let (m2, m1, p1, p2) = (
        g(t - 2.0 * eta)?,
        g(t - eta)?,
        g(t + eta)?,
        g(t + 2.0 * eta)?,
    );
    Ok(five_point(m2, m1, p1, p2, eta))
}

/// One pull-off search; with a `hint` (the fine grid's `ln ℓ`, for the coarse-grid repeat) only
/// the derivative refinement around it.
fn search(family: &Family, control: Control, hint: Option<f64>) -> Result<Search> {
    search_with(family, control, hint, true)
}

/// [`search`], where `scan_location` says whether the minimum may be located on the scan grid
/// ([`scan_located`]; `false`: always on the solver's grid, the reference of its test).
fn search_with(
    family: &Family,
    control: Control,
    hint: Option<f64>,
    scan_location: bool,
) -> Result<Search> {
    let limits = Limits::of(family, control);
    let (liquid, t_floor, t_ceil) = (limits.liquid, limits.t_floor, limits.t_ceil);
    let mut g = |t: f64| objective(family, control, liquid, t);
    if let Some(t) = hint {
        if !family.load_value(t.exp(), liquid)?.liquid {
            let w = HINT_HALF_WIDTH;
            if let Some(s) = interpolated(family, control, &mut g, (t - w, t + w), t_ceil)? {
                return Ok(s);
            }
            return refine(family, control, &mut g, t, t_floor, t_ceil);
        }
    }
    let scanner = family.scan_family();
    let located = scan_location && scanner.is_some();
    let (a, c) = match bracket(family, control, &limits, scanner.as_ref(), located)? {
        Bracket::Interior(a, c) => (a, c),
        Bracket::Liquid(s) => return Ok(s),
    };
    if let Some(scanner) = scanner.as_ref().filter(|_| scan_location) {
        if let Some(s) = scan_located(family, scanner, control, liquid, (a, c), t_ceil)? {
            return Ok(s);
        }
    }
    if let Some(s) = interpolated(family, control, &mut g, (a, c), t_ceil)? {
        return Ok(s);
    }
    let (t_min, _) = brent_min(&mut g, a, c, 1e-9)?;
    refine(family, control, &mut g, t_min, t_floor, t_ceil)
}

/// The range a pull-off search runs in, and whether it may use the liquid asymptote.
#[derive(Clone, Copy)]
struct Limits {
    liquid: bool,
    /// The JKR and liquid estimates of the pull-off size (m).
    jkr: f64,
    liq: f64,
    /// The smallest size reachable (m) and the range in `ln ℓ`.
    l_floor: f64,
    t_floor: f64,
    t_ceil: f64,
}

impl Limits {
    fn of(family: &Family, control: Control) -> Limits {
        let m = family.material;
        let ind = family.indenter;
        let (lo, hi) = family.size_range();
        let l_star = m.reference_size(ind);
        // the liquid asymptote beyond S = 1e6 is the half-space's: not on a layer
        let liquid = control == Control::Load && family.options.layer.is_none();
        // JKR estimates of the pull-off size: load control ℓ_c/ℓ_* = 1/2 (sphere), 32^{-1/3}
        // (cylinder); displacement control smaller by 3^{-2/3} (sphere).
        let jkr = ind.jkr_pull_off_size_ratio(control == Control::Displacement) * l_star;
        // liquid estimate: ℓ_c = (R/2)(2W/γ)^{1/2} = a/2 (sphere)
        let liq = 0.5 * m.adhesion_length();
        // the smallest size reachable: the solver's, or for the sphere under load control the
        // liquid asymptote (down to S = 1e3/α beyond its minimum)
        let l_floor = if liquid && ind == Indenter::Sphere {
            (liq * 1e-3).min(lo)
        } else {
            lo
        };
        let t_floor = l_floor.ln();
        let t_ceil = match (control, family.options.reference_length) {
            (Control::Displacement, Some(big_l)) => (big_l * REFERENCE_RATIO_MIN.recip()).min(hi),
            _ => hi,
        }
        .ln();
        Limits {
            liquid,
            jkr,
            liq,
            l_floor,
            t_floor,
            t_ceil,
        }
    }
}

/// How a search's scan ended: with the bracket `(a, c)` of its lowest sample, or at the
/// cylinder's liquid pull-off (below the solver's range).
enum Bracket {
    Interior(f64, f64),
    Liquid(Search),
}

/// The scan of a search (module docs of [`pull_off`]): log-spaced samples on the scan grid
/// (`scanner`, where it evaluates; the solver's otherwise) around the JKR and liquid estimates,
/// extended until the lowest is interior; `located`: the sparser scan whose bracket the scan
/// grid's interpolant then locates in ([`scan_located`]).
fn bracket(
    family: &Family,
    control: Control,
    limits: &Limits,
    scanner: Option<&Family>,
    located: bool,
) -> Result<Bracket> {
    let m = family.material;
    let ind = family.indenter;
    let Limits {
        liquid,
        jkr,
        liq,
        l_floor,
        t_floor,
        t_ceil,
    } = *limits;
    let (_, hi) = family.size_range();
    let mut t_lo = (jkr.min(liq).ln() - 1.5).clamp(t_floor, t_ceil);
    let mut t_hi = (jkr.max(liq).ln() + 1.5).clamp(t_floor, t_ceil);
    if t_hi - t_lo < 1.0 {
        t_lo = (t_lo - 1.0).max(t_floor);
        t_hi = (t_hi + 1.0).min(t_ceil);
    }
    // the scan (which only brackets the minimum) on the cheaper scan grid where it evaluates
    let g = |t: f64| objective(family, control, liquid, t);
    let mut g_scan = |t: f64| -> Result<f64> {
        let v = scanner
            .as_ref()
            .and_then(|c| objective(c, control, liquid, t).ok());
        v.map_or_else(|| g(t), Ok)
    };
    // 4 per e-fold; where the scan grid locates the minimum too ([`scan_located`]: its
    // interpolant over the bracket of two samples half an e-fold apart resolves the shape of
    // the broad minimum), 1 per e-fold and the two neighbours of the lowest sample at half
    // that spacing: the bracket that 2 per e-fold gave, from fewer samples
    let mut samples = if located {
        let mut samples = scan(t_lo, t_hi, 1.0, &mut g_scan)?;
        let i = lowest(&samples);
        // the right neighbour first, so that the left one's index stays i
        for j in [i + 1, i] {
            if j >= 1 && j < samples.len() {
                let t = 0.5 * (samples[j - 1].0 + samples[j].0);
                samples.insert(j, (t, g_scan(t)?));
            }
        }
        samples
    } else {
        scan(t_lo, t_hi, 4.0, &mut g_scan)?
    };
    // extend until the minimum is interior
    loop {
        let i = lowest(&samples);
        if i > 0 && i + 1 < samples.len() {
            break;
        }
        if i == 0 {
            let t0 = samples[0].0;
            if t0 <= t_floor + 1e-12 {
                if liquid && ind == Indenter::Cylinder {
                    return cylinder_liquid_pull_off(family).map(Bracket::Liquid);
                }
                // on a layer the floor is S = 1e6 or T = t/l = 1e4, whichever is reached first
                let why = match family.options.layer {
                    Some(layer) if l_floor > m.size_range().0 * (1.0 + 1e-12) => format!(
                        "the thickness number t/l > 1e4 of the layer t = {:e} m, outside the \
                         solver's range [0.01, 1e4]",
                        layer.thickness
                    ),
                    Some(_) => "S > 1e6, outside the solver's range [1e-6, 1e6]; the liquid \
                                asymptote is the half-space's, not used on a layer"
                        .to_string(),
                    None => "S > 1e6, outside the solver's range [1e-6, 1e6]".to_string(),
                };
                return Err(Error::NoSolution(format!(
                    "the {} pull-off of this {} lies at a contact size below {:e} m ({why}); \
                     omega = {:e}",
                    control.name(),
                    ind.name(),
                    l_floor,
                    omega(ind, &m)
                )));
            }
            let t = (t0 - 0.25).max(t_floor);
            samples.insert(0, (t, g_scan(t)?));
        } else {
            let t0 = samples[samples.len() - 1].0;
            if t0 >= t_ceil - 1e-12 {
                let why = if t_ceil < hi.ln() - 1e-12 {
                    format!(
                        "L/{REFERENCE_RATIO_MIN} (the reference length L must exceed the \
                         contact size by a factor {REFERENCE_RATIO_MIN})"
                    )
                } else {
                    "S < 1e-6, outside the solver's range [1e-6, 1e6]".to_string()
                };
                return Err(Error::NoSolution(format!(
                    "the {} pull-off of this {} lies at a contact size above {:e} m ({why})",
                    control.name(),
                    ind.name(),
                    t_ceil.exp(),
                )));
            }
            let t = (t0 + 0.25).min(t_ceil);
            samples.push((t, g_scan(t)?));
        }
    }
    let i = lowest(&samples);
    Ok(Bracket::Interior(samples[i - 1].0, samples[i + 1].0))
}

/// The scan grid's location of a pull-off (`t = ln ℓ`): the minimum of the scan grid's
/// interpolant over the scan's bracket, as [`scan_located`] finds it before the solver's
/// Newton step (within ~1e-5 of the solver's minimum); `None` where the family has no scan
/// grid, the scan ends at the liquid pull-off or the interpolant does not locate it.
pub(super) fn scan_location(family: &Family, control: Control) -> Result<Option<f64>> {
    let Some(scanner) = family.scan_family() else {
        return Ok(None);
    };
    let limits = Limits::of(family, control);
    let Bracket::Interior(a, c) = bracket(family, control, &limits, Some(&scanner), true)? else {
        return Ok(None);
    };
    let mut h = |t: f64| objective(&scanner, control, limits.liquid, t);
    interpolant_minimum(family, &mut h, (a, c), limits.t_ceil, SCAN_TAIL_MAX)
}

/// The index of the lowest of the scan's samples `(t, g)`.
fn lowest(samples: &[(f64, f64)]) -> usize {
    samples
        .iter()
        .enumerate()
        .min_by(|a, b| a.1 .1.total_cmp(&b.1 .1))
        .expect("non-empty scan")
        .0
}

/// Half-width (in `ln ℓ`) of the coarse grid's local repeat around the fine grid's pull-off:
/// padded, its interpolant spans 0.6, less than the fine search's bracket of two scan steps
/// (0.5, padded 0.7), so that it resolves `g` as well (over ±0.3 the tail of a bonded film's
/// sphere exceeded the interpolant's 1e-7 and the repeat fell back to 48 solves of the
/// derivative root); the coarse minimum lies within ~1e-6 of the fine one.
const HINT_HALF_WIDTH: f64 = 0.2;

/// Step of the five-point derivative (in `ln ℓ`).
const ETA: f64 = 2e-3;

/// Chebyshev nodes of the local interpolant of the pull-off search.
const NODES: usize = 12;

/// The search on a local Chebyshev interpolant of `g` over the bracket `(a, c)` (padded): the
/// same minimisation and five-point-derivative root as [`refine`], on the interpolant, which
/// only locates; then the solver's five-point derivative at `t ± 10⁻⁶` must bracket the root,
/// which one secant step across that bracket gives (the derivative is linear there to far
/// below rounding). `None` (the caller searches with the solver) where the padded bracket
/// leaves the solver's range, the interpolant is not resolved or the solver does not confirm.
fn interpolated(
    family: &Family,
    control: Control,
    g: &mut dyn FnMut(f64) -> Result<f64>,
    (a, c): (f64, f64),
    t_ceil: f64,
) -> Result<Option<Search>> {
    let Some(t1) = interpolant_minimum(family, g, (a, c), t_ceil, 1e-7)? else {
        return Ok(None);
    };
    let w = 1e-6;
    let (da, db) = (derivative(g, t1 - w, ETA)?, derivative(g, t1 + w, ETA)?);
    if !(da < 0.0 && db > 0.0) {
        return Ok(None);
    }
    let t_star = (t1 - w) - da * (2.0 * w) / (db - da);
    Ok(Some(finish(family, control, t_star, LOCATION_TOLERANCE)?))
}

/// The minimum of the Chebyshev interpolant of `g` over the bracket `(a, c)` padded by 0.1:
/// Brent's minimiser, then the root of the interpolant's five-point derivative ([`locate`]).
/// `None` where the padded bracket leaves `[ln ℓ_min, t_ceil]`, the interpolant's tail exceeds
/// `tail_max` or no root is bracketed.
fn interpolant_minimum(
    family: &Family,
    g: &mut dyn FnMut(f64) -> Result<f64>,
    (a, c): (f64, f64),
    t_ceil: f64,
    tail_max: f64,
) -> Result<Option<f64>> {
    let (lo, _) = family.size_range();
    let pad = 0.1;
    let (ta, tb) = (a - pad, c + pad);
    if ta < lo.ln() || tb > t_ceil {
        return Ok(None);
    }
    let cheb = Chebyshev::new(g, ta, tb, NODES)?;
    if cheb.tail() > tail_max {
        return Ok(None);
    }
    let mut h = |t: f64| Ok(cheb.eval(t));
    let (t0, _) = brent_min(&mut h, a, c, 1e-9)?;
    Ok(locate(&mut h, t0, ta, tb)?.map(|(t, _)| t))
}

/// The root of the five-point derivative of `g` near `t_min` in a bracket of growing width
/// inside `[t_floor, t_ceil]`, with its tolerance; `None` where no bracket was found.
fn locate(
    g: &mut dyn FnMut(f64) -> Result<f64>,
    t_min: f64,
    t_floor: f64,
    t_ceil: f64,
) -> Result<Option<(f64, f64)>> {
    let eta = ETA;
    let mut d = |t: f64| derivative(g, t, eta);
    let mut width = 1e-5;
    for _ in 0..6 {
        let (ta, tb) = (t_min - width, t_min + width);
        if ta - 2.0 * eta < t_floor || tb + 2.0 * eta > t_ceil {
            break;
        }
        let (da, db) = (d(ta)?, d(tb)?);
        if da < 0.0 && db > 0.0 {
            return Ok(Some((brent_root(&mut d, ta, tb, da, db, 1e-13)?, 1e-11)));
        }
        width *= 10.0;
    }
    Ok(None)
}

/// The search result at the located `t_star` (the solver's load there).
fn finish(family: &Family, control: Control, t_star: f64, tolerance: f64) -> Result<Search> {
    let m = family.material;
    let liquid = control == Control::Load;
    let scale = |l: f64| m.load_scale(family.indenter, l);
    let l = t_star.exp();
    let v = family.load_value(l, liquid)?;
    let force = v.load * scale(l);
    Ok(Search {
        force,
        contact_size: l,
        size_tolerance: tolerance,
        bound: v.bound * scale(l),
        liquid: v.liquid,
        stencil: None,
    })
}

/// The root of the five-point derivative of `g` near `t_min` (a bracket of growing width).
fn refine(
    family: &Family,
    control: Control,
    g: &mut dyn FnMut(f64) -> Result<f64>,
    t_min: f64,
    t_floor: f64,
    t_ceil: f64,
) -> Result<Search> {
    let eta = ETA;
    let mut d = |t: f64| derivative(g, t, eta);
    let mut width = 1e-5;
    let mut t_star = t_min;
    let mut tolerance = 1e-8;
    for _ in 0..6 {
        let (ta, tb) = (t_min - width, t_min + width);
        if ta - 2.0 * eta < t_floor || tb + 2.0 * eta > t_ceil {
            break;
        }
        let (da, db) = (d(ta)?, d(tb)?);
        if da < 0.0 && db > 0.0 {
            t_star = brent_root(&mut d, ta, tb, da, db, 1e-13)?;
            tolerance = 1e-11;
            break;
        }
        width *= 10.0;
    }
    finish(family, control, t_star, tolerance)
}

/// The load-controlled pull-off of a cylinder whose family is still decreasing at `S = 1e6`:
/// the minimum of the liquid asymptote
/// `f = (4μ/(πR))[sℓ − sa + 2(ℓ² − aℓ) ln(s/ℓ) + cℓ² − (c−1)aℓ]` over `ℓ`, at `λ = ln S`
/// solving `s − 2aλ + (3 − c)a + ℓ(4λ − 2 + 2c) = 0` (Newton in `λ`).
fn cylinder_liquid_pull_off(family: &Family) -> Result<Search> {
    let m = family.material;
    let (s, a) = (m.tension_length(), m.adhesion_length());
    let c = CYLINDER_LIQUID_CONSTANT;
    let k = 4.0 * m.shear_modulus / (PI * m.radius);
    // dF/dℓ = 0 with ℓ = s e^{-λ}
    let dfdl = |lam: f64| {
        let l = s * (-lam).exp();
        s - 2.0 * a * lam + (3.0 - c) * a + l * (4.0 * lam - 2.0 + 2.0 * c)
    };
    let mut lam = (s + (3.0 - c) * a) / (2.0 * a);
    let mut last_step = f64::INFINITY;
    for _ in 0..50 {
        let h = 1e-6 * lam.abs().max(1.0);
        let der = (dfdl(lam + h) - dfdl(lam - h)) / (2.0 * h);
        let step = dfdl(lam) / der;
        lam -= step;
        last_step = step.abs();
        if step.abs() <= 1e-14 * lam.abs() {
            break;
        }
    }
    if !(lam.is_finite() && lam > TENSION_RANGE.1.ln()) {
        return Err(Error::Numerical(format!(
            "liquid asymptote of the cylinder: no minimum beyond S = 1e6 (ln S* = {lam})"
        )));
    }
    // f − f_∞ with f_∞ = −(4μ/(πR)) s a = −2(2γW)^{1/2}, kept separate against cancellation
    let excess_at = |lam: f64| {
        let l = s * (-lam).exp();
        k * (l * (s - 2.0 * a * lam - (c - 1.0) * a) + l * l * (2.0 * lam + c))
    };
    let l = s * (-lam).exp();
    let excess = excess_at(lam);
    let f_inf = m.liquid_pull_off_force(Indenter::Cylinder);
    let (_, _, b) = liquid_load(Indenter::Cylinder, lam.exp().min(f64::MAX));
    let bound = b * (1.0 + a / l.max(f64::MIN_POSITIVE)) * m.load_scale(Indenter::Cylinder, l);
    let bound = bound.max(4.0 * f64::EPSILON * f_inf.abs());
    // the location of the minimum of a force known to ±bound: every λ where f is within
    // 2·bound of its minimum, |Δλ| ≤ (4 bound/|f_λλ|)^{1/2} (f_λλ by the second difference),
    // plus the last Newton step; ℓ = s e^{−λ}, so this is the relative tolerance of ℓ
    let h = 1e-3 * lam.abs().max(1.0);
    let curvature = (excess_at(lam + h) - 2.0 * excess + excess_at(lam - h)) / (h * h);
    let band = (4.0 * bound / curvature.abs()).sqrt();
    let size_tolerance = if l == 0.0 {
        // ℓ underflows (S* astronomically large): its error is below the smallest double
        0.0
    } else {
        band + last_step + 4.0 * f64::EPSILON * lam.abs()
    };
    if !size_tolerance.is_finite() {
        return Err(Error::Numerical(format!(
            "liquid asymptote of the cylinder: the location of the minimum (ln S* = {lam}) has \
             no error estimate"
        )));
    }
    Ok(Search {
        force: f_inf + excess,
        contact_size: l,
        size_tolerance,
        bound,
        liquid: true,
        stencil: None,
    })
}

/// The pull-off force against ω: `f_c/|f_JKR|` for a canonical material of that ω (the
/// dimensionless problem depends on the material only through ω, module docs), with
/// `R = μ = 1`, `γ = 0.1 ω^{3/2}` (so `W/γ = 4/(9π)·10⁻² ≪ 1` for the sphere) and `W` from ω.
/// For the cylinder under displacement control, `reference_ratio = L/ℓ_*`.
pub fn pull_off_against_omega(
    indenter: Indenter,
    control: Control,
    omega: f64,
    reference_ratio: Option<f64>,
    step: Option<f64>,
) -> Result<PullOff> {
    pull_off_against_omega_on(indenter, control, omega, reference_ratio, step, None)
}

/// The canonical material of [`pull_off_against_omega`] at ω and its JKR size `ℓ_*`:
/// `R = μ = 1`, `γ = 0.1 ω^{3/2}`, `ℓ_* = γ/ω` (`ω = γ/(μ ℓ_*)`) and `W = ℓ_*³/k` from
/// `ℓ_*³ = k W R²/μ` ([`Indenter::reference_size_coefficient`]).
pub fn omega_material(indenter: Indenter, omega: f64) -> Result<(Material, f64)> {
    let gamma = 0.1 * omega.powf(1.5);
    let l_star = gamma / omega;
    let w = l_star.powi(3) / indenter.reference_size_coefficient();
    Ok((Material::new(1.0, 1.0, gamma, w)?, l_star))
}

/// A layer in the units of a pull-off sweep: thickness `t = thickness_ratio · ℓ_*`, with
/// `ℓ_*³ = k W R²/μ` ([`Indenter::reference_size_coefficient`]: `k = 16/π` for the cylinder,
/// `9π/4` for the sphere; `ℓ_*` is `2^{1/3}` times the half-space JKR contact size at zero load).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScaledLayer {
    /// `t/ℓ_*`, positive and finite.
    pub thickness_ratio: f64,
    /// The interface with the base.
    pub base: crate::model::layer::Base,
    /// Poisson ratio `ν` (`[0, 0.49]` or exactly 0.5).
    pub poisson: f64,
}

/// [`pull_off_against_omega`], on the half-space (`layer = None`) or on an elastic layer of
/// thickness `t/ℓ_*` given. On a layer the dimensionless pull-off depends on ω and `t/ℓ_*`
/// (and `ν`, the base) only: with lengths in units of `ℓ_*`, `S = (π/2) ω ℓ_*/ℓ`,
/// `A² ∝ (ℓ_*/ℓ)²/ω` and `T = (t/ℓ_*)(ℓ_*/ℓ)`. `f_JKR` is still the half-space JKR force.
pub fn pull_off_against_omega_on(
    indenter: Indenter,
    control: Control,
    omega: f64,
    reference_ratio: Option<f64>,
    step: Option<f64>,
    layer: Option<ScaledLayer>,
) -> Result<PullOff> {
    crate::error::check_range(
        "omega (elastocapillary number)",
        omega,
        OMEGA_RANGE.0,
        OMEGA_RANGE.1,
    )?;
    if let Some(layer) = &layer {
        if !(layer.thickness_ratio.is_finite() && layer.thickness_ratio > 0.0) {
            return Err(Error::InvalidParameter {
                name: "t/l_* (layer thickness over the JKR size)",
                value: layer.thickness_ratio,
                range: "positive and finite".into(),
            });
        }
    }
    let (material, l_star) = omega_material(indenter, omega)?;
    let options = Options {
        step,
        reference_length: reference_ratio.map(|r| r * l_star),
        layer: layer.map(|l| Layer {
            thickness: l.thickness_ratio * l_star,
            base: l.base,
            poisson: l.poisson,
        }),
    };
    pull_off(indenter, &material, control, &options)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::layer::Base;

    /// The gel of the tests (R = 1 mm, μ = 1 kPa, γ = 30 mN/m, W = 1 mJ/m²).
    fn gel() -> Material {
        Material::new(1e-3, 1e3, 0.03, 1e-3).unwrap()
    }

    /// On a thick layer the displacement-controlled pull-off's indentations are noisy in `ℓ`
    /// (a 1 cm sliding film, W = 10 µJ/m², the pull-off at T ≈ 1500: 1.9e-12 of |δ|,
    /// [`MIDPOINT_NOISE_FACTOR`]), and the location of their minimum with them: the forces at
    /// the steps 0.2 (the default), 0.15, 0.12 and 0.1 agree pairwise within the sum of their
    /// estimates, which stay below 1e-7 relative (measured 7e-9 … 2.8e-8). Without the noise
    /// measured at the stencil's midpoint the default step and 0.1 were 1.6× their estimates
    /// apart (1.15e-17 N against 6.4e-18 + 5.5e-19).
    #[test]
    fn thick_layer_displacement_pull_offs_agree_within_their_estimates() {
        let material = Material::new(1e-3, 1e3, 0.03, 1e-5).unwrap();
        let results: Vec<(f64, PullOff)> = [None, Some(0.15), Some(0.12), Some(0.1)]
            .into_iter()
            .map(|step| {
                let options = Options {
                    step,
                    layer: Some(Layer {
                        thickness: 1e-2,
                        base: Base::Sliding,
                        poisson: 0.3,
                    }),
                    ..Options::default()
                };
                let p = pull_off(Indenter::Sphere, &material, Control::Displacement, &options);
                (step.unwrap_or(0.2), p.unwrap())
            })
            .collect();
        for (i, (hi, a)) in results.iter().enumerate() {
            assert!(
                a.force_error < 1e-7 * a.force.abs(),
                "step {hi}: estimate {:e} of {:e}",
                a.force_error,
                a.force
            );
            for (hj, b) in &results[i + 1..] {
                let apart = (a.force - b.force).abs();
                assert!(
                    apart <= a.force_error + b.force_error,
                    "steps {hi} and {hj}: {apart:e} apart, estimates {:e} + {:e}",
                    a.force_error,
                    b.force_error
                );
            }
        }
    }

    /// A 100 µm incompressible film on `base` (the README's).
    fn film(base: Base) -> Options {
        Options {
            layer: Some(Layer {
                thickness: 1e-4,
                base,
                poisson: 0.5,
            }),
            ..Options::default()
        }
    }

    /// The half-space solved at the step 0.2 (no tables).
    fn stepped() -> Options {
        Options {
            step: Some(0.2),
            ..Options::default()
        }
    }

    /// A coarse optimum found by a Newton step from the fine one (`candidate`) is the coarse
    /// grid's own, found by the search repeated (`repeated`): a step from the fine one that is
    /// not zero and below 1e-6; the same size to a small part of that step (what the size's
    /// estimate adds) plus the rounding-limited location (the layered cylinder's values are
    /// smooth in ℓ only to ~1e-9 relative: its grid changes with T = t/ℓ; both searches use
    /// the same five-point stencil); and the same force, stationary under load control, under
    /// displacement control moving with the location by |df/d ln l| (a few |f|) times it, each
    /// of the two good to the round-off floors `floors` of the values it is made of.
    fn assert_same_coarse_optimum(
        what: &str,
        control: Control,
        fine: &Search,
        candidate: &CoarseOptimum,
        repeated: &Search,
        floors: f64,
    ) {
        let step = (candidate.contact_size / fine.contact_size).ln();
        assert!(step != 0.0 && step.abs() < 1e-6, "{what}: step {step:e}");
        let noise = candidate.location_noise;
        let location = 1e-11 + noise + 0.05 * step.abs();
        let apart = (candidate.contact_size / repeated.contact_size).ln().abs();
        assert!(apart <= location, "{what}: {apart:e} (noise {noise:e})");
        let allowed = match control {
            Control::Load => 1e-14,
            Control::Displacement => 1e-14 + 5.0 * location,
        };
        assert!(
            (candidate.force - repeated.force).abs() <= allowed * fine.force.abs() + floors,
            "{what}: {candidate:?} {repeated:?}"
        );
    }

    /// The coarse grid's pull-off by one Newton step from the fine one is the coarse grid's
    /// own optimum found by the search repeated: the same force (to 1e-14 relative under load
    /// control, plus the round-off floor of a solved value) and the same size to 5 % of its
    /// distance to the fine grid's (the size's estimate) plus the rounding-limited location,
    /// on the half-space's table, on the solver (step given) and on a bonded film, under both
    /// controls.
    #[test]
    fn the_newton_step_finds_the_coarse_search_optimum() {
        let m = gel();
        for (indenter, options) in [
            (Indenter::Sphere, Options::default()),
            (Indenter::Sphere, stepped()),
            (Indenter::Sphere, film(Base::Bonded)),
            (Indenter::Cylinder, film(Base::Bonded)),
        ] {
            for control in [Control::Load, Control::Displacement] {
                let family = Family::new(indenter, &m, &options).unwrap();
                let fine = search(&family, control, None).unwrap();
                let coarse = family.coarse();
                let t = fine.contact_size.ln();
                let newton = coarse_by_newton(&coarse, control, t).unwrap().unwrap();
                let repeated = search(&coarse, control, Some(t)).unwrap();
                let what = format!("{indenter:?} {control:?} {:?}", options.layer);
                // each of the two a solved value (the Newton model's from the value at its
                // centre), good to its round-off floor: the search's `bound` for each, 1.5e-13
                // of f on the film's cylinder, whose two values differ by 1.2e-13 … 1.7e-13
                // (with the fine start moved within its tolerance)
                assert_same_coarse_optimum(
                    &what,
                    control,
                    &fine,
                    &newton,
                    &repeated,
                    2.0 * repeated.bound,
                );
            }
        }
    }

    /// The four 100 µm films (sphere and cylinder, bonded and sliding) and the half-space with
    /// a step given, each under both controls: `check(family, control, what)`.
    fn for_stencil_cases(mut check: impl FnMut(&Family, Control, &str)) {
        let m = gel();
        for (indenter, options) in [
            (Indenter::Sphere, film(Base::Bonded)),
            (Indenter::Cylinder, film(Base::Bonded)),
            (Indenter::Sphere, film(Base::Sliding)),
            (Indenter::Cylinder, film(Base::Sliding)),
            (Indenter::Sphere, stepped()),
        ] {
            for control in [Control::Load, Control::Displacement] {
                let family = Family::new(indenter, &m, &options).unwrap();
                let what = format!("{indenter:?} {control:?} {:?}", options.layer);
                check(&family, control, &what);
            }
        }
    }

    /// The fine search's minimum located on the scan grid and finished by one Newton step on
    /// the solver's grid ([`scan_located`]) is the minimum the solver's own search finds (its
    /// interpolant, the root of the five-point derivative and the bracket that confirms it):
    /// the same location within the two tolerances, and the same force to the round-off floors
    /// (plus `|df/d ln ℓ|` times the location under displacement control), on a bonded and a
    /// sliding film (sphere and cylinder) and on the half-space with a step given, under both
    /// controls; and the scan-grid location is the one taken.
    #[test]
    fn the_scan_grid_location_finds_the_solver_search_minimum() {
        let mut taken = 0;
        for_stencil_cases(|family, control, what| {
            let located = search_with(family, control, None, true).unwrap();
            let solver = search_with(family, control, None, false).unwrap();
            if located.size_tolerance != LOCATION_TOLERANCE {
                taken += 1;
            }
            let apart = (located.contact_size / solver.contact_size).ln().abs();
            let tolerance = located.size_tolerance + solver.size_tolerance;
            assert!(
                apart <= tolerance,
                "{what}: {apart:e} apart, tolerance {tolerance:e}"
            );
            let slope = match control {
                Control::Load => 0.0,
                Control::Displacement => 5.0 * tolerance,
            };
            assert!(
                (located.force - solver.force).abs()
                    <= slope * solver.force.abs() + located.bound + solver.bound,
                "{what}: {located:?} {solver:?}"
            );
        });
        // every case but those whose Newton start is exact to the tolerance's resolution
        assert!(
            taken >= 8,
            "the scan-grid location was taken {taken} times of 10"
        );
    }

    /// Where the fine search kept its [`Stencil`], the values at the minimum from it are the
    /// solver's there: the force (the quartic through the stencil's loads) within its `bound`
    /// plus the solved value's round-off floor, the indentation within 1e-13 relative (the
    /// rounding of the values; the quartic's remainder bound is far below), the slope
    /// `df/d ln ℓ` within 1e-6 relative of a central difference of two solves (whose own
    /// truncation is ~1e-8); and the coarse grid's optimum from its differences to the stencil
    /// ([`coarse_by_difference`]) is the coarse grid's own, found by the search repeated, as in
    /// [`the_newton_step_finds_the_coarse_search_optimum`]. On four films and the half-space
    /// with a step, under both controls.
    #[test]
    fn the_stencil_gives_the_solved_values_and_the_coarse_optimum() {
        let mut kept = 0;
        for_stencil_cases(|family, control, what| {
            let fine = search(family, control, None).unwrap();
            let Some(stencil) = fine.stencil else {
                return;
            };
            kept += 1;
            let l = fine.contact_size;
            let solved = finish(family, control, l.ln(), 0.0).unwrap();
            assert!(
                (fine.force - solved.force).abs() <= fine.bound + solved.bound,
                "{what}: {fine:?} {solved:?}"
            );
            let (_, d) = family.load_and_indentation(l).unwrap();
            let (d_stencil, _) = stencil.at_minimum(&stencil.indentation);
            assert!(
                (d_stencil - d).abs() <= 1e-13 * d.abs(),
                "{what}: {d_stencil:e} {d:e}"
            );
            let eta: f64 = 1e-4;
            let central = (family.load(l * eta.exp(), false).unwrap()
                - family.load(l * (-eta).exp(), false).unwrap())
                / (2.0 * eta);
            let slope = stencil.derivatives_at_minimum(&stencil.load)[0];
            assert!(
                (slope - central).abs() <= 1e-6 * fine.force.abs(),
                "{what}: {slope:e} {central:e}"
            );
            let coarse = family.coarse();
            let by_difference = coarse_by_difference(&coarse, control, &stencil, (fine.force, d))
                .unwrap()
                .unwrap();
            let repeated = search(&coarse, control, Some(l.ln())).unwrap();
            // the force built from more rounded values: the fine force (within its `bound`)
            // plus the difference of a coarse and a fine value (each within its floor)
            assert_same_coarse_optimum(
                what,
                control,
                &fine,
                &by_difference,
                &repeated,
                2.0 * (fine.bound + repeated.bound),
            );
        });
        assert!(kept >= 8, "the stencil was kept {kept} times of 10");
    }
}
