//! The GLU tessellator's entry points: the GLUtesselator handle and the application's
//! callbacks (C function pointers, called with the application's data pointers). The work
//! is in `crate::glu::tess`; a polygon is taken out of the handle before its callbacks
//! run, so a callback may use the tessellator again.
#![allow(non_snake_case)]

use libc::c_void;

use super::boundary::{guard, read_array, with_handle, write_out};
use super::types::*;
use crate::gl::*;
use crate::glu::tess::{TessSink, Tessellator};

type CombineFn = extern "C" fn(*mut GLdouble, *mut *mut c_void, *mut GLfloat, *mut *mut c_void);
type CombineDataFn =
    extern "C" fn(*mut GLdouble, *mut *mut c_void, *mut GLfloat, *mut *mut c_void, *mut c_void);

/// The callbacks of gluTessCallback; a _DATA one is called instead of its plain one.
#[derive(Clone, Copy, Default)]
struct Callbacks {
    begin: Option<extern "C" fn(GLenum)>,
    begin_data: Option<extern "C" fn(GLenum, *mut c_void)>,
    vertex: Option<extern "C" fn(*mut c_void)>,
    vertex_data: Option<extern "C" fn(*mut c_void, *mut c_void)>,
    end: Option<extern "C" fn()>,
    end_data: Option<extern "C" fn(*mut c_void)>,
    error: Option<extern "C" fn(GLenum)>,
    error_data: Option<extern "C" fn(GLenum, *mut c_void)>,
    edge_flag: Option<extern "C" fn(GLboolean)>,
    edge_flag_data: Option<extern "C" fn(GLboolean, *mut c_void)>,
    combine: Option<CombineFn>,
    combine_data: Option<CombineDataFn>,
}

/// The generic callback pointer as the type of its real signature.
///
/// # Safety
/// `T` must be an Option of an `extern "C" fn` with the signature the function really has.
pub(super) unsafe fn cast<T>(f: Option<extern "C" fn()>) -> T {
    assert_eq!(
        std::mem::size_of::<T>(),
        std::mem::size_of::<Option<extern "C" fn()>>()
    );
    // SAFETY: same size, both function pointers (or NULL); the signature is the caller's.
    unsafe { std::mem::transmute_copy::<Option<extern "C" fn()>, T>(&f) }
}

/// A tessellator handle (`GLUtesselator *` in C).
pub struct GLUtesselator {
    tess: Tessellator,
    callbacks: Callbacks,
}

/// The callbacks of one call, with gluTessBeginPolygon's data.
struct CallbackSink {
    cb: Callbacks,
    polygon_data: *mut c_void,
}

impl TessSink for CallbackSink {
    fn begin(&mut self, mode: u32) {
        match (self.cb.begin_data, self.cb.begin) {
            (Some(f), _) => f(mode, self.polygon_data),
            (None, Some(f)) => f(mode),
            _ => {}
        }
    }
    fn vertex(&mut self, data: usize) {
        match (self.cb.vertex_data, self.cb.vertex) {
            (Some(f), _) => f(data as *mut c_void, self.polygon_data),
            (None, Some(f)) => f(data as *mut c_void),
            _ => {}
        }
    }
    fn end(&mut self) {
        match (self.cb.end_data, self.cb.end) {
            (Some(f), _) => f(self.polygon_data),
            (None, Some(f)) => f(),
            _ => {}
        }
    }
    fn edge_flag(&mut self, boundary: bool) {
        let flag = boundary as GLboolean;
        match (self.cb.edge_flag_data, self.cb.edge_flag) {
            (Some(f), _) => f(flag, self.polygon_data),
            (None, Some(f)) => f(flag),
            _ => {}
        }
    }
    fn error(&mut self, code: u32) {
        match (self.cb.error_data, self.cb.error) {
            (Some(f), _) => f(code, self.polygon_data),
            (None, Some(f)) => f(code),
            _ => {}
        }
    }
    fn wants_edge_flags(&self) -> bool {
        self.cb.edge_flag.is_some() || self.cb.edge_flag_data.is_some()
    }
    fn combine(&mut self, coords: [f64; 3], data: [usize; 4], weights: [f32; 4]) -> Option<usize> {
        let mut coords = coords;
        let mut data = data.map(|d| d as *mut c_void);
        let mut weights = weights;
        let mut out: *mut c_void = std::ptr::null_mut();
        let (c, d, w, o) = (
            coords.as_mut_ptr(),
            data.as_mut_ptr(),
            weights.as_mut_ptr(),
            &mut out as *mut *mut c_void,
        );
        match (self.cb.combine_data, self.cb.combine) {
            (Some(f), _) => f(c, d, w, o, self.polygon_data),
            (None, Some(f)) => f(c, d, w, o),
            _ => return None,
        }
        Some(out as usize)
    }
}

/// Runs `f` on the handle with the sink of its callbacks; a NULL handle does nothing.
unsafe fn with_tess(
    name: &str,
    tess: *mut GLUtesselator,
    f: impl FnOnce(&mut GLUtesselator, &mut CallbackSink),
) {
    // SAFETY: a handle from gluNewTess, not yet deleted (the caller's contract).
    unsafe {
        with_handle(name, tess, |t| {
            let mut sink = CallbackSink {
                cb: t.callbacks,
                polygon_data: t.tess.polygon_data as *mut c_void,
            };
            f(t, &mut sink);
        })
    }
}

#[no_mangle]
pub extern "C" fn gluNewTess() -> *mut GLUtesselator {
    guard("gluNewTess", || {
        Box::into_raw(Box::new(GLUtesselator {
            tess: Tessellator::default(),
            callbacks: Callbacks::default(),
        }))
    })
}

#[no_mangle]
pub unsafe extern "C" fn gluDeleteTess(tess: *mut GLUtesselator) {
    unsafe { with_tess("gluDeleteTess", tess, |t, sink| t.tess.make_dormant(sink)) };
    guard("gluDeleteTess", || {
        if !tess.is_null() {
            // SAFETY: from gluNewTess's Box::into_raw, deleted once (the C API's contract).
            drop(unsafe { Box::from_raw(tess) });
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn gluTessBeginPolygon(tess: *mut GLUtesselator, data: *mut c_void) {
    unsafe {
        with_tess("gluTessBeginPolygon", tess, |t, sink| {
            t.tess.begin_polygon(data as usize, sink)
        })
    };
}

#[no_mangle]
pub unsafe extern "C" fn gluTessBeginContour(tess: *mut GLUtesselator) {
    unsafe {
        with_tess("gluTessBeginContour", tess, |t, sink| {
            t.tess.begin_contour(sink)
        })
    };
}

#[no_mangle]
pub unsafe extern "C" fn gluTessVertex(
    tess: *mut GLUtesselator,
    location: *mut GLdouble,
    data: *mut c_void,
) {
    // SAFETY: three doubles, or NULL (the vertex is ignored).
    let Some(coords) = (unsafe { read_array::<GLdouble, 3>(location) }) else {
        return;
    };
    unsafe {
        with_tess("gluTessVertex", tess, |t, sink| {
            t.tess.vertex(coords, data as usize, sink)
        })
    };
}

#[no_mangle]
pub unsafe extern "C" fn gluTessEndContour(tess: *mut GLUtesselator) {
    unsafe {
        with_tess("gluTessEndContour", tess, |t, sink| {
            t.tess.end_contour(sink)
        })
    };
}

#[no_mangle]
pub unsafe extern "C" fn gluTessEndPolygon(tess: *mut GLUtesselator) {
    unsafe {
        with_tess("gluTessEndPolygon", tess, |t, sink| {
            let job = t.tess.end_polygon(sink);
            // Nothing of the handle is borrowed while the callbacks run.
            job.run(sink);
        })
    };
}

#[no_mangle]
pub unsafe extern "C" fn gluTessCallback(
    tess: *mut GLUtesselator,
    which: GLenum,
    callback: Option<extern "C" fn()>,
) {
    unsafe {
        with_tess("gluTessCallback", tess, |t, sink| {
            let c = &mut t.callbacks;
            // SAFETY: GLU's contract: the function has the signature `which` names; an
            // Option of a function pointer has the pointer's layout, NULL being None.
            {
                match which {
                    GLU_TESS_BEGIN => c.begin = cast(callback),
                    GLU_TESS_BEGIN_DATA => c.begin_data = cast(callback),
                    GLU_TESS_VERTEX => c.vertex = cast(callback),
                    GLU_TESS_VERTEX_DATA => c.vertex_data = cast(callback),
                    GLU_TESS_END => c.end = callback,
                    GLU_TESS_END_DATA => c.end_data = cast(callback),
                    GLU_TESS_ERROR => c.error = cast(callback),
                    GLU_TESS_ERROR_DATA => c.error_data = cast(callback),
                    GLU_TESS_EDGE_FLAG => c.edge_flag = cast(callback),
                    GLU_TESS_EDGE_FLAG_DATA => c.edge_flag_data = cast(callback),
                    GLU_TESS_COMBINE => c.combine = cast(callback),
                    GLU_TESS_COMBINE_DATA => c.combine_data = cast(callback),
                    _ => sink.error(GLU_INVALID_ENUM),
                }
            }
        })
    };
}

#[no_mangle]
pub unsafe extern "C" fn gluTessProperty(tess: *mut GLUtesselator, which: GLenum, value: GLdouble) {
    unsafe {
        with_tess("gluTessProperty", tess, |t, sink| {
            if let Err(code) = t.tess.set_property(which, value) {
                sink.error(code);
            }
        })
    };
}

#[no_mangle]
pub unsafe extern "C" fn gluGetTessProperty(
    tess: *mut GLUtesselator,
    which: GLenum,
    value: *mut GLdouble,
) {
    unsafe {
        with_tess("gluGetTessProperty", tess, |t, sink| {
            match t.tess.property(which) {
                // SAFETY: one double, or NULL (nothing written).
                Ok(v) => write_out(value, &[v]),
                Err(code) => sink.error(code),
            }
        })
    };
}

#[no_mangle]
pub unsafe extern "C" fn gluTessNormal(
    tess: *mut GLUtesselator,
    x: GLdouble,
    y: GLdouble,
    z: GLdouble,
) {
    unsafe {
        with_tess("gluTessNormal", tess, |t, _| {
            t.tess.properties.normal = [x, y, z]
        })
    };
}

#[no_mangle]
pub unsafe extern "C" fn gluBeginPolygon(tess: *mut GLUtesselator) {
    unsafe {
        gluTessBeginPolygon(tess, std::ptr::null_mut());
        gluTessBeginContour(tess);
    }
}

#[no_mangle]
pub unsafe extern "C" fn gluNextContour(tess: *mut GLUtesselator, _type: GLenum) {
    unsafe {
        gluTessEndContour(tess);
        gluTessBeginContour(tess);
    }
}

#[no_mangle]
pub unsafe extern "C" fn gluEndPolygon(tess: *mut GLUtesselator) {
    unsafe {
        gluTessEndContour(tess);
        gluTessEndPolygon(tess);
    }
}
