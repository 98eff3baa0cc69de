//! Unit tests of the texture unit, and property tests of the f32 sampler and environment
//! against the f64 `reference`.

use proptest::prelude::*;

use super::env::{CombineFn, EnvMode, EnvParam, Operand, Source, TexEnv};
use super::format::BaseFormat;
use super::image::TexImage;
use super::object::{ImageTarget, Target, TextureObject};
use super::params::{MagFilter, MinFilter, TexParam, Wrap};
use super::pixels::{
    read_rgba, unpack_image, write_rgba, ImageLayout, PixelFormat, PixelSource, PixelStorage,
    PixelType,
};
use super::reference;
use super::sampler::{cube_face, lambda, CompleteTexture};
use super::snapshot::TextureSnapshot;
use super::state::TextureState;
use super::texgen;
use crate::gl::*;

fn src(f: u32, t: u32) -> PixelSource {
    PixelSource::new(
        PixelFormat::from_gl(f).unwrap(),
        PixelType::from_gl(t).unwrap(),
    )
    .unwrap()
}

#[test]
#[allow(clippy::unusual_byte_groupings)] // grouped by the packed fields
fn packed_types_unpack_their_fields_first_component_first() {
    let px = 0b11100_000111_00001u16.to_ne_bytes(); // 5_6_5: R = 28, G = 7, B = 1
    let c = read_rgba(&px, 0, src(GL_RGB, GL_UNSIGNED_SHORT_5_6_5), false);
    assert_eq!(c, [28.0 / 31.0, 7.0 / 63.0, 1.0 / 31.0, 1.0]);
    let c = read_rgba(&px, 0, src(GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV), false);
    assert_eq!(c, [1.0 / 31.0, 7.0 / 63.0, 28.0 / 31.0, 1.0]);
    // 8_8_8_8 with BGRA: the first (most significant) byte is blue.
    let px = 0x11223344u32.to_ne_bytes();
    let c = read_rgba(&px, 0, src(GL_BGRA, GL_UNSIGNED_INT_8_8_8_8), false);
    assert_eq!(
        c,
        [
            0x33 as f32 / 255.0,
            0x22 as f32 / 255.0,
            0x11 as f32 / 255.0,
            0x44 as f32 / 255.0
        ]
    );
    let c = read_rgba(
        &[0b101_010_11],
        0,
        src(GL_RGB, GL_UNSIGNED_BYTE_3_3_2),
        false,
    );
    assert_eq!(c, [5.0 / 7.0, 2.0 / 7.0, 1.0, 1.0]);
    let c = read_rgba(
        &0x8001u16.to_ne_bytes(),
        0,
        src(GL_RGBA, GL_UNSIGNED_SHORT_1_5_5_5_REV),
        false,
    );
    assert_eq!(c, [1.0 / 31.0, 0.0, 0.0, 1.0]);
    let px = (3u32 << 30 | 1023).to_ne_bytes();
    let c = read_rgba(&px, 0, src(GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV), false);
    assert_eq!(c, [1.0, 0.0, 0.0, 1.0]);
}

#[test]
fn packed_type_with_the_wrong_format_is_invalid_operation() {
    let ty = PixelType::from_gl(GL_UNSIGNED_SHORT_5_6_5).unwrap();
    let e = PixelSource::new(PixelFormat::Rgba, ty).unwrap_err();
    assert_eq!(e.kind, crate::error::ErrorKind::InvalidOperation);
    let ty = PixelType::from_gl(GL_UNSIGNED_INT_8_8_8_8).unwrap();
    assert!(PixelSource::new(PixelFormat::Rgb, ty).is_err());
    assert!(PixelType::from_gl(GL_BITMAP).is_err());
}

#[test]
fn table_2_9_conversions_then_clamp() {
    // Signed: (2c + 1) / 255; −128 → −1 → clamped to 0; 127 → 1.
    let c = read_rgba(&[127, 0x80, 0, 0], 0, src(GL_RGBA, GL_BYTE), false);
    assert_eq!(c[0], 1.0);
    assert_eq!(c[1], 0.0);
    assert!((c[2] - 1.0 / 255.0).abs() < 1e-7);
    let f = [2.0f32, -1.0, 0.25, f32::NAN];
    let bytes: Vec<u8> = f.iter().flat_map(|v| v.to_ne_bytes()).collect();
    assert_eq!(
        read_rgba(&bytes, 0, src(GL_RGBA, GL_FLOAT), false),
        [1.0, 0.0, 0.25, 0.0]
    );
    // Luminance-alpha: L to R, G, B.
    assert_eq!(
        read_rgba(
            &[255, 0],
            0,
            src(GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE),
            false
        ),
        [1.0, 1.0, 1.0, 0.0]
    );
    // Swap bytes of a 16-bit element.
    let c = read_rgba(&[0x00, 0xff], 0, src(GL_RED, GL_UNSIGNED_SHORT), true);
    assert!((c[0] - (u16::from_ne_bytes([0xff, 0]) as f32 / 65535.0)).abs() < 1e-7);
}

#[test]
fn unpack_layout_follows_alignment_row_length_and_skips() {
    let s = src(GL_RGB, GL_UNSIGNED_BYTE);
    let st = PixelStorage::default();
    // 3 × 2 RGB bytes: rows of 9 bytes padded to 12.
    let l = ImageLayout::new(3, 2, 1, s, &st);
    assert_eq!((l.row_stride, l.total), (12, 21));
    let st = PixelStorage {
        alignment: 1,
        row_length: 5,
        skip_pixels: 1,
        skip_rows: 2,
        image_height: 4,
        skip_images: 1,
        ..Default::default()
    };
    let l = ImageLayout::new(2, 3, 2, s, &st);
    assert_eq!(l.row_stride, 15);
    assert_eq!(l.image_stride, 60);
    assert_eq!(l.skip, 60 + 30 + 3);
    assert_eq!(l.total, l.skip + 60 + 2 * 15 + 6);
    // A 2D image (depth 1) ignores the image height and image skips.
    let l = ImageLayout::new(2, 3, 1, s, &st);
    assert_eq!((l.image_stride, l.skip), (45, 30 + 3));
    assert_eq!(l.total, l.skip + 2 * 15 + 6);
    // Elements at least as big as the alignment: no padding.
    let f = src(GL_RGB, GL_FLOAT);
    let l = ImageLayout::new(
        3,
        2,
        1,
        f,
        &PixelStorage {
            alignment: 4,
            ..Default::default()
        },
    );
    assert_eq!(l.row_stride, 36);
    let data: Vec<u8> = (0..l.total as u32).map(|v| v as u8).collect();
    assert!(unpack_image(&data[..l.total - 1], 3, 2, 1, f, &PixelStorage::default()).is_err());
}

#[test]
fn get_tex_image_packing_round_trips() {
    for (f, t) in [
        (GL_RGBA, GL_UNSIGNED_BYTE),
        (GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4_REV),
        (GL_RGBA, GL_UNSIGNED_INT_10_10_10_2),
        (GL_RGB, GL_UNSIGNED_SHORT_5_6_5),
        (GL_RGBA, GL_FLOAT),
        (GL_RGBA, GL_SHORT),
    ] {
        let s = src(f, t);
        let c = [1.0, 0.0, 1.0, 1.0];
        let mut buf = [0u8; 16];
        write_rgba(c, &mut buf, s, false);
        let back = read_rgba(&buf, 0, s, false);
        for k in 0..s.format.components() {
            assert!((back[k] - c[k]).abs() < 1e-4, "{f:#x} {t:#x}: {back:?}");
        }
    }
}

#[test]
fn table_3_15_expands_each_base_format() {
    let c = [0.2f32, 0.4, 0.6, 0.8];
    assert_eq!(
        BaseFormat::Alpha.texel_from_rgba(c, 0.0, 1.0),
        [0.0, 0.0, 0.0, 0.8]
    );
    assert_eq!(
        BaseFormat::Luminance.texel_from_rgba(c, 0.0, 1.0),
        [0.2, 0.2, 0.2, 1.0]
    );
    assert_eq!(BaseFormat::Intensity.texel_from_rgba(c, 0.0, 1.0), [0.2; 4]);
    assert_eq!(
        BaseFormat::Rgb.texel_from_rgba(c, 0.0, 1.0),
        [0.2, 0.4, 0.6, 1.0]
    );
    assert_eq!(BaseFormat::from_internal(3).unwrap(), BaseFormat::Rgb);
    assert_eq!(
        BaseFormat::from_internal(GL_LUMINANCE8_ALPHA8 as i32).unwrap(),
        BaseFormat::LuminanceAlpha
    );
    assert!(BaseFormat::from_internal(5).is_err());
    assert!(BaseFormat::from_internal(GL_DEPTH_COMPONENT as i32).is_err());
}

#[test]
fn object_names_bind_and_delete() {
    let mut st = TextureState::default();
    let names = st.objects.gen(2);
    assert_eq!(names, vec![1, 2]);
    assert!(
        !st.objects.is_texture(1),
        "a generated name is no texture until bound"
    );
    st.bind(Target::Tex2D, 1).unwrap();
    assert!(st.objects.is_texture(1));
    assert_eq!(st.binding(Target::Tex2D), 1);
    assert!(
        st.bind(Target::Tex1D, 1).is_err(),
        "a name's target is fixed on first bind"
    );
    st.bound_object_mut(Target::Tex2D)
        .params
        .set(TexParam::MinFilter(MinFilter::Linear));
    assert_eq!(
        st.objects.get(Target::Tex2D, 0).params.min_filter,
        MinFilter::NearestMipmapLinear
    );
    st.delete(&[1, 0, 77]);
    assert_eq!(st.binding(Target::Tex2D), 0);
    assert!(!st.objects.is_texture(1));
    // Binding an unused name creates it; a new gen skips names in use.
    st.bind(Target::Tex3D, 3).unwrap();
    assert_eq!(st.objects.gen(1), vec![4]);
}

#[test]
fn image_targets_by_dimension() {
    assert!(ImageTarget::from_gl(GL_TEXTURE_2D, 1).is_err());
    let t = ImageTarget::from_gl(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 2).unwrap();
    assert_eq!((t.target, t.face, t.proxy), (Target::CubeMap, 3, false));
    assert!(ImageTarget::from_gl(GL_TEXTURE_CUBE_MAP, 2).is_err());
    assert!(ImageTarget::from_gl_any(GL_PROXY_TEXTURE_3D).unwrap().proxy);
}

/// An image of `base` with pseudo-random texels from `seed`.
fn image(base: BaseFormat, size: [usize; 3], dims: usize, border: usize, seed: u64) -> TexImage {
    let full: [usize; 3] = std::array::from_fn(|k| if k < dims { size[k] + 2 * border } else { 1 });
    let n = full[0] * full[1] * full[2];
    let mut x = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    let rgba: Vec<[f32; 4]> = (0..n)
        .map(|_| {
            std::array::from_fn(|_| {
                x = x
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                (x >> 56) as f32 / 255.0
            })
        })
        .collect();
    TexImage::from_rgba(full, dims, border, base.to_gl() as i32, base, &rgba)
}

/// An object with a full mipmap chain from `size` (every face for a cube map).
fn mipmapped(
    target: Target,
    base: BaseFormat,
    size: [usize; 3],
    border: usize,
    seed: u64,
) -> TextureObject {
    let mut o = TextureObject::new(target);
    let dims = target.dims();
    for face in 0..target.faces() {
        let mut s = size;
        for level in 0.. {
            o.set_image(
                face,
                level,
                Some(image(
                    base,
                    s,
                    dims,
                    border,
                    seed + level as u64 * 7 + face as u64,
                )),
            );
            if s[..dims].iter().all(|&v| v == 1) {
                break;
            }
            s = s.map(|v| (v / 2).max(1));
        }
    }
    o
}

#[test]
fn completeness_rules() {
    let mut o = mipmapped(Target::Tex2D, BaseFormat::Rgb, [4, 2, 1], 0, 1);
    assert_eq!(o.complete().unwrap().level_count(), 3);
    o.set_image(0, 2, None);
    assert!(
        o.complete().is_none(),
        "a missing level with a mipmap filter"
    );
    o.params.set(TexParam::MinFilter(MinFilter::Linear));
    assert!(
        o.complete().is_some(),
        "only the base level without mipmaps"
    );
    o.params
        .set(TexParam::MinFilter(MinFilter::LinearMipmapLinear));
    o.params.set(TexParam::MaxLevel(1));
    assert_eq!(o.complete().unwrap().level_count(), 2);
    o.set_image(0, 1, Some(image(BaseFormat::Rgba, [2, 1, 1], 2, 0, 3)));
    assert!(o.complete().is_none(), "levels of another format");
    o.params.set(TexParam::BaseLevel(2));
    assert!(o.complete().is_none(), "BASE_LEVEL > MAX_LEVEL");
    let mut cube = mipmapped(Target::CubeMap, BaseFormat::Rgb, [4, 4, 1], 0, 2);
    assert!(cube.complete().is_some());
    cube.set_image(3, 1, None);
    assert!(cube.complete().is_none(), "a face missing a level");
    let cube = mipmapped(Target::CubeMap, BaseFormat::Rgb, [4, 2, 1], 0, 2);
    assert!(cube.complete().is_none(), "non-square faces");
    let empty = TextureObject::new(Target::Tex1D);
    assert!(empty.complete().is_none());
}

fn texture_2x2(filter: (MinFilter, MagFilter), wrap: Wrap) -> CompleteTexture {
    let mut o = TextureObject::new(Target::Tex2D);
    let rgba = [
        [1.0, 0.0, 0.0, 1.0],
        [0.0, 1.0, 0.0, 1.0],
        [0.0, 0.0, 1.0, 1.0],
        [1.0, 1.0, 1.0, 1.0],
    ];
    o.set_image(
        0,
        0,
        Some(TexImage::from_rgba(
            [2, 2, 1],
            2,
            0,
            GL_RGBA as i32,
            BaseFormat::Rgba,
            &rgba,
        )),
    );
    o.params.set(TexParam::MinFilter(filter.0));
    o.params.set(TexParam::MagFilter(filter.1));
    o.params.set(TexParam::Wrap(0, wrap));
    o.params.set(TexParam::Wrap(1, wrap));
    o.params.set(TexParam::BorderColor([0.0, 0.0, 0.0, 0.5]));
    o.complete().unwrap()
}

#[test]
fn nearest_linear_and_wraps_on_a_2x2_texture() {
    let t = texture_2x2((MinFilter::Nearest, MagFilter::Nearest), Wrap::Repeat);
    assert_eq!(
        t.sample([0.25, 0.25, 0.0, 1.0], 0.0, 0.0),
        [1.0, 0.0, 0.0, 1.0]
    );
    assert_eq!(
        t.sample([0.75, 0.25, 0.0, 1.0], 0.0, 0.0),
        [0.0, 1.0, 0.0, 1.0]
    );
    assert_eq!(
        t.sample([1.75, -0.75, 0.0, 1.0], 0.0, 0.0),
        [0.0, 1.0, 0.0, 1.0],
        "repeat"
    );
    // q divides.
    assert_eq!(
        t.sample([1.5, 0.5, 0.0, 2.0], 0.0, 0.0),
        [0.0, 1.0, 0.0, 1.0]
    );
    let t = texture_2x2((MinFilter::Linear, MagFilter::Linear), Wrap::Repeat);
    let c = t.sample([0.5, 0.25, 0.0, 1.0], 0.0, 0.0);
    assert_eq!(c, [0.5, 0.5, 0.0, 1.0]);
    // At the edge, REPEAT blends with the other side.
    let c = t.sample([0.0, 0.25, 0.0, 1.0], 0.0, 0.0);
    assert_eq!(c, [0.5, 0.5, 0.0, 1.0]);
    let t = texture_2x2((MinFilter::Linear, MagFilter::Linear), Wrap::ClampToEdge);
    assert_eq!(
        t.sample([0.0, 0.25, 0.0, 1.0], 0.0, 0.0),
        [1.0, 0.0, 0.0, 1.0]
    );
    // CLAMP and CLAMP_TO_BORDER blend with the border colour at the edge.
    let t = texture_2x2((MinFilter::Linear, MagFilter::Linear), Wrap::Clamp);
    assert_eq!(
        t.sample([0.0, 0.25, 0.0, 1.0], 0.0, 0.0),
        [0.5, 0.0, 0.0, 0.75]
    );
    let t = texture_2x2(
        (MinFilter::Nearest, MagFilter::Nearest),
        Wrap::ClampToBorder,
    );
    assert_eq!(
        t.sample([-0.1, 0.25, 0.0, 1.0], 0.0, 0.0),
        [0.0, 0.0, 0.0, 0.5]
    );
    let t = texture_2x2(
        (MinFilter::Nearest, MagFilter::Nearest),
        Wrap::MirroredRepeat,
    );
    assert_eq!(
        t.sample([1.25, 0.25, 0.0, 1.0], 0.0, 0.0),
        [0.0, 1.0, 0.0, 1.0],
        "mirrored"
    );
    assert_eq!(
        t.sample([1.75, 0.25, 0.0, 1.0], 0.0, 0.0),
        [1.0, 0.0, 0.0, 1.0],
        "mirrored"
    );
}

#[test]
fn min_mag_switch_point() {
    // LINEAR magnification with NEAREST_MIPMAP_NEAREST minification: c = 0.5, so λ = 0.4
    // still magnifies (bilinear on level 0).
    let mut o = mipmapped(Target::Tex2D, BaseFormat::Rgba, [2, 2, 1], 0, 5);
    o.params
        .set(TexParam::MinFilter(MinFilter::NearestMipmapNearest));
    let t = o.complete().unwrap();
    let at = [0.5, 0.5, 0.0, 1.0];
    let mag = t.sample(at, 0.4, 0.0);
    let l0 = t.level(0, 0);
    let avg: [f32; 4] = std::array::from_fn(|k| {
        (0..4)
            .map(|i| l0.texel(i % 2, i / 2, 0)[k] as f32 / 255.0)
            .sum::<f32>()
            / 4.0
    });
    for k in 0..4 {
        assert!((mag[k] - avg[k]).abs() < 1e-6);
    }
    // λ = 0.6 minifies: NEAREST on level 1 (1 × 1).
    let l1 = t.level(0, 1).texel(0, 0, 0).map(|c| c as f32 / 255.0);
    assert_eq!(t.sample(at, 0.6, 0.0), l1);
    // Far above the pyramid: the last level; far below: level 0.
    assert_eq!(t.sample(at, 1e9, 0.0), l1);
    assert_eq!(t.sample(at, f32::NEG_INFINITY, 0.0), mag);
    // The unit's bias moves λ.
    assert_eq!(t.sample(at, 0.4, 0.2), l1);
}

#[test]
fn lambda_is_log2_of_the_longer_scaled_derivative() {
    assert_eq!(
        lambda(
            [1.0 / 64.0, 0.0, 0.0],
            [0.0, 1.0 / 64.0, 0.0],
            [256.0, 256.0, 0.0]
        ),
        2.0
    );
    assert_eq!(
        lambda([0.0, 0.0, 0.0], [0.0, 3.0 / 16.0, 0.0], [16.0, 16.0, 0.0]).exp2(),
        3.0
    );
    assert_eq!(
        lambda([0.0; 3], [0.0; 3], [16.0, 16.0, 0.0]),
        f32::NEG_INFINITY
    );
}

#[test]
fn cube_faces_by_table_3_21() {
    assert_eq!(cube_face(1.0, 0.0, 0.0), (0, 0.5, 0.5));
    assert_eq!(cube_face(-1.0, 0.5, 0.0), (1, 0.5, 0.25));
    assert_eq!(cube_face(0.0, 1.0, 0.5), (2, 0.5, 0.75));
    assert_eq!(cube_face(0.5, -1.0, 0.0), (3, 0.75, 0.5));
    assert_eq!(cube_face(0.5, 0.0, 1.0), (4, 0.75, 0.5));
    assert_eq!(cube_face(0.5, 0.0, -1.0), (5, 0.25, 0.5));
}

#[test]
fn env_tables_and_combine() {
    let prim = [0.5, 0.5, 0.5, 0.5];
    let tex = [0.2, 0.2, 0.2, 0.2];
    let mut env = TexEnv::default();
    // MODULATE of an intensity texture scales alpha too.
    assert_eq!(
        env.apply(BaseFormat::Intensity, tex, prim, prim, &[]),
        Some([0.1; 4])
    );
    env.set(EnvParam::Mode(EnvMode::Replace));
    assert_eq!(
        env.apply(BaseFormat::Luminance, [0.2, 0.2, 0.2, 1.0], prim, prim, &[]),
        Some([0.2, 0.2, 0.2, 0.5])
    );
    env.set(EnvParam::Mode(EnvMode::Blend));
    env.set(EnvParam::Color([1.0, 0.0, 0.0, 1.0]));
    let c = env
        .apply(BaseFormat::Rgb, [1.0, 0.0, 0.5, 1.0], prim, prim, &[])
        .unwrap();
    assert_eq!(c, [1.0, 0.5, 0.25, 0.5]);
    env.set(EnvParam::Mode(EnvMode::Combine));
    env.set(EnvParam::CombineRgb(CombineFn::Dot3Rgba));
    env.set(EnvParam::SourceRgb(1, Source::Constant));
    let c = env
        .apply(BaseFormat::Rgb, [1.0, 0.5, 0.5, 1.0], prim, prim, &[])
        .unwrap();
    assert_eq!(
        c, [1.0; 4],
        "4 · (0.5 · 0.5 + 0 · −0.5 + 0 · −0.5) with the constant (1, 0, 0)"
    );
    env.set(EnvParam::CombineRgb(CombineFn::Interpolate));
    env.set(EnvParam::SourceRgb(2, Source::PrimaryColor));
    env.set(EnvParam::OperandRgb(2, Operand::SrcAlpha));
    let c = env
        .apply(BaseFormat::Rgb, [1.0, 1.0, 1.0, 1.0], prim, prim, &[])
        .unwrap();
    assert_eq!(&c[..3], &[1.0, 0.5, 0.5]);
    // A crossbar source naming a unit without texture: the unit passes its input on.
    env.set(EnvParam::SourceRgb(0, Source::TextureUnit(3)));
    assert_eq!(
        env.apply(BaseFormat::Rgb, tex, prim, prim, &[None; 4]),
        None
    );
    assert!(EnvParam::scalar(GL_TEXTURE_ENV, GL_RGB_SCALE, 3.0, 4).is_err());
    assert!(EnvParam::scalar(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGB as f64, 4).is_err());
    assert!(EnvParam::scalar(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE4 as f64, 4).is_err());
}

#[test]
fn texgen_functions() {
    use glam::{DMat4, DVec3, Vec3, Vec4};
    // The eye plane z = 0 specified under a translation by (0, 0, −5): in eye space it is the
    // plane z = −5, so the eye point (0, 0, −5) gives 0.
    let m = DMat4::from_translation(DVec3::new(0.0, 0.0, -5.0));
    let p = texgen::eye_plane_at_specification(Vec4::new(0.0, 0.0, 1.0, 0.0), &m);
    assert_eq!(texgen::eye_linear(p, Vec4::new(1.0, 2.0, -5.0, 1.0)), 0.0);
    assert_eq!(texgen::eye_linear(p, Vec4::new(0.0, 0.0, -3.0, 1.0)), 2.0);
    // Looking straight at a surface facing the eye: the sphere map's centre.
    let (s, t) = texgen::sphere_map(Vec4::new(0.0, 0.0, -1.0, 1.0), Vec3::Z);
    assert_eq!((s, t), (0.5, 0.5));
    // Degenerate r = (0, 0, −1): no NaN.
    let (s, t) = texgen::sphere_map(Vec4::new(0.0, 0.0, -1.0, 1.0), Vec3::ZERO);
    assert!(s.is_finite() && t.is_finite());
    let r = texgen::reflection_map(Vec4::new(0.0, 0.0, -1.0, 1.0), Vec3::Z);
    assert_eq!(r, Vec3::Z);
    assert!(!texgen::mode_allowed(3, texgen::TexGenMode::ReflectionMap));
    assert!(!texgen::mode_allowed(2, texgen::TexGenMode::SphereMap));
}

#[test]
fn snapshot_of_untextured_and_incomplete_state_is_none() {
    let mut st = TextureState::default();
    assert!(TextureSnapshot::build(&st).is_none());
    st.units[0].enabled[Target::Tex2D.index()] = true;
    assert!(
        TextureSnapshot::build(&st).is_none(),
        "the default texture has no image"
    );
    *st.objects.get_mut(Target::Tex2D, 0) =
        mipmapped(Target::Tex2D, BaseFormat::Rgb, [2, 2, 1], 0, 9);
    st.units[1].enabled[Target::Tex1D.index()] = true;
    let snap = TextureSnapshot::build(&st).unwrap();
    assert_eq!(snap.units.len(), 1);
    let c = snap.shade(&[[0.25, 0.25, 0.0, 1.0]; 4], &[0.0; 4], [1.0; 4]);
    let t = snap.units[0].texture.level(0, 0).texel(0, 0, 0);
    assert_eq!(
        c,
        [
            t[0] as f32 / 255.0,
            t[1] as f32 / 255.0,
            t[2] as f32 / 255.0,
            1.0
        ]
    );
}

#[test]
fn extremes_never_panic() {
    for target in [Target::Tex1D, Target::Tex2D, Target::Tex3D, Target::CubeMap] {
        for border in [0, 1] {
            let mut o = mipmapped(target, BaseFormat::Rgba, [1, 1, 1], border, 3);
            for min in [
                MinFilter::Nearest,
                MinFilter::LinearMipmapLinear,
                MinFilter::NearestMipmapNearest,
            ] {
                for wrap in [
                    Wrap::Repeat,
                    Wrap::Clamp,
                    Wrap::ClampToEdge,
                    Wrap::ClampToBorder,
                    Wrap::MirroredRepeat,
                ] {
                    o.params.set(TexParam::MinFilter(min));
                    (0..3).for_each(|k| o.params.set(TexParam::Wrap(k, wrap)));
                    let t = o.complete().unwrap();
                    for v in [
                        f32::NAN,
                        f32::INFINITY,
                        f32::NEG_INFINITY,
                        1e30,
                        -1e30,
                        0.0,
                        1.0,
                    ] {
                        for l in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 1e9, -1e9] {
                            let c = t.sample([v, v, v, 1.0], l, 0.0);
                            assert!(c.iter().all(|x| (0.0..=1.0).contains(x)), "{c:?}");
                            let c = t.sample([0.5, v, 0.5, v], l, f32::NAN);
                            assert!(c.iter().all(|x| (0.0..=1.0).contains(x)), "{c:?}");
                        }
                    }
                }
            }
        }
    }
}

fn base_strategy() -> impl Strategy<Value = BaseFormat> {
    prop_oneof![
        Just(BaseFormat::Alpha),
        Just(BaseFormat::Luminance),
        Just(BaseFormat::LuminanceAlpha),
        Just(BaseFormat::Intensity),
        Just(BaseFormat::Rgb),
        Just(BaseFormat::Rgba),
    ]
}

fn wrap_strategy() -> impl Strategy<Value = Wrap> {
    prop_oneof![
        Just(Wrap::Repeat),
        Just(Wrap::Clamp),
        Just(Wrap::ClampToEdge),
        Just(Wrap::ClampToBorder),
        Just(Wrap::MirroredRepeat),
    ]
}

fn min_strategy() -> impl Strategy<Value = MinFilter> {
    prop_oneof![
        Just(MinFilter::Nearest),
        Just(MinFilter::Linear),
        Just(MinFilter::NearestMipmapNearest),
        Just(MinFilter::LinearMipmapNearest),
        Just(MinFilter::NearestMipmapLinear),
        Just(MinFilter::LinearMipmapLinear),
    ]
}

/// Coordinates: ordinary ones, texel centres and edges, ±1e6, NaN.
fn coord_strategy() -> impl Strategy<Value = f32> {
    prop_oneof![
        6 => -3.0f32..3.0,
        1 => (-8i32..16).prop_map(|k| k as f32 / 8.0),
        1 => prop_oneof![Just(1e6f32), Just(-1e6), Just(999_999.94), Just(f32::NAN)],
    ]
}

/// λ: around the pyramid, the switch points exactly, and far outside.
fn lambda_strategy() -> impl Strategy<Value = f32> {
    prop_oneof![
        6 => -2.0f32..6.0,
        1 => prop_oneof![Just(0.0f32), Just(0.5), Just(-1e6), Just(1e6), Just(f32::NAN)],
        1 => (0i32..12).prop_map(|k| k as f32 * 0.5),
    ]
}

fn target_strategy() -> impl Strategy<Value = Target> {
    prop_oneof![
        Just(Target::Tex1D),
        Just(Target::Tex2D),
        Just(Target::Tex3D),
        Just(Target::CubeMap),
    ]
}

proptest! {
    // Cube-map ties and f32-unrepresentable directions are rejected (see the body): allow
    // for them.
    #![proptest_config(ProptestConfig { max_global_rejects: 1 << 20, ..ProptestConfig::with_cases(3000) })]

    #[test]
    fn sampler_matches_reference(
        target in target_strategy(),
        base in base_strategy(),
        size in (1usize..9, 1usize..9, 1usize..5),
        border in 0usize..2,
        min in min_strategy(),
        linear_mag in any::<bool>(),
        wraps in (wrap_strategy(), wrap_strategy(), wrap_strategy()),
        levels in (0i32..3, 0i32..12),
        lods in (-3.0f32..3.0, -1.0f32..8.0, -2.0f32..2.0),
        border_color in proptest::array::uniform4(0.0f32..=1.0),
        coord in proptest::array::uniform4(coord_strategy()),
        q in prop_oneof![4 => Just(1.0f32), 1 => 0.25f32..4.0],
        lambda in lambda_strategy(),
        unit_bias in -1.0f32..1.0,
        seed in any::<u64>(),
    ) {
        let size = if target == Target::CubeMap { [size.0, size.0, 1] } else { [size.0, size.1, size.2] };
        let mut o = mipmapped(target, base, size, border, seed);
        o.params.set(TexParam::MinFilter(min));
        o.params.set(TexParam::MagFilter(if linear_mag { MagFilter::Linear } else { MagFilter::Nearest }));
        o.params.set(TexParam::Wrap(0, wraps.0));
        o.params.set(TexParam::Wrap(1, wraps.1));
        o.params.set(TexParam::Wrap(2, wraps.2));
        o.params.set(TexParam::BaseLevel(levels.0.min(levels.1)));
        o.params.set(TexParam::MaxLevel(levels.1));
        o.params.set(TexParam::MinLod(lods.0));
        o.params.set(TexParam::MaxLod(lods.0 + lods.1));
        o.params.set(TexParam::LodBias(lods.2));
        o.params.set(TexParam::BorderColor(border_color));
        let Some(t) = o.complete() else {
            // Only a base level past the chain is incomplete here.
            prop_assert!(o.image(0, levels.0.min(levels.1) as usize).is_none());
            return Ok(());
        };
        // f32 cannot divide a coordinate of 10^6 by q and keep its fraction: the extremes are
        // tested with q = 1.
        let q = if coord.iter().any(|c| c.abs() > 1e5) { 1.0 } else { q };
        let coord = [coord[0], coord[1], coord[2], q];
        if target == Target::CubeMap {
            // At a face's edge (the minor coordinate within 1e-6 of the major one) f32 cannot
            // tell the edge texel from the one beyond it: such directions are left out.
            let m = coord[..3].iter().map(|c| (*c as f64).abs()).fold(0.0, f64::max);
            let near_edge = coord[..3].iter().filter(|c| ((c.abs() as f64) - m).abs() <= 1e-6 * m).count() > 1;
            prop_assume!(!near_edge || m == 0.0);
            // Nor can it hold 1 + r for a minor coordinate r·m with 0 < |r| < 10⁻⁶ (the face
            // coordinate (1 + r)/2 rounds to the centre line, which may be a texel boundary).
            let tiny = coord[..3].iter().any(|c| {
                let r = (*c as f64).abs() / m;
                r > 0.0 && r < 1e-6
            });
            prop_assume!(!tiny);
            // A face coordinate (c/m + 1)/2 exactly on a texel boundary of some level (2/7 of
            // a 7-texel face) is a tie that f32 and f64 round to different sides of.
            let major = coord[..3].iter().position(|c| (c.abs() as f64) == m);
            let tie = coord[..3].iter().enumerate().any(|(i, c)| {
                let r = ((*c as f64) / m + 1.0) / 2.0;
                Some(i) != major && (1..=8).any(|n| {
                    let u = r * n as f64;
                    (u - u.round()).abs() < 1e-4
                })
            });
            prop_assume!(!tie);
        }
        let got = t.sample(coord, lambda, unit_bias);
        let want = reference::sample(&t, coord.map(|c| c as f64), lambda as f64, unit_bias as f64);
        for k in 0..4 {
            prop_assert!(
                (got[k] as f64 - want[k]).abs() * 255.0 <= 1.0,
                "component {}: {:?} vs {:?}", k, got, want
            );
        }
    }

    #[test]
    fn environment_matches_reference(
        base in base_strategy(),
        mode in prop_oneof![Just(EnvMode::Modulate), Just(EnvMode::Decal), Just(EnvMode::Blend),
                            Just(EnvMode::Replace), Just(EnvMode::Add), Just(EnvMode::Combine)],
        funcs in (0usize..8, 0usize..6),
        sources in proptest::array::uniform6(0usize..6),
        operands in proptest::array::uniform6(0usize..4),
        scales in (0usize..3, 0usize..3),
        env_color in proptest::array::uniform4(0.0f32..=1.0),
        tex in proptest::array::uniform4(0.0f32..=1.0),
        prev in proptest::array::uniform4(0.0f32..=1.0),
        primary in proptest::array::uniform4(0.0f32..=1.0),
        other in proptest::option::of(proptest::array::uniform4(0.0f32..=1.0)),
    ) {
        let fns = [CombineFn::Replace, CombineFn::Modulate, CombineFn::Add, CombineFn::AddSigned,
                   CombineFn::Interpolate, CombineFn::Subtract, CombineFn::Dot3Rgb, CombineFn::Dot3Rgba];
        let srcs = [Source::Texture, Source::TextureUnit(1), Source::Constant, Source::PrimaryColor,
                    Source::Previous, Source::TextureUnit(0)];
        let ops = [Operand::SrcColor, Operand::OneMinusSrcColor, Operand::SrcAlpha, Operand::OneMinusSrcAlpha];
        let sc = [1.0, 2.0, 4.0];
        let env = TexEnv {
            mode,
            color: env_color,
            combine_rgb: fns[funcs.0],
            combine_alpha: fns[funcs.1],
            source_rgb: [srcs[sources[0]], srcs[sources[1]], srcs[sources[2]]],
            source_alpha: [srcs[sources[3]], srcs[sources[4]], srcs[sources[5]]],
            operand_rgb: [ops[operands[0]], ops[operands[1]], ops[operands[2]]],
            operand_alpha: [ops[2 + operands[3] % 2], ops[2 + operands[4] % 2], ops[2 + operands[5] % 2]],
            rgb_scale: sc[scales.0],
            alpha_scale: sc[scales.1],
            lod_bias: 0.0,
        };
        let tex = base.texel_from_rgba(tex, 0.0, 1.0);
        let textures = [Some(tex), other, None, None];
        let got = env.apply(base, tex, prev, primary, &textures);
        let d = |c: [f32; 4]| c.map(|x| x as f64);
        let want = reference::environment(&env, base, d(tex), d(prev), d(primary),
                                          &textures.map(|t| t.map(d)));
        prop_assert_eq!(got.is_some(), want.is_some());
        if let (Some(g), Some(w)) = (got, want) {
            for k in 0..4 {
                prop_assert!((g[k] as f64 - w[k]).abs() * 255.0 <= 1.0, "{:?} vs {:?}", g, w);
            }
        }
    }
}

#[test]
fn lambda_is_ignored_only_where_it_cannot_matter() {
    let mut o = mipmapped(Target::Tex2D, BaseFormat::Rgba, [8, 8, 1], 0, 5);
    let pairs = [
        (MinFilter::Linear, MagFilter::Linear, false),
        (MinFilter::Nearest, MagFilter::Nearest, false),
        (MinFilter::Nearest, MagFilter::Linear, true),
        (MinFilter::Linear, MagFilter::Nearest, true),
        (MinFilter::LinearMipmapLinear, MagFilter::Linear, true),
        (MinFilter::NearestMipmapNearest, MagFilter::Nearest, true),
    ];
    for (min, mag, matters) in pairs {
        o.params.set(TexParam::MinFilter(min));
        o.params.set(TexParam::MagFilter(mag));
        let t = o.complete().unwrap();
        assert_eq!(t.lambda_matters(), matters, "{min:?}/{mag:?}");
        let mut differs = false;
        for i in 0..64 {
            let st = [i as f32 * 0.137 - 1.3, i as f32 * 0.071 + 0.02, 0.0, 1.0];
            let at0 = t.sample(st, 0.0, 0.0);
            for l in [-3.0, -0.2, 0.4, 1.7, 2.5, 9.0, f32::NAN] {
                let c = t.sample(st, l, 0.0);
                differs |= c != at0;
                if !matters {
                    assert_eq!(c, at0, "{min:?}/{mag:?} at λ {l}");
                }
            }
        }
        // (Where λ matters it does change some colour here: the test can see it.)
        assert_eq!(differs, matters, "{min:?}/{mag:?}");
    }
}

#[test]
fn unrolled_2d_linear_equals_the_general_loop() {
    // A 2D texture filtered by `linear_2d` against the same image sampled as a 3D texture
    // one texel deep (the general loop's path). At r = 0.5 its third weights are exactly 1
    // and 0, so its sum is the 2D one term by term, plus zeros: the same bits.
    for wrap in [
        Wrap::Repeat,
        Wrap::ClampToEdge,
        Wrap::MirroredRepeat,
        Wrap::Clamp,
    ] {
        let mut o2 = mipmapped(Target::Tex2D, BaseFormat::Rgba, [8, 4, 1], 0, 9);
        o2.params.set(TexParam::MinFilter(MinFilter::Linear));
        o2.params.set(TexParam::MagFilter(MagFilter::Linear));
        (0..3).for_each(|k| o2.params.set(TexParam::Wrap(k, wrap)));
        let t2 = o2.complete().unwrap();
        let mut o3 = TextureObject::new(Target::Tex3D);
        let img = t2.level(0, 0).clone();
        let mut img3 = img.clone();
        img3.depth = 1;
        o3.set_image(0, 0, Some(img3));
        o3.params = o2.params;
        let t3 = o3.complete().unwrap();
        for i in 0..400 {
            let s = i as f32 * 0.0173 - 2.1;
            let t = (i * 7 % 400) as f32 * 0.0191 - 1.7;
            for (s, t) in [(s, t), (s * 1e3, t), (0.0, -0.0), (1.0, 1.0), (-1e-8, 0.5)] {
                let got = t2.sample([s, t, 0.0, 1.0], 0.0, 0.0);
                let want = t3.sample([s, t, 0.5, 1.0], 0.0, 0.0);
                let bits = |c: [f32; 4]| c.map(f32::to_bits);
                assert_eq!(bits(got), bits(want), "{wrap:?} at ({s}, {t})");
            }
        }
    }
}
