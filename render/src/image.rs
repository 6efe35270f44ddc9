//! Images as POV-Ray's image container holds them: pixels already decoded into the working
//! colour space (`Gamma`), with transparency, the palette of colour-mapped images, and what
//! POV-Ray asks of the container (grey, bit depth, alpha, premultiplied). Files are read by
//! `image_read` once per file and decoding, and shared through a process-wide cache.

use crate::image_read;
use lang::ast::{self, GammaCurve, ImageFormat, ImageGamma, ImageSource};
use std::path::PathBuf;
use std::sync::{Arc, Mutex, OnceLock, Weak};

/// One pixel or palette entry: red, green, blue, filter, transmit.
pub type Rgbft = [f32; 5];

/// Decoded pixels.
#[derive(Debug)]
pub enum Pixels {
    /// A colour-mapped image: one palette index per pixel.
    Indexed { index: Vec<u8>, palette: Vec<Rgbft> },
    /// One colour per pixel.
    Direct(Vec<Rgbft>),
}

/// A decoded image.
#[derive(Debug)]
pub struct Image {
    pub width: usize,
    pub height: usize,
    pub pixels: Pixels,
    /// Greyscale container (height fields take the grey value).
    pub grey: bool,
    /// The container's largest integer value (255, 65535); 0 for floating-point formats.
    pub max_value: u32,
    /// Whether some pixel may be transparent (`HasTransparency`).
    pub alpha: bool,
    /// Colours stored multiplied by their alpha.
    pub premultiplied: bool,
}

impl Image {
    /// A 16-bit greyscale image of `width * height` linear values, row 0 at the top.
    pub fn grey16(width: usize, height: usize, values: impl IntoIterator<Item = f32>) -> Image {
        Image {
            width,
            height,
            pixels: Pixels::Direct(values.into_iter().map(|v| [v, v, v, 0.0, 0.0]).collect()),
            grey: true,
            max_value: 65535,
            alpha: false,
            premultiplied: false,
        }
    }

    /// The stored colour of pixel (x, y), row 0 at the top.
    #[inline]
    pub fn pixel(&self, x: usize, y: usize) -> Rgbft {
        let i = y * self.width + x;
        match &self.pixels {
            Pixels::Indexed { index, palette } => {
                palette.get(index[i] as usize).copied().unwrap_or([0.0; 5])
            }
            Pixels::Direct(p) => p[i],
        }
    }

    /// The palette index of pixel (x, y), if the image has a palette.
    #[inline]
    pub fn index(&self, x: usize, y: usize) -> Option<u8> {
        match &self.pixels {
            Pixels::Indexed { index, .. } => Some(index[y * self.width + x]),
            Pixels::Direct(_) => None,
        }
    }

    /// The palette of a colour-mapped image.
    pub fn palette(&self) -> Option<&[Rgbft]> {
        match &self.pixels {
            Pixels::Indexed { palette, .. } => Some(palette),
            Pixels::Direct(_) => None,
        }
    }

    /// The 16-bit height of pixel (x, y) as POV-Ray's `image_height_at` computes it: the
    /// palette index ×256, the grey value, or red and green as high and low byte.
    pub fn height_at(&self, x: usize, y: usize) -> u16 {
        if let Some(i) = self.index(x, y) {
            return u16::from(i) * 256;
        }
        let [r, g, b, _, _] = self.pixel(x, y);
        if self.grey {
            return (r * 65535.0) as u16;
        }
        if self.max_value > 255 || self.max_value == 0 {
            return (grey_f32(r, g, b) * 65535.0) as u16;
        }
        // In double precision, as POV-Ray computes it.
        ((f64::from(r) * 256.0 + f64::from(g)) * 255.0) as u16
    }
}

/// The most pixels an image may have (a bad header must not exhaust memory).
pub const MAX_PIXELS: usize = 1 << 26;

/// Refuses image sizes beyond [`MAX_PIXELS`].
pub fn check_size(w: usize, h: usize) -> Result<(), String> {
    match w.checked_mul(h) {
        Some(n) if n <= MAX_PIXELS => Ok(()),
        _ => Err(format!("image of {w} × {h} pixels is too large")),
    }
}

/// POV-Ray's `GREY_SCALE3` in single precision.
fn grey_f32(r: f32, g: f32, b: f32) -> f32 {
    0.297 * r + 0.589 * g + 0.114 * b
}

/// A gamma transfer: `working.encode(file.decode(x))`, or nothing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gamma {
    file: Option<GammaCurve>,
    working: Option<f64>,
}

impl Gamma {
    pub const NEUTRAL: Gamma = Gamma {
        file: None,
        working: None,
    };

    pub fn new(file: Option<GammaCurve>, working: Option<f64>) -> Gamma {
        Gamma { file, working }
    }

    /// Decodes an integer sample `v` out of `max`.
    pub fn decode_int(&self, v: u32, max: u32) -> f32 {
        self.decode(v as f32 / max as f32)
    }

    pub fn decode(&self, x: f32) -> f32 {
        if *self == Gamma::NEUTRAL {
            return x;
        }
        let x = f64::from(x);
        let linear = match self.file {
            None => x,
            Some(GammaCurve::Srgb) => {
                if x <= 0.04045 {
                    x / 12.92
                } else {
                    ((x + 0.055) / 1.055).powf(2.4)
                }
            }
            Some(GammaCurve::Power(g)) => x.max(0.0).powf(g),
        };
        let out = match self.working {
            Some(w) if w != 1.0 => linear.max(0.0).powf(1.0 / w),
            _ => linear,
        };
        out as f32
    }
}

/// What a file's own gamma information says (PNG's sRGB and gAMA chunks).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FileGamma {
    Unknown,
    Srgb,
    /// gAMA's encoding gamma (0.4545 for 2.2).
    Encoding(f64),
}

/// The transfer POV-Ray picks for `format` given the scene's `ImageGamma` and what the
/// file says (each format's reader in base/image).
pub fn transfer(format: ImageFormat, g: &ImageGamma, file: FileGamma) -> Gamma {
    if !g.correct {
        return Gamma::NEUTRAL;
    }
    let working = g.working;
    let from_file = match file {
        FileGamma::Srgb => Some(GammaCurve::Srgb),
        FileGamma::Encoding(e) if e > 0.0 => Some(GammaCurve::Power(1.0 / e)),
        _ => None,
    };
    match format {
        ImageFormat::Png if g.overridden => Gamma::new(g.file, working),
        ImageFormat::Png => match from_file.or(g.file) {
            Some(c) => Gamma::new(Some(c), working),
            None => Gamma::new(Some(GammaCurve::Srgb), working),
        },
        ImageFormat::Ppm | ImageFormat::Pgm => match g.file {
            Some(c) => Gamma::new(Some(c), working),
            None => Gamma::NEUTRAL,
        },
        // Linear files: decoded only when `gamma` is written on them.
        ImageFormat::Hdr | ImageFormat::Exr => Gamma::new(g.file.filter(|_| g.overridden), working),
        _ => Gamma::new(Some(g.file.unwrap_or(GammaCurve::Srgb)), working),
    }
}

/// Cache key: the file and everything that changes its decoding.
#[derive(Clone, Debug, PartialEq)]
struct Key {
    path: PathBuf,
    format: ImageFormat,
    gamma: ImageGamma,
    premultiplied: Option<bool>,
}

type Cache = Mutex<Vec<(Key, Weak<Image>)>>;

fn cache() -> &'static Cache {
    static CACHE: OnceLock<Cache> = OnceLock::new();
    CACHE.get_or_init(|| Mutex::new(Vec::new()))
}

/// The image of `source`, read once per file and decoding while anything still holds it;
/// a `function` image is sampled in `ctx` (the scene's noise generator).
pub fn load_in(source: &ImageSource, ctx: &lang::function::Context) -> Result<Arc<Image>, String> {
    let file = match source {
        ImageSource::File(f) => f,
        ImageSource::Function {
            width,
            height,
            function,
        } => {
            check_size(*width as usize, *height as usize)?;
            return Ok(Arc::new(from_function(*width, *height, function, ctx)));
        }
    };
    let key = Key {
        path: file.path.clone(),
        format: file.format,
        gamma: file.gamma,
        premultiplied: file.premultiplied,
    };
    let mut entries = cache().lock().unwrap_or_else(|e| e.into_inner());
    entries.retain(|(_, w)| w.strong_count() > 0);
    if let Some(img) = entries
        .iter()
        .find(|(k, _)| *k == key)
        .and_then(|(_, w)| w.upgrade())
    {
        return Ok(img);
    }
    let img = Arc::new(image_read::read(file).map_err(|e| format!("{}: {e}", file.name))?);
    entries.push((key, Arc::downgrade(&img)));
    Ok(img)
}

/// `function W, H { … }` sampled as POV-Ray's `Make_Pattern_Image`: x and y over [0, 1]
/// on the grid, z = 0, stored as a 16-bit grey image.
fn from_function(
    width: u32,
    height: u32,
    f: &lang::function::Function,
    ctx: &lang::function::Context,
) -> Image {
    let (w, h) = (width as usize, height as usize);
    let mut stack = Vec::new();
    let values = (0..h * w).map(|k| {
        let x = (k % w) as f64 / (w as f64 - 1.0);
        let y = (k / w) as f64 / (h as f64 - 1.0);
        let v = f.eval_with(ctx, &[x, y, 0.0], &mut stack);
        // Stored as POV-Ray's 16-bit grey: single precision, truncated.
        ((v.clamp(0.0, 1.0) as f32 * 65535.0) as u16) as f32 / 65535.0
    });
    Image::grey16(w, h, values.collect::<Vec<_>>())
}

/// `palette` with an image_map's `filter` / `transmit` edits applied in order.
pub fn edited_palette(palette: &[Rgbft], edits: &[ast::PaletteEdit]) -> Vec<Rgbft> {
    let mut out = palette.to_vec();
    for e in edits {
        let channel = if e.transmit { 4 } else { 3 };
        match e.index {
            None => out.iter_mut().for_each(|c| c[channel] = e.value as f32),
            Some(i) => {
                if let Some(c) = out.get_mut(i as usize) {
                    c[channel] = e.value as f32;
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn srgb_decodes_mid_grey_to_about_a_fifth() {
        let g = Gamma::new(Some(GammaCurve::Srgb), None);
        assert!((g.decode_int(128, 255) - 0.2158605).abs() < 1e-5);
        assert_eq!(Gamma::NEUTRAL.decode_int(51, 255), 0.2);
    }

    #[test]
    fn formats_pick_povrays_default_gamma() {
        let g = ImageGamma {
            correct: true,
            overridden: false,
            file: None,
            working: None,
        };
        let srgb = Gamma::new(Some(GammaCurve::Srgb), None);
        assert_eq!(transfer(ImageFormat::Png, &g, FileGamma::Unknown), srgb);
        assert_eq!(
            transfer(ImageFormat::Ppm, &g, FileGamma::Unknown),
            Gamma::NEUTRAL
        );
        let png22 = transfer(ImageFormat::Png, &g, FileGamma::Encoding(1.0 / 2.2));
        assert!((png22.decode(0.5) - 0.5f32.powf(2.2)).abs() < 1e-5);
        assert_eq!(
            transfer(ImageFormat::Tga, &ImageGamma::NONE, FileGamma::Srgb),
            Gamma::NEUTRAL
        );
    }

    #[test]
    fn heights_follow_image_height_at() {
        let img = Image {
            width: 1,
            height: 1,
            pixels: Pixels::Direct(vec![[128.0 / 255.0, 1.0 / 255.0, 0.0, 0.0, 0.0]]),
            grey: false,
            max_value: 255,
            alpha: false,
            premultiplied: false,
        };
        assert_eq!(img.height_at(0, 0), 128 * 256 + 1);
    }
}
