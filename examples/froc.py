"""FROC curves of the two detectors on built-in phantoms, with `import stenomap`.

    python3 examples/froc.py out/froc.png

Makes two phantoms (coronary_tree, three_stenoses), computes the seed's stenosis map
(eq. 3.3-3.9) and the lumen-profile detector's map, scores each against the phantoms'
truth regions (eq. 3.15) at a range of thresholds, and plots sensitivity (truth regions
found) against false-positive regions per volume.
"""
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt  # noqa: E402

import stenomap  # noqa: E402

THRESHOLDS = [0.1, 0.2, 0.3, 0.4, 0.45, 0.5, 0.6, 0.7, 0.8]


def froc(maps, truths):
    """(false positives per volume, sensitivity) at each threshold, pooled over volumes."""
    points = []
    for t in THRESHOLDS:
        found = total = fp = 0
        for m, truth in zip(maps, truths):
            s = stenomap.score(m, truth, threshold=t)
            found += s["truth_detected"]
            total += s["truth_count"]
            fp += s["E_FP"]
        points.append((fp / len(maps), found / total))
    return points


def main(out_png):
    datasets = stenomap.phantom("coronary_tree", 1) + stenomap.phantom("three_stenoses", 1, background_hu=-100)
    truths = [d["truth"] for d in datasets]
    plt.figure(figsize=(5, 4))
    for measure, colour in (("stenosis_map", "tab:orange"), ("lumen_profile", "tab:blue")):
        maps = [stenomap.stenosis_map(d["ct"], measure=measure) for d in datasets]
        points = froc(maps, truths)
        plt.plot([p[0] for p in points], [p[1] for p in points], "o-", color=colour, label=measure)
        for (x, y), t in zip(points, THRESHOLDS):
            plt.annotate(f"{t:g}", (x, y), textcoords="offset points", xytext=(3, 3), fontsize=7, color=colour)
        print(measure, " ".join(f"{t:g}: {y:.0%} at {x:.1f} FP/vol" for (x, y), t in zip(points, THRESHOLDS)))
    plt.xlabel("false-positive regions per volume")
    plt.ylabel("sensitivity (truth regions found)")
    plt.xscale("symlog", linthresh=1)
    plt.ylim(0, 1.05)
    plt.legend()
    plt.title("FROC on coronary_tree and three_stenoses")
    plt.tight_layout()
    plt.savefig(out_png, dpi=120)
    print("wrote", out_png)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "froc.png")
