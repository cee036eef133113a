# benchmarks come later
