#!/usr/bin/env bash
# Installs what softgl's tests need on Debian: a C and C++ compiler, Mesa's OSMesa (the
# reference renderer the tests compare against, and the library a "drop-in" test links
# against), GLU, freeglut + Xvfb for the GLUT reference images, cmake + pkg-config for the
# test that builds programs against `softgl install`, and libx11-dev for the GLX tests
# (tests/glx.rs build X programs and run them under Xvfb), valgrind for the memcheck runs
# of tests/memcheck.rs. Python 3 (stdlib only) runs the reference scripts; binutils' nm
# lists the system freeglut's exports for tests/header_exports.rs.
# python3-opengl (PyOpenGL) runs the PyOpenGL GLUT test of tests/glx.rs; libxext6 is the
# libXext softgl's GLX loads for MIT-SHM, util-linux's unshare gives tests/glx.rs an Xvfb
# that cannot attach a segment.
# Already-installed packages are left alone.
set -euo pipefail
packages=(gcc g++ binutils make cmake pkg-config python3 python3-opengl libosmesa6-dev libglu1-mesa-dev freeglut3-dev libx11-dev libxext6 util-linux xvfb xauth valgrind)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install-deps: installing ${missing[*]}" >&2
if [ "$(id -u)" -ne 0 ]; then
  SUDO=sudo
else
  SUDO=
fi
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
