# control: filled in by its module
