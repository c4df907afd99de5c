# perception: filled in by its module
