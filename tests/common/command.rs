//! Running the `softgl` command in the integration tests, and a fresh scratch directory per
//! test (`#[path = "common/command.rs"] mod command;`).
#![allow(dead_code)]

use std::path::PathBuf;
use std::process::{Command, Output};

pub fn softgl(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_softgl"))
        .args(args)
        .output()
        .expect("running the softgl command")
}

/// stdout then stderr.
pub fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

/// A fresh, empty `<target tmp>/<area>/<name>`.
pub fn workdir(area: &str, name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(area)
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}
