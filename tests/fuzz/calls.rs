//! The call table: for each entry point, its weight, how its arguments are drawn (`gen`)
//! and how it is called with them resolved to values (`run`, which returns what the call
//! returned, folded into the sequence's hash where it is deterministic).
// `void(call())` is how a table entry says "this call returns nothing"; every run fn is wrapped
// in `unsafe` alike, whether or not its entry point is an unsafe fn.
#![allow(unused_unsafe, clippy::unit_arg)]

use std::ffi::c_void;

use super::vocabulary::*;
use softgl::ffi::*;
use softgl::gl::*;

/// An argument resolved for the call: a number or a pointer.
#[derive(Clone, Copy)]
pub enum Val {
    I(i64),
    F(f64),
    P(*mut u8),
}

pub struct V {
    pub vals: Vec<Val>,
    pub quadric: *mut GLUquadric,
    pub tess: *mut GLUtesselator,
    pub ctx: *mut OsMesaContext,
}

impl V {
    fn num(&self, k: usize) -> f64 {
        match self.vals[k] {
            Val::I(i) => i as f64,
            Val::F(f) => f,
            Val::P(p) => p as usize as f64,
        }
    }
    pub fn f(&self, k: usize) -> f32 {
        self.num(k) as f32
    }
    pub fn d(&self, k: usize) -> f64 {
        self.num(k)
    }
    pub fn i(&self, k: usize) -> i32 {
        match self.vals[k] {
            Val::I(i) => i as i32,
            Val::F(f) => f as i32,
            Val::P(_) => 0,
        }
    }
    pub fn u(&self, k: usize) -> u32 {
        match self.vals[k] {
            Val::I(i) => i as u32,
            _ => self.i(k) as u32,
        }
    }
    pub fn b(&self, k: usize) -> u8 {
        self.i(k) as u8
    }
    pub fn p<T>(&self, k: usize) -> *mut T {
        match self.vals[k] {
            Val::P(p) => p.cast(),
            _ => std::ptr::null_mut(),
        }
    }
}

pub type GenFn = fn(&mut Gen) -> Vec<Arg>;
pub type RunFn = fn(&V) -> u64;

pub struct Spec {
    pub name: &'static str,
    pub weight: u32,
    pub gen: GenFn,
    pub run: RunFn,
}

const fn s(name: &'static str, weight: u32, gen: GenFn, run: RunFn) -> Spec {
    Spec {
        name,
        weight,
        gen,
        run,
    }
}

fn void(_: ()) -> u64 {
    0
}

/// The current GLUT font symbols, in `Arg::Font`'s order.
pub fn font(k: usize) -> *mut c_void {
    let p: *const FontSymbol = match k {
        0 => &glutStrokeRoman,
        1 => &glutStrokeMonoRoman,
        2 => &glutBitmap9By15,
        3 => &glutBitmap8By13,
        4 => &glutBitmapTimesRoman10,
        5 => &glutBitmapTimesRoman24,
        6 => &glutBitmapHelvetica10,
        7 => &glutBitmapHelvetica12,
        8 => &glutBitmapHelvetica18,
        n => return (n - 100) as *mut c_void,
    };
    p as *mut c_void
}

pub const FONT_MACROS: [&str; 9] = [
    "GLUT_STROKE_ROMAN",
    "GLUT_STROKE_MONO_ROMAN",
    "GLUT_BITMAP_9_BY_15",
    "GLUT_BITMAP_8_BY_13",
    "GLUT_BITMAP_TIMES_ROMAN_10",
    "GLUT_BITMAP_TIMES_ROMAN_24",
    "GLUT_BITMAP_HELVETICA_10",
    "GLUT_BITMAP_HELVETICA_12",
    "GLUT_BITMAP_HELVETICA_18",
];

pub static SPECS: &[Spec] = &[
    // ---- immediate mode -------------------------------------------------------------
    s(
        "glBegin",
        30,
        |g| vec![g.e(PRIMS)],
        |v| void(glBegin(v.u(0))),
    ),
    s("glEnd", 30, |_| vec![], |_| void(glEnd())),
    s(
        "glVertex2f",
        20,
        |g| vec![g.coord(), g.coord()],
        |v| void(glVertex2f(v.f(0), v.f(1))),
    ),
    s(
        "glVertex3f",
        60,
        |g| vec![g.coord(), g.coord(), g.coord()],
        |v| void(glVertex3f(v.f(0), v.f(1), v.f(2))),
    ),
    s(
        "glVertex4f",
        5,
        |g| vec![g.coord(), g.coord(), g.coord(), g.f(-1.0, 2.0)],
        |v| void(glVertex4f(v.f(0), v.f(1), v.f(2), v.f(3))),
    ),
    s(
        "glVertex3dv",
        5,
        |g| vec![g.doubles(3)],
        |v| void(unsafe { glVertex3dv(v.p(0)) }),
    ),
    s(
        "glNormal3f",
        20,
        |g| vec![g.coord(), g.coord(), g.coord()],
        |v| void(glNormal3f(v.f(0), v.f(1), v.f(2))),
    ),
    s(
        "glColor3f",
        15,
        |g| vec![g.unit(), g.unit(), g.unit()],
        |v| void(glColor3f(v.f(0), v.f(1), v.f(2))),
    ),
    s(
        "glColor4f",
        10,
        |g| vec![g.unit(), g.unit(), g.unit(), g.unit()],
        |v| void(glColor4f(v.f(0), v.f(1), v.f(2), v.f(3))),
    ),
    s(
        "glColor4ub",
        5,
        |g| vec![g.count(255), g.count(255), g.count(255), g.count(255)],
        |v| void(glColor4ub(v.b(0), v.b(1), v.b(2), v.b(3))),
    ),
    s(
        "glSecondaryColor3f",
        3,
        |g| vec![g.unit(), g.unit(), g.unit()],
        |v| void(glSecondaryColor3f(v.f(0), v.f(1), v.f(2))),
    ),
    s(
        "glTexCoord2f",
        10,
        |g| vec![g.coord(), g.coord()],
        |v| void(glTexCoord2f(v.f(0), v.f(1))),
    ),
    s(
        "glTexCoord4f",
        2,
        |g| vec![g.coord(), g.coord(), g.coord(), g.coord()],
        |v| void(glTexCoord4f(v.f(0), v.f(1), v.f(2), v.f(3))),
    ),
    s(
        "glMultiTexCoord2f",
        3,
        |g| {
            vec![
                g.e(&[GL_TEXTURE0, GL_TEXTURE1, GL_TEXTURE3]),
                g.coord(),
                g.coord(),
            ]
        },
        |v| void(glMultiTexCoord2f(v.u(0), v.f(1), v.f(2))),
    ),
    s(
        "glIndexi",
        2,
        |g| vec![g.int(0, 255)],
        |v| void(glIndexi(v.i(0))),
    ),
    s(
        "glEdgeFlag",
        3,
        |g| vec![g.boolean()],
        |v| void(glEdgeFlag(v.b(0))),
    ),
    s(
        "glRectf",
        5,
        |g| vec![g.coord(), g.coord(), g.coord(), g.coord()],
        |v| void(glRectf(v.f(0), v.f(1), v.f(2), v.f(3))),
    ),
    // ---- state ----------------------------------------------------------------------
    s(
        "glEnable",
        25,
        |g| vec![g.e(CAPS)],
        |v| void(glEnable(v.u(0))),
    ),
    s(
        "glDisable",
        12,
        |g| vec![g.e(CAPS)],
        |v| void(glDisable(v.u(0))),
    ),
    s(
        "glIsEnabled",
        3,
        |g| vec![g.e(CAPS)],
        |v| glIsEnabled(v.u(0)) as u64,
    ),
    s("glGetError", 10, |_| vec![], |_| glGetError() as u64),
    s(
        "glShadeModel",
        4,
        |g| vec![g.e(&[GL_FLAT, GL_SMOOTH])],
        |v| void(glShadeModel(v.u(0))),
    ),
    s(
        "glLightfv",
        12,
        |g| vec![g.e(LIGHTS), g.e(LIGHT_PNAMES), g.floats(4)],
        |v| void(unsafe { glLightfv(v.u(0), v.u(1), v.p(2)) }),
    ),
    s(
        "glLightf",
        5,
        |g| vec![g.e(LIGHTS), g.e(LIGHT_PNAMES), g.f(-10.0, 180.0)],
        |v| void(glLightf(v.u(0), v.u(1), v.f(2))),
    ),
    s(
        "glMaterialfv",
        12,
        |g| vec![g.e(FACES), g.e(MAT_PNAMES), g.floats(4)],
        |v| void(unsafe { glMaterialfv(v.u(0), v.u(1), v.p(2)) }),
    ),
    s(
        "glMaterialf",
        4,
        |g| vec![g.e(FACES), g.e(&[GL_SHININESS]), g.f(-10.0, 200.0)],
        |v| void(glMaterialf(v.u(0), v.u(1), v.f(2))),
    ),
    s(
        "glLightModelfv",
        4,
        |g| vec![g.e(LIGHT_MODEL), g.floats(4)],
        |v| void(unsafe { glLightModelfv(v.u(0), v.p(1)) }),
    ),
    s(
        "glLightModeli",
        4,
        |g| {
            vec![
                g.e(LIGHT_MODEL),
                g.e(&[0, 1, GL_SEPARATE_SPECULAR_COLOR, GL_SINGLE_COLOR]),
            ]
        },
        |v| void(glLightModeli(v.u(0), v.i(1))),
    ),
    s(
        "glColorMaterial",
        4,
        |g| vec![g.e(FACES), g.e(MAT_PNAMES)],
        |v| void(glColorMaterial(v.u(0), v.u(1))),
    ),
    s(
        "glGetLightfv",
        2,
        |g| vec![g.e(LIGHTS), g.e(LIGHT_PNAMES), g.out(64)],
        |v| void(unsafe { glGetLightfv(v.u(0), v.u(1), v.p(2)) }),
    ),
    s(
        "glGetMaterialfv",
        2,
        |g| vec![g.e(FACES), g.e(MAT_PNAMES), g.out(64)],
        |v| void(unsafe { glGetMaterialfv(v.u(0), v.u(1), v.p(2)) }),
    ),
    s(
        "glGetFloatv",
        4,
        |g| vec![g.e(GET_PNAMES), g.out(64)],
        |v| void(unsafe { glGetFloatv(v.u(0), v.p(1)) }),
    ),
    s(
        "glGetIntegerv",
        4,
        |g| vec![g.e(GET_PNAMES), g.out(64)],
        |v| void(unsafe { glGetIntegerv(v.u(0), v.p(1)) }),
    ),
    s(
        "glGetDoublev",
        2,
        |g| vec![g.e(GET_PNAMES), g.out(128)],
        |v| void(unsafe { glGetDoublev(v.u(0), v.p(1)) }),
    ),
    s(
        "glGetBooleanv",
        2,
        |g| vec![g.e(GET_PNAMES), g.out(16)],
        |v| void(unsafe { glGetBooleanv(v.u(0), v.p(1)) }),
    ),
    s(
        "glGetString",
        1,
        |g| vec![g.e(&[GL_VENDOR, GL_RENDERER, GL_VERSION, GL_EXTENSIONS])],
        |v| {
            let p = glGetString(v.u(0));
            if p.is_null() {
                0
            } else {
                unsafe { std::ffi::CStr::from_ptr(p.cast()) }
                    .to_bytes()
                    .len() as u64
            }
        },
    ),
    s(
        "glHint",
        3,
        |g| vec![g.e(HINTS), g.e(HINT_MODES)],
        |v| void(glHint(v.u(0), v.u(1))),
    ),
    s(
        "glFogf",
        3,
        |g| vec![g.e(FOG_PNAMES), g.f(-1.0, 10.0)],
        |v| void(glFogf(v.u(0), v.f(1))),
    ),
    s(
        "glFogi",
        3,
        |g| vec![g.e(FOG_PNAMES), g.e(FOG_MODES)],
        |v| void(glFogi(v.u(0), v.i(1))),
    ),
    s(
        "glFogfv",
        2,
        |g| vec![g.e(FOG_PNAMES), g.floats(4)],
        |v| void(unsafe { glFogfv(v.u(0), v.p(1)) }),
    ),
    s(
        "glPushAttrib",
        4,
        |g| vec![g.bits(ATTRIB_BITS)],
        |v| void(glPushAttrib(v.u(0))),
    ),
    s("glPopAttrib", 4, |_| vec![], |_| void(glPopAttrib())),
    s(
        "glPushClientAttrib",
        2,
        |g| vec![g.bits(CLIENT_BITS)],
        |v| void(glPushClientAttrib(v.u(0))),
    ),
    s(
        "glPopClientAttrib",
        2,
        |_| vec![],
        |_| void(glPopClientAttrib()),
    ),
    // ---- transform ------------------------------------------------------------------
    s(
        "glMatrixMode",
        8,
        |g| vec![g.e(MATRIX_MODES)],
        |v| void(glMatrixMode(v.u(0))),
    ),
    s("glLoadIdentity", 6, |_| vec![], |_| void(glLoadIdentity())),
    s("glPushMatrix", 8, |_| vec![], |_| void(glPushMatrix())),
    s("glPopMatrix", 8, |_| vec![], |_| void(glPopMatrix())),
    s(
        "glTranslatef",
        8,
        |g| vec![g.coord(), g.coord(), g.coord()],
        |v| void(glTranslatef(v.f(0), v.f(1), v.f(2))),
    ),
    s(
        "glRotatef",
        8,
        |g| vec![g.f(-360.0, 360.0), g.coord(), g.coord(), g.coord()],
        |v| void(glRotatef(v.f(0), v.f(1), v.f(2), v.f(3))),
    ),
    s(
        "glScalef",
        6,
        |g| vec![g.coord(), g.coord(), g.coord()],
        |v| void(glScalef(v.f(0), v.f(1), v.f(2))),
    ),
    s(
        "glFrustum",
        3,
        |g| {
            vec![
                g.f(-2.0, 0.0),
                g.f(0.0, 2.0),
                g.f(-2.0, 0.0),
                g.f(0.0, 2.0),
                g.f(0.0, 2.0),
                g.f(1.0, 20.0),
            ]
        },
        |v| void(glFrustum(v.d(0), v.d(1), v.d(2), v.d(3), v.d(4), v.d(5))),
    ),
    s(
        "glOrtho",
        3,
        |g| {
            vec![
                g.f(-3.0, 0.0),
                g.f(0.0, 3.0),
                g.f(-3.0, 0.0),
                g.f(0.0, 3.0),
                g.f(-5.0, 0.0),
                g.f(0.0, 5.0),
            ]
        },
        |v| void(glOrtho(v.d(0), v.d(1), v.d(2), v.d(3), v.d(4), v.d(5))),
    ),
    s(
        "glLoadMatrixf",
        2,
        |g| vec![g.floats(16)],
        |v| void(unsafe { glLoadMatrixf(v.p(0)) }),
    ),
    s(
        "glMultMatrixd",
        2,
        |g| vec![g.doubles(16)],
        |v| void(unsafe { glMultMatrixd(v.p(0)) }),
    ),
    s(
        "glLoadTransposeMatrixf",
        1,
        |g| vec![g.floats(16)],
        |v| void(unsafe { glLoadTransposeMatrixf(v.p(0)) }),
    ),
    s(
        "glViewport",
        3,
        |g| vec![g.int(-8, 16), g.int(-8, 16), g.int(0, 64), g.int(0, 64)],
        |v| void(glViewport(v.i(0), v.i(1), v.i(2), v.i(3))),
    ),
    s(
        "glDepthRange",
        2,
        |g| vec![g.unit(), g.unit()],
        |v| void(glDepthRange(v.d(0), v.d(1))),
    ),
    s(
        "glScissor",
        2,
        |g| vec![g.int(-8, 32), g.int(-8, 32), g.int(0, 64), g.int(0, 64)],
        |v| void(glScissor(v.i(0), v.i(1), v.i(2), v.i(3))),
    ),
    s(
        "glClipPlane",
        3,
        |g| {
            vec![
                g.e(&[GL_CLIP_PLANE0, GL_CLIP_PLANE1, GL_CLIP_PLANE5]),
                g.doubles(4),
            ]
        },
        |v| void(unsafe { glClipPlane(v.u(0), v.p(1)) }),
    ),
    // ---- rasterization --------------------------------------------------------------
    s(
        "glPolygonMode",
        4,
        |g| vec![g.e(FACES), g.e(POLY_MODES)],
        |v| void(glPolygonMode(v.u(0), v.u(1))),
    ),
    s(
        "glCullFace",
        3,
        |g| vec![g.e(FACES)],
        |v| void(glCullFace(v.u(0))),
    ),
    s(
        "glFrontFace",
        2,
        |g| vec![g.e(&[GL_CW, GL_CCW])],
        |v| void(glFrontFace(v.u(0))),
    ),
    s(
        "glPolygonOffset",
        2,
        |g| vec![g.coord(), g.coord()],
        |v| void(glPolygonOffset(v.f(0), v.f(1))),
    ),
    s(
        "glLineWidth",
        3,
        |g| vec![g.f(0.0, 8.0)],
        |v| void(glLineWidth(v.f(0))),
    ),
    s(
        "glPointSize",
        3,
        |g| vec![g.f(0.0, 8.0)],
        |v| void(glPointSize(v.f(0))),
    ),
    s(
        "glLineStipple",
        2,
        |g| vec![g.int(0, 4), g.count(65535)],
        |v| void(glLineStipple(v.i(0), v.u(1) as u16)),
    ),
    s(
        "glPolygonStipple",
        1,
        |g| vec![g.buf()],
        |v| void(unsafe { glPolygonStipple(v.p(0)) }),
    ),
    s(
        "glGetPolygonStipple",
        1,
        |g| vec![g.buf()],
        |v| void(unsafe { glGetPolygonStipple(v.p(0)) }),
    ),
    s(
        "glPointParameterf",
        2,
        |g| {
            vec![
                g.e(&[
                    GL_POINT_SIZE_MIN,
                    GL_POINT_SIZE_MAX,
                    GL_POINT_FADE_THRESHOLD_SIZE,
                ]),
                g.f(0.0, 8.0),
            ]
        },
        |v| void(glPointParameterf(v.u(0), v.f(1))),
    ),
    s(
        "glPointParameterfv",
        1,
        |g| {
            vec![
                g.e(&[GL_POINT_DISTANCE_ATTENUATION, GL_POINT_SIZE_MIN]),
                g.floats(3),
            ]
        },
        |v| void(unsafe { glPointParameterfv(v.u(0), v.p(1)) }),
    ),
    // ---- fragments and buffers --------------------------------------------------------
    s(
        "glClearColor",
        3,
        |g| vec![g.unit(), g.unit(), g.unit(), g.unit()],
        |v| void(glClearColor(v.f(0), v.f(1), v.f(2), v.f(3))),
    ),
    s(
        "glClear",
        6,
        |g| vec![g.bits(CLEAR_BITS)],
        |v| void(glClear(v.u(0))),
    ),
    s(
        "glClearDepth",
        1,
        |g| vec![g.unit()],
        |v| void(glClearDepth(v.d(0))),
    ),
    s(
        "glClearStencil",
        1,
        |g| vec![g.int(0, 255)],
        |v| void(glClearStencil(v.i(0))),
    ),
    s(
        "glClearAccum",
        1,
        |g| vec![g.unit(), g.unit(), g.unit(), g.unit()],
        |v| void(glClearAccum(v.f(0), v.f(1), v.f(2), v.f(3))),
    ),
    s(
        "glDepthFunc",
        3,
        |g| vec![g.e(FUNCS)],
        |v| void(glDepthFunc(v.u(0))),
    ),
    s(
        "glDepthMask",
        2,
        |g| vec![g.boolean()],
        |v| void(glDepthMask(v.b(0))),
    ),
    s(
        "glColorMask",
        2,
        |g| vec![g.boolean(), g.boolean(), g.boolean(), g.boolean()],
        |v| void(glColorMask(v.b(0), v.b(1), v.b(2), v.b(3))),
    ),
    s(
        "glAlphaFunc",
        2,
        |g| vec![g.e(FUNCS), g.unit()],
        |v| void(glAlphaFunc(v.u(0), v.f(1))),
    ),
    s(
        "glBlendFunc",
        4,
        |g| vec![g.e(BLEND), g.e(BLEND)],
        |v| void(glBlendFunc(v.u(0), v.u(1))),
    ),
    s(
        "glBlendColor",
        1,
        |g| vec![g.unit(), g.unit(), g.unit(), g.unit()],
        |v| void(glBlendColor(v.f(0), v.f(1), v.f(2), v.f(3))),
    ),
    s(
        "glBlendEquation",
        1,
        |g| vec![g.e(&[GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_MIN, GL_MAX])],
        |v| void(glBlendEquation(v.u(0))),
    ),
    s(
        "glStencilFunc",
        2,
        |g| vec![g.e(FUNCS), g.int(0, 255), g.count(255)],
        |v| void(glStencilFunc(v.u(0), v.i(1), v.u(2))),
    ),
    s(
        "glStencilFuncSeparate",
        1,
        |g| vec![g.e(FACES), g.e(FUNCS), g.int(0, 255), g.count(255)],
        |v| void(glStencilFuncSeparate(v.u(0), v.u(1), v.i(2), v.u(3))),
    ),
    s(
        "glStencilOp",
        2,
        |g| vec![g.e(STENCIL_OPS), g.e(STENCIL_OPS), g.e(STENCIL_OPS)],
        |v| void(glStencilOp(v.u(0), v.u(1), v.u(2))),
    ),
    s(
        "glStencilMask",
        1,
        |g| vec![g.count(255)],
        |v| void(glStencilMask(v.u(0))),
    ),
    s(
        "glLogicOp",
        2,
        |g| vec![g.e(LOGIC_OPS)],
        |v| void(glLogicOp(v.u(0))),
    ),
    s(
        "glDrawBuffer",
        1,
        |g| vec![g.e(DRAW_BUFFERS)],
        |v| void(glDrawBuffer(v.u(0))),
    ),
    s(
        "glReadBuffer",
        1,
        |g| vec![g.e(DRAW_BUFFERS)],
        |v| void(glReadBuffer(v.u(0))),
    ),
    s(
        "glAccum",
        2,
        |g| vec![g.e(ACCUM_OPS), g.f(-1.0, 2.0)],
        |v| void(glAccum(v.u(0), v.f(1))),
    ),
    s("glFlush", 2, |_| vec![], |_| void(glFlush())),
    s("glFinish", 2, |_| vec![], |_| void(glFinish())),
    // ---- pixels -------------------------------------------------------------------------
    s(
        "glPixelStorei",
        4,
        |g| {
            let p = g.e(PIXEL_STORE);
            let v = g.pixel_store_value(&p);
            vec![p, v]
        },
        |v| void(glPixelStorei(v.u(0), v.i(1))),
    ),
    s(
        "glPixelTransferf",
        2,
        |g| vec![g.e(PIXEL_TRANSFER), g.f(-2.0, 2.0)],
        |v| void(glPixelTransferf(v.u(0), v.f(1))),
    ),
    s(
        "glPixelZoom",
        2,
        |g| vec![g.f(-3.0, 3.0), g.f(-3.0, 3.0)],
        |v| void(glPixelZoom(v.f(0), v.f(1))),
    ),
    s(
        "glPixelMapfv",
        1,
        |g| vec![g.e(PIXEL_MAPS), g.e(&[1, 2, 8, 32, 3]), g.buf()],
        |v| void(unsafe { glPixelMapfv(v.u(0), v.i(1), v.p(2)) }),
    ),
    s(
        "glRasterPos3f",
        4,
        |g| vec![g.coord(), g.coord(), g.coord()],
        |v| void(glRasterPos3f(v.f(0), v.f(1), v.f(2))),
    ),
    s(
        "glWindowPos2f",
        2,
        |g| vec![g.f(-4.0, 40.0), g.f(-4.0, 40.0)],
        |v| void(glWindowPos2f(v.f(0), v.f(1))),
    ),
    s(
        "glDrawPixels",
        4,
        |g| {
            vec![
                g.count(16),
                g.count(16),
                g.e(FORMATS),
                g.e(PIXEL_TYPES),
                g.buf(),
            ]
        },
        |v| void(unsafe { glDrawPixels(v.i(0), v.i(1), v.u(2), v.u(3), v.p(4)) }),
    ),
    s(
        "glReadPixels",
        3,
        |g| {
            vec![
                g.int(-4, 40),
                g.int(-4, 40),
                g.count(16),
                g.count(16),
                g.e(FORMATS),
                g.e(PIXEL_TYPES),
                g.buf(),
            ]
        },
        |v| void(unsafe { glReadPixels(v.i(0), v.i(1), v.i(2), v.i(3), v.u(4), v.u(5), v.p(6)) }),
    ),
    s(
        "glCopyPixels",
        2,
        |g| {
            vec![
                g.int(-4, 40),
                g.int(-4, 40),
                g.count(32),
                g.count(32),
                g.e(COPY_TYPES),
            ]
        },
        |v| void(glCopyPixels(v.i(0), v.i(1), v.i(2), v.i(3), v.u(4))),
    ),
    s(
        "glBitmap",
        3,
        |g| {
            vec![
                g.count(32),
                g.count(32),
                g.coord(),
                g.coord(),
                g.f(-8.0, 8.0),
                g.f(-8.0, 8.0),
                g.buf(),
            ]
        },
        |v| void(unsafe { glBitmap(v.i(0), v.i(1), v.f(2), v.f(3), v.f(4), v.f(5), v.p(6)) }),
    ),
    // ---- vertex arrays ------------------------------------------------------------------
    s(
        "glVertexPointer",
        6,
        |g| {
            vec![
                g.e(&[2, 3, 4, 1]),
                g.e(ARRAY_TYPES),
                g.stride(&[0, 12, 16, 24, 32, 64]),
                g.buf(),
            ]
        },
        |v| void(glVertexPointer(v.i(0), v.u(1), v.i(2), v.p(3))),
    ),
    s(
        "glNormalPointer",
        4,
        |g| vec![g.e(ARRAY_TYPES), g.stride(&[0, 12, 24, 64]), g.buf()],
        |v| void(glNormalPointer(v.u(0), v.i(1), v.p(2))),
    ),
    s(
        "glColorPointer",
        4,
        |g| {
            vec![
                g.e(&[3, 4]),
                g.e(ARRAY_TYPES),
                g.stride(&[0, 16, 32]),
                g.buf(),
            ]
        },
        |v| void(glColorPointer(v.i(0), v.u(1), v.i(2), v.p(3))),
    ),
    s(
        "glTexCoordPointer",
        3,
        |g| {
            vec![
                g.e(&[1, 2, 3, 4]),
                g.e(ARRAY_TYPES),
                g.stride(&[0, 8, 32]),
                g.buf(),
            ]
        },
        |v| void(glTexCoordPointer(v.i(0), v.u(1), v.i(2), v.p(3))),
    ),
    s(
        "glIndexPointer",
        1,
        |g| vec![g.e(ARRAY_TYPES), g.stride(&[0, 4]), g.buf()],
        |v| void(glIndexPointer(v.u(0), v.i(1), v.p(2))),
    ),
    s(
        "glEdgeFlagPointer",
        1,
        |g| vec![g.stride(&[0, 1, 4]), g.buf()],
        |v| void(glEdgeFlagPointer(v.i(0), v.p(1))),
    ),
    s(
        "glInterleavedArrays",
        2,
        |g| vec![g.e(INTERLEAVED), g.stride(&[0, 64]), g.buf()],
        |v| void(glInterleavedArrays(v.u(0), v.i(1), v.p(2))),
    ),
    s(
        "glEnableClientState",
        6,
        |g| vec![g.e(CLIENT)],
        |v| void(glEnableClientState(v.u(0))),
    ),
    s(
        "glDisableClientState",
        3,
        |g| vec![g.e(CLIENT)],
        |v| void(glDisableClientState(v.u(0))),
    ),
    s(
        "glClientActiveTexture",
        1,
        |g| vec![g.e(&[GL_TEXTURE0, GL_TEXTURE1])],
        |v| void(glClientActiveTexture(v.u(0))),
    ),
    // first + count stay within the 64 elements every array holds.
    s(
        "glDrawArrays",
        8,
        |g| {
            let first = g.rng.range(0, 63);
            let count = if g.rng.percent(4) {
                -1
            } else {
                g.rng.range(0, 64 - first)
            };
            vec![g.e(PRIMS), Arg::Int(first), Arg::Int(count)]
        },
        |v| void(unsafe { glDrawArrays(v.u(0), v.i(1), v.i(2)) }),
    ),
    s(
        "glDrawElements",
        6,
        |g| {
            let t = g.e(INDEX_TYPES);
            let p = g.indices(&t);
            vec![g.e(PRIMS), g.count(64), t, p]
        },
        |v| void(unsafe { glDrawElements(v.u(0), v.i(1), v.u(2), v.p(3)) }),
    ),
    s(
        "glDrawRangeElements",
        2,
        |g| {
            let t = g.e(INDEX_TYPES);
            let p = g.indices(&t);
            vec![g.e(PRIMS), g.int(0, 10), g.int(0, 70), g.count(64), t, p]
        },
        |v| void(unsafe { glDrawRangeElements(v.u(0), v.u(1), v.u(2), v.i(3), v.u(4), v.p(5)) }),
    ),
    s(
        "glArrayElement",
        4,
        |g| vec![g.count(63)],
        |v| void(unsafe { glArrayElement(v.i(0)) }),
    ),
    s(
        "glMultiDrawArrays",
        1,
        |g| vec![g.e(PRIMS), g.ints(4, 0, 30), g.ints(4, 0, 30), g.count(4)],
        |v| void(unsafe { glMultiDrawArrays(v.u(0), v.p(1), v.p(2), v.i(3)) }),
    ),
    // ---- display lists ------------------------------------------------------------------
    s(
        "glNewList",
        3,
        |g| vec![g.int(1, 8), g.e(LIST_MODES)],
        |v| void(glNewList(v.u(0), v.u(1))),
    ),
    s("glEndList", 3, |_| vec![], |_| void(glEndList())),
    s(
        "glCallList",
        4,
        |g| vec![g.int(0, 9)],
        |v| void(glCallList(v.u(0))),
    ),
    s(
        "glCallLists",
        1,
        |g| vec![g.count(64), g.e(LIST_TYPES), g.buf()],
        |v| void(unsafe { glCallLists(v.i(0), v.u(1), v.p(2)) }),
    ),
    s(
        "glListBase",
        1,
        |g| vec![g.int(0, 8)],
        |v| void(glListBase(v.u(0))),
    ),
    s(
        "glGenLists",
        1,
        |g| vec![g.count(1000)],
        |v| glGenLists(v.i(0)) as u64,
    ),
    s(
        "glDeleteLists",
        1,
        |g| vec![g.int(0, 8), g.int(0, 1000)],
        |v| void(glDeleteLists(v.u(0), v.i(1))),
    ),
    s(
        "glIsList",
        1,
        |g| vec![g.int(0, 9)],
        |v| glIsList(v.u(0)) as u64,
    ),
    // ---- texturing ----------------------------------------------------------------------
    s(
        "glGenTextures",
        2,
        |g| vec![g.count(8), g.out(32)],
        |v| void(unsafe { glGenTextures(v.i(0), v.p(1)) }),
    ),
    s(
        "glBindTexture",
        4,
        |g| vec![g.e(TEX_TARGETS), g.int(0, 8)],
        |v| void(glBindTexture(v.u(0), v.u(1))),
    ),
    s(
        "glDeleteTextures",
        1,
        |g| vec![g.count(4), g.ints(4, 0, 8)],
        |v| void(unsafe { glDeleteTextures(v.i(0), v.p(1)) }),
    ),
    s(
        "glIsTexture",
        1,
        |g| vec![g.int(0, 9)],
        |v| glIsTexture(v.u(0)) as u64,
    ),
    s(
        "glTexImage1D",
        2,
        |g| {
            vec![
                g.e(&[GL_TEXTURE_1D, GL_PROXY_TEXTURE_1D]),
                g.int(0, 3),
                g.e(INTERNAL),
                g.size(&[1, 2, 4, 8, 16, 3]),
                g.e(&[0, 0, 1]),
                g.e(FORMATS),
                g.e(PIXEL_TYPES),
                g.buf(),
            ]
        },
        |v| {
            void(unsafe {
                glTexImage1D(
                    v.u(0),
                    v.i(1),
                    v.i(2),
                    v.i(3),
                    v.i(4),
                    v.u(5),
                    v.u(6),
                    v.p(7),
                )
            })
        },
    ),
    s(
        "glTexImage2D",
        5,
        |g| {
            vec![
                g.e(TEX2D_TARGETS),
                g.int(0, 4),
                g.e(INTERNAL),
                g.size(&[1, 2, 4, 8, 16, 5]),
                g.size(&[1, 2, 4, 8, 16, 3]),
                g.e(&[0, 0, 0, 1]),
                g.e(FORMATS),
                g.e(PIXEL_TYPES),
                g.buf(),
            ]
        },
        |v| {
            void(unsafe {
                glTexImage2D(
                    v.u(0),
                    v.i(1),
                    v.i(2),
                    v.i(3),
                    v.i(4),
                    v.i(5),
                    v.u(6),
                    v.u(7),
                    v.p(8),
                )
            })
        },
    ),
    s(
        "glTexImage3D",
        1,
        |g| {
            vec![
                g.e(&[GL_TEXTURE_3D, GL_PROXY_TEXTURE_3D]),
                g.int(0, 2),
                g.e(INTERNAL),
                g.size(&[1, 2, 4, 6]),
                g.size(&[1, 2, 4, 6]),
                g.size(&[1, 2, 4]),
                g.e(&[0, 0, 1]),
                g.e(FORMATS),
                g.e(PIXEL_TYPES),
                g.buf(),
            ]
        },
        |v| {
            void(unsafe {
                glTexImage3D(
                    v.u(0),
                    v.i(1),
                    v.i(2),
                    v.i(3),
                    v.i(4),
                    v.i(5),
                    v.i(6),
                    v.u(7),
                    v.u(8),
                    v.p(9),
                )
            })
        },
    ),
    s(
        "glTexSubImage2D",
        2,
        |g| {
            vec![
                g.e(TEX2D_TARGETS),
                g.int(0, 3),
                g.int(-2, 8),
                g.int(-2, 8),
                g.count(16),
                g.count(16),
                g.e(FORMATS),
                g.e(PIXEL_TYPES),
                g.buf(),
            ]
        },
        |v| {
            void(unsafe {
                glTexSubImage2D(
                    v.u(0),
                    v.i(1),
                    v.i(2),
                    v.i(3),
                    v.i(4),
                    v.i(5),
                    v.u(6),
                    v.u(7),
                    v.p(8),
                )
            })
        },
    ),
    s(
        "glCopyTexImage2D",
        1,
        |g| {
            vec![
                g.e(TEX2D_TARGETS),
                g.int(0, 2),
                g.e(INTERNAL),
                g.int(-4, 40),
                g.int(-4, 40),
                // Sizes drawn apart from enums: an enum's value as a width (2915) makes a
                // texture that glGetTexImage would then write past the fuzzer's buffers.
                g.size(&[1, 2, 8, 16, 5]),
                g.size(&[1, 4, 16, 3]),
                g.e(&[0, 0, 1]),
            ]
        },
        |v| {
            void(glCopyTexImage2D(
                v.u(0),
                v.i(1),
                v.u(2),
                v.i(3),
                v.i(4),
                v.i(5),
                v.i(6),
                v.i(7),
            ))
        },
    ),
    s(
        "glCopyTexSubImage2D",
        1,
        |g| {
            vec![
                g.e(TEX2D_TARGETS),
                g.int(0, 2),
                g.int(-2, 8),
                g.int(-2, 8),
                g.int(-4, 40),
                g.int(-4, 40),
                g.count(16),
                g.count(16),
            ]
        },
        |v| {
            void(glCopyTexSubImage2D(
                v.u(0),
                v.i(1),
                v.i(2),
                v.i(3),
                v.i(4),
                v.i(5),
                v.i(6),
                v.i(7),
            ))
        },
    ),
    s(
        "glGetTexImage",
        1,
        |g| {
            vec![
                g.e(TEX_TARGETS),
                g.int(0, 3),
                g.e(FORMATS),
                g.e(PIXEL_TYPES),
                g.buf(),
            ]
        },
        |v| void(unsafe { glGetTexImage(v.u(0), v.i(1), v.u(2), v.u(3), v.p(4)) }),
    ),
    s(
        "glGetTexLevelParameteriv",
        1,
        |g| {
            vec![
                g.e(TEX_TARGETS),
                g.int(0, 3),
                g.e(&[
                    GL_TEXTURE_WIDTH,
                    GL_TEXTURE_HEIGHT,
                    GL_TEXTURE_INTERNAL_FORMAT,
                    GL_TEXTURE_BORDER,
                    GL_TEXTURE_RED_SIZE,
                ]),
                g.out(64),
            ]
        },
        |v| void(unsafe { glGetTexLevelParameteriv(v.u(0), v.i(1), v.u(2), v.p(3)) }),
    ),
    s(
        "glTexParameteri",
        5,
        |g| vec![g.e(TEX_TARGETS), g.e(TEX_PARAMS), g.e(TEX_VALUES)],
        |v| void(glTexParameteri(v.u(0), v.u(1), v.i(2))),
    ),
    s(
        "glTexParameterfv",
        1,
        |g| vec![g.e(TEX_TARGETS), g.e(TEX_PARAMS), g.floats(4)],
        |v| void(unsafe { glTexParameterfv(v.u(0), v.u(1), v.p(2)) }),
    ),
    s(
        "glTexEnvi",
        4,
        |g| vec![g.e(ENV_TARGETS), g.e(ENV_PNAMES), g.e(ENV_VALUES)],
        |v| void(glTexEnvi(v.u(0), v.u(1), v.i(2))),
    ),
    s(
        "glTexEnvfv",
        1,
        |g| vec![g.e(ENV_TARGETS), g.e(ENV_PNAMES), g.floats(4)],
        |v| void(unsafe { glTexEnvfv(v.u(0), v.u(1), v.p(2)) }),
    ),
    s(
        "glTexGeni",
        2,
        |g| vec![g.e(TEXGEN_COORDS), g.e(TEXGEN_PNAMES), g.e(TEXGEN_MODES)],
        |v| void(glTexGeni(v.u(0), v.u(1), v.i(2))),
    ),
    s(
        "glTexGenfv",
        1,
        |g| vec![g.e(TEXGEN_COORDS), g.e(TEXGEN_PNAMES), g.floats(4)],
        |v| void(unsafe { glTexGenfv(v.u(0), v.u(1), v.p(2)) }),
    ),
    s(
        "glActiveTexture",
        2,
        |g| vec![g.e(&[GL_TEXTURE0, GL_TEXTURE1, GL_TEXTURE3])],
        |v| void(glActiveTexture(v.u(0))),
    ),
    s(
        "glPrioritizeTextures",
        1,
        |g| vec![g.count(2), g.ints(2, 0, 8), g.floats(2)],
        |v| void(unsafe { glPrioritizeTextures(v.i(0), v.p(1), v.p(2)) }),
    ),
    // ---- evaluators ---------------------------------------------------------------------
    s(
        "glMap1f",
        2,
        |g| {
            vec![
                g.e(MAP1),
                g.coord(),
                g.coord(),
                g.stride(&[3, 4, 8, 2]),
                g.e(&[1, 2, 4, 8, 40]),
                g.buf(),
            ]
        },
        |v| void(unsafe { glMap1f(v.u(0), v.f(1), v.f(2), v.i(3), v.i(4), v.p(5)) }),
    ),
    s(
        "glMap2f",
        2,
        |g| {
            vec![
                g.e(MAP2),
                g.coord(),
                g.coord(),
                g.stride(&[3, 4, 12, 16]),
                g.e(&[1, 2, 4]),
                g.coord(),
                g.coord(),
                g.stride(&[3, 12, 48, 64]),
                g.e(&[1, 2, 4, 40]),
                g.buf(),
            ]
        },
        |v| {
            let points = v.p::<f32>(9);
            void(unsafe {
                glMap2f(
                    v.u(0),
                    v.f(1),
                    v.f(2),
                    v.i(3),
                    v.i(4),
                    v.f(5),
                    v.f(6),
                    v.i(7),
                    v.i(8),
                    points,
                )
            })
        },
    ),
    s(
        "glMapGrid1f",
        1,
        |g| vec![g.int(0, 32), g.coord(), g.coord()],
        |v| void(glMapGrid1f(v.i(0), v.f(1), v.f(2))),
    ),
    s(
        "glMapGrid2f",
        1,
        |g| {
            vec![
                g.int(0, 16),
                g.coord(),
                g.coord(),
                g.int(0, 16),
                g.coord(),
                g.coord(),
            ]
        },
        |v| void(glMapGrid2f(v.i(0), v.f(1), v.f(2), v.i(3), v.f(4), v.f(5))),
    ),
    // Mesh ranges are grid indices (negative ones too); a range of 2^31 is a real request for
    // 2^31 points, so the fuzzer keeps them small.
    s(
        "glEvalMesh1",
        1,
        |g| vec![g.e(&[GL_POINT, GL_LINE]), mesh(g), mesh(g)],
        |v| void(glEvalMesh1(v.u(0), v.i(1), v.i(2))),
    ),
    s(
        "glEvalMesh2",
        1,
        |g| vec![g.e(POLY_MODES), mesh(g), mesh(g), mesh(g), mesh(g)],
        |v| void(glEvalMesh2(v.u(0), v.i(1), v.i(2), v.i(3), v.i(4))),
    ),
    s(
        "glEvalCoord2f",
        2,
        |g| vec![g.coord(), g.coord()],
        |v| void(glEvalCoord2f(v.f(0), v.f(1))),
    ),
    s(
        "glEvalPoint1",
        1,
        |g| vec![g.int(-2, 40)],
        |v| void(glEvalPoint1(v.i(0))),
    ),
    // ---- selection, feedback, queries -------------------------------------------------------
    s(
        "glSelectBuffer",
        1,
        |g| {
            let n = g.rng.range(0, 64);
            vec![Arg::Int(n), g.out(n as usize * 4)]
        },
        |v| void(unsafe { glSelectBuffer(v.i(0), v.p(1)) }),
    ),
    s(
        "glFeedbackBuffer",
        1,
        |g| {
            let n = g.rng.range(0, 256);
            vec![Arg::Int(n), g.e(FEEDBACK_TYPES), g.out(n as usize * 4)]
        },
        |v| void(unsafe { glFeedbackBuffer(v.i(0), v.u(1), v.p(2)) }),
    ),
    s(
        "glRenderMode",
        2,
        |g| vec![g.e(RENDER_MODES)],
        |v| glRenderMode(v.u(0)) as u64,
    ),
    s("glInitNames", 1, |_| vec![], |_| void(glInitNames())),
    s(
        "glPushName",
        2,
        |g| vec![g.int(0, 100)],
        |v| void(glPushName(v.u(0))),
    ),
    s("glPopName", 2, |_| vec![], |_| void(glPopName())),
    s(
        "glLoadName",
        2,
        |g| vec![g.int(0, 100)],
        |v| void(glLoadName(v.u(0))),
    ),
    s(
        "glPassThrough",
        1,
        |g| vec![g.coord()],
        |v| void(glPassThrough(v.f(0))),
    ),
    s(
        "glGenQueries",
        1,
        |g| vec![g.count(4), g.out(16)],
        |v| void(unsafe { glGenQueries(v.i(0), v.p(1)) }),
    ),
    s(
        "glBeginQuery",
        1,
        |g| vec![g.e(&[GL_SAMPLES_PASSED]), g.int(0, 4)],
        |v| void(glBeginQuery(v.u(0), v.u(1))),
    ),
    s(
        "glEndQuery",
        1,
        |g| vec![g.e(&[GL_SAMPLES_PASSED])],
        |v| void(glEndQuery(v.u(0))),
    ),
    s(
        "glGetQueryObjectuiv",
        1,
        |g| vec![g.int(0, 4), g.e(QUERY_PNAMES), g.out(8)],
        |v| void(unsafe { glGetQueryObjectuiv(v.u(0), v.u(1), v.p(2)) }),
    ),
    // ---- GLU ----------------------------------------------------------------------------------
    s(
        "gluPerspective",
        2,
        |g| {
            vec![
                g.f(1.0, 179.0),
                g.f(0.1, 3.0),
                g.f(0.0, 2.0),
                g.f(1.0, 50.0),
            ]
        },
        |v| void(gluPerspective(v.d(0), v.d(1), v.d(2), v.d(3))),
    ),
    s(
        "gluLookAt",
        2,
        |g| (0..9).map(|_| g.coord()).collect(),
        |v| {
            void(gluLookAt(
                v.d(0),
                v.d(1),
                v.d(2),
                v.d(3),
                v.d(4),
                v.d(5),
                v.d(6),
                v.d(7),
                v.d(8),
            ))
        },
    ),
    s(
        "gluOrtho2D",
        1,
        |g| vec![g.coord(), g.coord(), g.coord(), g.coord()],
        |v| void(gluOrtho2D(v.d(0), v.d(1), v.d(2), v.d(3))),
    ),
    s(
        "gluPickMatrix",
        1,
        |g| {
            vec![
                g.f(0.0, 32.0),
                g.f(0.0, 32.0),
                g.f(0.0, 8.0),
                g.f(0.0, 8.0),
                g.ints(4, -4, 40),
            ]
        },
        |v| void(unsafe { gluPickMatrix(v.d(0), v.d(1), v.d(2), v.d(3), v.p(4)) }),
    ),
    s(
        "gluProject",
        1,
        |g| {
            vec![
                g.coord(),
                g.coord(),
                g.coord(),
                g.doubles(16),
                g.doubles(16),
                g.ints(4, -4, 40),
                g.out(8),
                g.out(8),
                g.out(8),
            ]
        },
        |v| unsafe {
            gluProject(
                v.d(0),
                v.d(1),
                v.d(2),
                v.p(3),
                v.p(4),
                v.p(5),
                v.p(6),
                v.p(7),
                v.p(8),
            ) as u64
        },
    ),
    s(
        "gluUnProject",
        1,
        |g| {
            vec![
                g.coord(),
                g.coord(),
                g.coord(),
                g.doubles(16),
                g.doubles(16),
                g.ints(4, -4, 40),
                g.out(8),
                g.out(8),
                g.out(8),
            ]
        },
        |v| unsafe {
            gluUnProject(
                v.d(0),
                v.d(1),
                v.d(2),
                v.p(3),
                v.p(4),
                v.p(5),
                v.p(6),
                v.p(7),
                v.p(8),
            ) as u64
        },
    ),
    s(
        "gluSphere",
        3,
        |g| vec![Arg::Quadric, g.coord(), g.count(24), g.count(24)],
        |v| void(unsafe { gluSphere(v.quadric, v.d(1), v.i(2), v.i(3)) }),
    ),
    s(
        "gluCylinder",
        2,
        |g| {
            vec![
                Arg::Quadric,
                g.coord(),
                g.coord(),
                g.coord(),
                g.count(24),
                g.count(8),
            ]
        },
        |v| void(unsafe { gluCylinder(v.quadric, v.d(1), v.d(2), v.d(3), v.i(4), v.i(5)) }),
    ),
    s(
        "gluDisk",
        1,
        |g| vec![Arg::Quadric, g.coord(), g.coord(), g.count(24), g.count(8)],
        |v| void(unsafe { gluDisk(v.quadric, v.d(1), v.d(2), v.i(3), v.i(4)) }),
    ),
    s(
        "gluPartialDisk",
        1,
        |g| {
            vec![
                Arg::Quadric,
                g.coord(),
                g.coord(),
                g.count(24),
                g.count(8),
                g.f(-360.0, 360.0),
                g.f(-400.0, 400.0),
            ]
        },
        |v| {
            void(unsafe {
                gluPartialDisk(v.quadric, v.d(1), v.d(2), v.i(3), v.i(4), v.d(5), v.d(6))
            })
        },
    ),
    s(
        "gluQuadricDrawStyle",
        1,
        |g| vec![Arg::Quadric, g.e(GLU_STYLES)],
        |v| void(unsafe { gluQuadricDrawStyle(v.quadric, v.u(1)) }),
    ),
    s(
        "gluQuadricNormals",
        1,
        |g| vec![Arg::Quadric, g.e(GLU_NORMALS)],
        |v| void(unsafe { gluQuadricNormals(v.quadric, v.u(1)) }),
    ),
    s(
        "gluQuadricOrientation",
        1,
        |g| vec![Arg::Quadric, g.e(GLU_ORIENT)],
        |v| void(unsafe { gluQuadricOrientation(v.quadric, v.u(1)) }),
    ),
    s(
        "gluQuadricTexture",
        1,
        |g| vec![Arg::Quadric, g.boolean()],
        |v| void(unsafe { gluQuadricTexture(v.quadric, v.b(1)) }),
    ),
    s(
        "gluBuild2DMipmaps",
        1,
        |g| {
            vec![
                g.e(&[GL_TEXTURE_2D]),
                g.e(INTERNAL),
                g.count(32),
                g.count(32),
                g.e(FORMATS),
                g.e(PIXEL_TYPES),
                g.buf(),
            ]
        },
        |v| unsafe {
            gluBuild2DMipmaps(v.u(0), v.i(1), v.i(2), v.i(3), v.u(4), v.u(5), v.p(6)) as u64
        },
    ),
    s(
        "gluScaleImage",
        1,
        |g| {
            vec![
                g.e(FORMATS),
                g.count(32),
                g.count(32),
                g.e(PIXEL_TYPES),
                g.buf(),
                g.count(32),
                g.count(32),
                g.e(PIXEL_TYPES),
                g.buf(),
            ]
        },
        |v| unsafe {
            gluScaleImage(
                v.u(0),
                v.i(1),
                v.i(2),
                v.u(3),
                v.p(4),
                v.i(5),
                v.i(6),
                v.u(7),
                v.p(8),
            ) as u64
        },
    ),
    s(
        "gluErrorString",
        1,
        |g| vec![g.e(GLU_ERRORS)],
        |v| !gluErrorString(v.u(0)).is_null() as u64,
    ),
    s(
        "gluTessBeginPolygon",
        2,
        |_| vec![Arg::Tess, Arg::Null],
        |v| void(unsafe { gluTessBeginPolygon(v.tess, std::ptr::null_mut()) }),
    ),
    s(
        "gluTessBeginContour",
        2,
        |_| vec![Arg::Tess],
        |v| void(unsafe { gluTessBeginContour(v.tess) }),
    ),
    s(
        "gluTessVertex",
        8,
        |g| {
            let d = g.doubles(3);
            vec![Arg::Tess, d.clone(), d]
        },
        |v| void(unsafe { gluTessVertex(v.tess, v.p(1), v.p(2)) }),
    ),
    s(
        "gluTessEndContour",
        2,
        |_| vec![Arg::Tess],
        |v| void(unsafe { gluTessEndContour(v.tess) }),
    ),
    s(
        "gluTessEndPolygon",
        2,
        |_| vec![Arg::Tess],
        |v| void(unsafe { gluTessEndPolygon(v.tess) }),
    ),
    s(
        "gluTessProperty",
        1,
        |g| {
            vec![
                Arg::Tess,
                g.e(GLU_TESS_PROPS),
                g.e(&[
                    GLU_TESS_WINDING_ODD,
                    GLU_TESS_WINDING_NONZERO,
                    GLU_TESS_WINDING_ABS_GEQ_TWO,
                    0,
                    1,
                ]),
            ]
        },
        |v| void(unsafe { gluTessProperty(v.tess, v.u(1), v.d(2)) }),
    ),
    s(
        "gluNextContour",
        1,
        |g| vec![Arg::Tess, g.e(&[GLU_EXTERIOR, GLU_INTERIOR, GLU_UNKNOWN])],
        |v| void(unsafe { gluNextContour(v.tess, v.u(1)) }),
    ),
    // ---- GLUT drawing and text ---------------------------------------------------------------
    s(
        "glutSolidTeapot",
        1,
        |g| vec![g.coord()],
        |v| void(glutSolidTeapot(v.d(0))),
    ),
    s(
        "glutWireCube",
        1,
        |g| vec![g.coord()],
        |v| void(glutWireCube(v.d(0))),
    ),
    s(
        "glutSolidSphere",
        1,
        |g| vec![g.coord(), g.count(24), g.count(24)],
        |v| void(glutSolidSphere(v.d(0), v.i(1), v.i(2))),
    ),
    s(
        "glutSolidTorus",
        1,
        |g| vec![g.coord(), g.coord(), g.count(24), g.count(24)],
        |v| void(glutSolidTorus(v.d(0), v.d(1), v.i(2), v.i(3))),
    ),
    s(
        "glutWireCone",
        1,
        |g| vec![g.coord(), g.coord(), g.count(24), g.count(8)],
        |v| void(glutWireCone(v.d(0), v.d(1), v.i(2), v.i(3))),
    ),
    // glutGet's value is not hashed: GLUT_ELAPSED_TIME and the like are not deterministic.
    s(
        "glutGet",
        1,
        |g| vec![g.e(GLUT_GETS)],
        |v| {
            glutGet(v.u(0));
            0
        },
    ),
    s(
        "glutSolidIcosahedron",
        1,
        |_| vec![],
        |_| void(glutSolidIcosahedron()),
    ),
    s(
        "glutBitmapCharacter",
        2,
        |g| vec![g.font(), g.int(0, 300)],
        |v| void(glutBitmapCharacter(font_of(v, 0), v.i(1))),
    ),
    s(
        "glutStrokeCharacter",
        2,
        |g| vec![g.font(), g.int(0, 300)],
        |v| void(glutStrokeCharacter(font_of(v, 0), v.i(1))),
    ),
    s(
        "glutBitmapString",
        1,
        |g| vec![g.font(), g.text()],
        |v| void(unsafe { glutBitmapString(font_of(v, 0), v.p(1)) }),
    ),
    s(
        "glutStrokeLength",
        1,
        |g| vec![g.font(), g.text()],
        |v| unsafe { glutStrokeLength(font_of(v, 0), v.p(1)) as u64 },
    ),
    s(
        "glutBitmapWidth",
        1,
        |g| vec![g.font(), g.int(0, 300)],
        |v| glutBitmapWidth(font_of(v, 0), v.i(1)) as u64,
    ),
    // ---- OSMesa -------------------------------------------------------------------------------
    s(
        "OSMesaGetColorBuffer",
        1,
        |g| vec![g.scratch(4), g.scratch(4), g.scratch(4), g.scratch(8)],
        |v| {
            void(unsafe {
                OSMesaGetColorBuffer(v.ctx, v.p(0), v.p(1), v.p(2), v.p(3));
            })
        },
    ),
    s(
        "OSMesaGetDepthBuffer",
        1,
        |g| vec![g.scratch(4), g.scratch(4), g.scratch(4), g.scratch(8)],
        |v| {
            void(unsafe {
                OSMesaGetDepthBuffer(v.ctx, v.p(0), v.p(1), v.p(2), v.p(3));
            })
        },
    ),
    // A row length beyond the width would claim a larger buffer than the fuzzer's.
    s(
        "OSMesaPixelStore",
        1,
        |g| {
            vec![
                g.e(&[OSMESA_Y_UP, OSMESA_ROW_LENGTH]),
                Arg::Int(g.rng.range(0, 1)),
            ]
        },
        |v| void(OSMesaPixelStore(v.i(0), v.i(1))),
    ),
    s(
        "OSMesaGetIntegerv",
        1,
        |g| vec![g.e(OSMESA_PNAMES), g.out(8)],
        |v| void(unsafe { OSMesaGetIntegerv(v.i(0), v.p(1)) }),
    ),
    s(
        "OSMesaMakeCurrent",
        1,
        |g| {
            let (w, h) = (g.rng.range(1, 48), g.rng.range(1, 48));
            vec![Arg::Frame(w, h), Arg::Int(w), Arg::Int(h)]
        },
        |v| unsafe { OSMesaMakeCurrent(v.ctx, v.p(0), GL_UNSIGNED_BYTE, v.i(1), v.i(2)) as u64 },
    ),
];

fn mesh(g: &mut Gen) -> Arg {
    Arg::Int(g.rng.range(-4, 24))
}

fn font_of(v: &V, k: usize) -> *mut c_void {
    v.p(k)
}
