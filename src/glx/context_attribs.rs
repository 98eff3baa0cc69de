//! glXCreateContextAttribsARB's attribute list (GLX_ARB_create_context, _profile): softgl
//! makes compatibility-profile contexts up to its OpenGL version; anything else is refused
//! (GLX's BadMatch: the call returns NULL).

use super::consts::*;

/// The newest version a context can be asked for (what OSMesaCreateContextAttribs accepts).
pub const MAX_VERSION: (i32, i32) = (1, 5);

/// Checks a (name, value) list read through `read(i)`. Err says why it is refused.
pub fn check(mut read: impl FnMut(usize) -> Option<i32>) -> Result<(), String> {
    let (mut major, mut minor) = (1, 0);
    let mut profile = GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB;
    for pair in 0..super::choose::MAX_LIST / 2 {
        let name = read(2 * pair).ok_or("the attribute list cannot be read")?;
        if name == 0 {
            if (major, minor) > MAX_VERSION {
                return Err(format!(
                    "OpenGL {major}.{minor} asked for; softgl offers up to {}.{}",
                    MAX_VERSION.0, MAX_VERSION.1
                ));
            }
            if profile & GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB == 0 {
                return Err("only the compatibility profile is offered".into());
            }
            return Ok(());
        }
        let value = read(2 * pair + 1).ok_or("the attribute list ends after a name")?;
        match name {
            GLX_CONTEXT_MAJOR_VERSION_ARB => major = value,
            GLX_CONTEXT_MINOR_VERSION_ARB => minor = value,
            GLX_CONTEXT_PROFILE_MASK_ARB => profile = value,
            // Debug contexts are ordinary ones (SOFTGL_DEBUG explains errors in any).
            GLX_CONTEXT_FLAGS_ARB if value & !GLX_CONTEXT_DEBUG_BIT_ARB == 0 => {}
            GLX_CONTEXT_FLAGS_ARB => return Err(format!("context flags {value:#x} not offered")),
            GLX_RENDER_TYPE if value == GLX_RGBA_TYPE => {}
            other => return Err(format!("unknown attribute {other:#x} = {value}")),
        }
    }
    Err("no terminating 0".into())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check_list(list: &[i32]) -> Result<(), String> {
        check(|i| list.get(i).copied())
    }

    #[test]
    fn versions_profiles_and_flags() {
        assert!(check_list(&[0]).is_ok());
        assert!(check_list(&[
            GLX_CONTEXT_MAJOR_VERSION_ARB,
            1,
            GLX_CONTEXT_MINOR_VERSION_ARB,
            5,
            0
        ])
        .is_ok());
        assert!(check_list(&[
            GLX_CONTEXT_MAJOR_VERSION_ARB,
            3,
            GLX_CONTEXT_MINOR_VERSION_ARB,
            3,
            0
        ])
        .unwrap_err()
        .contains("3.3"));
        assert!(check_list(&[GLX_CONTEXT_PROFILE_MASK_ARB, 1, 0]).is_err());
        assert!(check_list(&[GLX_CONTEXT_FLAGS_ARB, GLX_CONTEXT_DEBUG_BIT_ARB, 0]).is_ok());
        assert!(check_list(&[GLX_CONTEXT_FLAGS_ARB, 2, 0]).is_err());
        assert!(check_list(&[0x1234, 0, 0]).is_err());
        assert!(check_list(&[GLX_CONTEXT_MAJOR_VERSION_ARB]).is_err());
    }
}
