//! Vertex specification (section 2.7): glBegin/glEnd, glVertex, glColor, glNormal,
//! glTexCoord, glEdgeFlag, in every form OpenGL 1.1 has.
#![allow(non_snake_case)]

use glam::{Vec3, Vec4};

use super::entry::{gl_current, gl_packed, gl_record, Inside};
use super::types::*;
use crate::lists::PackedCommand;
use crate::state::enums::PrimitiveMode;

#[no_mangle]
pub extern "C" fn glBegin(mode: GLenum) {
    match PrimitiveMode::from_gl(mode) {
        Ok(mode) => gl_packed(PackedCommand::Begin(mode)),
        // A bad mode is recorded too: its error is reported whenever the list runs.
        Err(e) => gl_record("glBegin", Inside::Allowed, move |_| Err(e.clone())),
    }
}

#[no_mangle]
pub extern "C" fn glEnd() {
    gl_packed(PackedCommand::End);
}

fn vertex(v: Vec4) {
    gl_current(PackedCommand::Vertex(v.to_array()), |ctx| ctx.vertex(v));
}

fn color(c: Vec4) {
    gl_current(PackedCommand::Color(c.to_array()), |ctx| ctx.set_color(c));
}

fn normal(n: Vec3) {
    gl_current(PackedCommand::Normal(n.to_array()), |ctx| ctx.set_normal(n));
}

fn tex_coord(t: Vec4) {
    gl_current(PackedCommand::TexCoord(t.to_array()), |ctx| {
        ctx.current.tex_coord = t
    });
}

/// Reads `N` components from a C pointer; a NULL pointer makes the call do nothing.
pub(crate) unsafe fn components<T: Copy, const N: usize>(v: *const T) -> Option<[T; N]> {
    // SAFETY: the caller passes the application's pointer to N components (or NULL).
    unsafe { super::entry::read_array::<T, N>(v) }
}

/// A family of `name{2,3,4}{s,i,f,d}[v]` entry points (glVertex, glRasterPos) that pass
/// (x, y, z, w) to `$sink` — missing z is 0, missing w is 1.
macro_rules! xyzw_fns {
    ($sink:path, $t:ty: $n2:ident $n3:ident $n4:ident $v2:ident $v3:ident $v4:ident) => {
        #[no_mangle]
        pub extern "C" fn $n2(x: $t, y: $t) {
            $sink(glam::DVec4::new(x as f64, y as f64, 0.0, 1.0));
        }
        #[no_mangle]
        pub extern "C" fn $n3(x: $t, y: $t, z: $t) {
            $sink(glam::DVec4::new(x as f64, y as f64, z as f64, 1.0));
        }
        #[no_mangle]
        pub extern "C" fn $n4(x: $t, y: $t, z: $t, w: $t) {
            $sink(glam::DVec4::new(x as f64, y as f64, z as f64, w as f64));
        }
        #[no_mangle]
        pub unsafe extern "C" fn $v2(v: *const $t) {
            if let Some([x, y]) = unsafe { $crate::ffi::gl_vertex::components(v) } {
                $n2(x, y);
            }
        }
        #[no_mangle]
        pub unsafe extern "C" fn $v3(v: *const $t) {
            if let Some([x, y, z]) = unsafe { $crate::ffi::gl_vertex::components(v) } {
                $n3(x, y, z);
            }
        }
        #[no_mangle]
        pub unsafe extern "C" fn $v4(v: *const $t) {
            if let Some([x, y, z, w]) = unsafe { $crate::ffi::gl_vertex::components(v) } {
                $n4(x, y, z, w);
            }
        }
    };
}
pub(crate) use xyzw_fns;

/// glVertex from the family above (positions are f32 in the pipeline).
fn vertex64(v: glam::DVec4) {
    vertex(v.as_vec4());
}

xyzw_fns!(vertex64, GLshort: glVertex2s glVertex3s glVertex4s glVertex2sv glVertex3sv glVertex4sv);
xyzw_fns!(vertex64, GLint: glVertex2i glVertex3i glVertex4i glVertex2iv glVertex3iv glVertex4iv);
xyzw_fns!(vertex64, GLfloat: glVertex2f glVertex3f glVertex4f glVertex2fv glVertex3fv glVertex4fv);
xyzw_fns!(vertex64, GLdouble: glVertex2d glVertex3d glVertex4d glVertex2dv glVertex3dv glVertex4dv);

/// glColor{3,4}{b,s,i,f,d,ub,us,ui}[v]: integers mapped by table 2.9, missing alpha is 1.
macro_rules! color_fns {
    ($t:ty: $n3:ident $n4:ident $v3:ident $v4:ident) => {
        #[no_mangle]
        pub extern "C" fn $n3(r: $t, g: $t, b: $t) {
            color(Vec4::new(r.to_unit(), g.to_unit(), b.to_unit(), 1.0));
        }
        #[no_mangle]
        pub extern "C" fn $n4(r: $t, g: $t, b: $t, a: $t) {
            color(Vec4::new(
                r.to_unit(),
                g.to_unit(),
                b.to_unit(),
                a.to_unit(),
            ));
        }
        #[no_mangle]
        pub unsafe extern "C" fn $v3(v: *const $t) {
            if let Some([r, g, b]) = unsafe { components(v) } {
                $n3(r, g, b);
            }
        }
        #[no_mangle]
        pub unsafe extern "C" fn $v4(v: *const $t) {
            if let Some([r, g, b, a]) = unsafe { components(v) } {
                $n4(r, g, b, a);
            }
        }
    };
}

color_fns!(GLbyte: glColor3b glColor4b glColor3bv glColor4bv);
color_fns!(GLshort: glColor3s glColor4s glColor3sv glColor4sv);
color_fns!(GLint: glColor3i glColor4i glColor3iv glColor4iv);
color_fns!(GLfloat: glColor3f glColor4f glColor3fv glColor4fv);
color_fns!(GLdouble: glColor3d glColor4d glColor3dv glColor4dv);
color_fns!(GLubyte: glColor3ub glColor4ub glColor3ubv glColor4ubv);
color_fns!(GLushort: glColor3us glColor4us glColor3usv glColor4usv);
color_fns!(GLuint: glColor3ui glColor4ui glColor3uiv glColor4uiv);

/// glNormal3{b,s,i,f,d}[v]: signed integers mapped to [−1, 1] by table 2.9.
macro_rules! normal_fns {
    ($t:ty: $n:ident $v:ident) => {
        #[no_mangle]
        pub extern "C" fn $n(x: $t, y: $t, z: $t) {
            normal(Vec3::new(x.to_unit(), y.to_unit(), z.to_unit()));
        }
        #[no_mangle]
        pub unsafe extern "C" fn $v(v: *const $t) {
            if let Some([x, y, z]) = unsafe { components(v) } {
                $n(x, y, z);
            }
        }
    };
}

normal_fns!(GLbyte: glNormal3b glNormal3bv);
normal_fns!(GLshort: glNormal3s glNormal3sv);
normal_fns!(GLint: glNormal3i glNormal3iv);
normal_fns!(GLfloat: glNormal3f glNormal3fv);
normal_fns!(GLdouble: glNormal3d glNormal3dv);

/// glTexCoord{1,2,3,4}{s,i,f,d}[v]: stored as the current texture coordinates.
macro_rules! tex_coord_fns {
    ($t:ty: $n1:ident $n2:ident $n3:ident $n4:ident $v1:ident $v2:ident $v3:ident $v4:ident) => {
        #[no_mangle]
        pub extern "C" fn $n1(s: $t) {
            tex_coord(Vec4::new(s as f32, 0.0, 0.0, 1.0));
        }
        #[no_mangle]
        pub extern "C" fn $n2(s: $t, t: $t) {
            tex_coord(Vec4::new(s as f32, t as f32, 0.0, 1.0));
        }
        #[no_mangle]
        pub extern "C" fn $n3(s: $t, t: $t, r: $t) {
            tex_coord(Vec4::new(s as f32, t as f32, r as f32, 1.0));
        }
        #[no_mangle]
        pub extern "C" fn $n4(s: $t, t: $t, r: $t, q: $t) {
            tex_coord(Vec4::new(s as f32, t as f32, r as f32, q as f32));
        }
        #[no_mangle]
        pub unsafe extern "C" fn $v1(v: *const $t) {
            if let Some([s]) = unsafe { components(v) } {
                $n1(s);
            }
        }
        #[no_mangle]
        pub unsafe extern "C" fn $v2(v: *const $t) {
            if let Some([s, t]) = unsafe { components(v) } {
                $n2(s, t);
            }
        }
        #[no_mangle]
        pub unsafe extern "C" fn $v3(v: *const $t) {
            if let Some([s, t, r]) = unsafe { components(v) } {
                $n3(s, t, r);
            }
        }
        #[no_mangle]
        pub unsafe extern "C" fn $v4(v: *const $t) {
            if let Some([s, t, r, q]) = unsafe { components(v) } {
                $n4(s, t, r, q);
            }
        }
    };
}

tex_coord_fns!(GLshort: glTexCoord1s glTexCoord2s glTexCoord3s glTexCoord4s glTexCoord1sv glTexCoord2sv glTexCoord3sv glTexCoord4sv);
tex_coord_fns!(GLint: glTexCoord1i glTexCoord2i glTexCoord3i glTexCoord4i glTexCoord1iv glTexCoord2iv glTexCoord3iv glTexCoord4iv);
tex_coord_fns!(GLfloat: glTexCoord1f glTexCoord2f glTexCoord3f glTexCoord4f glTexCoord1fv glTexCoord2fv glTexCoord3fv glTexCoord4fv);
tex_coord_fns!(GLdouble: glTexCoord1d glTexCoord2d glTexCoord3d glTexCoord4d glTexCoord1dv glTexCoord2dv glTexCoord3dv glTexCoord4dv);

#[no_mangle]
pub extern "C" fn glEdgeFlag(flag: GLboolean) {
    gl_record("glEdgeFlag", Inside::Allowed, move |ctx| {
        ctx.set_edge_flag(flag != 0);
        Ok(())
    });
}

#[no_mangle]
pub unsafe extern "C" fn glEdgeFlagv(flag: *const GLboolean) {
    if let Some([f]) = unsafe { components(flag) } {
        glEdgeFlag(f);
    }
}
