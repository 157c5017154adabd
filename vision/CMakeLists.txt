# vision/: filled in by the vision work
