# Benchmarks: each one measures its baseline in the same run.
