#!/usr/bin/env python3
"""Healthy lumen diameters read by `stenomap lesions` against a phantom's lumen mask.

For every 4th centreline point (1 mm) of every branch that is healthy by the detector's
own reading (no masked ray, no calcium, degree <= 0.05) the phantom's lumen mask
(`<name>.vessel.mha`) is cut in the plane orthogonal to the centreline's +-1 mm chord,
on a 0.05 mm grid with nearest-neighbour samples; the connected region under the point
gives the mask's equivalent diameter d_mask = 2 sqrt(area / pi). A point is skipped when
that region holds truth (`<name>.truth.mha`: a stenosis), touches the 8 mm window's border
or is wider than 6 mm (a junction or a wide structure). The ratio d / d_mask, per dataset
and per mask diameter, is the detector's calibration on healthy vessels.

Usage (the project's Python module, `import stenomap`, from build/python):
  stenomap phantom test9 -o ph --seed 3
  for f in ph/test9_0?.mha; do stenomap lesions $f -o ph/lesions/$(basename $f .mha).json; done
  PYTHONPATH=build/python python3 scripts/healthy_diameters.py ph ph/lesions
"""
import argparse
import csv
import glob
import os
import sys

import numpy as np
from scipy.ndimage import label, map_coordinates

try:
    import stenomap
except ImportError:
    sys.exit("cannot import stenomap: build the project (make build) and set PYTHONPATH=build/python")


class Grid:
    """An image's voxels (z, y, x) and the map from patient-frame points to their indices."""

    def __init__(self, path):
        image = stenomap.read(path)
        self.array = np.asarray(image.array)
        self.spacing, self.origin = np.asarray(image.spacing), np.asarray(image.origin)
        self.inverse_direction = np.linalg.inv(np.asarray(image.direction))

    def index(self, points):
        """Points (..., 3) in mm -> their (z, y, x) voxel indices, (3, N) for map_coordinates."""
        xyz = (points.reshape(-1, 3) - self.origin) @ self.inverse_direction.T / self.spacing
        return xyz[:, ::-1].T


def mask_diameter(mask, truth, point, tangent, half=4.0, step=0.05):
    """The mask's equivalent diameter in the plane through `point` normal to `tangent`; None when skipped."""
    a = np.cross(tangent, [1.0, 0.0, 0.0])
    if np.linalg.norm(a) < 0.3:
        a = np.cross(tangent, [0.0, 1.0, 0.0])
    a /= np.linalg.norm(a)
    b = np.cross(tangent, a)
    g = np.arange(-half, half + 1e-9, step)
    u, v = np.meshgrid(g, g)
    q = point[None, None, :] + u[..., None] * a + v[..., None] * b
    index = mask.index(q)
    inside = map_coordinates(mask.array, index, order=0, mode="constant").reshape(u.shape) > 0
    lesion = map_coordinates(truth.array, index, order=0, mode="constant").reshape(u.shape) > 0
    regions, _ = label(inside)
    centre = regions[len(g) // 2, len(g) // 2]
    if centre == 0:
        return None
    region = regions == centre
    if lesion[region].any() or region[0, :].any() or region[-1, :].any() or region[:, 0].any() or region[:, -1].any():
        return None
    d = 2 * np.sqrt(region.sum() * step * step / np.pi)
    return d if d <= 6.0 else None


def dataset_ratios(phantoms, lesions, name):
    mask, truth = Grid(f"{phantoms}/{name}.vessel.mha"), Grid(f"{phantoms}/{name}.truth.mha")
    branches = {}
    for row in csv.DictReader(open(f"{lesions}/{name}.centrelines.csv")):
        branches.setdefault(row["branch"], []).append(row)
    out = []
    for rows in branches.values():
        p = np.array([[float(r[k]) for k in "xyz"] for r in rows])
        for i in range(4, len(rows) - 4, 4):
            r = rows[i]
            if float(r["masked_share"]) > 0 or float(r["calcium_mm2"]) > 0 or float(r["degree"]) > 0.05:
                continue
            d = float(r["diameter_mm"])
            if not np.isfinite(d) or d <= 0:
                continue
            t = p[i + 4] - p[i - 4]
            dm = mask_diameter(mask, truth, p[i], t / np.linalg.norm(t))
            if dm:
                out.append((dm, d / dm))
    return np.array(out).reshape(-1, 2)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("phantoms", help="folder of `stenomap phantom` (<name>.mha, .vessel.mha, .truth.mha)")
    ap.add_argument("lesions", help="folder of `stenomap lesions` outputs (<name>.centrelines.csv)")
    ap.add_argument("names", nargs="*", help="datasets (default: every <name>.mha with a centrelines CSV)")
    args = ap.parse_args()
    names = args.names or sorted(
        os.path.basename(f)[:-4] for f in glob.glob(f"{args.phantoms}/*.mha")
        if os.path.basename(f).count(".") == 1 and os.path.exists(f"{args.lesions}/{os.path.basename(f)[:-4]}.centrelines.csv"))
    if not names:
        sys.exit(f"{args.lesions}: no <name>.centrelines.csv for the phantoms in {args.phantoms}")
    every = []
    for name in names:
        r = dataset_ratios(args.phantoms, args.lesions, name)
        if len(r) == 0:
            print(f"{name}: no healthy point")
            continue
        every.append(r)
        print(f"{name}: {len(r)} points, median d / d_mask {np.median(r[:, 1]):.3f}")
    if not every:
        return
    r = np.concatenate(every)
    print("mask diameter (mm)  points  median  q25    q75")
    for lo, hi in [(0, 1.5), (1.5, 2), (2, 2.5), (2.5, 3), (3, 3.5), (3.5, 4), (4, 6)]:
        s = r[(r[:, 0] >= lo) & (r[:, 0] < hi), 1]
        if len(s):
            print(f"{lo:4.1f}-{hi:<4.1f}            {len(s):6d}  {np.median(s):.3f}  {np.quantile(s, .25):.3f}  {np.quantile(s, .75):.3f}")


if __name__ == "__main__":
    main()
