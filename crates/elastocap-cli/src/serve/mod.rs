//! `elastocap serve`: a local HTTP server with the explorer page and a JSON API that mirrors
//! the CLI.
//!
//! The API runs the CLI itself: `GET /api/v1/cylinder?S=0.3&F=0` becomes the argument list
//! `elastocap cylinder --tension=0.3 --load=0 --json`, parsed by the same clap structs
//! ([`crate::Cli`]) and run by the same handler ([`crate::run`]) with its standard output
//! captured ([`crate::output::capture`]); so the response's body is byte for byte what the
//! command prints, and the two cannot diverge. The notes and warnings the command writes to
//! standard error travel in the header `x-elastocap-messages` (a JSON array of strings,
//! ASCII-escaped).
//!
//! Safety: each command has an allow-list of flags ([`ENDPOINTS`]); no flag that reads or
//! writes a file (`--out`, `--profile`, `--plot`, `fit`'s data) is reachable; the number of
//! points a request may ask for is capped; bodies and queries are limited in size; each solve
//! runs on a blocking thread under a bounded semaphore and a time limit, inside
//! `catch_unwind`. Bad input is a 400 with the CLI's own one-line message.

use crate::output::{capture, Captured};
use axum::body::Bytes;
use axum::extract::{DefaultBodyLimit, Path, RawQuery, State};
use axum::http::{header, HeaderValue, Method, StatusCode};
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use axum::Router;
use clap::{Args, CommandFactory, Parser};
use std::net::{IpAddr, SocketAddr};
use std::sync::Arc;
use std::time::Duration;
use tokio::sync::Semaphore;

/// The page, its script and its style, embedded in the binary (no CDN, no npm).
const INDEX_HTML: &str = include_str!("assets/index.html");
const APP_JS: &str = include_str!("assets/app.js");
const STYLE_CSS: &str = include_str!("assets/style.css");

/// Largest request body (POST), bytes.
pub const BODY_LIMIT: usize = 64 * 1024;
/// Largest query string, bytes.
pub const QUERY_LIMIT: usize = 8 * 1024;

/// `elastocap serve`.
#[derive(Args, Debug, Clone)]
pub struct ServeArgs {
    /// Port to listen on (0: any free port; the address is printed on the first line).
    #[arg(long, default_value_t = 8080)]
    pub port: u16,
    /// Address to bind. The default serves this machine only; another address (e.g. 0.0.0.0)
    /// lets anyone who can reach it use the solver, and is warned about.
    #[arg(long, default_value = "127.0.0.1")]
    pub host: String,
    /// Open the page in the default browser (xdg-open / open).
    #[arg(long)]
    pub open: bool,
    /// Solver time limit of one request, in seconds.
    #[arg(long = "time-limit", value_name = "SECONDS", default_value_t = 20.0,
          value_parser = crate::args::parse_positive)]
    pub time_limit: f64,
    /// Largest number of solves running at once (default: the number of cores); further
    /// requests wait for a free slot, at most the time limit.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=256))]
    pub jobs: Option<u32>,
}

/// One API endpoint: its path under `/api/v1/`, the CLI's command words, the query keys it
/// accepts (the long flag names, without dashes; one-letter keys are the short flags), and
/// the caps on counts.
pub struct Endpoint {
    /// Path under `/api/v1/`.
    pub path: &'static str,
    /// The command words of the CLI (`["sweep", "cylinder"]`).
    pub words: &'static [&'static str],
    /// The allowed long flag names.
    pub keys: &'static [&'static str],
    /// What the endpoint returns: the command's standard output, or the profile CSV.
    pub kind: Kind,
}

/// What an endpoint returns.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// The command's standard output (with `--json` where the command has it).
    Stdout,
    /// The profile CSV that `--profile FILE` writes (cylinder and sphere).
    Profile,
}

const SOLVE: &[&str] = &[
    "tension", "adhesion", "load", "layer", "base", "poisson", "points", "step",
];
const SWEEP: &[&str] = &[
    "adhesion",
    "load",
    "layer",
    "base",
    "poisson",
    "tension-min",
    "tension-max",
    "points",
    "step",
];
const CONTACT: &[&str] = &[
    "geometry",
    "radius",
    "shear-modulus",
    "youngs-modulus",
    "poisson",
    "surface-tension",
    "work-of-adhesion",
    "reference-length",
    "step",
    "thickness",
    "base",
    "load",
    "contact-size",
];
const PULLOFF: &[&str] = &[
    "geometry",
    "radius",
    "shear-modulus",
    "youngs-modulus",
    "poisson",
    "surface-tension",
    "work-of-adhesion",
    "reference-length",
    "step",
    "thickness",
    "base",
    "control",
];
const CURVE: &[&str] = &[
    "geometry",
    "radius",
    "shear-modulus",
    "youngs-modulus",
    "poisson",
    "surface-tension",
    "work-of-adhesion",
    "reference-length",
    "step",
    "thickness",
    "base",
    "points",
    "size-min",
    "size-max",
];

/// Every endpoint of the API (`GET /api/v1` lists them).
pub const ENDPOINTS: &[Endpoint] = &[
    Endpoint {
        path: "cylinder",
        words: &["cylinder"],
        keys: SOLVE,
        kind: Kind::Stdout,
    },
    Endpoint {
        path: "sphere",
        words: &["sphere"],
        keys: SOLVE,
        kind: Kind::Stdout,
    },
    Endpoint {
        path: "cylinder/profile",
        words: &["cylinder"],
        keys: SOLVE,
        kind: Kind::Profile,
    },
    Endpoint {
        path: "sphere/profile",
        words: &["sphere"],
        keys: SOLVE,
        kind: Kind::Profile,
    },
    Endpoint {
        path: "sweep/cylinder",
        words: &["sweep", "cylinder"],
        keys: SWEEP,
        kind: Kind::Stdout,
    },
    Endpoint {
        path: "sweep/sphere",
        words: &["sweep", "sphere"],
        keys: SWEEP,
        kind: Kind::Stdout,
    },
    Endpoint {
        path: "contact",
        words: &["contact"],
        keys: CONTACT,
        kind: Kind::Stdout,
    },
    Endpoint {
        path: "pulloff",
        words: &["pulloff"],
        keys: PULLOFF,
        kind: Kind::Stdout,
    },
    Endpoint {
        path: "curve",
        words: &["curve"],
        keys: CURVE,
        kind: Kind::Stdout,
    },
    Endpoint {
        path: "pulloff-sweep",
        words: &["pulloff-sweep"],
        keys: &[
            "geometry",
            "control",
            "omega-min",
            "omega-max",
            "points",
            "reference-ratio",
            "thickness-ratio",
            "base",
            "poisson",
            "step",
        ],
        kind: Kind::Stdout,
    },
    Endpoint {
        path: "similarity",
        words: &["similarity"],
        keys: &["at"],
        kind: Kind::Stdout,
    },
    Endpoint {
        path: "collapse",
        words: &["collapse"],
        keys: &[
            "tension", "load", "geometry", "zeta-min", "zeta-max", "points",
        ],
        kind: Kind::Stdout,
    },
    Endpoint {
        path: "schema",
        words: &["schema"],
        keys: &["name"],
        kind: Kind::Stdout,
    },
];

/// The caps on counts a request may ask for (`points` of each command, `at` of similarity):
/// bounded work per request, whatever the CLI allows.
fn count_cap(endpoint: &Endpoint, key: &str) -> Option<usize> {
    match (endpoint.words[0], key) {
        ("pulloff-sweep", "points") => Some(50),
        ("sweep", "points") => Some(400),
        ("curve", "points") => Some(1001),
        (_, "points") => Some(5001),
        ("similarity", "at") => Some(1000),
        _ => None,
    }
}

/// A client error: status and the one-line message (the CLI's words).
#[derive(Debug)]
pub struct ApiError {
    /// The HTTP status.
    pub status: StatusCode,
    /// The message.
    pub message: String,
}

impl ApiError {
    fn new(status: StatusCode, message: impl Into<String>) -> Self {
        ApiError {
            status,
            message: message.into(),
        }
    }
    fn bad(message: impl Into<String>) -> Self {
        Self::new(StatusCode::BAD_REQUEST, message)
    }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        let body = serde_json::json!({ "error": self.message, "status": self.status.as_u16() });
        let mut r = (self.status, body.to_string()).into_response();
        r.headers_mut().insert(
            header::CONTENT_TYPE,
            HeaderValue::from_static("application/json"),
        );
        r
    }
}

/// Decodes the `%XX` escapes of a query component (invalid escapes are kept as they are). A `+`
/// stays a plus sign (`S=1e+3`): no value of the CLI holds a space (write `%20` if one must).
fn percent_decode(s: &str) -> Result<String, ApiError> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            b'%' if i + 2 < b.len() => {
                let hex = std::str::from_utf8(&b[i + 1..i + 3]).ok();
                match hex.and_then(|h| u8::from_str_radix(h, 16).ok()) {
                    Some(v) => {
                        out.push(v);
                        i += 2;
                    }
                    None => out.push(b'%'),
                }
            }
            c => out.push(c),
        }
        i += 1;
    }
    String::from_utf8(out).map_err(|_| ApiError::bad("invalid query: not UTF-8 after decoding"))
}

/// The `(key, value)` pairs of a query string, in order.
pub fn query_pairs(query: &str) -> Result<Vec<(String, String)>, ApiError> {
    let mut pairs = Vec::new();
    for part in query.split('&').filter(|p| !p.is_empty()) {
        let (k, v) = part.split_once('=').unwrap_or((part, ""));
        pairs.push((percent_decode(k)?, percent_decode(v)?));
    }
    Ok(pairs)
}

/// The `(key, value)` pairs of a JSON body: an object of numbers, strings, booleans (flags)
/// and arrays of numbers (comma-joined, e.g. similarity's `at`).
pub fn body_pairs(body: &[u8]) -> Result<Vec<(String, String)>, ApiError> {
    if body.iter().all(|b| b.is_ascii_whitespace()) {
        return Ok(Vec::new());
    }
    let v: serde_json::Value = serde_json::from_slice(body)
        .map_err(|e| ApiError::bad(format!("invalid JSON body: {e}")))?;
    let serde_json::Value::Object(map) = v else {
        return Err(ApiError::bad(
            "invalid JSON body: must be an object of flags, e.g. {\"S\": 0.3, \"F\": 0}",
        ));
    };
    let scalar = |k: &str, v: &serde_json::Value| -> Result<String, ApiError> {
        match v {
            serde_json::Value::Number(n) => Ok(n.to_string()),
            serde_json::Value::String(s) => Ok(s.clone()),
            serde_json::Value::Bool(b) => Ok(b.to_string()),
            _ => Err(ApiError::bad(format!(
                "invalid JSON body: '{k}' must be a number, a string or a boolean"
            ))),
        }
    };
    let mut pairs = Vec::new();
    for (k, v) in &map {
        let value = match v {
            serde_json::Value::Array(items) => items
                .iter()
                .map(|i| scalar(k, i))
                .collect::<Result<Vec<_>, _>>()?
                .join(","),
            v => scalar(k, v)?,
        };
        pairs.push((k.clone(), value));
    }
    Ok(pairs)
}

/// The CLI's clap command (built once).
fn cli_command() -> &'static clap::Command {
    static CMD: std::sync::OnceLock<clap::Command> = std::sync::OnceLock::new();
    CMD.get_or_init(|| {
        let mut c = crate::Cli::command();
        c.build();
        c
    })
}

/// The clap subcommand of `words`.
fn subcommand(words: &[&str]) -> &'static clap::Command {
    let mut c = cli_command();
    for w in words {
        c = c
            .find_subcommand(w)
            .unwrap_or_else(|| panic!("the endpoint's command '{w}' exists"));
    }
    c
}

/// Turns the request's pairs into the CLI's argument list for `endpoint`: each key must be
/// one of the endpoint's flags (a one-letter key is the short flag, e.g. `S`); a value goes
/// as `--flag=value`, a boolean flag as `--flag` when true; `--json` is added where the
/// command has it.
pub fn arguments(endpoint: &Endpoint, pairs: &[(String, String)]) -> Result<Vec<String>, ApiError> {
    let cmd = subcommand(endpoint.words);
    let mut argv: Vec<String> = std::iter::once("elastocap")
        .chain(endpoint.words.iter().copied())
        .map(String::from)
        .collect();
    let allowed = || {
        endpoint
            .keys
            .iter()
            .map(|k| {
                let a = cmd.get_arguments().find(|a| a.get_long() == Some(k));
                match a.and_then(|a| a.get_short()) {
                    Some(s) => format!("{k} ({s})"),
                    None => k.to_string(),
                }
            })
            .collect::<Vec<_>>()
            .join(", ")
    };
    for (key, value) in pairs {
        if key == "json" {
            // always on where the command has it
            continue;
        }
        // a flag by its long or short name, or a positional argument by its id
        let name = |a: &clap::Arg| -> String {
            match a.get_long() {
                Some(l) => l.to_string(),
                None => a.get_id().to_string(),
            }
        };
        let arg = cmd.get_arguments().find(|a| {
            a.get_long() == Some(key.as_str())
                || (key.chars().count() == 1 && a.get_short() == key.chars().next())
                || (a.is_positional() && a.get_id() == key.as_str())
        });
        let Some(arg) = arg.filter(|a| endpoint.keys.contains(&name(a).as_str())) else {
            return Err(ApiError::bad(format!(
                "invalid key '{key}' for /api/v1/{}: must be one of {}",
                endpoint.path,
                allowed()
            )));
        };
        let long = name(arg);
        let long = long.as_str();
        if let Some(cap) = count_cap(endpoint, long) {
            let n = if long == "at" {
                value.split(',').count()
            } else {
                value.trim().parse::<usize>().unwrap_or(0)
            };
            if n > cap {
                return Err(ApiError::bad(format!(
                    "invalid {long} {}: at most {cap} through the API",
                    value.trim()
                )));
            }
        }
        if matches!(arg.get_action(), clap::ArgAction::SetTrue) {
            match value.as_str() {
                "" | "true" | "1" => argv.push(format!("--{long}")),
                "false" | "0" => {}
                v => {
                    return Err(ApiError::bad(format!(
                        "invalid {long} '{v}': a flag is true or false"
                    )))
                }
            }
        } else if arg.is_positional() {
            if value.starts_with('-') {
                return Err(ApiError::bad(format!(
                    "invalid {long} '{value}': must not start with '-'"
                )));
            }
            argv.push(value.clone());
        } else {
            argv.push(format!("--{long}={value}"));
        }
    }
    if endpoint.kind == Kind::Stdout && cmd.get_arguments().any(|a| a.get_long() == Some("json")) {
        argv.push("--json".into());
    }
    Ok(argv)
}

/// The one-line message of a clap error, as `elastocap` prints it (up to the usage).
pub fn clap_error_line(e: &clap::Error) -> String {
    let text = e.render().to_string();
    let line: Vec<&str> = text
        .lines()
        .take_while(|l| !l.starts_with("Usage:") && !l.starts_with("For more"))
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect();
    line.join(" ")
}

/// The result of one request: the body and the messages, or an error.
pub type Outcome = Result<Captured, ApiError>;

/// Parses `argv` and runs it, capturing the output; panics are caught (a 500 without
/// details: a bug, never the client's input).
pub fn execute(kind: Kind, argv: Vec<String>) -> Outcome {
    let cli = crate::Cli::try_parse_from(&argv).map_err(|e| {
        let line = clap_error_line(&e);
        ApiError::bad(line.strip_prefix("error: ").unwrap_or(&line))
    })?;
    let run = std::panic::AssertUnwindSafe(move || match kind {
        Kind::Stdout => crate::run(cli),
        Kind::Profile => match cli.command {
            crate::Command::Cylinder(crate::Scaled(a)) => {
                crate::dimensionless::profile(elastocap::Indenter::Cylinder, a)
            }
            crate::Command::Sphere(crate::Scaled(a)) => {
                crate::dimensionless::profile(elastocap::Indenter::Sphere, a)
            }
            _ => Err(anyhow::anyhow!(
                "internal error: no profile for this command"
            )),
        },
    });
    let (result, captured) = capture(|| std::panic::catch_unwind(run));
    match result {
        Ok(Ok(())) => Ok(captured),
        Ok(Err(e)) => Err(ApiError::bad(format!("{e:#}").replace('\n', " "))),
        Err(_) => Err(ApiError::new(
            StatusCode::INTERNAL_SERVER_ERROR,
            "internal error: the solver panicked (a bug: please report the request)",
        )),
    }
}

/// Shared state: the solver slots and the time limit.
#[derive(Clone)]
struct AppState {
    slots: Arc<Semaphore>,
    time_limit: Duration,
}

/// `x-elastocap-messages`: the lines as a JSON array with every non-ASCII character escaped.
fn messages_header(lines: &[String]) -> Option<HeaderValue> {
    if lines.is_empty() {
        return None;
    }
    let json = serde_json::to_string(lines).ok()?;
    let mut ascii = String::with_capacity(json.len());
    for c in json.chars() {
        if c.is_ascii() && !c.is_ascii_control() {
            ascii.push(c);
        } else {
            let mut buf = [0u16; 2];
            for u in c.encode_utf16(&mut buf) {
                ascii.push_str(&format!("\\u{u:04x}"));
            }
        }
    }
    HeaderValue::from_str(&ascii).ok()
}

/// Runs one API request on a blocking thread under a slot and the time limit.
async fn solve(
    state: &AppState,
    endpoint: &'static Endpoint,
    pairs: Vec<(String, String)>,
) -> Response {
    let argv = match arguments(endpoint, &pairs) {
        Ok(a) => a,
        Err(e) => return e.into_response(),
    };
    let limit = state.time_limit;
    let permit = match tokio::time::timeout(limit, state.slots.clone().acquire_owned()).await {
        Ok(Ok(p)) => p,
        _ => {
            return ApiError::new(
                StatusCode::SERVICE_UNAVAILABLE,
                "busy: every solver slot stayed taken for the time limit; try again",
            )
            .into_response()
        }
    };
    let kind = endpoint.kind;
    let task = tokio::task::spawn_blocking(move || {
        // the slot is held until the solve ends, even after a timeout
        let _permit = permit;
        execute(kind, argv)
    });
    let outcome = match tokio::time::timeout(limit, task).await {
        Ok(Ok(outcome)) => outcome,
        Ok(Err(_)) => Err(ApiError::new(
            StatusCode::INTERNAL_SERVER_ERROR,
            "internal error: the solver task failed",
        )),
        Err(_) => Err(ApiError::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            format!(
                "invalid request: the solve exceeds the time limit of {} s (ask for fewer points \
                 or a coarser --step)",
                crate::args::human(limit.as_secs_f64())
            ),
        )),
    };
    match outcome {
        Ok(c) => {
            let ctype = if c.stdout.first() == Some(&b'{') || c.stdout.first() == Some(&b'[') {
                "application/json"
            } else if endpoint.kind == Kind::Profile || c.stdout.contains(&b',') {
                "text/csv; charset=utf-8"
            } else {
                "text/plain; charset=utf-8"
            };
            let mut r = (StatusCode::OK, c.stdout).into_response();
            let h = r.headers_mut();
            h.insert(header::CONTENT_TYPE, HeaderValue::from_static(ctype));
            h.insert(header::CACHE_CONTROL, HeaderValue::from_static("no-store"));
            if let Some(m) = messages_header(&c.stderr) {
                h.insert("x-elastocap-messages", m);
            }
            r
        }
        Err(e) => {
            let mut r = e.into_response();
            r.headers_mut()
                .insert(header::CACHE_CONTROL, HeaderValue::from_static("no-store"));
            r
        }
    }
}

/// `GET|POST /api/v1/*path`.
async fn api(
    State(state): State<AppState>,
    method: Method,
    Path(path): Path<String>,
    RawQuery(query): RawQuery,
    body: Bytes,
) -> Response {
    let Some(endpoint) = ENDPOINTS.iter().find(|e| e.path == path) else {
        let names: Vec<&str> = ENDPOINTS.iter().map(|e| e.path).collect();
        return ApiError::new(
            StatusCode::NOT_FOUND,
            format!(
                "no endpoint /api/v1/{path}: must be one of {}",
                names.join(", ")
            ),
        )
        .into_response();
    };
    let query = query.unwrap_or_default();
    if query.len() > QUERY_LIMIT {
        return ApiError::new(
            StatusCode::URI_TOO_LONG,
            format!("invalid query: longer than {QUERY_LIMIT} bytes"),
        )
        .into_response();
    }
    let mut pairs = match query_pairs(&query) {
        Ok(p) => p,
        Err(e) => return e.into_response(),
    };
    if method == Method::POST {
        match body_pairs(&body) {
            Ok(p) => pairs.extend(p),
            Err(e) => return e.into_response(),
        }
    }
    solve(&state, endpoint, pairs).await
}

/// `GET /api/v1`: the endpoints and their keys.
async fn api_index() -> Response {
    let list: Vec<serde_json::Value> = ENDPOINTS
        .iter()
        .map(|e| {
            serde_json::json!({
                "path": format!("/api/v1/{}", e.path),
                "command": e.words.join(" "),
                "keys": e.keys,
                "returns": match e.kind { Kind::Stdout => "the command's standard output (--json where it has it)", Kind::Profile => "the CSV that --profile FILE writes" },
            })
        })
        .collect();
    let mut r = serde_json::json!({ "endpoints": list })
        .to_string()
        .into_response();
    r.headers_mut().insert(
        header::CONTENT_TYPE,
        HeaderValue::from_static("application/json"),
    );
    r
}

fn asset(ctype: &'static str, body: &'static str) -> Response {
    let mut r = body.into_response();
    let h = r.headers_mut();
    h.insert(header::CONTENT_TYPE, HeaderValue::from_static(ctype));
    h.insert(header::CACHE_CONTROL, HeaderValue::from_static("no-cache"));
    h.insert(
        "content-security-policy",
        HeaderValue::from_static(
            "default-src 'self'; img-src 'self' data: blob:; style-src 'self'; script-src 'self'",
        ),
    );
    h.insert(
        "x-content-type-options",
        HeaderValue::from_static("nosniff"),
    );
    r
}

/// The router of the page and the API.
fn router(state: AppState) -> Router {
    Router::new()
        .route(
            "/",
            get(|| async { asset("text/html; charset=utf-8", INDEX_HTML) }),
        )
        .route(
            "/app.js",
            get(|| async { asset("text/javascript; charset=utf-8", APP_JS) }),
        )
        .route(
            "/style.css",
            get(|| async { asset("text/css; charset=utf-8", STYLE_CSS) }),
        )
        .route("/api/v1", get(api_index))
        .route("/api/v1/", get(api_index))
        .route("/api/v1/{*path}", get(api).post(api))
        .fallback(|| async {
            ApiError::new(
                StatusCode::NOT_FOUND,
                "not found: the page is /, the API /api/v1",
            )
        })
        .layer(DefaultBodyLimit::max(BODY_LIMIT))
        .with_state(state)
}

/// Whether `host` is a loopback address (or `localhost`).
fn is_loopback(host: &str) -> bool {
    host == "localhost" || host.parse::<IpAddr>().is_ok_and(|ip| ip.is_loopback())
}

/// `elastocap serve`: binds, prints `elastocap serve: http://HOST:PORT/` on the first line of
/// standard output, and serves until killed.
pub fn serve(args: ServeArgs) -> anyhow::Result<()> {
    use anyhow::Context;
    let ip: IpAddr = if args.host == "localhost" {
        IpAddr::from([127, 0, 0, 1])
    } else {
        args.host.parse().map_err(|_| {
            anyhow::anyhow!(
                "invalid --host {}: must be an IP address (e.g. 127.0.0.1, ::1, 0.0.0.0) or \
                 localhost",
                args.host
            )
        })?
    };
    if !is_loopback(&args.host) {
        crate::output::errln!(
            "warning: serving on {ip}, not a loopback address: anyone who can reach it can use \
             the solver (there is no authentication)"
        );
    }
    let jobs = args.jobs.map(|j| j as usize).unwrap_or_else(|| {
        std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(2)
    });
    let state = AppState {
        slots: Arc::new(Semaphore::new(jobs)),
        time_limit: Duration::from_secs_f64(args.time_limit),
    };
    let rt = tokio::runtime::Builder::new_multi_thread()
        .enable_io()
        .enable_time()
        .max_blocking_threads(jobs + 2)
        .build()
        .context("cannot start the server's runtime")?;
    rt.block_on(async move {
        let listener = tokio::net::TcpListener::bind(SocketAddr::new(ip, args.port))
            .await
            .with_context(|| format!("invalid --port {}: cannot listen on {ip}", args.port))?;
        let addr = listener.local_addr()?;
        let url = if addr.ip().is_unspecified() {
            format!("http://127.0.0.1:{}/", addr.port())
        } else {
            format!("http://{addr}/")
        };
        crate::output::outln!("elastocap serve: {url}")?;
        if args.open {
            open_browser(&url);
        }
        axum::serve(listener, router(state))
            .await
            .context("the server stopped")
    })
}

/// Opens `url` in the desktop's browser; a note when it cannot.
fn open_browser(url: &str) {
    let opener = if cfg!(target_os = "macos") {
        "open"
    } else {
        "xdg-open"
    };
    if std::process::Command::new(opener)
        .arg(url)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .is_err()
    {
        crate::output::errln!("note: cannot run {opener}; open {url} in a browser");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_allowed_key_is_a_flag_of_its_command() {
        for e in ENDPOINTS {
            let cmd = subcommand(e.words);
            for k in e.keys {
                assert!(
                    cmd.get_arguments().any(|a| a.get_long() == Some(k) || (a.is_positional() && a.get_id() == *k)),
                    "{} has no --{k}",
                    e.path
                );
            }
            for forbidden in ["out", "profile", "plot", "force", "threads", "data"] {
                assert!(
                    !e.keys.contains(&forbidden),
                    "{} allows {forbidden}",
                    e.path
                );
            }
        }
    }

    #[test]
    fn queries_become_cli_arguments() {
        let e = &ENDPOINTS[0];
        let pairs = query_pairs("S=0.3&F=-1e-2&layer=2&base=sliding").unwrap();
        assert_eq!(
            arguments(e, &pairs).unwrap(),
            [
                "elastocap",
                "cylinder",
                "--tension=0.3",
                "--load=-1e-2",
                "--layer=2",
                "--base=sliding",
                "--json"
            ]
        );
        let bad = query_pairs("S=0.3&profile=/etc/passwd").unwrap();
        assert!(arguments(e, &bad)
            .unwrap_err()
            .message
            .contains("invalid key 'profile'"));
        assert_eq!(percent_decode("a%2Cb+c%zz%4%20").unwrap(), "a,b+c%zz%4 ");
    }
}
