//! The warden of one `softgl run`: a small shell process that outlives a `softgl run` killed
//! by SIGKILL (which no handler sees) and then does the clean-up `softgl run` would have done:
//! kill the program's process group (with whatever the program forked) and remove the scratch
//! directory. It learns the group through a pipe and takes the pipe's end-of-file — which the
//! kernel delivers however `softgl run` dies — as its signal; a `done` line from a `softgl
//! run` that cleaned up itself sends it away with nothing to do.

use std::io::Write;
use std::path::Path;
use std::process::{Child, ChildStdin, Command, Stdio};

/// The warden's script: `$1` is the scratch directory. It ignores the signals a terminal or
/// a stop sends to everything (softgl run handles those and says `done`), so it is still
/// there when the pipe closes.
const SCRIPT: &str = r#"trap '' INT TERM HUP PIPE
group=
while IFS= read -r line; do
    case $line in
        done) exit 0 ;;
        *) group=$line ;;
    esac
done
if [ -n "$group" ]; then kill -s KILL -- "-$group" 2>/dev/null; fi
rm -rf -- "$1"
"#;

pub struct Warden {
    child: Child,
    pipe: Option<ChildStdin>,
}

impl Warden {
    /// Starts the warden of `scratch` (None when /bin/sh cannot start: the run then cleans
    /// up on the exits it sees, as it always does).
    pub fn start(scratch: &Path) -> Option<Warden> {
        use std::os::unix::process::CommandExt;
        let mut child = Command::new("/bin/sh")
            .arg("-c")
            .arg(SCRIPT)
            .arg("softgl-warden")
            .arg(scratch)
            .stdin(Stdio::piped())
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            // Its own group: a signal to softgl run's group does not reach it.
            .process_group(0)
            .spawn()
            .ok()?;
        let pipe = child.stdin.take();
        Some(Warden { child, pipe })
    }

    /// The program's process group, killed if softgl run dies without saying `done`.
    pub fn watch_group(&mut self, pgid: u32) {
        if let Some(p) = self.pipe.as_mut() {
            let _ = writeln!(p, "{pgid}").and_then(|_| p.flush());
        }
    }
}

impl Drop for Warden {
    /// softgl run cleaned up itself: the warden goes with nothing to do (and is reaped).
    fn drop(&mut self) {
        if let Some(mut p) = self.pipe.take() {
            let _ = writeln!(p, "done");
        }
        let _ = self.child.wait();
    }
}
