//! The calls the fuzzer makes: one entry per C entry point, with how its arguments are drawn
//! and how it is called. Arguments are mostly plausible (what course code passes) and
//! sometimes hostile (bad enums, NaN, ±∞, huge or negative numbers, NULL); pointers always
//! honour the C API's contract — they point at memory as large as the call may read or write —
//! so anything that goes wrong is softgl's fault, not the program's.

use super::memory::{FLOAT_BUFFERS, INDEX16, INDEX32, INDEX8};
use super::rng::Rng;
use softgl::gl::*;

/// One argument as drawn (the C reproducer prints it back).
#[derive(Clone, Debug)]
pub enum Arg {
    Int(i64),
    Enum(u32),
    Float(f64),
    /// A fixed buffer and a byte offset into it.
    Buf(usize, usize),
    /// A fresh allocation made for this call and kept until the sequence ends.
    Data(Data),
    Null,
    /// A GLUT font: 0–8 freeglut's symbols; 100 + n a Windows-GLUT-style small number.
    Font(usize),
    Text(&'static str),
    Quadric,
    Tess,
    /// A fresh OSMesa colour buffer of (width, height) for OSMesaMakeCurrent.
    Frame(i64, i64),
}

#[derive(Clone, Debug)]
pub enum Data {
    Floats(Vec<f32>),
    Doubles(Vec<f64>),
    Ints(Vec<i32>),
    /// Zeroed room for results, folded into the sequence's hash.
    Out(usize),
    /// Zeroed room for results that are addresses: not hashed.
    Scratch(usize),
}

pub struct Gen<'a> {
    pub rng: &'a mut Rng,
}

const HOSTILE_FLOATS: [f64; 9] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    1e30,
    -1e30,
    1e-30,
    0.0,
    f64::MAX,
    -0.0,
];
const HOSTILE_INTS: [i64; 6] = [-1, i32::MIN as i64, i32::MAX as i64, 0, 1 << 20, -65536];

impl Gen<'_> {
    fn hostile(&mut self) -> bool {
        self.rng.percent(4)
    }

    pub fn f(&mut self, lo: f64, hi: f64) -> Arg {
        if self.hostile() {
            return Arg::Float(self.rng.pick(&HOSTILE_FLOATS));
        }
        // Multiples of 1/64: exact in f32 and in the C reproducer's literals.
        let steps = ((hi - lo) * 64.0) as i64;
        Arg::Float(lo + self.rng.range(0, steps) as f64 / 64.0)
    }
    pub fn coord(&mut self) -> Arg {
        self.f(-2.0, 2.0)
    }
    pub fn unit(&mut self) -> Arg {
        self.f(0.0, 1.0)
    }
    /// An integer where any value is memory-safe.
    pub fn int(&mut self, lo: i64, hi: i64) -> Arg {
        if self.hostile() {
            return Arg::Int(self.rng.pick(&HOSTILE_INTS));
        }
        Arg::Int(self.rng.range(lo, hi))
    }
    /// A count or size that bounds memory: `0..=hi`, or (hostile) negative.
    pub fn count(&mut self, hi: i64) -> Arg {
        if self.hostile() {
            return Arg::Int(self.rng.pick(&[-1, -100, i32::MIN as i64]));
        }
        Arg::Int(self.rng.range(0, hi))
    }
    pub fn e(&mut self, from: &[u32]) -> Arg {
        if self.hostile() {
            return Arg::Enum(if self.rng.percent(50) {
                self.rng.next() as u32
            } else {
                let group = self.rng.pick(ALL_GROUPS);
                self.rng.pick(group)
            });
        }
        Arg::Enum(self.rng.pick(from))
    }
    pub fn bits(&mut self, from: &[u32]) -> Arg {
        if self.hostile() {
            return Arg::Enum(self.rng.next() as u32);
        }
        let mut m = 0;
        for &b in from {
            if self.rng.percent(30) {
                m |= b;
            }
        }
        Arg::Enum(m)
    }
    /// A byte or element stride from `from`; hostile: negative (a larger one would send
    /// softgl beyond the fuzzer's buffers, which is the program's fault, not softgl's).
    pub fn stride(&mut self, from: &[i64]) -> Arg {
        if self.hostile() {
            return Arg::Int(-4);
        }
        Arg::Int(self.rng.pick(from))
    }
    /// An image width, height or depth from `from`; hostile: negative or beyond
    /// GL_MAX_TEXTURE_SIZE (an enum's value of, say, 3056 is a valid size the fuzzer's buffers
    /// do not hold).
    pub fn size(&mut self, from: &[i64]) -> Arg {
        if self.hostile() {
            return Arg::Int(self.rng.pick(&[-1, 1 << 20]));
        }
        Arg::Int(self.rng.pick(from))
    }
    pub fn boolean(&mut self) -> Arg {
        if self.hostile() {
            return Arg::Int(self.rng.range(2, 255));
        }
        Arg::Int(self.rng.range(0, 1))
    }
    fn null(&mut self) -> bool {
        self.rng.percent(2)
    }
    /// A float buffer at an 8-byte-aligned offset below 64.
    pub fn buf(&mut self) -> Arg {
        if self.null() {
            return Arg::Null;
        }
        Arg::Buf(
            self.rng.range(0, FLOAT_BUFFERS as i64 - 1) as usize,
            self.rng.range(0, 7) as usize * 8,
        )
    }
    /// An index buffer of `ty`'s size (any buffer for an invalid type).
    pub fn indices(&mut self, ty: &Arg) -> Arg {
        if self.null() {
            return Arg::Null;
        }
        let id = match ty {
            Arg::Enum(GL_UNSIGNED_BYTE) => INDEX8,
            Arg::Enum(GL_UNSIGNED_SHORT) => INDEX16,
            _ => INDEX32,
        };
        Arg::Buf(id, self.rng.range(0, 7) as usize * 4)
    }
    pub fn floats(&mut self, n: usize) -> Arg {
        if self.null() {
            return Arg::Null;
        }
        let v = (0..n)
            .map(|_| match self.f(-2.0, 2.0) {
                Arg::Float(x) => x as f32,
                _ => 0.0,
            })
            .collect();
        Arg::Data(Data::Floats(v))
    }
    pub fn doubles(&mut self, n: usize) -> Arg {
        if self.null() {
            return Arg::Null;
        }
        let v = (0..n)
            .map(|_| match self.f(-2.0, 2.0) {
                Arg::Float(x) => x,
                _ => 0.0,
            })
            .collect();
        Arg::Data(Data::Doubles(v))
    }
    pub fn ints(&mut self, n: usize, lo: i64, hi: i64) -> Arg {
        if self.null() {
            return Arg::Null;
        }
        Arg::Data(Data::Ints(
            (0..n).map(|_| self.rng.range(lo, hi) as i32).collect(),
        ))
    }
    pub fn out(&mut self, bytes: usize) -> Arg {
        if self.null() {
            return Arg::Null;
        }
        Arg::Data(Data::Out(bytes))
    }
    pub fn scratch(&mut self, bytes: usize) -> Arg {
        Arg::Data(Data::Scratch(bytes))
    }
    pub fn font(&mut self) -> Arg {
        if self.hostile() {
            return Arg::Font(100 + self.rng.range(0, 9) as usize);
        }
        Arg::Font(self.rng.range(0, 8) as usize)
    }
    pub fn text(&mut self) -> Arg {
        if self.null() {
            return Arg::Null;
        }
        Arg::Text(
            self.rng
                .pick(&["Hello", "", "x=1.5 (ok)", "\u{7f}~{}", "g", "softgl 1.x"]),
        )
    }
    pub fn pixel_store_value(&mut self, pname: &Arg) -> Arg {
        match pname {
            Arg::Enum(GL_UNPACK_ALIGNMENT | GL_PACK_ALIGNMENT) => {
                if self.hostile() {
                    Arg::Int(3)
                } else {
                    Arg::Int(self.rng.pick(&[1, 2, 4, 8]))
                }
            }
            _ => self.count(32),
        }
    }
}

pub const PRIMS: &[u32] = &[
    GL_POINTS,
    GL_LINES,
    GL_LINE_LOOP,
    GL_LINE_STRIP,
    GL_TRIANGLES,
    GL_TRIANGLE_STRIP,
    GL_TRIANGLE_FAN,
    GL_QUADS,
    GL_QUAD_STRIP,
    GL_POLYGON,
];
pub const CAPS: &[u32] = &[
    GL_LIGHTING,
    GL_LIGHT0,
    GL_LIGHT1,
    GL_LIGHT7,
    GL_DEPTH_TEST,
    GL_CULL_FACE,
    GL_BLEND,
    GL_ALPHA_TEST,
    GL_SCISSOR_TEST,
    GL_STENCIL_TEST,
    GL_NORMALIZE,
    GL_RESCALE_NORMAL,
    GL_COLOR_MATERIAL,
    GL_FOG,
    GL_TEXTURE_1D,
    GL_TEXTURE_2D,
    GL_TEXTURE_3D,
    GL_TEXTURE_CUBE_MAP,
    GL_TEXTURE_GEN_S,
    GL_TEXTURE_GEN_T,
    GL_LINE_STIPPLE,
    GL_POLYGON_STIPPLE,
    GL_POLYGON_OFFSET_FILL,
    GL_POLYGON_OFFSET_LINE,
    GL_CLIP_PLANE0,
    GL_CLIP_PLANE5,
    GL_COLOR_LOGIC_OP,
    GL_DITHER,
    GL_AUTO_NORMAL,
    GL_MAP1_VERTEX_3,
    GL_MAP2_VERTEX_3,
    GL_MAP1_COLOR_4,
    GL_MAP2_NORMAL,
    GL_MAP2_TEXTURE_COORD_2,
    GL_POINT_SMOOTH,
    GL_LINE_SMOOTH,
    GL_POLYGON_SMOOTH,
    GL_COLOR_SUM,
    GL_INDEX_LOGIC_OP,
];
pub const CLIENT: &[u32] = &[
    GL_VERTEX_ARRAY,
    GL_NORMAL_ARRAY,
    GL_COLOR_ARRAY,
    GL_TEXTURE_COORD_ARRAY,
    GL_INDEX_ARRAY,
    GL_EDGE_FLAG_ARRAY,
];
pub const ARRAY_TYPES: &[u32] = &[
    GL_FLOAT,
    GL_DOUBLE,
    GL_SHORT,
    GL_INT,
    GL_UNSIGNED_BYTE,
    GL_BYTE,
];
pub const INDEX_TYPES: &[u32] = &[GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT];
pub const LIGHTS: &[u32] = &[GL_LIGHT0, GL_LIGHT1, GL_LIGHT2, GL_LIGHT7];
pub const LIGHT_PNAMES: &[u32] = &[
    GL_AMBIENT,
    GL_DIFFUSE,
    GL_SPECULAR,
    GL_POSITION,
    GL_SPOT_DIRECTION,
    GL_SPOT_EXPONENT,
    GL_SPOT_CUTOFF,
    GL_CONSTANT_ATTENUATION,
    GL_LINEAR_ATTENUATION,
    GL_QUADRATIC_ATTENUATION,
];
pub const FACES: &[u32] = &[GL_FRONT, GL_BACK, GL_FRONT_AND_BACK];
pub const MAT_PNAMES: &[u32] = &[
    GL_AMBIENT,
    GL_DIFFUSE,
    GL_SPECULAR,
    GL_EMISSION,
    GL_SHININESS,
    GL_AMBIENT_AND_DIFFUSE,
    GL_COLOR_INDEXES,
];
pub const LIGHT_MODEL: &[u32] = &[
    GL_LIGHT_MODEL_AMBIENT,
    GL_LIGHT_MODEL_LOCAL_VIEWER,
    GL_LIGHT_MODEL_TWO_SIDE,
    GL_LIGHT_MODEL_COLOR_CONTROL,
];
pub const MATRIX_MODES: &[u32] = &[GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE];
pub const GET_PNAMES: &[u32] = &[
    GL_MODELVIEW_MATRIX,
    GL_PROJECTION_MATRIX,
    GL_TEXTURE_MATRIX,
    GL_VIEWPORT,
    GL_CURRENT_COLOR,
    GL_CURRENT_NORMAL,
    GL_CURRENT_TEXTURE_COORDS,
    GL_CURRENT_RASTER_POSITION,
    GL_CURRENT_RASTER_COLOR,
    GL_LIGHTING,
    GL_MAX_LIGHTS,
    GL_DEPTH_RANGE,
    GL_COLOR_CLEAR_VALUE,
    GL_LINE_WIDTH,
    GL_POINT_SIZE,
    GL_MATRIX_MODE,
    GL_MODELVIEW_STACK_DEPTH,
    GL_SCISSOR_BOX,
    GL_TEXTURE_BINDING_2D,
    GL_MAX_TEXTURE_SIZE,
    GL_LIGHT_MODEL_AMBIENT,
    GL_FOG_COLOR,
    GL_STENCIL_BITS,
    GL_DEPTH_BITS,
    GL_RED_BITS,
    GL_ACCUM_RED_BITS,
    GL_POLYGON_MODE,
    GL_LIST_INDEX,
    GL_RENDER_MODE,
    GL_NAME_STACK_DEPTH,
    GL_MAX_EVAL_ORDER,
    GL_MAP1_GRID_DOMAIN,
    GL_MAP2_GRID_SEGMENTS,
    GL_CLIENT_ACTIVE_TEXTURE,
    GL_ACTIVE_TEXTURE,
    GL_UNPACK_ALIGNMENT,
    GL_COLOR_MATERIAL_FACE,
    GL_LINE_STIPPLE_PATTERN,
    GL_STENCIL_FUNC,
    GL_BLEND_SRC,
    GL_LOGIC_OP_MODE,
    GL_ZOOM_X,
    GL_CLIP_PLANE0,
    GL_FEEDBACK_BUFFER_SIZE,
    GL_SELECTION_BUFFER_SIZE,
    GL_POINT_SIZE_RANGE,
    GL_VERTEX_ARRAY_SIZE,
    GL_COLOR_WRITEMASK,
];
pub const TEX_TARGETS: &[u32] = &[
    GL_TEXTURE_1D,
    GL_TEXTURE_2D,
    GL_TEXTURE_3D,
    GL_TEXTURE_CUBE_MAP,
    GL_TEXTURE_CUBE_MAP_POSITIVE_X,
    GL_PROXY_TEXTURE_2D,
];
pub const TEX2D_TARGETS: &[u32] = &[
    GL_TEXTURE_2D,
    GL_TEXTURE_2D,
    GL_PROXY_TEXTURE_2D,
    GL_TEXTURE_CUBE_MAP_POSITIVE_X,
    GL_TEXTURE_CUBE_MAP_NEGATIVE_Z,
];
pub const INTERNAL: &[u32] = &[
    1,
    3,
    4,
    GL_RGB,
    GL_RGBA,
    GL_ALPHA,
    GL_LUMINANCE,
    GL_LUMINANCE_ALPHA,
    GL_INTENSITY,
    GL_RGB8,
    GL_RGBA8,
    GL_RGB5_A1,
];
pub const FORMATS: &[u32] = &[
    GL_RGB,
    GL_RGBA,
    GL_BGR,
    GL_BGRA,
    GL_ALPHA,
    GL_LUMINANCE,
    GL_LUMINANCE_ALPHA,
    GL_RED,
    GL_COLOR_INDEX,
    GL_DEPTH_COMPONENT,
    GL_STENCIL_INDEX,
];
pub const PIXEL_TYPES: &[u32] = &[
    GL_UNSIGNED_BYTE,
    GL_UNSIGNED_BYTE,
    GL_FLOAT,
    GL_BYTE,
    GL_UNSIGNED_SHORT,
    GL_SHORT,
    GL_UNSIGNED_INT,
    GL_INT,
    GL_BITMAP,
    GL_UNSIGNED_SHORT_5_6_5,
    GL_UNSIGNED_SHORT_4_4_4_4,
    GL_UNSIGNED_INT_8_8_8_8,
    GL_UNSIGNED_INT_2_10_10_10_REV,
    GL_UNSIGNED_BYTE_3_3_2,
];
pub const TEX_PARAMS: &[u32] = &[
    GL_TEXTURE_MIN_FILTER,
    GL_TEXTURE_MAG_FILTER,
    GL_TEXTURE_WRAP_S,
    GL_TEXTURE_WRAP_T,
    GL_TEXTURE_WRAP_R,
    GL_TEXTURE_MIN_LOD,
    GL_TEXTURE_MAX_LOD,
    GL_TEXTURE_BASE_LEVEL,
    GL_TEXTURE_MAX_LEVEL,
    GL_GENERATE_MIPMAP,
    GL_TEXTURE_PRIORITY,
    GL_TEXTURE_BORDER_COLOR,
];
pub const TEX_VALUES: &[u32] = &[
    GL_NEAREST,
    GL_LINEAR,
    GL_NEAREST_MIPMAP_NEAREST,
    GL_LINEAR_MIPMAP_LINEAR,
    GL_NEAREST_MIPMAP_LINEAR,
    GL_LINEAR_MIPMAP_NEAREST,
    GL_REPEAT,
    GL_CLAMP,
    GL_CLAMP_TO_EDGE,
    GL_CLAMP_TO_BORDER,
    GL_MIRRORED_REPEAT,
    0,
    1,
    2,
    1000,
];
pub const ENV_PNAMES: &[u32] = &[
    GL_TEXTURE_ENV_MODE,
    GL_TEXTURE_ENV_COLOR,
    GL_COMBINE_RGB,
    GL_COMBINE_ALPHA,
    GL_SOURCE0_RGB,
    GL_SOURCE1_ALPHA,
    GL_OPERAND0_RGB,
    GL_RGB_SCALE,
    GL_ALPHA_SCALE,
    GL_TEXTURE_LOD_BIAS,
];
pub const ENV_VALUES: &[u32] = &[
    GL_MODULATE,
    GL_DECAL,
    GL_BLEND,
    GL_REPLACE,
    GL_ADD,
    GL_COMBINE,
    GL_INTERPOLATE,
    GL_TEXTURE,
    GL_PREVIOUS,
    GL_CONSTANT,
    GL_PRIMARY_COLOR,
    GL_SRC_COLOR,
    GL_ONE_MINUS_SRC_ALPHA,
    GL_DOT3_RGB,
    1,
    2,
    4,
];
pub const ENV_TARGETS: &[u32] = &[GL_TEXTURE_ENV, GL_TEXTURE_ENV, GL_TEXTURE_FILTER_CONTROL];
pub const TEXGEN_COORDS: &[u32] = &[GL_S, GL_T, GL_R, GL_Q];
pub const TEXGEN_PNAMES: &[u32] = &[GL_TEXTURE_GEN_MODE, GL_OBJECT_PLANE, GL_EYE_PLANE];
pub const TEXGEN_MODES: &[u32] = &[
    GL_OBJECT_LINEAR,
    GL_EYE_LINEAR,
    GL_SPHERE_MAP,
    GL_REFLECTION_MAP,
    GL_NORMAL_MAP,
];
pub const BLEND: &[u32] = &[
    GL_ZERO,
    GL_ONE,
    GL_SRC_COLOR,
    GL_ONE_MINUS_SRC_COLOR,
    GL_SRC_ALPHA,
    GL_ONE_MINUS_SRC_ALPHA,
    GL_DST_ALPHA,
    GL_ONE_MINUS_DST_ALPHA,
    GL_DST_COLOR,
    GL_ONE_MINUS_DST_COLOR,
    GL_SRC_ALPHA_SATURATE,
    GL_CONSTANT_COLOR,
];
pub const FUNCS: &[u32] = &[
    GL_NEVER,
    GL_LESS,
    GL_EQUAL,
    GL_LEQUAL,
    GL_GREATER,
    GL_NOTEQUAL,
    GL_GEQUAL,
    GL_ALWAYS,
];
pub const STENCIL_OPS: &[u32] = &[
    GL_KEEP,
    GL_ZERO,
    GL_REPLACE,
    GL_INCR,
    GL_DECR,
    GL_INVERT,
    GL_INCR_WRAP,
    GL_DECR_WRAP,
];
pub const LOGIC_OPS: &[u32] = &[
    GL_CLEAR, GL_AND, GL_COPY, GL_XOR, GL_INVERT, GL_NAND, GL_SET,
];
pub const POLY_MODES: &[u32] = &[GL_POINT, GL_LINE, GL_FILL];
pub const HINTS: &[u32] = &[
    GL_PERSPECTIVE_CORRECTION_HINT,
    GL_POINT_SMOOTH_HINT,
    GL_LINE_SMOOTH_HINT,
    GL_POLYGON_SMOOTH_HINT,
    GL_FOG_HINT,
    GL_GENERATE_MIPMAP_HINT,
];
pub const HINT_MODES: &[u32] = &[GL_FASTEST, GL_NICEST, GL_DONT_CARE, GL_SOFTGL_QUALITY_PIXEL];
pub const FOG_PNAMES: &[u32] = &[
    GL_FOG_MODE,
    GL_FOG_DENSITY,
    GL_FOG_START,
    GL_FOG_END,
    GL_FOG_INDEX,
    GL_FOG_COLOR,
    GL_FOG_COORDINATE_SOURCE,
];
pub const FOG_MODES: &[u32] = &[GL_LINEAR, GL_EXP, GL_EXP2];
pub const PIXEL_STORE: &[u32] = &[
    GL_UNPACK_ALIGNMENT,
    GL_UNPACK_ROW_LENGTH,
    GL_UNPACK_SKIP_ROWS,
    GL_UNPACK_SKIP_PIXELS,
    GL_UNPACK_SWAP_BYTES,
    GL_UNPACK_LSB_FIRST,
    GL_UNPACK_IMAGE_HEIGHT,
    GL_UNPACK_SKIP_IMAGES,
    GL_PACK_ALIGNMENT,
    GL_PACK_ROW_LENGTH,
    GL_PACK_SKIP_ROWS,
    GL_PACK_SKIP_PIXELS,
    GL_PACK_SWAP_BYTES,
];
pub const PIXEL_TRANSFER: &[u32] = &[
    GL_RED_SCALE,
    GL_RED_BIAS,
    GL_ALPHA_SCALE,
    GL_DEPTH_SCALE,
    GL_DEPTH_BIAS,
    GL_INDEX_SHIFT,
    GL_INDEX_OFFSET,
    GL_MAP_COLOR,
    GL_MAP_STENCIL,
];
pub const PIXEL_MAPS: &[u32] = &[
    GL_PIXEL_MAP_I_TO_I,
    GL_PIXEL_MAP_S_TO_S,
    GL_PIXEL_MAP_I_TO_R,
    GL_PIXEL_MAP_R_TO_R,
    GL_PIXEL_MAP_A_TO_A,
];
pub const ACCUM_OPS: &[u32] = &[GL_ACCUM, GL_LOAD, GL_RETURN, GL_MULT, GL_ADD];
pub const CLEAR_BITS: &[u32] = &[
    GL_COLOR_BUFFER_BIT,
    GL_DEPTH_BUFFER_BIT,
    GL_STENCIL_BUFFER_BIT,
    GL_ACCUM_BUFFER_BIT,
];
pub const ATTRIB_BITS: &[u32] = &[
    GL_CURRENT_BIT,
    GL_LIGHTING_BIT,
    GL_ENABLE_BIT,
    GL_TRANSFORM_BIT,
    GL_TEXTURE_BIT,
    GL_POLYGON_BIT,
    GL_COLOR_BUFFER_BIT,
    GL_DEPTH_BUFFER_BIT,
    GL_STENCIL_BUFFER_BIT,
    GL_VIEWPORT_BIT,
    GL_EVAL_BIT,
    GL_LIST_BIT,
    GL_PIXEL_MODE_BIT,
    GL_FOG_BIT,
    GL_HINT_BIT,
    GL_SCISSOR_BIT,
    GL_LINE_BIT,
    GL_POINT_BIT,
];
pub const CLIENT_BITS: &[u32] = &[GL_CLIENT_PIXEL_STORE_BIT, GL_CLIENT_VERTEX_ARRAY_BIT];
pub const MAP1: &[u32] = &[
    GL_MAP1_VERTEX_3,
    GL_MAP1_VERTEX_4,
    GL_MAP1_COLOR_4,
    GL_MAP1_NORMAL,
    GL_MAP1_TEXTURE_COORD_2,
    GL_MAP1_INDEX,
];
pub const MAP2: &[u32] = &[
    GL_MAP2_VERTEX_3,
    GL_MAP2_VERTEX_4,
    GL_MAP2_COLOR_4,
    GL_MAP2_NORMAL,
    GL_MAP2_TEXTURE_COORD_2,
    GL_MAP2_INDEX,
];
pub const INTERLEAVED: &[u32] = &[
    GL_V2F,
    GL_V3F,
    GL_C4UB_V2F,
    GL_C4UB_V3F,
    GL_C3F_V3F,
    GL_N3F_V3F,
    GL_C4F_N3F_V3F,
    GL_T2F_V3F,
    GL_T4F_V4F,
    GL_T2F_C4UB_V3F,
    GL_T2F_C3F_V3F,
    GL_T2F_N3F_V3F,
    GL_T2F_C4F_N3F_V3F,
    GL_T4F_C4F_N3F_V4F,
];
pub const RENDER_MODES: &[u32] = &[GL_RENDER, GL_SELECT, GL_FEEDBACK];
pub const FEEDBACK_TYPES: &[u32] = &[
    GL_2D,
    GL_3D,
    GL_3D_COLOR,
    GL_3D_COLOR_TEXTURE,
    GL_4D_COLOR_TEXTURE,
];
pub const LIST_MODES: &[u32] = &[GL_COMPILE, GL_COMPILE_AND_EXECUTE];
pub const LIST_TYPES: &[u32] = &[
    GL_BYTE,
    GL_UNSIGNED_BYTE,
    GL_SHORT,
    GL_UNSIGNED_SHORT,
    GL_INT,
    GL_UNSIGNED_INT,
    GL_FLOAT,
    GL_2_BYTES,
    GL_3_BYTES,
    GL_4_BYTES,
];
pub const DRAW_BUFFERS: &[u32] = &[GL_FRONT, GL_BACK, GL_FRONT_LEFT, GL_NONE, GL_AUX0];
pub const COPY_TYPES: &[u32] = &[GL_COLOR, GL_DEPTH, GL_STENCIL];
pub const GLU_STYLES: &[u32] = &[GLU_FILL, GLU_LINE, GLU_POINT, GLU_SILHOUETTE];
pub const GLU_NORMALS: &[u32] = &[GLU_NONE, GLU_FLAT, GLU_SMOOTH];
pub const GLU_ORIENT: &[u32] = &[GLU_OUTSIDE, GLU_INSIDE];
pub const GLU_TESS_PROPS: &[u32] = &[
    GLU_TESS_WINDING_RULE,
    GLU_TESS_BOUNDARY_ONLY,
    GLU_TESS_TOLERANCE,
];
pub const GLU_ERRORS: &[u32] = &[
    GLU_INVALID_ENUM,
    GLU_INVALID_VALUE,
    GLU_OUT_OF_MEMORY,
    GL_INVALID_OPERATION,
    GL_NO_ERROR,
    GLU_TESS_ERROR1,
];
pub const GLUT_GETS: &[u32] = &[
    GLUT_WINDOW_WIDTH,
    GLUT_WINDOW_HEIGHT,
    GLUT_WINDOW_RGBA,
    GLUT_WINDOW_DEPTH_SIZE,
    GLUT_WINDOW_DOUBLEBUFFER,
    GLUT_SCREEN_WIDTH,
    GLUT_INIT_DISPLAY_MODE,
];
pub const OSMESA_PNAMES: &[u32] = &[
    OSMESA_WIDTH,
    OSMESA_HEIGHT,
    OSMESA_FORMAT,
    OSMESA_TYPE,
    OSMESA_MAX_WIDTH,
    OSMESA_ROW_LENGTH,
    OSMESA_Y_UP,
];
pub const QUERY_PNAMES: &[u32] = &[GL_QUERY_RESULT, GL_QUERY_RESULT_AVAILABLE];

/// Every group, for drawing a hostile enum of the wrong kind.
pub const ALL_GROUPS: &[&[u32]] = &[
    PRIMS,
    CAPS,
    CLIENT,
    ARRAY_TYPES,
    LIGHT_PNAMES,
    MAT_PNAMES,
    GET_PNAMES,
    TEX_TARGETS,
    FORMATS,
    PIXEL_TYPES,
    TEX_PARAMS,
    BLEND,
    FUNCS,
    HINTS,
    FOG_PNAMES,
    PIXEL_STORE,
    MAP1,
    MAP2,
    INTERLEAVED,
    GLU_STYLES,
    GLU_TESS_PROPS,
];
