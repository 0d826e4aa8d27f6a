# benchmarks: filled in by later steps
