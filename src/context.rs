//! `Context`: all GL state of one OSMesa context (the per-thread "current" pointer is the C
//! boundary's: `ffi::boundary`).

use std::sync::Arc;

use crate::attrib::AttribStacks;
use crate::error::{debug_enabled, ErrorKind, GlError};
use crate::framebuffer::Framebuffer;
use crate::lighting::LightingState;
use crate::lighting::LitState;
use crate::lists::DisplayLists;
use crate::pipeline::draw::StippleLink;
use crate::pipeline::path::DrawPath;
use crate::quality::Quality;
use crate::state::arrays::ClientArrays;
use crate::state::enums::PrimitiveMode;
use crate::state::pixel_transfer::{PixelMaps, PixelTransfer};
use crate::state::{CurrentAttribs, FragmentState, Hints, PixelStore, RasterState, TransformState};
use crate::vertex::batch::VertexBatch;

/// The glBegin/glEnd recording in progress (its vertices are in `DrawPath::batch`).
pub struct Immediate {
    pub mode: PrimitiveMode,
    /// A line loop cut into parts (`Context::cut_immediate`): its vertex 0, drawn again at
    /// glEnd to close the loop, and the lighting it was given with (None: lighting off).
    pub first: Option<(VertexBatch, Option<Arc<LitState>>)>,
    /// The stipple chain of a draw cut into parts whose line stipple counter runs on.
    pub stipple: Option<StippleLink>,
    /// `arrays::cut_floor()` at glBegin: fewer vertices than this are never cut.
    pub cut_floor: usize,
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
    /// glPixelTransfer and glPixelZoom (GL_PIXEL_MODE_BIT), and the glPixelMap tables.
    pub pixel_transfer: PixelTransfer,
    pub pixel_maps: PixelMaps,
    pub lighting: LightingState,
    pub quality: Quality,
    pub framebuffer: Framebuffer,
    /// Inside glBegin/glEnd: the mode and progress.
    pub immediate: Option<Immediate>,
    /// The drawing machinery: recording, recorded draws, the raster queue (no GL state).
    pub draw: DrawPath,
    /// Whether the viewport has been set by the first OSMesaMakeCurrent (GL sets it then).
    pub viewport_initialized: bool,
    /// Client-side vertex arrays (glVertexPointer, glEnableClientState, …).
    pub arrays: ClientArrays,
    /// Display lists and the one being compiled.
    pub lists: DisplayLists<Context>,
    /// glPushAttrib / glPushClientAttrib stacks.
    pub attrib: AttribStacks,
    /// Texture units, texture objects, environments and coordinate generation.
    pub texture: crate::texture::TextureState,
    /// Raster position, user clip planes, stipples, other buffers' clear values, read buffer.
    pub misc: crate::state::misc::MiscState,
    /// Evaluator maps, their enables, grids and GL_AUTO_NORMAL (section 5.1).
    pub eval: crate::eval::Evaluators,
    /// `SOFTGL_EXPLAIN` (`softgl run --explain`): what wrote the pixel it names. None otherwise.
    pub explain: Option<Box<crate::explain::Explainer>>,
    /// glRenderMode, selection and feedback.
    pub render: crate::render_mode::RenderModeState,
    /// Occlusion query objects and the active query.
    pub queries: crate::occlusion::Queries,
    /// Buffer objects (1.5); their bindings are client state, in `arrays`.
    pub buffers: crate::buffers::Buffers,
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
            pixel_transfer: PixelTransfer::default(),
            pixel_maps: PixelMaps::default(),
            lighting: LightingState::default(),
            quality: Quality::from_env().unwrap_or_default(),
            framebuffer: Framebuffer::default(),
            immediate: None,
            draw: DrawPath::default(),
            viewport_initialized: false,
            arrays: ClientArrays::default(),
            lists: DisplayLists::default(),
            attrib: AttribStacks::default(),
            texture: Default::default(),
            misc: Default::default(),
            eval: Default::default(),
            explain: crate::explain::Explainer::from_env(),
            render: Default::default(),
            queries: Default::default(),
            buffers: Default::default(),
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
            None => self.draw.queue.flush(&mut self.framebuffer),
            Some(e) => e.flush(&mut self.draw.queue, &mut self.framebuffer),
        }
        if self.queries.is_active() {
            let n = self.draw.queue.take_samples_passed();
            self.queries.counted(n);
        }
    }

    /// Transforms, lights and queues the recorded draws (before anything that must come
    /// after them in the raster queue, such as a glClear).
    pub fn run_deferred(&mut self) {
        self.draw.run_deferred();
    }

    pub fn in_begin_end(&self) -> bool {
        self.immediate.is_some()
    }
}
