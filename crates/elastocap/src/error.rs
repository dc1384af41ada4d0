//! The one error type of the library.

use thiserror::Error;

/// Everything that can go wrong in elastocap. Messages name the parameter and its valid range.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Error {
    /// An input is NaN, infinite or outside its supported range.
    #[error("invalid {name} = {v}: must be {range}", v = crate::format::exact(*.value))]
    InvalidParameter {
        /// The parameter, with its symbol and long name, e.g. `S (surface tension number)`.
        name: &'static str,
        /// The offending value.
        value: f64,
        /// The valid range, in words, e.g. `finite and in [1e-6, 1e6]`.
        range: String,
    },
    /// A named choice (e.g. a geometry) that is not one of the known ones.
    #[error("invalid {name} '{value}': must be one of {expected}")]
    InvalidName {
        /// The parameter, e.g. `geometry`.
        name: &'static str,
        /// What was given.
        value: String,
        /// The valid choices, comma-separated.
        expected: String,
    },
    /// The inputs are valid one by one but admit no solution (e.g. a load above the
    /// non-adhesive load would need A < 0).
    #[error("no solution: {0}")]
    NoSolution(String),
    /// Valid inputs whose derived quantities (e.g. the elastocapillary length `πγ/(2μ)`) lie
    /// beyond what the solver supports; the message names the inputs that caused it.
    #[error("beyond the supported range: {0}")]
    Unsupported(String),
    /// The discretised problem could not be solved (singular or non-finite system).
    #[error("numerical failure: {0}")]
    Numerical(String),
    /// Malformed input data, e.g. a data table ([`crate::physical::table`]): the message names
    /// the source, the line and the column, e.g.
    /// `invalid data.csv line 7, column contact_size: '1,5' is not a number (column 2)`.
    #[error(
        "invalid {source_name}{}: {message}{}",
        data_location(*.line, .column.as_ref()),
        data_column_number(.column.as_ref())
    )]
    InvalidData {
        /// Where the data come from, e.g. the path the user typed.
        source_name: String,
        /// The line (1-based, in the original text, counting comment and blank lines).
        line: Option<usize>,
        /// The column: its number (1-based) and its name in the header.
        column: Option<(usize, String)>,
        /// What is wrong, e.g. `'abc' is not a number`.
        message: String,
    },
}

/// `" line 7, column contact_size"` (the parts that are known) for [`Error::InvalidData`].
fn data_location(line: Option<usize>, column: Option<&(usize, String)>) -> String {
    let mut s = String::new();
    if let Some(l) = line {
        s.push_str(&format!(" line {l}"));
    }
    if let Some((_, name)) = column {
        s.push_str(if line.is_some() {
            ", column "
        } else {
            " column "
        });
        s.push_str(name);
    }
    s
}

/// `" (column 2)"` for [`Error::InvalidData`] with a column.
fn data_column_number(column: Option<&(usize, String)>) -> String {
    column.map_or(String::new(), |(n, _)| format!(" (column {n})"))
}

/// `Result` with [`Error`](enum@Error).
pub type Result<T> = std::result::Result<T, Error>;

/// Checks that `value` is finite and in `[lo, hi]`.
pub(crate) fn check_range(name: &'static str, value: f64, lo: f64, hi: f64) -> Result<f64> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(value)
    } else {
        Err(Error::InvalidParameter {
            name,
            value,
            range: format!(
                "finite and in [{}, {}]",
                crate::format::number(lo),
                crate::format::number(hi)
            ),
        })
    }
}
