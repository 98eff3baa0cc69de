//! glXChooseVisual's and glXChooseFBConfig's attribute lists: parsing, matching against
//! [`CONFIGS`], and the GLX sort order (GLX 1.4 section 3.3.3, table 3.4; GLX 1.2's
//! glXChooseVisual rules for the depth, stencil and accumulation sizes).

use std::cmp::Reverse;

use super::configs::{Config, XVisual, CONFIGS};
use super::consts::*;

/// The longest attribute list read (a list with no terminator within it is refused).
pub const MAX_LIST: usize = 512;

/// How a requested attribute value selects configurations.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Rule {
    Exact(i32),
    AtLeast(i32),
    /// Every bit of the value set in the configuration's.
    Mask(i32),
}

/// The parsed request: a rule per attribute named (later entries replace earlier ones).
#[derive(Clone, Debug, Default)]
pub struct Request {
    rules: Vec<(i32, Rule)>,
    /// GLX_FBCONFIG_ID given (not GLX_DONT_CARE): every other attribute is ignored.
    config_id: Option<i32>,
}

/// Which list is being read: the two differ in their boolean attributes and defaults.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ListKind {
    /// glXChooseVisual: GLX_RGBA, GLX_DOUBLEBUFFER, GLX_STEREO and GLX_USE_GL stand alone
    /// (present: True); absent GLX_DOUBLEBUFFER means single-buffered.
    Visual,
    /// glXChooseFBConfig: (attribute, value) pairs, GLX_DONT_CARE allowed.
    FbConfig,
}

fn rule_for(attr: i32, value: i32) -> Option<Rule> {
    Some(match attr {
        GLX_BUFFER_SIZE
        | GLX_AUX_BUFFERS
        | GLX_RED_SIZE..=GLX_ACCUM_ALPHA_SIZE
        | GLX_SAMPLES
        | GLX_SAMPLE_BUFFERS => Rule::AtLeast(value),
        GLX_RENDER_TYPE | GLX_DRAWABLE_TYPE => Rule::Mask(value),
        GLX_USE_GL
        | GLX_RGBA
        | GLX_LEVEL
        | GLX_DOUBLEBUFFER
        | GLX_STEREO
        | GLX_X_RENDERABLE
        | GLX_X_VISUAL_TYPE
        | GLX_CONFIG_CAVEAT
        | GLX_TRANSPARENT_TYPE
        | GLX_TRANSPARENT_INDEX_VALUE..=GLX_TRANSPARENT_ALPHA_VALUE
        | GLX_VISUAL_ID
        | GLX_SCREEN
        | GLX_FBCONFIG_ID => Rule::Exact(value),
        _ => return None,
    })
}

/// Reads a 0-terminated list through `read(i)` (the i-th int; None past readable memory).
/// Err says which attribute is not one GLX defines, or that the list never ends.
pub fn parse(
    kind: ListKind,
    mut read: impl FnMut(usize) -> Option<i32>,
) -> Result<Request, String> {
    let mut req = Request::default();
    let mut rgba = false;
    let mut i = 0;
    loop {
        if i >= MAX_LIST {
            return Err(format!("no terminating 0 within {MAX_LIST} values"));
        }
        let Some(attr) = read(i) else {
            return Err("the attribute list cannot be read".into());
        };
        i += 1;
        if attr == 0 {
            break;
        }
        let standalone = kind == ListKind::Visual
            && matches!(attr, GLX_USE_GL | GLX_RGBA | GLX_DOUBLEBUFFER | GLX_STEREO);
        let value = if standalone {
            1
        } else {
            let v = read(i).ok_or("the attribute list ends after an attribute name")?;
            i += 1;
            v
        };
        rgba |= attr == GLX_RGBA || (attr == GLX_RENDER_TYPE && value & GLX_RGBA_BIT != 0);
        let rule = rule_for(attr, value).ok_or_else(|| format!("unknown attribute {attr:#x}"))?;
        if attr == GLX_FBCONFIG_ID && value != GLX_DONT_CARE {
            req.config_id = Some(value);
        }
        if kind == ListKind::FbConfig && value == GLX_DONT_CARE {
            req.rules.retain(|(a, _)| *a != attr);
            continue;
        }
        req.rules.retain(|(a, _)| *a != attr);
        req.rules.push((attr, rule));
    }
    if kind == ListKind::Visual {
        if !rgba {
            return Err("no GLX_RGBA: softgl has no colour-index visuals".into());
        }
        if !req.rules.iter().any(|(a, _)| *a == GLX_DOUBLEBUFFER) {
            req.rules.push((GLX_DOUBLEBUFFER, Rule::Exact(0)));
        }
    }
    Ok(req)
}

fn matches(config: &Config, rules: &[(i32, Rule)], visual: XVisual) -> bool {
    rules.iter().all(|&(attr, rule)| {
        let have = config.attrib(attr, visual).unwrap_or(0);
        match rule {
            Rule::Exact(v) => have == v,
            Rule::AtLeast(v) => have >= v,
            Rule::Mask(v) => have & v == v,
        }
    })
}

/// 0 first, then larger (Mesa's order for depth and accumulation, and GLX 1.2's).
fn zero_then_larger(bits: u32) -> (bool, Reverse<u32>) {
    (bits != 0, Reverse(bits))
}

/// The configurations that satisfy `req` on `visual`'s screen, best first.
pub fn choose(req: &Request, visual: XVisual) -> Vec<&'static Config> {
    if let Some(id) = req.config_id {
        return CONFIGS.iter().filter(|c| c.id == id).collect();
    }
    let mut found: Vec<&'static Config> = CONFIGS
        .iter()
        .filter(|c| matches(c, &req.rules, visual))
        .collect();
    found.sort_by_key(|c| {
        (
            c.double_buffer,
            zero_then_larger(c.depth_bits),
            c.stencil_bits,
            zero_then_larger(c.accum_bits),
            c.id,
        )
    });
    found
}

#[cfg(test)]
mod tests {
    use super::*;

    const VISUAL: XVisual = XVisual {
        id: 0x21,
        screen: 0,
        depth: 24,
    };

    fn pick(kind: ListKind, list: &[i32]) -> Result<Vec<i32>, String> {
        let req = parse(kind, |i| list.get(i).copied())?;
        Ok(choose(&req, VISUAL).iter().map(|c| c.id).collect())
    }

    #[test]
    fn choose_visual_follows_glx_1_2() {
        let v = |l: &[i32]| pick(ListKind::Visual, l).unwrap()[0];
        // Depth asked for: the largest; stencil asked for: the smallest that has it.
        let c = v(&[GLX_RGBA, GLX_DOUBLEBUFFER, GLX_DEPTH_SIZE, 1, 0]);
        assert_eq!(*crate::glx::configs::by_id(c).unwrap(), CONFIGS[2]);
        let c =
            crate::glx::configs::by_id(v(&[GLX_RGBA, GLX_DEPTH_SIZE, 16, GLX_STENCIL_SIZE, 1, 0]));
        let c = c.unwrap();
        assert!(!c.double_buffer && c.depth_bits == 24 && c.stencil_bits == 8 && c.accum_bits == 0);
        // No depth asked for: none preferred.
        let c = crate::glx::configs::by_id(v(&[GLX_RGBA, GLX_RED_SIZE, 8, 0])).unwrap();
        assert_eq!((c.double_buffer, c.depth_bits), (false, 0));
    }

    #[test]
    fn bad_lists_are_refused_with_a_reason() {
        assert!(pick(ListKind::Visual, &[GLX_DOUBLEBUFFER, 0])
            .unwrap_err()
            .contains("colour-index"));
        assert!(pick(ListKind::FbConfig, &[0x7777, 1, 0])
            .unwrap_err()
            .contains("0x7777"));
        assert!(pick(ListKind::FbConfig, &[GLX_RED_SIZE]).is_err());
        assert!(pick(ListKind::FbConfig, &[GLX_RED_SIZE; MAX_LIST + 2]).is_err());
    }

    #[test]
    fn fbconfig_lists_match_masks_and_dont_care() {
        let all = pick(ListKind::FbConfig, &[0]).unwrap();
        assert_eq!(all.len(), CONFIGS.len());
        let none = pick(ListKind::FbConfig, &[GLX_DRAWABLE_TYPE, GLX_PIXMAP_BIT, 0]).unwrap();
        assert!(none.is_empty());
        let any = pick(ListKind::FbConfig, &[GLX_DOUBLEBUFFER, GLX_DONT_CARE, 0]).unwrap();
        assert_eq!(any.len(), CONFIGS.len());
        let dbl = pick(
            ListKind::FbConfig,
            &[GLX_DOUBLEBUFFER, 1, GLX_STENCIL_SIZE, 8, 0],
        )
        .unwrap();
        assert_eq!(dbl, vec![1, 6]);
        assert_eq!(
            pick(
                ListKind::FbConfig,
                &[GLX_FBCONFIG_ID, 7, GLX_RED_SIZE, 99, 0]
            )
            .unwrap(),
            vec![7]
        );
    }
}
