//! Typed GL state, grouped as the spec's state tables group it. Plain data: the commands that
//! change it live on `Context`, the decoding of GLenums in `enums`.

pub mod arrays;
pub mod enums;
pub mod fog;
pub mod get;
pub mod matrix;
pub mod misc;
pub mod multisample;
pub mod normalized;
pub mod pixel_transfer;
pub mod point_params;
pub mod raster_pos;
pub mod stencil;

use glam::{DMat4, Vec3, Vec4};

use enums::{
    BlendEquation, BlendFactor, CompareFunc, Face, FrontFace, HintMode, LogicOp, MatrixMode,
    PolygonMode, ShadeModel,
};
use matrix::{MatrixStack, MODELVIEW_STACK_DEPTH, PROJECTION_STACK_DEPTH, TEXTURE_STACK_DEPTH};

/// The current vertex attributes (table 6.5): what the next glVertex picks up.
#[derive(Clone, Copy, Debug)]
pub struct CurrentAttribs {
    pub color: Vec4,
    pub secondary_color: Vec4,
    pub normal: Vec3,
    pub tex_coord: Vec4,
    pub edge_flag: bool,
    pub index: f32,
    /// GL_CURRENT_FOG_COORDINATE (1.4).
    pub fog_coord: f32,
}

impl Default for CurrentAttribs {
    fn default() -> Self {
        CurrentAttribs {
            color: Vec4::ONE,
            secondary_color: Vec4::new(0.0, 0.0, 0.0, 1.0),
            normal: Vec3::Z,
            tex_coord: Vec4::new(0.0, 0.0, 0.0, 1.0),
            edge_flag: true,
            index: 1.0,
            fog_coord: 0.0,
        }
    }
}

/// The viewport (section 2.11.1), in window pixels, and the depth range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Viewport {
    pub x: i32,
    pub y: i32,
    pub width: i32,
    pub height: i32,
    pub near: f64,
    pub far: f64,
}

impl Default for Viewport {
    fn default() -> Self {
        Viewport {
            x: 0,
            y: 0,
            width: 0,
            height: 0,
            near: 0.0,
            far: 1.0,
        }
    }
}

/// Widest aliased line and largest aliased point softgl rasterizes (GL_LINE_WIDTH_RANGE,
/// GL_POINT_SIZE_RANGE): wider ones are drawn at this size (the state keeps what was asked).
pub const MAX_LINE_WIDTH: f32 = 64.0;
pub const MAX_POINT_SIZE: f32 = 64.0;

/// Largest viewport / framebuffer side softgl accepts (GL_MAX_VIEWPORT_DIMS).
pub const MAX_VIEWPORT: i32 = 16384;

/// Transformation state (table 6.6).
#[derive(Clone, Debug)]
pub struct TransformState {
    pub mode: MatrixMode,
    pub modelview: MatrixStack,
    pub projection: MatrixStack,
    /// One texture matrix stack per texture unit (section 2.11.2).
    pub textures: [MatrixStack; crate::texture::MAX_TEXTURE_UNITS],
    /// GL_ACTIVE_TEXTURE's unit, mirrored here by glActiveTexture: the stack
    /// glMatrixMode(GL_TEXTURE) selects.
    pub texture_unit: usize,
    pub normalize: bool,
    pub rescale_normal: bool,
    pub viewport: Viewport,
}

impl Default for TransformState {
    fn default() -> Self {
        TransformState {
            mode: MatrixMode::ModelView,
            modelview: MatrixStack::new(MODELVIEW_STACK_DEPTH),
            projection: MatrixStack::new(PROJECTION_STACK_DEPTH),
            textures: std::array::from_fn(|_| MatrixStack::new(TEXTURE_STACK_DEPTH)),
            texture_unit: 0,
            normalize: false,
            rescale_normal: false,
            viewport: Viewport::default(),
        }
    }
}

impl TransformState {
    pub fn stack(&self, mode: MatrixMode) -> &MatrixStack {
        match mode {
            MatrixMode::ModelView => &self.modelview,
            MatrixMode::Projection => &self.projection,
            MatrixMode::Texture => &self.textures[self.texture_unit],
        }
    }

    pub fn current_stack_mut(&mut self) -> &mut MatrixStack {
        match self.mode {
            MatrixMode::ModelView => &mut self.modelview,
            MatrixMode::Projection => &mut self.projection,
            MatrixMode::Texture => &mut self.textures[self.texture_unit],
        }
    }

    pub fn modelview(&self) -> &DMat4 {
        self.modelview.top()
    }
}

/// glLineStipple's pattern and repeat factor, while GL_LINE_STIPPLE is enabled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineStipple {
    /// 1..=256.
    pub factor: u32,
    pub pattern: u16,
}

impl LineStipple {
    /// Whether the fragment at stipple counter `s` is produced (section 3.4.2): bit
    /// ⌊s / factor⌋ mod 16 of the pattern, bit 0 the least significant.
    #[inline]
    pub fn produces(self, s: u32) -> bool {
        self.pattern >> ((s / self.factor) % 16) & 1 != 0
    }
}

/// Polygon, line and point rasterization state (tables 6.9–6.11).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RasterState {
    pub cull_enabled: bool,
    pub cull_face: Face,
    pub front_face: FrontFace,
    pub shade_model: ShadeModel,
    pub polygon_mode_front: PolygonMode,
    pub polygon_mode_back: PolygonMode,
    pub offset_factor: f32,
    pub offset_units: f32,
    pub offset_fill: bool,
    pub offset_line: bool,
    pub offset_point: bool,
    pub line_width: f32,
    /// Taken from `MiscState` when a draw is recorded (`MiscState::active_line_stipple`).
    pub line_stipple: Option<LineStipple>,
    pub point_size: f32,
    /// glPointParameter (1.4): distance attenuation and the derived size's range.
    pub point_params: point_params::PointParams,
    pub point_smooth: bool,
    pub line_smooth: bool,
    pub polygon_smooth: bool,
}

impl Default for RasterState {
    fn default() -> Self {
        RasterState {
            cull_enabled: false,
            cull_face: Face::Back,
            front_face: FrontFace::Ccw,
            shade_model: ShadeModel::Smooth,
            polygon_mode_front: PolygonMode::Fill,
            polygon_mode_back: PolygonMode::Fill,
            offset_factor: 0.0,
            offset_units: 0.0,
            offset_fill: false,
            offset_line: false,
            offset_point: false,
            line_width: 1.0,
            line_stipple: None,
            point_size: 1.0,
            point_params: Default::default(),
            point_smooth: false,
            line_smooth: false,
            polygon_smooth: false,
        }
    }
}

/// Per-fragment operations and framebuffer control (tables 6.15–6.18).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FragmentState {
    pub depth_test: bool,
    pub depth_func: CompareFunc,
    pub depth_mask: bool,
    pub clear_depth: f64,
    pub blend: bool,
    pub blend_src: BlendFactor,
    pub blend_dst: BlendFactor,
    /// glBlendFuncSeparate's alpha factors (1.4); glBlendFunc sets them with the RGB ones.
    pub blend_src_alpha: BlendFactor,
    pub blend_dst_alpha: BlendFactor,
    /// glBlendEquation and glBlendColor (1.2 imaging subset, core in 1.4).
    pub blend_equation: BlendEquation,
    pub blend_color: Vec4,
    pub alpha_test: bool,
    pub alpha_func: CompareFunc,
    pub alpha_ref: f32,
    pub scissor_test: bool,
    pub scissor: [i32; 4],
    pub color_mask: [bool; 4],
    pub clear_color: Vec4,
    pub dither: bool,
    /// GL_COLOR_SUM (1.4): adds the secondary colour even when lighting is off.
    pub color_sum: bool,
    /// glDrawBuffer's buffer (a GLenum). Every accepted one but GL_NONE names the one
    /// colour buffer; GL_NONE writes no colour at all.
    pub draw_buffer: u32,
    /// Fog (section 3.10) is applied to each fragment's colour before these operations; it
    /// travels with them so the deferred rasterizer applies the fog of the draw's time.
    pub fog: fog::Fog,
    /// GL_POLYGON_STIPPLE's pattern while it is enabled (taken from `MiscState` when a draw
    /// is recorded); applies to filled polygons only.
    pub polygon_stipple: Option<PolygonStipple>,
    /// GL_STENCIL_TEST and glStencilFunc / glStencilOp / glStencilMask (section 4.1.5).
    pub stencil: stencil::StencilState,
    /// GL_COLOR_LOGIC_OP and glLogicOp (section 4.1.7): replaces blending when enabled.
    pub color_logic_op: bool,
    pub logic_op: LogicOp,
    /// GL_INDEX_LOGIC_OP: a capability of colour-index mode, stored only.
    pub index_logic_op: bool,
    /// An occlusion query (1.5) is active: fragments that pass the depth test are counted.
    pub count_samples: bool,
    /// GL_POINT_SMOOTH, GL_LINE_SMOOTH, GL_POLYGON_SMOOTH (taken from `RasterState` when a
    /// draw is recorded): the rasterizers then weigh each fragment's alpha by its coverage.
    pub antialias: Antialias,
    /// `fast` quality (taken from the context's quality when a draw is recorded): the span
    /// path blends GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA in integers (`raster::over_fixed`).
    pub fixed_blend: bool,
}

/// Which primitives are antialiased (sections 3.3, 3.4.2, 3.5.6): `raster::antialias`
/// draws them, the aliased rasterizers everything else.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Antialias {
    pub points: bool,
    pub lines: bool,
    pub polygons: bool,
}

/// A 32 × 32 polygon stipple: row `y mod 32` (bottom first), bit 31 − (x mod 32) for column
/// `x mod 32` (the pattern's bytes are read most significant bit leftmost).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PolygonStipple {
    pub rows: [u32; 32],
}

impl PolygonStipple {
    /// Whether the fragment at window pixel (x, y) is kept (section 3.5.2).
    #[inline]
    pub fn keeps(&self, x: i64, y: i64) -> bool {
        self.rows[(y & 31) as usize] >> (31 - (x & 31)) & 1 != 0
    }
}

impl Default for FragmentState {
    fn default() -> Self {
        FragmentState {
            depth_test: false,
            depth_func: CompareFunc::Less,
            depth_mask: true,
            clear_depth: 1.0,
            blend: false,
            blend_src: BlendFactor::One,
            blend_dst: BlendFactor::Zero,
            blend_src_alpha: BlendFactor::One,
            blend_dst_alpha: BlendFactor::Zero,
            blend_equation: BlendEquation::Add,
            blend_color: Vec4::ZERO,
            alpha_test: false,
            alpha_func: CompareFunc::Always,
            alpha_ref: 0.0,
            scissor_test: false,
            scissor: [0, 0, 0, 0],
            color_mask: [true; 4],
            clear_color: Vec4::ZERO,
            dither: true,
            color_sum: false,
            draw_buffer: crate::gl::GL_FRONT,
            fog: fog::Fog::default(),
            polygon_stipple: None,
            stencil: stencil::StencilState::default(),
            color_logic_op: false,
            logic_op: LogicOp::Copy,
            index_logic_op: false,
            count_samples: false,
            antialias: Antialias::default(),
            fixed_blend: false,
        }
    }
}

/// glHint targets (table 6.28) and softgl's quality hint.
#[derive(Clone, Copy, Debug)]
pub struct Hints {
    pub perspective_correction: HintMode,
    pub point_smooth: HintMode,
    pub line_smooth: HintMode,
    pub polygon_smooth: HintMode,
    pub fog: HintMode,
    /// GL_GENERATE_MIPMAP_HINT (1.4 / SGIS_generate_mipmap): stored; every level is made the
    /// same way whatever it says.
    pub generate_mipmap: HintMode,
}

impl Default for Hints {
    fn default() -> Self {
        Hints {
            perspective_correction: HintMode::DontCare,
            point_smooth: HintMode::DontCare,
            line_smooth: HintMode::DontCare,
            polygon_smooth: HintMode::DontCare,
            fog: HintMode::DontCare,
            generate_mipmap: HintMode::DontCare,
        }
    }
}

/// Pixel storage modes (table 6.20): glReadPixels honours the first four pack ones; the
/// texture commands all of them (`texture_unpack`, `texture_pack`).
#[derive(Clone, Copy, Debug)]
pub struct PixelStore {
    pub pack_alignment: i32,
    pub pack_row_length: i32,
    pub pack_skip_rows: i32,
    pub pack_skip_pixels: i32,
    pub unpack_alignment: i32,
    pub unpack_row_length: i32,
    pub unpack_skip_rows: i32,
    pub unpack_skip_pixels: i32,
    /// GL_{UN,}PACK_IMAGE_HEIGHT, _SKIP_IMAGES (1.2), _SWAP_BYTES, _LSB_FIRST.
    pub pack_image_height: i32,
    pub pack_skip_images: i32,
    pub pack_swap_bytes: bool,
    pub pack_lsb_first: bool,
    pub unpack_image_height: i32,
    pub unpack_skip_images: i32,
    pub unpack_swap_bytes: bool,
    pub unpack_lsb_first: bool,
}

impl PixelStore {
    /// The GL_UNPACK_* modes as the texture unit reads client images.
    pub fn texture_unpack(&self) -> crate::texture::pixels::PixelStorage {
        crate::texture::pixels::PixelStorage {
            alignment: self.unpack_alignment,
            row_length: self.unpack_row_length,
            skip_rows: self.unpack_skip_rows,
            skip_pixels: self.unpack_skip_pixels,
            image_height: self.unpack_image_height,
            skip_images: self.unpack_skip_images,
            swap_bytes: self.unpack_swap_bytes,
            lsb_first: self.unpack_lsb_first,
        }
    }

    /// The GL_PACK_* modes (glGetTexImage).
    pub fn texture_pack(&self) -> crate::texture::pixels::PixelStorage {
        crate::texture::pixels::PixelStorage {
            alignment: self.pack_alignment,
            row_length: self.pack_row_length,
            skip_rows: self.pack_skip_rows,
            skip_pixels: self.pack_skip_pixels,
            image_height: self.pack_image_height,
            skip_images: self.pack_skip_images,
            swap_bytes: self.pack_swap_bytes,
            lsb_first: self.pack_lsb_first,
        }
    }
}

impl Default for PixelStore {
    fn default() -> Self {
        PixelStore {
            pack_alignment: 4,
            pack_row_length: 0,
            pack_skip_rows: 0,
            pack_skip_pixels: 0,
            unpack_alignment: 4,
            unpack_row_length: 0,
            unpack_skip_rows: 0,
            unpack_skip_pixels: 0,
            pack_image_height: 0,
            pack_skip_images: 0,
            pack_swap_bytes: false,
            pack_lsb_first: false,
            unpack_image_height: 0,
            unpack_skip_images: 0,
            unpack_swap_bytes: false,
            unpack_lsb_first: false,
        }
    }
}
