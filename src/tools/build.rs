//! Building a program against softgl: each source compiled by its own driver (`.c` with
//! `$CC`, C++ with `$CXX`), then linked by the C++ driver if any source is C++ (so its
//! runtime comes along), else the C one. The compilers' messages are passed on (to stderr
//! or a log) and scanned for GL functions softgl lacks.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitStatus};

use super::{home, link_hint};

/// A compiler command: `$CC` / `$CXX` split at spaces (e.g. `ccache gcc`), or the default.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Driver {
    pub program: String,
    pub args: Vec<String>,
}

impl Driver {
    fn from_env(var: &str, default: &str) -> Driver {
        let value = std::env::var(var).unwrap_or_default();
        let mut words = value.split_whitespace().map(String::from);
        match words.next() {
            Some(program) => Driver {
                program,
                args: words.collect(),
            },
            None => Driver {
                program: default.into(),
                args: Vec::new(),
            },
        }
    }

    pub fn c() -> Driver {
        Driver::from_env("CC", "cc")
    }

    pub fn cxx() -> Driver {
        Driver::from_env("CXX", "c++")
    }

    fn command(&self) -> Command {
        let mut cmd = Command::new(&self.program);
        cmd.args(&self.args);
        cmd
    }
}

/// Whether a source is C++ by its extension.
pub fn is_cpp(source: &Path) -> bool {
    source
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| matches!(e, "cpp" | "cc" | "cxx" | "C" | "c++" | "cp" | "CPP"))
}

/// The driver for one source.
pub fn driver_for(source: &Path) -> Driver {
    if is_cpp(source) {
        Driver::cxx()
    } else {
        Driver::c()
    }
}

/// How a build failed.
#[derive(Debug)]
pub enum BuildError {
    /// A compiler could not be started.
    NoCompiler(String),
    /// A compile or the link failed (its messages have gone to the output).
    Failed {
        compiler: String,
        status: ExitStatus,
        hints: Vec<String>,
    },
}

/// `--cflag`s meant for the link only (libraries, library paths, linker options); the rest
/// go to every compile and to the link.
fn link_only(arg: &str) -> bool {
    arg.starts_with("-l") || arg.starts_with("-L") || arg.starts_with("-Wl,")
}

/// Compiles `sources` into objects in `scratch` and links them into `exe`. The compilers'
/// output is written to `log` (or stderr).
pub fn build(
    sources: &[PathBuf],
    extra: &[String],
    scratch: &Path,
    exe: &Path,
    log: &mut dyn Write,
) -> Result<(), BuildError> {
    let include = home::include_dir().map_err(BuildError::NoCompiler)?;
    let lib = home::library_dir().map_err(BuildError::NoCompiler)?;
    let compile_args: Vec<&String> = extra.iter().filter(|a| !link_only(a)).collect();
    let mut objects = Vec::with_capacity(sources.len());
    for (k, source) in sources.iter().enumerate() {
        let stem = source.file_stem().unwrap_or_default().to_string_lossy();
        let object = scratch.join(format!("{k}-{stem}.o"));
        let driver = driver_for(source);
        let mut cmd = driver.command();
        cmd.arg("-c")
            .arg(source)
            .arg("-o")
            .arg(&object)
            .arg(format!("-I{}", include.display()))
            .args(&compile_args);
        step(&driver, cmd, log)?;
        objects.push(object);
    }
    let linker = if sources.iter().any(|s| is_cpp(s)) {
        Driver::cxx()
    } else {
        Driver::c()
    };
    let flags = home::build_flags(&include, &lib);
    let mut cmd = linker.command();
    cmd.args(&objects)
        .arg("-o")
        .arg(exe)
        .args(flags.iter().filter(|f| !f.starts_with("-I")))
        .args(extra);
    step(&linker, cmd, log)
}

/// Runs one compiler step, passes its messages on and turns a failure into hints.
fn step(driver: &Driver, mut cmd: Command, log: &mut dyn Write) -> Result<(), BuildError> {
    let output = cmd.output().map_err(|e| {
        BuildError::NoCompiler(format!(
            "cannot run the compiler {}: {e} (apt-get install gcc g++, or set CC / CXX)",
            driver.program
        ))
    })?;
    let _ = log.write_all(&output.stdout);
    let _ = log.write_all(&output.stderr);
    let _ = log.flush();
    if output.status.success() {
        return Ok(());
    }
    let messages = String::from_utf8_lossy(&output.stderr);
    Err(BuildError::Failed {
        compiler: driver.program.clone(),
        status: output.status,
        hints: link_hint::hints(&messages),
    })
}
