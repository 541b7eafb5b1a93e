#!/usr/bin/env python3
"""Compares the silhouettes of two pictures of the same view: the pixels that differ
from each picture's background (the commonest colour on its border). Passes when the
masks agree on at least MIN_AGREE of the pixels, the object covers a real part of the
picture (an empty render cannot pass on a small object) and the masks' intersection
over union is at least MIN_IOU.

usage: mask_compare.py A.png B.png [MIN_AGREE [MIN_IOU]]
Reads the pictures through ImageMagick's `convert` (raw RGB), no Python imaging module.
"""
import subprocess
import sys
from collections import Counter


def read_rgb(path):
    size = subprocess.run(["identify", "-format", "%w %h", path], check=True, capture_output=True, text=True)
    w, h = (int(x) for x in size.stdout.split())
    raw = subprocess.run(["convert", path, "-depth", "8", "rgb:-"], check=True, capture_output=True).stdout
    if len(raw) != w * h * 3:
        sys.exit(f"{path}: expected {w * h * 3} bytes of RGB, got {len(raw)}")
    return w, h, raw


def mask(w, h, raw, tolerance=12):
    px = [tuple(raw[3 * i:3 * i + 3]) for i in range(w * h)]
    border = [px[x] for x in range(w)] + [px[(h - 1) * w + x] for x in range(w)]
    border += [px[y * w] for y in range(h)] + [px[y * w + w - 1] for y in range(h)]
    bg = Counter(border).most_common(1)[0][0]
    return [max(abs(p[c] - bg[c]) for c in range(3)) > tolerance for p in px], bg


def main():
    a, b = sys.argv[1], sys.argv[2]
    min_agree = float(sys.argv[3]) if len(sys.argv) > 3 else 0.95
    min_iou = float(sys.argv[4]) if len(sys.argv) > 4 else 0.85
    wa, ha, ra = read_rgb(a)
    wb, hb, rb = read_rgb(b)
    if (wa, ha) != (wb, hb):
        sys.exit(f"sizes differ: {a} is {wa}x{ha}, {b} is {wb}x{hb}")
    ma, bga = mask(wa, ha, ra)
    mb, bgb = mask(wb, hb, rb)
    n = wa * ha
    agree = sum(1 for x, y in zip(ma, mb) if x == y) / n
    inter = sum(1 for x, y in zip(ma, mb) if x and y)
    union = sum(1 for x, y in zip(ma, mb) if x or y)
    iou = inter / union if union else 0.0
    cover_a, cover_b = sum(ma) / n, sum(mb) / n
    print(f"agree {agree:.4f} iou {iou:.4f} cover {cover_a:.3f} / {cover_b:.3f} background {bga} / {bgb}")
    if cover_a < 0.05 or cover_b < 0.05:
        sys.exit("FAIL: an object covers less than 5% of a picture")
    if agree < min_agree:
        sys.exit(f"FAIL: the silhouettes agree on {agree:.4f} of the pixels, less than {min_agree}")
    if iou < min_iou:
        sys.exit(f"FAIL: intersection over union {iou:.4f}, less than {min_iou}")


if __name__ == "__main__":
    main()
