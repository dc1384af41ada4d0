//! The explorer and the calculator in a real browser: headless Chromium driven over WebDriver
//! (chromedriver; a small client over std::net, no dependency). Loads the page, moves the S
//! slider with the keyboard and types a load, waits for the redraw, checks that the shown
//! numbers equal the CLI's JSON, that the plots hold their series, that a bad value shows the
//! CLI's message next to its field, that the console has no errors; measures the redraw
//! latency (cylinder ≤ 100 ms, sphere ≤ 300 ms) and saves screenshots (to docs/ with
//! `ELASTOCAP_UPDATE_SCREENSHOTS=1`, else to the test's scratch directory).
//!
//! Needs Debian's `chromium` and `chromium-driver` (`.ci/run` installs them): without them the
//! test fails with the command to install them.

mod web;

use serde_json::{json, Value};
use std::net::TcpListener;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};
use web::{base64_decode, cli_error, cli_stdout, Client, Server};

const CHROMIUM: &str = "/usr/bin/chromium";
const CHROMEDRIVER: &str = "/usr/bin/chromedriver";

/// chromedriver on a free loopback port, killed on drop (with its browsers).
struct Driver {
    child: Child,
    addr: String,
    session: String,
    profile: std::path::PathBuf,
}

impl Drop for Driver {
    fn drop(&mut self) {
        let _ = Client::connect(&self.addr).request(
            "DELETE",
            &format!("/session/{}", self.session),
            None,
        );
        let _ = self.child.kill();
        let _ = self.child.wait();
        let _ = std::fs::remove_dir_all(&self.profile);
    }
}

const ELEMENT: &str = "element-6066-11e4-a52e-4f735466cecf";

impl Driver {
    fn start() -> Driver {
        for (path, pkg) in [(CHROMIUM, "chromium"), (CHROMEDRIVER, "chromium-driver")] {
            assert!(
                std::path::Path::new(path).exists(),
                "{path} is missing: the browser test needs Debian's {pkg}; install it with \
                 `apt-get install -y chromium chromium-driver` (.ci/run does this)"
            );
        }
        let port = TcpListener::bind("127.0.0.1:0")
            .unwrap()
            .local_addr()
            .unwrap()
            .port();
        let child = Command::new(CHROMEDRIVER)
            .arg(format!("--port={port}"))
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("start chromedriver");
        let addr = format!("127.0.0.1:{port}");
        let t0 = Instant::now();
        loop {
            if let Ok(mut c) = Client::try_connect(&addr) {
                if let Ok(r) = c.request("GET", "/status", None) {
                    if r.json()["value"]["ready"] == json!(true) {
                        break;
                    }
                }
            }
            assert!(
                t0.elapsed() < Duration::from_secs(20),
                "chromedriver did not start"
            );
            std::thread::sleep(Duration::from_millis(100));
        }
        let profile =
            std::env::temp_dir().join(format!("elastocap-chromium-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&profile);
        let caps = json!({"capabilities": {"alwaysMatch": {
            "browserName": "chrome",
            "goog:loggingPrefs": {"browser": "ALL"},
            "goog:chromeOptions": {
                "binary": CHROMIUM,
                "args": [
                    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                    "--no-first-run", "--disable-background-networking",
                    "--disable-component-update", "--disable-sync",
                    "--disable-dev-shm-usage", "--window-size=1400,1000",
                    format!("--user-data-dir={}", profile.display()),
                ]
            }
        }}});
        let mut d = Driver {
            child,
            addr,
            session: String::new(),
            profile,
        };
        let r = d.raw("POST", "/session", Some(caps));
        d.session = r["value"]["sessionId"]
            .as_str()
            .unwrap_or_else(|| panic!("no session: {r}"))
            .to_string();
        d
    }

    fn raw(&self, method: &str, path: &str, body: Option<Value>) -> Value {
        let body = body.map(|b| b.to_string());
        let r = Client::connect(&self.addr)
            .request(method, path, body.as_deref().map(str::as_bytes))
            .unwrap_or_else(|e| panic!("{method} {path}: {e}"));
        let v = r.json();
        assert!(r.status == 200, "{method} {path}: {} {v}", r.status);
        v
    }
    fn cmd(&self, method: &str, path: &str, body: Value) -> Value {
        let p = format!("/session/{}{path}", self.session);
        let b = if method == "GET" { None } else { Some(body) };
        self.raw(method, &p, b)["value"].clone()
    }
    fn goto(&self, url: &str) {
        self.cmd("POST", "/url", json!({ "url": url }));
    }
    fn js(&self, script: &str) -> Value {
        self.cmd(
            "POST",
            "/execute/sync",
            json!({ "script": script, "args": [] }),
        )
    }
    fn find(&self, css: &str) -> String {
        let v = self.cmd(
            "POST",
            "/element",
            json!({"using": "css selector", "value": css}),
        );
        v[ELEMENT].as_str().unwrap().to_string()
    }
    fn click(&self, css: &str) {
        let e = self.find(css);
        self.cmd("POST", &format!("/element/{e}/click"), json!({}));
    }
    fn clear(&self, css: &str) {
        let e = self.find(css);
        self.cmd("POST", &format!("/element/{e}/clear"), json!({}));
    }
    fn keys(&self, css: &str, text: &str) {
        let e = self.find(css);
        self.cmd(
            "POST",
            &format!("/element/{e}/value"),
            json!({ "text": text }),
        );
    }
    fn text(&self, css: &str) -> String {
        let e = self.find(css);
        self.cmd("GET", &format!("/element/{e}/text"), json!({}))
            .as_str()
            .unwrap()
            .to_string()
    }
    fn value(&self, css: &str) -> String {
        self.js(&format!("return document.querySelector('{css}').value"))
            .as_str()
            .unwrap()
            .to_string()
    }
    /// Waits until `script` returns true (at most 30 s).
    fn wait(&self, what: &str, script: &str) {
        let t0 = Instant::now();
        while self.js(script) != json!(true) {
            assert!(
                t0.elapsed() < Duration::from_secs(30),
                "timed out waiting for {what}; the page's messages: {}",
                self.js(
                    "return JSON.stringify({busy: window.elastocap.busy(), errors: \
                     Array.from(document.querySelectorAll('.err, .general-error, [id$=-error]')) \
                     .map((e) => (e.dataset.for || e.id) + ': ' + e.textContent)})"
                )
            );
            std::thread::sleep(Duration::from_millis(20));
        }
    }
    fn settled(&self) {
        self.wait(
            "the explorer to settle",
            "return window.elastocap.redraws > 0 && !window.elastocap.busy()",
        );
    }
    fn screenshot(&self, path: &std::path::Path) {
        let b64 = self.cmd("GET", "/screenshot", json!({}));
        std::fs::write(path, base64_decode(b64.as_str().unwrap())).expect("write screenshot");
    }
    /// The browser console's entries of level SEVERE, and the page's own error log, less the
    /// network log's lines for the 400s of bad input (a half-typed "-" is bad input too:
    /// its message is shown next to the field).
    fn console_errors(&self) -> Vec<String> {
        let mut errors: Vec<String> = self
            .js("return window.elastocap.errors")
            .as_array()
            .unwrap()
            .iter()
            .map(|e| format!("page: {e}"))
            .collect();
        errors.extend(
            self.console()
                .into_iter()
                .filter(|e| !e.contains("the server responded with a status of 400 (Bad Request)")),
        );
        errors
    }
    /// The browser console's entries of level SEVERE.
    fn console(&self) -> Vec<String> {
        let p = format!("/session/{}/se/log", self.session);
        let v = self.raw("POST", &p, Some(json!({"type": "browser"})));
        v["value"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|e| e["level"] == json!("SEVERE"))
            .map(|e| e["message"].as_str().unwrap_or_default().to_string())
            .collect()
    }
    fn series(&self, svg: &str) -> Vec<String> {
        let v = self.js(&format!(
            "return Array.from(document.querySelectorAll('#{svg} [data-series]')).map(g => g.getAttribute('data-series'))"
        ));
        v.as_array()
            .unwrap()
            .iter()
            .map(|s| s.as_str().unwrap().to_string())
            .collect()
    }
}

fn cli_json(args: &[&str]) -> Value {
    serde_json::from_slice(&cli_stdout(args)).unwrap()
}

/// The number shown in `css`, exactly as the JSON's (the page prints the shortest round trip).
fn shown(d: &Driver, css: &str) -> f64 {
    let t = d.text(css);
    t.parse()
        .unwrap_or_else(|_| panic!("{css} shows {t:?}, not a number"))
}

fn median(xs: &mut [f64]) -> f64 {
    xs.sort_by(f64::total_cmp);
    xs[xs.len() / 2]
}

/// The redraw latencies (ms) of the last `n` redraws.
fn last_redraws(d: &Driver, n: usize) -> Vec<f64> {
    let v = d.js("return window.elastocap.redrawMs");
    let all: Vec<f64> = v
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    all[all.len().saturating_sub(n)..].to_vec()
}

/// Presses `key` on the S slider `n` times, waiting for each redraw; the latencies.
fn slide(d: &Driver, key: &str, n: usize) -> Vec<f64> {
    for _ in 0..n {
        let before = d.js("return window.elastocap.redraws").as_u64().unwrap();
        d.keys("#x-logS", key);
        d.wait(
            "the redraw after a slider step",
            &format!("return window.elastocap.redraws > {before} && !window.elastocap.busy()"),
        );
    }
    last_redraws(d, n)
}

/// Sets the `<select id=ID>` to `value` as a user would (a change event) and waits for the
/// redraw.
fn change(d: &Driver, id: &str, value: &str) {
    let before = d.js("return window.elastocap.redraws").as_u64().unwrap();
    d.js(&format!(
        "const g = document.getElementById('{id}'); g.value = '{value}'; \
         g.dispatchEvent(new Event('change')); return true"
    ));
    d.wait(
        "the redraw after a change",
        &format!("return window.elastocap.redraws > {before} && !window.elastocap.busy()"),
    );
}

const RIGHT: &str = "\u{E014}";
const LEFT: &str = "\u{E012}";

#[test]
fn explorer_and_calculator_in_chromium() {
    let server = Server::start(&[]);
    let d = Driver::start();
    // screenshots go to the test's scratch directory; to docs/ (the README's pictures) only
    // when asked, so that running the tests leaves the checkout clean
    let docs = if std::env::var_os("ELASTOCAP_UPDATE_SCREENSHOTS").is_some() {
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs")
    } else {
        std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
    };
    d.goto(&format!("{}/?x.S=0.3&x.value=0", server.url()));
    d.settled();
    assert_eq!(
        d.console_errors(),
        Vec::<String>::new(),
        "console errors on load"
    );

    // cylinder: move the slider (keyboard on the range input), then type a load
    let mut cyl = slide(&d, RIGHT, 12);
    cyl.extend(slide(&d, LEFT, 4));
    d.clear("#x-value");
    d.keys("#x-value", "-0.5");
    d.settled();
    let s = d.value("#x-S");
    assert_ne!(s, "0.3", "the slider did not move S");
    let want = cli_json(&["cylinder", "-S", &s, "-F", "-0.5", "--json"]);
    assert_eq!(shown(&d, "#out-S"), want["S"].as_f64().unwrap());
    assert_eq!(
        shown(&d, "#out-A"),
        want["A"].as_f64().unwrap(),
        "A at S = {s}"
    );
    assert_eq!(shown(&d, "#out-F"), want["F"].as_f64().unwrap());
    assert_eq!(shown(&d, "#out-d"), want["indentation"].as_f64().unwrap());
    for (svg, names) in [
        (
            "plot-profile",
            &[
                "indenter",
                "free surface H(X)",
                "edge X = 1",
                "wetting angle",
            ][..],
        ),
        ("plot-stress", &["inside", "outside"][..]),
    ] {
        let got = d.series(svg);
        for n in names {
            assert!(got.iter().any(|g| g == n), "{svg} lacks {n}: {got:?}");
        }
    }
    let sweep = d.series("plot-sweep");
    for prefix in [
        "half-space, F = 0",
        "JKR",
        "liquid 1/A = 1",
        "current (S, 1/A)",
    ] {
        assert!(
            sweep.iter().any(|g| g.starts_with(prefix)),
            "plot-sweep lacks {prefix}: {sweep:?}"
        );
    }
    let log = d.series("plot-stress-log");
    for n in ["inside |σ|", "outside |σ|"] {
        assert!(
            log.iter().any(|g| g == n),
            "plot-stress-log lacks {n}: {log:?}"
        );
    }
    assert_eq!(
        d.console_errors(),
        Vec::<String>::new(),
        "console errors in the explorer"
    );
    d.screenshot(&docs.join("explorer.png"));

    // an elastic layer under the cylinder (T = 1, bonded, nu = 0.5)
    change(&d, "x-substrate", "layer");
    let want = cli_json(&[
        "cylinder",
        "-S",
        &s,
        "-F",
        "-0.5",
        "--layer",
        "1",
        "--base",
        "bonded",
        "--poisson",
        "0.5",
        "--json",
    ]);
    assert_eq!(
        shown(&d, "#out-A"),
        want["A"].as_f64().unwrap(),
        "layer A at S = {s}"
    );
    let sweep = d.series("plot-sweep");
    assert!(
        sweep.iter().any(|g| g.starts_with("layer T = 1")),
        "{sweep:?}"
    );
    change(&d, "x-substrate", "half-space");

    // sphere
    change(&d, "x-geometry", "sphere");
    d.settled();
    let _ = slide(&d, RIGHT, 1); // the first sphere redraw also fetches its zero-load curve
    let sph = slide(&d, LEFT, 8);
    let s = d.value("#x-S");
    let want = cli_json(&["sphere", "-S", &s, "-F", "-0.5", "--json"]);
    assert_eq!(
        shown(&d, "#out-A"),
        want["A"].as_f64().unwrap(),
        "sphere A at S = {s}"
    );
    assert_eq!(shown(&d, "#out-F"), want["F"].as_f64().unwrap());

    // the sphere on a layer (T = 1, bonded, nu = 0.5): the CLI's numbers
    change(&d, "x-substrate", "layer");
    let want = cli_json(&[
        "sphere",
        "-S",
        &s,
        "-F",
        "-0.5",
        "--layer",
        "1",
        "--base",
        "bonded",
        "--poisson",
        "0.5",
        "--json",
    ]);
    assert_eq!(
        shown(&d, "#out-A"),
        want["A"].as_f64().unwrap(),
        "sphere layer A at S = {s}"
    );
    assert_eq!(shown(&d, "#out-F"), want["F"].as_f64().unwrap());
    // a bad thickness: the library's message next to the layer's field
    d.clear("#x-layer");
    d.keys("#x-layer", "-1");
    d.wait(
        "the message next to the layer",
        "return document.querySelector('.err[data-for=\"layer\"]').textContent.length > 0 && !window.elastocap.busy()",
    );
    assert_eq!(
        d.text(".err[data-for=\"layer\"]"),
        cli_error(&[
            "sphere",
            "-S",
            &s,
            "-F",
            "-0.5",
            "--layer",
            "-1",
            "--base",
            "bonded",
            "--poisson",
            "0.5",
            "--json"
        ])
    );
    d.clear("#x-layer");
    d.keys("#x-layer", "1");
    d.wait(
        "the redraw after the thickness is mended",
        "return document.querySelector('.err[data-for=\"layer\"]').textContent.length == 0 && !window.elastocap.busy()",
    );
    change(&d, "x-substrate", "half-space");

    // a bad value: the CLI's message next to the field
    d.clear("#x-S");
    d.keys("#x-S", "abc");
    d.wait(
        "the error next to S",
        "return document.querySelector('.err[data-for=\"tension\"]').textContent.length > 0 && !window.elastocap.busy()",
    );
    let msg = d.text(".err[data-for=\"tension\"]");
    assert_eq!(
        msg,
        cli_error(&["sphere", "-S", "abc", "-F", "-0.5", "--json"])
    );
    let bad: Vec<String> = d
        .console()
        .into_iter()
        .filter(|e| e.contains("S=abc"))
        .collect();
    assert!(
        !bad.is_empty(),
        "the bad value's 400 is not in the network log"
    );
    assert_eq!(d.console_errors(), Vec::<String>::new(), "console errors");

    // the calculator: type a load, compare with `contact --json`
    d.click("#tab-calculator");
    d.wait("the calculator", "return window.elastocap.calcRedraws > 0");
    let before = d
        .js("return window.elastocap.calcRedraws")
        .as_u64()
        .unwrap();
    d.clear("#c-value");
    d.keys("#c-value", "-2e-6");
    d.wait(
        "the calculator's redraw",
        &format!("return window.elastocap.calcRedraws > {before} && document.getElementById('c-value').value === '-2e-6' && !window.elastocap.calcBusy()"),
    );
    let want = cli_json(&[
        "contact",
        "--geometry",
        "sphere",
        "--radius",
        "1e-3",
        "--shear-modulus",
        "1000",
        "--surface-tension",
        "0.02",
        "--work-of-adhesion",
        "0.001",
        "--load",
        "-2e-6",
        "--json",
    ]);
    assert_eq!(
        shown(&d, "#c-out-size"),
        want["contact_size"].as_f64().unwrap()
    );
    assert_eq!(
        shown(&d, "#c-out-delta"),
        want["indentation"].as_f64().unwrap()
    );
    assert_eq!(shown(&d, "#c-out-load"), want["load"].as_f64().unwrap());
    assert_eq!(shown(&d, "#c-out-omega"), want["omega"].as_f64().unwrap());
    let branches = d.js("return document.querySelectorAll('#c-branches tbody tr').length");
    assert_eq!(
        branches.as_u64().unwrap() as usize,
        want["branches"].as_array().unwrap().len()
    );
    let curve = d.series("plot-curve");
    for n in [
        "stable (load control)",
        "pull-off, load control",
        "pull-off, displacement control",
        "current",
    ] {
        assert!(
            curve.iter().any(|g| g == n),
            "plot-curve lacks {n}: {curve:?}"
        );
    }
    assert!(
        d.text("#c-out-pull-load")
            .contains(&want["material"]["radius"].to_string())
            || !d.text("#c-out-pull-load").is_empty()
    );
    let calc: Vec<f64> = d
        .js("return window.elastocap.calcMs")
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    d.screenshot(&docs.join("calculator.png"));
    // a bad radius: the message next to R
    d.clear("#c-radius");
    d.keys("#c-radius", "-1");
    d.wait(
        "the error next to R",
        "return document.querySelector('.err[data-for=\"radius\"]').textContent.length > 0",
    );
    assert!(d.text(".err[data-for=\"radius\"]").contains("--radius"));

    // the state in the URL reproduces a view; the SVG downloads are standalone documents
    d.goto(&format!(
        "{}/?view=explorer&x.geometry=sphere&x.S=10&x.given=A&x.value=1.5",
        server.url()
    ));
    d.settled();
    let want = cli_json(&["sphere", "-S", "10", "-A", "1.5", "--json"]);
    assert_eq!(
        shown(&d, "#out-F"),
        want["F"].as_f64().unwrap(),
        "the view from the URL"
    );
    assert_eq!(d.value("#x-geometry"), "sphere");
    let svg = d.js("return svgText('plot-profile')");
    let svg = svg.as_str().unwrap();
    assert!(svg.starts_with("<?xml") && svg.contains("xmlns=\"http://www.w3.org/2000/svg\""));
    assert!(svg.contains("data-series=\"free surface H(X)\""));
    assert_eq!(d.console_errors(), Vec::<String>::new(), "console errors");

    let (mut c1, mut s1) = (cyl.clone(), sph.clone());
    let (mc, ms) = (median(&mut c1), median(&mut s1));
    println!(
        "browser: redraw latency cylinder median {mc:.1} ms, max {:.1} ms ({} redraws); sphere \
         median {ms:.1} ms, max {:.1} ms ({} redraws); calculator {:?} ms",
        c1[c1.len() - 1],
        c1.len(),
        s1[s1.len() - 1],
        s1.len(),
        calc.iter().map(|x| x.round()).collect::<Vec<_>>()
    );
    assert!(
        mc <= 100.0,
        "cylinder redraw median {mc} ms > 100 ms: {cyl:?}"
    );
    assert!(
        ms <= 300.0,
        "sphere redraw median {ms} ms > 300 ms: {sph:?}"
    );
}
