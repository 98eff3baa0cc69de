//! `Context`: all GL state of one OSMesa context, and the per-thread "current" pointer.

use std::cell::Cell;

use crate::error::{debug_enabled, ErrorKind, GlError};
use crate::framebuffer::Framebuffer;
use crate::lighting::LightingState;
use crate::lists::DisplayLists;
use crate::state::arrays::ClientArrays;
use crate::state::attrib::AttribStacks;
use crate::state::enums::PrimitiveMode;
use crate::state::{CurrentAttribs, FragmentState, Hints, PixelStore, RasterState, TransformState};
use crate::vertex::batch::{ShadedVertices, VertexBatch};

/// softgl's speed/accuracy modes (GL_LIGHTING_QUALITY_HINT_SOFTGL, `SOFTGL_QUALITY`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Quality {
    /// f64 everywhere: the oracle's picture.
    Reference,
    /// f32 that keeps every lit colour within one level of `Reference` (the default).
    #[default]
    Exact,
    /// Approximations that pay for themselves, each with a measured bound.
    Fast,
    /// Per-fragment (Phong) evaluation of the lighting equation; beyond OpenGL 1.x.
    Pixel,
}

/// The glBegin/glEnd recording in progress.
#[derive(Debug)]
pub struct Immediate {
    pub mode: PrimitiveMode,
    /// How many vertices of `Context::batch` have been transformed and shaded already
    /// (a glMaterial inside glBegin/glEnd shades the earlier vertices with the old material).
    pub shaded: usize,
}

pub struct Context {
    /// The sticky error flag (section 2.5): the first error since the last glGetError.
    pub error: Option<ErrorKind>,
    pub current: CurrentAttribs,
    pub transform: TransformState,
    pub raster: RasterState,
    pub fragment: FragmentState,
    pub hints: Hints,
    pub pixel_store: PixelStore,
    pub lighting: LightingState,
    pub quality: Quality,
    pub framebuffer: Framebuffer,
    /// Inside glBegin/glEnd: the mode and progress.
    pub immediate: Option<Immediate>,
    /// Vertices of the primitive being specified (immediate mode) — reused allocations.
    pub batch: VertexBatch,
    pub shaded: ShadedVertices,
    /// Per-vertex window positions and outcodes of the draw being rasterized (reused).
    pub projected: crate::pipeline::Projected,
    /// Primitives drawn but not yet rasterized (see `raster::queue`).
    pub raster_queue: crate::raster::queue::RasterQueue,
    /// Draws recorded but not yet transformed and lit (see `pipeline::deferred`).
    pub deferred: crate::pipeline::deferred::Deferred,
    /// Whether the viewport has been set by the first OSMesaMakeCurrent (GL sets it then).
    pub viewport_initialized: bool,
    /// Client-side vertex arrays (glVertexPointer, glEnableClientState, …).
    pub arrays: ClientArrays,
    /// Display lists and the one being compiled.
    pub lists: DisplayLists,
    /// glPushAttrib / glPushClientAttrib stacks.
    pub attrib: AttribStacks,
    /// Texture units, texture objects, environments and coordinate generation.
    pub texture: crate::texture::TextureState,
    /// Raster position, user clip planes, stipples, other buffers' clear values, read buffer.
    pub misc: crate::state::misc::MiscState,
    /// `SOFTGL_EXPLAIN` (`softgl run --explain`): what wrote the pixel it names. None otherwise.
    pub explain: Option<Box<crate::explain::Explainer>>,
}

impl Default for Context {
    fn default() -> Self {
        Self::new()
    }
}

impl Context {
    pub fn new() -> Self {
        Context {
            error: None,
            current: CurrentAttribs::default(),
            transform: TransformState::default(),
            raster: RasterState::default(),
            fragment: FragmentState::default(),
            hints: Default::default(),
            pixel_store: PixelStore::default(),
            lighting: LightingState::default(),
            quality: Quality::from_env().unwrap_or_default(),
            framebuffer: Framebuffer::default(),
            immediate: None,
            batch: VertexBatch::default(),
            shaded: ShadedVertices::default(),
            projected: Default::default(),
            raster_queue: Default::default(),
            deferred: Default::default(),
            viewport_initialized: false,
            arrays: ClientArrays::default(),
            lists: DisplayLists::default(),
            attrib: AttribStacks::default(),
            texture: Default::default(),
            misc: Default::default(),
            explain: crate::explain::Explainer::from_env(),
        }
    }

    /// Records `err` in the sticky flag (if none is pending) and, with `SOFTGL_DEBUG`, says why.
    pub fn record_error(&mut self, command: &str, err: &GlError) {
        if debug_enabled() {
            eprintln!("softgl: {} in {command}: {}", err.kind.name(), err.why);
        }
        if self.error.is_none() {
            self.error = Some(err.kind);
        }
    }

    /// glGetError: returns and clears the flag.
    pub fn take_error(&mut self) -> Option<ErrorKind> {
        self.error.take()
    }

    /// Rasterizes every queued primitive: call before anything reads the framebuffer.
    pub fn flush_raster(&mut self) {
        self.run_deferred();
        match self.explain.as_deref_mut() {
            None => self.raster_queue.flush(&mut self.framebuffer),
            Some(e) => e.flush(&mut self.raster_queue, &mut self.framebuffer),
        }
    }

    /// Transforms, lights and queues the recorded draws (before anything that must come
    /// after them in the raster queue, such as a glClear).
    pub fn run_deferred(&mut self) {
        if !self.deferred.is_empty() {
            self.deferred.run(
                &mut self.raster_queue,
                &mut self.shaded,
                &mut self.projected,
            );
        }
    }

    pub fn in_begin_end(&self) -> bool {
        self.immediate.is_some()
    }
}

impl Quality {
    /// `SOFTGL_QUALITY=reference|exact|fast|pixel`.
    pub fn from_env() -> Option<Quality> {
        let v = std::env::var("SOFTGL_QUALITY").ok()?;
        Quality::from_name(&v)
    }

    pub fn from_name(name: &str) -> Option<Quality> {
        match name.trim().to_ascii_lowercase().as_str() {
            "reference" => Some(Quality::Reference),
            "exact" => Some(Quality::Exact),
            "fast" => Some(Quality::Fast),
            "pixel" => Some(Quality::Pixel),
            _ => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Quality::Reference => "reference",
            Quality::Exact => "exact",
            Quality::Fast => "fast",
            Quality::Pixel => "pixel",
        }
    }
}

thread_local! {
    /// The context current on this thread (OSMesaMakeCurrent); null when none is.
    static CURRENT: Cell<*mut Context> = const { Cell::new(std::ptr::null_mut()) };
}

/// The raw current pointer. Only the C boundary dereferences it.
pub fn current_ptr() -> *mut Context {
    CURRENT.with(|c| c.get())
}

pub fn set_current_ptr(ctx: *mut Context) {
    CURRENT.with(|c| c.set(ctx));
}
