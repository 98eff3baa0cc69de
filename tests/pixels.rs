//! Pixel rectangles (sections 3.6, 4.3) through the C ABI: glDrawPixels' formats and types
//! (through the unpack state), placement and zoom by section 3.6.5's rule, the pixel
//! transfer scale/bias and colour maps, glPixelMap and glGetPixelMap, DEPTH_COMPONENT,
//! glCopyPixels, the per-fragment operations, display lists, glPushAttrib and the errors.

use softgl::ffi::*;
use softgl::gl::*;

#[path = "common/offscreen.rs"]
mod offscreen;
use offscreen::*;

/// A window with pixel = window coordinates, cleared to black.
fn window(w: i32, h: i32) -> Offscreen {
    let o = Offscreen::new(w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, w as f64, 0.0, h as f64, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    o
}

fn draw<T>(w: i32, h: i32, format: u32, ty: u32, data: &[T]) {
    unsafe { glDrawPixels(w, h, format, ty, data.as_ptr().cast()) };
}

#[test]
fn every_colour_format_expands_to_rgba() {
    let o = window(16, 4);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    let cases: &[(u32, &[u8], [u8; 4])] = &[
        (GL_RGBA, &[10, 20, 30, 40], [10, 20, 30, 40]),
        (GL_RGB, &[10, 20, 30], [10, 20, 30, 255]),
        (GL_BGRA, &[10, 20, 30, 40], [30, 20, 10, 40]),
        (GL_BGR, &[10, 20, 30], [30, 20, 10, 255]),
        (GL_RED, &[77], [77, 0, 0, 255]),
        (GL_GREEN, &[77], [0, 77, 0, 255]),
        (GL_BLUE, &[77], [0, 0, 77, 255]),
        (GL_ALPHA, &[77], [0, 0, 0, 77]),
        (GL_LUMINANCE, &[77], [77, 77, 77, 255]),
        (GL_LUMINANCE_ALPHA, &[77, 99], [77, 77, 77, 99]),
    ];
    for (i, (format, data, _)) in cases.iter().enumerate() {
        glRasterPos2i(i as i32, 0);
        draw(1, 1, *format, GL_UNSIGNED_BYTE, data);
    }
    assert_eq!(error(), GL_NO_ERROR);
    for (i, (format, _, want)) in cases.iter().enumerate() {
        assert_eq!(o.pixel(i as i32, 0), *want, "format {format:#x}");
    }
}

#[test]
fn every_type_converts_by_table_2_9() {
    let o = window(16, 4);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    let mut x = 0;
    let mut put = |ty: u32, format: u32, bytes: Vec<u8>| {
        glRasterPos2i(x, 0);
        draw(1, 1, format, ty, &bytes);
        x += 1;
        assert_eq!(error(), GL_NO_ERROR, "type {ty:#x}");
    };
    let f = |v: [f32; 4]| v.iter().flat_map(|c| c.to_ne_bytes()).collect::<Vec<u8>>();
    put(GL_FLOAT, GL_RGBA, f([1.0, 0.5, 0.0, 1.0]));
    put(
        GL_UNSIGNED_SHORT,
        GL_RGBA,
        [65535u16, 32896, 0, 65535]
            .iter()
            .flat_map(|c| c.to_ne_bytes())
            .collect(),
    );
    put(
        GL_UNSIGNED_INT,
        GL_RGB,
        [u32::MAX, u32::MAX / 4, 0]
            .iter()
            .flat_map(|c| c.to_ne_bytes())
            .collect(),
    );
    // Signed: (2c + 1) / (2^8 − 1); −128 → −1 clamps to 0.
    put(GL_BYTE, GL_RGB, vec![127, 63, 0x80]);
    put(
        GL_SHORT,
        GL_RGB,
        [32767i16, 0, -32768]
            .iter()
            .flat_map(|c| c.to_ne_bytes())
            .collect(),
    );
    put(
        GL_INT,
        GL_RGB,
        [i32::MAX, -1, i32::MIN]
            .iter()
            .flat_map(|c| c.to_ne_bytes())
            .collect(),
    );
    // Packed: 3_3_2 = R 3 bits, G 3 bits, B 2 bits.
    put(
        GL_UNSIGNED_BYTE_3_3_2,
        GL_RGB,
        vec![0xe9], /* 111 010 01 */
    );
    put(
        GL_UNSIGNED_SHORT_5_6_5,
        GL_RGB,
        (0xf810u16).to_ne_bytes().to_vec(), /* 11111 000000 10000 */
    );
    put(
        GL_UNSIGNED_SHORT_4_4_4_4,
        GL_RGBA,
        (0xf80fu16).to_ne_bytes().to_vec(),
    );
    put(
        GL_UNSIGNED_INT_8_8_8_8_REV,
        GL_BGRA,
        (0x11223344u32).to_ne_bytes().to_vec(),
    );
    assert_eq!(o.pixel(0, 0), [255, 128, 0, 255]);
    assert_eq!(o.pixel(1, 0), [255, 128, 0, 255]);
    assert_eq!(o.pixel(2, 0), [255, 64, 0, 255]);
    assert_eq!(o.pixel(3, 0), [255, 127, 0, 255]);
    assert_eq!(o.pixel(4, 0), [255, 0, 0, 255]);
    assert_eq!(o.pixel(5, 0), [255, 0, 0, 255]);
    assert_eq!(o.pixel(6, 0), [255, 73, 85, 255]);
    assert_eq!(o.pixel(7, 0), [255, 0, 132, 255]);
    assert_eq!(o.pixel(8, 0), [255, 136, 0, 255]);
    // 8_8_8_8_REV with BGRA: B = 0x44, G = 0x33, R = 0x22, A = 0x11.
    assert_eq!(o.pixel(9, 0), [0x22, 0x33, 0x44, 0x11]);
}

#[test]
fn the_unpack_state_and_rows_bottom_first() {
    let o = window(8, 8);
    // A 2 × 2 image with row length 3 and one skipped pixel and row, alignment 1.
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 3);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    let data: Vec<u8> = (0..9).map(|i| 10 * (i + 1)).collect();
    glRasterPos2i(2, 3);
    draw(2, 2, GL_LUMINANCE, GL_UNSIGNED_BYTE, &data);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    // Row 1 (elements 3..5) skipping one: 50, 60 at the bottom; row 2: 80, 90 above.
    assert_eq!(o.pixel(2, 3)[0], 50);
    assert_eq!(o.pixel(3, 3)[0], 60);
    assert_eq!(o.pixel(2, 4)[0], 80);
    assert_eq!(o.pixel(3, 4)[0], 90);
    assert_eq!(o.pixel(4, 3)[0], 0);
    assert_eq!(error(), GL_NO_ERROR);
}

/// The columns of row `y` whose red channel is not 0, with their red values.
fn row(o: &Offscreen, y: i32) -> Vec<(i32, u8)> {
    (0..o.w)
        .map(|x| (x, o.pixel(x, y)[0]))
        .filter(|&(_, r)| r != 0)
        .collect()
}

#[test]
fn zoom_covers_section_3_6_5s_rectangles() {
    let o = window(32, 8);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    let data = [100u8, 150, 200];
    // Zoom 1.5: groups over [4, 5.5), [5.5, 7), [7, 8.5) → pixels 4 | 5, 6 | 7, 8 excluded.
    glPixelZoom(1.5, 1.0);
    glRasterPos2i(4, 0);
    draw(3, 1, GL_RED, GL_UNSIGNED_BYTE, &data);
    assert_eq!(row(&o, 0), vec![(4, 100), (5, 150), (6, 150), (7, 200)]);
    // Zoom −1 mirrors to the left of the raster position.
    glPixelZoom(-1.0, 1.0);
    glRasterPos2i(20, 1);
    draw(3, 1, GL_RED, GL_UNSIGNED_BYTE, &data);
    assert_eq!(row(&o, 1), vec![(17, 200), (18, 150), (19, 100)]);
    // Zoom 2 × 3: each group a 2 × 3 block.
    glPixelZoom(2.0, 3.0);
    glRasterPos2i(10, 2);
    draw(3, 1, GL_RED, GL_UNSIGNED_BYTE, &data);
    for y in 2..5 {
        let want: Vec<(i32, u8)> = (10..16).map(|x| (x, data[(x as usize - 10) / 2])).collect();
        assert_eq!(row(&o, y), want, "row {y}");
    }
    assert_eq!(row(&o, 5), vec![]);
    assert_eq!(floats(GL_ZOOM_X)[0], 2.0);
    assert_eq!(floats(GL_ZOOM_Y)[0], 3.0);
    glPixelZoom(1.0, 1.0);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn scale_bias_then_colour_maps_then_clamp() {
    let o = window(8, 2);
    glPixelTransferf(GL_RED_SCALE, 2.0);
    glPixelTransferf(GL_GREEN_BIAS, -0.25);
    glPixelTransferi(GL_BLUE_SCALE, 0);
    glPixelTransferf(GL_BLUE_BIAS, 0.5);
    assert_eq!(floats(GL_RED_SCALE)[0], 2.0);
    assert_eq!(floats(GL_GREEN_BIAS)[0], -0.25);
    // Floats out of range are scaled before the clamp: 0.75 · 2 → 1; green 1.2 − 0.25.
    let px = [0.25f32, 1.2, 0.9, 1.0, 0.75, 0.1, 0.0, 0.5];
    glRasterPos2i(0, 0);
    draw(2, 1, GL_RGBA, GL_FLOAT, &px);
    assert_eq!(o.pixel(0, 0), [128, 242, 128, 255]);
    assert_eq!(o.pixel(1, 0), [255, 0, 128, 128]);
    // MAP_COLOR: R→R reversed (3 entries), the others identity by 2 entries.
    glPixelTransferf(GL_RED_SCALE, 1.0);
    glPixelTransferf(GL_GREEN_BIAS, 0.0);
    glPixelTransferf(GL_BLUE_SCALE, 1.0);
    glPixelTransferf(GL_BLUE_BIAS, 0.0);
    let rmap = [1.0f32, 0.5, 0.0];
    let ident = [0.0f32, 1.0];
    unsafe {
        glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 3, rmap.as_ptr());
        glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 2, ident.as_ptr());
        glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 2, ident.as_ptr());
        glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 2, ident.as_ptr());
    }
    glPixelTransferi(GL_MAP_COLOR, 1);
    assert_eq!(integer(GL_MAP_COLOR), 1);
    let px = [0u8, 255, 0, 255, 128, 0, 255, 255];
    glRasterPos2i(0, 1);
    draw(2, 1, GL_RGBA, GL_UNSIGNED_BYTE, &px);
    // Red 0 → entry 0 (1.0); 128/255 → round(1.004) = entry 1 (0.5); green/blue by index.
    assert_eq!(o.pixel(0, 1), [255, 255, 0, 255]);
    assert_eq!(o.pixel(1, 1), [128, 0, 255, 255]);
    glPixelTransferi(GL_MAP_COLOR, 0);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn pixel_maps_store_sizes_and_convert_integer_types() {
    let _o = window(4, 4);
    assert_eq!(integer(GL_MAX_PIXEL_MAP_TABLE), 256);
    assert_eq!(integer(GL_PIXEL_MAP_I_TO_R_SIZE), 1);
    let us = [0u16, 65535, 32768, 1];
    unsafe { glPixelMapusv(GL_PIXEL_MAP_I_TO_G, 4, us.as_ptr()) };
    assert_eq!(integer(GL_PIXEL_MAP_I_TO_G_SIZE), 4);
    let mut f = [0f32; 4];
    unsafe { glGetPixelMapfv(GL_PIXEL_MAP_I_TO_G, f.as_mut_ptr()) };
    assert_eq!(f[..2], [0.0, 1.0]);
    assert!((f[2] - 32768.0 / 65535.0).abs() < 1e-6);
    let mut back = [0u16; 4];
    unsafe { glGetPixelMapusv(GL_PIXEL_MAP_I_TO_G, back.as_mut_ptr()) };
    assert_eq!(back, us);
    // Index maps keep integers.
    let ui = [7u32, 3];
    unsafe { glPixelMapuiv(GL_PIXEL_MAP_I_TO_I, 2, ui.as_ptr()) };
    let mut got = [0u32; 2];
    unsafe { glGetPixelMapuiv(GL_PIXEL_MAP_I_TO_I, got.as_mut_ptr()) };
    assert_eq!(got, ui);
    assert_eq!(error(), GL_NO_ERROR);
    // Sizes: 0 and more than the maximum, and a non-power of two for an I_TO_ map.
    unsafe { glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0, f.as_ptr()) };
    assert_eq!(error(), GL_INVALID_VALUE);
    unsafe { glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, f.as_ptr()) };
    assert_eq!(error(), GL_INVALID_VALUE);
    let big = vec![0f32; 257];
    unsafe { glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 257, big.as_ptr()) };
    assert_eq!(error(), GL_INVALID_VALUE);
    unsafe { glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 3, f.as_ptr()) };
    assert_eq!(error(), GL_NO_ERROR, "R_TO_R need not be a power of two");
    unsafe { glPixelMapfv(GL_RGBA, 2, f.as_ptr()) };
    assert_eq!(error(), GL_INVALID_ENUM);
    unsafe { glGetPixelMapfv(GL_RGBA, f.as_mut_ptr()) };
    assert_eq!(error(), GL_INVALID_ENUM);
    assert_eq!(
        integer(GL_PIXEL_MAP_I_TO_G_SIZE),
        4,
        "the failed calls changed nothing"
    );
}

#[test]
fn depth_component_writes_depth_with_the_raster_colour() {
    let o = window(8, 2);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glColor3f(0.0, 1.0, 0.0);
    glRasterPos2i(0, 0);
    let depths = [0.25f32, 0.75, 1.5, -1.0];
    draw(4, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depths);
    assert_eq!(o.pixel(0, 0), [0, 255, 0, 255]);
    let mut d = [0f32; 4];
    unsafe {
        glReadPixels(
            0,
            0,
            4,
            1,
            GL_DEPTH_COMPONENT,
            GL_FLOAT,
            d.as_mut_ptr().cast(),
        );
    }
    // Clamped to [0, 1] after the (identity) scale and bias.
    for (got, want) in d.iter().zip([0.25, 0.75, 1.0, 0.0]) {
        assert!((got - want).abs() < 1e-6, "{d:?}");
    }
    // Unsigned ints keep a 24-bit buffer's resolution; DEPTH_SCALE/BIAS apply.
    glPixelTransferf(GL_DEPTH_SCALE, 0.5);
    glPixelTransferf(GL_DEPTH_BIAS, 0.25);
    let ui = [u32::MAX, 0];
    glRasterPos2i(0, 1);
    draw(2, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &ui);
    glPixelTransferf(GL_DEPTH_SCALE, 1.0);
    glPixelTransferf(GL_DEPTH_BIAS, 0.0);
    let mut di = [0u32; 2];
    unsafe {
        glReadPixels(
            0,
            1,
            2,
            1,
            GL_DEPTH_COMPONENT,
            GL_UNSIGNED_INT,
            di.as_mut_ptr().cast(),
        );
    }
    let q = |z: f64| (z * 16777215.0).round() / 16777215.0;
    assert!(
        ((di[0] as f64 / u32::MAX as f64) - q(0.75)).abs() < 1e-7,
        "{di:?}"
    );
    assert!(
        ((di[1] as f64 / u32::MAX as f64) - q(0.25)).abs() < 1e-7,
        "{di:?}"
    );
    // The depth test uses the drawn depths: GL_LESS at 0.5 passes only over 0.75.
    glDepthFunc(GL_LESS);
    glColor3f(1.0, 0.0, 0.0);
    glBegin(GL_QUADS);
    glVertex3f(0.0, 0.0, 0.0);
    glVertex3f(2.0, 0.0, 0.0);
    glVertex3f(2.0, 1.0, 0.0);
    glVertex3f(0.0, 1.0, 0.0);
    glEnd();
    assert_eq!(o.pixel(0, 0), [0, 255, 0, 255]);
    assert_eq!(o.pixel(1, 0), [255, 0, 0, 255]);
    glDisable(GL_DEPTH_TEST);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn fragments_go_through_scissor_alpha_blend_and_mask() {
    let o = window(8, 2);
    glClearColor(0.0, 0.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    let px: Vec<u8> = (0..8)
        .flat_map(|i| [255u8, 255, 0, (i * 32) as u8])
        .collect();
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 7, 2);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GEQUAL, 0.2);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColorMask(1, 1, 1, 0);
    glRasterPos2i(0, 0);
    draw(8, 1, GL_RGBA, GL_UNSIGNED_BYTE, &px);
    glColorMask(1, 1, 1, 1);
    glDisable(GL_BLEND);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_SCISSOR_TEST);
    // Alpha 0 and 32 fail the alpha test; 64/255 blends; column 7 is scissored out.
    assert_eq!(o.pixel(0, 0), [0, 0, 255, 255]);
    assert_eq!(o.pixel(1, 0), [0, 0, 255, 255]);
    assert_eq!(o.pixel(2, 0), [64, 64, 191, 255]);
    assert_eq!(o.pixel(7, 0), [0, 0, 255, 255]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn an_invalid_raster_position_draws_nothing() {
    let o = window(4, 4);
    glRasterPos3f(1.0, 1.0, 5.0); // outside the view volume
    assert_eq!(integer(GL_CURRENT_RASTER_POSITION_VALID), 0);
    draw(1, 1, GL_RGB, GL_UNSIGNED_BYTE, &[255u8, 255, 255]);
    glCopyPixels(0, 0, 1, 1, GL_COLOR);
    assert_eq!(o.image().iter().filter(|&&b| b != 0).count(), 0);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn copy_pixels_reads_after_the_draws_before_it_and_transfers() {
    let o = window(8, 4);
    glColor3f(1.0, 0.5, 0.0);
    glRecti(0, 0, 2, 1);
    glPixelTransferf(GL_GREEN_SCALE, 0.5);
    glRasterPos2i(4, 2);
    glCopyPixels(0, 0, 3, 1, GL_COLOR);
    glPixelTransferf(GL_GREEN_SCALE, 1.0);
    assert_eq!(o.pixel(4, 2), [255, 64, 0, 255]);
    assert_eq!(o.pixel(5, 2), [255, 64, 0, 255]);
    assert_eq!(o.pixel(6, 2), [0, 0, 0, 0]);
    // The source's part outside the window makes no fragments; the rest lands shifted.
    glRasterPos2i(2, 3);
    glCopyPixels(-1, 0, 2, 1, GL_COLOR);
    assert_eq!(o.pixel(2, 3), [0, 0, 0, 0]);
    assert_eq!(o.pixel(3, 3), [255, 128, 0, 255]);
    // GL_DEPTH copies depths (colour fragments get the raster colour).
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glColor3f(0.0, 0.0, 1.0);
    glBegin(GL_QUADS);
    glVertex3f(0.0, 0.0, 0.5);
    glVertex3f(1.0, 0.0, 0.5);
    glVertex3f(1.0, 1.0, 0.5);
    glVertex3f(0.0, 1.0, 0.5);
    glEnd();
    glColor3f(0.0, 1.0, 1.0);
    glRasterPos2i(7, 0);
    glCopyPixels(0, 0, 1, 1, GL_DEPTH);
    glDisable(GL_DEPTH_TEST);
    let mut d = [0f32; 1];
    unsafe {
        glReadPixels(
            7,
            0,
            1,
            1,
            GL_DEPTH_COMPONENT,
            GL_FLOAT,
            d.as_mut_ptr().cast(),
        )
    };
    assert!((d[0] - 0.25).abs() < 1e-6, "{d:?}");
    assert_eq!(o.pixel(7, 0), [0, 255, 255, 255]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn read_pixels_honours_scale_and_bias() {
    let o = window(4, 4);
    glColor3f(0.5, 0.5, 0.5);
    glRecti(0, 0, 4, 4);
    glPixelTransferf(GL_RED_SCALE, 2.0);
    glPixelTransferf(GL_BLUE_BIAS, -0.25);
    let mut px = [0u8; 4];
    unsafe {
        glReadPixels(
            1,
            1,
            1,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            px.as_mut_ptr().cast(),
        )
    };
    glPixelTransferf(GL_RED_SCALE, 1.0);
    glPixelTransferf(GL_BLUE_BIAS, 0.0);
    assert_eq!(px, [255, 128, 64, 255]);
    assert_eq!(
        o.pixel(1, 1),
        [128, 128, 128, 255],
        "the buffer itself is unchanged"
    );
}

#[test]
fn lists_keep_the_image_of_compile_time_and_push_attrib_saves_pixel_mode() {
    let o = window(4, 2);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    let mut px = [200u8, 0, 0];
    let list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glRasterPos2i(0, 0);
    draw(1, 1, GL_RGB, GL_UNSIGNED_BYTE, &px);
    glPixelZoom(2.0, 1.0);
    glEndList();
    px[0] = 10;
    std::hint::black_box(&px);
    assert_eq!(floats(GL_ZOOM_X)[0], 1.0, "compiled, not executed");
    glPushAttrib(GL_PIXEL_MODE_BIT);
    glPixelTransferf(GL_RED_SCALE, 0.5);
    glCallList(list);
    assert_eq!(floats(GL_ZOOM_X)[0], 2.0);
    // The transfer of execution time applies to the image of compile time.
    assert_eq!(o.pixel(0, 0), [100, 0, 0, 255]);
    glCallList(list);
    assert_eq!(o.pixel(1, 0), [100, 0, 0, 255], "zoomed 2× the second time");
    glPopAttrib();
    assert_eq!(floats(GL_ZOOM_X)[0], 1.0);
    assert_eq!(floats(GL_RED_SCALE)[0], 1.0);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn the_errors_of_sections_3_6_and_4_3() {
    let _o = window(4, 4);
    let px = [0u8; 64];
    draw(-1, 1, GL_RGB, GL_UNSIGNED_BYTE, &px);
    assert_eq!(error(), GL_INVALID_VALUE);
    draw(1, 1, GL_RGB + 100, GL_UNSIGNED_BYTE, &px);
    assert_eq!(error(), GL_INVALID_ENUM);
    draw(1, 1, GL_RGB, GL_RGB, &px);
    assert_eq!(error(), GL_INVALID_ENUM);
    draw(1, 1, GL_RGB, GL_BITMAP, &px);
    assert_eq!(
        error(),
        GL_INVALID_ENUM,
        "GL_BITMAP goes only with index formats"
    );
    draw(1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, &px);
    assert_eq!(error(), GL_INVALID_OPERATION);
    draw(1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT_5_6_5, &px);
    assert_eq!(error(), GL_INVALID_OPERATION);
    // No stencil buffer: stencil indices are GL_INVALID_OPERATION.
    draw(1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &px);
    assert_eq!(error(), GL_INVALID_OPERATION);
    glCopyPixels(0, 0, 1, 1, GL_STENCIL);
    assert_eq!(error(), GL_INVALID_OPERATION);
    glCopyPixels(0, 0, 1, 1, GL_RGBA);
    assert_eq!(error(), GL_INVALID_ENUM);
    glCopyPixels(0, 0, -1, 1, GL_COLOR);
    assert_eq!(error(), GL_INVALID_VALUE);
    glPixelTransferf(GL_ZOOM_X, 1.0);
    assert_eq!(error(), GL_INVALID_ENUM);
    glBegin(GL_POINTS);
    draw(1, 1, GL_RGB, GL_UNSIGNED_BYTE, &px);
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
    // A NULL image draws nothing and is no error.
    unsafe { glDrawPixels(1, 1, GL_RGB, GL_UNSIGNED_BYTE, std::ptr::null()) };
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn no_depth_buffer_means_invalid_operation_for_depth_pixels() {
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, std::ptr::null_mut());
    let mut buf = vec![0u8; 4 * 4 * 4];
    assert_eq!(
        unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4) },
        1
    );
    let d = [0.5f32];
    draw(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &d);
    assert_eq!(error(), GL_INVALID_OPERATION);
    glCopyPixels(0, 0, 1, 1, GL_DEPTH);
    assert_eq!(error(), GL_INVALID_OPERATION);
    unsafe { OSMesaDestroyContext(ctx) };
}

#[test]
fn texturing_and_fog_use_the_raster_positions_coordinates_and_distance() {
    let o = window(8, 2);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 8.0, 0.0, 2.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    // Linear fog from 0 to 10 at eye distance 5: half the fragment colour, half black.
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR as i32);
    glFogf(GL_FOG_START, 0.0);
    glFogf(GL_FOG_END, 10.0);
    glRasterPos3f(0.0, 0.0, -5.0);
    draw(1, 1, GL_RGB, GL_UNSIGNED_BYTE, &[255u8, 0, 102, 0]);
    glDisable(GL_FOG);
    assert_eq!(o.pixel(0, 0), [128, 0, 51, 255]);
    // A 2 × 1 texture sampled at the raster position's s = 0.75: the right texel modulates.
    let texels = [255u8, 255, 255, 255, 128, 255, 64, 255];
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            2,
            1,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            texels.as_ptr().cast(),
        );
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as i32);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST as i32);
    glEnable(GL_TEXTURE_2D);
    glTexCoord2f(0.75, 0.5);
    glRasterPos2i(1, 1);
    glTexCoord2f(0.0, 0.0);
    draw(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &[255u8, 255, 255, 255]);
    glDisable(GL_TEXTURE_2D);
    assert_eq!(o.pixel(1, 1), [128, 255, 64, 255]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn colour_indices_are_shifted_offset_and_mapped_to_rgba() {
    let o = window(8, 4);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    let r = [0.0f32, 0.2, 0.6, 1.0];
    let g = [1.0f32, 0.0, 0.0, 0.0];
    let b = [0.0f32, 1.0];
    let a = [1.0f32];
    unsafe {
        glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 4, r.as_ptr());
        glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 4, g.as_ptr());
        glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 2, b.as_ptr());
        glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 1, a.as_ptr());
    }
    // Index 5 is masked to each map's size: 1 for R and G (size 4), 1 for B (size 2).
    glRasterPos2i(0, 0);
    draw(5, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, &[0u8, 1, 2, 3, 5]);
    let c1 = [51, 0, 255, 255];
    assert_eq!(o.pixel(0, 0), [0, 255, 0, 255]);
    assert_eq!(o.pixel(1, 0), c1);
    assert_eq!(o.pixel(2, 0), [153, 0, 0, 255]);
    assert_eq!(o.pixel(3, 0), [255, 0, 255, 255]);
    assert_eq!(o.pixel(4, 0), c1);
    // Shift left by 1, offset −1: 1 → 1, 2 → 3. A float index keeps its fraction until
    // the lookup (1.75 → 1); a right shift halves it (3 → 1.5 → 1).
    glPixelTransferi(GL_INDEX_SHIFT, 1);
    glPixelTransferi(GL_INDEX_OFFSET, -1);
    glRasterPos2i(0, 1);
    draw(2, 1, GL_COLOR_INDEX, GL_SHORT, &[1i16, 2]);
    glPixelTransferi(GL_INDEX_SHIFT, -1);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    glRasterPos2i(2, 1);
    draw(1, 1, GL_COLOR_INDEX, GL_UNSIGNED_INT, &[3u32]);
    glPixelTransferi(GL_INDEX_SHIFT, 0);
    glRasterPos2i(3, 1);
    draw(1, 1, GL_COLOR_INDEX, GL_FLOAT, &[1.75f32]);
    assert_eq!(o.pixel(0, 1), c1);
    assert_eq!(o.pixel(1, 1), [255, 0, 255, 255]);
    assert_eq!(o.pixel(2, 1), c1);
    assert_eq!(o.pixel(3, 1), c1);
    assert_eq!(integer(GL_INDEX_SHIFT), 0);
    // GL_BITMAP: each bit an index (1, 0, 1); the colour scale does not apply to mapped
    // indices.
    glPixelTransferf(GL_RED_SCALE, 0.0);
    glRasterPos2i(0, 2);
    draw(3, 1, GL_COLOR_INDEX, GL_BITMAP, &[0b1010_0000u8]);
    glPixelTransferf(GL_RED_SCALE, 1.0);
    assert_eq!(o.pixel(0, 2), c1);
    assert_eq!(o.pixel(1, 2), [0, 255, 0, 255]);
    assert_eq!(o.pixel(2, 2), c1);
    assert_eq!(error(), GL_NO_ERROR);
}

/// glReadPixels takes every type of table 3.5 but GL_BITMAP: the signed ones convert by table
/// 4.7 (((2^b − 1)·c − 1) / 2), the packed 1.2 ones pack the format's components into one
/// value, and a packed type whose field count does not match the format is
/// GL_INVALID_OPERATION.
#[test]
fn read_pixels_writes_signed_and_packed_types() {
    let _o = window(2, 1);
    glClearColor(1.0, 128.0 / 255.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    let mut b = [0i8; 4];
    unsafe { glReadPixels(0, 0, 1, 1, GL_RGBA, GL_BYTE, b.as_mut_ptr().cast()) };
    assert_eq!(error(), GL_NO_ERROR);
    // 255 → 127; 128 → (128 − 1) / 2 = 63.5, rounded up; 0 → −½, rounded up to 0.
    assert_eq!(b, [127, 64, 0, 127]);
    let mut s = [0i16; 3];
    unsafe { glReadPixels(0, 0, 1, 1, GL_RGB, GL_SHORT, s.as_mut_ptr().cast()) };
    assert_eq!(s[0], 32767);
    assert_eq!(s[2], 0);
    let mut i = [0i32; 1];
    unsafe { glReadPixels(0, 0, 1, 1, GL_RED, GL_INT, i.as_mut_ptr().cast()) };
    assert_eq!(i[0], i32::MAX);
    // BGRA with 8_8_8_8_REV is, byte for byte on a little-endian machine, BGRA bytes.
    let (mut packed, mut bytes) = ([0u32; 2], [0u8; 8]);
    unsafe {
        glReadPixels(
            0,
            0,
            2,
            1,
            GL_BGRA,
            GL_UNSIGNED_INT_8_8_8_8_REV,
            packed.as_mut_ptr().cast(),
        );
        glReadPixels(
            0,
            0,
            2,
            1,
            GL_BGRA,
            GL_UNSIGNED_BYTE,
            bytes.as_mut_ptr().cast(),
        );
    }
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(packed[0].to_le_bytes(), [0, 128, 255, 255]);
    assert_eq!(packed[1].to_le_bytes(), bytes[4..8]);
    let mut p565 = [0u16; 2];
    unsafe {
        glReadPixels(
            0,
            0,
            1,
            1,
            GL_RGB,
            GL_UNSIGNED_SHORT_5_6_5,
            p565.as_mut_ptr().cast(),
        )
    };
    // r 31 (top 5 bits), g round(128/255 · 63) = 32, b 0; one u16 a pixel.
    assert_eq!(p565[0], (31 << 11) | (32 << 5));
    assert_eq!(p565[1], 0, "one pixel asked: the second value is untouched");
    unsafe {
        glReadPixels(
            0,
            0,
            1,
            1,
            GL_RGBA,
            GL_UNSIGNED_SHORT_5_6_5,
            p565.as_mut_ptr().cast(),
        )
    };
    assert_eq!(error(), GL_INVALID_OPERATION);
    unsafe {
        glReadPixels(
            0,
            0,
            1,
            1,
            GL_DEPTH_COMPONENT,
            GL_UNSIGNED_INT_8_8_8_8,
            packed.as_mut_ptr().cast(),
        )
    };
    assert_eq!(error(), GL_INVALID_OPERATION);
    unsafe { glReadPixels(0, 0, 1, 1, GL_RGBA, GL_BITMAP, b.as_mut_ptr().cast()) };
    assert_eq!(error(), GL_INVALID_ENUM);
}

/// GL_PACK_SWAP_BYTES reverses the bytes of every element glReadPixels writes: each component
/// of the multi-byte types, a packed type's whole value, depth values; 1-byte types as they
/// are. Each read with it on equals the read with it off with each element reversed.
#[test]
fn read_pixels_swaps_bytes_by_element() {
    let _o = window(3, 2);
    glClearColor(1.0, 0.5, 0.25, 0.75);
    glClearDepth(0.3);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    // (format, type, element size, bytes for the 3×2 pixels)
    let cases = [
        // (GL_UNSIGNED_SHORT from 8-bit colour is c·257: the same both ways round.)
        (GL_RGBA, GL_SHORT, 2, 3 * 2 * 4 * 2),
        (GL_RGB, GL_FLOAT, 4, 3 * 2 * 3 * 4),
        (GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, 4, 3 * 2 * 4),
        (GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 2, 3 * 2 * 2 + 2),
        (GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, 4, 3 * 2 * 4),
        (GL_RGBA, GL_UNSIGNED_BYTE, 1, 3 * 2 * 4),
    ];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    for (format, ty, element, len) in cases {
        let read = |swap: u8| {
            let mut out = vec![0u8; len];
            glPixelStorei(GL_PACK_SWAP_BYTES, swap as i32);
            unsafe { glReadPixels(0, 0, 3, 2, format, ty, out.as_mut_ptr().cast()) };
            assert_eq!(error(), GL_NO_ERROR, "{format:#x} {ty:#x}");
            out
        };
        let (plain, swapped) = (read(0), read(1));
        let mut expected = plain.clone();
        let used = len - len % element;
        expected[..used]
            .chunks_exact_mut(element)
            .for_each(<[u8]>::reverse);
        assert_eq!(swapped, expected, "{format:#x} {ty:#x}");
        if element > 1 {
            assert_ne!(swapped, plain, "{format:#x} {ty:#x}: the swap is visible");
        }
    }
    glPixelStorei(GL_PACK_SWAP_BYTES, 0);
}
