//! glutGet, glutDeviceGet and glutLayerGet: what a headless window reports.

use super::state::Glut;
use crate::gl::*;

/// The screen GLUT pretends to run on (Xvfb's default under xvfb-run).
pub const SCREEN: (i32, i32) = (1280, 1024);
/// Its size in millimetres, at about 96 dpi.
pub const SCREEN_MM: (i32, i32) = (339, 271);

/// freeglut's GLUT_VERSION for 3.4.0.
pub const FREEGLUT_VERSION: i32 = 30400;

/// glutGet(what); None for an unknown query (freeglut warns and returns -1).
pub fn get(g: &Glut, what: u32) -> Option<i32> {
    let window = g.window(g.current);
    let mode = window.map(|w| w.mode);
    let has = |bit: u32| mode.map_or(0, |m| i32::from(m & bit != 0));
    Some(match what {
        GLUT_WINDOW_X => window.map_or(0, |w| w.position.0.max(0)),
        GLUT_WINDOW_Y => window.map_or(0, |w| w.position.1.max(0)),
        GLUT_WINDOW_WIDTH => window.map_or(0, |w| w.width),
        GLUT_WINDOW_HEIGHT => window.map_or(0, |w| w.height),
        GLUT_WINDOW_BUFFER_SIZE => {
            if window.is_none() {
                0
            } else if has(GLUT_ALPHA) == 1 {
                32
            } else {
                24
            }
        }
        GLUT_WINDOW_RED_SIZE | GLUT_WINDOW_GREEN_SIZE | GLUT_WINDOW_BLUE_SIZE => {
            if window.is_some() {
                8
            } else {
                0
            }
        }
        GLUT_WINDOW_ALPHA_SIZE => 8 * has(GLUT_ALPHA),
        GLUT_WINDOW_DEPTH_SIZE => window.map_or(0, |w| w.depth_bits() as i32),
        GLUT_WINDOW_DOUBLEBUFFER => has(GLUT_DOUBLE),
        GLUT_WINDOW_RGBA => i32::from(window.is_some()),
        GLUT_WINDOW_STENCIL_SIZE => window.map_or(0, |w| w.stencil_bits() as i32),
        GLUT_WINDOW_ACCUM_RED_SIZE
        | GLUT_WINDOW_ACCUM_GREEN_SIZE
        | GLUT_WINDOW_ACCUM_BLUE_SIZE
        | GLUT_WINDOW_ACCUM_ALPHA_SIZE => {
            let accum = window.is_some_and(|w| w.ctx.framebuffer.accum.is_some());
            if accum {
                crate::accum::ACCUM_BITS as i32
            } else {
                0
            }
        }
        GLUT_WINDOW_PARENT
        | GLUT_WINDOW_NUM_CHILDREN
        | GLUT_WINDOW_COLORMAP_SIZE
        | GLUT_WINDOW_NUM_SAMPLES
        | GLUT_WINDOW_STEREO
        | GLUT_WINDOW_CURSOR
        | GLUT_WINDOW_FORMAT_ID
        | GLUT_WINDOW_BORDER_WIDTH
        | GLUT_WINDOW_HEADER_HEIGHT
        | GLUT_FULL_SCREEN
        | GLUT_MENU_NUM_ITEMS => 0,
        GLUT_SCREEN_WIDTH => SCREEN.0,
        GLUT_SCREEN_HEIGHT => SCREEN.1,
        GLUT_SCREEN_WIDTH_MM => SCREEN_MM.0,
        GLUT_SCREEN_HEIGHT_MM => SCREEN_MM.1,
        GLUT_DISPLAY_MODE_POSSIBLE => 1,
        GLUT_INIT_WINDOW_X => g.init_position.0,
        GLUT_INIT_WINDOW_Y => g.init_position.1,
        GLUT_INIT_WINDOW_WIDTH => g.init_size.0,
        GLUT_INIT_WINDOW_HEIGHT => g.init_size.1,
        GLUT_INIT_DISPLAY_MODE => g.init_mode as i32,
        GLUT_ELAPSED_TIME => g.clock_ms.min(i32::MAX as u64) as i32,
        GLUT_INIT_STATE => i32::from(g.initialized),
        GLUT_VERSION => FREEGLUT_VERSION,
        GLUT_ACTION_ON_WINDOW_CLOSE => g.action_on_close,
        GLUT_RENDERING_CONTEXT => GLUT_CREATE_NEW_CONTEXT as i32,
        GLUT_DIRECT_RENDERING => 1,
        _ => return None,
    })
}

/// glutDeviceGet: a keyboard and a three-button mouse, nothing else.
pub fn device_get(what: u32) -> i32 {
    match what {
        GLUT_HAS_KEYBOARD | GLUT_HAS_MOUSE => 1,
        GLUT_NUM_MOUSE_BUTTONS => 3,
        GLUT_DEVICE_IGNORE_KEY_REPEAT => 0,
        GLUT_DEVICE_KEY_REPEAT => GLUT_KEY_REPEAT_DEFAULT as i32,
        _ => 0,
    }
}

/// glutLayerGet: no overlays.
pub fn layer_get(what: u32) -> i32 {
    match what {
        GLUT_TRANSPARENT_INDEX => -1,
        _ => 0,
    }
}
