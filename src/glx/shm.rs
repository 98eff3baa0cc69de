//! Whether a display's frames go through MIT-SHM shared memory or XPutImage, and when a
//! window's shared segment must be (re)made. The X and System V calls are src/ffi/xshm.rs's;
//! this file decides, so the choices can be tested without an X server.
//!
//! MIT-SHM saves the copy of every frame through the X connection: the server reads the
//! pixels from a segment both sides have attached. It works only when the server runs on the
//! same machine (the attach fails otherwise) and the segment can be made; every other case
//! presents with XPutImage, which shows the same picture (both are filled by
//! `present::pack`).

/// Why a display presents with XPutImage instead of MIT-SHM.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Refusal {
    /// SOFTGL_NO_SHM is set.
    Disabled,
    /// libXext.so.6 (or one of its XShm functions) cannot be loaded.
    NoLibXext,
    /// The server does not offer MIT-SHM.
    NoExtension,
    /// shmget or shmat failed (the system's shared memory limits, most often).
    NoSegment,
    /// The server could not attach the segment: it is not on this machine.
    AttachFailed,
    /// The server's image for the window is not 32 bits per pixel in this machine's byte order.
    ImageFormat,
}

impl Refusal {
    pub fn why(self) -> &'static str {
        match self {
            Refusal::Disabled => "SOFTGL_NO_SHM is set",
            Refusal::NoLibXext => "libXext.so.6 (XShm) cannot be loaded",
            Refusal::NoExtension => "the X server does not offer MIT-SHM",
            Refusal::NoSegment => "no shared memory segment could be made (shmget/shmat failed)",
            Refusal::AttachFailed => {
                "the X server could not attach the shared segment (a remote display?)"
            }
            Refusal::ImageFormat => {
                "the server's shared image is not 32-bit pixels in this machine's byte order"
            }
        }
    }
}

/// SOFTGL_NO_SHM turns MIT-SHM off when set to anything but "" or "0".
pub fn disabled_by(value: Option<&str>) -> bool {
    value.is_some_and(|v| !v.is_empty() && v != "0")
}

/// The first verdict on a display, before any segment is made: the checks in the order
/// they are cheapest.
pub fn first_verdict(
    disabled: bool,
    libxext: bool,
    extension: impl FnOnce() -> bool,
) -> Result<(), Refusal> {
    if disabled {
        Err(Refusal::Disabled)
    } else if !libxext {
        Err(Refusal::NoLibXext)
    } else if !extension() {
        Err(Refusal::NoExtension)
    } else {
        Ok(())
    }
}

/// The SOFTGL_DEBUG line saying how a display presents.
pub fn verdict_line(verdict: Result<(), Refusal>) -> String {
    match verdict {
        Ok(()) => "GLX: presenting with MIT-SHM".to_string(),
        Err(r) => format!("GLX: presenting with XPutImage: {}", r.why()),
    }
}

/// What a frame of `frame` size needs of the window's segment (of `segment` size, if any).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SegmentPlan {
    /// The segment fits the frame: write into it.
    Reuse,
    /// Free the segment (if any) and make one of the frame's size: the window was resized.
    Make,
}

/// Exactly the frame's size: a segment of another size would show a stretched or cut frame
/// (its rows are the frame's rows), so a resized window gets a new one.
pub fn plan(segment: Option<(usize, usize)>, frame: (usize, usize)) -> SegmentPlan {
    if segment == Some(frame) {
        SegmentPlan::Reuse
    } else {
        SegmentPlan::Make
    }
}

/// The most windows of one Display that keep a segment at once. softgl does not see a window
/// destroyed with XDestroyWindow (only glXDestroyWindow, a context's destruction and the
/// Display's closing), so a program that keeps making windows would otherwise keep a
/// segment for each.
pub const MAX_SEGMENTS_PER_DISPLAY: usize = 8;

/// The window whose segment is freed to make room for a new one: the least recently
/// presented, when [`MAX_SEGMENTS_PER_DISPLAY`] are held; `held` pairs each window with the
/// number of its last frame.
pub fn to_evict<K: Copy>(held: impl ExactSizeIterator<Item = (K, u64)>) -> Option<K> {
    if held.len() < MAX_SEGMENTS_PER_DISPLAY {
        return None;
    }
    held.min_by_key(|&(_, last)| last).map(|(k, _)| k)
}

/// The bytes a segment for a `width`×`height` image of `bytes_per_line` rows needs, None if
/// the rows are not the frame's packed 32-bit rows (then the frame cannot be written as-is).
pub fn segment_bytes(
    width: usize,
    height: usize,
    bytes_per_line: usize,
    bits_per_pixel: usize,
) -> Option<usize> {
    (bits_per_pixel == 32 && bytes_per_line == width * 4).then(|| bytes_per_line * height)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cheapest_refusal_is_reported_and_the_server_asked_last() {
        let mut asked = false;
        let v = first_verdict(true, false, || {
            asked = true;
            true
        });
        assert_eq!(v, Err(Refusal::Disabled));
        assert!(!asked);
        assert_eq!(
            first_verdict(false, false, || true),
            Err(Refusal::NoLibXext)
        );
        assert_eq!(
            first_verdict(false, true, || false),
            Err(Refusal::NoExtension)
        );
        assert_eq!(first_verdict(false, true, || true), Ok(()));
    }

    #[test]
    fn no_shm_is_off_only_for_unset_empty_or_zero() {
        assert!(!disabled_by(None));
        assert!(!disabled_by(Some("")));
        assert!(!disabled_by(Some("0")));
        assert!(disabled_by(Some("1")));
        assert!(disabled_by(Some("yes")));
    }

    #[test]
    fn a_resized_frame_gets_a_new_segment_in_both_directions() {
        assert_eq!(plan(None, (4, 3)), SegmentPlan::Make);
        assert_eq!(plan(Some((4, 3)), (4, 3)), SegmentPlan::Reuse);
        assert_eq!(plan(Some((4, 3)), (5, 3)), SegmentPlan::Make);
        assert_eq!(plan(Some((4, 3)), (4, 2)), SegmentPlan::Make);
        assert_eq!(plan(Some((8, 8)), (4, 4)), SegmentPlan::Make);
    }

    #[test]
    fn the_least_recently_presented_window_loses_its_segment_only_at_the_limit() {
        let held: Vec<(u32, u64)> = (0..MAX_SEGMENTS_PER_DISPLAY as u32 - 1)
            .map(|w| (w, 10 + w as u64))
            .collect();
        assert_eq!(to_evict(held.iter().copied()), None);
        let mut full = held.clone();
        full.push((99, 3));
        assert_eq!(to_evict(full.iter().copied()), Some(99));
        full[0].1 = 1;
        assert_eq!(to_evict(full.iter().copied()), Some(0));
    }

    #[test]
    fn only_packed_32_bit_rows_take_the_frame_as_is() {
        assert_eq!(segment_bytes(10, 3, 40, 32), Some(120));
        assert_eq!(segment_bytes(10, 3, 44, 32), None);
        assert_eq!(segment_bytes(10, 3, 30, 24), None);
    }

    #[test]
    fn the_debug_line_names_the_method_and_the_reason() {
        assert_eq!(verdict_line(Ok(())), "GLX: presenting with MIT-SHM");
        let line = verdict_line(Err(Refusal::AttachFailed));
        assert!(line.starts_with("GLX: presenting with XPutImage: ") && line.contains("attach"));
    }
}
