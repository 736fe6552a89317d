#!/usr/bin/python3
"""Contact sheet of the face population (dev-time check of make_population.mjs's output).

For each face in tests/data/population/faces/ (order of population.csv) one cell of three views:
  1. the texture PNG with the mesh drawn from its UVs (green edges; red = subject's right eye corner 33,
     blue = left eye corner 263): shows the UVs land on the face;
  2. the de-rotated mesh seen from the front (+Z), orthographic, textured (painter's algorithm over
     the triangles): should look frontal, level and not mirrored (red dot = vertex 33 on the left);
  3. the same mesh from the subject's right side (camera on -X), Lambert-shaded: the nose should point
     to the left of the view and the face should stand upright;
  4. (with --synth DIR) frames 0 and 1 of `facecloner synth --avatar <obj> --motion yaw --frames 5
     --out DIR/<id>` (the project's own VTK renderer: frontal, then yaw +45 deg), cropped to the face.
Writes tests/data/population/contact_sheet.jpg. Needs Debian's python3-opencv (cv2) and numpy.

  /usr/bin/python3 contact_sheet.py [--out FILE] [--cols N] [--synth DIR]
"""
import argparse
import csv
import os

import cv2
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
POP = os.path.normpath(os.path.join(HERE, "..", "..", "tests", "data", "population"))
VIEW = 140  # side of one view in pixels


def read_obj(path):
    v, vt, f = [], [], []
    with open(path) as fh:
        for line in fh:
            p = line.split()
            if not p:
                continue
            if p[0] == "v":
                v.append([float(x) for x in p[1:4]])
            elif p[0] == "vt":
                vt.append([float(x) for x in p[1:3]])
            elif p[0] == "f":
                f.append([int(c.split("/")[0]) - 1 for c in p[1:4]])
    return np.array(v), np.array(vt), np.array(f)


def to_view(xy, lo, hi):
    """Map model x/y (y up) into view pixels, keeping the aspect ratio."""
    span = (hi - lo).max() * 1.08
    c = (hi + lo) / 2
    px = (xy[:, 0] - c[0]) / span * VIEW + VIEW / 2
    py = -(xy[:, 1] - c[1]) / span * VIEW + VIEW / 2
    return np.stack([px, py], 1)


def textured_front(v, vt, f, tex):
    out = np.full((VIEW, VIEW, 3), 40, np.uint8)
    lo, hi = v[:, :2].min(0), v[:, :2].max(0)
    p = to_view(v[:, :2], lo, hi)
    th, tw = tex.shape[:2]
    t = np.stack([vt[:, 0] * tw, (1 - vt[:, 1]) * th], 1)
    depth = v[f].mean(1)[:, 2]
    for k in np.argsort(depth):  # far to near
        tri = f[k]
        n = np.cross(v[tri[1]] - v[tri[0]], v[tri[2]] - v[tri[0]])
        if n[2] <= 0:
            continue
        dst = p[tri].astype(np.float32)
        src = t[tri].astype(np.float32)
        x0, y0 = np.floor(dst.min(0)).astype(int)
        x1, y1 = np.ceil(dst.max(0)).astype(int) + 1
        x0, y0 = max(x0, 0), max(y0, 0)
        x1, y1 = min(x1, VIEW), min(y1, VIEW)
        if x1 <= x0 or y1 <= y0:
            continue
        m = cv2.getAffineTransform(src, (dst - [x0, y0]).astype(np.float32))
        patch = cv2.warpAffine(tex, m, (x1 - x0, y1 - y0), flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_REFLECT)
        mask = np.zeros((y1 - y0, x1 - x0), np.uint8)
        cv2.fillConvexPoly(mask, np.round((dst - [x0, y0]) * 16).astype(np.int32), 1, cv2.LINE_AA, 4)
        roi = out[y0:y1, x0:x1]
        roi[mask > 0] = patch[mask > 0]
    for i, col in ((33, (0, 0, 255)), (263, (255, 0, 0))):
        cv2.circle(out, tuple(int(round(c)) for c in p[i]), 3, col, -1)
    cv2.line(out, (0, VIEW // 2), (VIEW - 1, VIEW // 2), (90, 90, 90), 1)
    cv2.line(out, (VIEW // 2, 0), (VIEW // 2, VIEW - 1), (90, 90, 90), 1)
    return out


def shaded_side(v, f):
    out = np.full((VIEW, VIEW, 3), 40, np.uint8)
    # camera on -X looking toward +X: view x = -Z (nose to the left), view y = Y
    q = np.stack([-v[:, 2], v[:, 1]], 1)
    p = to_view(q, np.array([-80.0, -95.0]), np.array([80.0, 95.0]))
    light = np.array([-0.6, 0.3, 0.75])
    light /= np.linalg.norm(light)
    depth = -v[f].mean(1)[:, 0]  # larger = nearer the camera at -X
    for k in np.argsort(depth):
        tri = f[k]
        n = np.cross(v[tri[1]] - v[tri[0]], v[tri[2]] - v[tri[0]])
        n = n / (np.linalg.norm(n) + 1e-12)
        if n[0] > 0.05:
            continue
        g = int(60 + 180 * max(0.0, float(n @ light)))
        cv2.fillConvexPoly(out, np.round(p[tri] * 16).astype(np.int32), (g, g, g), cv2.LINE_AA, 4)
    cv2.line(out, (VIEW // 2, 0), (VIEW // 2, VIEW - 1), (90, 90, 90), 1)
    return out


def uv_overlay(vt, f, tex):
    img = cv2.resize(tex, (VIEW, VIEW), interpolation=cv2.INTER_AREA)
    t = np.stack([vt[:, 0] * VIEW, (1 - vt[:, 1]) * VIEW], 1)
    for tri in f:
        cv2.polylines(img, [np.round(t[tri] * 4).astype(np.int32)], True, (0, 200, 0), 1, cv2.LINE_AA, 2)
    for i, col in ((33, (0, 0, 255)), (263, (255, 0, 0))):
        cv2.circle(img, tuple(int(round(c)) for c in t[i]), 3, col, -1)
    return img


def synth_views(d):
    """Frames 0 and 1 of a facecloner synth run, each cropped square around the true feature points."""
    with open(os.path.join(d, "features.csv")) as fh:
        feats = list(csv.DictReader(fh))
    out = []
    for k in (0, 1):
        img = cv2.imread(os.path.join(d, "frames", f"frame_{k:05d}.png"))
        f = feats[k]
        xs = [float(f[c]) for c in f if c.endswith("_x")]
        ys = [float(f[c]) for c in f if c.endswith("_y")]
        cx, cy = (min(xs) + max(xs)) / 2, (min(ys) + max(ys)) / 2
        half = 0.8 * max(max(xs) - min(xs), max(ys) - min(ys))
        x0, y0 = int(max(0, cx - half)), int(max(0, cy - half))
        x1, y1 = int(min(img.shape[1], cx + half)), int(min(img.shape[0], cy + half))
        out.append(cv2.resize(img[y0:y1, x0:x1], (VIEW // 2 + VIEW // 4, VIEW), interpolation=cv2.INTER_AREA))
    return np.hstack(out)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=os.path.join(POP, "contact_sheet.jpg"))
    ap.add_argument("--cols", type=int, default=2)
    ap.add_argument("--synth", default="", help="folder with one facecloner synth output folder per face id")
    a = ap.parse_args()
    with open(os.path.join(POP, "population.csv")) as fh:
        rows = list(csv.DictReader(fh))
    cells = []
    for r in rows:
        d = os.path.join(POP, "faces", r["id"])
        v, vt, f = read_obj(os.path.join(d, r["id"] + ".obj"))
        tex = cv2.imread(os.path.join(d, r["id"] + ".png"))
        views = [uv_overlay(vt, f, tex), textured_front(v, vt, f, tex), shaded_side(v, f)]
        if a.synth:
            views.append(synth_views(os.path.join(a.synth, r["id"])))
        cell = np.hstack(views)
        bar = np.full((22, cell.shape[1], 3), 255, np.uint8)
        label = f"{r['id']}  [{r['split']}]  yaw {float(r['yaw_removed_deg']):.0f} pitch {float(r['pitch_removed_deg']):.0f} roll {float(r['roll_removed_deg']):.0f}"
        cv2.putText(bar, label, (4, 16), cv2.FONT_HERSHEY_SIMPLEX, 0.42, (0, 0, 0), 1, cv2.LINE_AA)
        cells.append(np.vstack([bar, cell, np.full((4, cell.shape[1], 3), 255, np.uint8)]))
    while len(cells) % a.cols:
        cells.append(np.full_like(cells[0], 255))
    grid = np.vstack([np.hstack(cells[i:i + a.cols]) for i in range(0, len(cells), a.cols)])
    cv2.imwrite(a.out, grid, [cv2.IMWRITE_JPEG_QUALITY, 65])
    print(a.out, grid.shape[1], "x", grid.shape[0], os.path.getsize(a.out), "bytes")


if __name__ == "__main__":
    main()
