#!/usr/bin/env python3
"""Generates shim/glut/src/font_data.inc: the GLUT bitmap and stroke fonts.

Sources (Debian packages; see shim/glut/README.md for provenance and licences):
  bitmap fonts  xfonts-base   /usr/share/fonts/X11/misc/{9x15,8x13}-ISO8859-1.pcf.gz  (public domain)
                xfonts-75dpi  /usr/share/fonts/X11/75dpi/{timR10,timR24,helvR10,helvR12,helvR18}-ISO8859-1.pcf.gz
                              (Adobe/DEC permission notice, reproduced in the README)
                pcf2bdf       converts PCF to BDF
  stroke fonts  hershey-fonts-data /usr/share/hershey-fonts/rowmans.jhf (Hershey Roman Simplex)

These are the X fonts GLUT's bitmap fonts were named after (GLUT_BITMAP_TIMES_ROMAN_10 is
-adobe-times-medium-r-normal--10-100-75-75-p-54-iso8859-1, and so on). Run:
    python3 shim/glut/tools/gen_fonts.py > shim/glut/src/font_data.inc
"""
import gzip
import subprocess
import sys

BITMAP_FONTS = [
    # (C identifier, X font file, GLUT name)
    ("k9By15", "/usr/share/fonts/X11/misc/9x15-ISO8859-1.pcf.gz", "-misc-fixed-medium-r-normal--15-140-75-75-C-90-iso8859-1"),
    ("k8By13", "/usr/share/fonts/X11/misc/8x13-ISO8859-1.pcf.gz", "-misc-fixed-medium-r-normal--13-120-75-75-C-80-iso8859-1"),
    ("kTimesRoman10", "/usr/share/fonts/X11/75dpi/timR10-ISO8859-1.pcf.gz", "-adobe-times-medium-r-normal--10-100-75-75-p-54-iso8859-1"),
    ("kTimesRoman24", "/usr/share/fonts/X11/75dpi/timR24-ISO8859-1.pcf.gz", "-adobe-times-medium-r-normal--24-240-75-75-p-124-iso8859-1"),
    ("kHelvetica10", "/usr/share/fonts/X11/75dpi/helvR10-ISO8859-1.pcf.gz", "-adobe-helvetica-medium-r-normal--10-100-75-75-p-56-iso8859-1"),
    ("kHelvetica12", "/usr/share/fonts/X11/75dpi/helvR12-ISO8859-1.pcf.gz", "-adobe-helvetica-medium-r-normal--12-120-75-75-p-67-iso8859-1"),
    ("kHelvetica18", "/usr/share/fonts/X11/75dpi/helvR18-ISO8859-1.pcf.gz", "-adobe-helvetica-medium-r-normal--18-180-75-75-p-98-iso8859-1"),
]
HERSHEY_ROMAN = "/usr/share/hershey-fonts/rowmans.jhf"


def bdf_of(pcf_gz):
    pcf = gzip.open(pcf_gz).read()
    out = subprocess.run(["pcf2bdf"], input=pcf, capture_output=True, check=True).stdout
    return out.decode("latin-1")


def parse_bdf(text):
    props, glyphs = {}, {}
    lines = iter(text.splitlines())
    for line in lines:
        key, _, rest = line.partition(" ")
        if key in ("FONT_ASCENT", "FONT_DESCENT"):
            props[key] = int(rest)
        elif key == "FONT":
            props[key] = rest
        elif key == "STARTCHAR":
            g = {}
            for line in lines:
                k, _, r = line.partition(" ")
                if k == "ENCODING":
                    g["code"] = int(r.split()[0])
                elif k == "DWIDTH":
                    g["dwidth"] = int(r.split()[0])
                elif k == "BBX":
                    g["bbx"] = [int(v) for v in r.split()]
                elif k == "BITMAP":
                    rows = []
                    for line in lines:
                        if line.startswith("ENDCHAR"):
                            break
                        rows.append(bytes.fromhex(line.strip()))
                    g["rows"] = rows
                    break
            if 0 <= g.get("code", -1) < 256:
                glyphs[g["code"]] = g
    return props, glyphs


def emit_bitmap(ident, path, xname, out):
    props, glyphs = parse_bdf(bdf_of(path))
    height = props["FONT_ASCENT"] + props["FONT_DESCENT"]
    bits, table = [], []
    for code in range(256):
        g = glyphs.get(code)
        if g is None:
            table.append((0, 0, 0, 0, 0, 0))
            continue
        w, h, xoff, yoff = g["bbx"]
        rowbytes = (w + 7) // 8
        rows = [r[:rowbytes].ljust(rowbytes, b"\0") for r in g["rows"]]
        assert len(rows) == h, (path, code)
        offset = len(bits)
        for r in reversed(rows):          # glBitmap wants the bottom row first
            bits.extend(r)
        table.append((w, h, -xoff, -yoff, g["dwidth"], offset))
    out.append(f"// {xname}\n// from {path} (font {props['FONT']})")
    out.append(f"const uint8_t {ident}Bits[] = {{")
    for i in range(0, len(bits), 24):
        out.append("  " + ",".join(f"0x{b:02x}" for b in bits[i:i + 24]) + ",")
    out.append("};")
    out.append(f"const BitmapGlyph {ident}Glyphs[256] = {{")
    for code, (w, h, xo, yo, adv, off) in enumerate(table):
        out.append(f"  {{{w},{h},{xo},{yo},{adv},{off}}},  // {code}")
    out.append("};")
    out.append(f"const BitmapFontData {ident} = {{\"{xname}\", {height}, {ident}Glyphs, {ident}Bits}};\n")


def emit_hershey(path, out):
    # James Hurt's format: 5-char glyph number, 3-char vertex count, then pairs of
    # characters, each coordinate = ord(c) - ord('R'); the first pair is the left and
    # right margins; " R" lifts the pen. Lines can wrap; a glyph's data is
    # 2 * count characters after the first 8.
    text = open(path, encoding="latin-1").read().replace("\r", "")
    glyphs, pos = [], 0
    lines = text.split("\n")
    i = 0
    while i < len(lines):
        line = lines[i]
        i += 1
        if not line.strip():
            continue
        count = int(line[5:8])
        data = line[8:]
        while len(data) < 2 * count and i < len(lines):
            data += lines[i]
            i += 1
        pairs = [data[2 * k:2 * k + 2] for k in range(count)]
        left, right = ord(pairs[0][0]) - 82, ord(pairs[0][1]) - 82
        strokes, cur = [], []
        for p in pairs[1:]:
            if p == " R":
                if cur:
                    strokes.append(cur)
                cur = []
            else:
                cur.append((ord(p[0]) - 82, ord(p[1]) - 82))
        if cur:
            strokes.append(cur)
        glyphs.append((left, right, strokes))
    assert len(glyphs) == 96, len(glyphs)
    points, lines_out, table = [], [], []
    for left, right, strokes in glyphs:
        first = len(lines_out)
        for s in strokes:
            lines_out.append((len(points), len(s)))
            points.extend(s)
        table.append((left, right, first, len(strokes)))
    out.append(f"// Hershey Roman Simplex, from {path} (characters 32..127)")
    out.append("// Coordinates are Hershey units: x right, y DOWN, baseline at y = 9.")
    out.append("const int8_t kHersheyPoints[][2] = {")
    for k in range(0, len(points), 12):
        out.append("  " + ",".join(f"{{{x},{y}}}" for x, y in points[k:k + 12]) + ",")
    out.append("};")
    out.append("const StrokeLineData kHersheyLines[] = {")
    for k in range(0, len(lines_out), 10):
        out.append("  " + ",".join(f"{{{a},{b}}}" for a, b in lines_out[k:k + 10]) + ",")
    out.append("};")
    out.append("const StrokeGlyphData kHersheyGlyphs[96] = {")
    for code, (l, r, f, n) in enumerate(table):
        out.append(f"  {{{l},{r},{f},{n}}},  // {code + 32}")
    out.append("};\n")


def main():
    out = ["// Generated by shim/glut/tools/gen_fonts.py; do not edit. Provenance: shim/glut/README.md.",
           "// clang-format off"]
    for ident, path, xname in BITMAP_FONTS:
        emit_bitmap(ident, path, xname, out)
    emit_hershey(HERSHEY_ROMAN, out)
    sys.stdout.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
