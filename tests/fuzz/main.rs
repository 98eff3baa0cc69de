//! A seeded, deterministic random call-sequence fuzzer over softgl's C API (GL, GLU, GLUT,
//! OSMesa), issue 17. Each batch of sequences runs in a child process (so a crash or hang is
//! counted, not fatal), twice: with SOFTGL_THREADS=1 and with the default thread count, and
//! the two must produce the same hash for every sequence (pictures, results, return values).
//! Every fourth batch runs its second pass with 2–4 application threads instead, each
//! sequence on its own thread with its own context (FUZZ_APP_THREADS), and the hashes must
//! equal the first pass's, run one after another: contexts share nothing.
//! Every buffer handed to softgl has guard bytes; a write outside one is a failure. A failing
//! sequence is minimized (delta debugging over its calls) and written out as a C reproducer
//! under target/fuzz/.
//!
//! `cargo test --release --test fuzz` runs the short campaign CI runs (3000 sequences of 1000
//! calls, under a minute on two cores). A long one:
//! `FUZZ_SEQUENCES=100000 FUZZ_SEED=7 cargo test --release --test fuzz` (see docs/fuzzing.md).

mod calls;
mod memory;
mod repro;
mod rng;
mod runtime;
mod vocabulary;

use std::collections::HashSet;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// FUZZ_TIMEOUT_SCALE multiplies every time limit: a long campaign run at a low priority
/// beside other work must not take a starved batch for a hang.
fn timeout_scale() -> u64 {
    env_u64("FUZZ_TIMEOUT_SCALE", 1).max(1)
}

fn env_u64(name: &str, default: u64) -> u64 {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// The child: runs sequences `first..first + count` and prints one line per sequence.
fn child() {
    let seed = env_u64("FUZZ_SEED", 1);
    let first = env_u64("FUZZ_FIRST", 0);
    let count = env_u64("FUZZ_COUNT", 1);
    let len = env_u64("FUZZ_CALLS", 1000) as usize;
    let skip: HashSet<usize> = std::env::var("FUZZ_SKIP")
        .unwrap_or_default()
        .split(',')
        .filter_map(|s| s.parse().ok())
        .collect();
    // FUZZ_APP_THREADS = k ≥ 2: the sequences run k at a time, each on a thread of its own
    // with its own context made current there, all k at once.
    let app_threads = env_u64("FUZZ_APP_THREADS", 1).max(1);
    runtime::prime_process_caches();
    let mut out = std::io::stdout().lock();
    let mut index = first;
    while index < first + count {
        let group = app_threads.min(first + count - index);
        let outcomes: Vec<runtime::Outcome> = if group == 1 {
            vec![run_one(seed, index, len, &skip)]
        } else {
            std::thread::scope(|s| {
                let skip = &skip;
                let threads: Vec<_> = (index..index + group)
                    .map(|i| s.spawn(move || run_one(seed, i, len, skip)))
                    .collect();
                // A panic in a thread is the child's failure, as in the sequential mode.
                threads
                    .into_iter()
                    .map(|t| t.join().unwrap_or_else(|_| std::process::exit(101)))
                    .collect()
            })
        };
        for (k, outcome) in outcomes.iter().enumerate() {
            let i = index + k as u64;
            if let Some((call, name)) = outcome.guard_hit {
                let _ = writeln!(out, "guard {i} {call} {name}");
                let _ = out.flush();
                std::process::exit(3);
            }
            let _ = writeln!(out, "seq {i} {:016x}", outcome.hash);
            let _ = out.flush();
        }
        index += group;
    }
}

/// Sequence `index`, generated and run on the calling thread.
/// FUZZ_SKIP_ONLY=i applies FUZZ_SKIP to sequence i alone (to find which calls of an earlier
/// sequence change a later one in the same child).
fn run_one(seed: u64, index: u64, len: usize, skip: &HashSet<usize>) -> runtime::Outcome {
    runtime::glut_init_once();
    let none = HashSet::new();
    let only = std::env::var("FUZZ_SKIP_ONLY")
        .ok()
        .and_then(|s| s.parse::<u64>().ok());
    let skip = if only.is_some_and(|o| o != index) {
        &none
    } else {
        skip
    };
    runtime::execute(&runtime::generate(seed, index, len), skip)
}

#[derive(Debug, Clone, PartialEq)]
enum Verdict {
    /// Every sequence ran; its (index, hash) lines.
    Ran(Vec<(u64, String)>),
    Crashed(String),
    Hung,
    Guard(String),
}

struct Job {
    seed: u64,
    len: u64,
    threads_one: bool,
    /// Application threads of the child (FUZZ_APP_THREADS): 1 runs the sequences one after
    /// another, k ≥ 2 runs them k at a time, each with its own context on its own thread.
    app_threads: u64,
}

fn scratch_dir() -> PathBuf {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/fuzz");
    std::fs::create_dir_all(&dir).expect("target/fuzz");
    dir
}

/// Runs sequences `first..first+count` in a child; `timeout` bounds it.
fn run_child(
    job: &Job,
    first: u64,
    count: u64,
    skip: &str,
    timeout: Duration,
) -> (Verdict, Vec<(u64, String)>) {
    let dir = scratch_dir();
    let out_path = dir.join(format!(
        "child-{}-{}-{}.out",
        std::process::id(),
        job.threads_one,
        job.app_threads
    ));
    let out = std::fs::File::create(&out_path).expect("child output file");
    let mut cmd = Command::new(std::env::current_exe().expect("the test binary"));
    cmd.env("FUZZ_ROLE", "child")
        .env("FUZZ_SEED", job.seed.to_string())
        .env("FUZZ_FIRST", first.to_string())
        .env("FUZZ_COUNT", count.to_string())
        .env("FUZZ_CALLS", job.len.to_string())
        .env("FUZZ_SKIP", skip)
        .env("FUZZ_APP_THREADS", job.app_threads.to_string())
        .env_remove("SOFTGL_DEBUG")
        .stdout(Stdio::from(out))
        .stderr(Stdio::null());
    if job.threads_one {
        cmd.env("SOFTGL_THREADS", "1");
    } else {
        cmd.env_remove("SOFTGL_THREADS");
    }
    let mut child = cmd.spawn().expect("spawn the fuzz child");
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().expect("wait for the child") {
            break Some(s);
        }
        if start.elapsed() > timeout {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let text = std::fs::read_to_string(&out_path).unwrap_or_default();
    let mut lines = Vec::new();
    let mut guard = None;
    for l in text.lines() {
        let w: Vec<&str> = l.split_whitespace().collect();
        match w.as_slice() {
            ["seq", i, h] => lines.push((i.parse().unwrap_or(0), h.to_string())),
            ["guard", ..] => guard = Some(l.to_string()),
            _ => {}
        }
    }
    let verdict = match status {
        None => Verdict::Hung,
        Some(_) if guard.is_some() => Verdict::Guard(guard.unwrap()),
        Some(s) if s.success() => Verdict::Ran(lines.clone()),
        Some(s) => Verdict::Crashed(format!("{s}")),
    };
    (verdict, lines)
}

/// How one sequence fails (None: it doesn't), judged by running it alone in both modes.
fn failure_of(seed: u64, len: u64, index: u64, skip: &str) -> Option<String> {
    failure_of_group(seed, len, index, 1, skip)
}

/// How sequences `first..first + count` fail (None: they don't): run one after another
/// with SOFTGL_THREADS=1, and at the default thread count all at once, each on its own
/// thread with its own context (`count` = 1: the sequence alone).
fn failure_of_group(seed: u64, len: u64, first: u64, count: u64, skip: &str) -> Option<String> {
    // One sequence takes milliseconds; a hang is judged after a few seconds.
    let timeout = Duration::from_secs(5 * count * timeout_scale());
    let one = run_child(
        &Job {
            seed,
            len,
            threads_one: true,
            app_threads: 1,
        },
        first,
        count,
        skip,
        timeout,
    )
    .0;
    let many = run_child(
        &Job {
            seed,
            len,
            threads_one: false,
            app_threads: count,
        },
        first,
        count,
        skip,
        timeout,
    )
    .0;
    match (&one, &many) {
        (Verdict::Ran(a), Verdict::Ran(b)) if a == b => None,
        (Verdict::Ran(_), Verdict::Ran(_)) if count > 1 => Some(format!(
            "pictures differ between one after another (1 thread) and {count} contexts at once"
        )),
        (Verdict::Ran(_), Verdict::Ran(_)) => {
            Some("pictures differ between 1 and the default thread count".into())
        }
        (Verdict::Ran(_), v) | (v, _) => Some(format!("{v:?}")),
    }
}

/// Delta debugging over the calls of a failing sequence: the smallest set of calls found
/// (within a budget of child runs) that still fails the same way.
fn minimize(seed: u64, len: u64, index: u64, kind: &str) -> Vec<usize> {
    let same = |keep: &[usize]| {
        let keep: HashSet<usize> = keep.iter().copied().collect();
        let skip: Vec<String> = (0..len as usize)
            .filter(|i| !keep.contains(i))
            .map(|i| i.to_string())
            .collect();
        failure_of(seed, len, index, &skip.join(","))
            .is_some_and(|k| k.split('(').next() == kind.split('(').next())
    };
    let mut keep: Vec<usize> = (0..len as usize).collect();
    let mut chunks = 2;
    let mut budget = env_u64("FUZZ_MIN_BUDGET", 60) as i64;
    while keep.len() > 1 && budget > 0 {
        let size = keep.len().div_ceil(chunks);
        let mut reduced = false;
        for c in 0..chunks {
            let rest: Vec<usize> = keep
                .iter()
                .enumerate()
                .filter(|(i, _)| i / size != c)
                .map(|(_, &k)| k)
                .collect();
            budget -= 1;
            if rest.len() < keep.len() && same(&rest) {
                keep = rest;
                reduced = true;
                break;
            }
            if budget == 0 {
                break;
            }
        }
        if reduced {
            chunks = (chunks - 1).max(2);
        } else {
            if size == 1 {
                break;
            }
            chunks = (chunks * 2).min(keep.len());
        }
    }
    keep
}

fn main() {
    // FUZZ_PRINT=i: sequence i of FUZZ_SEED × FUZZ_CALLS as a C program, every call kept.
    if let Some(index) = std::env::var("FUZZ_PRINT")
        .ok()
        .and_then(|s| s.parse().ok())
    {
        let (seed, len) = (env_u64("FUZZ_SEED", 1), env_u64("FUZZ_CALLS", 1000));
        let seq = runtime::generate(seed, index, len as usize);
        let all: Vec<usize> = (0..seq.calls.len()).collect();
        print!("{}", repro::c_program(&seq, &all, seed, index, "printed"));
        return;
    }
    if std::env::var("FUZZ_ROLE").as_deref() == Ok("child") {
        child();
        return;
    }
    // Called as a test binary: `--list` etc. from cargo's harness conventions.
    if std::env::args().any(|a| a == "--list") {
        println!("fuzz: test");
        return;
    }
    let seed = env_u64("FUZZ_SEED", 1);
    let sequences = env_u64("FUZZ_SEQUENCES", 3000);
    let len = env_u64("FUZZ_CALLS", 1000);
    let batch = env_u64("FUZZ_BATCH", 50).max(1);
    // Every FUZZ_THREADED_EVERY-th batch runs its default-thread-count pass with 2–4
    // application threads, each sequence on its own thread with its own context; the
    // pictures must equal the one-after-another pass's (contexts share nothing).
    let threaded_every = env_u64("FUZZ_THREADED_EVERY", 4);
    let mut threaded_batches = 0;
    let start = Instant::now();
    let mut failures: Vec<String> = Vec::new();
    let (mut aborts, mut hangs, mut diffs, mut guards) = (0, 0, 0, 0);
    let mut first = env_u64("FUZZ_FIRST", 0);
    let mut batch_number = 0u64;
    while first < sequences && failures.len() < 5 {
        let count = batch.min(sequences - first);
        let timeout = Duration::from_secs((30 + count * len / 2000) * timeout_scale());
        let threaded = threaded_every > 0 && batch_number % threaded_every == threaded_every - 1;
        let app_threads = if threaded {
            2 + (batch_number / threaded_every) % 3
        } else {
            1
        };
        batch_number += 1;
        threaded_batches += threaded as u64;
        let (a, la) = run_child(
            &Job {
                seed,
                len,
                threads_one: true,
                app_threads: 1,
            },
            first,
            count,
            "",
            timeout,
        );
        let (b, lb) = run_child(
            &Job {
                seed,
                len,
                threads_one: false,
                app_threads,
            },
            first,
            count,
            "",
            timeout,
        );
        let mut bad: Option<(u64, String)> = None;
        match (&a, &b) {
            (Verdict::Ran(x), Verdict::Ran(y)) => {
                if let Some(((i, _), _)) = x.iter().zip(y).find(|(p, q)| p != q) {
                    diffs += 1;
                    bad = Some((
                        *i,
                        "pictures differ between 1 and the default thread count".into(),
                    ));
                }
                // A difference seen only with contexts on concurrent threads: reported with
                // its group (to re-run with FUZZ_FIRST / FUZZ_SEQUENCES / FUZZ_APP_THREADS),
                // not minimized — the C reproducer is single-threaded.
                if let Some((i, _)) = bad.as_ref().filter(|_| app_threads > 1) {
                    let group = first + (i - first) / app_threads * app_threads;
                    let n = app_threads.min(first + count - group);
                    if failure_of(seed, len, *i, "").is_none() {
                        if let Some(kind) = failure_of_group(seed, len, group, n, "") {
                            failures.push(format!(
                                "sequences {group}..{} of seed {seed}: {kind}",
                                group + n
                            ));
                            first = group + n;
                            continue;
                        }
                    }
                }
            }
            _ => {
                // The sequence after the last one that finished in the failing run.
                let (v, lines) = if !matches!(a, Verdict::Ran(_)) {
                    (&a, &la)
                } else {
                    (&b, &lb)
                };
                match v {
                    Verdict::Hung => hangs += 1,
                    Verdict::Guard(_) => guards += 1,
                    _ => aborts += 1,
                }
                let next = lines.last().map_or(first, |(i, _)| i + 1);
                bad = Some((next, format!("{v:?}")));
            }
        }
        if let Some((index, kind)) = bad {
            let kind = failure_of(seed, len, index, "").unwrap_or(kind);
            let keep = minimize(seed, len, index, &kind);
            let seq = runtime::generate(seed, index, len as usize);
            let path = scratch_dir().join(format!("repro-{seed}-{index}.c"));
            std::fs::write(&path, repro::c_program(&seq, &keep, seed, index, &kind))
                .expect("write the reproducer");
            failures.push(format!(
                "sequence {index} of seed {seed}: {kind}; {} calls kept; reproducer {}",
                keep.len(),
                path.display()
            ));
            // Go on after the failing sequence.
            first = index + 1;
            continue;
        }
        first += count;
    }
    let ran = first.min(sequences) - env_u64("FUZZ_FIRST", 0);
    let secs = start.elapsed().as_secs_f64();
    let report = format!(
        "fuzz: seed {seed}: {ran} sequences × {len} calls ({} calls, run twice; {threaded_batches} batches with 2–4 contexts at once) in {secs:.1} s: {aborts} aborts, {hangs} hangs, {diffs} thread-count differences, {guards} guard-byte hits",
        ran * len
    );
    println!("{report}");
    let _ = std::fs::write(
        scratch_dir().join("report.txt"),
        format!("{report}\n{}\n", failures.join("\n")),
    );
    if !failures.is_empty() {
        for f in &failures {
            eprintln!("fuzz failure: {f}");
        }
        std::process::exit(1);
    }
}
