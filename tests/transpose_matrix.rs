//! glLoadTransposeMatrix / glMultTransposeMatrix (1.3, ARB_transpose_matrix) and the
//! GL_TRANSPOSE_*_MATRIX queries, through the C ABI: a matrix given row by row is the
//! transpose of the column-major one glLoadMatrix takes.

#[path = "common/offscreen.rs"]
mod offscreen;

use offscreen::{error, floats, Offscreen};
use softgl::ffi::*;
use softgl::gl::*;

/// A matrix with 16 distinct entries, written row by row: row r, column c holds 10r + c.
fn rows() -> [f32; 16] {
    std::array::from_fn(|i| (10 * (i / 4) + i % 4) as f32)
}

fn transposed(m: [f32; 16]) -> [f32; 16] {
    std::array::from_fn(|i| m[(i % 4) * 4 + i / 4])
}

#[test]
fn transpose_matrices_are_given_row_by_row() {
    let _c = Offscreen::new(4, 4);
    let r = rows();
    unsafe { glLoadTransposeMatrixf(r.as_ptr()) };
    assert_eq!(error(), GL_NO_ERROR);
    // GL_MODELVIEW_MATRIX is column-major: the transpose of the rows given.
    assert_eq!(floats(GL_MODELVIEW_MATRIX), transposed(r));
    assert_eq!(floats(GL_TRANSPOSE_MODELVIEW_MATRIX), r);

    // glMultTransposeMatrixd(I·2) doubles it; the ARB name does the same.
    let two: [f64; 16] = std::array::from_fn(|i| if i % 5 == 0 { 2.0 } else { 0.0 });
    unsafe { glMultTransposeMatrixd(two.as_ptr()) };
    unsafe { glMultTransposeMatrixdARB(two.as_ptr()) };
    assert_eq!(floats(GL_TRANSPOSE_MODELVIEW_MATRIX), r.map(|v| 4.0 * v));

    // A NULL matrix is refused and changes nothing.
    unsafe { glLoadTransposeMatrixf(std::ptr::null()) };
    assert_ne!(error(), GL_NO_ERROR);
    assert_eq!(floats(GL_TRANSPOSE_MODELVIEW_MATRIX), r.map(|v| 4.0 * v));

    glMatrixMode(GL_PROJECTION);
    unsafe { glLoadTransposeMatrixfARB(r.as_ptr()) };
    assert_eq!(floats(GL_PROJECTION_MATRIX), transposed(r));
    assert_eq!(floats(GL_TRANSPOSE_PROJECTION_MATRIX), r);
}
