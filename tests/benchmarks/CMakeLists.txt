# benchmarks: see tests/benchmarks/README.md
