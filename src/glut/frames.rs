//! Frames: each finished picture of a window becomes a PNG (single-buffered windows when
//! their display callback returns, double-buffered ones at glutSwapBuffers), and the run
//! ends once the frames asked for are written.

use super::state::Glut;
use crate::output::{frame_path, write_png};

/// Writes window `id`'s picture as the next frame (if an output path is set) and counts it.
pub fn write_frame(g: &mut Glut, id: i32) {
    let number = g.frames;
    g.frames += 1;
    g.idle_iterations = 0;
    g.event_awaits_frame = false;
    // "frame i/N": N is the frames asked for, or one per scripted event after the first.
    let progress = g.settings.progress.then(|| {
        let total = g.settings.frames.unwrap_or(1 + g.settings.events.len());
        match number < total {
            true => format!("{}/{total}", number + 1),
            false => format!("{}", number + 1),
        }
    });
    let pattern = g.settings.out.clone();
    let Some(window) = g.window_mut(id) else {
        return;
    };
    let Some(pattern) = pattern else {
        window.ctx.explain_frame(number, None);
        return;
    };
    let path = frame_path(&pattern, number);
    match write_png(&mut window.ctx, &path) {
        Ok(()) => {
            if let Some(counter) = progress {
                eprintln!("softgl: frame {counter} -> {path}");
            }
        }
        Err(e) => eprintln!("softgl: GLUT: cannot write frame {number} to {path}: {e}"),
    }
    window.ctx.explain_frame(number, Some(&path));
}

/// Why a run ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum End {
    /// All the frames asked for were written.
    FramesWritten,
    /// Nothing could happen any more: no redisplay pending, no scripted events, no idle
    /// function, no timers.
    NothingLeft,
    /// Many iterations passed without a frame.
    NoProgress,
    /// Every window was destroyed.
    NoWindows,
    /// The program called glutLeaveMainLoop.
    Left,
}

/// Main-loop iterations without a new frame before a run is given up.
pub const MAX_ITERATIONS_WITHOUT_FRAME: usize = 100_000;

/// The message for an early end (None when the frames were written).
pub fn explain(g: &Glut, end: End) -> Option<String> {
    let done = g.frames;
    let summary = match g.settings.frames {
        Some(asked) => format!("{done} of the {asked} frame(s) asked for were drawn"),
        None => format!("{done} frame(s) drawn"),
    };
    match end {
        End::FramesWritten | End::Left => None,
        End::NothingLeft => Some(format!(
            "softgl: GLUT: nothing more can happen ({summary}): no redisplay is pending, the \
             scripted input is used up, and there is no idle function or timer. (A key \
             callback must call glutPostRedisplay for its change to be drawn.)"
        )),
        End::NoProgress => Some(format!(
            "softgl: GLUT: {MAX_ITERATIONS_WITHOUT_FRAME} main-loop iterations without a new \
             frame ({summary}); giving up. (Double-buffered windows are written at \
             glutSwapBuffers.)"
        )),
        End::NoWindows => {
            let short = g.settings.frames.is_some_and(|n| done < n);
            short.then(|| format!("softgl: GLUT: every window was destroyed ({summary})"))
        }
    }
}
