//! Where the `softgl` command finds softgl's headers and its built library.
//!
//! * An installed command (`softgl install --prefix DIR` put it in `DIR/bin`) uses
//!   `DIR/include` and `DIR/lib`, found relative to itself, unless `SOFTGL_HOME` is set.
//! * Headers: `$SOFTGL_HOME/include` if `SOFTGL_HOME` is set, else the `include/` of the
//!   source tree the command was built from (its path is baked in at compile time).
//! * Library: the `libsoftgl.so` next to the running executable (a cargo target
//!   directory: `target/<profile>/`), else in `$SOFTGL_HOME/target/{release,debug}`. It is
//!   offered under every name a program links with (libGL, libOSMesa, libGLU, libglut) in a
//!   directory of symbolic links, `softgl-lib/`, beside it.

use std::path::{Path, PathBuf};

/// The library's own file name in `DIR/lib`; the names of [`LIBRARY_NAMES`] link to it.
pub const LIBRARY_FILE: &str = "libsoftgl.so";

use super::libdir::{built_library_near, lay_out, LIBRARY_NAMES};

pub const HOME_VAR: &str = "SOFTGL_HOME";

/// The prefix this command is installed under: `PREFIX/bin/softgl` with
/// `PREFIX/include/GL/gl.h` and `PREFIX/lib/libsoftgl.so` beside it (None for a command
/// in a cargo target directory, or when `SOFTGL_HOME` says where to look).
pub fn installed_prefix() -> Option<PathBuf> {
    if std::env::var_os(HOME_VAR).is_some_and(|h| !h.is_empty()) {
        return None;
    }
    let exe = std::env::current_exe().ok()?.canonicalize().ok()?;
    let bin = exe.parent()?;
    let prefix = bin.parent()?;
    let installed = bin.file_name()? == "bin"
        && prefix.join("include/GL/gl.h").is_file()
        && prefix.join("lib").join(LIBRARY_FILE).is_file();
    installed.then(|| prefix.to_path_buf())
}

/// The softgl source tree: `SOFTGL_HOME`, or where this command was built from.
pub fn home() -> PathBuf {
    match std::env::var_os(HOME_VAR) {
        Some(h) if !h.is_empty() => PathBuf::from(h),
        _ => PathBuf::from(env!("CARGO_MANIFEST_DIR")),
    }
}

/// The directory holding `GL/gl.h`, `GL/glut.h`, ….
pub fn include_dir() -> Result<PathBuf, String> {
    let dir = match installed_prefix() {
        Some(prefix) => prefix.join("include"),
        None => home().join("include"),
    };
    if dir.join("GL").join("gl.h").exists() {
        Ok(dir)
    } else {
        Err(format!(
            "softgl's headers are not in {} (set {HOME_VAR} to the softgl source directory)",
            dir.display()
        ))
    }
}

/// The built `libsoftgl.so`.
pub fn built_library() -> Result<PathBuf, String> {
    if let Some(prefix) = installed_prefix() {
        return Ok(prefix.join("lib").join(LIBRARY_FILE));
    }
    let exe = std::env::current_exe().map_err(|e| format!("cannot find this executable: {e}"))?;
    if let Some(found) = built_library_near(&exe) {
        return Ok(found);
    }
    let home = home();
    let in_home = || {
        ["release", "debug"]
            .iter()
            .map(|profile| home.join("target").join(profile).join("libsoftgl.so"))
            .find(|c| c.exists())
    };
    if let Some(found) = in_home() {
        return Ok(found);
    }
    // `cargo run --bin softgl` in a fresh clone builds the command but not the cdylib
    // beside it: build it now, with the command's own profile, from the source tree.
    if let Some(found) = build_library_beside(&exe, &home) {
        return Ok(found);
    }
    if let Some(found) = in_home() {
        return Ok(found);
    }
    Err(format!(
        "the built library libsoftgl.so is neither next to {} nor in {}/target/{{release,debug}}: \
         build it with `cargo build --release` (or set {HOME_VAR})",
        exe.display(),
        home.display()
    ))
}

/// Runs `cargo build --lib` in the source tree `home` for the profile `exe` was built with
/// (when `exe` lies in `home`'s target directory); the library it made, if any.
fn build_library_beside(exe: &Path, home: &Path) -> Option<PathBuf> {
    let profile_dir = exe.parent()?;
    let target = home.join("target");
    if !home.join("Cargo.toml").exists() || profile_dir.parent()? != target.canonicalize().ok()? {
        return None;
    }
    let release = profile_dir.file_name()? == "release";
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    eprintln!(
        "softgl: the library is not built yet; running cargo build{} --lib in {}",
        if release { " --release" } else { "" },
        home.display()
    );
    let mut cmd = std::process::Command::new(cargo);
    cmd.arg("build").arg("--lib").current_dir(home);
    if release {
        cmd.arg("--release");
    }
    let ok = cmd.status().ok()?.success();
    let built = profile_dir.join("libsoftgl.so");
    (ok && built.exists()).then_some(built)
}

/// True if every name of the layout in `dir` is a link resolving to `library`.
fn laid_out(dir: &Path, library: &Path) -> bool {
    let Ok(want) = library.canonicalize() else {
        return false;
    };
    LIBRARY_NAMES
        .iter()
        .all(|name| dir.join(name).canonicalize().is_ok_and(|got| got == want))
}

/// Lays out `dir` for `library` unless it already is (so that programs of a concurrent
/// run never see a link missing); a concurrent layout racing this one is not an error.
pub fn ensure_layout(library: &Path, dir: &Path) -> Result<PathBuf, String> {
    for _ in 0..5 {
        if laid_out(dir, library) {
            return Ok(dir.to_path_buf());
        }
        match lay_out(library, dir) {
            Ok(_) if laid_out(dir, library) => return Ok(dir.to_path_buf()),
            Ok(_) => {}
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {}
            Err(e) => {
                return Err(format!(
                    "cannot lay out the library directory {}: {e}",
                    dir.display()
                ))
            }
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    if laid_out(dir, library) {
        Ok(dir.to_path_buf())
    } else {
        Err(format!(
            "cannot lay out the library directory {}",
            dir.display()
        ))
    }
}

/// The default library directory, `softgl-lib/` beside the built library, laid out.
pub fn library_dir() -> Result<PathBuf, String> {
    if let Some(prefix) = installed_prefix() {
        // The install laid every name out in PREFIX/lib.
        return Ok(prefix.join("lib"));
    }
    let library = built_library()?;
    let parent = library.parent().unwrap_or(Path::new("."));
    ensure_layout(&library, &parent.join("softgl-lib"))
}

/// The compiler and linker flags for building a program against softgl.
pub fn build_flags(include: &Path, lib: &Path) -> Vec<String> {
    let mut flags = vec![
        format!("-I{}", include.display()),
        format!("-L{}", lib.display()),
        format!("-Wl,-rpath,{}", lib.display()),
    ];
    flags.extend(LINK_LIBRARIES.iter().map(|l| l.to_string()));
    flags
}

/// What every program is linked with, in this order.
pub const LINK_LIBRARIES: &[&str] = &["-lglut", "-lGLU", "-lOSMesa", "-lGL", "-lm"];
