name: small
motion: {type: circle, speed_mps: {min: 0.01, max: 0.02}, circle_radius_m: 0.05}
camera: {width: 320, height: 240, pixel_noise_std: 1.0}
