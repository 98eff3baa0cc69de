//! The `softgl` command itself: what it says and how it exits when a program does not
//! compile, crashes, fails or draws nothing — and that the working paths (GLUT, OSMesa,
//! contact sheets, libdir, flags) do what `softgl --help` says.

#[path = "common/command.rs"]
mod command;
use command::{softgl, text};

use std::path::{Path, PathBuf};
use std::process::Command;

fn workdir(name: &str) -> PathBuf {
    command::workdir("cli", name)
}

fn write(dir: &Path, file: &str, source: &str) -> String {
    let p = dir.join(file);
    std::fs::write(&p, source).unwrap();
    p.to_string_lossy().into_owned()
}

fn png_size(path: &Path) -> (u32, u32) {
    image::image_dimensions(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

const GLUT_PROGRAM: &str = r#"
#include <GL/glut.h>
static float shade = 0.2f;
static void display(void) {
    glClearColor(shade, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0.0f, 1.0f, 0.0f);
    glutSolidTeapot(0.5);
    glFlush();
}
static void key(unsigned char k, int x, int y) {
    (void)x; (void)y;
    if (k == 'r') { shade += 0.3f; glutPostRedisplay(); }
}
int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitWindowSize(64, 48);
    glutCreateWindow("cli");
    glutDisplayFunc(display);
    glutKeyboardFunc(key);
    glutMainLoop();
    return 7; /* never reached: GLUT exits after the last frame */
}
"#;

const OSMESA_PROGRAM: &str = r#"
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdlib.h>
int main(void) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    void *buffer = malloc(40 * 30 * 4);
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 40, 30)) return 1;
    glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    FINISH
    OSMesaDestroyContext(ctx);
    free(buffer);
    return 0;
}
"#;

#[test]
fn a_compile_error_shows_the_compilers_message() {
    let dir = workdir("compile_error");
    let src = write(
        &dir,
        "broken.c",
        "int main(void) { return undeclared_thing; }\n",
    );
    let o = softgl(&["run", &src, "-o", dir.join("x.png").to_str().unwrap()]);
    let t = text(&o);
    assert_eq!(o.status.code(), Some(1), "{t}");
    assert!(
        t.contains("undeclared_thing") && t.contains("error"),
        "the compiler's message: {t}"
    );
    assert!(t.contains("compiling failed"), "{t}");
}

#[test]
fn a_crash_is_reported_with_its_signal() {
    let dir = workdir("crash");
    let src = write(
        &dir,
        "crash.c",
        "#include <signal.h>\n#include <GL/glut.h>\nint main(int c, char **v) { glutInit(&c, v); raise(SIGSEGV); return 0; }\n",
    );
    let o = softgl(&["run", &src, "-o", dir.join("x.png").to_str().unwrap()]);
    let t = text(&o);
    assert_eq!(o.status.code(), Some(3), "{t}");
    assert!(
        t.contains("crashed") && t.contains("signal 11") && t.contains("SIGSEGV"),
        "{t}"
    );
}

#[test]
fn a_failing_program_gives_its_exit_status() {
    let dir = workdir("exit_status");
    let src = write(&dir, "fails.c", "int main(void) { return 3; }\n");
    let o = softgl(&["run", &src, "-o", dir.join("x.png").to_str().unwrap()]);
    let t = text(&o);
    assert_eq!(o.status.code(), Some(3), "{t}");
    assert!(t.contains("exited with status 3"), "{t}");
}

#[test]
fn a_program_that_draws_nothing_is_told_so() {
    let dir = workdir("no_frame");
    let src = write(&dir, "quiet.c", &OSMESA_PROGRAM.replace("FINISH", ""));
    let out = dir.join("none.png");
    let o = softgl(&["run", &src, "-o", out.to_str().unwrap()]);
    let t = text(&o);
    assert_eq!(o.status.code(), Some(4), "{t}");
    assert!(
        t.contains("wrote no picture") && t.contains("glFinish"),
        "{t}"
    );
    assert!(!out.exists());
}

#[test]
fn an_osmesa_program_writes_at_glfinish() {
    let dir = workdir("osmesa");
    let src = write(
        &dir,
        "blue.c",
        &OSMESA_PROGRAM.replace("FINISH", "glFinish();"),
    );
    let out = dir.join("blue.png");
    let o = softgl(&["run", &src, "-o", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o));
    assert_eq!(png_size(&out), (40, 30));
    let img = image::open(&out).unwrap().to_rgb8();
    assert_eq!(img.get_pixel(5, 5).0, [0, 0, 255]);
}

#[test]
fn a_glut_program_runs_its_script_and_exits_cleanly() {
    let dir = workdir("glut");
    let src = write(&dir, "teapot.c", GLUT_PROGRAM);
    let out = dir.join("frame.png");
    let sheet = dir.join("sheet.png");
    let o = softgl(&[
        "run",
        &src,
        "-o",
        out.to_str().unwrap(),
        "--keys",
        "rr",
        "--size",
        "80x60",
        "--contact-sheet",
        sheet.to_str().unwrap(),
    ]);
    let t = text(&o);
    assert!(o.status.success(), "{t}");
    // Three frames (the first picture and one per key), numbered, with progress lines.
    let frames: Vec<PathBuf> = (0..3)
        .map(|i| dir.join(format!("frame-{i:03}.png")))
        .collect();
    for f in &frames {
        assert_eq!(png_size(f), (80, 60), "{t}");
    }
    assert!(!dir.join("frame-003.png").exists());
    assert!(t.contains("frame 3/3 ->"), "progress on stderr: {t}");
    let red = |f: &Path| image::open(f).unwrap().to_rgb8().get_pixel(0, 0).0[0];
    assert!(red(&frames[0]) < red(&frames[1]) && red(&frames[1]) < red(&frames[2]));
    assert!(sheet.exists());
    // The same frames as a contact sheet from the directory.
    let sheet2 = dir.join("again.png");
    let frames_dir = workdir("glut_frames");
    for f in &frames {
        std::fs::copy(f, frames_dir.join(f.file_name().unwrap())).unwrap();
    }
    let o = softgl(&[
        "run",
        frames_dir.to_str().unwrap(),
        "--contact-sheet",
        sheet2.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o));
    assert_eq!(png_size(&sheet2), png_size(&sheet));
}

#[test]
fn frames_and_single_files() {
    let dir = workdir("frames");
    let src = write(&dir, "teapot.c", GLUT_PROGRAM);
    // --frames 1 with keys: one picture, at exactly the path given.
    let out = dir.join("one.png");
    let o = softgl(&[
        "run",
        &src,
        "-o",
        out.to_str().unwrap(),
        "--keys",
        "rrr",
        "--frames",
        "1",
    ]);
    assert!(o.status.success(), "{}", text(&o));
    assert_eq!(png_size(&out), (64, 48));
    // A %d pattern is used as given.
    let pattern = dir.join("f%d.png");
    let o = softgl(&["run", &src, "-o", pattern.to_str().unwrap(), "--keys", "r"]);
    assert!(o.status.success(), "{}", text(&o));
    assert!(dir.join("f0.png").exists() && dir.join("f1.png").exists());
}

#[test]
fn glut_before_glutinit_is_explained() {
    let dir = workdir("no_init");
    let src = write(
        &dir,
        "early.c",
        "#include <GL/glut.h>\nint main(void) { glutCreateWindow(\"x\"); return 0; }\n",
    );
    let o = softgl(&["run", &src, "-o", dir.join("x.png").to_str().unwrap()]);
    let t = text(&o);
    assert_eq!(o.status.code(), Some(3), "{t}");
    assert!(t.contains("without first calling 'glutInit'"), "{t}");
}

#[test]
fn bad_arguments_are_usage_errors() {
    for args in [
        &["run"][..],
        &["run", "a.c", "--keys", "<NOPE>"],
        &["run", "a.c", "--size", "big"],
        &["run", "a.c", "--frames", "0"],
        &["run", "a.c", "--bogus"],
        &["frobnicate"],
    ] {
        let o = softgl(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", text(&o));
    }
    let dir = workdir("bad_keys");
    let src = write(&dir, "teapot.c", GLUT_PROGRAM);
    let o = softgl(&["run", &src, "--keys", "ab<NOPE>"]);
    let t = text(&o);
    assert_eq!(o.status.code(), Some(2), "{t}");
    assert!(t.contains("character 3") && t.contains("NOPE"), "{t}");
}

#[test]
fn libdir_and_flags_describe_the_library() {
    let o = softgl(&["libdir"]);
    assert!(o.status.success(), "{}", text(&o));
    let dir = PathBuf::from(String::from_utf8_lossy(&o.stdout).trim());
    for name in softgl::tools::libdir::LIBRARY_NAMES {
        assert!(dir.join(name).exists(), "{name} in {}", dir.display());
    }
    let mine = workdir("libdir").join("lib");
    let o = softgl(&["libdir", mine.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o));
    assert!(mine.join("libglut.so.3").exists() && mine.join("libGLU.so.1").exists());
    let o = softgl(&["flags"]);
    let flags = String::from_utf8_lossy(&o.stdout);
    assert!(
        flags.contains("-lglut -lGLU -lOSMesa -lGL -lm") && flags.contains("-I"),
        "{flags}"
    );
    let o = softgl(&["--help"]);
    assert!(o.status.success() && text(&o).contains("Usage: softgl"));
}

#[test]
fn a_cpp_program_is_built_with_cpp() {
    let dir = workdir("cpp");
    let src = write(
        &dir,
        "scene.cpp",
        r#"
#include <GL/glut.h>
#include <vector>
static std::vector<float> shades{0.1f, 0.5f, 0.9f};
static void display() {
    glClearColor(shades[1], shades[2], shades[0], 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}
int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutCreateWindow("c++");
    glutDisplayFunc(display);
    glutMainLoop();
}
"#,
    );
    let out = dir.join("scene.png");
    let o = softgl(&["run", &src, "-o", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o));
    assert_eq!(png_size(&out), (300, 300), "freeglut's default window size");
    let px = image::open(&out).unwrap().to_rgb8().get_pixel(0, 0).0;
    assert_eq!(px, [128, 230, 26]);
}

#[test]
fn a_double_buffered_program_that_never_swaps_is_explained() {
    let dir = workdir("no_swap");
    let src = write(
        &dir,
        "noswap.c",
        r#"
#include <GL/glut.h>
static void display(void) { glClear(GL_COLOR_BUFFER_BIT); glFlush(); }
int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutCreateWindow("no swap");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
"#,
    );
    let o = softgl(&["run", &src, "-o", dir.join("x.png").to_str().unwrap()]);
    let t = text(&o);
    assert_eq!(o.status.code(), Some(4), "{t}");
    assert!(t.contains("without calling glutSwapBuffers"), "{t}");
    assert!(t.contains("wrote no picture"), "{t}");
}

#[test]
fn every_subcommand_has_help_and_there_is_a_version() {
    let dir = workdir("help");
    for sub in [
        "run", "sheet", "libdir", "flags", "install", "compare", "grade",
    ] {
        let o = Command::new(env!("CARGO_BIN_EXE_softgl"))
            .args([sub, "--help"])
            .current_dir(&dir)
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(0), "{sub} --help: {}", text(&o));
        assert!(text(&o).contains("Usage: softgl"), "{sub}: {}", text(&o));
    }
    let o = softgl(&["grade", "merge", "--help"]);
    assert!(o.status.success(), "{}", text(&o));
    assert!(
        std::fs::read_dir(&dir).unwrap().next().is_none(),
        "--help created something"
    );
    let o = softgl(&["--version"]);
    assert!(o.status.success());
    assert_eq!(
        String::from_utf8_lossy(&o.stdout).trim(),
        format!("softgl {}", env!("CARGO_PKG_VERSION"))
    );
}

#[test]
fn the_extension_chooses_the_format_or_is_refused() {
    let dir = workdir("formats");
    let src = write(&dir, "teapot.c", GLUT_PROGRAM);
    let jpg = dir.join("x.jpg");
    let o = softgl(&["run", &src, "-o", jpg.to_str().unwrap()]);
    let t = text(&o);
    assert_eq!(o.status.code(), Some(2), "{t}");
    assert!(
        t.contains(".png") && t.contains(".ppm") && !t.contains("wrote"),
        "{t}"
    );
    assert!(!jpg.exists());
    // PPM and BMP: the same pixels as the PNG.
    let png = dir.join("x.png");
    assert!(softgl(&["run", &src, "-o", png.to_str().unwrap()])
        .status
        .success());
    let want = image::open(&png).unwrap().to_rgb8();
    for ext in ["ppm", "bmp"] {
        let out = dir.join(format!("x.{ext}"));
        let o = softgl(&["run", &src, "-o", out.to_str().unwrap()]);
        assert!(o.status.success(), "{}", text(&o));
        let bytes = std::fs::read(&out).unwrap();
        if ext == "ppm" {
            assert!(bytes.starts_with(b"P6"), "a binary PPM");
        }
        assert_eq!(image::open(&out).unwrap().to_rgb8(), want, "{ext}");
    }
    // Several frames into .gif: one animated GIF, and progress as frame i/N.
    let gif = dir.join("anim.gif");
    let o = softgl(&["run", &src, "-o", gif.to_str().unwrap(), "--keys", "rr"]);
    let t = text(&o);
    assert!(o.status.success(), "{t}");
    assert!(t.contains("frame 1/3") && t.contains("frame 3/3"), "{t}");
    assert!(t.contains("wrote 3 frames as"), "{t}");
    use image::AnimationDecoder;
    let decoder = image::codecs::gif::GifDecoder::new(std::io::BufReader::new(
        std::fs::File::open(&gif).unwrap(),
    ))
    .unwrap();
    let frames = decoder.into_frames().collect_frames().unwrap();
    assert_eq!(frames.len(), 3);
    let red = |k: usize| frames[k].buffer().get_pixel(0, 0).0[0];
    assert!(red(0) < red(1) && red(1) < red(2));
}

#[test]
fn mixed_c_and_cpp_sources_use_cc_and_cxx() {
    let dir = workdir("mixed");
    let main = write(
        &dir,
        "main.c",
        "#include <GL/glut.h>\nvoid draw(void);\nstatic void display(void) { draw(); glFlush(); }\n\
         int main(int c, char **v) { glutInit(&c, v); glutInitWindowSize(8, 8); \
         glutCreateWindow(\"m\"); glutDisplayFunc(display); glutMainLoop(); return 0; }\n",
    );
    let draw = write(
        &dir,
        "draw.cpp",
        "#include <GL/gl.h>\n#include <vector>\nextern \"C\" void draw() { std::vector<float> c{0.0f, 1.0f}; \
         glClearColor(c[0], c[1], c[0], 1.0f); glClear(GL_COLOR_BUFFER_BIT); }\n",
    );
    // Wrappers that record each call: CC must see main.c only, CXX draw.cpp and the link.
    let calls = dir.join("calls.txt");
    for (name, real) in [("my-cc", "cc"), ("my-cxx", "c++")] {
        let script = dir.join(name);
        std::fs::write(
            &script,
            format!(
                "#!/bin/sh\necho \"{name} $*\" >> {}\nexec {real} \"$@\"\n",
                calls.display()
            ),
        )
        .unwrap();
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(&script, std::fs::Permissions::from_mode(0o755)).unwrap();
    }
    let out = dir.join("m.png");
    let o = Command::new(env!("CARGO_BIN_EXE_softgl"))
        .args(["run", &main, &draw, "-o", out.to_str().unwrap()])
        .env("CC", dir.join("my-cc"))
        .env("CXX", dir.join("my-cxx"))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", text(&o));
    assert_eq!(
        image::open(&out).unwrap().to_rgb8().get_pixel(0, 0).0,
        [0, 255, 0]
    );
    let log = std::fs::read_to_string(&calls).unwrap();
    let lines: Vec<&str> = log.lines().collect();
    assert_eq!(lines.len(), 3, "{log}");
    assert!(
        lines[0].starts_with("my-cc -c") && lines[0].contains("main.c"),
        "{log}"
    );
    assert!(
        lines[1].starts_with("my-cxx -c") && lines[1].contains("draw.cpp"),
        "{log}"
    );
    assert!(
        lines[2].starts_with("my-cxx ") && lines[2].contains("-lGL"),
        "{log}"
    );
}

#[test]
fn a_missing_gl_function_gets_a_hint() {
    let dir = workdir("hint");
    let src = write(
        &dir,
        "vbo.c",
        "#include <GL/gl.h>\nint main(void) { glCompressedTexImage2D(GL_TEXTURE_2D, 0, 0, 4, 4, 0, 16, 0); return 0; }\n",
    );
    let o = softgl(&["run", &src, "-o", dir.join("x.png").to_str().unwrap()]);
    let t = text(&o);
    assert_eq!(o.status.code(), Some(1), "{t}");
    assert!(
        t.contains(
            "glCompressedTexImage2D is part of compressed textures (OpenGL 1.3), which softgl does not implement"
        ),
        "{t}"
    );
}

/// A program that forks: parent and child each write their pid to a file (named by the
/// arguments) and sleep far longer than any test waits.
const FORKING_PROGRAM: &str = r#"
#include <stdio.h>
#include <unistd.h>
static void note(const char *path) {
    FILE *f = fopen(path, "w");
    fprintf(f, "%d\n", (int)getpid());
    fclose(f);
}
int main(int argc, char **argv) {
    if (argc < 3) return 1;
    if (fork() == 0) { note(argv[2]); sleep(60); return 0; }
    note(argv[1]);
    sleep(60);
    return 0;
}
"#;

/// The pid written in `path`, waiting up to 20 s for it to appear.
fn wait_for_pid(path: &Path) -> u32 {
    for _ in 0..2000 {
        if let Ok(t) = std::fs::read_to_string(path) {
            if let Ok(pid) = t.trim().parse() {
                return pid;
            }
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    panic!("{} was never written", path.display());
}

/// Whether process `pid` still runs (a zombie waiting for its reaper does not).
fn running(pid: u32) -> bool {
    // Killing a group is asynchronous: give the kernel a moment.
    for _ in 0..200 {
        match std::fs::read_to_string(format!("/proc/{pid}/stat")) {
            Err(_) => return false,
            Ok(stat) => {
                let state = stat.rsplit(')').next().unwrap_or("").trim_start();
                if state.starts_with('Z') || state.starts_with('X') {
                    return false;
                }
            }
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    true
}

#[test]
fn a_timeout_kills_what_the_program_forked() {
    let dir = workdir("timeout_fork");
    let src = write(&dir, "forks.c", FORKING_PROGRAM);
    let (parent, child) = (dir.join("parent.pid"), dir.join("child.pid"));
    let o = softgl(&[
        "run",
        &src,
        "--timeout",
        "1",
        "-o",
        dir.join("x.png").to_str().unwrap(),
        "--",
        parent.to_str().unwrap(),
        child.to_str().unwrap(),
    ]);
    let t = text(&o);
    assert_eq!(o.status.code(), Some(3), "{t}");
    assert!(t.contains("still running after 1 s"), "{t}");
    let (p, c) = (wait_for_pid(&parent), wait_for_pid(&child));
    assert!(!running(p), "the program {p} still runs");
    assert!(!running(c), "the program's child {c} still runs");
}

/// `softgl run` of the forking program in a test folder of its own, with TMPDIR a private
/// folder (where the scratch directory goes), once the program and its child have started:
/// the run, that TMPDIR, and the program's and its child's pids.
fn run_forking_program(name: &str) -> (std::process::Child, PathBuf, u32, u32) {
    let dir = workdir(name);
    let src = write(&dir, "forks.c", FORKING_PROGRAM);
    let tmp = dir.join("tmp");
    std::fs::create_dir_all(&tmp).unwrap();
    let (parent, child) = (dir.join("parent.pid"), dir.join("child.pid"));
    let run = Command::new(env!("CARGO_BIN_EXE_softgl"))
        .env("TMPDIR", &tmp)
        .args([
            "run",
            &src,
            "-o",
            dir.join("x.png").to_str().unwrap(),
            "--",
            parent.to_str().unwrap(),
            child.to_str().unwrap(),
        ])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let (p, c) = (wait_for_pid(&parent), wait_for_pid(&child));
    (run, tmp, p, c)
}

#[test]
fn sigterm_to_softgl_run_kills_the_program_and_removes_the_scratch_dir() {
    let (run, tmp, p, c) = run_forking_program("sigterm");
    let scratch: Vec<_> = std::fs::read_dir(&tmp).unwrap().collect();
    assert_eq!(
        scratch.len(),
        1,
        "the scratch directory while the program runs"
    );
    let kill = Command::new("kill")
        .args(["-TERM", &run.id().to_string()])
        .status()
        .unwrap();
    assert!(kill.success());
    let o = run.wait_with_output().unwrap();
    let t = text(&o);
    assert_eq!(o.status.code(), Some(128 + 15), "{t}");
    assert!(t.contains("stopped by SIGTERM"), "{t}");
    assert!(!running(p), "the program {p} still runs");
    assert!(!running(c), "the program's child {c} still runs");
    let left: Vec<_> = std::fs::read_dir(&tmp).unwrap().collect();
    assert!(left.is_empty(), "left in the temp folder: {left:?}");
}

/// Several frames into .apng: one animated PNG whose first and last frames are, pixel for
/// pixel, the PNG frames the same run writes one file each.
#[test]
fn several_frames_into_apng_make_one_animated_png() {
    use image::AnimationDecoder;
    let dir = workdir("apng");
    let src = write(&dir, "teapot.c", GLUT_PROGRAM);
    let singles = dir.join("single.png");
    let o = softgl(&["run", &src, "-o", singles.to_str().unwrap(), "--keys", "rr"]);
    assert!(o.status.success(), "{}", text(&o));
    let expected: Vec<image::RgbaImage> = (0..3)
        .map(|i| {
            image::open(dir.join(format!("single-{i:03}.png")))
                .unwrap()
                .to_rgba8()
        })
        .collect();
    assert_ne!(expected[0], expected[2], "the key changes the picture");
    let apng = dir.join("anim.apng");
    let o = softgl(&["run", &src, "-o", apng.to_str().unwrap(), "--keys", "rr"]);
    let t = text(&o);
    assert!(o.status.success(), "{t}");
    assert!(t.contains("wrote 3 frames as"), "{t}");
    assert!(
        !dir.join("anim-000.apng").exists(),
        "no frame files beside it"
    );
    let decoder = image::codecs::png::PngDecoder::new(std::io::BufReader::new(
        std::fs::File::open(&apng).unwrap(),
    ))
    .unwrap();
    assert!(decoder.is_apng().unwrap(), "an animated PNG (acTL)");
    let frames = decoder
        .apng()
        .unwrap()
        .into_frames()
        .collect_frames()
        .unwrap();
    assert_eq!(frames.len(), 3);
    assert_eq!(frames[0].delay().numer_denom_ms(), (100, 1));
    assert_eq!(frames[0].buffer(), &expected[0]);
    assert_eq!(frames[2].buffer(), &expected[2]);
}

/// SIGKILL reaches no handler: the program still goes with softgl run (PR_SET_PDEATHSIG),
/// and the run's warden, which sees the run's pipe close, kills what the program forked and
/// removes the scratch directory.
#[test]
fn sigkill_to_softgl_run_takes_the_program_its_child_and_the_scratch_dir() {
    let (mut run, tmp, p, c) = run_forking_program("sigkill");
    let scratch: Vec<_> = std::fs::read_dir(&tmp).unwrap().collect();
    assert_eq!(
        scratch.len(),
        1,
        "the scratch directory while the program runs"
    );
    run.kill().unwrap();
    run.wait().unwrap();
    let program_gone = !running(p);
    let child_gone = !running(c);
    if !child_gone {
        let _ = Command::new("kill")
            .args(["-KILL", &c.to_string()])
            .status();
    }
    assert!(
        program_gone,
        "the program {p} outlived a SIGKILLed softgl run"
    );
    assert!(
        child_gone,
        "the program's child {c} outlived a SIGKILLed softgl run"
    );
    // The warden removes the directory after the kill: give it a moment.
    let mut left = Vec::new();
    for _ in 0..200 {
        left = std::fs::read_dir(&tmp).unwrap().collect::<Vec<_>>();
        if left.is_empty() {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    assert!(left.is_empty(), "left in the temp folder: {left:?}");
}
