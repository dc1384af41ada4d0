//! Numeric data tables: a header line of column names and rows of numbers, as in a measured
//! load–contact-size file (read by [`crate::fit::read_fit_data`]).
//!
//! The format is CSV (read with the `csv` crate), comma-separated by default, also tab- or
//! semicolon-separated ([`Delimiter`]):
//!
//! * a UTF-8 byte-order mark before the header is skipped;
//! * a line whose first non-blank character is `#` is a comment, blank lines are skipped (both
//!   anywhere, also before the header);
//! * spaces around cells are trimmed; a cell may be quoted (`"1.5"`, also after spaces:
//!   `1, "2"`; `""` in a quoted cell is a quote), and a quoted cell is one cell even if it
//!   contains the delimiter (`"1,5"` is one cell, and not a number) or line ends;
//! * line ends `\n` or `\r\n`;
//! * column names are matched case-insensitively and trimmed; a header naming a requested
//!   column twice is an error; columns that are not requested are ignored (any text there);
//! * every requested cell must be a finite number (no `nan`, `inf`, empty cell), and a row
//!   shorter than the last requested column is an error; longer rows are allowed.
//!
//! Every error is an [`Error::InvalidData`] naming the source, the line (1-based, in the
//! original text, counting comment and blank lines) and, for a cell, the column (number and
//! name) and the offending text:
//!
//! ```
//! use elastocap::physical::table::{Column, DataTable, Delimiter};
//! let text = "# run 3\nload,contact_size\n1.0,2e-4\n2.0,\"1,5\"\n";
//! let table = DataTable::parse(text, "data.csv", Delimiter::Auto).unwrap();
//! let err = table
//!     .columns(&[Column::required("load"), Column::required("contact_size")])
//!     .unwrap_err();
//! assert!(err.to_string().starts_with(
//!     "invalid data.csv line 4, column contact_size: '1,5' is not a number"
//! ));
//! ```

use crate::error::{Error, Result};
use csv::{ReaderBuilder, StringRecord, Trim};

/// How the cells of a line are separated.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Delimiter {
    /// Chosen from the header line ([`Delimiter::sniff`]): tab, semicolon or comma.
    #[default]
    Auto,
    /// `,`
    Comma,
    /// A tab character (TSV).
    Tab,
    /// `;`
    Semicolon,
}

impl Delimiter {
    /// The delimiter of a header line: [`Tab`](Delimiter::Tab) if it has a tab and no comma,
    /// else [`Semicolon`](Delimiter::Semicolon) if it has a `;` and no comma, else
    /// [`Comma`](Delimiter::Comma). (A tab next to commas is taken as white space, as in a
    /// hand-aligned CSV file.)
    pub fn sniff(header: &str) -> Delimiter {
        let comma = header.contains(',');
        if header.contains('\t') && !comma {
            Delimiter::Tab
        } else if header.contains(';') && !comma {
            Delimiter::Semicolon
        } else {
            Delimiter::Comma
        }
    }

    /// The byte separating cells; `None` for [`Auto`](Delimiter::Auto).
    pub fn byte(self) -> Option<u8> {
        match self {
            Delimiter::Auto => None,
            Delimiter::Comma => Some(b','),
            Delimiter::Tab => Some(b'\t'),
            Delimiter::Semicolon => Some(b';'),
        }
    }
}

/// The values a column admits, beyond being finite.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Range {
    /// Any finite number.
    #[default]
    Finite,
    /// Finite and `> 0`.
    Positive,
    /// Finite and `>= 0`.
    NonNegative,
}

/// A column requested from a [`DataTable`]: its name, whether it must be present, and the values
/// it admits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Column<'a> {
    /// The name in the header (matched case-insensitively, trimmed).
    pub name: &'a str,
    /// Whether a header without this column is an error.
    pub required: bool,
    /// The values admitted.
    pub range: Range,
    /// Appended to the message of a cell this column does not admit (e.g. what the values
    /// mean and how to do without them).
    pub hint: Option<&'a str>,
}

impl<'a> Column<'a> {
    /// A column the header must have (any finite number).
    pub fn required(name: &'a str) -> Column<'a> {
        Column {
            name,
            required: true,
            range: Range::Finite,
            hint: None,
        }
    }

    /// A column the header may have (any finite number).
    pub fn optional(name: &'a str) -> Column<'a> {
        Column {
            name,
            required: false,
            range: Range::Finite,
            hint: None,
        }
    }

    /// The same column, admitting only values `> 0`.
    pub fn positive(self) -> Column<'a> {
        Column {
            range: Range::Positive,
            ..self
        }
    }

    /// The same column, admitting only values `>= 0`.
    pub fn non_negative(self) -> Column<'a> {
        Column {
            range: Range::NonNegative,
            ..self
        }
    }

    /// The same column, with a hint appended to its cell errors (`"…: 0 must be > 0; HINT"`).
    pub fn with_hint(self, hint: &'a str) -> Column<'a> {
        Column {
            hint: Some(hint),
            ..self
        }
    }
}

/// A parsed table (module docs): the header and the rows as text, each with its line number;
/// [`DataTable::columns`] converts the requested columns to numbers.
#[derive(Clone, Debug)]
pub struct DataTable {
    source_name: String,
    delimiter: Delimiter,
    header_line: usize,
    /// The header's names, trimmed, as written.
    header: Vec<String>,
    /// The header's names, trimmed and lower-case (for matching).
    keys: Vec<String>,
    rows: Vec<(usize, StringRecord)>,
}

/// The comment character.
const COMMENT: char = '#';

impl DataTable {
    /// Splits `text` into the header and the data rows (module docs). `name` names the source in
    /// the errors (e.g. the path the user typed). Errors: no header line (an empty file, or only
    /// comments and blank lines). A header without rows is a table of length 0.
    pub fn parse(text: &str, name: &str, delimiter: Delimiter) -> Result<DataTable> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let lines: Vec<&str> = text
            .split('\n')
            .map(|l| l.strip_suffix('\r').unwrap_or(l))
            .collect();
        let invalid = |line: Option<usize>, message: String| Error::InvalidData {
            source_name: name.to_string(),
            line,
            column: None,
            message,
        };
        let Some(header) = lines.iter().find(|l| !skipped(l)) else {
            return Err(invalid(None, "empty file (needs a header line)".into()));
        };
        let delimiter = match delimiter {
            Delimiter::Auto => Delimiter::sniff(header),
            d => d,
        };
        let (clean, starts, empty) = clean_lines(&lines, delimiter.byte().unwrap_or(b','));
        // The line of a record starting at byte `p`: the first non-empty line at or after `p`
        // (the reader's record position lies before the empty lines it skipped).
        let line_of = |p: usize| -> usize {
            let mut i = starts.partition_point(|&s| s < p);
            while i < empty.len() && empty[i] {
                i += 1;
            }
            (i + 1).min(empty.len())
        };
        let mut reader = ReaderBuilder::new()
            .has_headers(false)
            .flexible(true)
            .trim(Trim::All)
            .comment(Some(COMMENT as u8))
            .quoting(true)
            .delimiter(delimiter.byte().unwrap_or(b','))
            .from_reader(clean.as_bytes());
        let mut rows = Vec::new();
        let mut record = StringRecord::new();
        loop {
            let start = reader.position().byte() as usize;
            let more = reader.read_record(&mut record).map_err(|e| {
                let at = e.position().map_or(start, |p| p.byte() as usize);
                invalid(Some(line_of(at)), format!("unreadable: {e}"))
            })?;
            if !more {
                break;
            }
            let at = record.position().map_or(start, |p| p.byte() as usize);
            // a line of blanks only, e.g. `""`, is a blank line
            if record.iter().all(str::is_empty) && record.len() <= 1 {
                continue;
            }
            rows.push((line_of(at), record.clone()));
        }
        if rows.is_empty() {
            // e.g. only a quoted empty cell
            return Err(invalid(None, "empty file (needs a header line)".into()));
        }
        let (header_line, head) = rows.remove(0);
        let header: Vec<String> = head.iter().map(str::to_string).collect();
        let keys = header.iter().map(|h| h.to_lowercase()).collect();
        Ok(DataTable {
            source_name: name.to_string(),
            delimiter,
            header_line,
            header,
            keys,
            rows,
        })
    }

    /// The name of the source, as given to [`DataTable::parse`].
    pub fn source_name(&self) -> &str {
        &self.source_name
    }

    /// The delimiter used (never [`Delimiter::Auto`]).
    pub fn delimiter(&self) -> Delimiter {
        self.delimiter
    }

    /// The line of the header (1-based).
    pub fn header_line(&self) -> usize {
        self.header_line
    }

    /// The column names of the header, trimmed, as written.
    pub fn header(&self) -> &[String] {
        &self.header
    }

    /// The number of data rows.
    pub fn len(&self) -> usize {
        self.rows.len()
    }

    /// Whether there are no data rows.
    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// The line (1-based) of each data row.
    pub fn lines(&self) -> Vec<usize> {
        self.rows.iter().map(|(l, _)| *l).collect()
    }

    /// The index (0-based) of column `name` in the header (case-insensitive, trimmed), `None`
    /// if absent. Error: the header names it twice (the error gives both column numbers).
    pub fn column_index(&self, name: &str) -> Result<Option<usize>> {
        let key = name.trim().to_lowercase();
        let mut found = self.keys.iter().enumerate().filter(|(_, k)| **k == key);
        let first = found.next().map(|(i, _)| i);
        if let (Some(i), Some((j, _))) = (first, found.next()) {
            return Err(self.error(
                Some(self.header_line),
                None,
                format!(
                    "duplicate column {} in the header: columns {} ('{}') and {} ('{}')",
                    excerpt(&key),
                    i + 1,
                    excerpt(&self.header[i]),
                    j + 1,
                    excerpt(&self.header[j])
                ),
            ));
        }
        Ok(first)
    }

    /// The requested columns as numbers, in the order of `columns`: `None` for an optional
    /// column the header does not have. Errors (module docs): a required column missing (the
    /// message lists the missing and the found columns), a duplicate column, a row with too few
    /// cells, a cell that is empty, not a number, not finite or outside the column's
    /// [`Range`]. The rows are checked in order, each row's cells in the order of `columns`.
    pub fn columns(&self, columns: &[Column]) -> Result<Vec<Option<Vec<f64>>>> {
        let mut index = Vec::with_capacity(columns.len());
        for c in columns {
            index.push(self.column_index(c.name)?);
        }
        let missing: Vec<&str> = columns
            .iter()
            .zip(&index)
            .filter(|(c, i)| c.required && i.is_none())
            .map(|(c, _)| c.name)
            .collect();
        if !missing.is_empty() {
            let names = |required: bool| -> Vec<&str> {
                columns
                    .iter()
                    .filter(|c| c.required == required)
                    .map(|c| c.name)
                    .collect()
            };
            let mut needs = names(true).join(", ");
            let optional = names(false);
            if !optional.is_empty() {
                needs.push_str(" and optionally ");
                needs.push_str(&optional.join(", "));
            }
            let found = if self.header.iter().all(String::is_empty) {
                "no names".to_string()
            } else {
                let names: Vec<String> = self.header.iter().map(|h| excerpt(h)).collect();
                names.join(", ")
            };
            return Err(self.error(
                Some(self.header_line),
                None,
                format!(
                    "missing column {} in the header (found: {found}); needs {needs}",
                    missing.join(", ")
                ),
            ));
        }
        let need = index.iter().flatten().max().map_or(0, |i| i + 1);
        let mut out: Vec<Option<Vec<f64>>> = index
            .iter()
            .map(|i| i.map(|_| Vec::with_capacity(self.rows.len())))
            .collect();
        for (line, record) in &self.rows {
            if record.len() < need {
                let plural = if record.len() == 1 { "" } else { "s" };
                let hint = if record.iter().any(|c| c.contains('\n')) {
                    "; a quote not closed?"
                } else {
                    ""
                };
                return Err(self.error(
                    Some(*line),
                    None,
                    format!(
                        "{} cell{plural}, the header has {} columns (needs at least \
                         {need}{hint})",
                        record.len(),
                        self.header.len()
                    ),
                ));
            }
            for ((c, i), values) in columns.iter().zip(&index).zip(out.iter_mut()) {
                if let (Some(i), Some(values)) = (*i, values.as_mut()) {
                    let text = record.get(i).unwrap_or("");
                    let value = cell_value(text, c.range).map_err(|m| {
                        let m = match c.hint {
                            Some(h) => format!("{m}; {h}"),
                            None => m,
                        };
                        self.error(Some(*line), Some(i), m)
                    })?;
                    values.push(value);
                }
            }
        }
        Ok(out)
    }

    /// The text of column `column` (0-based) in every data row, trimmed (`""` where a row is
    /// too short): for a column of names, e.g. a `segment` column of `approach`/`retract`.
    pub fn cells(&self, column: usize) -> Vec<&str> {
        self.rows
            .iter()
            .map(|(_, r)| r.get(column).unwrap_or(""))
            .collect()
    }

    /// An [`Error::InvalidData`] of this table at `line` and, if given, the column of index
    /// `column` (0-based, named from the header). For checks by the caller of values that
    /// [`DataTable::columns`] returned (row `r` is at line `self.lines()[r]`).
    pub fn error(&self, line: Option<usize>, column: Option<usize>, message: String) -> Error {
        Error::InvalidData {
            source_name: self.source_name.clone(),
            line,
            column: column.map(|i| {
                let name = self.header.get(i).cloned().unwrap_or_default();
                (i + 1, name)
            }),
            message,
        }
    }
}

/// Whether a line outside a quoted cell is skipped: blank, or a comment.
fn skipped(line: &str) -> bool {
    let trimmed = line.trim_start();
    trimmed.is_empty() || trimmed.starts_with(COMMENT)
}

/// The text for the csv reader: one line per line of the original (so that its line numbers
/// stay those of the original), with the skipped lines (blank, comment) outside quoted cells
/// emptied, which the reader skips, and the blanks before a quote that opens a cell removed (so
/// that `1, "2"` is a quoted cell, as the reader recognises a quote only as a cell's first
/// character). Also the start of each line in it, and whether the line is empty.
fn clean_lines(lines: &[&str], delimiter: u8) -> (String, Vec<usize>, Vec<bool>) {
    let delimiter = delimiter as char;
    let mut clean = String::with_capacity(lines.iter().map(|l| l.len() + 1).sum());
    let mut starts = Vec::with_capacity(lines.len());
    let mut empty = Vec::with_capacity(lines.len());
    let mut quoted = false;
    for line in lines {
        starts.push(clean.len());
        if !quoted && skipped(line) {
            empty.push(true);
            clean.push('\n');
            continue;
        }
        empty.push(line.is_empty());
        // at the start of a cell (not inside a quoted one), with the blanks seen so far
        let mut cell_start = !quoted;
        let mut blanks = String::new();
        let mut chars = line.chars().peekable();
        while let Some(c) = chars.next() {
            if quoted {
                clean.push(c);
                if c == '"' {
                    if chars.peek() == Some(&'"') {
                        clean.push('"');
                        chars.next();
                    } else {
                        quoted = false;
                    }
                }
            } else if cell_start && c != delimiter && (c == ' ' || c == '\t') {
                blanks.push(c);
            } else if cell_start && c == '"' {
                blanks.clear();
                clean.push(c);
                quoted = true;
                cell_start = false;
            } else {
                clean.push_str(&blanks);
                blanks.clear();
                clean.push(c);
                cell_start = c == delimiter;
            }
        }
        clean.push_str(&blanks);
        clean.push('\n');
    }
    (clean, starts, empty)
}

/// `text` for a one-line message: control characters escaped (`\n`), at most 40 characters.
fn excerpt(text: &str) -> String {
    let short = match text.char_indices().nth(40) {
        Some((i, _)) => &text[..i],
        None => text,
    };
    let mut out = String::with_capacity(short.len());
    for c in short.chars() {
        if c.is_control() {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    if short.len() < text.len() {
        out.push_str("...");
    }
    out
}

/// The number in a cell, or the message why it is not admitted.
fn cell_value(text: &str, range: Range) -> std::result::Result<f64, String> {
    let expected = match range {
        Range::Finite => "a number",
        Range::Positive => "a number > 0",
        Range::NonNegative => "a number >= 0",
    };
    if text.is_empty() {
        return Err(format!("empty cell (expected {expected})"));
    }
    let Ok(v) = text.parse::<f64>() else {
        let hint = if text.contains('\n') {
            " (a quote not closed?)"
        } else if text.contains(',') {
            " (the decimal separator is a point)"
        } else {
            ""
        };
        return Err(format!("'{}' is not a number{hint}", excerpt(text)));
    };
    if !v.is_finite() {
        let must = match range {
            Range::Finite => "",
            Range::Positive => " (must be > 0)",
            Range::NonNegative => " (must be >= 0)",
        };
        return Err(format!("'{}' is not a finite number{must}", excerpt(text)));
    }
    match range {
        Range::Positive if v <= 0.0 => Err(format!("{} must be > 0", crate::format::exact(v))),
        Range::NonNegative if v < 0.0 => Err(format!("{} must be >= 0", crate::format::exact(v))),
        _ => Ok(v),
    }
}

/// Reads the requested columns of a table from `text` ([`DataTable::parse`], then
/// [`DataTable::columns`]).
pub fn read_columns(
    text: &str,
    name: &str,
    delimiter: Delimiter,
    columns: &[Column],
) -> Result<Vec<Option<Vec<f64>>>> {
    DataTable::parse(text, name, delimiter)?.columns(columns)
}
