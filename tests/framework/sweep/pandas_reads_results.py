"""A sweep's results.csv and table.csv read with pandas.read_csv(path) and no options.

usage: pandas_reads_results.py <stenomap> <experiment.yaml> <scratch dir>
Run by Debian's /usr/bin/python3; python3-pandas comes from scripts/install-deps.sh.
"""
import json
import os
import shutil
import subprocess
import sys

try:
    import pandas
except ImportError:
    sys.exit(f"{sys.executable} cannot import pandas: install python3-pandas (scripts/install-deps.sh)")

stenomap, experiment, out = sys.argv[1:4]
shutil.rmtree(out, ignore_errors=True)
subprocess.run([stenomap, "--quiet", "sweep", experiment, "-o", out], check=True)
results = pandas.read_csv(os.path.join(out, "results.csv"))
rows = [json.loads(line) for line in open(os.path.join(out, "results.jsonl"))]
assert len(results) == len(rows) == 12, (len(results), len(rows))
for column in ("dataset", "point_index", "T_blob", "scoring.threshold", "E_FP", "E_FN"):
    assert column in results.columns, (column, list(results.columns))
for frame_row, row in zip(results.itertuples(index=False), rows):
    assert frame_row.dataset == row["dataset"] and frame_row.E_FP == row["E_FP"] and frame_row.E_FN == row["E_FN"]
table = pandas.read_csv(os.path.join(out, "table.csv"))
assert list(table.columns)[0] == "T_blob" and len(table) == 2, table
with open(os.path.join(out, "results.csv")) as f:
    assert not any(line.startswith("#") for line in f)
provenance = json.load(open(os.path.join(out, "results.provenance.json")))["provenance"]
assert provenance["config"]["name"] == "slurm_test", provenance.keys()
print(f"pandas read {len(results)} rows x {len(results.columns)} columns and table.csv {table.shape}")
