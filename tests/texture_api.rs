//! The texturing API through the C ABI: defaults, the reference pages' errors, objects,
//! images and their queries, proxies, glCopyTexImage from the framebuffer, environment and
//! texgen state, multitexture selectors, glPushAttrib(GL_TEXTURE_BIT / GL_ENABLE_BIT) and
//! display lists. (Rendering with textures is not wired in yet: nothing here draws one.)

use std::ptr::null;

use softgl::ffi::*;
use softgl::gl::*;

#[path = "common/offscreen.rs"]
mod offscreen;
use offscreen::*;

fn level_int(target: u32, level: i32, pname: u32) -> i32 {
    let mut v = -7;
    unsafe { glGetTexLevelParameteriv(target, level, pname, &mut v) };
    v
}

fn param_int(target: u32, pname: u32) -> i32 {
    let mut v = [-7i32; 4];
    unsafe { glGetTexParameteriv(target, pname, v.as_mut_ptr()) };
    v[0]
}

fn env_int(pname: u32) -> i32 {
    let mut v = [-7i32; 4];
    unsafe { glGetTexEnviv(GL_TEXTURE_ENV, pname, v.as_mut_ptr()) };
    v[0]
}

#[test]
fn defaults() {
    let _o = Offscreen::new(8, 8);
    assert_eq!(integer(GL_MAX_TEXTURE_UNITS), 4);
    assert_eq!(integer(GL_MAX_TEXTURE_SIZE), 4096);
    assert_eq!(integer(GL_MAX_3D_TEXTURE_SIZE), 256);
    assert_eq!(integer(GL_MAX_CUBE_MAP_TEXTURE_SIZE), 4096);
    assert_eq!(integer(GL_ACTIVE_TEXTURE) as u32, GL_TEXTURE0);
    assert_eq!(integer(GL_CLIENT_ACTIVE_TEXTURE) as u32, GL_TEXTURE0);
    assert_eq!(integer(GL_TEXTURE_BINDING_2D), 0);
    assert_eq!(glIsEnabled(GL_TEXTURE_2D), 0);
    assert_eq!(glIsEnabled(GL_TEXTURE_GEN_S), 0);
    assert_eq!(
        param_int(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER) as u32,
        GL_NEAREST_MIPMAP_LINEAR
    );
    assert_eq!(
        param_int(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER) as u32,
        GL_LINEAR
    );
    assert_eq!(
        param_int(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R) as u32,
        GL_REPEAT
    );
    assert_eq!(param_int(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL), 1000);
    assert_eq!(param_int(GL_TEXTURE_2D, GL_TEXTURE_RESIDENT), 1);
    assert_eq!(env_int(GL_TEXTURE_ENV_MODE) as u32, GL_MODULATE);
    assert_eq!(env_int(GL_SOURCE2_RGB) as u32, GL_CONSTANT);
    assert_eq!(env_int(GL_OPERAND2_RGB) as u32, GL_SRC_ALPHA);
    let mut plane = [0f32; 4];
    unsafe { glGetTexGenfv(GL_S, GL_OBJECT_PLANE, plane.as_mut_ptr()) };
    assert_eq!(plane, [1.0, 0.0, 0.0, 0.0]);
    let mut mode = 0;
    unsafe { glGetTexGeniv(GL_Q, GL_TEXTURE_GEN_MODE, &mut mode) };
    assert_eq!(mode as u32, GL_EYE_LINEAR);
    assert_eq!(
        &floats(GL_CURRENT_TEXTURE_COORDS)[..4],
        &[0.0, 0.0, 0.0, 1.0]
    );
    // An undefined level: zeros and internal format 1.
    assert_eq!(level_int(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 0);
    assert_eq!(level_int(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT), 1);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn tex_image_errors_change_nothing() {
    let _o = Offscreen::new(8, 8);
    let px = [255u8; 64];
    let p = px.as_ptr().cast();
    /// (expected error, target, level, internalformat, width, border, format, type).
    type Case = (u32, u32, i32, i32, i32, i32, u32, u32);
    let cases: &[Case] = &[
        (
            GL_INVALID_ENUM,
            GL_TEXTURE_1D,
            0,
            GL_RGBA as i32,
            2,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
        ),
        (
            GL_INVALID_VALUE,
            GL_TEXTURE_2D,
            -1,
            GL_RGBA as i32,
            2,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
        ),
        (
            GL_INVALID_VALUE,
            GL_TEXTURE_2D,
            13,
            GL_RGBA as i32,
            2,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
        ),
        (
            GL_INVALID_VALUE,
            GL_TEXTURE_2D,
            0,
            5,
            2,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
        ),
        (
            GL_INVALID_VALUE,
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            -2,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
        ),
        (
            GL_INVALID_VALUE,
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            2,
            2,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
        ),
        (
            GL_INVALID_VALUE,
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            4097,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
        ),
        (
            GL_INVALID_ENUM,
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            2,
            0,
            GL_DEPTH_COMPONENT + 99,
            GL_UNSIGNED_BYTE,
        ),
        (
            GL_INVALID_ENUM,
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            2,
            0,
            GL_RGBA,
            GL_BITMAP,
        ),
        (
            GL_INVALID_ENUM,
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            2,
            0,
            GL_RGBA,
            GL_RGBA,
        ),
        (
            GL_INVALID_OPERATION,
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            2,
            0,
            GL_RGBA,
            GL_UNSIGNED_SHORT_5_6_5,
        ),
        (
            GL_INVALID_VALUE,
            GL_TEXTURE_CUBE_MAP_POSITIVE_X,
            0,
            GL_RGBA as i32,
            2,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
        ),
        (
            GL_INVALID_ENUM,
            GL_TEXTURE_CUBE_MAP,
            0,
            GL_RGBA as i32,
            2,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
        ),
    ];
    for &(want, target, level, ifmt, w, border, format, ty) in cases {
        // Height 1 except for the cube map face case, which must be square.
        unsafe { glTexImage2D(target, level, ifmt, w, 1, border, format, ty, p) };
        assert_eq!(
            error(),
            want,
            "{target:#x} {level} {ifmt:#x} {w} {border} {format:#x} {ty:#x}"
        );
        assert_eq!(
            level_int(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH),
            0,
            "no image was made"
        );
    }
    // Between glBegin and glEnd.
    glBegin(GL_POINTS);
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            2,
            2,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            p,
        )
    };
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
    // glTexSubImage of an undefined level; then out of range.
    unsafe { glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p) };
    assert_eq!(error(), GL_INVALID_OPERATION);
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            2,
            2,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            p,
        )
    };
    assert_eq!(error(), GL_NO_ERROR);
    unsafe { glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, p) };
    assert_eq!(error(), GL_INVALID_VALUE);
    unsafe { glTexSubImage2D(GL_TEXTURE_2D, 0, -1, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p) };
    assert_eq!(error(), GL_INVALID_VALUE);
    unsafe {
        glTexSubImage2D(
            GL_PROXY_TEXTURE_2D,
            0,
            0,
            0,
            1,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            p,
        )
    };
    assert_eq!(error(), GL_INVALID_ENUM);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_REPEAT as i32);
    assert_eq!(error(), GL_INVALID_ENUM);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, -1);
    assert_eq!(error(), GL_INVALID_VALUE);
    glTexParameteri(GL_PROXY_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR as i32);
    assert_eq!(error(), GL_INVALID_ENUM);
    glTexEnvi(GL_TEXTURE_ENV, GL_RGB_SCALE, 3);
    assert_eq!(error(), GL_INVALID_VALUE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_LINEAR as i32);
    assert_eq!(error(), GL_INVALID_ENUM);
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP as i32);
    assert_eq!(error(), GL_INVALID_ENUM);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP as i32);
    assert_eq!(error(), GL_NO_ERROR);
    glActiveTexture(GL_TEXTURE0 + 4);
    assert_eq!(error(), GL_INVALID_ENUM);
    assert_eq!(
        param_int(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER) as u32,
        GL_NEAREST_MIPMAP_LINEAR
    );
}

#[test]
fn images_unpack_and_read_back() {
    let _o = Offscreen::new(8, 8);
    // A 3 × 2 RGB image with the default alignment of 4: rows of 9 bytes padded to 12.
    let px: [u8; 24] = [
        10, 20, 30, 40, 50, 60, 70, 80, 90, 0, 0, 0, //
        11, 21, 31, 41, 51, 61, 71, 81, 91, 0, 0, 0,
    ];
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGB8 as i32,
            3,
            2,
            0,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            px.as_ptr().cast(),
        )
    };
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(level_int(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 3);
    assert_eq!(level_int(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT), 2);
    assert_eq!(
        level_int(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT) as u32,
        GL_RGB8
    );
    assert_eq!(level_int(GL_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE), 8);
    assert_eq!(level_int(GL_TEXTURE_2D, 0, GL_TEXTURE_ALPHA_SIZE), 0);
    let mut out = [0u8; 24];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    unsafe {
        glGetTexImage(
            GL_TEXTURE_2D,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            out.as_mut_ptr().cast(),
        )
    };
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(&out[..8], &[10, 20, 30, 255, 40, 50, 60, 255]);
    assert_eq!(&out[12..16], &[11, 21, 31, 255]);
    // A sub-image in BGRA 8_8_8_8_REV (the bytes B, G, R, A in memory on little endian).
    let sub = 0x0403_0201u32.to_ne_bytes();
    unsafe {
        glTexSubImage2D(
            GL_TEXTURE_2D,
            0,
            1,
            1,
            1,
            1,
            GL_BGRA,
            GL_UNSIGNED_INT_8_8_8_8_REV,
            sub.as_ptr().cast(),
        )
    };
    assert_eq!(error(), GL_NO_ERROR);
    unsafe {
        glGetTexImage(
            GL_TEXTURE_2D,
            0,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            out.as_mut_ptr().cast(),
        )
    };
    let v = u32::from_ne_bytes(sub);
    let (b, g, r) = (
        (v & 0xff) as u8,
        (v >> 8 & 0xff) as u8,
        (v >> 16 & 0xff) as u8,
    );
    // Rows of 9 bytes (GL_PACK_ALIGNMENT 1): texel (0, 1) at 9, (1, 1) at 12.
    assert_eq!(&out[9..12], &[11, 21, 31]);
    assert_eq!(&out[12..15], &[r, g, b]);
    assert_eq!(
        (r, g, b),
        (3, 2, 1),
        "BGRA 8_8_8_8_REV: blue in the low bits"
    );
    // Luminance: read back as GL_LUMINANCE is L, as RGB it is (L, L, L).
    let l = [100u8, 200];
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    unsafe {
        glTexImage1D(
            GL_TEXTURE_1D,
            0,
            GL_LUMINANCE as i32,
            2,
            0,
            GL_LUMINANCE,
            GL_UNSIGNED_BYTE,
            l.as_ptr().cast(),
        )
    };
    unsafe {
        glGetTexImage(
            GL_TEXTURE_1D,
            0,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            out.as_mut_ptr().cast(),
        )
    };
    assert_eq!(&out[..6], &[100, 100, 100, 200, 200, 200]);
    assert_eq!(level_int(GL_TEXTURE_1D, 0, GL_TEXTURE_LUMINANCE_SIZE), 8);
    // A border: the width reported includes it.
    let bordered = [7u8; 4 * 4 * 4];
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            1,
            GL_RGBA as i32,
            4,
            4,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            bordered.as_ptr().cast(),
        )
    };
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(level_int(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH), 4);
    assert_eq!(level_int(GL_TEXTURE_2D, 1, GL_TEXTURE_BORDER), 1);
    // A 3D image and a NULL pointer.
    unsafe {
        glTexImage3D(
            GL_TEXTURE_3D,
            0,
            GL_RGBA as i32,
            2,
            2,
            2,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            null(),
        )
    };
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(level_int(GL_TEXTURE_3D, 0, GL_TEXTURE_DEPTH), 2);
    unsafe {
        glTexImage3D(
            GL_TEXTURE_3D,
            0,
            GL_RGBA as i32,
            257,
            1,
            1,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            null(),
        )
    };
    assert_eq!(error(), GL_INVALID_VALUE);
}

#[test]
fn proxies_record_what_fits() {
    let _o = Offscreen::new(8, 8);
    unsafe {
        glTexImage2D(
            GL_PROXY_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            640,
            480,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            null(),
        )
    };
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(
        level_int(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH),
        640,
        "non-power-of-two sizes fit (GL 2.0)"
    );
    assert_eq!(
        level_int(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT) as u32,
        GL_RGBA
    );
    unsafe {
        glTexImage2D(
            GL_PROXY_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            8192,
            8192,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            null(),
        )
    };
    assert_eq!(error(), GL_NO_ERROR, "a proxy too large is no error");
    assert_eq!(level_int(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 0);
    assert_eq!(level_int(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT), 0);
    unsafe {
        glTexImage3D(
            GL_PROXY_TEXTURE_3D,
            0,
            GL_RGBA as i32,
            512,
            4,
            4,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            null(),
        )
    };
    assert_eq!(level_int(GL_PROXY_TEXTURE_3D, 0, GL_TEXTURE_WIDTH), 0);
    unsafe {
        glTexImage2D(
            GL_PROXY_TEXTURE_CUBE_MAP,
            0,
            GL_RGB as i32,
            64,
            64,
            0,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            null(),
        )
    };
    assert_eq!(
        level_int(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH),
        64
    );
    // The proxy made no image on the real target.
    assert_eq!(level_int(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 0);
    assert_eq!(error(), GL_NO_ERROR);
    // Level parameters of GL_TEXTURE_CUBE_MAP itself are an error; of a face they are not.
    level_int(GL_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH);
    assert_eq!(error(), GL_INVALID_ENUM);
    level_int(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, GL_TEXTURE_WIDTH);
    assert_eq!(error(), GL_NO_ERROR);
}

/// The per-level limit: a level holds at most GL_MAX_TEXTURE_SIZE >> level texels a side
/// (GL_MAX_3D_TEXTURE_SIZE >> level for 3D), border aside. Through the proxy a larger level
/// reads zeros with no error; on the real target it is GL_INVALID_VALUE and leaves the level
/// as it was — the proxy answers what the real target does.
#[test]
fn proxies_and_targets_share_the_per_level_size_limit() {
    let _o = Offscreen::new(8, 8);
    let mut max = 0;
    unsafe { glGetIntegerv(GL_MAX_TEXTURE_SIZE, &mut max) };
    let image2d = |target: u32, level: i32, w: i32, h: i32, border: i32| unsafe {
        glTexImage2D(
            target,
            level,
            GL_RGBA as i32,
            w,
            h,
            border,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            null(),
        )
    };
    // (level, width, height, border, fits)
    let cases = [
        (3, max >> 3, 4, 0, true),
        (3, (max >> 3) + 1, 4, 0, false),
        (3, (max >> 3) + 2, 4, 1, true),
        (3, 4, (max >> 3) + 1, 0, false),
        (12, 1, 1, 0, true),
        (12, 2, 1, 0, false),
        (1, max >> 1, max >> 1, 0, true),
    ];
    for (level, w, h, border, fits) in cases {
        image2d(GL_PROXY_TEXTURE_2D, level, w, h, border);
        assert_eq!(error(), GL_NO_ERROR, "proxy level {level} {w}x{h}");
        let width = level_int(GL_PROXY_TEXTURE_2D, level, GL_TEXTURE_WIDTH);
        assert_eq!(
            width,
            if fits { w } else { 0 },
            "proxy level {level} {w}x{h}"
        );
        // The real target: a 1×1 level first (it fits at every level), then the size.
        image2d(GL_TEXTURE_2D, level, 1, 1, 0);
        assert_eq!(error(), GL_NO_ERROR);
        image2d(GL_TEXTURE_2D, level, w, h, border);
        let e = error();
        let width = level_int(GL_TEXTURE_2D, level, GL_TEXTURE_WIDTH);
        if fits {
            assert_eq!((e, width), (GL_NO_ERROR, w), "level {level} {w}x{h}");
        } else {
            assert_eq!((e, width), (GL_INVALID_VALUE, 1), "level {level} {w}x{h}");
        }
    }
    let mut max3d = 0;
    unsafe { glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &mut max3d) };
    for (depth, fits) in [(max3d >> 2, true), ((max3d >> 2) + 1, false)] {
        unsafe {
            glTexImage3D(
                GL_PROXY_TEXTURE_3D,
                2,
                GL_RGBA as i32,
                2,
                2,
                depth,
                0,
                GL_RGBA,
                GL_UNSIGNED_BYTE,
                null(),
            )
        };
        assert_eq!(error(), GL_NO_ERROR);
        let d = level_int(GL_PROXY_TEXTURE_3D, 2, GL_TEXTURE_DEPTH);
        assert_eq!(d, if fits { depth } else { 0 }, "3D level 2 depth {depth}");
    }
}

#[test]
fn objects_names_and_binding() {
    let _o = Offscreen::new(8, 8);
    let mut names = [0u32; 3];
    unsafe { glGenTextures(3, names.as_mut_ptr()) };
    assert_eq!(names, [1, 2, 3]);
    assert_eq!(
        glIsTexture(names[0]),
        0,
        "a generated name is no texture until bound"
    );
    glBindTexture(GL_TEXTURE_2D, names[0]);
    assert_eq!(glIsTexture(names[0]), 1);
    assert_eq!(integer(GL_TEXTURE_BINDING_2D), 1);
    glBindTexture(GL_TEXTURE_1D, names[0]);
    assert_eq!(error(), GL_INVALID_OPERATION);
    assert_eq!(integer(GL_TEXTURE_BINDING_1D), 0);
    // Parameters belong to the object.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE as i32);
    glBindTexture(GL_TEXTURE_2D, 0);
    assert_eq!(
        param_int(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S) as u32,
        GL_REPEAT
    );
    glBindTexture(GL_TEXTURE_2D, names[0]);
    assert_eq!(
        param_int(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S) as u32,
        GL_CLAMP_TO_EDGE
    );
    // Priorities clamp; residency asks about textures only.
    let prio = [2.0f32];
    unsafe { glPrioritizeTextures(1, names.as_ptr(), prio.as_ptr()) };
    let mut p = 0f32;
    unsafe { glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, &mut p) };
    assert_eq!(p, 1.0);
    let mut res = [7u8; 2];
    assert_eq!(
        unsafe { glAreTexturesResident(1, names.as_ptr(), res.as_mut_ptr()) },
        1
    );
    assert_eq!(
        unsafe { glAreTexturesResident(2, names.as_ptr(), res.as_mut_ptr()) },
        0
    );
    assert_eq!(error(), GL_INVALID_VALUE, "name 2 is no texture yet");
    // Deleting a bound texture rebinds 0, on every unit.
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, names[0]);
    unsafe { glDeleteTextures(1, names.as_ptr()) };
    assert_eq!(integer(GL_TEXTURE_BINDING_2D), 0);
    glActiveTexture(GL_TEXTURE0);
    assert_eq!(integer(GL_TEXTURE_BINDING_2D), 0);
    assert_eq!(glIsTexture(names[0]), 0);
    unsafe { glGenTextures(-1, names.as_mut_ptr()) };
    assert_eq!(error(), GL_INVALID_VALUE);
    unsafe { glDeleteTextures(-1, names.as_ptr()) };
    assert_eq!(error(), GL_INVALID_VALUE);
}

#[test]
fn multitexture_selectors_and_per_unit_state() {
    let _o = Offscreen::new(8, 8);
    glActiveTextureARB(GL_TEXTURE1_ARB);
    assert_eq!(integer(GL_ACTIVE_TEXTURE) as u32, GL_TEXTURE1);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE as i32);
    glMultiTexCoord2fARB(GL_TEXTURE1_ARB, 0.25, 0.5);
    assert_eq!(
        &floats(GL_CURRENT_TEXTURE_COORDS)[..4],
        &[0.25, 0.5, 0.0, 1.0]
    );
    // The texture matrix is per unit.
    glMatrixMode(GL_TEXTURE);
    glScalef(2.0, 2.0, 2.0);
    assert_eq!(floats(GL_TEXTURE_MATRIX)[0], 2.0);
    glActiveTexture(GL_TEXTURE0);
    assert_eq!(floats(GL_TEXTURE_MATRIX)[0], 1.0);
    assert_eq!(glIsEnabled(GL_TEXTURE_2D), 0);
    assert_eq!(env_int(GL_TEXTURE_ENV_MODE) as u32, GL_MODULATE);
    assert_eq!(
        &floats(GL_CURRENT_TEXTURE_COORDS)[..4],
        &[0.0, 0.0, 0.0, 1.0]
    );
    // glTexCoord sets unit 0's coordinates, glMultiTexCoord(GL_TEXTURE0) too.
    glTexCoord2f(0.5, 0.75);
    assert_eq!(&floats(GL_CURRENT_TEXTURE_COORDS)[..2], &[0.5, 0.75]);
    glMultiTexCoord4d(GL_TEXTURE0, 1.0, 2.0, 3.0, 4.0);
    assert_eq!(
        &floats(GL_CURRENT_TEXTURE_COORDS)[..4],
        &[1.0, 2.0, 3.0, 4.0]
    );
    // GL_CURRENT_BIT keeps every unit's coordinates.
    glActiveTexture(GL_TEXTURE1);
    glPushAttrib(GL_CURRENT_BIT);
    glMultiTexCoord2f(GL_TEXTURE1, 9.0, 9.0);
    glPopAttrib();
    assert_eq!(&floats(GL_CURRENT_TEXTURE_COORDS)[..2], &[0.25, 0.5]);
    glActiveTexture(GL_TEXTURE0);
    glClientActiveTextureARB(GL_TEXTURE3_ARB);
    assert_eq!(integer(GL_CLIENT_ACTIVE_TEXTURE) as u32, GL_TEXTURE3);
    glMultiTexCoord1i(GL_TEXTURE0 + 9, 1);
    assert_eq!(error(), GL_INVALID_ENUM);
}

#[test]
fn env_and_texgen_state() {
    let _o = Offscreen::new(8, 8);
    let c = [0.25f32, 0.5, 2.0, -1.0];
    unsafe { glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c.as_ptr()) };
    let mut back = [0f32; 4];
    unsafe { glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, back.as_mut_ptr()) };
    assert_eq!(back, [0.25, 0.5, 1.0, 0.0], "clamped at specification");
    let mut ints = [0i32; 4];
    unsafe { glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, ints.as_mut_ptr()) };
    assert_eq!(
        ints[2],
        i32::MAX,
        "colours map onto the whole integer range"
    );
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGB as i32);
    assert_eq!(env_int(GL_COMBINE_RGB) as u32, GL_DOT3_RGB);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGB as i32);
    assert_eq!(error(), GL_INVALID_ENUM);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_TEXTURE2 as i32);
    assert_eq!(env_int(GL_SOURCE1_RGB) as u32, GL_TEXTURE2);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 1.5);
    let mut bias = 0f32;
    unsafe { glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, &mut bias) };
    assert_eq!(bias, 1.5);
    // The eye plane is transformed by the inverse modelview at specification.
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0.0, 0.0, -5.0);
    let plane = [0.0f64, 0.0, 1.0, 0.0];
    unsafe { glTexGendv(GL_S, GL_EYE_PLANE, plane.as_ptr()) };
    let mut p = [0f64; 4];
    unsafe { glGetTexGendv(GL_S, GL_EYE_PLANE, p.as_mut_ptr()) };
    assert_eq!(p, [0.0, 0.0, 1.0, 5.0]);
    unsafe { glTexGendv(GL_S, GL_OBJECT_PLANE, plane.as_ptr()) };
    unsafe { glGetTexGendv(GL_S, GL_OBJECT_PLANE, p.as_mut_ptr()) };
    assert_eq!(p, plane);
    glTexGenf(GL_S, GL_EYE_PLANE, 1.0);
    assert_eq!(error(), GL_INVALID_ENUM);
    glEnable(GL_TEXTURE_GEN_S);
    assert_eq!(glIsEnabled(GL_TEXTURE_GEN_S), 1);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn copy_tex_image_reads_the_framebuffer() {
    let _o = Offscreen::new(8, 8);
    glClearColor(1.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(2, 0, 6, 8);
    glClearColor(0.0, 0.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 2, 2, 0);
    assert_eq!(error(), GL_NO_ERROR);
    let mut out = [0u8; 12];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    unsafe {
        glGetTexImage(
            GL_TEXTURE_2D,
            0,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            out.as_mut_ptr().cast(),
        )
    };
    assert_eq!(&out[..6], &[255, 0, 0, 0, 0, 255]);
    // Sub-copy: the texel (0, 1) from window (3, 3), blue.
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 1, 3, 3, 1, 1);
    unsafe {
        glGetTexImage(
            GL_TEXTURE_2D,
            0,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            out.as_mut_ptr().cast(),
        )
    };
    assert_eq!(&out[6..9], &[0, 0, 255]);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, 3, 0, 0, 2, 2, 0);
    assert_eq!(
        error(),
        GL_INVALID_VALUE,
        "1 … 4 are not copy internal formats"
    );
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 0, 0, 2, 2);
    assert_eq!(error(), GL_INVALID_VALUE);
}

#[test]
fn push_pop_texture_and_enable_bits() {
    let _o = Offscreen::new(8, 8);
    glBindTexture(GL_TEXTURE_2D, 5);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR as i32);
    glPushAttrib(GL_TEXTURE_BIT | GL_ENABLE_BIT);
    glActiveTexture(GL_TEXTURE1);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_GEN_T);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL as i32);
    glActiveTexture(GL_TEXTURE0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as i32);
    glBindTexture(GL_TEXTURE_2D, 0);
    glPopAttrib();
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(integer(GL_TEXTURE_BINDING_2D), 5);
    assert_eq!(
        param_int(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER) as u32,
        GL_LINEAR
    );
    glActiveTexture(GL_TEXTURE1);
    assert_eq!(glIsEnabled(GL_TEXTURE_2D), 0);
    assert_eq!(glIsEnabled(GL_TEXTURE_GEN_T), 0);
    assert_eq!(env_int(GL_TEXTURE_ENV_MODE) as u32, GL_MODULATE);
    // GL_ENABLE_BIT alone brings back every unit's enables.
    glEnable(GL_TEXTURE_1D);
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_TEXTURE_1D);
    glActiveTexture(GL_TEXTURE0);
    glPopAttrib();
    glActiveTexture(GL_TEXTURE1);
    assert_eq!(glIsEnabled(GL_TEXTURE_1D), 1);
}

#[test]
fn display_lists_compile_texture_commands() {
    let _o = Offscreen::new(8, 8);
    let mut px = [0u8, 64, 128, 255];
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glNewList(1, GL_COMPILE);
    glBindTexture(GL_TEXTURE_2D, 7);
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_LUMINANCE as i32,
            2,
            2,
            0,
            GL_LUMINANCE,
            GL_UNSIGNED_BYTE,
            px.as_ptr().cast(),
        )
    };
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST as i32);
    let mut name = 0u32;
    unsafe { glGenTextures(1, &mut name) }; // executed at once
    unsafe {
        glTexImage2D(
            GL_PROXY_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            16,
            16,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            null(),
        )
    };
    glEndList();
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(name, 1, "glGenTextures is not compiled");
    assert_eq!(
        level_int(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH),
        16,
        "a proxy is executed"
    );
    assert_eq!(
        integer(GL_TEXTURE_BINDING_2D),
        0,
        "glBindTexture was compiled only"
    );
    // The image was copied at compile time.
    px = [9; 4];
    let _ = px;
    glCallList(1);
    assert_eq!(integer(GL_TEXTURE_BINDING_2D), 7);
    assert_eq!(
        param_int(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER) as u32,
        GL_NEAREST
    );
    let mut out = [0u8; 4];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    unsafe {
        glGetTexImage(
            GL_TEXTURE_2D,
            0,
            GL_LUMINANCE,
            GL_UNSIGNED_BYTE,
            out.as_mut_ptr().cast(),
        )
    };
    assert_eq!(out, [0, 64, 128, 255]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn generate_mipmap_fills_the_chain() {
    let _o = Offscreen::new(8, 8);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, 1);
    let px: Vec<u8> = (0..4 * 2 * 4)
        .map(|i| if i % 8 < 4 { 0 } else { 200 })
        .collect();
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            4,
            2,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            px.as_ptr().cast(),
        )
    };
    assert_eq!(level_int(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH), 2);
    assert_eq!(level_int(GL_TEXTURE_2D, 1, GL_TEXTURE_HEIGHT), 1);
    assert_eq!(level_int(GL_TEXTURE_2D, 2, GL_TEXTURE_WIDTH), 1);
    let mut out = [0u8; 4];
    unsafe {
        glGetTexImage(
            GL_TEXTURE_2D,
            2,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            out.as_mut_ptr().cast(),
        )
    };
    assert_eq!(out, [100; 4], "the average of the whole image");
}

#[test]
fn glu_mipmaps_and_scale_image() {
    let _o = Offscreen::new(8, 8);
    // 3 × 2 → scaled to 4 × 2 (Mesa's nearest power of two), then 2 × 1, 1 × 1.
    let px = [200u8; 3 * 2 * 3];
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    let r = unsafe {
        gluBuild2DMipmaps(
            GL_TEXTURE_2D,
            GL_RGB as i32,
            3,
            2,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            px.as_ptr().cast(),
        )
    };
    assert_eq!(r, 0);
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(
        integer(GL_UNPACK_ALIGNMENT),
        1,
        "the unpack state is restored"
    );
    assert_eq!(level_int(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 4);
    assert_eq!(level_int(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH), 2);
    assert_eq!(level_int(GL_TEXTURE_2D, 1, GL_TEXTURE_HEIGHT), 1);
    assert_eq!(level_int(GL_TEXTURE_2D, 2, GL_TEXTURE_WIDTH), 1);
    assert_eq!(level_int(GL_TEXTURE_2D, 3, GL_TEXTURE_WIDTH), 0);
    assert_eq!(
        level_int(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT) as u32,
        GL_RGB
    );
    let mut out = [0u8; 3];
    unsafe {
        glGetTexImage(
            GL_TEXTURE_2D,
            2,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            out.as_mut_ptr().cast(),
        )
    };
    assert_eq!(out, [200; 3]);
    let bad = unsafe {
        gluBuild2DMipmaps(
            GL_TEXTURE_2D,
            3,
            0,
            2,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            px.as_ptr().cast(),
        )
    };
    assert_eq!(bad as u32, GLU_INVALID_VALUE);
    let bad = unsafe {
        gluBuild2DMipmaps(
            GL_TEXTURE_2D,
            3,
            2,
            2,
            GL_RGB,
            GL_UNSIGNED_SHORT_4_4_4_4,
            px.as_ptr().cast(),
        )
    };
    assert_eq!(bad as u32, GLU_INVALID_OPERATION);
    let r = unsafe {
        gluBuild1DMipmaps(
            GL_TEXTURE_1D,
            GL_LUMINANCE as i32,
            5,
            GL_LUMINANCE,
            GL_UNSIGNED_BYTE,
            px.as_ptr().cast(),
        )
    };
    assert_eq!(r, 0);
    assert_eq!(level_int(GL_TEXTURE_1D, 0, GL_TEXTURE_WIDTH), 4);
    assert_eq!(level_int(GL_TEXTURE_1D, 2, GL_TEXTURE_WIDTH), 1);
    // gluScaleImage: 2 × 1 luminance → 4 × 1 replicates each pixel twice.
    let src = [10u8, 250];
    let mut dst = [0u8; 4];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    let r = unsafe {
        gluScaleImage(
            GL_LUMINANCE,
            2,
            1,
            GL_UNSIGNED_BYTE,
            src.as_ptr().cast(),
            4,
            1,
            GL_UNSIGNED_BYTE,
            dst.as_mut_ptr().cast(),
        )
    };
    assert_eq!(r, 0);
    assert_eq!(dst, [10, 10, 250, 250]);
    assert_eq!(error(), GL_NO_ERROR);
}

/// The texture coordinate array glClientActiveTexture selects: glTexCoordPointer, the
/// GL_TEXTURE_COORD_ARRAY enable, glInterleavedArrays and every array query address the
/// client-active unit's own array; glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT) saves
/// the selector with the arrays; glArrayElement sets each unit's current coordinates.
#[test]
fn client_active_texture_selects_the_coordinate_array() {
    let _o = Offscreen::new(8, 8);
    let unit1: [i16; 12] = [1, 2, 3, 0, 4, 5, 6, 0, 7, 8, 9, 0];
    let unit2: [f32; 10] = [0.25, 0.75, -1.0, -2.0, -3.0, 0.5, 0.125, 1.0, 2.0, 3.0];
    let positions: [f32; 6] = [0.0, 0.0, 0.0, 1.0, 1.0, 1.0];
    let pointer = |pname: u32| {
        let mut p = std::ptr::null_mut();
        unsafe { glGetPointerv(pname, &mut p) };
        p as usize
    };
    glClientActiveTexture(GL_TEXTURE1);
    glTexCoordPointer(3, GL_SHORT, 8, unit1.as_ptr().cast());
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    assert_eq!(glIsEnabled(GL_TEXTURE_COORD_ARRAY), 1);
    assert_eq!(integer(GL_TEXTURE_COORD_ARRAY_SIZE), 3);
    assert_eq!(integer(GL_TEXTURE_COORD_ARRAY_TYPE) as u32, GL_SHORT);
    assert_eq!(integer(GL_TEXTURE_COORD_ARRAY_STRIDE), 8);
    assert_eq!(
        pointer(GL_TEXTURE_COORD_ARRAY_POINTER),
        unit1.as_ptr() as usize
    );
    // Unit 0's array is untouched: still the initial state.
    glClientActiveTextureARB(GL_TEXTURE0_ARB);
    assert_eq!(glIsEnabled(GL_TEXTURE_COORD_ARRAY), 0);
    assert_eq!(integer(GL_TEXTURE_COORD_ARRAY_SIZE), 4);
    assert_eq!(integer(GL_TEXTURE_COORD_ARRAY_TYPE) as u32, GL_FLOAT);
    assert_eq!(pointer(GL_TEXTURE_COORD_ARRAY_POINTER), 0);
    // A bad unit is GL_INVALID_ENUM and leaves the selector as it was.
    glClientActiveTexture(GL_TEXTURE0 + 4);
    assert_eq!(error(), GL_INVALID_ENUM);
    assert_eq!(integer(GL_CLIENT_ACTIVE_TEXTURE) as u32, GL_TEXTURE0);

    // glInterleavedArrays sets the client-active unit's array and disables no other unit's.
    glClientActiveTexture(GL_TEXTURE2);
    glInterleavedArrays(GL_T2F_V3F, 0, unit2.as_ptr().cast());
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(glIsEnabled(GL_TEXTURE_COORD_ARRAY), 1);
    assert_eq!(integer(GL_TEXTURE_COORD_ARRAY_SIZE), 2);
    assert_eq!(integer(GL_TEXTURE_COORD_ARRAY_STRIDE), 20);
    glClientActiveTexture(GL_TEXTURE1);
    assert_eq!(glIsEnabled(GL_TEXTURE_COORD_ARRAY), 1);
    assert_eq!(integer(GL_TEXTURE_COORD_ARRAY_TYPE) as u32, GL_SHORT);

    // GL_CLIENT_VERTEX_ARRAY_BIT saves the selector and every unit's array.
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE3);
    glPopClientAttrib();
    assert_eq!(integer(GL_CLIENT_ACTIVE_TEXTURE) as u32, GL_TEXTURE1);
    assert_eq!(glIsEnabled(GL_TEXTURE_COORD_ARRAY), 1);
    // GL_TEXTURE_BIT does not (the selector is client state).
    glPushAttrib(GL_TEXTURE_BIT);
    glClientActiveTexture(GL_TEXTURE2);
    glPopAttrib();
    assert_eq!(integer(GL_CLIENT_ACTIVE_TEXTURE) as u32, GL_TEXTURE2);

    // glArrayElement gives unit 1 element 1 of its array and unit 2 element 1 of the
    // interleaved one, as glMultiTexCoord would.
    glVertexPointer(2, GL_FLOAT, 0, positions.as_ptr().cast());
    glBegin(GL_POINTS);
    unsafe { glArrayElement(1) };
    glEnd();
    assert_eq!(error(), GL_NO_ERROR);
    glActiveTexture(GL_TEXTURE1);
    assert_eq!(
        &floats(GL_CURRENT_TEXTURE_COORDS)[..4],
        &[4.0, 5.0, 6.0, 1.0]
    );
    glActiveTexture(GL_TEXTURE2);
    assert_eq!(&floats(GL_CURRENT_TEXTURE_COORDS)[..2], &[0.5, 0.125]);
    glActiveTexture(GL_TEXTURE0);
    assert_eq!(
        &floats(GL_CURRENT_TEXTURE_COORDS)[..4],
        &[0.0, 0.0, 0.0, 1.0],
        "unit 0's array is disabled"
    );
}
