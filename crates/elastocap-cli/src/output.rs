//! Writing results.
//!
//! * Standard output: every byte goes through [`write_stdout`] (or [`outln!`]), which returns
//!   the io error instead of panicking; `main` ends quietly with status 141 when the chain of an
//!   error holds a broken pipe (`elastocap similarity | head -1`). SIGPIPE itself is left
//!   ignored, as Rust sets it, so that a closed socket never kills the process.
//! * Files: [`Outputs::plan`] checks every output path of a command before any computation
//!   (exists without `--force`, a directory, a missing or unwritable directory, the same file
//!   twice), and [`Outputs::commit`] writes all of them or none: every temporary file first,
//!   then the renames.
//! * CSV ([`csv_document`]) and numbers in CSV ([`num`]).

use anyhow::{bail, Context, Result};
use elastocap_figures::plot::Chart;
use std::fs::{self, File, OpenOptions};
use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// What a command printed while [`capture`] ran it: standard output's bytes and standard
/// error's lines (notes and warnings).
#[derive(Debug, Default)]
pub struct Captured {
    /// The bytes the command wrote to standard output.
    pub stdout: Vec<u8>,
    /// The lines the command wrote to standard error (without the newline).
    pub stderr: Vec<String>,
}

thread_local! {
    /// The capture of this thread (`elastocap serve` runs a command on a blocking thread and
    /// sends what it printed); `None`: the process's standard streams.
    static CAPTURE: std::cell::RefCell<Option<Captured>> = const { std::cell::RefCell::new(None) };
}

/// Runs `f` with this thread's standard output and standard error redirected into a buffer
/// (what [`write_stdout`] and [`errln!`] write), and returns its result with what it printed.
/// The command itself is unchanged: the CLI and `elastocap serve` run the same code.
pub fn capture<R>(f: impl FnOnce() -> R) -> (R, Captured) {
    struct Reset;
    impl Drop for Reset {
        fn drop(&mut self) {
            CAPTURE.with(|c| c.borrow_mut().take());
        }
    }
    CAPTURE.with(|c| *c.borrow_mut() = Some(Captured::default()));
    let reset = Reset;
    let r = f();
    let captured = CAPTURE.with(|c| c.borrow_mut().take()).unwrap_or_default();
    drop(reset);
    (r, captured)
}

/// Whether this thread is being captured (no progress bars then).
fn capturing() -> bool {
    CAPTURE.with(|c| c.borrow().is_some())
}

/// Writes `bytes` to standard output and flushes; a closed pipe is returned as an error
/// (`io::ErrorKind::BrokenPipe`), never a panic. Under [`capture`], appends to the buffer.
pub fn write_stdout(bytes: &[u8]) -> io::Result<()> {
    let captured = CAPTURE.with(|c| match c.borrow_mut().as_mut() {
        Some(c) => {
            c.stdout.extend_from_slice(bytes);
            true
        }
        None => false,
    });
    if captured {
        return Ok(());
    }
    let mut out = io::stdout().lock();
    out.write_all(bytes)?;
    out.flush()
}

/// Writes one line to standard error (a note or a warning); under [`capture`], to the buffer.
pub fn write_stderr_line(line: String) {
    let line = CAPTURE.with(|c| match c.borrow_mut().as_mut() {
        Some(c) => {
            c.stderr.push(line);
            None
        }
        None => Some(line),
    });
    if let Some(line) = line {
        eprintln!("{line}");
    }
}

/// `eprintln!` through [`write_stderr_line`].
macro_rules! errln {
    ($($arg:tt)*) => {
        $crate::output::write_stderr_line(format!($($arg)*))
    };
}
pub(crate) use errln;

/// `println!` through [`write_stdout`]: evaluates to `io::Result<()>`, to be `?`-ed.
macro_rules! outln {
    ($($arg:tt)*) => {
        $crate::output::write_stdout(format!("{}\n", format_args!($($arg)*)).as_bytes())
    };
}
pub(crate) use outln;

/// Whether the chain of `e` holds a broken pipe (standard output closed by the reader).
pub fn is_broken_pipe(e: &anyhow::Error) -> bool {
    e.chain().any(|c| {
        c.downcast_ref::<io::Error>()
            .is_some_and(|io| io.kind() == io::ErrorKind::BrokenPipe)
    })
}

/// The exit status after a broken pipe: 128 + SIGPIPE (13), what a shell reports for a
/// process killed by SIGPIPE.
pub const BROKEN_PIPE_STATUS: i32 = 141;

/// One planned output file: the flag that named it and its path.
#[derive(Debug)]
struct Planned {
    flag: String,
    path: PathBuf,
}

/// The output files of one command: checked by [`Outputs::plan`] before any computation,
/// written by [`Outputs::commit`] all or none.
#[derive(Debug)]
pub struct Outputs {
    files: Vec<Planned>,
    force: bool,
}

impl Outputs {
    /// Checks each `(flag, path)` (`None`: the flag was not given): the path is not empty, not
    /// the same as another output, not a directory, not an existing file unless `force` (and
    /// then a regular file), and its directory exists and is writable (a probe file is
    /// created and removed). Errors name the flag.
    pub fn plan(files: &[(&str, Option<&Path>)], force: bool) -> Result<Outputs> {
        let mut planned: Vec<Planned> = Vec::new();
        for &(flag, path) in files {
            let Some(path) = path else { continue };
            if planned.iter().any(|p| p.path == path) {
                bail!(
                    "invalid {flag} {}: the same file as another output of the command",
                    path.display()
                );
            }
            check_file(flag, path, force)?;
            planned.push(Planned {
                flag: flag.to_string(),
                path: path.to_path_buf(),
            });
        }
        Ok(Outputs {
            files: planned,
            force,
        })
    }

    /// Writes the planned files, `contents` giving each one's bytes (every planned path
    /// exactly once): every temporary file (`.NAME.PID.tmp` beside its target) first, then
    /// the renames. If a temporary file cannot be written, or a target appeared meanwhile
    /// (without `force`), every temporary file is removed and nothing is written.
    pub fn commit(&self, contents: &[(&Path, &[u8])]) -> Result<()> {
        let mut jobs: Vec<(&Planned, &[u8], PathBuf)> = Vec::new();
        for p in &self.files {
            let Some(&(_, bytes)) = contents.iter().find(|(path, _)| *path == p.path) else {
                bail!(
                    "internal error: no contents for {} {}",
                    p.flag,
                    p.path.display()
                );
            };
            jobs.push((p, bytes, temp_path(&p.path, "tmp")));
        }
        if let Some((path, _)) = contents
            .iter()
            .find(|(path, _)| !self.files.iter().any(|p| p.path == *path))
        {
            bail!("internal error: {} was not planned", path.display());
        }
        let remove_all = |jobs: &[(&Planned, &[u8], PathBuf)]| {
            for (_, _, tmp) in jobs {
                let _ = fs::remove_file(tmp);
            }
        };
        for (i, (p, bytes, tmp)) in jobs.iter().enumerate() {
            let written = (|| -> io::Result<()> {
                let mut f = File::create(tmp)?;
                f.write_all(bytes)?;
                f.sync_all()
            })();
            if let Err(e) = written {
                remove_all(&jobs[..=i]);
                return Err(e).with_context(|| {
                    format!("invalid {} {}: cannot write", p.flag, p.path.display())
                });
            }
        }
        if !self.force {
            if let Some((p, _, _)) = jobs.iter().find(|(p, _, _)| p.path.exists()) {
                remove_all(&jobs);
                bail!(
                    "invalid {} {}: file exists (pass --force to overwrite)",
                    p.flag,
                    p.path.display()
                );
            }
        }
        for (i, (p, _, tmp)) in jobs.iter().enumerate() {
            if let Err(e) = fs::rename(tmp, &p.path) {
                remove_all(&jobs[i..]);
                return Err(e).with_context(|| {
                    format!("invalid {} {}: cannot write", p.flag, p.path.display())
                });
            }
        }
        Ok(())
    }
}

/// `dir/.NAME.PID.ext` beside `path`.
fn temp_path(path: &Path, ext: &str) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    parent_dir(path).join(format!(".{name}.{}.{ext}", std::process::id()))
}

/// The directory of `path` (`.` for a bare name).
fn parent_dir(path: &Path) -> PathBuf {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// The path `-`: standard output by the usual convention, never a file of that name.
pub fn is_dash(path: &Path) -> bool {
    path.as_os_str() == "-"
}

/// An `--out` whose default is standard output: `-` names standard output, as leaving the
/// flag out does (`None`). Where standard output carries the JSON report instead (`json`),
/// `-` is refused with a message that says so.
pub fn stdout_dash(flag: &str, out: Option<PathBuf>, json: bool) -> Result<Option<PathBuf>> {
    match out {
        Some(path) if is_dash(&path) => {
            if json {
                bail!(
                    "invalid {flag} -: standard output carries the JSON report (--json); give \
                     the CSV a file name"
                );
            }
            Ok(None)
        }
        out => Ok(out),
    }
}

/// The checks of [`Outputs::plan`] for one file.
fn check_file(flag: &str, path: &Path, force: bool) -> Result<()> {
    if path.as_os_str().is_empty() {
        bail!("invalid {flag}: the path is empty");
    }
    if is_dash(path) {
        bail!(
            "invalid {flag} -: this output is not written to standard output (which carries the \
             command's report); give a file name (./- for a file named '-')"
        );
    }
    if path.is_dir() {
        bail!("invalid {flag} {}: is a directory", path.display());
    }
    if path.exists() {
        if !force {
            bail!(
                "invalid {flag} {}: file exists (pass --force to overwrite)",
                path.display()
            );
        }
        if !path.is_file() {
            bail!(
                "invalid {flag} {}: not a regular file (cannot be replaced)",
                path.display()
            );
        }
    }
    let dir = parent_dir(path);
    if !dir.is_dir() {
        bail!(
            "invalid {flag} {}: the directory {} does not exist",
            path.display(),
            dir.display()
        );
    }
    probe(path).with_context(|| {
        format!(
            "invalid {flag} {}: cannot write in the directory {}",
            path.display(),
            dir.display()
        )
    })
}

/// Creates and removes a probe file beside `path`: whether files can be written there.
fn probe(path: &Path) -> io::Result<()> {
    let probe = temp_path(path, "probe");
    OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&probe)?;
    fs::remove_file(&probe)
}

/// Checks an output directory before any computation (`figures --out DIR`): an existing path
/// must be a directory, and the directory (or its nearest existing ancestor, where it will be
/// created) must be writable.
pub fn check_output_dir(flag: &str, dir: &Path) -> Result<()> {
    if dir.as_os_str().is_empty() {
        bail!("invalid {flag}: the path is empty");
    }
    if dir.exists() && !dir.is_dir() {
        bail!(
            "invalid {flag} {}: must be a directory (a file of that name exists)",
            dir.display()
        );
    }
    let existing = dir
        .ancestors()
        .map(|a| {
            if a.as_os_str().is_empty() {
                Path::new(".")
            } else {
                a
            }
        })
        .find(|a| a.exists())
        .unwrap_or(Path::new("."));
    if !existing.is_dir() {
        bail!(
            "invalid {flag} {}: {} is not a directory",
            dir.display(),
            existing.display()
        );
    }
    probe(&existing.join("elastocap")).with_context(|| {
        format!(
            "invalid {flag} {}: cannot write in the directory {}",
            dir.display(),
            existing.display()
        )
    })
}

/// Formats a float for CSV/JSON-like text: shortest round-trip representation.
pub fn num(v: f64) -> String {
    if v.is_finite() {
        format!("{v:e}")
    } else if v.is_nan() {
        "nan".into()
    } else if v > 0.0 {
        "inf".into()
    } else {
        "-inf".into()
    }
}

/// A CSV document from a header and rows of numbers (or text cells).
pub fn csv_document(header: &[&str], rows: &[Vec<String>]) -> Result<Vec<u8>> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(header)?;
    for r in rows {
        w.write_record(r)?;
    }
    Ok(w.into_inner()?)
}

// ---------------------------------------------------------------------------------------------
// Plots (`--plot FILE.svg`): drawn with the public chart API of elastocap-figures.

/// The files of `--plot FILE.svg`: `FILE.svg` and `FILE.png` beside it.
pub struct PlotTarget {
    /// The SVG, as given.
    pub svg: PathBuf,
    /// The PNG beside it.
    pub png: PathBuf,
}

impl PlotTarget {
    /// Checks the name (an `.svg` file); `None` without `--plot`. The files themselves are
    /// checked by [`Outputs::plan`] ([`plot_files`]).
    pub fn new(path: Option<&Path>) -> Result<Option<Self>> {
        let Some(svg) = path else {
            return Ok(None);
        };
        let is_svg = svg
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("svg"));
        if !is_svg || svg.file_stem().is_none_or(|s| s.is_empty()) {
            bail!(
                "invalid --plot {}: must name an .svg file (the PNG is written beside it)",
                svg.display()
            );
        }
        Ok(Some(PlotTarget {
            svg: svg.to_path_buf(),
            png: svg.with_extension("png"),
        }))
    }

    /// Draws the chart: the SVG text and the PNG bytes.
    pub fn render(&self, chart: &Chart) -> Result<(String, Vec<u8>)> {
        chart
            .svg_and_png()
            .context("invalid --plot: drawing failed")
    }

    /// The note on standard error after the files are written.
    pub fn note(&self) {
        errln!(
            "note: wrote the plot to {} and {}",
            self.svg.display(),
            self.png.display()
        );
    }
}

/// The two `--plot` entries for [`Outputs::plan`] (`None` without `--plot`).
pub fn plot_files(plot: &Option<PlotTarget>) -> [(&'static str, Option<&Path>); 2] {
    [
        ("--plot", plot.as_ref().map(|t| t.svg.as_path())),
        ("--plot", plot.as_ref().map(|t| t.png.as_path())),
    ]
}

/// The `(path, bytes)` of a drawn plot (from [`PlotTarget::render`]) for [`Outputs::commit`];
/// empty without `--plot`.
pub fn plot_contents<'a>(
    plot: &'a Option<PlotTarget>,
    drawn: &'a Option<(String, Vec<u8>)>,
) -> Vec<(&'a Path, &'a [u8])> {
    match (plot, drawn) {
        (Some(t), Some((svg, png))) => vec![(t.svg.as_path(), svg.as_bytes()), (&t.png, png)],
        _ => Vec::new(),
    }
}

/// A progress bar on stderr for `len` items of `what` (e.g. `"S"`, `"omega"`), when stderr is
/// a terminal; `None` otherwise (scripts and pipes see nothing).
pub fn progress_bar(len: usize, what: &str) -> Option<indicatif::ProgressBar> {
    use std::io::IsTerminal;
    if capturing() || !std::io::stderr().is_terminal() {
        return None;
    }
    let b = indicatif::ProgressBar::new(len as u64);
    b.set_style(
        indicatif::ProgressStyle::with_template(&format!(
            "{{bar:40}} {{pos}}/{{len}} {what}  eta {{eta}}"
        ))
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    Some(b)
}

/// A bar whose length the computation reports with its progress, `(done, total)` (a curve
/// knows its number of points only once it has located its branches): [`progress_bar`]'s
/// conditions, and the same style.
pub fn progress_reporter(what: &str) -> Option<indicatif::ProgressBar> {
    progress_bar(0, what)
}

/// Moves a [`progress_reporter`] bar to `done` of `total`.
pub fn report_progress(bar: &Option<indicatif::ProgressBar>, done: usize, total: usize) {
    if let Some(b) = bar {
        b.set_length(total as u64);
        b.set_position(done as u64);
    }
}

/// A spinner on standard error while one long computation runs (not a set of points): only on
/// a terminal and not under [`capture`] (`elastocap serve`); cleared when dropped, an error's
/// early return included.
pub struct Spinner(Option<indicatif::ProgressBar>);

impl Drop for Spinner {
    fn drop(&mut self) {
        if let Some(s) = &self.0 {
            s.finish_and_clear();
        }
    }
}

/// Starts a [`Spinner`] showing `message` and the elapsed time.
pub fn spinner(message: &str) -> Spinner {
    use std::io::IsTerminal;
    if capturing() || !std::io::stderr().is_terminal() {
        return Spinner(None);
    }
    let s = indicatif::ProgressBar::new_spinner();
    s.set_style(
        indicatif::ProgressStyle::with_template("{spinner} {msg}  {elapsed}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_spinner()),
    );
    s.set_message(message.to_string());
    s.enable_steady_tick(std::time::Duration::from_millis(100));
    Spinner(Some(s))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn temp_dir(tag: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("elastocap-out-{}-{tag}", std::process::id()));
        let _ = fs::remove_dir_all(&d);
        fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn commit_writes_all_or_none() {
        let (a, b) = (temp_dir("a"), temp_dir("b"));
        let (x, y) = (a.join("x.csv"), b.join("y.csv"));
        let plan = [("--out", Some(x.as_path())), ("--plot", Some(y.as_path()))];
        // the second directory disappears between the plan and the commit
        let outputs = Outputs::plan(&plan, false).unwrap();
        fs::remove_dir_all(&b).unwrap();
        let err = outputs
            .commit(&[(&x, b"x".as_slice()), (&y, b"y".as_slice())])
            .unwrap_err();
        assert!(format!("{err:#}").starts_with("invalid --plot"), "{err:#}");
        assert_eq!(
            fs::read_dir(&a).unwrap().count(),
            0,
            "nothing left in {a:?}"
        );
        // both written
        fs::create_dir_all(&b).unwrap();
        let outputs = Outputs::plan(&plan, false).unwrap();
        outputs
            .commit(&[(&x, b"x".as_slice()), (&y, b"y".as_slice())])
            .unwrap();
        assert_eq!(fs::read(&x).unwrap(), b"x");
        assert_eq!(fs::read(&y).unwrap(), b"y");
        // a file that appeared meanwhile is not clobbered without force
        fs::remove_file(&y).unwrap();
        let outputs = Outputs::plan(&[("--out", Some(y.as_path()))], false).unwrap();
        fs::write(&y, "other").unwrap();
        assert!(outputs.commit(&[(&y, b"y".as_slice())]).is_err());
        assert_eq!(fs::read(&y).unwrap(), b"other");
        assert_eq!(fs::read_dir(&b).unwrap().count(), 1);
        let _ = (fs::remove_dir_all(&a), fs::remove_dir_all(&b));
    }

    #[test]
    fn capture_takes_what_a_command_prints_and_ends_with_it() {
        let (r, c) = capture(|| {
            outln!("one {}", 1).unwrap();
            write_stdout(b"two").unwrap();
            errln!("warning: {}", "three");
            7
        });
        assert_eq!(r, 7);
        assert_eq!(c.stdout, b"one 1\ntwo");
        assert_eq!(c.stderr, ["warning: three"]);
        assert!(!capturing());
        // a panic inside ends the capture too
        let caught = std::panic::catch_unwind(|| capture(|| panic!("boom")));
        assert!(caught.is_err());
        assert!(!capturing());
    }

    #[test]
    fn plan_refuses_the_same_file_twice() {
        let a = temp_dir("twice");
        let x = a.join("x.csv");
        let err =
            Outputs::plan(&[("--out", Some(&x)), ("--curve-out", Some(&x))], false).unwrap_err();
        assert!(err.to_string().contains("invalid --curve-out"), "{err}");
        let _ = fs::remove_dir_all(&a);
    }
}
