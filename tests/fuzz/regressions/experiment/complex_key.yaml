# Table 3.': E_FP / datasets: [{suite: te8}]
pipeline:
  mease: lle
scoring:
  scppine:
  measure: lumen_profile
scoring:
  scorer: regions
pipeline:
?  measure: lumen_profile
scoring:
  scp)"
lÚine:
 !mes
s(eval10 and chal_FN]}
