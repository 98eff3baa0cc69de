#!/bin/sh
# Presentation time per frame at 1024x1024 through softgl's GLX, with MIT-SHM and with
# XPutImage (SOFTGL_NO_SHM=1), on a fresh Xvfb. Wall-clock: on a loaded machine the figures
# are noise; compare the two lines of one run. Needs target/release/libsoftgl.so built.
# usage: scripts/glx_present_time.sh [FRAMES]
set -eu
repo=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/lib"
ln -s "$repo/target/release/libsoftgl.so" "$work/lib/libGL.so.1"
cc -O2 -I "$repo/c_tests/glx" "$repo/c_tests/glx/glx_swap_time.c" -o "$work/swap_time" -lX11 -lGL -lm
frames=${1:-30}
xvfb-run -a -s "-screen 0 1280x1024x24" sh -c "
    printf 'MIT-SHM:  '; LD_LIBRARY_PATH='$work/lib' SOFTGL_NO_SHM= '$work/swap_time' $frames
    printf 'XPutImage: '; LD_LIBRARY_PATH='$work/lib' SOFTGL_NO_SHM=1 '$work/swap_time' $frames"
