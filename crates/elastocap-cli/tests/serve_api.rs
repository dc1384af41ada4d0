//! `elastocap serve`'s API against a server on an ephemeral loopback port: the bytes of every
//! command equal the CLI's, POST equals GET, bad input is a 400 with the CLI's message, no
//! file-system flag is reachable, a bounded fuzz of malformed and extreme requests never gets a
//! 5xx nor kills the server, and a bounded load test (throughput, latency percentiles, memory).

mod web;

use std::time::{Duration, Instant};
use web::{cli_error, cli_stdout, Client, Server};

/// `(API target, CLI arguments)`: the same request both ways.
const SAME: &[(&str, &[&str])] = &[
    (
        "/api/v1/cylinder?S=0.3&F=0",
        &["cylinder", "-S", "0.3", "-F", "0", "--json"],
    ),
    (
        "/api/v1/cylinder?tension=1e-3&adhesion=2.5",
        &["cylinder", "-S", "1e-3", "-A", "2.5", "--json"],
    ),
    (
        "/api/v1/cylinder?S=0.3&F=0.5&layer=2&base=sliding&poisson=0.3",
        &[
            "cylinder", "-S", "0.3", "-F", "0.5", "--layer", "2", "--base", "sliding",
            "--poisson", "0.3", "--json",
        ],
    ),
    (
        "/api/v1/sphere?S=0.3&F=0",
        &["sphere", "-S", "0.3", "-F", "0", "--json"],
    ),
    (
        "/api/v1/sphere?S=10&A=0.5&step=0.25",
        &["sphere", "-S", "10", "-A", "0.5", "--step", "0.25", "--json"],
    ),
    (
        "/api/v1/contact?geometry=sphere&radius=1e-3&shear-modulus=1000&surface-tension=0.02&work-of-adhesion=0.03&load=0",
        &[
            "contact", "--geometry", "sphere", "--radius", "1e-3", "--shear-modulus", "1000",
            "--surface-tension", "0.02", "--work-of-adhesion", "0.03", "--load", "0", "--json",
        ],
    ),
    (
        "/api/v1/contact?geometry=cylinder&radius=1e-3&youngs-modulus=3e3&poisson=0.45&surface-tension=0.02&work-of-adhesion=0.03&contact-size=2e-4",
        &[
            "contact", "--geometry", "cylinder", "--radius", "1e-3", "--youngs-modulus", "3e3",
            "--poisson", "0.45", "--surface-tension", "0.02", "--work-of-adhesion", "0.03",
            "--contact-size", "2e-4", "--json",
        ],
    ),
    (
        "/api/v1/pulloff?geometry=sphere&radius=1e-3&shear-modulus=1000&surface-tension=0.02&work-of-adhesion=0.03&control=displacement",
        &[
            "pulloff", "--geometry", "sphere", "--radius", "1e-3", "--shear-modulus", "1000",
            "--surface-tension", "0.02", "--work-of-adhesion", "0.03", "--control",
            "displacement", "--json",
        ],
    ),
    (
        "/api/v1/curve?geometry=cylinder&radius=1e-3&shear-modulus=1000&surface-tension=0.02&work-of-adhesion=0.03&points=21",
        &[
            "curve", "--geometry", "cylinder", "--radius", "1e-3", "--shear-modulus", "1000",
            "--surface-tension", "0.02", "--work-of-adhesion", "0.03", "--points", "21",
        ],
    ),
    (
        "/api/v1/similarity?at=1e-3,1,1e3",
        &["similarity", "--at", "1e-3,1,1e3", "--json"],
    ),
    ("/api/v1/similarity", &["similarity", "--json"]),
    (
        "/api/v1/collapse?S=1e-3&points=11",
        &["collapse", "-S", "1e-3", "--points", "11", "--json"],
    ),
    (
        "/api/v1/sweep/cylinder?F=0&tension-min=1e-2&tension-max=1e2&points=5",
        &[
            "sweep", "cylinder", "-F", "0", "--tension-min", "1e-2", "--tension-max", "1e2",
            "--points", "5",
        ],
    ),
    (
        "/api/v1/pulloff-sweep?geometry=cylinder&thickness-ratio=0.5&base=sliding&poisson=0.3&omega-min=1e-2&omega-max=1&points=2",
        &[
            "pulloff-sweep", "--geometry", "cylinder", "--thickness-ratio", "0.5", "--base",
            "sliding", "--poisson", "0.3", "--omega-min", "1e-2", "--omega-max", "1",
            "--points", "2",
        ],
    ),
    ("/api/v1/schema?name=contact", &["schema", "contact"]),
];

#[test]
fn api_mirrors_the_cli() {
    let server = Server::start(&[]);
    let mut c = Client::connect(&server.addr);
    for (target, args) in SAME {
        let r = c.get(target);
        assert_eq!(r.status, 200, "{target}: {}", r.text());
        let expected = cli_stdout(args);
        assert!(
            r.body == expected,
            "{target} differs from `elastocap {}`:\n{}\n---\n{}",
            args.join(" "),
            r.text(),
            String::from_utf8_lossy(&expected)
        );
    }
    println!("api: {} commands byte-identical to the CLI", SAME.len());

    // the profile endpoint: the bytes `--profile FILE` writes
    let dir = std::env::temp_dir().join(format!("elastocap-serve-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("p.csv");
    cli_stdout(&[
        "sphere",
        "-S",
        "0.3",
        "-F",
        "0",
        "--points",
        "31",
        "--profile",
        file.to_str().unwrap(),
        "--force",
    ]);
    let r = c.get("/api/v1/sphere/profile?S=0.3&F=0&points=31");
    assert_eq!(r.status, 200, "{}", r.text());
    assert_eq!(r.body, std::fs::read(&file).unwrap());
    let _ = std::fs::remove_dir_all(&dir);

    // the page and its assets, embedded
    for (path, ctype) in [
        ("/", "text/html"),
        ("/app.js", "text/javascript"),
        ("/style.css", "text/css"),
        ("/api/v1", "application/json"),
    ] {
        let r = c.get(path);
        assert_eq!(r.status, 200, "{path}");
        assert!(
            r.header("content-type").unwrap().starts_with(ctype),
            "{path}"
        );
    }
}

#[test]
fn post_equals_get() {
    let server = Server::start(&[]);
    let mut c = Client::connect(&server.addr);
    let pairs: &[(&str, &str)] = &[
        ("/api/v1/cylinder?S=0.3&F=0", r#"{"S": 0.3, "F": 0}"#),
        (
            "/api/v1/cylinder?S=0.3&F=-0.25&layer=3",
            r#"{"tension": "0.3", "load": -0.25, "layer": 3, "json": true}"#,
        ),
        ("/api/v1/sphere?S=1e-2&A=1.5", r#"{"S": 1e-2, "A": 1.5}"#),
        (
            "/api/v1/contact?geometry=sphere&radius=1e-3&shear-modulus=1000&surface-tension=0.02&work-of-adhesion=0.03&load=1e-6",
            r#"{"geometry": "sphere", "radius": 1e-3, "shear-modulus": 1000,
                "surface-tension": 0.02, "work-of-adhesion": 0.03, "load": 1e-6}"#,
        ),
        ("/api/v1/similarity?at=0.5,2", r#"{"at": [0.5, 2]}"#),
    ];
    for (get, body) in pairs {
        let g = c.get(get);
        let path = get.split('?').next().unwrap();
        let p = c.post(path, body);
        assert_eq!(g.status, 200, "{get}: {}", g.text());
        assert_eq!(p.status, 200, "{body}: {}", p.text());
        assert!(g.body == p.body, "POST {body} differs from GET {get}");
    }
}

#[test]
fn bad_input_is_a_400_with_the_cli_message() {
    let server = Server::start(&[]);
    let mut c = Client::connect(&server.addr);
    let cases: &[(&str, &[&str])] = &[
        ("/api/v1/cylinder?S=abc&F=0", &["cylinder", "-S", "abc", "-F", "0", "--json"]),
        ("/api/v1/cylinder?S=0&F=0", &["cylinder", "-S", "0", "-F", "0", "--json"]),
        ("/api/v1/cylinder?S=0.3", &["cylinder", "-S", "0.3", "--json"]),
        (
            "/api/v1/cylinder?S=0.3&F=0&A=1",
            &["cylinder", "-S", "0.3", "-F", "0", "-A", "1", "--json"],
        ),
        ("/api/v1/sphere?S=inf&F=0", &["sphere", "-S", "inf", "-F", "0", "--json"]),
        (
            "/api/v1/cylinder?S=0.3&F=0&layer=0",
            &["cylinder", "-S", "0.3", "-F", "0", "--layer", "0", "--json"],
        ),
        (
            "/api/v1/cylinder?S=0.3&F=0&base=bonded",
            &["cylinder", "-S", "0.3", "-F", "0", "--base", "bonded", "--json"],
        ),
        (
            "/api/v1/contact?geometry=sphere&radius=-1&shear-modulus=1000&surface-tension=0.02&work-of-adhesion=0.03&load=0",
            &[
                "contact", "--geometry", "sphere", "--radius", "-1", "--shear-modulus", "1000",
                "--surface-tension", "0.02", "--work-of-adhesion", "0.03", "--load", "0",
                "--json",
            ],
        ),
        (
            "/api/v1/contact?geometry=sphere&radius=1e-3&shear-modulus=1000&poisson=0.3&surface-tension=0.02&work-of-adhesion=0.03&load=0",
            &[
                "contact", "--geometry", "sphere", "--radius", "1e-3", "--shear-modulus",
                "1000", "--poisson", "0.3", "--surface-tension", "0.02", "--work-of-adhesion",
                "0.03", "--load", "0", "--json",
            ],
        ),
        (
            "/api/v1/contact?geometry=cone&radius=1e-3&shear-modulus=1000&surface-tension=0.02&work-of-adhesion=0.03&load=0",
            &[
                "contact", "--geometry", "cone", "--radius", "1e-3", "--shear-modulus", "1000",
                "--surface-tension", "0.02", "--work-of-adhesion", "0.03", "--load", "0",
                "--json",
            ],
        ),
    ];
    for (target, args) in cases {
        let r = c.get(target);
        assert_eq!(r.status, 400, "{target}: {}", r.text());
        let msg = r.json()["error"].as_str().unwrap().to_string();
        assert_eq!(msg, cli_error(args), "{target}");
    }
    // what the API refuses itself: file flags, unknown keys, too many points, bad bodies
    for (target, needle) in [
        (
            "/api/v1/cylinder?S=0.3&F=0&profile=/tmp/x.csv",
            "invalid key 'profile'",
        ),
        (
            "/api/v1/curve?geometry=sphere&out=/tmp/x",
            "invalid key 'out'",
        ),
        ("/api/v1/curve?plot=/tmp/x.svg", "invalid key 'plot'"),
        ("/api/v1/sweep/cylinder?threads=8", "invalid key 'threads'"),
        ("/api/v1/cylinder?S=0.3&F=0&points=100000", "at most 5001"),
        ("/api/v1/cylinder?S=0.3&F=0&force", "invalid key 'force'"),
    ] {
        let r = c.get(target);
        assert_eq!(r.status, 400, "{target}: {}", r.text());
        assert!(
            r.json()["error"].as_str().unwrap().contains(needle),
            "{target}: {}",
            r.text()
        );
    }
    for path in [
        "/api/v1/fit",
        "/api/v1/figures",
        "/api/v1/serve",
        "/etc/passwd",
        "/../Cargo.toml",
    ] {
        let r = c.get(path);
        assert_eq!(r.status, 404, "{path}: {}", r.text());
    }
    for body in ["[1,2]", "{\"S\": {\"a\": 1}}", "{not json", "\"x\""] {
        let r = c.post("/api/v1/cylinder", body);
        assert_eq!(r.status, 400, "{body}: {}", r.text());
    }
    // the warnings travel in a header, the body stays the CLI's
    let r = c.get("/api/v1/contact?geometry=sphere&radius=1e-3&shear-modulus=1000&surface-tension=0.02&work-of-adhesion=0.039&load=-1e-9");
    assert_eq!(r.status, 200, "{}", r.text());
}

/// A small deterministic generator (xorshift64*).
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn pick<'a>(&mut self, xs: &[&'a str]) -> &'a str {
        xs[(self.next() % xs.len() as u64) as usize]
    }
}

#[test]
fn fuzz_malformed_and_extreme_requests() {
    const COUNT: usize = 4000;
    const BUDGET: Duration = Duration::from_secs(90);
    let mut server = Server::start(&["--time-limit", "5"]);
    let paths = [
        "cylinder",
        "sphere",
        "cylinder/profile",
        "sphere/profile",
        "sweep/cylinder",
        "contact",
        "pulloff",
        "curve",
        "similarity",
        "collapse",
        "schema",
        "nope",
        "cylinder/",
        "",
        "sweep",
        "sweep/cone",
        "%2e%2e/etc",
    ];
    let keys = [
        "S",
        "A",
        "F",
        "tension",
        "adhesion",
        "load",
        "layer",
        "base",
        "poisson",
        "points",
        "step",
        "geometry",
        "radius",
        "shear-modulus",
        "youngs-modulus",
        "surface-tension",
        "work-of-adhesion",
        "contact-size",
        "control",
        "at",
        "name",
        "tension-min",
        "tension-max",
        "zeta-min",
        "size-min",
        "json",
        "help",
        "version",
        "out",
        "--json",
        "",
        "S%00",
        "h",
        "V",
    ];
    let values = [
        "",
        "0",
        "-0",
        "1",
        "-1",
        "0.3",
        "1e-6",
        "1e6",
        "1e-7",
        "1e7",
        "nan",
        "NaN",
        "inf",
        "-inf",
        "1e308",
        "-1e308",
        "5e-324",
        "1e-320",
        "abc",
        "0x10",
        "1,2,3",
        "%zz",
        "%00",
        "%ff%fe",
        "\u{00e9}",
        "sphere",
        "cylinder",
        "bonded",
        "sliding",
        "load",
        "displacement",
        "true",
        "false",
        "--help",
        "-S",
        "3",
        "11",
        "0.5",
        "0.49",
        "2",
        "1e-3",
        "1e-4",
        "0.02",
        "0.03",
        "1000",
        "--out=/tmp/x",
    ];
    let t0 = Instant::now();
    let mut c = Client::connect(&server.addr);
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let (mut ok, mut client_err, mut n) = (0, 0, 0);
    while n < COUNT && t0.elapsed() < BUDGET {
        let path = rng.pick(&paths);
        let mut q = Vec::new();
        for _ in 0..(rng.next() % 7) {
            let v = if rng.next() % 20 == 0 {
                "9".repeat((rng.next() % 400) as usize)
            } else {
                rng.pick(&values).to_string()
            };
            let v = v.replace(' ', "%20").replace('\u{e9}', "%C3%A9");
            q.push(format!("{}={v}", rng.pick(&keys)));
        }
        let target = format!("/api/v1/{path}?{}", q.join("&"));
        let r = if rng.next() % 4 == 0 {
            let body = match rng.next() % 5 {
                0 => "{\"S\": 1e999}".to_string(),
                1 => "{\"S\": [[1]]}".to_string(),
                2 => format!("{{\"F\": {}}}", rng.pick(&values)),
                3 => "null".to_string(),
                _ => "{\"S\": 0.3, \"F\": 0}".to_string(),
            };
            c.request("POST", &target, Some(body.as_bytes()))
        } else {
            c.request("GET", &target, None)
        };
        let r = match r {
            Ok(r) => r,
            Err(e) => {
                // the server may close a connection after a malformed request: reconnect
                assert!(server.alive(), "the server died on {target}: {e}");
                c = Client::connect(&server.addr);
                continue;
            }
        };
        assert!(r.status < 500, "{target}: {} {}", r.status, r.text());
        if r.status == 200 {
            ok += 1;
        } else {
            client_err += 1;
            if path != "nope" && r.status == 400 {
                let j = r.json();
                assert!(
                    j["error"].as_str().is_some_and(|e| !e.is_empty()),
                    "{target}"
                );
            }
        }
        n += 1;
    }
    // raw malformed HTTP: garbage, a huge target, a body over the limit
    use std::io::{Read, Write};
    for raw in [
        b"GARBAGE\r\n\r\n".to_vec(),
        format!(
            "GET /api/v1/cylinder?{} HTTP/1.1\r\nHost: x\r\n\r\n",
            "S=1&".repeat(4000)
        )
        .into_bytes(),
        b"POST /api/v1/cylinder HTTP/1.1\r\nHost: x\r\nContent-Length: 200000\r\n\r\n{".to_vec(),
        b"GET / HTTP/1.1\r\nHost: x\r\nContent-Length: -5\r\n\r\n".to_vec(),
    ] {
        let mut s = std::net::TcpStream::connect(&server.addr).unwrap();
        s.set_read_timeout(Some(Duration::from_secs(10))).unwrap();
        let _ = s.write_all(&raw);
        // no more bytes: a server waiting for the announced body sees the end
        let _ = s.shutdown(std::net::Shutdown::Write);
        let mut buf = Vec::new();
        let _ = s.read_to_end(&mut buf);
        let head = String::from_utf8_lossy(&buf[..buf.len().min(16)]).to_string();
        assert!(
            head.is_empty() || head.contains(" 4"),
            "raw request answered {head:?}"
        );
    }
    let mut c = Client::connect(&server.addr);
    let big = format!("{{\"S\": \"{}\"}}", "1".repeat(100_000));
    let r = c.post("/api/v1/cylinder", &big);
    assert_eq!(r.status, 413, "{}", r.text());
    let mut c = Client::connect(&server.addr);
    assert_eq!(c.get("/api/v1/cylinder?S=0.3&F=0").status, 200);
    assert!(server.alive());
    println!(
        "fuzz: {n} requests ({ok} answered 200, {client_err} 4xx, none 5xx) + 5 raw/oversized in {:.1} s",
        t0.elapsed().as_secs_f64()
    );
    assert!(n >= COUNT / 2, "only {n} requests in the time budget");
}

#[test]
fn load_test_throughput_latency_memory() {
    const CLIENTS: usize = 8;
    const REQUESTS: usize = 2000;
    const BUDGET: Duration = Duration::from_secs(60);
    let server = Server::start(&[]);
    // warm-up, then the baseline memory
    let mut c = Client::connect(&server.addr);
    for i in 0..200 {
        let r = c.get(&format!("/api/v1/cylinder?S={}&F=0", 0.1 + i as f64 * 1e-3));
        assert_eq!(r.status, 200);
    }
    let rss0 = server.rss_kb();
    let t0 = Instant::now();
    let handles: Vec<_> = (0..CLIENTS)
        .map(|k| {
            let addr = server.addr.clone();
            std::thread::spawn(move || {
                let mut c = Client::connect(&addr);
                let mut lat = Vec::with_capacity(REQUESTS);
                for i in 0..REQUESTS {
                    if t0.elapsed() > BUDGET {
                        break;
                    }
                    // a mix: mostly cylinder solves at varying S, some sphere, bad input, page
                    let target = match i % 10 {
                        0 => "/api/v1/sphere?S=0.3&F=0&step=0.3".to_string(),
                        1 => "/api/v1/cylinder?S=abc&F=0".to_string(),
                        2 => "/".to_string(),
                        _ => format!(
                            "/api/v1/cylinder?S={}&F={}",
                            1e-3 * (1.0 + (i * CLIENTS + k) as f64 * 0.37),
                            (k as f64 - 4.0) * 0.1
                        ),
                    };
                    let t = Instant::now();
                    let r = c.get(&target);
                    lat.push(t.elapsed().as_secs_f64() * 1e3);
                    let want = if i % 10 == 1 { 400 } else { 200 };
                    assert_eq!(r.status, want, "{target}: {}", r.text());
                }
                lat
            })
        })
        .collect();
    let mut lat: Vec<f64> = handles
        .into_iter()
        .flat_map(|h| h.join().expect("a client panicked"))
        .collect();
    let secs = t0.elapsed().as_secs_f64();
    lat.sort_by(f64::total_cmp);
    let q = |p: f64| lat[((lat.len() - 1) as f64 * p).round() as usize];
    let rss1 = server.rss_kb();
    println!(
        "load: {CLIENTS} clients, {} requests in {secs:.2} s = {:.0} req/s; latency p50 {:.2} ms, \
         p90 {:.2} ms, p99 {:.2} ms, max {:.2} ms; RSS {} kB -> {} kB",
        lat.len(),
        lat.len() as f64 / secs,
        q(0.5),
        q(0.9),
        q(0.99),
        lat[lat.len() - 1],
        rss0,
        rss1
    );
    assert!(
        lat.len() >= CLIENTS * 100,
        "only {} requests in {BUDGET:?}",
        lat.len()
    );
    assert!(
        rss1 < rss0 + 64 * 1024,
        "the server's memory grew from {rss0} kB to {rss1} kB"
    );
    let mut c = Client::connect(&server.addr);
    assert_eq!(c.get("/api/v1/cylinder?S=0.3&F=0").status, 200);
}

#[test]
fn time_limit_slots_and_hosts() {
    // a solve longer than the time limit: 422 with the message; the server goes on answering
    let server = Server::start(&["--time-limit", "0.2", "--jobs", "1"]);
    let mut c = Client::connect(&server.addr);
    // (an explicit step: solved directly, not from the precomputed tables, so that it is slow)
    let slow = "/api/v1/curve?geometry=sphere&radius=1e-3&shear-modulus=1000&surface-tension=0.02&work-of-adhesion=0.001&points=1001&step=0.15";
    let t = Instant::now();
    let r = c.get(slow);
    assert_eq!(r.status, 422, "{}", r.text());
    assert!(r.json()["error"]
        .as_str()
        .unwrap()
        .contains("time limit of 0.2 s"));
    assert!(t.elapsed() < Duration::from_secs(3), "{:?}", t.elapsed());
    // the one slot is still taken by the slow solve: a request waits, then gets its answer or a
    // 503 (busy), never a hang; once the slow solve ends, answers again
    let r = c.get("/api/v1/cylinder?S=0.3&F=0");
    assert!(
        r.status == 200 || r.status == 503,
        "{} {}",
        r.status,
        r.text()
    );
    let t = Instant::now();
    loop {
        let r = c.get("/api/v1/cylinder?S=0.3&F=0");
        if r.status == 200 {
            break;
        }
        assert!(
            t.elapsed() < Duration::from_secs(30),
            "no answer after the slow solve"
        );
        std::thread::sleep(Duration::from_millis(100));
    }
    // hosts: a bad one is refused with the flag's name; a non-loopback one is warned about
    let out = web::cli(&["serve", "--host", "example.org", "--port", "0"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("invalid --host example.org"));
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_elastocap"))
        .args(["serve", "--host", "0.0.0.0", "--port", "0"])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut line = String::new();
    std::io::BufRead::read_line(
        &mut std::io::BufReader::new(child.stderr.take().unwrap()),
        &mut line,
    )
    .unwrap();
    let _ = child.kill();
    let _ = child.wait();
    assert!(
        line.starts_with("warning: serving on 0.0.0.0, not a loopback address"),
        "{line}"
    );
}
