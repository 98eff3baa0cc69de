//! softgl's framebuffer configurations: what a GLX visual or FBConfig can ask for. Every one
//! is RGBA with 8 bits per channel, renders to windows, and is presented through one X
//! TrueColor visual; they differ in double buffering and the depth, stencil and accumulation
//! buffers, which are softgl's own (not the X server's).

use super::consts::*;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Config {
    /// GLX_FBCONFIG_ID (1, 2, …: the position in [`CONFIGS`] plus one).
    pub id: i32,
    pub double_buffer: bool,
    pub depth_bits: u32,
    pub stencil_bits: u32,
    /// Accumulation bits per channel (0 or 16).
    pub accum_bits: u32,
}

const fn config(id: i32, double_buffer: bool, depth: u32, stencil: u32, accum: u32) -> Config {
    Config {
        id,
        double_buffer,
        depth_bits: depth,
        stencil_bits: stencil,
        accum_bits: accum,
    }
}

/// The configurations, in GLX_FBCONFIG_ID order. Depth 32 (with GLUT's headless windows)
/// and 24 + 8 stencil are what Mesa's llvmpipe offers freeglut; 16 and none for programs
/// that ask for less.
pub static CONFIGS: [Config; 16] = [
    config(1, true, 24, 8, 0),
    config(2, true, 24, 0, 0),
    config(3, true, 32, 0, 0),
    config(4, true, 16, 0, 0),
    config(5, true, 0, 0, 0),
    config(6, true, 24, 8, 16),
    config(7, true, 32, 0, 16),
    config(8, true, 0, 0, 16),
    config(9, false, 24, 8, 0),
    config(10, false, 24, 0, 0),
    config(11, false, 32, 0, 0),
    config(12, false, 16, 0, 0),
    config(13, false, 0, 0, 0),
    config(14, false, 24, 8, 16),
    config(15, false, 32, 0, 16),
    config(16, false, 0, 0, 16),
];

/// The configuration with GLX_FBCONFIG_ID `id`.
pub fn by_id(id: i32) -> Option<&'static Config> {
    CONFIGS.get(usize::try_from(id).ok()?.checked_sub(1)?)
}

/// What a program gets when it names no configuration (glXCreateContext with a visual softgl
/// did not hand out): double-buffered, 24-bit depth, 8-bit stencil.
pub fn default_config() -> &'static Config {
    &CONFIGS[0]
}

/// Where the configuration is shown: the X visual's id and the screen.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct XVisual {
    pub id: u64,
    pub screen: i32,
    /// 24 or 32.
    pub depth: i32,
}

impl Config {
    /// glXGetFBConfigAttrib / glXGetConfig: the value of `attr`; None for an attribute GLX
    /// does not define (GLX_BAD_ATTRIBUTE).
    pub fn attrib(&self, attr: i32, visual: XVisual) -> Option<i32> {
        let b = |v: bool| v as i32;
        let accum = self.accum_bits as i32;
        Some(match attr {
            GLX_USE_GL | GLX_RGBA | GLX_X_RENDERABLE => 1,
            GLX_BUFFER_SIZE => 32,
            GLX_LEVEL | GLX_STEREO | GLX_AUX_BUFFERS => 0,
            GLX_DOUBLEBUFFER => b(self.double_buffer),
            GLX_RED_SIZE | GLX_GREEN_SIZE | GLX_BLUE_SIZE | GLX_ALPHA_SIZE => 8,
            GLX_DEPTH_SIZE => self.depth_bits as i32,
            GLX_STENCIL_SIZE => self.stencil_bits as i32,
            GLX_ACCUM_RED_SIZE | GLX_ACCUM_GREEN_SIZE | GLX_ACCUM_BLUE_SIZE
            | GLX_ACCUM_ALPHA_SIZE => accum,
            GLX_SAMPLE_BUFFERS | GLX_SAMPLES => 0,
            GLX_CONFIG_CAVEAT | GLX_TRANSPARENT_TYPE => GLX_NONE,
            GLX_TRANSPARENT_INDEX_VALUE..=GLX_TRANSPARENT_ALPHA_VALUE => 0,
            GLX_X_VISUAL_TYPE => GLX_TRUE_COLOR,
            GLX_VISUAL_ID => visual.id as i32,
            GLX_SCREEN => visual.screen,
            GLX_DRAWABLE_TYPE => GLX_WINDOW_BIT,
            GLX_RENDER_TYPE => GLX_RGBA_BIT,
            GLX_FBCONFIG_ID => self.id,
            GLX_MAX_PBUFFER_WIDTH | GLX_MAX_PBUFFER_HEIGHT | GLX_MAX_PBUFFER_PIXELS => 0,
            _ => return None,
        })
    }
}
