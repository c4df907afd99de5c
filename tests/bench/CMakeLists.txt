# Benchmarks: separate programs that print their measurements; run them by hand (see README).
