# runs: filled in by its module
