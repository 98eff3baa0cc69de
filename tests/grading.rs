//! `softgl compare` (exit codes, tolerances, JSON, diff image) and `softgl grade` over a
//! small class: a correct submission, a wrong one, one that does not compile, one that
//! crashes, one that loops past the time limit, a mixed C/C++ folder and a loose file;
//! then the same class in two shards merged, which must equal the unsharded report.

#[path = "common/command.rs"]
mod command;
use command::{softgl, text};

use std::path::{Path, PathBuf};

use softgl::tools::grade::{Report, Status};

fn workdir(name: &str) -> PathBuf {
    command::workdir("grading", name)
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn compare_exit_codes_tolerances_json_and_diff() {
    let dir = workdir("compare");
    let base = image::RgbImage::from_pixel(20, 10, image::Rgb([10, 20, 30]));
    let expected = dir.join("expected.png");
    base.save(&expected).unwrap();
    // The same picture as PPM compares equal.
    let same = dir.join("same.ppm");
    base.save(&same).unwrap();
    let o = softgl(&["compare", s(&expected), s(&same)]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    // 2 of 200 pixels (1 %) off by 3 levels: beyond the default 0.5 %, within --share 1.
    let mut off = base.clone();
    off.put_pixel(0, 0, image::Rgb([13, 20, 30]));
    off.put_pixel(1, 0, image::Rgb([10, 23, 30]));
    let actual = dir.join("off.png");
    off.save(&actual).unwrap();
    let json = dir.join("c.json");
    let diff = dir.join("diff.png");
    let o = softgl(&[
        "compare",
        s(&expected),
        s(&actual),
        "--json",
        s(&json),
        "--diff",
        s(&diff),
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(text(&o).contains("DIFFERS"), "{}", text(&o));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(v["max_error"], 3);
    assert_eq!(v["percent_over_level"], 1.0);
    assert_eq!(v["size_mismatch"], false);
    assert_eq!(v["within_tolerance"], false);
    assert_eq!(
        image::open(&diff).unwrap().to_rgb8().get_pixel(0, 0).0,
        [255, 0, 0]
    );
    let o = softgl(&["compare", s(&expected), s(&actual), "--share", "1"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let o = softgl(&["compare", s(&expected), s(&actual), "--level", "3"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    // Another size differs whatever the tolerance; an unreadable file is its own code.
    let small = dir.join("small.png");
    image::RgbImage::from_pixel(20, 9, image::Rgb([10, 20, 30]))
        .save(&small)
        .unwrap();
    let o = softgl(&["compare", s(&expected), s(&small), "--share", "100"]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(text(&o).contains("sizes differ"), "{}", text(&o));
    std::fs::write(dir.join("junk.png"), b"not a picture").unwrap();
    let o = softgl(&["compare", s(&expected), s(&dir.join("junk.png"))]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    let o = softgl(&["compare", s(&expected), s(&dir.join("missing.png"))]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
}

const REFERENCE: &str = r#"
#include <GL/glut.h>
static void display(void) {
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glEnable(GL_DEPTH_TEST);
    GLfloat red[] = {COLOUR, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    glutSolidSphere(0.7, 24, 16);
    glFlush();
}
int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitWindowSize(64, 64);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutCreateWindow("ref");
    BEFORE
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
"#;

fn variant(colour: &str, before: &str) -> String {
    REFERENCE
        .replace("COLOUR", colour)
        .replace("BEFORE", before)
}

/// The class: folder name → files.
fn make_class(root: &Path) -> PathBuf {
    let class = root.join("class");
    let put = |sub: &str, file: &str, text: &str| {
        let d = class.join(sub);
        std::fs::create_dir_all(&d).unwrap();
        std::fs::write(d.join(file), text).unwrap();
    };
    let right = variant("0.8f, 0.2f, 0.2f", "");
    put("alice", "prog.c", &right);
    put("bob", "prog.c", &variant("0.2f, 0.8f, 0.2f", ""));
    put("carol", "prog.c", &right.replace("glFlush();", "glFlush()"));
    put(
        "dave",
        "prog.c",
        &variant("0.8f, 0.2f, 0.2f", "{ volatile int *p = 0; *p = 1; }"),
    );
    put(
        "erin",
        "prog.c",
        &variant("0.8f, 0.2f, 0.2f", "for (;;) {}"),
    );
    // Mixed C and C++: the C++ file draws, the C file has main.
    put(
        "frank",
        "main.c",
        &right
            .replace(
                "static void display(void) {",
                "void display(void);\nstatic void unused(void) {",
            )
            .replace(
                "glutDisplayFunc(display);",
                "glutDisplayFunc(display); (void)unused;",
            ),
    );
    let cpp_display = right.split("int main").next().unwrap().replace(
        "static void display(void)",
        "extern \"C\" void display(void)",
    );
    put("frank", "draw.cpp", &cpp_display);
    std::fs::write(class.join("grace.c"), &right).unwrap();
    class
}

fn grade(args: &[&str]) -> Report {
    let o = softgl(args);
    assert!(o.status.success(), "softgl {args:?}:\n{}", text(&o));
    let out = args
        .iter()
        .position(|a| *a == "--out")
        .map(|i| PathBuf::from(args[i + 1]))
        .unwrap();
    Report::read(&out).unwrap()
}

#[test]
fn grade_a_class_and_merge_shards() {
    let root = workdir("grade");
    let class = make_class(&root);
    let reference = root.join("reference.c");
    std::fs::write(&reference, variant("0.8f, 0.2f, 0.2f", "")).unwrap();
    let out = root.join("all");
    let common = ["--reference", s(&reference), "-j", "2", "--timeout", "3"];
    let mut args = vec!["grade", s(&class), "--out", s(&out)];
    args.extend(common);
    let report = grade(&args);
    let status = |id: &str| {
        report
            .results
            .iter()
            .find(|r| r.id == id)
            .unwrap_or_else(|| panic!("{id} in {:?}", report.results))
            .status
    };
    assert_eq!(status("alice"), Status::Pass);
    assert_eq!(status("bob"), Status::Differs);
    assert_eq!(status("carol"), Status::CompileError);
    assert_eq!(status("dave"), Status::Crashed);
    assert_eq!(status("erin"), Status::TimedOut);
    assert_eq!(status("frank"), Status::Pass, "{:?}", report.results);
    assert_eq!(status("grace"), Status::Pass);
    assert_eq!(report.class_size, 7);
    let bob = report.results.iter().find(|r| r.id == "bob").unwrap();
    assert!(bob.comparison.as_ref().unwrap().percent_over_level > 10.0);
    assert!(out.join(bob.diff.as_ref().unwrap()).is_file());
    let carol = report.results.iter().find(|r| r.id == "carol").unwrap();
    assert!(carol.log_tail.contains("error"), "{}", carol.log_tail);
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    for needle in [
        "expected.png",
        "submissions/bob/picture.png",
        "submissions/bob/diff.png",
        "compile error",
        "timed out",
        "crashed",
    ] {
        assert!(html.contains(needle), "report.html lacks {needle}");
    }
    let csv = std::fs::read_to_string(out.join("report.csv")).unwrap();
    assert_eq!(csv.lines().count(), 8, "{csv}");

    // Two shards, merged, equal the run above (but for the times).
    let mut shard_dirs = Vec::new();
    for k in 1..=2 {
        let dir = root.join(format!("shard{k}"));
        let shard = format!("{k}/2");
        let mut args = vec!["grade", s(&class), "--out", s(&dir), "--shard", &shard];
        args.extend(common);
        let part = grade(&args);
        assert!(!part.results.is_empty() && part.results.len() < 7);
        shard_dirs.push(dir);
    }
    let merged_dir = root.join("merged");
    let mut args = vec!["grade", "merge", "--out", s(&merged_dir)];
    args.extend(shard_dirs.iter().map(|d| s(d)));
    let o = softgl(&args);
    assert!(o.status.success(), "{}", text(&o));
    let merged = Report::read(&merged_dir).unwrap();
    let untimed = |r: &Report| {
        let mut r = r.clone();
        r.results.iter_mut().for_each(|x| x.seconds = 0.0);
        r
    };
    assert_eq!(untimed(&merged), untimed(&report));
    for r in &report.results {
        if let Some(p) = &r.picture {
            assert_eq!(
                std::fs::read(out.join(p)).unwrap(),
                std::fs::read(merged_dir.join(p)).unwrap(),
                "{p}"
            );
        }
    }
}
