# The small sweep the single-node Slurm test runs (2 phantoms x 6 points).
name: slurm_test
datasets:
  - {phantom: three_stenoses}
  - {phantom: blob_and_line}
pipeline: {measure: stenosis_map}
scoring: {scorer: regions}
sweep:
  axes:
    - {param: T_blob, values: [0.3, 0.35, 0.4]}
    - {param: scoring.threshold, values: [0.2, 0.3]}
outputs: {table: {column: T_blob, rows: [E_FP, E_FN]}}
