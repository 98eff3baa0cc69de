#!/usr/bin/env bash
# Renders every c_tests program (and examples/) with the built `softgl run` in every quality
# mode, with SOFTGL_THREADS=1 and with the default thread count, and prints one SHA-256 per
# frame. A refactoring that must not change a pixel is checked by diffing two runs:
#
#     cargo build --release && scripts/image_hashes.sh > before.txt
#     ... change ...
#     cargo build --release && scripts/image_hashes.sh > after.txt && diff before.txt after.txt
#
# The frames themselves stay in target/image_hashes/ for a look.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=target/release/softgl
[ -x "$bin" ] || { echo "image_hashes: $bin missing: run cargo build --release" >&2; exit 2; }
out=target/image_hashes
rm -rf "$out"
mkdir -p "$out"
options() {
  # The program's `softgl-test:` line (GLUT programs' sizes, frames, keys), as shell words.
  local line
  line=$(grep -m1 'softgl-test:' "$1" || true)
  line=${line#*softgl-test:}
  line=${line%\*/}
  echo "$line"
}
for src in c_tests/*.c c_tests/*.cpp examples/*.c; do
  name=$(basename "${src%.*}")
  case "$name" in which_renderer|select_pick|occlusion_query) continue ;; esac
  opts=$(options "$src")
  # OSMesa programs (not GLUT ones) write the PPM their first argument names.
  case "$name" in glut_*|lecture_scene) args="" ;; *) args='-- "$dir/out.ppm"' ;; esac
  for q in reference exact fast pixel; do
    for t in 1 default; do
      dir="$out/$name/$q-$t"
      mkdir -p "$dir"
      if [ "$t" = 1 ]; then threads=(SOFTGL_THREADS=1); else threads=(); fi
      eval "env ${threads[*]:-} SOFTGL_QUALITY=$q \"$bin\" run \"$src\" -o \"$dir/frame-%03d.png\" $opts $args" \
        >/dev/null 2>"$dir/stderr.txt" || echo "FAILED $name $q $t"
    done
  done
done
cd "$out"
find . -name '*.png' -o -name '*.ppm' | sort | xargs sha256sum
