#!/usr/bin/env python3
"""Vertex-bound benchmark shapes (issue 12) measured in instructions and peak memory, which a
shared machine does not disturb: each benches/frames program run under
`valgrind --tool=callgrind` (instructions of every thread, summed) and under GNU time (peak
RSS), built against softgl and, with --mesa, against Mesa's OSMesa too.

    python3 scripts/bench_vertex.py [--only NAME] [--frames N] [--threads T] [--mesa]
                                    [--sweep 50,100,200,300] [--wall R]

Rows: program (SPHERE_GRID for the sweep), renderer, instructions per frame (the counts of a
run with N frames minus those of a run with 0 frames, so start-up and the warm-up frame are
left out), peak MiB of the N-frame run. --threads sets SOFTGL_THREADS (default 1: counts do
not depend on scheduling then; llvmpipe takes LP_NUM_THREADS=T likewise). --wall R also times
R interleaved rounds of each renderer (median ms per frame, as scripts/bench_frames.py does).
The default programs are the vertex-bound shapes; --only picks any benches/frames program.
"""

import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BENCH = os.path.join(ROOT, "benches", "frames")
SHAPES = ["array_sphere", "indexed_sphere", "directional_sphere", "small_lit_draws",
          "small_lit_quads", "small_lit_cubes"]
SWEEP = "triangle_sweep"


def sh(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("bench: %s failed:\n%s%s" % (" ".join(cmd), r.stdout, r.stderr))


def instructions(cmd, env):
    """Instructions the run executes, all threads (callgrind's 'Collected')."""
    r = subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null"] + cmd,
                       capture_output=True, text=True, env=env)
    m = re.search(r"Collected : (\d+)", r.stderr)
    if r.returncode != 0 or not m:
        sys.exit("bench: callgrind of %s failed:\n%s" % (" ".join(cmd), r.stderr[-2000:]))
    return int(m.group(1))


def peak_and_ms(cmd, env):
    """(peak RSS in KiB, the program's ms_per_frame) of one run under GNU time."""
    r = subprocess.run(["/usr/bin/time", "-f", "peak %M"] + cmd, capture_output=True,
                       text=True, env=env)
    peak = re.search(r"peak (\d+)", r.stderr)
    ms = re.search(r"ms_per_frame ([0-9.]+)", r.stdout)
    if r.returncode != 0 or not peak or not ms:
        sys.exit("bench: %s failed:\n%s%s" % (" ".join(cmd), r.stdout, r.stderr))
    return int(peak.group(1)), float(ms.group(1))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", action="append", help="a benches/frames program (repeatable)")
    ap.add_argument("--frames", type=int, default=1)
    ap.add_argument("--threads", default="1")
    ap.add_argument("--mesa", action="store_true", help="llvmpipe rows too")
    ap.add_argument("--sweep", default="", help="SPHERE_GRID values for triangle_sweep")
    ap.add_argument("--wall", type=int, default=0, help="interleaved timed rounds")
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
    tmp = tempfile.mkdtemp(prefix="softgl-vertex-")
    runs = [(p, None) for p in (args.only or SHAPES)]
    runs += [(SWEEP, g) for g in args.sweep.split(",") if g]
    print("%-20s %-9s %16s %10s %10s" % ("program", "renderer", "instr/frame", "peak MiB",
                                          "ms/frame"))
    built = {}
    for prog, grid in runs:
        if prog not in built:
            src = os.path.join(BENCH, prog + ".c")
            soft, mesa = (os.path.join(tmp, prog + s) for s in ("_softgl", "_mesa"))
            sh(["cc", "-O2", "-I", os.path.join(ROOT, "include"), src, "-L", libdir,
                "-Wl,-rpath," + libdir, "-lOSMesa", "-lGL", "-lm", "-o", soft])
            if args.mesa:
                sh(["cc", "-O2", src, "-lOSMesa", "-lm", "-o", mesa])
            built[prog] = (soft, mesa)
        soft, mesa = built[prog]
        env = dict(os.environ, SOFTGL_THREADS=args.threads, LP_NUM_THREADS=args.threads)
        if grid:
            env["SPHERE_GRID"] = grid
        renderers = [("softgl", soft, env)]
        if args.mesa:
            renderers.append(("llvmpipe", mesa, dict(env, GALLIUM_DRIVER="llvmpipe")))
        label = prog if not grid else "%s %s" % (prog, grid)
        times = {r[0]: [] for r in renderers}
        for _ in range(args.wall):
            for name, exe, e in renderers:
                times[name].append(peak_and_ms([exe, str(args.frames)], e)[1])
        for name, exe, e in renderers:
            per = (instructions([exe, str(args.frames)], e)
                   - instructions([exe, "0"], e)) / max(args.frames, 1)
            peak, _ = peak_and_ms([exe, str(args.frames)], e)
            ms = statistics.median(times[name]) if times[name] else float("nan")
            print("%-20s %-9s %16.0f %10.1f %10.2f" % (label, name, per, peak / 1024.0, ms),
                  flush=True)


if __name__ == "__main__":
    main()
