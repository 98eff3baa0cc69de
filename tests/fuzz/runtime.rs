//! Running one call sequence: its context (OSMesa, a GLUT window, or none), its memory, the
//! calls, and the hash of everything it produced (pictures, results, return values).

use std::cell::RefCell;
use std::collections::HashSet;
use std::ffi::{c_char, c_int, c_void};
use std::sync::OnceLock;

use super::calls::{font, Val, SPECS, V};
use super::memory::{fixed_buffers, fold, Guarded, BUFFERS};
use super::rng::Rng;
use super::vocabulary::{Arg, Data, Gen};
use softgl::ffi::*;
use softgl::gl::*;

#[derive(Clone, Debug)]
pub enum Flavor {
    OsMesa {
        format: u32,
        depth: i32,
        stencil: i32,
        accum: i32,
        w: i64,
        h: i64,
    },
    Glut {
        mode: u32,
        w: i64,
        h: i64,
    },
    NoContext,
}

pub struct Sequence {
    pub flavor: Flavor,
    pub calls: Vec<(usize, Vec<Arg>)>,
}

fn cumulative_weights() -> &'static [u32] {
    static W: OnceLock<Vec<u32>> = OnceLock::new();
    W.get_or_init(|| {
        let mut total = 0;
        SPECS
            .iter()
            .map(|s| {
                total += s.weight;
                total
            })
            .collect()
    })
}

/// Sequence `index` of campaign `seed`: the same on every machine and every run.
pub fn generate(seed: u64, index: u64, len: usize) -> Sequence {
    let mut rng = Rng::new(seed.wrapping_mul(0x1000_0000_01B3) ^ index);
    let flavor = match rng.range(0, 9) {
        0 => Flavor::NoContext,
        1 => Flavor::Glut {
            mode: rng.pick(&[0, 2, 16, 18, 50, 146]),
            w: rng.range(1, 48),
            h: rng.range(1, 48),
        },
        _ => Flavor::OsMesa {
            format: rng.pick(&[
                OSMESA_RGBA,
                OSMESA_RGBA,
                OSMESA_BGRA,
                OSMESA_ARGB,
                OSMESA_RGB,
                OSMESA_BGR,
                0x1234,
            ]),
            depth: rng.pick(&[0, 16, 24, 32]),
            stencil: rng.pick(&[0, 8]),
            accum: rng.pick(&[0, 16]),
            w: rng.range(1, 48),
            h: rng.range(1, 48),
        },
    };
    let weights = cumulative_weights();
    let total = *weights.last().unwrap() as u64;
    // A list that calls lists twice or more can ask for 2^64 calls through nesting (a program
    // that never ends on any GL): no list calls while one may be compiling.
    let mut compiling = false;
    let mut calls = Vec::with_capacity(len);
    while calls.len() < len {
        let r = (rng.next() % total) as u32;
        let spec = weights.partition_point(|&w| w <= r);
        match SPECS[spec].name {
            "glNewList" => compiling = true,
            "glEndList" => compiling = false,
            "glCallList" | "glCallLists" if compiling => continue,
            _ => {}
        }
        let args = (SPECS[spec].gen)(&mut Gen { rng: &mut rng });
        calls.push((spec, args));
    }
    Sequence { flavor, calls }
}

thread_local! {
    /// Vertices the tessellator's combine callback made: kept until the sequence ends. Boxed:
    /// GLU holds their addresses while the vector grows.
    #[allow(clippy::vec_box)]
    static COMBINED: RefCell<Vec<Box<[f64; 3]>>> = const { RefCell::new(Vec::new()) };
}

extern "C" fn tess_begin(mode: u32) {
    glBegin(mode);
}
extern "C" fn tess_vertex(data: *mut c_void) {
    // SAFETY: the data pointers the fuzzer hands gluTessVertex are three doubles (or a
    // combined vertex, also three).
    unsafe { glVertex3dv(data.cast()) };
}
extern "C" fn tess_end() {
    glEnd();
}
extern "C" fn tess_combine(
    coords: *const f64,
    _data: *const *mut c_void,
    _weight: *const f32,
    out: *mut *mut c_void,
) {
    // SAFETY: GLU passes three coordinates and a place for the new vertex's data.
    unsafe {
        let mut v = Box::new([*coords, *coords.add(1), *coords.add(2)]);
        *out = v.as_mut_ptr().cast();
        COMBINED.with(|c| c.borrow_mut().push(v));
    }
}
extern "C" fn tess_error(_code: u32) {}

thread_local! {
    static GLUT_READY: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// GLUT's shapes and fonts need glutInit (freeglut exits without it): once per thread, since
/// softgl's GLUT state (windows, the current one) belongs to the thread that made it.
pub fn glut_init_once() {
    if GLUT_READY.with(|r| r.replace(true)) {
        return;
    }
    let mut argc: c_int = 1;
    let mut argv: [*mut c_char; 2] = [c"fuzz".as_ptr() as *mut c_char, std::ptr::null_mut()];
    // SAFETY: argc/argv as a C main passes them.
    unsafe { glutInit(&mut argc, argv.as_mut_ptr()) };
}

/// GLUT's teapot keeps the normals of the first teapot a process draws for every later one
/// (freeglut's cache, kept on purpose), so a teapot's last bits depend on the sizes drawn
/// before it. Drawn once at size 1, with no context, before a child runs any sequence, so a
/// sequence's picture is the same after any others and on a thread of its own.
pub fn prime_process_caches() {
    glut_init_once();
    glutSolidTeapot(1.0);
    glutWireTeapot(1.0);
}

/// Whether a display list may be being compiled now (asked of softgl itself: a glEndList
/// inside glBegin/glEnd, or a list that left a glBegin open, keeps a list compiling where the
/// generator thought it closed). A list call recorded into a list that calls lists twice is a
/// 2^64-call program on any GL, so the fuzzer makes no list call then.
fn compiling_a_list() -> bool {
    let mut index: i32 = -1;
    // SAFETY: GL_LIST_INDEX has one value.
    unsafe { glGetIntegerv(GL_LIST_INDEX, &mut index) };
    index != 0
}

pub struct Outcome {
    pub hash: u64,
    /// (call index, entry point) of the first call after which a guard was overwritten.
    pub guard_hit: Option<(usize, &'static str)>,
}

struct Fresh {
    mem: Guarded,
    hashed: bool,
}

fn allocate(fresh: &mut Vec<Fresh>, mem: Guarded, hashed: bool) -> *mut u8 {
    fresh.push(Fresh { mem, hashed });
    fresh.last_mut().unwrap().mem.ptr()
}

fn resolve(arg: &Arg, bufs: &mut [Guarded], fresh: &mut Vec<Fresh>) -> Val {
    match arg {
        Arg::Int(i) => Val::I(*i),
        Arg::Enum(e) => Val::I(*e as i64),
        Arg::Float(f) => Val::F(*f),
        Arg::Buf(id, off) => Val::P(bufs[*id].ptr().wrapping_add(*off)),
        Arg::Null => Val::P(std::ptr::null_mut()),
        Arg::Font(k) => Val::P(font(*k).cast()),
        Arg::Text(t) => {
            let mut bytes = t.as_bytes().to_vec();
            bytes.push(0);
            Val::P(allocate(fresh, Guarded::from_bytes(&bytes), false))
        }
        Arg::Quadric | Arg::Tess => Val::I(0),
        Arg::Frame(w, h) => Val::P(allocate(fresh, Guarded::zeroed((w * h * 4) as usize), true)),
        Arg::Data(d) => {
            let (bytes, hashed): (Vec<u8>, bool) = match d {
                Data::Floats(v) => (v.iter().flat_map(|x| x.to_ne_bytes()).collect(), false),
                Data::Doubles(v) => (v.iter().flat_map(|x| x.to_ne_bytes()).collect(), false),
                Data::Ints(v) => (v.iter().flat_map(|x| x.to_ne_bytes()).collect(), false),
                Data::Out(n) => (vec![0; *n], true),
                Data::Scratch(n) => (vec![0; *n], false),
            };
            Val::P(allocate(fresh, Guarded::from_bytes(&bytes), hashed))
        }
    }
}

/// Runs `seq` without the calls in `skip`.
pub fn execute(seq: &Sequence, skip: &HashSet<usize>) -> Outcome {
    let mut bufs = fixed_buffers();
    let mut fresh: Vec<Fresh> = Vec::new();
    let mut hash = 0xcbf2_9ce4_8422_2325u64;
    let quadric = gluNewQuadric();
    let tess = gluNewTess();
    // SAFETY: the callbacks have the signatures GLU calls them with.
    unsafe {
        type Cb = Option<extern "C" fn()>;
        let cb =
            |f: *const ()| -> Cb { Some(std::mem::transmute::<*const (), extern "C" fn()>(f)) };
        gluTessCallback(tess, GLU_TESS_BEGIN, cb(tess_begin as *const ()));
        gluTessCallback(tess, GLU_TESS_VERTEX, cb(tess_vertex as *const ()));
        gluTessCallback(tess, GLU_TESS_END, cb(tess_end as *const ()));
        gluTessCallback(tess, GLU_TESS_COMBINE, cb(tess_combine as *const ()));
        gluTessCallback(tess, GLU_TESS_ERROR, cb(tess_error as *const ()));
    }
    let mut ctx: *mut OsMesaContext = std::ptr::null_mut();
    let mut window = 0;
    let mut glut_size = (0, 0);
    match seq.flavor {
        Flavor::OsMesa {
            format,
            depth,
            stencil,
            accum,
            w,
            h,
        } => {
            ctx = OSMesaCreateContextExt(format, depth, stencil, accum, std::ptr::null_mut());
            let frame = allocate(&mut fresh, Guarded::zeroed((w * h * 4) as usize), true);
            // SAFETY: the frame holds w × h pixels of up to four bytes.
            unsafe { OSMesaMakeCurrent(ctx, frame.cast(), GL_UNSIGNED_BYTE, w as i32, h as i32) };
        }
        Flavor::Glut { mode, w, h } => {
            glut_init_once();
            glutInitDisplayMode(mode);
            glutInitWindowSize(w as i32, h as i32);
            // SAFETY: a C string.
            window = unsafe { glutCreateWindow(c"fuzz".as_ptr()) };
            ctx = OSMesaGetCurrentContext();
            glut_size = (w, h);
        }
        Flavor::NoContext => {}
    }
    let mut guard_hit = None;
    for (i, (spec, args)) in seq.calls.iter().enumerate() {
        if skip.contains(&i) {
            continue;
        }
        if matches!(SPECS[*spec].name, "glCallList" | "glCallLists") && compiling_a_list() {
            continue;
        }
        let before = fresh.len();
        let vals = args
            .iter()
            .map(|a| resolve(a, &mut bufs, &mut fresh))
            .collect();
        let v = V {
            vals,
            quadric,
            tess,
            ctx,
        };
        let ret = (SPECS[*spec].run)(&v);
        hash = fold(hash, &ret.to_le_bytes());
        let check_all = i % 64 == 0;
        let from = if check_all { 0 } else { before };
        if !bufs.iter().all(Guarded::intact) || !fresh[from..].iter().all(|f| f.mem.intact()) {
            guard_hit = Some((i, SPECS[*spec].name));
            break;
        }
    }
    if guard_hit.is_none() {
        glFinish();
        if window != 0 {
            let (w, h) = glut_size;
            glPixelStorei(GL_PACK_ALIGNMENT, 4);
            glPixelStorei(GL_PACK_ROW_LENGTH, 0);
            glPixelStorei(GL_PACK_SKIP_ROWS, 0);
            glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
            let out = allocate(&mut fresh, Guarded::zeroed((w * h * 4) as usize), true);
            // SAFETY: room for w × h RGBA pixels.
            unsafe {
                glReadPixels(
                    0,
                    0,
                    w as i32,
                    h as i32,
                    GL_RGBA,
                    GL_UNSIGNED_BYTE,
                    out.cast(),
                )
            };
        }
        if !bufs.iter().all(Guarded::intact) || !fresh.iter().all(|f| f.mem.intact()) {
            guard_hit = Some((seq.calls.len(), "glFinish"));
        }
    }
    for b in bufs.iter().take(BUFFERS) {
        hash = fold(hash, b.data());
    }
    for f in fresh.iter().filter(|f| f.hashed) {
        hash = fold(hash, f.mem.data());
    }
    // SAFETY: the objects this sequence made, destroyed once.
    unsafe {
        gluDeleteTess(tess);
        gluDeleteQuadric(quadric);
    }
    if window != 0 {
        glutDestroyWindow(window);
    } else if !ctx.is_null() {
        // SAFETY: the context this sequence created.
        unsafe { OSMesaDestroyContext(ctx) };
    }
    // SAFETY: NULL/NULL releases the current context.
    unsafe { OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0) };
    COMBINED.with(|c| c.borrow_mut().clear());
    Outcome { hash, guard_hit }
}
