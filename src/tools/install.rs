//! `softgl install --prefix DIR`: a self-contained installation —
//! `DIR/lib/libsoftgl.so` with every name programs link against beside it (relative
//! links), `DIR/include/GL/*.h`, pkg-config files in `DIR/lib/pkgconfig`, and a copy of
//! this command in `DIR/bin` that finds the rest relative to itself (see `home`).

use std::path::{Path, PathBuf};

use super::home;
use super::libdir::LIBRARY_NAMES;

pub use super::home::LIBRARY_FILE;

/// A pkg-config module: its name, what it describes, and the library it links.
struct PkgConfig {
    module: &'static str,
    description: &'static str,
    library: &'static str,
    requires: &'static str,
}

const PKG_CONFIG: &[PkgConfig] = &[
    PkgConfig {
        module: "gl",
        description: "softgl: software fixed-function OpenGL 1.x",
        library: "GL",
        requires: "",
    },
    PkgConfig {
        module: "opengl",
        description: "softgl: software fixed-function OpenGL 1.x (GLVND's libOpenGL name)",
        library: "OpenGL",
        requires: "",
    },
    PkgConfig {
        module: "glu",
        description: "softgl's GLU",
        library: "GLU",
        requires: "gl",
    },
    PkgConfig {
        module: "glut",
        description: "softgl's headless GLUT (freeglut's API)",
        library: "glut",
        requires: "gl glu",
    },
    PkgConfig {
        module: "osmesa",
        description: "softgl's OSMesa (off-screen rendering into the program's buffer)",
        library: "OSMesa",
        requires: "gl",
    },
];

/// The text of one `.pc` file for `prefix`. The library directory goes into the rpath, so a
/// program built with `pkg-config --libs` runs without `LD_LIBRARY_PATH`.
fn pc_file(prefix: &Path, pc: &PkgConfig) -> String {
    let mut text = format!(
        "prefix={}\nlibdir=${{prefix}}/lib\nincludedir=${{prefix}}/include\n\n\
         Name: {}\nDescription: {}\nVersion: {}\n",
        prefix.display(),
        pc.module,
        pc.description,
        env!("CARGO_PKG_VERSION")
    );
    if !pc.requires.is_empty() {
        text += &format!("Requires: {}\n", pc.requires);
    }
    text += &format!(
        "Libs: -L${{libdir}} -Wl,-rpath,${{libdir}} -l{}\nCflags: -I${{includedir}}\n",
        pc.library
    );
    text
}

fn io_error<'a>(what: &'a str, path: &'a Path) -> impl FnOnce(std::io::Error) -> String + 'a {
    move |e| format!("cannot {what} {}: {e}", path.display())
}

/// Copies `from` to `to`, replacing `to` (never writing through a link or into a running
/// binary: the new file is renamed into place).
fn copy_file(from: &Path, to: &Path) -> Result<(), String> {
    let tmp = to.with_extension("softgl-install-tmp");
    std::fs::copy(from, &tmp).map_err(io_error("copy to", &tmp))?;
    std::fs::rename(&tmp, to).map_err(io_error("replace", to))
}

/// Installs under `prefix`; a summary of what went where.
pub fn install(prefix: &Path) -> Result<String, String> {
    std::fs::create_dir_all(prefix).map_err(io_error("create", prefix))?;
    let prefix = prefix.canonicalize().map_err(io_error("find", prefix))?;
    let library = home::built_library()?;
    let include = home::include_dir()?;
    let exe = std::env::current_exe().map_err(|e| format!("cannot find this executable: {e}"))?;
    let (bin_dir, lib_dir, inc_dir, pc_dir) = (
        prefix.join("bin"),
        prefix.join("lib"),
        prefix.join("include").join("GL"),
        prefix.join("lib").join("pkgconfig"),
    );
    for d in [&bin_dir, &lib_dir, &inc_dir, &pc_dir] {
        std::fs::create_dir_all(d).map_err(io_error("create", d))?;
    }

    // The library once, and every name as a relative link (the prefix can move).
    let lib_file = lib_dir.join(LIBRARY_FILE);
    if library.canonicalize().ok() != lib_file.canonicalize().ok() {
        copy_file(&library, &lib_file)?;
    }
    for name in LIBRARY_NAMES {
        let link = lib_dir.join(name);
        match std::fs::remove_file(&link) {
            Ok(()) => {}
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
            Err(e) => return Err(io_error("replace", &link)(e)),
        }
        std::os::unix::fs::symlink(LIBRARY_FILE, &link).map_err(io_error("create", &link))?;
    }

    let mut headers: Vec<PathBuf> = std::fs::read_dir(include.join("GL"))
        .map_err(io_error("read", &include))?
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "h"))
        .collect();
    headers.sort();
    for h in &headers {
        let to = inc_dir.join(h.file_name().unwrap_or_default());
        if h.canonicalize().ok() != to.canonicalize().ok() {
            copy_file(h, &to)?;
        }
    }

    for pc in PKG_CONFIG {
        let path = pc_dir.join(format!("{}.pc", pc.module));
        std::fs::write(&path, pc_file(&prefix, pc)).map_err(io_error("write", &path))?;
    }

    let bin = bin_dir.join("softgl");
    if exe.canonicalize().ok() != bin.canonicalize().ok() {
        copy_file(&exe, &bin)?;
    }

    Ok(format!(
        "softgl: installed under {p}\n  {b}\n  {l} (and {n} names: {names})\n  {h} header(s) in {i}\n  \
         pkg-config: {pcs} in {pc}\n  build a program: cc prog.c $(PKG_CONFIG_PATH={pc} \
         pkg-config --cflags --libs gl glu glut) -lm\n",
        p = prefix.display(),
        b = bin.display(),
        l = lib_file.display(),
        n = LIBRARY_NAMES.len(),
        names = LIBRARY_NAMES.join(" "),
        h = headers.len(),
        i = inc_dir.display(),
        pcs = PKG_CONFIG
            .iter()
            .map(|p| format!("{}.pc", p.module))
            .collect::<Vec<_>>()
            .join(" "),
        pc = pc_dir.display()
    ))
}
