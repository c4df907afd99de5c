// bench_all's "look" figures (the cost of the realistic look): at 640×480 on the real eye-in-hand frame, the
// lit renderer without and with shadows against the flat renderer, realistic.yaml's sensor model (no floor:
// the goal is absolute, ≤ 0.5 ms), and the colour-free corner detectors (shading, model) against the
// top-colour one.
#include <string>

#include "perception/corner_detector.h"
#include "runs/episode/camera_rig.h"
#include "runs/scenario/scenario.h"
#include "sim/render/renderer.h"
#include "sim/sensor/camera_sensor.h"
#include "tests/bench/bench_sections.h"
#include "tests/bench/bench_timer.h"
#include "tests/bench/eye_in_hand_view.h"

namespace vsgrasp::bench {
namespace {

// A lit look as realistic.yaml draws it (light from 65° elevation), with or without shadows.
render::Lighting lit(bool shadows) {
  runs::SceneSpec scene;
  scene.lighting = "lit";
  scene.shadows = shadows;
  runs::EpisodeLight light;
  light.elevation_rad = 65.0 * 3.14159265358979 / 180.0;
  light.azimuth_rad = 0.7;
  return runs::scene_lighting(scene, light);
}

}  // namespace

std::vector<Figure> look_figures(const BenchSettings& s) {
  const EyeInHandView view = eye_in_hand_view(640, 480);
  render::RendererOptions quiet;
  quiet.log = [](const std::string&) {};
  auto renderer = render::Renderer::create(quiet);
  render::RenderResult image;
  render::Scene flat = view.scene, lit_plain = view.scene, lit_shadowed = view.scene;
  lit_plain.lighting = lit(false);
  lit_shadowed.lighting = lit(true);
  const auto render_ms = [&](const render::Scene& scene) {
    return 1e-3 * us_per_call(s.frames, [&](int) {
             renderer->render_into(scene, view.camera, render::RenderOutputs::kRgb, image);
           });
  };
  for (const render::Scene* scene : {&flat, &lit_plain, &lit_shadowed}) render_ms(*scene);  // warm-up

  // the sensor model of realistic.yaml on a lit frame, with a 2 px blur
  runs::CameraSpec camera;
  camera.exposure_s = 0.01;
  camera.shot_noise = true;
  camera.gain_e_per_dn = 8;
  camera.read_noise_e = 16;
  sensor::CameraSensor sensor(view.camera.intrinsics, runs::sensor_spec(camera), 1);
  renderer->render_into(lit_shadowed, view.camera, render::RenderOutputs::kRgb, image);
  const std::vector<std::uint8_t> lit_frame = image.rgb;
  std::vector<std::uint8_t> work = lit_frame;
  const auto sensor_ms = [&](bool blur) {
    return 1e-3 * us_per_call(s.frames, [&](int) {
             work = lit_frame;
             sensor.apply(work, blur ? Eigen::Vector2d(1.6, 1.2) : Eigen::Vector2d::Zero());
           });
  };
  const auto copy_ms = [&] { return 1e-3 * us_per_call(s.frames, [&](int) { work = lit_frame; }); };

  // detectors on their own looks: top colour on the flat frame, shading on the noisy lit one-colour frame
  runs::Scenario one_colour;
  one_colour.scene.lighting = "lit";
  one_colour.scene.cube_top_rgb.clear();
  one_colour.perception.method = "shading";
  render::Scene lit_one_colour = lit_shadowed;
  for (auto& p : lit_one_colour.primitives)
    if (p.name == "cube") p.top_rgb = p.rgb;
  renderer->render_into(lit_one_colour, view.camera, render::RenderOutputs::kRgb, image);
  std::vector<std::uint8_t> shaded_frame = image.rgb;
  sensor.apply(shaded_frame, Eigen::Vector2d(1.6, 1.2));
  renderer->render_into(flat, view.camera, render::RenderOutputs::kRgb, image);
  const std::vector<std::uint8_t> flat_frame = image.rgb;
  perception::CornerDetectorOptions colour_options;
  colour_options.face_rgb = view.face_rgb;
  perception::CornerDetector colour(colour_options), shading(runs::detector_options(one_colour));
  const auto detect_ms = [&](perception::CornerDetector& d, const std::vector<std::uint8_t>& f) {
    return 1e-3 * us_per_call(s.frames, [&](int) { d.detect({f.data(), 640, 480, 0}); });
  };
  const bool shading_found = shading.detect({shaded_frame.data(), 640, 480, 0}).complete;
  runs::Scenario fitted = one_colour;
  fitted.perception.method = "model";
  perception::CornerDetectorOptions model_options = runs::detector_options(fitted);
  model_options.model.intrinsics = view.camera.intrinsics;
  perception::CornerDetector model(model_options);
  const Eigen::Vector3d up = view.camera.world_T_optical.linear().transpose().col(2);
  const auto model_ms = [&] {
    return 1e-3 * us_per_call(s.frames, [&](int) { model.detect({shaded_frame.data(), 640, 480, 0}, up); });
  };
  const bool model_found = model.detect({shaded_frame.data(), 640, 480, 0}, up).complete;

  std::vector<double> flat_ms, lit_ms, shadow_ms, sensor_noise_ms, sensor_blur_ms, copies, colour_ms,
      shaded_ms, fitted_ms;
  for (int r = 0; r < s.repetitions; ++r) {
    flat_ms.push_back(render_ms(flat));
    lit_ms.push_back(render_ms(lit_plain));
    shadow_ms.push_back(render_ms(lit_shadowed));
    copies.push_back(copy_ms());
    sensor_noise_ms.push_back(sensor_ms(false) - copies.back());
    sensor_blur_ms.push_back(sensor_ms(true) - copies.back());
    colour_ms.push_back(detect_ms(colour, flat_frame));
    shaded_ms.push_back(detect_ms(shading, shaded_frame));
    fitted_ms.push_back(model_ms());
  }
  const std::string frames = std::to_string(s.frames) + " frames";
  const std::string flat_floor = "floor: the flat renderer (scene.lighting flat) on the same frame";
  std::vector<Figure> out;
  out.push_back(
      make_figure({"render_lit_640x480", "eye-in-hand render, lit, no shadows", "ms", frames, flat_floor},
                  lit_ms, flat_ms));
  out.push_back(make_figure(
      {"render_lit_shadows_640x480", "eye-in-hand render, lit + shadows", "ms", frames, flat_floor},
      shadow_ms, flat_ms));
  out.push_back(make_figure({"sensor_noise_640x480", "sensor: shot + read noise, quantisation", "ms", frames,
                             "no floor: goal <= 0.5 ms; realistic.yaml's noise, a frame copy subtracted"},
                            sensor_noise_ms));
  out.push_back(make_figure({"sensor_blur_noise_640x480", "sensor: 2 px blur + noise + quantisation", "ms",
                             frames, "no floor: goal <= 0.5 ms; realistic.yaml's sensor model"},
                            sensor_blur_ms));
  Figure det = make_figure({"corner_extraction_shading_640x480", "corner extraction, shading (lit, noisy)",
                            "ms", frames, "floor: the top-colour detector on the flat frame"},
                           shaded_ms, colour_ms);
  det.extra["found"] = shading_found;
  out.push_back(std::move(det));
  Figure fit = make_figure({"corner_extraction_model_640x480", "corner extraction, model (lit, noisy)", "ms",
                            frames, "floor: the top-colour detector on the flat frame"},
                           fitted_ms, colour_ms);
  fit.extra["found"] = model_found;
  out.push_back(std::move(fit));
  return out;
}

}  // namespace vsgrasp::bench
