#!/usr/bin/env python3
"""Render the reference images of c_tests/ with Mesa's own OSMesa.

Every c_tests/*.c and c_tests/*.cpp (except programs that do not draw, see NOT_IMAGES)
is compiled against Mesa's headers (-I/usr/include, never softgl's include/) and
linked with Mesa's -lOSMesa, run with GALLIUM_DRIVER=llvmpipe, and the PPM it writes
is stored as c_tests/expected/<name>.png (RGB, 8 bits per channel).

    python3 scripts/make_expected.py                    # all programs, llvmpipe
    python3 scripts/make_expected.py --only fill_rule   # just one (repeatable)
    python3 scripts/make_expected.py --driver softpipe  # into a scratch directory

With --driver softpipe (or --out DIR) the images go to a scratch directory
(target/mesa_<driver>/ by default) instead of c_tests/expected/, so that the two
Mesa drivers can be compared with scripts/compare.py.

Only the Python standard library is used; the PNG encoder is below.
"""

import argparse
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
C_TESTS = os.path.join(ROOT, "c_tests")
EXPECTED = os.path.join(C_TESTS, "expected")

# Programs in c_tests/ that print instead of writing an image.
NOT_IMAGES = {"which_renderer", "select_pick", "occlusion_query"}

INSTALL_HINT = "apt-get install libosmesa6-dev   (Mesa's OSMesa headers and library)"


def fail(msg):
    print("make_expected: " + msg, file=sys.stderr)
    sys.exit(1)


def programs():
    """(name, source path, compiler) for every image-producing program, sorted by name."""
    found = []
    for entry in sorted(os.listdir(C_TESTS)):
        stem, ext = os.path.splitext(entry)
        if ext not in (".c", ".cpp") or stem in NOT_IMAGES:
            continue
        if stem.startswith("glut_"):
            # GLUT programs have their own reference script: make_glut_expected.py.
            continue
        found.append((stem, os.path.join(C_TESTS, entry), "c++" if ext == ".cpp" else "cc"))
    return found


def check_tools():
    for tool, hint in (("cc", "apt-get install gcc"), ("c++", "apt-get install g++")):
        if shutil.which(tool) is None:
            fail("the compiler '%s' is not installed: %s" % (tool, hint))
    if not os.path.exists("/usr/include/GL/osmesa.h"):
        fail("Mesa's /usr/include/GL/osmesa.h is missing: " + INSTALL_HINT)
    if not os.path.exists("/usr/include/GL/glu.h"):
        fail("Mesa's /usr/include/GL/glu.h is missing: apt-get install libglu1-mesa-dev")
    lib = subprocess.run(["cc", "-print-file-name=libOSMesa.so"],
                         capture_output=True, text=True).stdout.strip()
    if not os.path.isabs(lib) or not os.path.exists(lib):
        fail("Mesa's libOSMesa.so is not found by the linker: " + INSTALL_HINT)


def read_ppm(path):
    """(width, height, rgb bytes with the top row first) from a binary P6 file."""
    with open(path, "rb") as f:
        data = f.read()
    fields = []
    pos = 0
    while len(fields) < 4:
        while pos < len(data) and data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            while pos < len(data) and data[pos:pos + 1] != b"\n":
                pos += 1
            continue
        start = pos
        while pos < len(data) and not data[pos:pos + 1].isspace():
            pos += 1
        if start == pos:
            raise ValueError("%s: truncated PPM header" % path)
        fields.append(data[start:pos])
    pos += 1  # the single whitespace byte after maxval
    if fields[0] != b"P6" or int(fields[3]) != 255:
        raise ValueError("%s: not an 8-bit binary PPM (P6, maxval 255)" % path)
    w, h = int(fields[1]), int(fields[2])
    pixels = data[pos:pos + w * h * 3]
    if len(pixels) != w * h * 3:
        raise ValueError("%s: %d bytes of pixels, expected %d" % (path, len(pixels), w * h * 3))
    return w, h, pixels


def png_chunk(kind, payload):
    body = kind + payload
    return struct.pack(">I", len(payload)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)


def write_png(path, w, h, rgb):
    """RGB8, non-interlaced, filter type 0 (None) on every row."""
    stride = w * 3
    raw = b"".join(b"\x00" + rgb[y * stride:(y + 1) * stride] for y in range(h))
    png = (b"\x89PNG\r\n\x1a\n"
           + png_chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
           + png_chunk(b"IDAT", zlib.compress(raw, 9))
           + png_chunk(b"IEND", b""))
    tmp = path + ".tmp"
    with open(tmp, "wb") as f:
        f.write(png)
    os.replace(tmp, path)


def render(name, source, compiler, driver, workdir, out_dir):
    exe = os.path.join(workdir, name)
    cmd = [compiler, "-O1", "-Wall", "-I/usr/include", source, "-o", exe, "-lOSMesa", "-lGLU", "-lm"]
    built = subprocess.run(cmd, capture_output=True, text=True)
    if built.returncode != 0:
        fail("%s: compiling failed:\n  %s\n%s%s" % (name, " ".join(cmd), built.stdout, built.stderr))
    if built.stderr.strip():
        print("%s: compiler warnings:\n%s" % (name, built.stderr.rstrip()))

    ppm = os.path.join(workdir, name + ".ppm")
    env = dict(os.environ)
    env["GALLIUM_DRIVER"] = driver
    env.pop("LD_LIBRARY_PATH", None)  # Mesa's own libOSMesa, not a softgl directory
    env.pop("LD_PRELOAD", None)
    try:
        ran = subprocess.run([exe, ppm], env=env, capture_output=True, text=True, timeout=300)
    except subprocess.TimeoutExpired:
        fail("%s: did not finish within 300 s" % name)
    if ran.returncode != 0:
        fail("%s: exited with %s\n%s%s" % (name, ran.returncode, ran.stdout, ran.stderr))
    w, h, rgb = read_ppm(ppm)
    dest = os.path.join(out_dir, name + ".png")
    write_png(dest, w, h, rgb)
    print("%-26s %s %4dx%-4d -> %s" % (name, driver, w, h, os.path.relpath(dest, ROOT)))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--driver", default="llvmpipe", choices=("llvmpipe", "softpipe"),
                        help="Mesa gallium driver (default llvmpipe, the one the references use)")
    parser.add_argument("--only", action="append", metavar="NAME",
                        help="render only this program (without extension); may be repeated")
    parser.add_argument("--out", metavar="DIR",
                        help="write the PNGs here instead of c_tests/expected/ "
                             "(default for a driver other than llvmpipe: target/mesa_<driver>/)")
    args = parser.parse_args()

    check_tools()
    todo = programs()
    if args.only:
        known = {name for name, _, _ in todo}
        unknown = [n for n in args.only if n not in known]
        if unknown:
            fail("no such program in c_tests/: %s (known: %s)" % (", ".join(unknown), ", ".join(sorted(known))))
        todo = [p for p in todo if p[0] in args.only]

    if args.out:
        out_dir = os.path.abspath(args.out)
    elif args.driver == "llvmpipe":
        out_dir = EXPECTED
    else:
        out_dir = os.path.join(ROOT, "target", "mesa_" + args.driver)
    os.makedirs(out_dir, exist_ok=True)

    with tempfile.TemporaryDirectory(prefix="make_expected_") as workdir:
        for name, source, compiler in todo:
            render(name, source, compiler, args.driver, workdir, out_dir)
    print("make_expected: %d image(s) written to %s" % (len(todo), os.path.relpath(out_dir, ROOT)))


if __name__ == "__main__":
    main()
