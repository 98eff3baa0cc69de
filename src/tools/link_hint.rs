//! One-line hints for compiler and linker messages naming a GL, GLU, GLUT or GLX function
//! softgl does not have: which feature it belongs to (docs/not-implemented.md lists them).

/// Function-name prefixes (or whole names) and the feature they belong to, most specific
/// first.
const FEATURES: &[(&str, &str)] = &[
    ("glCompressedTex", "compressed textures (OpenGL 1.3)"),
    ("glGetCompressedTex", "compressed textures (OpenGL 1.3)"),
    ("glColorTable", "the imaging subset (ARB_imaging)"),
    ("glColorSubTable", "the imaging subset (ARB_imaging)"),
    ("glCopyColor", "the imaging subset (ARB_imaging)"),
    ("glGetColorTable", "the imaging subset (ARB_imaging)"),
    ("glConvolution", "the imaging subset (ARB_imaging)"),
    ("glCopyConvolution", "the imaging subset (ARB_imaging)"),
    ("glGetConvolution", "the imaging subset (ARB_imaging)"),
    ("glSeparableFilter", "the imaging subset (ARB_imaging)"),
    ("glGetSeparableFilter", "the imaging subset (ARB_imaging)"),
    ("glHistogram", "the imaging subset (ARB_imaging)"),
    ("glResetHistogram", "the imaging subset (ARB_imaging)"),
    ("glGetHistogram", "the imaging subset (ARB_imaging)"),
    ("glMinmax", "the imaging subset (ARB_imaging)"),
    ("glResetMinmax", "the imaging subset (ARB_imaging)"),
    ("glGetMinmax", "the imaging subset (ARB_imaging)"),
    (
        "glCreateShader",
        "shaders (OpenGL 2.0 GLSL; softgl is fixed-function only)",
    ),
    (
        "glShaderSource",
        "shaders (OpenGL 2.0 GLSL; softgl is fixed-function only)",
    ),
    (
        "glCompileShader",
        "shaders (OpenGL 2.0 GLSL; softgl is fixed-function only)",
    ),
    (
        "glCreateProgram",
        "shaders (OpenGL 2.0 GLSL; softgl is fixed-function only)",
    ),
    (
        "glUseProgram",
        "shaders (OpenGL 2.0 GLSL; softgl is fixed-function only)",
    ),
    (
        "glLinkProgram",
        "shaders (OpenGL 2.0 GLSL; softgl is fixed-function only)",
    ),
    (
        "glAttachShader",
        "shaders (OpenGL 2.0 GLSL; softgl is fixed-function only)",
    ),
    (
        "glUniform",
        "shaders (OpenGL 2.0 GLSL; softgl is fixed-function only)",
    ),
    (
        "glGetUniform",
        "shaders (OpenGL 2.0 GLSL; softgl is fixed-function only)",
    ),
    (
        "glVertexAttrib",
        "generic vertex attributes (OpenGL 2.0 shaders)",
    ),
    ("glGenVertexArrays", "vertex array objects (OpenGL 3.0)"),
    ("glBindVertexArray", "vertex array objects (OpenGL 3.0)"),
    ("glGenFramebuffers", "framebuffer objects (OpenGL 3.0)"),
    ("glBindFramebuffer", "framebuffer objects (OpenGL 3.0)"),
    ("glFramebuffer", "framebuffer objects (OpenGL 3.0)"),
    ("glGenRenderbuffers", "framebuffer objects (OpenGL 3.0)"),
    ("glRenderbuffer", "framebuffer objects (OpenGL 3.0)"),
];

/// The feature a missing function belongs to, if it is one softgl leaves out as a whole.
pub fn feature_of(function: &str) -> Option<&'static str> {
    FEATURES
        .iter()
        .find(|(prefix, _)| function.starts_with(prefix))
        .map(|(_, feature)| *feature)
}

/// What a missing function is, in a phrase.
pub fn describe(function: &str) -> String {
    if let Some(feature) = feature_of(function) {
        return format!("part of {feature}, which softgl does not implement");
    }
    let family = [
        (
            "glX",
            "a GLX function softgl's GLX 1.4 does not have (docs/glx.md: no pixmaps, pbuffers or shared contexts)",
        ),
        (
            "glut",
            "a GLUT function softgl's headless GLUT does not have",
        ),
        ("glu", "a GLU function softgl's GLU does not have"),
    ];
    family
        .iter()
        .find(|(prefix, _)| function.starts_with(prefix))
        .map_or("not an OpenGL 1.x function softgl has", |(_, d)| d)
        .to_string()
}

/// The GL-family functions the messages say are missing: `undefined reference to
/// 'glFoo'` (the linker), `implicit declaration of function 'glFoo'` (C) and `'glFoo' was
/// not declared` (C++), in order of first mention.
pub fn missing_functions(messages: &str) -> Vec<String> {
    const MARKERS: &[&str] = &[
        "undefined reference to ",
        "implicit declaration of function ",
        "error: ",
    ];
    let mut found: Vec<String> = Vec::new();
    for line in messages.lines() {
        for marker in MARKERS {
            let Some(at) = line.find(marker) else {
                continue;
            };
            let rest = &line[at + marker.len()..];
            if *marker == "error: " && !rest.contains("was not declared") {
                continue;
            }
            let name: String = rest
                .trim_start_matches(['`', '\'', '‘', '"'])
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                .collect();
            if name.starts_with("gl") && !found.contains(&name) {
                found.push(name);
            }
        }
    }
    found
}

/// One line per missing function: what it is part of and where the list is.
pub fn hints(messages: &str) -> Vec<String> {
    missing_functions(messages)
        .into_iter()
        .map(|f| {
            format!(
                "{f} is {} (docs/not-implemented.md lists what softgl leaves out)",
                describe(&f)
            )
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linker_and_compiler_messages_name_the_feature() {
        let messages = "\
/usr/bin/ld: /tmp/a.o: in function `main':
a.c:(.text+0x1d): undefined reference to `glCompressedTexImage2D'
a.c:(.text+0x2d): undefined reference to `glCompressedTexImage2D'
b.c:3:5: warning: implicit declaration of function 'glXCreatePbuffer' [-Wimplicit-function-declaration]
c.cpp:4:5: error: 'glutFooBar' was not declared in this scope
d.c:1:1: error: expected ';' before 'glClear'
x.c:(.text+0x9): undefined reference to `sqrt'";
        assert_eq!(
            missing_functions(messages),
            ["glCompressedTexImage2D", "glXCreatePbuffer", "glutFooBar"]
        );
        let h = hints(messages);
        assert!(
            h[0].contains("part of compressed textures (OpenGL 1.3)"),
            "{h:?}"
        );
        assert!(h[1].contains("GLX 1.4 does not have"), "{h:?}");
        assert!(h[2].contains("a GLUT function"), "{h:?}");
        assert_eq!(
            feature_of("glCompressedTexImage2D"),
            Some("compressed textures (OpenGL 1.3)")
        );
    }
}
