//! Numbers in messages, as people write them: `0.6`, `1e-6`, `2.5e+08` → `2.5e8`, with at most
//! the digits that matter.

/// `v` with up to 6 significant digits: plain decimals in `[1e-3, 1e6)`, otherwise `m e x`
/// (e.g. `1e-6`, `6.64487e9`); trailing zeros removed.
pub fn number(v: f64) -> String {
    significant(v, 6)
}

/// `v` with up to `digits` significant digits (see [`number`]).
pub fn significant(v: f64, digits: usize) -> String {
    if !v.is_finite() {
        return if v.is_nan() {
            "NaN".into()
        } else if v > 0.0 {
            "inf".into()
        } else {
            "-inf".into()
        };
    }
    if v == 0.0 {
        return "0".into();
    }
    let digits = digits.max(1);
    let a = v.abs();
    if (1e-3..1e6).contains(&a) {
        let e = a.log10().floor() as i32;
        let decimals = (digits as i32 - 1 - e).max(0) as usize;
        let s = format!("{v:.decimals$}");
        trim(&s)
    } else {
        let s = format!("{v:.prec$e}", prec = digits - 1);
        match s.split_once('e') {
            Some((m, e)) => format!("{}e{e}", trim(m)),
            None => s,
        }
    }
}

/// `v` exactly (the shortest representation that reads back as `v`), as people write it:
/// plain decimals for `1e-4 ≤ |v| < 1e6` (`0.3`, `-1`, `250000`) and for whole numbers below
/// `1e15` (`2000000`, a count `1000001`), otherwise the exponent form (`1e-6`, `1e300`,
/// `6.644867773e9`). The CLI's messages use the same form; ranges are written with
/// [`number`] (`[1e-6, 1e6]`).
pub fn exact(v: f64) -> String {
    let a = v.abs();
    if !v.is_finite() {
        significant(v, 1)
    } else if a == 0.0 || (1e-4..1e6).contains(&a) || (v.fract() == 0.0 && a < 1e15) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

fn trim(s: &str) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_as_people_write_them() {
        assert_eq!(number(0.6), "0.6");
        assert_eq!(number(0.05), "0.05");
        assert_eq!(number(1e-6), "1e-6");
        assert_eq!(number(1e6), "1e6");
        assert_eq!(number(6644867773.0), "6.64487e9");
        assert_eq!(number(-3.0), "-3");
        assert_eq!(number(1e300), "1e300");
        assert_eq!(number(123.456789), "123.457");
        assert_eq!(number(f64::NAN), "NaN");
        assert_eq!(number(0.0), "0");
        assert_eq!(exact(1e300), "1e300");
        assert_eq!(exact(0.3), "0.3");
        assert_eq!(exact(-1.0), "-1");
        assert_eq!(exact(1e-7), "1e-7");
        assert_eq!(exact(6644867773.0), "6644867773");
        assert_eq!(exact(6644867773.5), "6.6448677735e9");
        assert_eq!(exact(1e6), "1000000");
        assert_eq!(exact(1e15), "1e15");
        assert_eq!(exact(2.5e6), "2500000");
        assert_eq!(exact(2.5e-7), "2.5e-7");
        assert_eq!(exact(0.05), "0.05");
        assert_eq!(exact(f64::INFINITY), "inf");
    }
}
