# Benchmarks tests
