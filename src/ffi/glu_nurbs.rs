//! The GLU NURBS entry points: the GLUnurbs handle, the C arrays of knots and strided
//! control points read into checked values, and the two places results go — GL's
//! evaluators (GLU_NURBS_RENDERER: glMap1f/glMap2f per Bézier piece, glEvalCoord per
//! vertex, inside glPushAttrib(GL_EVAL_BIT)) or the application's GLU 1.3 callbacks
//! (GLU_NURBS_TESSELLATOR). The work is in `crate::glu::nurbs`.
#![allow(non_snake_case)]

use libc::c_void;

use super::boundary::{c_slice, guard, read_array, with_handle, write_out};
use super::glu_tess::cast;
use super::types::*;
use crate::gl::*;
use crate::glu::nurbs::evaluate::evaluate;
use crate::glu::nurbs::{
    control_count, Knots, MapType, NurbsError, NurbsRenderer, NurbsSink, PatchMap, SamplingMatrices,
};

type PtrFn = extern "C" fn(*mut GLfloat);
type PtrDataFn = extern "C" fn(*mut GLfloat, *mut c_void);

/// The callbacks of gluNurbsCallback; a _DATA one is called instead of its plain one.
#[derive(Clone, Copy, Default)]
struct Callbacks {
    error: Option<extern "C" fn(GLenum)>,
    begin: Option<extern "C" fn(GLenum)>,
    begin_data: Option<extern "C" fn(GLenum, *mut c_void)>,
    vertex: Option<PtrFn>,
    vertex_data: Option<PtrDataFn>,
    normal: Option<PtrFn>,
    normal_data: Option<PtrDataFn>,
    color: Option<PtrFn>,
    color_data: Option<PtrDataFn>,
    tex_coord: Option<PtrFn>,
    tex_coord_data: Option<PtrDataFn>,
    end: Option<extern "C" fn()>,
    end_data: Option<extern "C" fn(*mut c_void)>,
}

/// A NURBS renderer handle (`GLUnurbs *` in C).
pub struct GLUnurbs {
    renderer: NurbsRenderer,
    callbacks: Callbacks,
    user_data: *mut c_void,
}

/// Where one call's results go.
struct Sink {
    cb: Callbacks,
    data: *mut c_void,
    tessellator: bool,
    maps: Vec<PatchMap>,
}

fn call_ptr(plain: Option<PtrFn>, with: Option<PtrDataFn>, values: &mut [f32], data: *mut c_void) {
    match (with, plain) {
        (Some(f), _) => f(values.as_mut_ptr(), data),
        (None, Some(f)) => f(values.as_mut_ptr()),
        _ => {}
    }
}

/// GL_MAP1_* targets are 0x0D90–0x0D98; the rest of a piece's targets are GL_MAP2_*.
fn is_curve_target(target: u32) -> bool {
    (GL_MAP1_COLOR_4..=GL_MAP1_VERTEX_4).contains(&target)
}

impl NurbsSink for Sink {
    fn error(&mut self, code: u32) {
        if let Some(f) = self.cb.error {
            f(code);
        }
    }
    fn patch(&mut self, maps: &[PatchMap]) {
        self.maps = maps.to_vec();
        if self.tessellator {
            return;
        }
        let curve = maps.first().is_some_and(|m| is_curve_target(m.map.target));
        let family = if curve {
            GL_MAP1_COLOR_4..=GL_MAP1_VERTEX_4
        } else {
            GL_MAP2_COLOR_4..=GL_MAP2_VERTEX_4
        };
        // Only this piece's maps: an application's own enabled map would override ours.
        for target in family {
            if maps.iter().all(|m| m.map.target != target) {
                super::glDisable(target);
            }
        }
        for m in maps {
            let p = &m.piece;
            let points: Vec<f32> = p.points.iter().map(|&x| x as f32).collect();
            let ([u1, u2], [v1, v2]) = (p.rect[0], p.rect[1]);
            let dim = p.dim as GLint;
            // SAFETY: orders[0] · orders[1] points of `dim` floats, in glMap's layout.
            unsafe {
                if curve {
                    super::glMap1f(
                        m.map.target,
                        u1 as f32,
                        u2 as f32,
                        dim,
                        p.orders[0] as GLint,
                        points.as_ptr(),
                    );
                } else {
                    super::glMap2f(
                        m.map.target,
                        u1 as f32,
                        u2 as f32,
                        dim * p.orders[1] as GLint,
                        p.orders[0] as GLint,
                        v1 as f32,
                        v2 as f32,
                        dim,
                        p.orders[1] as GLint,
                        points.as_ptr(),
                    );
                }
            }
            super::glEnable(m.map.target);
        }
    }
    fn begin(&mut self, mode: u32) {
        if !self.tessellator {
            return super::glBegin(mode);
        }
        match (self.cb.begin_data, self.cb.begin) {
            (Some(f), _) => f(mode, self.data),
            (None, Some(f)) => f(mode),
            _ => {}
        }
    }
    fn vertex(&mut self, uv: [f64; 2]) {
        let curve = self
            .maps
            .first()
            .is_some_and(|m| is_curve_target(m.map.target));
        if !self.tessellator {
            return if curve {
                super::glEvalCoord1f(uv[0] as f32)
            } else {
                super::glEvalCoord2f(uv[0] as f32, uv[1] as f32)
            };
        }
        let e = evaluate(&self.maps, uv, !curve);
        let cb = self.cb;
        if let Some(mut n) = e.normal {
            call_ptr(cb.normal, cb.normal_data, &mut n, self.data);
        }
        if let Some(mut c) = e.color {
            call_ptr(cb.color, cb.color_data, &mut c, self.data);
        }
        if let Some((mut t, _)) = e.tex_coord {
            call_ptr(cb.tex_coord, cb.tex_coord_data, &mut t, self.data);
        }
        let mut p = e.position;
        call_ptr(cb.vertex, cb.vertex_data, &mut p, self.data);
    }
    fn end(&mut self) {
        if !self.tessellator {
            return super::glEnd();
        }
        match (self.cb.end_data, self.cb.end) {
            (Some(f), _) => f(self.data),
            (None, Some(f)) => f(),
            _ => {}
        }
    }
}

/// Runs `f` on the handle with its sink; a NULL handle does nothing.
unsafe fn with_nurbs(
    name: &str,
    nurb: *mut GLUnurbs,
    f: impl FnOnce(&mut NurbsRenderer, &mut Sink),
) {
    // SAFETY: a handle from gluNewNurbsRenderer, not yet deleted (the caller's contract).
    unsafe {
        with_handle(name, nurb, |n| {
            let mut sink = Sink {
                cb: n.callbacks,
                data: n.user_data,
                tessellator: n.renderer.properties.tessellator_mode,
                maps: Vec::new(),
            };
            f(&mut n.renderer, &mut sink);
        })
    }
}

/// The current GL matrices and viewport, for GLU_AUTO_LOAD_MATRIX.
fn gl_matrices() -> SamplingMatrices {
    let (mut model, mut proj, mut view) = ([0.0f32; 16], [0.0f32; 16], [0i32; 4]);
    // SAFETY: 16, 16 and 4 values.
    unsafe {
        super::glGetFloatv(GL_MODELVIEW_MATRIX, model.as_mut_ptr());
        super::glGetFloatv(GL_PROJECTION_MATRIX, proj.as_mut_ptr());
        super::glGetIntegerv(GL_VIEWPORT, view.as_mut_ptr());
    }
    SamplingMatrices {
        model: model.map(f64::from),
        projection: proj.map(f64::from),
        viewport: view.map(f64::from),
    }
}

/// Draws with the GL state saved around it (renderer mode changes maps and enables).
fn drawing(sink: &mut Sink, f: impl FnOnce(&mut Sink)) {
    let gl = !sink.tessellator;
    if gl {
        super::glPushAttrib(GL_EVAL_BIT);
    }
    f(sink);
    if gl {
        super::glPopAttrib();
    }
}

/// `count` strided points of `dim` floats: point i at `data[i · stride]`.
unsafe fn read_points(
    data: *const GLfloat,
    offsets: impl Iterator<Item = usize> + Clone,
    dim: usize,
) -> Result<Vec<f64>, NurbsError> {
    let len = offsets.clone().max().map_or(0, |m| m + dim);
    // SAFETY: the caller's contract: the array holds every point the strides reach.
    let all = unsafe { c_slice(data, len) }.map_err(|_| NurbsError::NULL_POINTER)?;
    Ok(offsets
        .flat_map(|o| all[o..o + dim].iter().map(|&x| x as f64))
        .collect())
}

unsafe fn read_knots(
    knots: *const GLfloat,
    count: usize,
    order: usize,
) -> Result<Knots, NurbsError> {
    // SAFETY: the caller's contract: `count` knots.
    let t = unsafe { c_slice(knots, count) }.map_err(|_| NurbsError::NULL_POINTER)?;
    Knots::new(t.iter().map(|&k| k as f64).collect(), order)
}

#[no_mangle]
pub extern "C" fn gluNewNurbsRenderer() -> *mut GLUnurbs {
    guard("gluNewNurbsRenderer", || {
        Box::into_raw(Box::new(GLUnurbs {
            renderer: NurbsRenderer::default(),
            callbacks: Callbacks::default(),
            user_data: std::ptr::null_mut(),
        }))
    })
}

#[no_mangle]
pub unsafe extern "C" fn gluDeleteNurbsRenderer(nurb: *mut GLUnurbs) {
    guard("gluDeleteNurbsRenderer", || {
        if !nurb.is_null() {
            // SAFETY: from gluNewNurbsRenderer's Box::into_raw, deleted once.
            drop(unsafe { Box::from_raw(nurb) });
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn gluNurbsProperty(nurb: *mut GLUnurbs, property: GLenum, value: GLfloat) {
    unsafe {
        with_nurbs("gluNurbsProperty", nurb, |r, sink| {
            r.set_property(property, value, sink)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn gluGetNurbsProperty(
    nurb: *mut GLUnurbs,
    property: GLenum,
    data: *mut GLfloat,
) {
    unsafe {
        with_nurbs("gluGetNurbsProperty", nurb, |r, sink| {
            if let Some(v) = r.property(property, sink) {
                // SAFETY: one float, or NULL (nothing written).
                write_out(data, &[v]);
            }
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn gluLoadSamplingMatrices(
    nurb: *mut GLUnurbs,
    model: *const GLfloat,
    perspective: *const GLfloat,
    view: *const GLint,
) {
    // SAFETY: 16, 16 and 4 values, or NULL (the call is ignored).
    let read = unsafe {
        (
            read_array::<GLfloat, 16>(model),
            read_array::<GLfloat, 16>(perspective),
            read_array::<GLint, 4>(view),
        )
    };
    unsafe {
        with_nurbs("gluLoadSamplingMatrices", nurb, |r, sink| match read {
            (Some(m), Some(p), Some(v)) => {
                r.loaded = SamplingMatrices {
                    model: m.map(f64::from),
                    projection: p.map(f64::from),
                    viewport: v.map(f64::from),
                }
            }
            _ => sink.error(NurbsError::NULL_POINTER.code()),
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn gluNurbsCallback(
    nurb: *mut GLUnurbs,
    which: GLenum,
    callback: Option<extern "C" fn()>,
) {
    guard("gluNurbsCallback", || {
        if nurb.is_null() {
            return;
        }
        // SAFETY: a live handle (the C API's contract).
        let n = unsafe { &mut *nurb };
        let c = &mut n.callbacks;
        // SAFETY: GLU's contract: the function has the signature `which` names.
        unsafe {
            match which {
                GLU_NURBS_ERROR => c.error = cast(callback),
                GLU_NURBS_BEGIN => c.begin = cast(callback),
                GLU_NURBS_BEGIN_DATA => c.begin_data = cast(callback),
                GLU_NURBS_VERTEX => c.vertex = cast(callback),
                GLU_NURBS_VERTEX_DATA => c.vertex_data = cast(callback),
                GLU_NURBS_NORMAL => c.normal = cast(callback),
                GLU_NURBS_NORMAL_DATA => c.normal_data = cast(callback),
                GLU_NURBS_COLOR => c.color = cast(callback),
                GLU_NURBS_COLOR_DATA => c.color_data = cast(callback),
                GLU_NURBS_TEXTURE_COORD => c.tex_coord = cast(callback),
                GLU_NURBS_TEXTURE_COORD_DATA => c.tex_coord_data = cast(callback),
                GLU_NURBS_END => c.end = callback,
                GLU_NURBS_END_DATA => c.end_data = cast(callback),
                _ => {
                    if let Some(f) = c.error {
                        f(GLU_INVALID_ENUM);
                    }
                }
            }
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn gluNurbsCallbackData(nurb: *mut GLUnurbs, data: *mut c_void) {
    guard("gluNurbsCallbackData", || {
        if !nurb.is_null() {
            // SAFETY: a live handle.
            unsafe { (*nurb).user_data = data };
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn gluNurbsCallbackDataEXT(nurb: *mut GLUnurbs, data: *mut c_void) {
    unsafe { gluNurbsCallbackData(nurb, data) }
}

#[no_mangle]
pub unsafe extern "C" fn gluBeginCurve(nurb: *mut GLUnurbs) {
    unsafe { with_nurbs("gluBeginCurve", nurb, |r, sink| r.begin_curve(sink)) }
}

#[no_mangle]
pub unsafe extern "C" fn gluEndCurve(nurb: *mut GLUnurbs) {
    unsafe {
        with_nurbs("gluEndCurve", nurb, |r, sink| {
            let m = if r.properties.auto_load_matrix {
                gl_matrices()
            } else {
                r.loaded
            };
            drawing(sink, |sink| r.end_curve(m, sink));
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn gluNurbsCurve(
    nurb: *mut GLUnurbs,
    knot_count: GLint,
    knots: *mut GLfloat,
    stride: GLint,
    control: *mut GLfloat,
    order: GLint,
    type_: GLenum,
) {
    unsafe {
        with_nurbs("gluNurbsCurve", nurb, |r, sink| {
            let read = || -> Result<(MapType, Knots, Vec<f64>), NurbsError> {
                let n = control_count(knot_count, order, stride)?;
                if knots.is_null() || control.is_null() {
                    return Err(NurbsError::NULL_POINTER);
                }
                let map = MapType::curve(type_).ok_or(NurbsError::TYPE)?;
                // SAFETY: knot_count knots and n strided points (the C API's contract).
                let k = read_knots(knots, knot_count as usize, order as usize)?;
                let stride = stride as usize;
                let points = read_points(control, (0..n).map(|i| i * stride), map.dim)?;
                Ok((map, k, points))
            };
            match read() {
                Ok((map, k, points)) => r.nurbs_curve(map, k, points, sink),
                Err(e) => sink.error(e.code()),
            }
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn gluBeginSurface(nurb: *mut GLUnurbs) {
    unsafe { with_nurbs("gluBeginSurface", nurb, |r, sink| r.begin_surface(sink)) }
}

#[no_mangle]
pub unsafe extern "C" fn gluEndSurface(nurb: *mut GLUnurbs) {
    unsafe {
        with_nurbs("gluEndSurface", nurb, |r, sink| {
            let m = if r.properties.auto_load_matrix {
                gl_matrices()
            } else {
                r.loaded
            };
            drawing(sink, |sink| r.end_surface(m, sink));
        })
    }
}

#[no_mangle]
#[allow(clippy::too_many_arguments)] // gluNurbsSurface's own signature
pub unsafe extern "C" fn gluNurbsSurface(
    nurb: *mut GLUnurbs,
    s_knot_count: GLint,
    s_knots: *mut GLfloat,
    t_knot_count: GLint,
    t_knots: *mut GLfloat,
    s_stride: GLint,
    t_stride: GLint,
    control: *mut GLfloat,
    s_order: GLint,
    t_order: GLint,
    type_: GLenum,
) {
    unsafe {
        with_nurbs("gluNurbsSurface", nurb, |r, sink| {
            let read = || -> Result<(MapType, [Knots; 2], Vec<f64>), NurbsError> {
                let ns = control_count(s_knot_count, s_order, s_stride)?;
                let nt = control_count(t_knot_count, t_order, t_stride)?;
                if s_knots.is_null() || t_knots.is_null() || control.is_null() {
                    return Err(NurbsError::NULL_POINTER);
                }
                let map = MapType::surface(type_).ok_or(NurbsError::TYPE)?;
                // SAFETY: the knots and strided points the counts say (the C API's contract).
                let ks = read_knots(s_knots, s_knot_count as usize, s_order as usize)?;
                let kt = read_knots(t_knots, t_knot_count as usize, t_order as usize)?;
                let (ss, ts) = (s_stride as usize, t_stride as usize);
                let offsets = (0..ns).flat_map(move |i| (0..nt).map(move |j| i * ss + j * ts));
                let points = read_points(control, offsets, map.dim)?;
                Ok((map, [ks, kt], points))
            };
            match read() {
                Ok((map, k, points)) => r.nurbs_surface(map, k, points, sink),
                Err(e) => sink.error(e.code()),
            }
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn gluBeginTrim(nurb: *mut GLUnurbs) {
    unsafe { with_nurbs("gluBeginTrim", nurb, |r, sink| r.begin_trim(sink)) }
}

#[no_mangle]
pub unsafe extern "C" fn gluEndTrim(nurb: *mut GLUnurbs) {
    unsafe { with_nurbs("gluEndTrim", nurb, |r, sink| r.end_trim(sink)) }
}

#[no_mangle]
pub unsafe extern "C" fn gluPwlCurve(
    nurb: *mut GLUnurbs,
    count: GLint,
    data: *mut GLfloat,
    stride: GLint,
    type_: GLenum,
) {
    unsafe {
        with_nurbs("gluPwlCurve", nurb, |r, sink| {
            let read = || -> Result<(MapType, Vec<f64>), NurbsError> {
                if count < 0 {
                    return Err(NurbsError::NEGATIVE_COUNT);
                }
                if stride < 0 {
                    return Err(NurbsError::NEGATIVE_STRIDE);
                }
                if data.is_null() {
                    return Err(NurbsError::NULL_POINTER);
                }
                let map = MapType::curve(type_).ok_or(NurbsError::TYPE)?;
                let stride = stride as usize;
                // SAFETY: count strided points (the C API's contract).
                let points = read_points(data, (0..count as usize).map(|i| i * stride), map.dim)?;
                Ok((map, points))
            };
            match read() {
                Ok((map, points)) => r.pwl_curve(map, points, sink),
                Err(e) => sink.error(e.code()),
            }
        })
    }
}
