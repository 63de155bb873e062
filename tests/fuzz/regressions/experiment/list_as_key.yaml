datasets: [three_stenoses]
pipeline: {measure: stenosis_map}
? [a, b]
: 1
