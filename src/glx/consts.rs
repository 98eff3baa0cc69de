//! GLX token values (the numbers of Khronos' GL/glx.h and GL/glxext.h, GLX 1.4 and the ARB/EXT
//! extensions softgl offers). Written out here because softgl ships no glx.h: GLX programs
//! compile against the system's header.

// glXGetConfig / glXChooseVisual attributes (GLX 1.0–1.2).
pub const GLX_USE_GL: i32 = 1;
pub const GLX_BUFFER_SIZE: i32 = 2;
pub const GLX_LEVEL: i32 = 3;
pub const GLX_RGBA: i32 = 4;
pub const GLX_DOUBLEBUFFER: i32 = 5;
pub const GLX_STEREO: i32 = 6;
pub const GLX_AUX_BUFFERS: i32 = 7;
pub const GLX_RED_SIZE: i32 = 8;
pub const GLX_GREEN_SIZE: i32 = 9;
pub const GLX_BLUE_SIZE: i32 = 10;
pub const GLX_ALPHA_SIZE: i32 = 11;
pub const GLX_DEPTH_SIZE: i32 = 12;
pub const GLX_STENCIL_SIZE: i32 = 13;
pub const GLX_ACCUM_RED_SIZE: i32 = 14;
pub const GLX_ACCUM_GREEN_SIZE: i32 = 15;
pub const GLX_ACCUM_BLUE_SIZE: i32 = 16;
pub const GLX_ACCUM_ALPHA_SIZE: i32 = 17;

// glXGetConfig's errors.
pub const GLX_BAD_SCREEN: i32 = 1;
pub const GLX_BAD_ATTRIBUTE: i32 = 2;
pub const GLX_BAD_VISUAL: i32 = 4;
pub const GLX_BAD_CONTEXT: i32 = 5;
pub const GLX_BAD_VALUE: i32 = 6;

// glXGetClientString / glXQueryServerString names.
pub const GLX_VENDOR: i32 = 1;
pub const GLX_VERSION: i32 = 2;
pub const GLX_EXTENSIONS: i32 = 3;

// FBConfig attributes and values (GLX 1.3).
pub const GLX_CONFIG_CAVEAT: i32 = 0x20;
pub const GLX_DONT_CARE: i32 = 0xFFFF_FFFFu32 as i32;
pub const GLX_X_VISUAL_TYPE: i32 = 0x22;
pub const GLX_TRANSPARENT_TYPE: i32 = 0x23;
pub const GLX_TRANSPARENT_INDEX_VALUE: i32 = 0x24;
pub const GLX_TRANSPARENT_ALPHA_VALUE: i32 = 0x28;
pub const GLX_WINDOW_BIT: i32 = 0x1;
pub const GLX_PIXMAP_BIT: i32 = 0x2;
pub const GLX_NONE: i32 = 0x8000;
pub const GLX_TRUE_COLOR: i32 = 0x8002;
pub const GLX_VISUAL_ID: i32 = 0x800B;
pub const GLX_SCREEN: i32 = 0x800C;
pub const GLX_DRAWABLE_TYPE: i32 = 0x8010;
pub const GLX_RENDER_TYPE: i32 = 0x8011;
pub const GLX_X_RENDERABLE: i32 = 0x8012;
pub const GLX_FBCONFIG_ID: i32 = 0x8013;
pub const GLX_RGBA_TYPE: i32 = 0x8014;
pub const GLX_MAX_PBUFFER_WIDTH: i32 = 0x8016;
pub const GLX_MAX_PBUFFER_HEIGHT: i32 = 0x8017;
pub const GLX_MAX_PBUFFER_PIXELS: i32 = 0x8018;
pub const GLX_PRESERVED_CONTENTS: i32 = 0x801B;
pub const GLX_LARGEST_PBUFFER: i32 = 0x801C;
pub const GLX_WIDTH: i32 = 0x801D;
pub const GLX_HEIGHT: i32 = 0x801E;
pub const GLX_RGBA_BIT: i32 = 0x1;
pub const GLX_SAMPLE_BUFFERS: i32 = 100_000;
pub const GLX_SAMPLES: i32 = 100_001;

// GLX_ARB_create_context(_profile).
pub const GLX_CONTEXT_MAJOR_VERSION_ARB: i32 = 0x2091;
pub const GLX_CONTEXT_MINOR_VERSION_ARB: i32 = 0x2092;
pub const GLX_CONTEXT_FLAGS_ARB: i32 = 0x2094;
pub const GLX_CONTEXT_PROFILE_MASK_ARB: i32 = 0x9126;
pub const GLX_CONTEXT_DEBUG_BIT_ARB: i32 = 0x1;
pub const GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB: i32 = 0x2;

// GLX_EXT_swap_control.
pub const GLX_SWAP_INTERVAL_EXT: i32 = 0x20F1;
pub const GLX_MAX_SWAP_INTERVAL_EXT: i32 = 0x20F2;
