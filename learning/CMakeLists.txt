# learning: filled in by its module
