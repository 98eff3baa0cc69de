//! `softgl run`: build a C/C++ program against softgl, run it headless, collect its frames.

use std::path::{Path, PathBuf};
use std::process::{Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

use super::warden::Warden;
use super::{build, contact_sheet, picture_format};
use crate::explain::{Target, EXPLAIN_OUT_VAR, EXPLAIN_VAR};
use crate::ffi::process;
use crate::glut::script;
use crate::glut::settings::{self as vars, several_frames};
use crate::output::frame_path;

/// What to build and how to run it.
#[derive(Clone, Debug, Default)]
pub struct Options {
    pub sources: Vec<PathBuf>,
    /// The picture (or frame pattern, with %d); default `<first source's name>.png`.
    pub out: Option<PathBuf>,
    pub size: Option<(i32, i32)>,
    pub frames: Option<usize>,
    pub keys: Option<String>,
    pub contact_sheet: Option<PathBuf>,
    pub columns: Option<usize>,
    /// Extra compiler arguments (`--cflag`).
    pub compiler_args: Vec<String>,
    /// Arguments for the program (after `--`).
    pub program_args: Vec<String>,
    pub timeout: Option<Duration>,
    /// `--explain X,Y`: explain that pixel of the last frame (printed on stdout).
    pub explain: Option<Target>,
    /// How long each frame of an animated GIF or APNG is shown (0: the default, 100 ms).
    pub gif_delay_ms: u32,
    /// Where the compiler's and the program's output go (appended); None: this process's
    /// stdout and stderr (and the program reads this process's stdin).
    pub log: Option<PathBuf>,
    /// The program's working directory (default: this process's).
    pub workdir: Option<PathBuf>,
}

/// What a successful run wrote.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Written {
    /// The files, in frame order (one animated GIF or APNG holds every frame).
    pub files: Vec<PathBuf>,
    pub frames: usize,
}

impl Written {
    /// "wrote FILE", "wrote N frames: FIRST … LAST", "wrote N frames as FILE".
    pub fn summary(&self) -> String {
        match self.files.as_slice() {
            [one] if self.frames > 1 => {
                format!("wrote {} frames as {}", self.frames, one.display())
            }
            [one] => format!("wrote {}", one.display()),
            [first, .., last] => format!(
                "wrote {} frames: {} … {}",
                self.files.len(),
                first.display(),
                last.display()
            ),
            [] => "wrote nothing".into(),
        }
    }
}

pub const DEFAULT_TIMEOUT: Duration = Duration::from_secs(300);

/// How a run can fail; each has its exit status for the `softgl` command.
#[derive(Debug)]
pub enum Failure {
    /// Bad arguments or an unusable environment (status 2).
    Setup(String),
    /// The compiler failed; it has printed why (status 1).
    Compile {
        compiler: String,
        status: ExitStatus,
        /// One line per GL/GLU/GLUT/GLX function softgl lacks that the messages name.
        hints: Vec<String>,
    },
    /// The program was killed by a signal (status 3).
    Crashed { signal: i32, frames: Vec<PathBuf> },
    /// The program exited with a non-zero status (status 3).
    Exited { code: i32, frames: Vec<PathBuf> },
    /// The program ran longer than the timeout and was killed (status 3).
    TimedOut {
        after: Duration,
        frames: Vec<PathBuf>,
    },
    /// The program ended normally without writing a picture (status 4).
    NoFrame { out: String },
    /// `softgl run` itself got SIGTERM or SIGINT: the program was killed (status 128+signal,
    /// as a shell reports a process that signal ended).
    Stopped { signal: i32 },
}

impl Failure {
    pub fn exit_code(&self) -> i32 {
        match self {
            Failure::Compile { .. } => 1,
            Failure::Setup(_) => 2,
            Failure::Crashed { .. } | Failure::Exited { .. } | Failure::TimedOut { .. } => 3,
            Failure::NoFrame { .. } => 4,
            Failure::Stopped { signal } => 128 + signal,
        }
    }
}

impl std::fmt::Display for Failure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let written = |frames: &[PathBuf]| match frames.len() {
            0 => "no frame was written".to_string(),
            n => format!("{n} frame(s) were written before"),
        };
        match self {
            Failure::Setup(m) => write!(f, "{m}"),
            Failure::Compile {
                compiler,
                status,
                hints,
            } => {
                write!(
                    f,
                    "compiling failed ({compiler} exited with {})",
                    describe_status(*status)
                )?;
                for hint in hints {
                    write!(f, "\nsoftgl: {hint}")?;
                }
                Ok(())
            }
            Failure::Crashed { signal, frames } => write!(
                f,
                "the program crashed: it was killed by signal {signal} ({}); {}",
                signal_name(*signal),
                written(frames)
            ),
            Failure::Exited { code, frames } => {
                write!(
                    f,
                    "the program exited with status {code}; {}",
                    written(frames)
                )
            }
            Failure::TimedOut { after, frames } => write!(
                f,
                "the program was still running after {} s and was stopped; {}",
                after.as_secs(),
                written(frames)
            ),
            Failure::Stopped { signal } => write!(
                f,
                "stopped by {}: the program and everything it started were killed",
                signal_name(*signal)
            ),
            Failure::NoFrame { out } => write!(
                f,
                "the program ran to the end but wrote no picture ({out}). A GLUT program writes \
                 one per frame (single-buffered: when display returns; double-buffered: at \
                 glutSwapBuffers); an OSMesa program writes one at each glFinish. A program \
                 that saves its own image files (softglWritePNG, fopen…) keeps them where it \
                 writes them."
            ),
        }
    }
}

fn describe_status(status: ExitStatus) -> String {
    use std::os::unix::process::ExitStatusExt;
    match (status.code(), status.signal()) {
        (Some(c), _) => format!("status {c}"),
        (None, Some(s)) => format!("signal {s} ({})", signal_name(s)),
        _ => "an unknown status".into(),
    }
}

/// The usual name of a Unix signal.
pub fn signal_name(signal: i32) -> &'static str {
    match signal {
        libc::SIGSEGV => "SIGSEGV, segmentation fault: a bad pointer or array index",
        libc::SIGABRT => "SIGABRT, abort: assert() or abort(), or a corrupted heap",
        libc::SIGFPE => "SIGFPE, arithmetic error: integer division by zero",
        libc::SIGBUS => "SIGBUS, bus error",
        libc::SIGILL => "SIGILL, illegal instruction",
        libc::SIGKILL => "SIGKILL",
        libc::SIGTERM => "SIGTERM",
        libc::SIGINT => "SIGINT",
        libc::SIGPIPE => "SIGPIPE",
        _ => "a signal",
    }
}

/// The frame pattern for `out`: `out` itself for one frame or a `%d` pattern, else
/// `name-%03d.ext` for several.
pub fn frame_pattern(out: &Path, several: bool) -> String {
    let s = out.to_string_lossy().into_owned();
    if !several || s.contains('%') {
        return s;
    }
    match (out.file_stem(), out.extension()) {
        (Some(stem), Some(ext)) => out
            .with_file_name(format!(
                "{}-%03d.{}",
                stem.to_string_lossy(),
                ext.to_string_lossy()
            ))
            .to_string_lossy()
            .into_owned(),
        _ => format!("{s}-%03d.png"),
    }
}

/// The frame files of `pattern` that exist, in order (frame 0, 1, … without gaps).
pub fn existing_frames(pattern: &str) -> Vec<PathBuf> {
    let mut found = Vec::new();
    for i in 0.. {
        let p = PathBuf::from(frame_path(pattern, i));
        if !p.exists() || found.contains(&p) {
            break;
        }
        found.push(p);
    }
    found
}

/// A scratch directory for one build, removed when dropped. Its name is random and it is
/// made with create_dir (never create_dir_all), mode 0700, so it is never one that existed
/// before — a directory planted under a guessed name is not used (mkdtemp's rules). Its
/// warden removes it (and kills the program's group) if softgl run is SIGKILLed.
struct Scratch {
    dir: PathBuf,
    warden: Option<Warden>,
}

/// Names tried before giving up (each collision is 1 in 2^64).
const SCRATCH_ATTEMPTS: usize = 16;

/// 64 unpredictable bits: the kernel's random source, else the clock and the
/// standard library's per-process random hash keys.
fn random_name_bits() -> u64 {
    use std::hash::{BuildHasher, Hasher};
    use std::io::Read;
    let mut bytes = [0u8; 8];
    if std::fs::File::open("/dev/urandom")
        .and_then(|mut f| f.read_exact(&mut bytes))
        .is_ok()
    {
        return u64::from_ne_bytes(bytes);
    }
    let mut h = std::collections::hash_map::RandomState::new().build_hasher();
    h.write_u128(
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_nanos()),
    );
    h.finish()
}

impl Scratch {
    fn new() -> Result<Scratch, String> {
        let mut s = Scratch::new_in(&std::env::temp_dir())?;
        s.warden = Warden::start(&s.dir);
        Ok(s)
    }

    fn new_in(parent: &Path) -> Result<Scratch, String> {
        use std::os::unix::fs::DirBuilderExt;
        let mut last_error = None;
        for _ in 0..SCRATCH_ATTEMPTS {
            let dir = parent.join(format!("softgl-run-{:016x}", random_name_bits()));
            match std::fs::DirBuilder::new().mode(0o700).create(&dir) {
                Ok(()) => return Ok(Scratch { dir, warden: None }),
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => last_error = Some(e),
                Err(e) => return Err(format!("cannot create {}: {e}", dir.display())),
            }
        }
        Err(format!(
            "cannot create a scratch directory in {}: {}",
            parent.display(),
            last_error.map_or_else(String::new, |e| e.to_string())
        ))
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
        // Then the warden goes (its own Drop), with nothing left to do.
        self.warden.take();
    }
}

fn absolute(p: &Path) -> PathBuf {
    if p.is_absolute() {
        p.to_path_buf()
    } else {
        std::env::current_dir()
            .map(|d| d.join(p))
            .unwrap_or_else(|_| p.to_path_buf())
    }
}

/// The default picture: `<first source's name>.png`.
pub fn default_out(first: &Path) -> PathBuf {
    PathBuf::from(format!(
        "{}.png",
        first.file_stem().unwrap_or_default().to_string_lossy()
    ))
}

/// Where the compiler's and the program's messages go.
fn open_log(log: &Option<PathBuf>) -> Result<Option<std::fs::File>, Failure> {
    let Some(path) = log else {
        return Ok(None);
    };
    std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(path)
        .map(Some)
        .map_err(|e| Failure::Setup(format!("cannot open the log {}: {e}", path.display())))
}

/// Builds and runs the program; the pictures it wrote on success.
pub fn run(opts: &Options) -> Result<Written, Failure> {
    let first = opts
        .sources
        .first()
        .ok_or_else(|| Failure::Setup("no source file given".into()))?;
    for s in &opts.sources {
        if !s.is_file() {
            return Err(Failure::Setup(format!("{} is not a file", s.display())));
        }
    }
    let events = match &opts.keys {
        Some(k) => script::parse(k).map_err(|e| Failure::Setup(format!("--keys: {e}")))?,
        None => Vec::new(),
    };
    let several = several_frames(opts.frames, &events);
    let out = absolute(&opts.out.clone().unwrap_or_else(|| default_out(first)));
    // Refuse a format softgl cannot write before anything is built.
    let format = picture_format::format_of(&out).map_err(Failure::Setup)?;
    for path in [&opts.contact_sheet].into_iter().flatten() {
        picture_format::format_of(path).map_err(Failure::Setup)?;
    }

    // A SIGTERM/SIGINT from here on is noted, not fatal: the wait below kills the program's
    // group, and returning drops (removes) the scratch directory.
    process::catch_stop_signals();
    let mut scratch = Scratch::new().map_err(Failure::Setup)?;
    let mut log = open_log(&opts.log)?;
    let exe = scratch.dir.join(first.file_stem().unwrap_or_default());
    let mut stderr = std::io::stderr();
    let sink: &mut dyn std::io::Write = match log.as_mut() {
        Some(f) => f,
        None => &mut stderr,
    };
    build::build(&opts.sources, &opts.compiler_args, &scratch.dir, &exe, sink).map_err(
        |e| match e {
            build::BuildError::NoCompiler(m) => Failure::Setup(m),
            build::BuildError::Failed {
                compiler,
                status,
                hints,
            } => Failure::Compile {
                compiler,
                status,
                hints,
            },
        },
    )?;

    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir).map_err(|e| {
            Failure::Setup(format!(
                "cannot create the output directory {}: {e}",
                dir.display()
            ))
        })?;
    }
    // The program writes PNG frames: where asked, or into the scratch directory when they
    // are to be converted (another format, or one animated GIF).
    let pattern = frame_pattern(&out, several);
    // One animated file: a .gif of several frames, or any .apng (no %d pattern given).
    let apng = picture_format::is_apng(&out);
    let animated = (apng || format == image::ImageFormat::Gif && several)
        && !out.to_string_lossy().contains('%');
    let png_pattern = if format == image::ImageFormat::Png && !animated {
        pattern.clone()
    } else {
        scratch
            .dir
            .join("frame-%03d.png")
            .to_string_lossy()
            .into_owned()
    };
    let final_pattern = if animated {
        out.to_string_lossy().into_owned()
    } else {
        frame_pattern(&out, several)
    };
    for stale in existing_frames(&pattern) {
        let _ = std::fs::remove_file(stale);
    }
    let mut cmd = Command::new(&exe);
    cmd.args(&opts.program_args)
        .env(vars::OUT_VAR, &png_pattern)
        .env(vars::PNG_VAR, &png_pattern);
    if let Some(dir) = &opts.workdir {
        cmd.current_dir(dir);
    }
    match &log {
        Some(f) => {
            let clone = |f: &std::fs::File| f.try_clone().map(Stdio::from);
            let (o, e) = (clone(f), clone(f));
            if let (Ok(o), Ok(e)) = (o, e) {
                cmd.stdout(o).stderr(e);
            }
            cmd.stdin(Stdio::null());
        }
        None => {
            cmd.stdin(Stdio::inherit());
        }
    }
    let explanation = scratch.dir.join("explain.txt");
    for (var, value) in [
        (EXPLAIN_VAR, opts.explain.map(|t| t.spec())),
        (
            EXPLAIN_OUT_VAR,
            opts.explain
                .map(|_| explanation.to_string_lossy().into_owned()),
        ),
        (vars::FRAMES_VAR, opts.frames.map(|n| n.to_string())),
        (vars::KEYS_VAR, opts.keys.clone()),
        (vars::SIZE_VAR, opts.size.map(|(w, h)| format!("{w}x{h}"))),
        (vars::PROGRESS_VAR, several.then(|| "1".to_string())),
    ] {
        match value {
            Some(v) => cmd.env(var, v),
            None => cmd.env_remove(var),
        };
    }
    let timeout = opts.timeout.unwrap_or(DEFAULT_TIMEOUT);
    // Its own process group, so a timeout or a stop kills whatever it forked too; and
    // killed with softgl run even when that is SIGKILLed.
    {
        use std::os::unix::process::CommandExt;
        cmd.process_group(0);
        process::die_with_parent(&mut cmd);
    }
    let status = wait_with_timeout(&mut cmd, timeout, |group| {
        if let Some(w) = scratch.warden.as_mut() {
            w.watch_group(group);
        }
    })?;
    if opts.explain.is_some() {
        // The program replaced the file at every frame: it holds the last frame's explanation.
        match std::fs::read_to_string(&explanation) {
            Ok(text) => {
                use std::io::Write;
                print!("{text}");
                let _ = std::io::stdout().flush();
            }
            Err(_) => eprintln!("softgl: --explain: no frame was written, nothing to explain"),
        }
    }
    let pngs = existing_frames(&png_pattern);
    use std::os::unix::process::ExitStatusExt;
    match status {
        None => {
            return Err(Failure::TimedOut {
                after: timeout,
                frames: pngs,
            })
        }
        Some(s) if s.signal().is_some() => {
            return Err(Failure::Crashed {
                signal: s.signal().unwrap_or(0),
                frames: pngs,
            })
        }
        Some(s) if !s.success() => {
            return Err(Failure::Exited {
                code: s.code().unwrap_or(-1),
                frames: pngs,
            })
        }
        Some(_) => {}
    }
    if pngs.is_empty() {
        return Err(Failure::NoFrame { out: pattern });
    }
    for png in &pngs {
        picture_format::check_written(png).map_err(Failure::Setup)?;
    }
    let files = if animated {
        let delay_ms = match opts.gif_delay_ms {
            0 => 100,
            ms => ms,
        };
        if apng {
            picture_format::write_apng(&pngs, &out, delay_ms)
        } else {
            picture_format::write_animated_gif(&pngs, &out, delay_ms)
        }
        .map_err(Failure::Setup)?;
        vec![out.clone()]
    } else if format == image::ImageFormat::Png {
        pngs.clone()
    } else {
        let mut files = Vec::with_capacity(pngs.len());
        for (i, png) in pngs.iter().enumerate() {
            let file = PathBuf::from(frame_path(&final_pattern, i));
            picture_format::convert(png, &file).map_err(Failure::Setup)?;
            files.push(file);
        }
        files
    };
    for f in &files {
        picture_format::check_written(f).map_err(Failure::Setup)?;
    }
    if let Some(sheet) = &opts.contact_sheet {
        let layout = contact_sheet::Layout {
            columns: opts.columns,
            labels: true,
        };
        // Labelled with the frame numbers (those of the file names), drawn from the PNGs.
        let labels: Vec<String> = (0..pngs.len()).map(|i| format!("frame {i}")).collect();
        contact_sheet::write_labelled(&pngs, &labels, sheet, &layout).map_err(Failure::Setup)?;
    }
    Ok(Written {
        files,
        frames: pngs.len(),
    })
}

/// Runs `cmd` (the leader of its own process group) to the end, or kills its group after
/// `timeout` (None then) or when this process is told to stop (`Failure::Stopped`). The
/// group is killed when the program ends too, so nothing it forked outlives the run.
/// `started` is told the group as soon as the program runs.
fn wait_with_timeout(
    cmd: &mut Command,
    timeout: Duration,
    started: impl FnOnce(u32),
) -> Result<Option<ExitStatus>, Failure> {
    if let Some(signal) = process::stop_signal() {
        return Err(Failure::Stopped { signal });
    }
    let mut child = cmd
        .spawn()
        .map_err(|e| Failure::Setup(format!("cannot start the program: {e}")))?;
    let group = child.id();
    started(group);
    let end = |child: &mut std::process::Child| {
        process::kill_group(group, libc::SIGKILL);
        let _ = child.wait();
    };
    let start = Instant::now();
    loop {
        match child.try_wait() {
            Ok(Some(status)) => {
                process::kill_group(group, libc::SIGKILL);
                return Ok(Some(status));
            }
            Ok(None) => {
                if let Some(signal) = process::stop_signal() {
                    end(&mut child);
                    return Err(Failure::Stopped { signal });
                }
                if start.elapsed() > timeout {
                    end(&mut child);
                    return Ok(None);
                }
                std::thread::sleep(Duration::from_millis(10));
            }
            Err(e) => {
                end(&mut child);
                return Err(Failure::Setup(format!("waiting for the program: {e}")));
            }
        }
    }
}

#[cfg(test)]
mod scratch_tests {
    use super::Scratch;
    use std::os::unix::fs::PermissionsExt;

    /// Every scratch directory is new, private and named unpredictably (not after the
    /// process id or a counter), and is removed when dropped.
    #[test]
    fn scratch_directories_are_fresh_private_and_unpredictable() {
        let parent =
            std::env::temp_dir().join(format!("softgl-scratch-test-{}", std::process::id()));
        std::fs::create_dir_all(&parent).unwrap();
        let a = Scratch::new_in(&parent).unwrap();
        let b = Scratch::new_in(&parent).unwrap();
        assert_ne!(a.dir, b.dir);
        for s in [&a, &b] {
            let name = s.dir.file_name().unwrap().to_string_lossy().into_owned();
            assert!(!name.contains(&std::process::id().to_string()), "{name}");
            assert_eq!(name.len(), "softgl-run-".len() + 16, "{name}");
            let mode = std::fs::metadata(&s.dir).unwrap().permissions().mode();
            assert_eq!(mode & 0o777, 0o700, "{name}: {mode:o}");
        }
        let kept = a.dir.clone();
        drop(a);
        assert!(!kept.exists());
        drop(b);
        std::fs::remove_dir(&parent).unwrap();
    }
}
