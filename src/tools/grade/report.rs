//! The grading report: one record per submission, written as report.json (for scripts and
//! `softgl grade merge`), report.csv and report.html (for the teacher, pictures side by
//! side). Paths in it are relative to the output directory.

use std::fmt::Write as _;
use std::path::Path;

use serde::{Deserialize, Serialize};

use super::submissions::Shard;
use crate::tools::compare::{Comparison, Tolerance};

/// How a submission fared.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Status {
    /// Its picture is within the tolerance of the expected one.
    Pass,
    /// It drew something else (or another size).
    Differs,
    CompileError,
    /// Killed by a signal.
    Crashed,
    /// Exited with a non-zero status.
    Failed,
    TimedOut,
    /// Ran to the end without drawing a picture.
    NoPicture,
    /// softgl could not run it (a problem of the set-up, not of the submission).
    Error,
}

impl Status {
    pub fn label(self) -> &'static str {
        match self {
            Status::Pass => "pass",
            Status::Differs => "differs",
            Status::CompileError => "compile error",
            Status::Crashed => "crashed",
            Status::Failed => "failed",
            Status::TimedOut => "timed out",
            Status::NoPicture => "no picture",
            Status::Error => "error",
        }
    }
}

/// One submission's result.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Record {
    /// Where the submission stands in the whole class's sorted list (all shards).
    pub position: usize,
    pub id: String,
    pub sources: Vec<String>,
    pub status: Status,
    /// What went wrong, in a line or two (empty on a pass).
    pub message: String,
    pub comparison: Option<Comparison>,
    /// The graded picture, the difference image and the compiler's and program's output.
    pub picture: Option<String>,
    pub diff: Option<String>,
    pub log: String,
    /// The last lines of the log (compile errors, crash messages) for the report.
    pub log_tail: String,
    pub seconds: f64,
}

/// The whole report.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Report {
    pub softgl_version: String,
    pub expected: String,
    pub tolerance: Tolerance,
    /// The shard this report covers (None: every submission).
    pub shard: Option<Shard>,
    /// Submissions in the whole class (all shards).
    pub class_size: usize,
    pub results: Vec<Record>,
}

impl Report {
    /// "N submissions: P pass, D differ, …".
    pub fn summary(&self) -> String {
        let mut counts: Vec<(Status, usize)> = Vec::new();
        for r in &self.results {
            match counts.iter_mut().find(|(s, _)| *s == r.status) {
                Some((_, n)) => *n += 1,
                None => counts.push((r.status, 1)),
            }
        }
        counts.sort_by_key(|(s, _)| *s as u8);
        let parts: Vec<String> = counts
            .iter()
            .map(|(s, n)| format!("{n} {}", s.label()))
            .collect();
        format!("{} submission(s): {}", self.results.len(), parts.join(", "))
    }

    pub fn write_all(&self, dir: &Path) -> Result<(), String> {
        let write = |name: &str, text: String| {
            let p = dir.join(name);
            std::fs::write(&p, text).map_err(|e| format!("cannot write {}: {e}", p.display()))
        };
        write(
            "report.json",
            serde_json::to_string_pretty(self).map_err(|e| e.to_string())? + "\n",
        )?;
        write("report.csv", self.csv())?;
        write("report.html", self.html())
    }

    pub fn read(dir: &Path) -> Result<Report, String> {
        let p = dir.join("report.json");
        let text =
            std::fs::read_to_string(&p).map_err(|e| format!("cannot read {}: {e}", p.display()))?;
        serde_json::from_str(&text).map_err(|e| format!("{}: {e}", p.display()))
    }

    pub fn csv(&self) -> String {
        let mut s = String::from(
            "id,status,max_error,mean_error,percent_over_1,percent_over_level,size_mismatch,\
             seconds,picture,message\n",
        );
        for r in &self.results {
            let c = r.comparison.as_ref();
            let _ = writeln!(
                s,
                "{},{},{},{},{},{},{},{:.2},{},{}",
                csv_field(&r.id),
                r.status.label(),
                c.map_or(String::new(), |c| c.max_error.to_string()),
                c.map_or(String::new(), |c| format!("{:.4}", c.mean_error)),
                c.map_or(String::new(), |c| format!("{:.3}", c.percent_over_1)),
                c.map_or(String::new(), |c| format!("{:.3}", c.percent_over_level)),
                c.map_or(String::new(), |c| c.size_mismatch.to_string()),
                r.seconds,
                csv_field(r.picture.as_deref().unwrap_or("")),
                csv_field(&r.message)
            );
        }
        s
    }

    pub fn html(&self) -> String {
        let mut s = String::new();
        let _ = write!(
            s,
            "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>softgl grading \
             report</title>\n<style>\nbody {{ font-family: sans-serif; margin: 1em; }}\n\
             table {{ border-collapse: collapse; }}\ntd, th {{ border: 1px solid #ccc; \
             padding: 4px; vertical-align: top; }}\nimg {{ max-width: 240px; max-height: \
             240px; image-rendering: pixelated; }}\n.pass {{ background: #cfc; }} .differs {{ \
             background: #fdc; }} .bad {{ background: #fbb; }}\npre {{ max-width: 60em; \
             white-space: pre-wrap; font-size: 85%; }}\n</style></head><body>\n\
             <h1>softgl grading report</h1>\n<p>{} — tolerance: {} levels on at most {} % of \
             the pixels{}.</p>\n<table>\n<tr><th>submission</th><th>result</th><th>expected\
             </th><th>submitted</th><th>difference</th></tr>\n",
            esc(&self.summary()),
            self.tolerance.level,
            self.tolerance.share_percent,
            self.shard
                .map_or(String::new(), |sh| format!(" (shard {sh})"))
        );
        for r in &self.results {
            let class = match r.status {
                Status::Pass => "pass",
                Status::Differs => "differs",
                _ => "bad",
            };
            let img = |p: &Option<String>| {
                p.as_ref().map_or("—".to_string(), |p| {
                    format!("<a href=\"{0}\"><img src=\"{0}\" alt=\"\"></a>", esc(p))
                })
            };
            let figures = r.comparison.as_ref().map_or(String::new(), |c| {
                format!("<br><small>{}</small>", esc(&c.summary()))
            });
            let details = if r.log_tail.trim().is_empty() {
                String::new()
            } else {
                format!(
                    "<details{}><summary>output</summary><pre>{}</pre></details>",
                    if class == "bad" { " open" } else { "" },
                    esc(&r.log_tail)
                )
            };
            let _ = writeln!(
                s,
                "<tr class=\"{class}\"><td><b>{}</b><br><small>{}</small></td><td><b>{}</b>\
                 <br>{}{figures}{details}<br><small><a href=\"{}\">full log</a>, {:.1} s\
                 </small></td><td>{}</td><td>{}</td><td>{}</td></tr>",
                esc(&r.id),
                esc(&r.sources.join(" ")),
                r.status.label(),
                esc(&r.message),
                esc(&r.log),
                r.seconds,
                img(&Some(self.expected.clone())),
                img(&r.picture),
                img(&r.diff)
            );
        }
        s += "</table>\n</body></html>\n";
        s
    }
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}
