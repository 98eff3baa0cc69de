#!/usr/bin/env python3
"""Generate softgl's GLUT font tables from freely licensed fonts.

    python3 scripts/make_glut_fonts.py

writes src/glut/fonts/bitmap_data.rs and src/glut/fonts/stroke_data.rs (both committed, so
building softgl needs none of the font packages).

Sources (Debian 12 packages; the script stops with an install hint when one is missing):

  GLUT_BITMAP_9_BY_15, GLUT_BITMAP_8_BY_13   xfonts-base: the X11 misc-fixed fonts
      /usr/share/fonts/X11/misc/9x15-ISO8859-1.pcf.gz, 8x13-ISO8859-1.pcf.gz
      (font-misc-misc: "Public domain font.  Share and enjoy.")
  GLUT_BITMAP_TIMES_ROMAN_10/24, GLUT_BITMAP_HELVETICA_10/12/18   xfonts-75dpi
      /usr/share/fonts/X11/75dpi/timR10.pcf.gz, timR24…, helvR10…, helvR12…, helvR18…
      (ISO10646 files, codes 0..255 with three codes remapped below; font-adobe-75dpi: Adobe / DEC permission notice: use, copy, modify,
      distribute and sell without fee, keeping the copyright and permission notices)
  GLUT_STROKE_ROMAN, GLUT_STROKE_MONO_ROMAN   hershey-fonts-data
      /usr/share/hershey-fonts/rowmans.jhf (Roman simplex; the Hershey fonts' licence:
      usable by anyone for any purpose, with the acknowledgements written into the table)

The PCF files are parsed by the reader below (the PCF format of the X.Org server: a table
of contents, then PROPERTIES, ACCELERATORS, METRICS, BITMAPS, BDF_ENCODINGS … tables, each
with its own format word). Only the Python standard library is used.

Metrics that freeglut defines itself, and that no font file holds, are facts measured from
freeglut 3.4 (scripts/measure_freeglut_fonts.c run against the system libglut):
glutBitmapHeight of each bitmap font, and glutStrokeWidthf of every stroke character.
"""

import gzip
import os
import struct
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT_DIR = os.path.join(ROOT, "src", "glut", "fonts")
MISC = "/usr/share/fonts/X11/misc"
DPI75 = "/usr/share/fonts/X11/75dpi"
HERSHEY = "/usr/share/hershey-fonts"

# freeglut's Adobe fonts follow the X11 encoding of their time, in which code 39 was
# quoteright, 45 minus and 96 quoteleft (their advances there are those glyphs' — measured);
# today's ISO8859-1 files put quotesingle, hyphen and grave there. The ISO10646 files have
# both, so those fonts are read from them with these codes remapped.
OLD_X11_CODES = {39: 0x2019, 45: 0x2212, 96: 0x2018}

# (Rust name, file, package, glutBitmapHeight as freeglut 3.4 reports it, remapped codes).
# The misc-fixed ISO8859-1 files have the VT100 graphics at codes 1..31, as freeglut does.
BITMAP_FONTS = [
    ("FIXED_9_BY_15", MISC + "/9x15-ISO8859-1.pcf.gz", "xfonts-base", 16, {}),
    ("FIXED_8_BY_13", MISC + "/8x13-ISO8859-1.pcf.gz", "xfonts-base", 14, {}),
    ("TIMES_ROMAN_10", DPI75 + "/timR10.pcf.gz", "xfonts-75dpi", 14, OLD_X11_CODES),
    ("TIMES_ROMAN_24", DPI75 + "/timR24.pcf.gz", "xfonts-75dpi", 29, OLD_X11_CODES),
    ("HELVETICA_10", DPI75 + "/helvR10.pcf.gz", "xfonts-75dpi", 14, OLD_X11_CODES),
    ("HELVETICA_12", DPI75 + "/helvR12.pcf.gz", "xfonts-75dpi", 16, OLD_X11_CODES),
    ("HELVETICA_18", DPI75 + "/helvR18.pcf.gz", "xfonts-75dpi", 23, OLD_X11_CODES),
]
ROWMANS = HERSHEY + "/rowmans.jhf"

# glutStrokeWidthf(GLUT_STROKE_ROMAN, c) of freeglut 3.4 for c = 32..127 (0 for the others),
# measured with scripts/measure_freeglut_fonts.c; GLUT_STROKE_MONO_ROMAN's is 104.762 for
# all of 32..127. (Hershey's own advances differ from these by 3–5 font units, 15–25 GLUT
# units: freeglut's Roman is another digitisation of Hershey's design.)
FREEGLUT_ROMAN_WIDTHS = [
    104.762, 26.6238, 51.4352, 79.4886, 76.2067, 96.5743, 101.758, 13.62, 47.1733, 47.5333,
    59.439, 97.2543, 26.0638, 100.754, 26.4838, 82.1067, 77.0667, 66.5295, 77.6467, 77.0467,
    80.1686, 77.6867, 73.8048, 77.2267, 77.6667, 74.0648, 26.2238, 26.3038, 81.6105, 97.2543,
    81.6105, 73.9029, 74.3648, 80.4905, 83.6267, 84.4886, 85.2867, 78.1848, 78.7448, 89.7686,
    89.0867, 21.3, 59.999, 79.3267, 71.3229, 97.2105, 88.8067, 88.8305, 85.6667, 88.0905,
    82.3667, 80.8267, 71.9467, 89.4867, 81.6105, 100.518, 72.3667, 79.6505, 73.7467, 46.1133,
    78.2067, 46.3933, 90.2305, 104.062, 83.5714, 66.6029, 70.4629, 68.9229, 70.2629, 68.5229,
    38.6552, 70.9829, 71.021, 28.8638, 36.2314, 62.521, 19.34, 123.962, 70.881, 71.7448,
    70.8029, 70.7429, 49.4952, 62.321, 39.3152, 71.161, 60.6029, 80.4905, 56.401, 66.0648,
    61.821, 41.6295, 23.78, 41.4695, 91.2743, 66.6667,
]
MONO_WIDTH = 104.762
# Hershey's Roman simplex has capitals 21 units high; GLUT's are 100 units high.
HERSHEY_SCALE = 100.0 / 21.0
# Hershey's baseline (y grows downwards in the .jhf coordinates).
HERSHEY_BASELINE = 9


def fail(message):
    print("make_glut_fonts: " + message, file=sys.stderr)
    sys.exit(1)


def need(path, package):
    if not os.path.exists(path):
        fail("%s is missing: apt-get install %s" % (path, package))


def package_version(package):
    try:
        out = subprocess.run(["dpkg-query", "-W", "-f=${Version}", package],
                             capture_output=True, text=True, check=True).stdout
        return out.strip() or "unknown"
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


# ---- PCF ---------------------------------------------------------------------------------

PCF_PROPERTIES = 1 << 0
PCF_ACCELERATORS = 1 << 1
PCF_METRICS = 1 << 2
PCF_BITMAPS = 1 << 3
PCF_BDF_ENCODINGS = 1 << 5
PCF_BDF_ACCELERATORS = 1 << 8
PCF_COMPRESSED_METRICS = 0x100
PCF_FORMAT_MASK = 0xFFFFFF00


class Reader:
    """Integers of one PCF table in the byte order its format word names."""

    def __init__(self, data, offset):
        self.data, self.pos = data, offset
        (self.format,) = struct.unpack_from("<I", data, offset)
        self.pos += 4
        self.big = bool(self.format & (1 << 2))  # PCF_BYTE_MASK: most significant byte first

    def take(self, code):
        fmt = (">" if self.big else "<") + code
        values = struct.unpack_from(fmt, self.data, self.pos)
        self.pos += struct.calcsize(fmt)
        return values if len(values) > 1 else values[0]


def read_metric(r, compressed):
    if compressed:
        lb, rb, w, asc, desc = (b - 0x80 for b in struct.unpack_from("5B", r.data, r.pos))
        r.pos += 5
    else:
        lb, rb, w, asc, desc, _attrs = r.take("6h")
    return {"left": lb, "right": rb, "advance": w, "ascent": asc, "descent": desc}


def parse_pcf(path):
    with gzip.open(path, "rb") as f:
        data = f.read()
    if data[:4] != b"\x01fcp":
        fail("%s is not a PCF font" % path)
    (count,) = struct.unpack_from("<I", data, 4)
    tables = {}
    for i in range(count):
        kind, _fmt, _size, offset = struct.unpack_from("<4I", data, 8 + 16 * i)
        tables[kind] = offset

    # Metrics of every glyph.
    r = Reader(data, tables[PCF_METRICS])
    compressed = (r.format & PCF_FORMAT_MASK) == PCF_COMPRESSED_METRICS
    n = r.take("h") if compressed else r.take("i")
    metrics = [read_metric(r, compressed) for _ in range(n)]

    # Bitmaps: rows padded to 1 << (format & 3) bytes, bits most significant first when
    # PCF_BIT_MASK (1 << 3) is set, in scan units of 1 << ((format >> 4) & 3) bytes.
    r = Reader(data, tables[PCF_BITMAPS])
    pad = 1 << (r.format & 3)
    msb_bits = bool(r.format & (1 << 3))
    unit = 1 << ((r.format >> 4) & 3)
    n_bitmaps = r.take("i")
    offsets = [r.take("i") for _ in range(n_bitmaps)]
    sizes = [r.take("i") for _ in range(4)]
    base = r.pos
    blob = data[base:base + sizes[r.format & 3]]
    if n_bitmaps != len(metrics):
        fail("%s: %d bitmaps for %d metrics" % (path, n_bitmaps, len(metrics)))

    glyphs = []
    for m, off in zip(metrics, offsets):
        w = m["right"] - m["left"]
        h = m["ascent"] + m["descent"]
        stride = (w + 7) // 8
        padded = (stride + pad - 1) // pad * pad
        rows = []
        for y in range(h):
            raw = bytearray(blob[off + y * padded: off + (y + 1) * padded])
            if unit > 1 and (r.big != msb_bits):
                # Byte order within a scan unit differs from the bit order: swap each unit.
                for k in range(0, len(raw), unit):
                    raw[k:k + unit] = raw[k:k + unit][::-1]
            if not msb_bits:
                raw = bytearray(int("{:08b}".format(b)[::-1], 2) for b in raw)
            rows.append(bytes(raw[:stride]))
        glyphs.append((m, rows))

    # Encodings: character code → glyph index (0xFFFF: none).
    r = Reader(data, tables[PCF_BDF_ENCODINGS])
    min2, max2, min1, max1, default = r.take("5h")
    span2 = max2 - min2 + 1
    index = [r.take("H") for _ in range(span2 * (max1 - min1 + 1))]

    def glyph_index(code):
        b1, b2 = code >> 8, code & 0xFF
        if not (min1 <= b1 <= max1 and min2 <= b2 <= max2):
            return None
        g = index[(b1 - min1) * span2 + (b2 - min2)]
        return None if g == 0xFFFF else g

    # Accelerators: the font's ascent and descent.
    r = Reader(data, tables.get(PCF_BDF_ACCELERATORS, tables.get(PCF_ACCELERATORS)))
    r.pos += 8
    ascent, descent = r.take("i"), r.take("i")
    return glyphs, glyph_index, default, ascent, descent


def bitmap_font(name, path, package, height, remap):
    """(glyph records for codes 0..=255, their bits) of one font.

    Code 0 is empty with zero advance (glutBitmapWidth(font, 0) is 0 in freeglut); a code the
    font has no glyph for draws nothing and advances by the space's width (the widths
    freeglut reports for them)."""
    need(path, package)
    glyphs, glyph_index, _default, ascent, descent = parse_pcf(path)
    space = glyphs[glyph_index(32)][0]["advance"]
    records, bits = [], bytearray()
    for code in range(256):
        g = glyph_index(remap.get(code, code)) if code != 0 else None
        if g is None:
            records.append((0, 0, 0, 0, space if code else 0, len(bits)))
            continue
        m, rows = glyphs[g]
        w = m["right"] - m["left"]
        h = m["ascent"] + m["descent"]
        offset = len(bits)
        # glBitmap's rows go bottom to top.
        for row in reversed(rows):
            bits += row
        # glBitmap(w, h, xorig, yorig, advance, 0): xorig = −left bearing, yorig = descent.
        records.append((w, h, -m["left"], m["descent"], m["advance"], offset))
    return {"name": name, "path": path, "package": package, "height": height,
            "ascent": ascent, "descent": descent, "records": records, "bits": bytes(bits)}


def write_bitmaps(fonts):
    out = [
        "// Generated by scripts/make_glut_fonts.py — do not edit; regenerate with",
        "//     python3 scripts/make_glut_fonts.py",
        "// (needs the Debian packages xfonts-base and xfonts-75dpi).",
        "//",
        "// Provenance:",
    ]
    for package in ("xfonts-base", "xfonts-75dpi"):
        out.append("//   %s %s:" % (package, package_version(package)))
        for f in fonts:
            if f["package"] == package:
                out.append("//     %s (%s)" % (f["path"], f["name"]))
    out += [
        "//   xfonts-base's 9x15 and 8x13 are the X11 misc-fixed fonts (font-misc-misc), whose",
        "//   licence is: \"Public domain font.  Share and enjoy.\"",
        "//   xfonts-75dpi's timR and helvR fonts are font-adobe-75dpi: Copyright 1984-1989, 1994",
        "//   Adobe Systems Incorporated; Copyright 1988, 1994 Digital Equipment Corporation.",
        "//   Permission to use, copy, modify, distribute and sell them for any purpose and",
        "//   without fee is granted, provided the copyright notices and the permission notice",
        "//   appear in all copies and supporting documentation, and the names of Adobe Systems",
        "//   and Digital Equipment Corporation are not used in advertising or publicity without",
        "//   written permission; they make no representations about suitability (\"as is\").",
        "//   Adobe is a trademark of Adobe Systems Incorporated.",
        "//   (/usr/share/doc/xfonts-75dpi/copyright has the full notice.)",
        "",
        "use super::{BitmapFont, BitmapGlyph};",
        "",
    ]
    for f in fonts:
        out.append("/// %s: glyphs for codes 0..=255 (ISO 8859-1), rows bottom to top, %s."
                   % (os.path.basename(f["path"]), "most significant bit leftmost"))
        out.append("pub static %s: BitmapFont = BitmapFont {" % f["name"])
        out.append("    height: %d," % f["height"])
        out.append("    glyphs: &[")
        for code, (w, h, xo, yo, adv, off) in enumerate(f["records"]):
            out.append("        BitmapGlyph { width: %d, height: %d, xorig: %d, yorig: %d, "
                       "advance: %d, bits: %d }, // %d" % (w, h, xo, yo, adv, off, code))
        out.append("    ],")
        out.append("    bits: &[")
        bits = f["bits"]
        for k in range(0, len(bits), 16):
            out.append("        " + " ".join("0x%02x," % b for b in bits[k:k + 16]))
        out.append("    ],")
        out.append("};")
        out.append("")
    return "\n".join(out)


# ---- Hershey -------------------------------------------------------------------------------

def parse_jhf(path):
    """The glyphs of a .jhf file, in order: (left, right, strokes of (x, y) points)."""
    need(path, "hershey-fonts-data")
    with open(path, encoding="ascii") as f:
        text = f.read()
    records, current = [], ""
    for line in text.split("\n"):
        if not line.strip() and not current:
            continue
        current += line
        n = int(current[5:8])
        if len(current) >= 8 + 2 * n:
            records.append(current)
            current = ""
    glyphs = []
    for rec in records:
        n = int(rec[5:8])
        body = rec[8:8 + 2 * n]
        left, right = ord(body[0]) - ord("R"), ord(body[1]) - ord("R")
        strokes, stroke = [], []
        for k in range(2, len(body), 2):
            pair = body[k:k + 2]
            if pair == " R":
                if stroke:
                    strokes.append(stroke)
                stroke = []
            else:
                stroke.append((ord(pair[0]) - ord("R"), ord(pair[1]) - ord("R")))
        if stroke:
            strokes.append(stroke)
        glyphs.append((left, right, strokes))
    return glyphs


def stroke_glyphs(hershey, widths):
    """GLUT-unit glyphs for codes 0..=127: Hershey's strokes scaled by 100/21, y up from the
    baseline, the ink centred in the advance freeglut reports."""
    glyphs = []
    for code in range(128):
        i = code - 32
        if i < 0 or i >= len(hershey) or widths[code] == 0:
            glyphs.append((0.0, []))
            continue
        _left, _right, strokes = hershey[i]
        advance = widths[code]
        xs = [x for s in strokes for x, _ in s]
        shift = 0.0
        if xs:
            ink = (max(xs) - min(xs)) * HERSHEY_SCALE
            shift = (advance - ink) / 2 - min(xs) * HERSHEY_SCALE
        out = [[(round(x * HERSHEY_SCALE + shift, 4), round((HERSHEY_BASELINE - y) * HERSHEY_SCALE, 4))
                for x, y in s] for s in strokes]
        glyphs.append((advance, out))
    return glyphs


def write_strokes(hershey_path):
    hershey = parse_jhf(hershey_path)
    if len(hershey) < 96:
        fail("%s has %d glyphs, expected 96 (codes 32..127)" % (hershey_path, len(hershey)))
    roman = [0.0] * 32 + FREEGLUT_ROMAN_WIDTHS
    mono = [0.0] * 32 + [MONO_WIDTH] * 96
    out = [
        "// Generated by scripts/make_glut_fonts.py — do not edit; regenerate with",
        "//     python3 scripts/make_glut_fonts.py",
        "// (needs the Debian package hershey-fonts-data).",
        "//",
        "// Provenance: hershey-fonts-data %s, %s (Roman simplex)," % (
            package_version("hershey-fonts-data"), hershey_path),
        "// codes 32..=127 in the file's order; coordinates scaled by 100/21 (capitals 100",
        "// units high), y up from the baseline. The advances are freeglut 3.4's glutStrokeWidthf",
        "// (measured: scripts/measure_freeglut_fonts.c), each glyph's ink centred in its advance.",
        "// The Hershey fonts' licence asks that these acknowledgements go with the data:",
        "//   - The Hershey Fonts were originally created by Dr. A. V. Hershey while working at the",
        "//     U. S. National Bureau of Standards.",
        "//   - The format of the Font data in this distribution was originally created by",
        "//     James Hurt, Cognition, Inc., 900 Technology Park Drive, Billerica, MA 01821",
        "//     (mit-eddie!ci-dandelion!hurt)",
        "// and that it is not converted into the U.S. NTIS distribution format (it is not).",
        "",
        "use super::{StrokeFont, StrokeGlyph};",
        "",
    ]
    shared_strokes, tail = None, []
    for name, widths, doc in (("ROMAN", roman, "GLUT_STROKE_ROMAN (proportional)"),
                              ("MONO_ROMAN", mono, "GLUT_STROKE_MONO_ROMAN (every advance 104.762)")):
        glyphs = stroke_glyphs(hershey, widths)
        points, strokes = [], []
        out.append("/// %s: glyphs for codes 0..=127." % doc)
        out.append("pub static %s: StrokeFont = StrokeFont {" % name)
        out.append("    glyphs: &[")
        for code, (advance, ss) in enumerate(glyphs):
            first = len(strokes)
            for s in ss:
                strokes.append((len(points), len(s)))
                points.extend(s)
            out.append("        StrokeGlyph { advance: %s, strokes: %d, count: %d }, // %d"
                       % (repr(float(advance)), first, len(ss), code))
        out.append("    ],")
        # Both fonts have the same strokes (only the x positions differ): one table.
        if shared_strokes is None:
            shared_strokes = strokes
            tail.append("/// The (first point, point count) of every stroke of both fonts.")
            tail.append("static STROKES: &[(u16, u16)] = &[")
            for k in range(0, len(strokes), 8):
                tail.append("    " + " ".join("(%d, %d)," % s for s in strokes[k:k + 8]))
            tail.append("];")
        elif strokes != shared_strokes:
            fail("the two stroke fonts' strokes differ")
        out.append("    strokes: STROKES,")
        out.append("    points: &[")
        for k in range(0, len(points), 4):
            out.append("        " + " ".join("(%s, %s)," % (repr(float(x)), repr(float(y)))
                                           for x, y in points[k:k + 4]))
        out.append("    ],")
        out.append("};")
        out.append("")
    return "\n".join(out + tail) + "\n"


def main():
    fonts = [bitmap_font(*f) for f in BITMAP_FONTS]
    for f in fonts:
        print("%s: ascent %d descent %d, glutBitmapHeight %d, %d bytes of bits"
              % (f["name"], f["ascent"], f["descent"], f["height"], len(f["bits"])))
    with open(os.path.join(OUT_DIR, "bitmap_data.rs"), "w") as f:
        f.write(write_bitmaps(fonts))
    with open(os.path.join(OUT_DIR, "stroke_data.rs"), "w") as f:
        f.write(write_strokes(ROWMANS))
    print("wrote src/glut/fonts/bitmap_data.rs and stroke_data.rs")


if __name__ == "__main__":
    main()
