#!/usr/bin/env python3
"""Frame-to-frame continuity across floating-origin re-centres in a `sim_demo run` output folder.

usage: check_frame_continuity.py RUN_DIR [SHARE_SLACK] [MEAN_SLACK_CODES]

Reads RUN_DIR/frames.csv (columns png and rebases) and the PNG of every frame (run with
--frame-every 1). For each consecutive pair of frames it measures the mean absolute difference
(8-bit sRGB codes, all channels) and the share of pixels whose largest channel difference is
above 8 codes (a visible change: an edge that moved, a cloud that appeared). A pair across
which `rebases` grew is a re-centre; the others are ordinary motion. Passes (exit 0) when at
least one re-centre and two ordinary pairs were seen and every re-centre pair has
  - a share of changed pixels at most the largest ordinary pair's plus SHARE_SLACK (default
    0.001, a tenth of a percent: a horizon that moved one row at 320x180 changes 0.6 %), and
  - a mean difference at most the largest ordinary pair's plus MEAN_SLACK_CODES (default 1: the
    sky's cube faces and the ground's haze are sampled again in the new frame, which moves a
    pixel by the rounding of one code at most where nothing moved).
Exit 1 when it fails, 2 for bad input. PNGs are decoded here (8-bit RGB, zlib + the five PNG
row filters) so that the test needs nothing beyond Python's standard library.
"""
import csv
import os
import struct
import sys
import zlib


def read_png(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(path + ": not a PNG")
    pos = 8
    idat = b""
    width = height = None
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            if depth != 8 or colour not in (2, 6):
                raise ValueError(path + ": expected 8-bit RGB or RGBA")
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        elif kind == b"IEND":
            break
    raw = zlib.decompress(idat)
    stride = width * channels
    out = bytearray(height * stride)
    prev = bytearray(stride)
    src = 0
    for y in range(height):
        filt = raw[src]
        line = bytearray(raw[src + 1:src + 1 + stride])
        src += 1 + stride
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = prev[i]
            c = prev[i - channels] if i >= channels else 0
            if filt == 1:
                line[i] = (line[i] + a) & 255
            elif filt == 2:
                line[i] = (line[i] + b) & 255
            elif filt == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif filt == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[i] = (line[i] + pred) & 255
        out[y * stride:(y + 1) * stride] = line
        prev = line
    if channels == 4:
        out = bytearray(v for i, v in enumerate(out) if i % 4 != 3)
    return width, height, bytes(out)


def difference(a, b):
    if a[0] != b[0] or a[1] != b[1]:
        raise ValueError("frames of different sizes")
    pa, pb = a[2], b[2]
    total = 0
    changed = 0
    for i in range(0, len(pa), 3):
        d = max(abs(pa[i] - pb[i]), abs(pa[i + 1] - pb[i + 1]), abs(pa[i + 2] - pb[i + 2]))
        total += abs(pa[i] - pb[i]) + abs(pa[i + 1] - pb[i + 1]) + abs(pa[i + 2] - pb[i + 2])
        changed += d > 8
    return total / len(pa), changed / (len(pa) // 3)


def main(argv):
    if len(argv) < 2:
        print("usage: check_frame_continuity.py RUN_DIR [SHARE_SLACK] [MEAN_SLACK_CODES]",
              file=sys.stderr)
        return 2
    run = argv[1]
    share_slack = float(argv[2]) if len(argv) > 2 else 0.001
    mean_slack = float(argv[3]) if len(argv) > 3 else 1.0
    with open(os.path.join(run, "frames.csv")) as f:
        rows = list(csv.DictReader(f))
    if any(not r["png"] for r in rows):
        print("error: every frame needs its PNG (run with --frame-every 1)", file=sys.stderr)
        return 2
    images = [read_png(os.path.join(run, r["png"])) for r in rows]
    ordinary = []
    recentres = []
    for i in range(1, len(rows)):
        mean, share = difference(images[i - 1], images[i])
        across = int(rows[i]["rebases"]) > int(rows[i - 1]["rebases"])
        (recentres if across else ordinary).append((i, mean, share))
        print("frames %d-%d: mean %.3f codes, %.4f of pixels > 8 codes%s"
              % (i - 1, i, mean, share, " (re-centre)" if across else ""))
    if not recentres or len(ordinary) < 2:
        print("error: expected a re-centre and two ordinary pairs, found %d and %d"
              % (len(recentres), len(ordinary)), file=sys.stderr)
        return 1
    mean_limit = max(m for _, m, _ in ordinary) + mean_slack
    share_limit = max(s for _, _, s in ordinary) + share_slack
    ok = all(m <= mean_limit and s <= share_limit for _, m, s in recentres)
    print("limits: mean %.3f codes, share %.4f; re-centre pairs %s: %s"
          % (mean_limit, share_limit,
             ", ".join("(%.3f, %.4f)" % (m, s) for _, m, s in recentres), "ok" if ok else "FAIL"))
    return 0 if ok else 1


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv))
    except (OSError, ValueError, KeyError) as e:
        print("error: %s" % e, file=sys.stderr)
        sys.exit(2)
