#!/usr/bin/python3
"""Peer for test_frangi_peer.cpp: scikit-image's Frangi filter on a raw float32 volume.

usage: peer_frangi.py <dir>
  reads  <dir>/volume.raw (float32, C order) and <dir>/params.json
         {"shape": [nz, ny, nx], "sigmas": [...], "alpha": a, "beta": b, "gamma": c}
  writes <dir>/skimage.raw (float32, same shape)
Bright tubes (black_ridges=False); borders replicated (mode="nearest") as in the
stenomap Hessian engine.
"""
import json
import sys

import numpy as np
from skimage.filters import frangi


def main(folder):
    with open(f"{folder}/params.json") as f:
        p = json.load(f)
    volume = np.fromfile(f"{folder}/volume.raw", dtype=np.float32).reshape(p["shape"])
    out = frangi(volume.astype(np.float64), sigmas=p["sigmas"], alpha=p["alpha"], beta=p["beta"],
                 gamma=p["gamma"], black_ridges=False, mode="nearest")
    out.astype(np.float32).tofile(f"{folder}/skimage.raw")


if __name__ == "__main__":
    main(sys.argv[1])
