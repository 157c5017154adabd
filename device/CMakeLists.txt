# device/: filled in by the device work
