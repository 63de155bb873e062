#!/usr/bin/env python3
"""Black-box mutation fuzzing of the image readers (ITK's MetaIO, NRRD and NIfTI readers
behind the project's header check) through `stenomap info`.

libFuzzer cannot reach these readers: Debian's ITK 5.2 headers build with GCC only, and the
clang build of `make fuzz` holds the ITK-free core. So this drives the release binary
with mutated files instead (no coverage guidance): byte flips, truncations, and header
fields set to odd numbers. A defect is a signal, a hang (over --timeout s), an exit code
other than 0/1/2, an "internal" error, or more than one error line.

  scripts/fuzz-readers.py build/bin/stenomap --seconds 300 [--out out/fuzz/readers]

Seeds: a small phantom written by the binary in every format it writes, and the IBSI
NRRD phantom of tests/data. Findings are copied to --out with the command's output.
"""
import argparse
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
import time

ODD_NUMBERS = ["0", "-1", "1", "-7", "3", "99999", "2147483648", "-2147483649", "1e308", "nan", "inf", "-0", "0.0", "4294967296",
               "18446744073709551616", "", "x", "1 1", "65536 65536 65536"]


def run(binary, path, timeout):
    try:
        p = subprocess.run([binary, "--quiet", "info", path], capture_output=True, text=True, errors="replace", timeout=timeout)
    except subprocess.TimeoutExpired:
        return "hang", f"no answer within {timeout} s"
    out = p.stdout + p.stderr
    if p.returncode < 0:
        return "signal", f"signal {-p.returncode}\n{out[-2000:]}"
    if p.returncode not in (0, 1, 2):
        return "exit", f"exit {p.returncode}\n{out[-2000:]}"
    if p.returncode != 0:
        errors = [line for line in p.stderr.split("\n") if line.strip()]  # not splitlines: mutated bytes may hold \x0b, \x1c, ...

        if "internal" in p.stderr:
            return "internal", p.stderr[-2000:]
        if len(errors) != 1 or not errors[0].startswith("stenomap: error: "):
            return "lines", p.stderr[-2000:]
    return None, ""


def mutate(data, rng):
    data = bytearray(data)
    # The header: the text before the first NUL byte or the first 2 KB.
    header_end = min([i for i in (data.find(b"\0"), 2048, len(data)) if i >= 0])
    kind = rng.randrange(5)
    if kind == 0 and header_end > 0:  # a number of the header set to an odd value
        text = data[:header_end].decode("latin-1")
        numbers = list(re.finditer(r"-?\d+(\.\d+)?(e[-+]?\d+)?", text))
        if numbers:
            m = rng.choice(numbers)
            text = text[: m.start()] + rng.choice(ODD_NUMBERS) + text[m.end():]
            data[:header_end] = text.encode("latin-1")
    elif kind == 1:  # truncation
        del data[rng.randrange(len(data) + 1):]
    elif kind == 2:  # byte flips, header-weighted
        for _ in range(rng.randint(1, 8)):
            i = rng.randrange(max(1, header_end)) if rng.random() < 0.7 else rng.randrange(len(data))
            if i < len(data):
                data[i] = rng.randrange(256)
    elif kind == 3 and header_end > 0:  # a header line duplicated or dropped
        lines = data[:header_end].split(b"\n")
        i = rng.randrange(len(lines))
        if rng.random() < 0.5:
            lines.insert(i, lines[i])
        else:
            del lines[i]
        data[:header_end] = b"\n".join(lines)
    else:  # a block of the data repeated or zeroed
        if len(data) > 16:
            i = rng.randrange(len(data) - 8)
            n = rng.randint(1, min(4096, len(data) - i))
            data[i:i + n] = bytes(n) if rng.random() < 0.5 else data[i:i + n] * 2
    return bytes(data)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("binary")
    ap.add_argument("--seconds", type=float, default=300)
    ap.add_argument("--timeout", type=float, default=10)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", default="out/fuzz/readers")
    a = ap.parse_args()
    rng = random.Random(a.seed)
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    work = tempfile.mkdtemp(prefix="stenomap-fuzz-readers-")
    seeds = []
    try:
        subprocess.run([a.binary, "--quiet", "phantom", "three_stenoses", "-o", work, "--set", "length_mm=16", "--set", "stenosis_length_mm=4"],
                       check=True, capture_output=True)
        ct = os.path.join(work, "three_stenoses.mha")
        for ext, kind in (("mha", "int16"), ("nrrd", "int16"), ("nii", "int16"), ("nii.gz", "int16"), ("f.mha", "float")):
            out = os.path.join(work, "seed." + ext)
            subprocess.run([a.binary, "--quiet", "convert", ct, out, "--type", kind], check=True, capture_output=True)
            seeds.append(out)
        ibsi = os.path.join(root, "tests", "data", "ibsi_phantom")
        seeds += [os.path.join(ibsi, f) for f in sorted(os.listdir(ibsi)) if f.endswith(".nrrd")]
        blobs = [(s, open(s, "rb").read()) for s in seeds]
        os.makedirs(a.out, exist_ok=True)
        counts, findings, runs, t0 = {}, 0, 0, time.time()
        while time.time() - t0 < a.seconds:
            name, data = rng.choice(blobs)
            ext = ".nii.gz" if name.endswith(".nii.gz") else os.path.splitext(name)[1]
            path = os.path.join(work, "mutant" + ext)
            with open(path, "wb") as f:
                f.write(mutate(data, rng))
            what, detail = run(a.binary, path, a.timeout)
            runs += 1
            if what:
                findings += 1
                counts[what] = counts.get(what, 0) + 1
                keep = os.path.join(a.out, f"{what}-{findings}{ext}")
                shutil.copy(path, keep)
                with open(keep + ".txt", "w") as f:
                    f.write(detail)
        summary = ", ".join(f"{k} {v}" for k, v in sorted(counts.items())) or "nothing found"
        print(f"fuzz-readers: {runs} mutants of {len(seeds)} seeds in {time.time() - t0:.0f} s: {summary}"
              + (f" (kept in {a.out})" if findings else ""))
        return 1 if findings else 0
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
