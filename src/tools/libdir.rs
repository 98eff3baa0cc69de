//! Lays out a library directory in which `-lGL`, `-lOSMesa`, `-lGLU`, `-lglut` and
//! `LD_LIBRARY_PATH` all find the one built library.

use std::io;
use std::path::{Path, PathBuf};

/// The names under which the single softgl shared object is offered.
pub const LIBRARY_NAMES: &[&str] = &[
    "libGL.so.1",
    "libGL.so",
    "libOSMesa.so.8",
    "libOSMesa.so",
    "libGLU.so.1",
    "libGLU.so",
    "libglut.so.3",
    // freeglut 3.4's soname (Debian 12): what a program linked with the system's -lglut asks for.
    "libglut.so.3.12",
    "libglut.so",
    // GLVND's name for the GL entry points: what CMake's find_package(OpenGL) links first.
    "libOpenGL.so.0",
    "libOpenGL.so",
];

/// Creates `dir` (if needed) and, inside it, a symbolic link per name in [`LIBRARY_NAMES`]
/// pointing at `built` (an absolute path is used so the directory can be moved around).
pub fn lay_out(built: &Path, dir: &Path) -> io::Result<PathBuf> {
    std::fs::create_dir_all(dir)?;
    let target = built.canonicalize()?;
    for name in LIBRARY_NAMES {
        let link = dir.join(name);
        // Replace stale links from an earlier build; a missing link is not an error.
        match std::fs::remove_file(&link) {
            Ok(()) => {}
            Err(e) if e.kind() == io::ErrorKind::NotFound => {}
            Err(e) => return Err(e),
        }
        std::os::unix::fs::symlink(&target, &link)?;
    }
    Ok(dir.to_path_buf())
}

/// The built `libsoftgl.so` next to (or one level above) a binary in a cargo target directory:
/// `target/<profile>/softgl` and `target/<profile>/deps/<test>-<hash>` both find
/// `target/<profile>/libsoftgl.so`.
pub fn built_library_near(exe: &Path) -> Option<PathBuf> {
    let mut dir = exe.parent()?;
    for _ in 0..2 {
        let candidate = dir.join("libsoftgl.so");
        if candidate.exists() {
            return Some(candidate);
        }
        dir = dir.parent()?;
    }
    None
}
