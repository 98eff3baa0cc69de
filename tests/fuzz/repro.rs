//! A failing sequence as a C program anyone can build against softgl's headers: the same
//! buffers (filled by the same formulas), the same context, the calls that were kept.

use std::fmt::Write;

use super::calls::{FONT_MACROS, SPECS};
use super::memory::{BIG, FLOAT_BUFFERS};
use super::runtime::{Flavor, Sequence};
use super::vocabulary::{Arg, Data};

fn float(x: f64) -> String {
    if x.is_nan() {
        "NAN".into()
    } else if x.is_infinite() {
        if x > 0.0 { "INFINITY" } else { "-INFINITY" }.into()
    } else {
        format!("{x:?}")
    }
}

fn c_string(s: &str) -> String {
    let mut out = String::from("\"");
    for b in s.bytes() {
        match b {
            b'"' | b'\\' => {
                out.push('\\');
                out.push(b as char);
            }
            0x20..=0x7e => out.push(b as char),
            _ => out.push_str(&format!("\\{b:03o}")),
        }
    }
    out.push('"');
    out
}

fn list<T>(v: &[T], f: impl Fn(&T) -> String) -> String {
    v.iter().map(f).collect::<Vec<_>>().join(", ")
}

fn arg(a: &Arg) -> String {
    match a {
        Arg::Int(i) if *i == i32::MIN as i64 => "(-2147483647 - 1)".into(),
        Arg::Int(i) => i.to_string(),
        Arg::Enum(e) => format!("0x{e:x}u"),
        Arg::Float(f) => float(*f),
        Arg::Buf(id, off) if *id < FLOAT_BUFFERS => format!("(void *)((char *)fbuf[{id}] + {off})"),
        Arg::Buf(id, off) => format!(
            "(void *)((char *)ibuf{} + {off})",
            [8, 16, 32][id - FLOAT_BUFFERS]
        ),
        Arg::Data(Data::Floats(v)) => format!(
            "(GLfloat[]){{{}}}",
            list(v, |x| format!("{}f", float(*x as f64))
                .replace("NANf", "NAN")
                .replace("INFINITYf", "INFINITY"))
        ),
        Arg::Data(Data::Doubles(v)) => format!("(GLdouble[]){{{}}}", list(v, |x| float(*x))),
        Arg::Data(Data::Ints(v)) => format!("(GLint[]){{{}}}", list(v, |x| x.to_string())),
        Arg::Data(Data::Out(n) | Data::Scratch(n)) => {
            format!("(void *)(unsigned char[{}]){{0}}", n.max(&1))
        }
        Arg::Null => "NULL".into(),
        Arg::Font(k) if *k < FONT_MACROS.len() => FONT_MACROS[*k].into(),
        Arg::Font(k) => format!("(void *){}", k - 100),
        Arg::Text(t) => c_string(t),
        Arg::Quadric => "q".into(),
        Arg::Tess => "tess".into(),
        Arg::Frame(w, h) => format!("(void *)(unsigned char[{}]){{0}}", w * h * 4),
    }
}

fn call(name: &str, args: &[Arg]) -> String {
    let mut a: Vec<String> = args.iter().map(arg).collect();
    match name {
        "OSMesaGetColorBuffer" | "OSMesaGetDepthBuffer" => a.insert(0, "ctx".into()),
        "OSMesaMakeCurrent" => {
            a.insert(0, "ctx".into());
            a.insert(2, "GL_UNSIGNED_BYTE".into());
        }
        _ => {}
    }
    format!("    {name}({});\n", a.join(", "))
}

pub fn c_program(seq: &Sequence, keep: &[usize], seed: u64, index: u64, kind: &str) -> String {
    let mut c = String::new();
    let _ = write!(
        c,
        "/* softgl fuzz reproducer: seed {seed}, sequence {index}, {} of {} calls kept.\n \
         * Failure: {kind}\n \
         * Build and run: softgl run repro.c (or cc repro.c -Iinclude -Ltarget/release -lsoftgl -lm,\n \
         * with SOFTGL_THREADS=1 and without to compare). */\n",
        keep.len(),
        seq.calls.len()
    );
    c.push_str(
        "#include <GL/gl.h>\n#include <GL/glu.h>\n#include <GL/glut.h>\n#include <GL/osmesa.h>\n\
         #include <math.h>\n#include <stdlib.h>\n#include <string.h>\n\n",
    );
    let _ = writeln!(
        c,
        "static float fbuf[{FLOAT_BUFFERS}][{}];\nstatic GLubyte ibuf8[{BIG}];\nstatic GLushort ibuf16[{}];\nstatic GLuint ibuf32[{}];\n",
        BIG / 4,
        BIG / 2,
        BIG / 4
    );
    c.push_str(
        "static void fill(void) {\n    for (int b = 0; b < 6; b++)\n        for (int i = 0; i < (int)(sizeof fbuf[0] / 4); i++)\n            fbuf[b][i] = (float)((i * 37 + b * 11) % 201 - 100) / 50.0f;\n    \
         for (int i = 0; i < (int)sizeof ibuf8; i++) ibuf8[i] = (GLubyte)((i * 13) % 64);\n    \
         for (int i = 0; i < (int)(sizeof ibuf16 / 2); i++) ibuf16[i] = (GLushort)((i * 13) % 64);\n    \
         for (int i = 0; i < (int)(sizeof ibuf32 / 4); i++) ibuf32[i] = (GLuint)((i * 13) % 64);\n}\n\n\
         static void tess_begin(GLenum m) { glBegin(m); }\nstatic void tess_vertex(void *d) { glVertex3dv(d); }\nstatic void tess_end(void) { glEnd(); }\n\
         static void tess_combine(GLdouble c[3], void *d[4], GLfloat w[4], void **out) {\n    GLdouble *v = malloc(3 * sizeof *v);\n    memcpy(v, c, 3 * sizeof *v);\n    *out = v;\n    (void)d; (void)w;\n}\n\
         static void tess_error(GLenum e) { (void)e; }\n\n",
    );
    c.push_str("int main(int argc, char **argv) {\n    OSMesaContext ctx = NULL;\n    fill();\n    glutInit(&argc, argv);\n    (void)ctx;\n");
    c.push_str(
        "    GLUquadric *q = gluNewQuadric();\n    GLUtesselator *tess = gluNewTess();\n    \
         gluTessCallback(tess, GLU_TESS_BEGIN, (void (*)(void))tess_begin);\n    \
         gluTessCallback(tess, GLU_TESS_VERTEX, (void (*)(void))tess_vertex);\n    \
         gluTessCallback(tess, GLU_TESS_END, (void (*)(void))tess_end);\n    \
         gluTessCallback(tess, GLU_TESS_COMBINE, (void (*)(void))tess_combine);\n    \
         gluTessCallback(tess, GLU_TESS_ERROR, (void (*)(void))tess_error);\n",
    );
    match seq.flavor {
        Flavor::OsMesa {
            format,
            depth,
            stencil,
            accum,
            w,
            h,
        } => {
            let _ = writeln!(
                c,
                "    ctx = OSMesaCreateContextExt(0x{format:x}u, {depth}, {stencil}, {accum}, NULL);\n    \
                 static unsigned char frame[{}];\n    OSMesaMakeCurrent(ctx, frame, GL_UNSIGNED_BYTE, {w}, {h});",
                w * h * 4
            );
        }
        Flavor::Glut { mode, w, h } => {
            let _ = writeln!(
                c,
                "    glutInitDisplayMode({mode}u);\n    glutInitWindowSize({w}, {h});\n    glutCreateWindow(\"fuzz\");\n    ctx = OSMesaGetCurrentContext();"
            );
        }
        Flavor::NoContext => c.push_str("    /* no context is current */\n"),
    }
    for &k in keep {
        let (spec, args) = &seq.calls[k];
        c.push_str(&call(SPECS[*spec].name, args));
    }
    c.push_str(
        "    glFinish();\n    gluDeleteTess(tess);\n    gluDeleteQuadric(q);\n    return 0;\n}\n",
    );
    c
}
