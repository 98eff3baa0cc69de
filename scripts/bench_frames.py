#!/usr/bin/env python3
"""Whole-frame benchmarks: each benches/frames program built once against Mesa's OSMesa and once
against softgl, timed in the same run, reported as ms per frame, ratios and peak memory.

    python3 scripts/bench_frames.py [--frames N] [--repeat R] [--only NAME]
                                    [--modes reference,exact,fast,pixel] [--markdown]
                                    [--plot out.png] [--sizes 256,512,1024,2048]
                                    [--threads 1]
                                    [--mesa llvmpipe]

The fill-bound programs (fill_quads: 48 lit full-viewport quads back to front, opaque, depth
test; fill_quads_blend: the same blended; fill_textured: 30 textured, blended ones) read their window size from BENCH_SIZE: --sizes runs
each program that does (those calling `bench_size`, benches/frames/bench_common.h) once per size, as scene "name@size" — the
resolution sweep. --threads N runs every renderer with SOFTGL_THREADS=N and LP_NUM_THREADS=N
(llvmpipe's), for one-thread figures.

Rows: softgl in each quality mode (SOFTGL_QUALITY), Mesa llvmpipe (both threads) and Mesa
softpipe (fewer frames: it is slow); with --repeat R every renderer runs R times, the rounds
interleaved, and each row shows the median time. "vs ref" is the speedup over softgl
`reference`. Error columns compare each image with softgl's
`reference` mode: max and mean channel error and the share of pixels off by more than one
level. "peak MiB" is the run's maximum resident set size, measured by GNU time
(/usr/bin/time -f %M) when it is installed (see GNU_TIME below for why not by wait4 alone).
--markdown prints the table as Markdown too; --plot writes a PNG of the max channel error
against ms/frame (both on log axes), one panel per scene. Only the Python standard library is
used. Needs `cargo build --release` and Mesa (apt-get install libosmesa6-dev).
"""

import argparse
import math
import os
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BENCH = os.path.join(ROOT, "benches", "frames")
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.dont_write_bytecode = True  # no scripts/__pycache__ from the import below
from make_expected import write_png  # noqa: E402  (the stdlib PNG encoder)


def sh(cmd, env=None):
    r = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if r.returncode != 0:
        sys.exit("bench: %s failed:\n%s%s" % (" ".join(cmd), r.stdout, r.stderr))
    return r.stdout


# GNU time, if installed: it forks the benchmark from its own small process, so the peak RSS
# it reports (%M, KiB) is the benchmark's. The ru_maxrss that wait4 gives for a child spawned
# by Python is not: Linux carries the spawning process's high-water mark over the exec, so it
# is at least Python's own peak (on some kernels it was seen to be far off altogether).
GNU_TIME = "/usr/bin/time" if os.access("/usr/bin/time", os.X_OK) else None


def run_measured(cmd, env, tmp):
    """Runs `cmd`; returns (its stdout, its peak RSS in KiB, whether that figure is exact)."""
    out_path = os.path.join(tmp, "stdout.txt")
    err_path = os.path.join(tmp, "stderr.txt")
    rss_path = os.path.join(tmp, "rss.txt")
    argv = ([GNU_TIME, "-f", "%M", "-o", rss_path] if GNU_TIME else []) + cmd
    flags = os.O_WRONLY | os.O_CREAT | os.O_TRUNC
    actions = [(os.POSIX_SPAWN_OPEN, 1, out_path, flags, 0o644),
               (os.POSIX_SPAWN_OPEN, 2, err_path, flags, 0o644)]
    pid = os.posix_spawn(argv[0], argv, env, file_actions=actions)
    _, status, usage = os.wait4(pid, 0)
    with open(out_path) as f:
        out = f.read()
    if os.waitstatus_to_exitcode(status) != 0:
        with open(err_path) as f:
            sys.exit("bench: %s failed:\n%s%s" % (" ".join(cmd), out, f.read()))
    if GNU_TIME:
        with open(rss_path) as f:
            last = f.read().split()
        if last and last[-1].isdigit():
            return out, int(last[-1]), True
    return out, usage.ru_maxrss, False


def source_with_headers(path):
    """A program's text with that of the local headers it includes (one level deep)."""
    with open(path) as f:
        text = f.read()
    for line in text.splitlines():
        if line.startswith('#include "'):
            header = os.path.join(os.path.dirname(path), line.split('"')[1])
            if os.path.exists(header):
                with open(header) as f:
                    text += f.read()
    return text


def read_ppm(path):
    with open(path, "rb") as f:
        data = f.read()
    parts = data.split(b"\n", 3)
    return parts[3]


def error(a, b):
    """(max channel error, mean channel error, % of pixels with a channel off by > 1)."""
    diff = [abs(x - y) for x, y in zip(a, b)]
    n = len(a) // 3
    off = sum(1 for p in zip(diff[0::3], diff[1::3], diff[2::3]) if max(p) > 1)
    return max(diff), sum(diff) / len(diff), 100.0 * off / n


# ----- a tiny raster canvas and a 5 × 7 bitmap font, for the plot -----

# Each glyph: seven rows of five cells, top row first ("#" = ink).
GLYPH_ROWS = {
    "0": ".###. #...# #..## #.#.# ##..# #...# .###.",
    "1": "..#.. .##.. ..#.. ..#.. ..#.. ..#.. .###.",
    "2": ".###. #...# ....# ...#. ..#.. .#... #####",
    "3": "##### ...#. ..#.. ...#. ....# #...# .###.",
    "4": "...#. ..##. .#.#. #..#. ##### ...#. ...#.",
    "5": "##### #.... ####. ....# ....# #...# .###.",
    "6": "..##. .#... #.... ####. #...# #...# .###.",
    "7": "##### ....# ...#. ..#.. .#... .#... .#...",
    "8": ".###. #...# #...# .###. #...# #...# .###.",
    "9": ".###. #...# #...# .#### ....# ...#. .##..",
    "A": ".###. #...# #...# ##### #...# #...# #...#",
    "B": "####. #...# #...# ####. #...# #...# ####.",
    "C": ".###. #...# #.... #.... #.... #...# .###.",
    "D": "###.. #..#. #...# #...# #...# #..#. ###..",
    "E": "##### #.... #.... ####. #.... #.... #####",
    "F": "##### #.... #.... ####. #.... #.... #....",
    "G": ".###. #...# #.... #.### #...# #...# .####",
    "H": "#...# #...# #...# ##### #...# #...# #...#",
    "I": ".###. ..#.. ..#.. ..#.. ..#.. ..#.. .###.",
    "J": "..### ...#. ...#. ...#. ...#. #..#. .##..",
    "K": "#...# #..#. #.#.. ##... #.#.. #..#. #...#",
    "L": "#.... #.... #.... #.... #.... #.... #####",
    "M": "#...# ##.## #.#.# #.#.# #...# #...# #...#",
    "N": "#...# #...# ##..# #.#.# #..## #...# #...#",
    "O": ".###. #...# #...# #...# #...# #...# .###.",
    "P": "####. #...# #...# ####. #.... #.... #....",
    "Q": ".###. #...# #...# #...# #.#.# #..#. .##.#",
    "R": "####. #...# #...# ####. #.#.. #..#. #...#",
    "S": ".#### #.... #.... .###. ....# ....# ####.",
    "T": "##### ..#.. ..#.. ..#.. ..#.. ..#.. ..#..",
    "U": "#...# #...# #...# #...# #...# #...# .###.",
    "V": "#...# #...# #...# #...# #...# .#.#. ..#..",
    "W": "#...# #...# #...# #.#.# #.#.# #.#.# .#.#.",
    "X": "#...# #...# .#.#. ..#.. .#.#. #...# #...#",
    "Y": "#...# #...# .#.#. ..#.. ..#.. ..#.. ..#..",
    "Z": "##### ....# ...#. ..#.. .#... #.... #####",
    ".": "..... ..... ..... ..... ..... .##.. .##..",
    ",": "..... ..... ..... ..... .##.. ..#.. .#...",
    "%": "##... ##..# ...#. ..#.. .#... #..## ...##",
    "/": "..... ....# ...#. ..#.. .#... #.... .....",
    "-": "..... ..... ..... ##### ..... ..... .....",
    "_": "..... ..... ..... ..... ..... ..... #####",
    ":": "..... .##.. .##.. ..... .##.. .##.. .....",
    "(": "...#. ..#.. .#... .#... .#... ..#.. ...#.",
    ")": ".#... ..#.. ...#. ...#. ...#. ..#.. .#...",
    ">": ".#... ..#.. ...#. ....# ...#. ..#.. .#...",
    "<": "...#. ..#.. .#... #.... .#... ..#.. ...#.",
    "=": "..... ..... ##### ..... ##### ..... .....",
    "+": "..... ..#.. ..#.. ##### ..#.. ..#.. .....",
    "*": "..... ..#.. #.#.# .###. #.#.# ..#.. .....",
    "'": "..#.. ..#.. ..... ..... ..... ..... .....",
    " ": "..... ..... ..... ..... ..... ..... .....",
}
GLYPHS = {k: v.replace(" ", "") for k, v in GLYPH_ROWS.items()}
assert all(len(v.split()) == 7 and all(len(r) == 5 for r in v.split())
           for v in GLYPH_ROWS.values()), "every glyph is 7 rows of 5 cells"


class Canvas:
    def __init__(self, w, h, bg=(255, 255, 255)):
        self.w, self.h = w, h
        self.px = bytearray(bytes(bg) * (w * h))

    def put(self, x, y, c):
        if 0 <= x < self.w and 0 <= y < self.h:
            i = 3 * (y * self.w + x)
            self.px[i:i + 3] = bytes(c)

    def rect(self, x0, y0, x1, y1, c):
        """Fills [x0, x1) × [y0, y1)."""
        x0, x1 = max(0, x0), min(self.w, x1)
        row = bytes(c) * max(0, x1 - x0)
        for y in range(max(0, y0), min(self.h, y1)):
            i = 3 * (y * self.w + x0)
            self.px[i:i + len(row)] = row

    def hline(self, x0, x1, y, c):
        self.rect(min(x0, x1), y, max(x0, x1) + 1, y + 1, c)

    def vline(self, x, y0, y1, c):
        self.rect(x, min(y0, y1), x + 1, max(y0, y1) + 1, c)

    def frame(self, x0, y0, x1, y1, c):
        self.hline(x0, x1, y0, c)
        self.hline(x0, x1, y1, c)
        self.vline(x0, y0, y1, c)
        self.vline(x1, y0, y1, c)

    def marker(self, shape, cx, cy, r, c, outline=(0, 0, 0)):
        """A filled marker of radius r with a one-pixel outline."""
        def inside(dx, dy, rr):
            if shape == "circle":
                return dx * dx + dy * dy <= rr * rr + rr
            if shape == "square":
                return max(abs(dx), abs(dy)) <= rr * 0.8
            if shape == "diamond":
                return abs(dx) + abs(dy) <= rr
            if shape == "triangle":  # pointing up
                return -rr <= dy <= rr * 0.7 and abs(dx) * 1.7 <= (dy + rr) * 1.0
            if shape == "down":  # triangle pointing down
                return -rr * 0.7 <= dy <= rr and abs(dx) * 1.7 <= (rr - dy) * 1.0
            return abs(dx) <= rr and abs(dy) <= rr
        for dy in range(-r - 1, r + 2):
            for dx in range(-r - 1, r + 2):
                if inside(dx, dy, r):
                    self.put(cx + dx, cy + dy, c)
                elif inside(dx, dy, r + 1):
                    self.put(cx + dx, cy + dy, outline)

    def text(self, x, y, s, c=(0, 0, 0), scale=2):
        """Draws `s` with its top-left corner at (x, y); returns the width drawn."""
        for k, ch in enumerate(s.upper()):
            g = GLYPHS.get(ch, GLYPHS["*"])
            ox = x + k * 6 * scale
            for row in range(7):
                for col in range(5):
                    if g[row * 5 + col] == "#":
                        self.rect(ox + col * scale, y + row * scale,
                                  ox + (col + 1) * scale, y + (row + 1) * scale, c)
        return text_width(s, scale)

    def png(self, path):
        write_png(path, self.w, self.h, bytes(self.px))


def text_width(s, scale=2):
    return len(s) * 6 * scale - scale


STYLES = {  # renderer label → (colour, marker shape)
    "softgl reference": ((31, 119, 180), "circle"),
    "softgl exact": ((255, 127, 14), "diamond"),
    "softgl fast": ((44, 160, 44), "triangle"),
    "softgl pixel": ((148, 103, 189), "down"),
    "mesa llvmpipe": ((214, 39, 40), "square"),
    "mesa softpipe": ((120, 120, 120), "square"),
}


def style(label):
    return STYLES.get(label, ((23, 190, 207), "circle"))


def fmt_ms(v):
    if v >= 1:
        return "%g" % v
    return ("%.3f" % v).rstrip("0")


# The error axis: max channel error in 8-bit levels, on a log(1 + e) scale from 0 to 255.
ERROR_TICKS = (0, 1, 2, 5, 10, 20, 50, 100, 255)


def error_scale(e):
    return math.log10(1 + e) / math.log10(256)


def draw_panel(cv, x0, y0, w, h, scene, rows):
    """One scene: max channel error against ms/frame, both on log scales."""
    grey, light, black = (90, 90, 90), (225, 225, 225), (0, 0, 0)
    left, right, top, bottom = 70, 24, 34, 56
    px0, px1, py0, py1 = x0 + left, x0 + w - right, y0 + top, y0 + h - bottom
    cv.text(x0 + (w - text_width(scene)) // 2, y0 + 8, scene)
    cv.text(x0 + 8, y0 + 10, "max error", grey, scale=1)
    # x: log10(ms), padded by a fifth of a decade (at least a decade wide).
    logs = [math.log10(r["ms"]) for r in rows]
    lo, hi = min(logs) - 0.2, max(logs) + 0.2
    if hi - lo < 1:
        mid = (hi + lo) / 2
        lo, hi = mid - 0.5, mid + 0.5

    def sx(ms):
        return int(round(px0 + (math.log10(ms) - lo) / (hi - lo) * (px1 - px0)))

    def sy(e):
        return int(round(py1 - 6 - error_scale(e) * (py1 - py0 - 12)))

    # Grid and ticks: 1, 2, 5 per decade on short ranges, decades only on long ones.
    mults = (1, 2, 5) if hi - lo <= 3.5 else (1,)
    for k in range(math.floor(lo), math.ceil(hi) + 1):
        for m in mults:
            v = m * 10.0 ** k
            if lo <= math.log10(v) <= hi:
                x = sx(v)
                cv.vline(x, py0, py1, light)
                cv.vline(x, py1, py1 + 5, black)
                label = fmt_ms(v)
                cv.text(x - text_width(label) // 2, py1 + 9, label, grey)
    for e in ERROR_TICKS:
        y = sy(e)
        cv.hline(px0, px1, y, light)
        cv.hline(px0 - 5, px0, y, black)
        label = str(e)
        cv.text(px0 - 9 - text_width(label), y - 7, label, grey)
    cv.frame(px0, py0, px1, py1, black)
    xl = "ms per frame (log)"
    cv.text(px0 + (px1 - px0 - text_width(xl)) // 2, py1 + 31, xl, black)
    # Points, largest markers first so that coinciding ones stay visible; then, where some
    # pixels are off by more than one level, their share beside the point.
    placed = []
    for r in sorted(rows, key=lambda r: -marker_radius(style(r["label"])[1])):
        colour, shape = style(r["label"])
        x, y = sx(r["ms"]), sy(r["max"])
        cv.marker(shape, x, y, marker_radius(shape), colour)
        placed.append((x, y, r))
    for x, y, r in placed:
        if r["off"] <= 0:
            continue
        note = ("%.3g%%" % r["off"] if r["off"] >= 0.001 else "< 0.001%") + " > 1"
        tx = x + 13
        if tx + text_width(note, 1) > px1 - 2:
            tx = x - 13 - text_width(note, 1)
        cv.text(tx, y - 3, note, style(r["label"])[0], scale=1)


def marker_radius(shape):
    return {"circle": 9, "diamond": 7, "square": 6}.get(shape, 8)


def plot(path, results, title, against):
    """results: [(scene, rows)]; writes a PNG of one panel per scene, two per row."""
    cols = 2 if len(results) > 1 else 1
    nrows = (len(results) + cols - 1) // cols
    pw, ph, head, legend_h = 620, 400, 64, 50
    sub = ("y: largest channel difference from %s, in 8-bit levels (log scale)."
           " beside a point: share of pixels off by more than 1 level." % against)
    labels = []
    for _, rows in results:
        for r in rows:
            if r["label"] not in labels:
                labels.append(r["label"])
    widths = [26 + text_width(lb) + 30 for lb in labels]
    width = max(cols * pw + 20, text_width(title) + 40, text_width(sub, 1) + 40, sum(widths))
    cv = Canvas(width, head + nrows * ph + legend_h)
    cv.text((cv.w - text_width(title)) // 2, 14, title)
    cv.text((cv.w - text_width(sub, 1)) // 2, 40, sub, (90, 90, 90), scale=1)
    x_panels = (cv.w - cols * pw) // 2
    for i, (scene, rows) in enumerate(results):
        draw_panel(cv, x_panels + (i % cols) * pw, head + (i // cols) * ph, pw, ph, scene, rows)
    x = (cv.w - sum(widths)) // 2
    y = cv.h - legend_h // 2
    for lb, wd in zip(labels, widths):
        colour, shape = style(lb)
        cv.marker(shape, x + 8, y, marker_radius(shape), colour)
        cv.text(x + 22, y - 7, lb)
        x += wd
    cv.png(path)


def markdown(results, against):
    lines = ["| scene | renderer | ms/frame | vs llvmpipe | speedup over reference | max err"
             " | mean err | > 1 level | peak MiB |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|"]
    for scene, rows in results:
        for r in rows:
            lines.append("| %s | %s | %.3f | %.2f× | %.2f× | %d | %.4f | %.3f %% | %.1f |" % (
                scene, r["label"], r["ms"], r["ratio"], r["speedup"], r["max"], r["mean"],
                r["off"], r["rss"] / 1024.0))
    lines.append("")
    lines.append("Error columns: 8-bit channel levels against %s." % against)
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(
        description="Whole-frame benchmarks of softgl against Mesa's OSMesa: ms per frame,"
                    " error against softgl reference, peak memory.")
    ap.add_argument("--frames", type=int, default=20)
    ap.add_argument("--only", action="append", help="a benches/frames program name (repeatable)")
    ap.add_argument("--modes", default="reference,exact,fast,pixel",
                    help="comma-separated SOFTGL_QUALITY values")
    ap.add_argument("--repeat", type=int, default=1,
                    help="rounds of every renderer (interleaved); rows show the median")
    ap.add_argument("--markdown", action="store_true", help="also print a Markdown table")
    ap.add_argument("--plot", metavar="PNG", help="write error against time as a PNG")
    ap.add_argument("--sizes", help="comma-separated window sizes for the programs that read"
                    " BENCH_SIZE (a resolution sweep)")
    ap.add_argument("--mesa", default="llvmpipe,softpipe",
                    help="comma-separated Mesa drivers to run (llvmpipe is required)")
    ap.add_argument("--threads", type=int,
                    help="SOFTGL_THREADS and LP_NUM_THREADS for every renderer")
    args = ap.parse_args()
    libdir = os.path.join(ROOT, "target", "release", "softgl-lib")
    so = os.path.join(ROOT, "target", "release", "libsoftgl.so")
    if not os.path.exists(so):
        sys.exit("bench: build first: cargo build --release")
    os.makedirs(libdir, exist_ok=True)
    for name in ("libGL.so.1", "libGL.so", "libOSMesa.so.8", "libOSMesa.so"):
        link = os.path.join(libdir, name)
        if os.path.lexists(link):
            os.remove(link)
        os.symlink(so, link)
    if not os.path.exists("/usr/include/GL/osmesa.h"):
        sys.exit("bench: Mesa's OSMesa is missing: apt-get install libosmesa6-dev")
    tmp = tempfile.mkdtemp(prefix="softgl-bench-")
    programs = sorted(p[:-2] for p in os.listdir(BENCH) if p.endswith(".c"))
    if args.only:
        unknown = [p for p in args.only if p not in programs]
        if unknown:
            sys.exit("bench: no benches/frames program named %s (have: %s)"
                     % (", ".join(unknown), ", ".join(programs)))
        programs = [p for p in programs if p in args.only]
    modes = [m for m in args.modes.split(",") if m]
    against = "softgl reference" if "reference" in modes else "mesa llvmpipe"
    print("%-16s %-17s %10s %8s %8s %5s %8s %8s %9s" % (
        "scene", "renderer", "ms/frame", "vs llvm", "vs ref", "max", "mean", ">1 lvl",
        "peak MiB"))
    results = []
    rss_exact = True
    base_env = dict(os.environ)
    if args.threads:
        base_env.update(SOFTGL_THREADS=str(args.threads), LP_NUM_THREADS=str(args.threads))
    scenes = []
    for prog in programs:
        src = os.path.join(BENCH, prog + ".c")
        sized = "bench_size(" in source_with_headers(src)
        if args.sizes and sized:
            scenes += [(prog, "%s@%s" % (prog, n), n) for n in args.sizes.split(",") if n]
        else:
            scenes.append((prog, prog, None))
    built = set()
    for prog, scene, size in scenes:
        src = os.path.join(BENCH, prog + ".c")
        soft = os.path.join(tmp, prog + "_softgl")
        mesa = os.path.join(tmp, prog + "_mesa")
        if prog not in built:
            sh(["cc", "-O2", "-I", os.path.join(ROOT, "include"), src, "-L", libdir,
                "-Wl,-rpath," + libdir, "-lOSMesa", "-lGL", "-lm", "-o", soft])
            sh(["cc", "-O2", src, "-lOSMesa", "-lm", "-o", mesa])
            built.add(prog)
        env = dict(base_env, BENCH_SIZE=size) if size else base_env
        # Every renderer once per round, rounds interleaved (so a noisy moment hits them all
        # alike); each row reports the median of its rounds and the largest peak memory.
        renderers = [("softgl " + m, [soft], dict(env, SOFTGL_QUALITY=m), args.frames)
                     for m in modes]
        renderers += [("mesa " + d, [mesa], dict(env, GALLIUM_DRIVER=d), frames)
                      for d, frames in (("llvmpipe", args.frames),
                                        ("softpipe", max(2, args.frames // 10)))
                      if d in args.mesa.split(",")]
        times = {label: [] for label, _, _, _ in renderers}
        peak = {label: 0 for label, _, _, _ in renderers}
        images = {}
        for _ in range(args.repeat):
            for label, cmd, env, frames in renderers:
                out = os.path.join(tmp, "%s_%s.ppm" % (scene, label.replace(" ", "_")))
                text, rss, exact = run_measured(cmd + [str(frames), out], env, tmp)
                rss_exact = rss_exact and exact
                times[label].append(float(text.split()[1]))
                peak[label] = max(peak[label], rss)
                images[label] = out
        runs = [(label, statistics.median(times[label]), peak[label], images[label])
                for label, _, _, _ in renderers]
        llvm = [r[1] for r in runs if r[0] == "mesa llvmpipe"][0]
        ref_ms = [r[1] for r in runs if r[0] == "softgl reference"]
        ref_label = "softgl reference" if against == "softgl reference" else "mesa llvmpipe"
        ref_img = read_ppm([r[3] for r in runs if r[0] == ref_label][0])
        rows = []
        for label, ms, rss, out in runs:
            mx, mean, off = error(read_ppm(out), ref_img)
            speedup = ref_ms[0] / ms if ref_ms else float("nan")
            rows.append(dict(label=label, ms=ms, ratio=ms / llvm, speedup=speedup, max=mx,
                             mean=mean, off=off, rss=rss))
            print("%-16s %-17s %10.3f %7.2fx %7.2fx %5d %8.4f %7.3f%% %9.1f" % (
                scene, label, ms, ms / llvm, speedup, mx, mean, off, rss / 1024.0), flush=True)
        results.append((scene, rows))
    print("(error columns: against %s)" % against)
    if not rss_exact:
        print("(peak MiB: GNU time is missing, so these are wait4's figures, which include this"
              " script's own peak; install it for exact ones: apt-get install time)")
    if args.markdown:
        print()
        print(markdown(results, against))
    if args.plot:
        title = "softgl quality modes and Mesa: error against time, %d frames" % args.frames
        plot(args.plot, results, title, against)
        print("bench: wrote %s" % args.plot)


if __name__ == "__main__":
    main()
