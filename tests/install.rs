//! `softgl install --prefix DIR` as a user relies on it: a course program copied out of the
//! tree builds with `pkg-config --cflags --libs gl glu glut` and with a stock CMake project
//! (find_package(OpenGL), find_package(GLUT), CMAKE_PREFIX_PATH=DIR), runs on softgl's
//! library from DIR, and `DIR/bin/softgl run` works from a copy of the install with the
//! original install removed.

#[path = "common/command.rs"]
mod command;
use command::text;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn dir(name: &str) -> PathBuf {
    command::workdir("install", name)
}

/// Runs a command that must succeed; a missing tool fails the test saying how to get it.
fn must(cmd: &mut Command, what: &str) -> Output {
    let program = cmd.get_program().to_string_lossy().into_owned();
    let o = cmd.output().unwrap_or_else(|e| {
        panic!(
            "{what}: cannot run {program}: {e}. Install it: scripts/install-deps.sh \
             (apt-get install cmake pkg-config gcc)"
        )
    });
    assert!(o.status.success(), "{what} failed:\n{}", text(&o));
    o
}

/// The course program every build below uses (GL + GLU + GLUT).
fn program(into: &Path) -> PathBuf {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("c_tests/glut_glu_lit.c");
    let to = into.join("prog.c");
    std::fs::copy(src, &to).unwrap();
    to
}

/// The picture a GLUT program built against the install writes (SOFTGL_OUT), checked to
/// be drawn by softgl's library from `prefix` and not blank.
fn run_built(exe: &Path, prefix: &Path) -> Vec<u8> {
    let ldd = must(Command::new("ldd").arg(exe), "ldd");
    let ldd = String::from_utf8_lossy(&ldd.stdout);
    let gl = ldd
        .lines()
        .find(|l| l.contains("libGL.so.1"))
        .unwrap_or_else(|| panic!("{} does not load libGL.so.1:\n{ldd}", exe.display()));
    assert!(
        gl.contains(&prefix.join("lib").to_string_lossy().to_string()),
        "libGL.so.1 must come from the install: {gl}"
    );
    let out = exe.with_extension("png");
    must(
        Command::new(exe)
            .env("SOFTGL_OUT", &out)
            .env_remove("LD_LIBRARY_PATH"),
        "running the program",
    );
    let img = image::open(&out).unwrap().to_rgb8();
    let first = *img.get_pixel(0, 0);
    assert!(
        img.pixels().filter(|p| **p != first).count() > 1000,
        "{} is blank",
        out.display()
    );
    std::fs::read(&out).unwrap()
}

const CMAKE_LISTS: &str = "\
cmake_minimum_required(VERSION 3.10)
project(course C)
find_package(OpenGL REQUIRED)
find_package(GLUT REQUIRED)
add_executable(prog prog.c)
target_link_libraries(prog OpenGL::GL OpenGL::GLU GLUT::GLUT m)
";

#[test]
fn an_install_builds_runs_and_moves() {
    let softgl = env!("CARGO_BIN_EXE_softgl");
    let root = dir("prefix");
    let prefix = root.join("softgl");
    must(
        Command::new(softgl)
            .args(["install", "--prefix"])
            .arg(&prefix),
        "softgl install",
    );
    for name in softgl::tools::libdir::LIBRARY_NAMES {
        assert!(prefix.join("lib").join(name).exists(), "lib/{name}");
    }
    for f in [
        "include/GL/gl.h",
        "include/GL/glu.h",
        "include/GL/glut.h",
        "include/GL/osmesa.h",
        "lib/pkgconfig/gl.pc",
        "lib/pkgconfig/glu.pc",
        "lib/pkgconfig/glut.pc",
        "lib/pkgconfig/osmesa.pc",
        "bin/softgl",
    ] {
        assert!(prefix.join(f).is_file(), "{f} in the install");
    }

    // pkg-config, as a Makefile would.
    let work = dir("pkg-config");
    let src = program(&work);
    let pc = must(
        Command::new("pkg-config")
            .args(["--cflags", "--libs", "gl", "glu", "glut"])
            .env("PKG_CONFIG_PATH", prefix.join("lib/pkgconfig")),
        "pkg-config",
    );
    let flags: Vec<String> = String::from_utf8_lossy(&pc.stdout)
        .split_whitespace()
        .map(String::from)
        .collect();
    let exe = work.join("prog");
    must(
        Command::new("cc")
            .arg(&src)
            .args(&flags)
            .arg("-lm")
            .arg("-o")
            .arg(&exe),
        "cc with pkg-config's flags",
    );
    let by_pkg_config = run_built(&exe, &prefix);

    // A stock CMake project.
    let work = dir("cmake");
    program(&work);
    std::fs::write(work.join("CMakeLists.txt"), CMAKE_LISTS).unwrap();
    let build = work.join("build");
    must(
        Command::new("cmake")
            .arg("-S")
            .arg(&work)
            .arg("-B")
            .arg(&build)
            .arg(format!("-DCMAKE_PREFIX_PATH={}", prefix.display())),
        "cmake configure",
    );
    must(
        Command::new("cmake").arg("--build").arg(&build),
        "cmake --build",
    );
    let by_cmake = run_built(&build.join("prog"), &prefix);
    assert!(by_cmake == by_pkg_config, "the two builds draw the same");

    // The install copied elsewhere, the original removed: `softgl run` from the copy finds
    // its headers and libraries beside itself, nothing of the source tree.
    // Outside the source tree (the test's own scratch lies inside it).
    let away = std::env::temp_dir().join(format!("softgl-install-test-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&away);
    std::fs::create_dir_all(&away).unwrap();
    let moved = away.join("opt");
    must(
        Command::new("cp").arg("-a").arg(&prefix).arg(&moved),
        "cp -a",
    );
    std::fs::remove_dir_all(&root).unwrap();
    let moved_softgl = moved.join("bin/softgl");
    let flags = must(
        Command::new(&moved_softgl)
            .arg("flags")
            .env_remove("SOFTGL_HOME"),
        "softgl flags from the moved install",
    );
    let flags = String::from_utf8_lossy(&flags.stdout).into_owned();
    assert!(
        flags.contains(&format!("-I{}", moved.join("include").display()))
            && !flags.contains(env!("CARGO_MANIFEST_DIR")),
        "{flags}"
    );
    let work = away.join("run");
    std::fs::create_dir_all(&work).unwrap();
    let src = program(&work);
    let out = work.join("run.png");
    must(
        Command::new(&moved_softgl)
            .arg("run")
            .arg(&src)
            .arg("-o")
            .arg(&out)
            .env_remove("SOFTGL_HOME")
            .current_dir(&work),
        "softgl run from the moved install",
    );
    assert!(
        std::fs::read(&out).unwrap() == by_pkg_config,
        "softgl run from the install draws what the installed library drew"
    );
    std::fs::remove_dir_all(&away).unwrap();
}
