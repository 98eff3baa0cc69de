//! GLX on softgl, under Xvfb: course-style X programs (c_tests/glx/) built against the
//! *system's* headers and libraries (`cc prog.c -lX11 -lGL -lm`, no softgl headers) and run
//! with softgl's library directory first on LD_LIBRARY_PATH. Each draws c_tests/glx/scene.h
//! into a window, swaps (or glFlush-es a single-buffered one), reads the window back with
//! XGetImage and writes a PPM; the window must hold exactly what softgl renders headless
//! through OSMesa for the same drawing code, and not be blank.
//!
//! The system's freeglut (which reaches OpenGL through GLX) runs a program the same way with
//! only softgl's libGL.so.1 put first.
//!
//! Frames reach the window through MIT-SHM when the server is local and offers it, else with
//! XPutImage: both must show the same picture, SOFTGL_DEBUG says which was used, and a
//! program's System V segments are marked for removal while in use and gone once its
//! context is (c_tests/glx/glx_resize.c reports them from /proc/sysvipc/shm).
//!
//! Also: GLX with no X server fails cleanly and glXGetProcAddressARB answers; a GLUT window's
//! context is what OSMesaGetCurrentContext and glXGetCurrentContext return.
//!
//! Needs gcc, libx11-dev, libxext6, Mesa's GL/OSMesa/GLUT development files, xvfb + xauth
//! and unshare (util-linux; the no-attach test needs root or CAP_SYS_ADMIN)
//! (scripts/install-deps.sh installs them all); a missing one fails with how to install it.

#[path = "common/c_harness.rs"]
mod c_harness;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::{Mutex, OnceLock};

use c_harness::{compare, harness, read_ppm, Rgb};

const INSTALL: &str = "run scripts/install-deps.sh (apt-get install gcc libx11-dev libxext6 libosmesa6-dev freeglut3-dev xvfb xauth util-linux)";

fn glx_sources() -> PathBuf {
    harness().repo.join("c_tests/glx")
}

fn lib_dir() -> &'static Path {
    harness()
        .softgl_lib_dir
        .as_deref()
        .expect("the softgl library directory")
}

/// Builds c_tests/glx/`name`.c against the system's headers with `libs`, once per test
/// binary (tests run in parallel: two compiles into one path would clobber each other).
fn build(name: &str, libs: &[&str]) -> PathBuf {
    static BUILT: Mutex<Vec<String>> = Mutex::new(Vec::new());
    let mut built = BUILT.lock().unwrap_or_else(|e| e.into_inner());
    let exe = harness().scratch.join(format!("glx-{name}"));
    if !built.iter().any(|b| b == name) {
        compile(name, libs, &exe);
        built.push(name.to_string());
    }
    exe
}

fn compile(name: &str, libs: &[&str], exe: &Path) {
    let src = glx_sources().join(format!("{name}.c"));
    let out = Command::new("cc")
        .args(["-O1", "-Wall", "-I"])
        .arg(glx_sources())
        .arg(&src)
        .arg("-o")
        .arg(exe)
        .args(libs)
        .output()
        .unwrap_or_else(|e| panic!("cannot run cc: {e}; {INSTALL}"));
    assert!(
        out.status.success(),
        "compiling {} failed (missing X11/GL development files? {INSTALL}):\n{}",
        src.display(),
        String::from_utf8_lossy(&out.stderr)
    );
}

fn text(out: &Output) -> String {
    format!(
        "status {}\nstdout:\n{}\nstderr:\n{}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    )
}

/// Runs `exe args` with softgl first on LD_LIBRARY_PATH (and nothing else of the caller's
/// library path), killed after a minute.
fn softgl_command(exe: &Path, args: &[&Path]) -> Command {
    let mut cmd = Command::new("timeout");
    cmd.arg("60").arg(exe).args(args);
    cmd.env("LD_LIBRARY_PATH", lib_dir())
        .env_remove("LD_PRELOAD");
    cmd
}

/// Runs `exe args` on a fresh Xvfb (xvfb-run -a; one at a time: two `-a` searches can pick the
/// same display). Only the program gets softgl's libraries: Xvfb keeps the system's.
fn under_xvfb(exe: &Path, args: &[&Path]) -> Output {
    under_xvfb_with(exe, args, lib_dir())
}

/// [`under_xvfb`] with `libs` as the program's LD_LIBRARY_PATH.
fn under_xvfb_with(exe: &Path, args: &[&Path], libs: &Path) -> Output {
    static ONE_AT_A_TIME: Mutex<()> = Mutex::new(());
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let which = Command::new("sh")
        .args(["-c", "command -v xvfb-run && command -v xauth"])
        .output();
    assert!(
        which.is_ok_and(|o| o.status.success()),
        "xvfb-run or xauth is missing: {INSTALL}"
    );
    let mut cmd = Command::new("timeout");
    cmd.args(["120", "xvfb-run", "-a", "-s", "-screen 0 640x480x24", "env"])
        .arg(format!("LD_LIBRARY_PATH={}", libs.display()))
        .arg(exe)
        .args(args)
        .env_remove("LD_PRELOAD");
    cmd.output().expect("running xvfb-run")
}

/// An Xvfb of the test's own, started as `prefix Xvfb -displayfd 1 args` (the server picks a
/// free display and says which), stopped when dropped.
struct OwnXvfb {
    server: std::process::Child,
    display: String,
}

impl OwnXvfb {
    fn start(prefix: &[&str], args: &[&str]) -> OwnXvfb {
        use std::io::BufRead;
        let (program, before) = match prefix.split_first() {
            Some((p, rest)) => (*p, rest.to_vec()),
            None => ("Xvfb", vec![]),
        };
        let mut cmd = Command::new(program);
        cmd.args(before);
        if !prefix.is_empty() {
            cmd.arg("Xvfb");
        }
        let mut server = cmd
            .args([
                "-displayfd",
                "1",
                "-nolisten",
                "tcp",
                "-screen",
                "0",
                "640x480x24",
            ])
            .args(args)
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap_or_else(|e| panic!("cannot start Xvfb: {e}; {INSTALL}"));
        let mut line = String::new();
        let stdout = server.stdout.take().expect("Xvfb's stdout");
        let _ = std::io::BufReader::new(stdout).read_line(&mut line);
        let number = line.trim().to_string();
        if number.is_empty() {
            let _ = server.kill();
            panic!("Xvfb ({prefix:?}, {args:?}) did not start (unshare --ipc needs root, CAP_SYS_ADMIN or user namespaces): {INSTALL}");
        }
        OwnXvfb {
            server,
            display: format!(":{number}"),
        }
    }

    /// Runs `exe args` on this server with softgl's libraries, SOFTGL_DEBUG on and `env`.
    fn run(&self, exe: &Path, args: &[&Path], env: &[(&str, &str)]) -> Output {
        let mut cmd = softgl_command(exe, args);
        cmd.env("DISPLAY", &self.display)
            .env("SOFTGL_DEBUG", "1")
            .env_remove("SOFTGL_NO_SHM")
            .env_remove("XAUTHORITY")
            .envs(env.iter().copied());
        cmd.output().expect("running a program on Xvfb")
    }
}

impl Drop for OwnXvfb {
    fn drop(&mut self) {
        let _ = self.server.kill();
        let _ = self.server.wait();
    }
}

/// softgl's headless (OSMesa) picture of scene.h, made once.
fn headless_scene() -> &'static Rgb {
    static SCENE: OnceLock<Rgb> = OnceLock::new();
    SCENE.get_or_init(|| {
        let exe = build("scene_osmesa", &["-lOSMesa", "-lm"]);
        let ppm = harness().scratch.join("glx-scene-osmesa.ppm");
        let out = softgl_command(&exe, &[&ppm]).output().unwrap();
        assert!(out.status.success(), "scene_osmesa: {}", text(&out));
        read_ppm(&ppm).unwrap()
    })
}

/// Not blank: many colours, and at least a tenth of the picture is not the clear colour
/// (the scene covers about a fifth).
fn assert_not_blank(img: &Rgb) {
    let background = img.pixel(0, 0);
    let pixels: Vec<&[u8]> = img.data.chunks(3).collect();
    let drawn = pixels.iter().filter(|p| **p != background).count();
    let colours: std::collections::HashSet<&[u8]> = pixels.iter().copied().collect();
    assert!(
        drawn * 10 > pixels.len() && colours.len() > 200,
        "the picture looks blank: {drawn} of {} pixels drawn, {} colours",
        pixels.len(),
        colours.len()
    );
}

/// The window read back equals the headless render exactly.
fn assert_window_matches(name: &str, ppm: &Path) {
    let got = read_ppm(ppm).unwrap_or_else(|e| panic!("{name}: {e}"));
    let want = headless_scene();
    assert_not_blank(want);
    let m = compare(&got, want, 0);
    assert!(
        m.max == 0,
        "{name}: the window differs from softgl's headless render: max {} levels, {:.2} % of pixels off by more than 1 ({})",
        m.max,
        100.0 * m.over1,
        ppm.display()
    );
}

fn window_program(mode: Option<&str>) {
    let exe = build("glx_window", &["-lX11", "-lGL", "-lm"]);
    let tag = mode.unwrap_or("double");
    let ppm = harness().scratch.join(format!("glx-window-{tag}.ppm"));
    let mode_arg = mode.map(PathBuf::from);
    let mut args: Vec<&Path> = vec![&ppm];
    args.extend(mode_arg.as_deref());
    let out = under_xvfb(&exe, &args);
    assert!(out.status.success(), "glx_window {tag}: {}", text(&out));
    assert!(
        String::from_utf8_lossy(&out.stdout).contains("softgl"),
        "glx_window {tag} did not draw with softgl's libGL: {}",
        text(&out)
    );
    assert_window_matches(&format!("glx_window {tag}"), &ppm);
}

#[test]
fn a_double_buffered_glx_window_shows_softgls_picture_at_swap() {
    window_program(None);
}

#[test]
fn a_single_buffered_glx_window_shows_softgls_picture_at_glflush() {
    window_program(Some("single"));
}

const SHM_LINE: &str = "softgl: GLX: presenting with MIT-SHM";
const PUT_IMAGE_LINE: &str = "softgl: GLX: presenting with XPutImage: ";

/// Runs glx_window (`mode`: None double-buffered, "single") on `server` with `env`, checks
/// the picture and that stderr says `line` (and no other method), and returns stderr.
fn presented(server: &OwnXvfb, mode: Option<&str>, env: &[(&str, &str)], line: &str) -> String {
    let exe = build("glx_window", &["-lX11", "-lGL", "-lm"]);
    let tag = format!("{}-{}", mode.unwrap_or("double"), env.len());
    let ppm = harness().scratch.join(format!("glx-present-{tag}.ppm"));
    let mode_arg = mode.map(PathBuf::from);
    let mut args: Vec<&Path> = vec![&ppm];
    args.extend(mode_arg.as_deref());
    let out = server.run(&exe, &args, env);
    assert!(out.status.success(), "glx_window {tag}: {}", text(&out));
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    let other = if line == SHM_LINE {
        PUT_IMAGE_LINE
    } else {
        SHM_LINE
    };
    assert!(
        stderr.contains(line) && !stderr.contains(other),
        "glx_window {tag} should say {line:?} only: {}",
        text(&out)
    );
    assert_window_matches(&format!("glx_window {tag}"), &ppm);
    stderr
}

#[test]
fn frames_go_through_mit_shm_on_a_local_server_and_with_xputimage_under_softgl_no_shm() {
    let server = OwnXvfb::start(&[], &[]);
    presented(&server, None, &[], SHM_LINE);
    presented(&server, Some("single"), &[], SHM_LINE);
    let stderr = presented(&server, None, &[("SOFTGL_NO_SHM", "1")], PUT_IMAGE_LINE);
    assert!(stderr.contains("SOFTGL_NO_SHM is set"), "{stderr}");
}

/// glx_resize's report: (segments after the swaps, of them marked for removal, segments
/// after glXDestroyContext, errors the program's own handler saw).
fn resize_program(server: &OwnXvfb, tag: &str) -> (String, [i64; 4]) {
    let exe = build("glx_resize", &["-lX11", "-lGL", "-lm"]);
    let ppm = harness().scratch.join(format!("glx-resize-{tag}.ppm"));
    let out = server.run(&exe, &[&ppm], &[]);
    assert!(out.status.success(), "glx_resize {tag}: {}", text(&out));
    let stdout = String::from_utf8_lossy(&out.stdout);
    let numbers: Vec<i64> = stdout
        .lines()
        .flat_map(|l| l.split(|c: char| !c.is_ascii_digit()))
        .filter_map(|w| w.parse().ok())
        .collect();
    assert!(
        stdout.starts_with("softgl") && numbers.len() == 4,
        "glx_resize {tag}: {}",
        text(&out)
    );
    assert_window_matches(&format!("glx_resize {tag}"), &ppm);
    let report = [numbers[0], numbers[1], numbers[2], numbers[3]];
    (String::from_utf8_lossy(&out.stderr).into_owned(), report)
}

#[test]
fn a_window_resized_between_swaps_matches_and_its_segment_is_marked_and_freed() {
    let server = OwnXvfb::start(&[], &[]);
    let (stderr, report) = resize_program(&server, "shm");
    assert!(stderr.contains(SHM_LINE), "{stderr}");
    // One segment (the first one was freed when the window grew), already IPC_RMID'd, gone
    // after glXDestroyContext; the program's handler saw only its own error.
    assert_eq!(report, [1, 1, 0, 1], "{stderr}");
}

#[test]
fn a_server_without_mit_shm_falls_back_to_xputimage() {
    let server = OwnXvfb::start(&[], &["-extension", "MIT-SHM"]);
    let (stderr, report) = resize_program(&server, "no-extension");
    assert!(
        stderr.contains(&format!(
            "{PUT_IMAGE_LINE}the X server does not offer MIT-SHM"
        )) && !stderr.contains(SHM_LINE),
        "{stderr}"
    );
    assert_eq!(report, [0, 0, 0, 1], "{stderr}");
}

/// A server in another System V IPC namespace (unshare --ipc) cannot attach softgl's
/// segment, as a remote one cannot: the attach's X error is trapped (the program's handler
/// does not see it and is put back) and frames go with XPutImage.
#[test]
fn a_server_that_cannot_attach_the_segment_falls_back_without_an_x_error() {
    // A new IPC namespace needs CAP_SYS_ADMIN; without it (not root), inside a new user
    // namespace, which Debian lets any user make (GLX_TEST_USERNS=1 tries that form as root).
    let plain = std::env::var_os("GLX_TEST_USERNS").is_none()
        && Command::new("unshare")
            .args(["--ipc", "true"])
            .status()
            .is_ok_and(|s| s.success());
    let prefix: &[&str] = if plain {
        &["unshare", "--ipc"]
    } else {
        &["unshare", "--user", "--map-root-user", "--ipc"]
    };
    let server = OwnXvfb::start(prefix, &[]);
    let (stderr, report) = resize_program(&server, "remote");
    assert!(
        stderr.contains(&format!(
            "{PUT_IMAGE_LINE}the X server could not attach the shared segment"
        )) && !stderr.contains(SHM_LINE),
        "{stderr}"
    );
    assert_eq!(report, [0, 0, 0, 1], "{stderr}");
}

#[test]
fn the_fbconfig_path_draws_the_same_picture() {
    let exe = build("glx_fbconfig", &["-lX11", "-lGL", "-lm"]);
    let ppm = harness().scratch.join("glx-fbconfig.ppm");
    let out = under_xvfb(&exe, &[&ppm]);
    assert!(out.status.success(), "glx_fbconfig: {}", text(&out));
    assert_window_matches("glx_fbconfig", &ppm);
}

#[test]
fn glx_without_an_x_server_fails_cleanly_and_proc_addresses_resolve() {
    let exe = build("glx_no_display", &["-lX11", "-lGL", "-ldl"]);
    let out = softgl_command(&exe, &[])
        .env_remove("DISPLAY")
        .output()
        .unwrap();
    assert!(out.status.success(), "glx_no_display: {}", text(&out));
    assert_eq!(String::from_utf8_lossy(&out.stdout).trim(), "ok");
}

#[test]
fn a_glut_windows_context_is_the_current_osmesa_and_glx_context() {
    let exe = build("glut_current", &["-lglut", "-lOSMesa", "-lGL"]);
    let out = softgl_command(&exe, &[])
        .env_remove("DISPLAY")
        .output()
        .unwrap();
    assert!(out.status.success(), "glut_current: {}", text(&out));
    assert_eq!(String::from_utf8_lossy(&out.stdout).trim(), "ok");
}

/// A directory holding only softgl's libGL.so.1, so that the system's freeglut (softgl's
/// library directory also offers libglut.so.3.12, its own headless GLUT) loads and reaches
/// OpenGL through softgl's GLX.
fn gl_only_dir() -> PathBuf {
    let dir = harness().scratch.join("gl-only");
    std::fs::create_dir_all(&dir).unwrap();
    let link = dir.join("libGL.so.1");
    let _ = std::fs::remove_file(&link);
    let target = std::fs::canonicalize(lib_dir().join("libGL.so.1")).unwrap();
    std::os::unix::fs::symlink(target, &link).unwrap();
    dir
}

#[test]
fn the_systems_freeglut_runs_on_softgls_glx() {
    assert!(
        Path::new("/usr/include/GL/glut.h").exists(),
        "the system's freeglut headers are missing: {INSTALL}"
    );
    let exe = build("glut_system", &["-lglut", "-lX11", "-lGL", "-lm"]);
    let ppm = harness().scratch.join("glx-glut-system.ppm");
    let out = under_xvfb_with(&exe, &[&ppm], &gl_only_dir());
    assert!(out.status.success(), "glut_system: {}", text(&out));
    assert!(
        String::from_utf8_lossy(&out.stdout).contains("softgl"),
        "glut_system did not draw with softgl's libGL: {}",
        text(&out)
    );
    assert_window_matches("glut_system (system freeglut)", &ppm);
}

/// PyOpenGL through GLUT (its default platform, GLX): PyOpenGL checks for a current context
/// with glXGetCurrentContext before its calls, so softgl's headless GLUT window must answer
/// it. The same script run on Mesa (llvmpipe, the system's freeglut, under Xvfb) is the
/// reference.
#[test]
fn a_pyopengl_glut_program_runs_on_softgl_and_matches_mesa() {
    let python = Path::new("/usr/bin/python3");
    let has_pyopengl = Command::new(python)
        .args(["-c", "import OpenGL.GLUT"])
        .output()
        .is_ok_and(|o| o.status.success());
    assert!(
        has_pyopengl,
        "Debian's python3 with PyOpenGL is missing: run scripts/install-deps.sh (apt-get install python3-opengl)"
    );
    let script = harness()
        .repo
        .join("tests/programs/pyopengl_glut_sphere.py");
    let soft = harness().scratch.join("pyopengl-softgl.ppm");
    let out = softgl_command(python, &[&script, &soft]).output().unwrap();
    assert!(out.status.success(), "PyOpenGL on softgl: {}", text(&out));
    let mesa = harness().scratch.join("pyopengl-mesa.ppm");
    let out = under_xvfb_with(python, &[&script, &mesa], Path::new(""));
    assert!(out.status.success(), "PyOpenGL on Mesa: {}", text(&out));
    let (got, want) = (read_ppm(&soft).unwrap(), read_ppm(&mesa).unwrap());
    assert_not_blank(&got);
    let m = compare(&got, &want, 2);
    println!(
        "PyOpenGL GLUT sphere against Mesa: max {}, mean {:.3}, {:.2}% off by more than 1",
        m.max,
        m.mean,
        m.over1 * 100.0
    );
    assert!(
        m.max <= 2 && m.over1 < 0.005,
        "softgl's picture differs from Mesa's: max {}, {:.2}% off by more than 1",
        m.max,
        m.over1 * 100.0
    );
}
