"""Healthy vessels 2.5-4 mm wide read within a few per cent of the phantom's lumen mask.

usage: healthy_calibration.py <stenomap> <phantom spec.yaml> <scratch dir>
Runs `stenomap phantom` and `stenomap lesions`, then scripts/healthy_diameters.py's
comparison of each healthy section's diameter with the mask's equivalent diameter.
A PSF read from the noise's fragments in tissue (0.25 mm for this scan's 0.45) left the
blurred lumen's tail short and read them ~10 % narrow (2026-12-18, thirteenth session).
"""
import os
import shutil
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "scripts"))
import healthy_diameters  # noqa: E402

stenomap, spec, out = sys.argv[1:4]
shutil.rmtree(out, ignore_errors=True)
subprocess.run([stenomap, "--quiet", "phantom", spec, "-o", out, "--seed", "3"], check=True, stdout=subprocess.DEVNULL)
name = "rca_noise12"
subprocess.run([stenomap, "--quiet", "lesions", f"{out}/{name}.mha", "-o", f"{out}/lesions/{name}.json"], check=True,
               stdout=subprocess.DEVNULL)
r = healthy_diameters.dataset_ratios(out, f"{out}/lesions", name)
wide = r[(r[:, 0] >= 2.5) & (r[:, 0] < 4.0), 1]
assert len(wide) >= 30, f"only {len(wide)} healthy points 2.5-4 mm wide"
median = float(np.median(wide))
print(f"{len(wide)} healthy points 2.5-4 mm wide: median d / d_mask {median:.3f}")
assert 0.93 <= median <= 1.03, f"healthy vessels read {median:.3f} of the mask's diameter (expected 0.93-1.03)"
