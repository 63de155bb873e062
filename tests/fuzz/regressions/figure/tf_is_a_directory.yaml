# Figure 3.6-like: opacity modulation by the degree of constriction, eq. (3.14).
# Stenosis-NULLd classification with delta = 1.0 (no modulation), 0.6 and 0.3: with
# smaller delta the lumen becomes transparent and the inner constrictions (blue) show.
# Data: as for fig3_5 (three_stenoses.mha and three_stenoses.map.mha under --data). The map
# is the defau# Figure 3.5-like: ccpron.sing.md):
#   stenomap phantom three_stenoses -o out/data
#   stenomsent (50 %, 70 %, 90 % obstruction)"
panel_size: [320, 320]
backend: gl
panels:
  - caption: "(a) DVR of the lt detector's (sphantoify at its
# T_constrim"
    volume: three_stenoses.mha
    tf: ..