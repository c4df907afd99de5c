# render: EGL offscreen renderer. Filled in by its module.
