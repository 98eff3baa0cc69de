//! The format of a picture file, chosen by its extension among those the `image` crate
//! writes here (PNG, PPM/PNM, BMP, GIF); conversion of the PNG frames a program writes; an
//! animated GIF of several frames.

use std::path::{Path, PathBuf};

use std::io::Write;

use image::codecs::gif::{GifEncoder, Repeat};
use image::codecs::pnm::{PnmEncoder, PnmSubtype, SampleEncoding};
use image::{Delay, DynamicImage, ExtendedColorType, Frame, ImageEncoder, ImageFormat, RgbImage};

/// The extensions softgl can write, for messages.
pub fn writable_extensions() -> Vec<&'static str> {
    ImageFormat::all()
        .filter(|f| f.writing_enabled())
        .flat_map(|f| f.extensions_str().iter().copied())
        .filter(|e| *e != "pbm") // one bit per pixel: not for rendered pictures
        .collect()
}

/// The format `path`'s extension asks for, if softgl can write it.
pub fn format_of(path: &Path) -> Result<ImageFormat, String> {
    let wanted = || {
        format!(
            "{}: the extension chooses the picture format, and softgl writes {}",
            path.display(),
            writable_extensions()
                .iter()
                .map(|e| format!(".{e}"))
                .collect::<Vec<_>>()
                .join(", ")
        )
    };
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    match ImageFormat::from_path(path) {
        Ok(f) if f.writing_enabled() && ext.as_deref() != Some("pbm") => Ok(f),
        _ => Err(wanted()),
    }
}

/// Writes `img` in the format `path`'s extension names. The PNM family is written as its
/// extension says, in binary (the `image` crate's own choice for all of them is PAM, P7).
pub fn save(img: &RgbImage, path: &Path) -> Result<(), String> {
    let fail = |e: image::ImageError| format!("cannot write {}: {e}", path.display());
    let format = format_of(path)?;
    if format != ImageFormat::Pnm {
        return img.save(path).map_err(fail);
    }
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    let (subtype, data) = match ext.as_str() {
        "pgm" => (
            PnmSubtype::Graymap(SampleEncoding::Binary),
            DynamicImage::ImageRgb8(img.clone()).to_luma8().into_raw(),
        ),
        "pam" => (PnmSubtype::ArbitraryMap, img.as_raw().clone()),
        _ => (
            PnmSubtype::Pixmap(SampleEncoding::Binary),
            img.as_raw().clone(),
        ),
    };
    let colour = match subtype {
        PnmSubtype::Graymap(_) => ExtendedColorType::L8,
        _ => ExtendedColorType::Rgb8,
    };
    let file = std::fs::File::create(path)
        .map_err(|e| format!("cannot create {}: {e}", path.display()))?;
    let mut w = std::io::BufWriter::new(file);
    PnmEncoder::new(&mut w)
        .with_subtype(subtype)
        .write_image(&data, img.width(), img.height(), colour)
        .map_err(fail)?;
    w.flush()
        .map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// Writes `frame` (a picture file) as `out` in `out`'s format.
pub fn convert(frame: &Path, out: &Path) -> Result<(), String> {
    let img = image::open(frame).map_err(|e| format!("cannot read {}: {e}", frame.display()))?;
    save(&img.to_rgb8(), out)
}

/// Writes one animated GIF of `frames` (each shown `delay_ms`, looping forever).
pub fn write_animated_gif(frames: &[PathBuf], out: &Path, delay_ms: u32) -> Result<(), String> {
    let file =
        std::fs::File::create(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let mut encoder = GifEncoder::new_with_speed(std::io::BufWriter::new(file), 10);
    let fail = |e: image::ImageError| format!("cannot write {}: {e}", out.display());
    encoder.set_repeat(Repeat::Infinite).map_err(fail)?;
    for f in frames {
        let img = image::open(f).map_err(|e| format!("cannot read {}: {e}", f.display()))?;
        let delay = Delay::from_numer_denom_ms(delay_ms.max(10), 1);
        encoder
            .encode_frame(Frame::from_parts(img.to_rgba8(), 0, 0, delay))
            .map_err(fail)?;
    }
    Ok(())
}

/// Checks that `path` holds a picture (exists and is not empty).
pub fn check_written(path: &Path) -> Result<(), String> {
    match std::fs::metadata(path) {
        Ok(m) if m.len() > 0 => Ok(()),
        Ok(_) => Err(format!("{} was written empty", path.display())),
        Err(e) => Err(format!("{} was not written: {e}", path.display())),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn extensions_choose_or_refuse() {
        assert_eq!(format_of(Path::new("a.PNG")), Ok(ImageFormat::Png));
        assert_eq!(format_of(Path::new("x/a.ppm")), Ok(ImageFormat::Pnm));
        assert_eq!(format_of(Path::new("a.gif")), Ok(ImageFormat::Gif));
        let e = format_of(Path::new("a.jpg")).unwrap_err();
        assert!(e.contains(".png") && e.contains(".ppm"), "{e}");
        assert!(format_of(Path::new("noextension")).is_err());
        assert!(format_of(Path::new("a.pbm")).is_err());
    }
}
