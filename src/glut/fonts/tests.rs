//! The generated font tables against facts: known glyph bits of the X11 fonts, and every
//! metric equal to what freeglut 3.4 reports. The freeglut values were measured with
//! scripts/measure_freeglut_fonts.c (built with `cc … -lglut -lGL` against the system
//! freeglut 3.4.0 and run under xvfb-run), which prints glutBitmapHeight, glutBitmapWidth,
//! glutStrokeWidth(f) and glutStrokeHeight for every code 0..=255.

use super::*;
use crate::glut::text::*;

/// (font, glutBitmapHeight, glutBitmapWidth of codes 0..=255) as freeglut 3.4 reports them.
const FREEGLUT_BITMAP_METRICS: [(&BitmapFont, i32, &str); 7] = [
    (
        &FIXED_9_BY_15,
        16,
        concat!(
            "0 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 ",
            "9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 ",
            "9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 ",
            "9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 ",
            "9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 ",
            "9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 ",
            "9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 ",
        ),
    ),
    (
        &FIXED_8_BY_13,
        14,
        concat!(
            "0 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 ",
            "8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 ",
            "8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 ",
            "8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 ",
            "8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 ",
            "8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 ",
            "8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 ",
        ),
    ),
    (
        &TIMES_ROMAN_10,
        14,
        concat!(
            "0 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 3 4 5 5 8 8 3 ",
            "4 4 5 6 3 7 3 3 5 5 5 5 5 5 5 5 5 5 3 3 5 6 5 4 9 8 6 7 7 6 6 7 8 4 4 7 6 10 8 ",
            "7 6 7 7 5 6 8 8 10 8 8 6 3 3 3 5 5 3 4 5 4 5 4 4 5 5 3 3 5 4 8 5 5 5 5 4 4 4 5 ",
            "5 8 6 5 5 4 2 4 7 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 ",
            "2 2 2 3 5 5 5 5 2 5 5 9 4 5 7 4 9 4 4 6 3 3 3 5 6 2 4 3 4 5 8 8 8 4 8 8 8 8 8 8 ",
            "9 7 6 6 6 6 4 4 4 4 7 8 7 7 7 7 7 6 8 8 8 8 8 8 6 5 4 4 4 4 4 4 6 4 4 4 4 4 4 4 ",
            "4 4 5 5 5 5 5 5 5 6 5 5 5 5 5 5 5 5 ",
        ),
    ),
    (
        &TIMES_ROMAN_24,
        29,
        concat!(
            "0 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 8 10 13 12 19 ",
            "18 8 8 8 12 14 7 14 6 7 12 12 12 12 12 12 12 12 12 12 6 7 13 14 13 11 22 17 16 ",
            "16 17 15 14 18 19 8 11 17 14 22 18 18 15 18 16 13 16 18 17 23 18 16 15 8 7 8 11 ",
            "13 7 11 12 11 12 11 7 12 13 6 6 12 6 20 13 12 12 12 8 10 7 13 11 17 13 11 10 10 ",
            "6 10 13 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 6 8 ",
            "12 12 13 14 6 12 8 19 8 13 14 9 19 8 9 14 7 7 8 13 11 6 8 7 8 12 18 18 18 11 17 ",
            "17 17 17 17 17 21 16 15 15 15 15 8 8 8 8 17 18 18 18 18 18 18 14 18 18 18 18 18 ",
            "16 15 12 11 11 11 11 11 11 16 11 11 11 11 11 6 6 6 6 12 13 12 12 12 12 12 14 12 ",
            "13 13 13 13 11 12 11 ",
        ),
    ),
    (
        &HELVETICA_10,
        14,
        concat!(
            "0 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 4 6 6 9 8 3 ",
            "4 4 4 6 3 7 3 3 6 6 6 6 6 6 6 6 6 6 3 3 6 5 6 6 11 7 7 8 8 7 6 8 8 3 5 7 6 9 8 ",
            "8 7 8 7 7 5 8 7 9 7 7 7 3 3 3 6 6 3 5 6 5 6 5 4 6 6 2 2 5 2 8 6 6 6 6 4 5 4 5 6 ",
            "8 6 5 5 3 3 3 7 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 ",
            "3 3 3 6 6 5 6 3 6 3 9 4 6 7 4 9 3 4 6 3 3 3 5 6 3 3 3 4 6 9 9 9 6 7 7 7 7 7 7 ",
            "10 8 7 7 7 7 3 3 3 3 8 8 8 8 8 8 8 6 8 8 8 8 8 7 7 5 5 5 5 5 5 5 8 5 5 5 5 5 2 ",
            "2 2 2 6 5 6 6 6 6 6 6 6 5 5 5 5 5 6 5 ",
        ),
    ),
    (
        &HELVETICA_12,
        16,
        concat!(
            "0 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 3 5 7 7 11 9 ",
            "3 4 4 5 7 4 8 3 4 7 7 7 7 7 7 7 7 7 7 3 3 7 7 7 7 12 9 8 9 9 8 8 9 9 3 7 8 7 11 ",
            "9 10 8 10 8 8 7 8 9 11 9 9 9 3 4 3 6 7 3 7 7 7 7 7 3 7 7 3 3 6 3 9 7 7 7 7 4 6 ",
            "3 7 7 9 6 7 6 4 3 4 7 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 ",
            "4 4 4 4 4 3 7 7 7 7 3 6 3 11 5 7 8 5 11 4 5 7 4 4 2 7 7 3 3 4 5 7 10 10 10 7 9 ",
            "9 9 9 9 9 11 9 8 8 8 8 3 3 3 3 9 9 10 10 10 10 10 7 10 8 8 8 8 9 8 7 7 7 7 7 7 ",
            "7 11 7 7 7 7 7 3 3 3 3 7 7 7 7 7 7 7 7 7 7 7 7 7 7 7 7 ",
        ),
    ),
    (
        &HELVETICA_18,
        23,
        concat!(
            "0 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 6 5 10 10 16 ",
            "13 4 6 6 7 10 5 11 5 5 10 10 10 10 10 10 10 10 10 10 5 5 10 11 10 10 18 12 13 ",
            "14 13 11 11 14 13 6 10 13 10 16 13 15 12 15 12 13 12 13 14 18 13 14 12 5 5 5 9 ",
            "10 4 9 11 10 11 10 6 11 10 4 4 9 4 14 10 11 11 11 6 9 6 10 10 14 10 10 9 6 4 6 ",
            "10 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 5 6 10 10 ",
            "10 10 4 10 6 15 7 9 11 7 14 5 7 10 6 6 4 10 10 4 5 6 7 9 15 15 15 10 12 12 12 ",
            "12 12 12 18 14 11 11 11 11 6 6 6 6 13 13 15 15 15 15 15 10 15 13 13 13 13 14 12 ",
            "9 9 9 9 9 9 9 15 10 10 10 10 10 4 4 4 4 11 10 11 11 11 11 11 10 11 10 10 10 10 ",
            "10 11 10 ",
        ),
    ),
];

/// glutStrokeWidth (rounded) of GLUT_STROKE_ROMAN for codes 0..=255, as freeglut 3.4 reports it.
const FREEGLUT_ROMAN_INT_WIDTHS: &str = concat!(
    "0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 105 27 51 79 76 ",
    "97 102 14 47 48 59 97 26 101 26 82 77 67 78 77 80 78 74 77 78 74 26 26 82 97 82 ",
    "74 74 80 84 84 85 78 79 90 89 21 60 79 71 97 89 89 86 88 82 81 72 89 82 101 72 ",
    "80 74 46 78 46 90 104 84 67 70 69 70 69 39 71 71 29 36 63 19 124 71 72 71 71 49 ",
    "62 39 71 61 80 56 66 62 42 24 41 91 67 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 ",
    "0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 ",
    "0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 ",
    "0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 ",
);

fn numbers(s: &str) -> Vec<i32> {
    s.split_whitespace().map(|w| w.parse().unwrap()).collect()
}

#[test]
fn bitmap_metrics_equal_freeglut_for_every_code() {
    for (font, height, widths) in FREEGLUT_BITMAP_METRICS {
        assert_eq!(font.height, height);
        let widths = numbers(widths);
        assert_eq!(widths.len(), 256);
        for (code, &w) in widths.iter().enumerate() {
            assert_eq!(bitmap_width(font, code as i32), w, "code {code}");
        }
        assert_eq!(bitmap_width(font, 256), 0);
        assert_eq!(bitmap_width(font, -1), 0);
    }
    // freeglut: glutBitmapLength(9x15, "Hello") = 45, (Times 24, "Hello, world") = 122,
    // (8x13, "ab\ncde") = 24 (the longest line).
    assert_eq!(bitmap_length(&FIXED_9_BY_15, b"Hello"), 45);
    assert_eq!(bitmap_length(&TIMES_ROMAN_24, b"Hello, world"), 122);
    assert_eq!(bitmap_length(&FIXED_8_BY_13, b"ab\ncde"), 24);
}

#[test]
fn stroke_metrics_equal_freeglut() {
    let widths = numbers(FREEGLUT_ROMAN_INT_WIDTHS);
    for (code, &w) in widths.iter().enumerate() {
        assert_eq!(stroke_width_rounded(&ROMAN, code as i32), w, "code {code}");
        let mono = if (32..128).contains(&code) { 105 } else { 0 };
        assert_eq!(
            stroke_width_rounded(&MONO_ROMAN, code as i32),
            mono,
            "code {code}"
        );
    }
    assert_eq!(stroke_width(&ROMAN, 'A' as i32), 80.4905);
    assert_eq!(stroke_width(&MONO_ROMAN, 'i' as i32), 104.762);
    assert_eq!(STROKE_HEIGHT, 152.381);
    // freeglut: glutStrokeLength(ROMAN, "Hi\nthere") = 297, glutStrokeLengthf 296.8772.
    assert_eq!(stroke_length_rounded(&ROMAN, b"Hi\nthere"), 297);
    assert!((stroke_length(&ROMAN, b"Hi\nthere") - 296.8772).abs() < 1e-3);
}

/// The rows of a glyph as text, top row first ('#' for a 1 bit).
fn picture(font: &BitmapFont, code: u8) -> Vec<String> {
    let g = font.glyph(code as i32).unwrap();
    let stride = (g.width as usize).div_ceil(8);
    let rows = font.rows(g);
    (0..g.height as usize)
        .rev()
        .map(|j| {
            (0..g.width as usize)
                .map(|i| {
                    let bit = rows[j * stride + i / 8] & (0x80 >> (i % 8));
                    if bit != 0 {
                        '#'
                    } else {
                        '.'
                    }
                })
                .collect()
        })
        .collect()
}

#[test]
fn misc_fixed_9x15_capital_a_has_its_known_bits() {
    let g = FIXED_9_BY_15.glyph('A' as i32).unwrap();
    assert_eq!((g.advance, g.xorig, g.yorig), (9, 0, 3));
    // 9x15.bdf's 'A' (BITMAP rows 0800 1400 2200 4100 4100 4100 7F00 4100 4100 4100 in the
    // cell's ink rows), the cell's blank rows dropped.
    let ink: Vec<String> = picture(&FIXED_9_BY_15, b'A')
        .into_iter()
        .filter(|r| r.contains('#'))
        .collect();
    let bdf = [
        0x0800u16, 0x1400, 0x2200, 0x4100, 0x4100, 0x4100, 0x7f00, 0x4100, 0x4100, 0x4100,
    ];
    let expected: Vec<String> = bdf
        .iter()
        .map(|&r| {
            (0..9)
                .map(|i| if r & (0x8000 >> i) != 0 { '#' } else { '.' })
                .collect()
        })
        .collect();
    assert_eq!(ink, expected);
}

#[test]
fn glyphs_sit_on_the_baseline_and_codes_without_glyphs_are_blank() {
    // 'g' descends below the baseline in every font; 'x' does not.
    for (font, _, _) in FREEGLUT_BITMAP_METRICS {
        assert!(picture(font, b'g').last().unwrap().contains('#'));
        let x = font.glyph('x' as i32).unwrap();
        let below = &picture(font, b'x')[(x.height as i32 - x.yorig as i32).max(0) as usize..];
        assert!(below.iter().all(|r| !r.contains('#')), "{below:?}");
        // Code 0 and the C1 controls draw nothing.
        for code in [0, 0x80, 0x9f] {
            let g = font.glyph(code).unwrap();
            assert_eq!((g.width, g.height), (0, 0), "code {code}");
        }
    }
    // The Adobe fonts' code 45 is the wider minus of the old X11 encoding, as in freeglut.
    assert!(bitmap_width(&TIMES_ROMAN_24, 45) > bitmap_width(&TIMES_ROMAN_24, 0xad));
}

#[test]
fn stroke_glyphs_are_scaled_hershey_on_the_baseline() {
    // 'A': three strokes; apex at the capital height 100, feet on the baseline.
    let a = ROMAN.glyph('A' as i32).unwrap();
    let strips: Vec<_> = ROMAN.strips(a).collect();
    assert_eq!(strips.len(), 3);
    let ys: Vec<f32> = strips.iter().flat_map(|s| s.iter().map(|p| p.1)).collect();
    let top = ys.iter().cloned().fold(f32::MIN, f32::max);
    let bottom = ys.iter().cloned().fold(f32::MAX, f32::min);
    assert!(
        (top - 100.0).abs() < 1e-3 && bottom.abs() < 1e-3,
        "{top} {bottom}"
    );
    // Ink centred in the advance.
    let xs: Vec<f32> = strips.iter().flat_map(|s| s.iter().map(|p| p.0)).collect();
    let (l, r) = (
        xs.iter().cloned().fold(f32::MAX, f32::min),
        xs.iter().cloned().fold(f32::MIN, f32::max),
    );
    assert!((l - (a.advance - r)).abs() < 1e-3, "{l} {r} {}", a.advance);
    // 'g' descends, by Hershey's 7 units (33.33 GLUT units) at most.
    let g = ROMAN.glyph('g' as i32).unwrap();
    let low = ROMAN
        .strips(g)
        .flat_map(|s| s.iter().map(|p| p.1))
        .fold(f32::MAX, f32::min);
    assert!((-33.34..-20.0).contains(&low), "{low}");
    // A stroke character is its strips, then the translation by the advance.
    let calls = stroke_character(&ROMAN, 'A' as i32);
    assert_eq!(calls.len(), 4);
    assert_eq!(calls[3], TextCall::Translate(80.4905, 0.0));
    // Newlines: back to the line's start, down by the height.
    let calls = stroke_string(&MONO_ROMAN, b"ab\nc");
    assert!(calls.contains(&TextCall::Translate(-2.0 * 104.762, -STROKE_HEIGHT)));
}
