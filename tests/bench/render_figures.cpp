// bench_all's render and perception figures on the real eye-in-hand frame: the renderer against the raw-GL
// floors (the same triangles with the simplest shader; clear + readback), and corner extraction against
// one colour-threshold pass, at 320×240 and 640×480.
#include <memory>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "perception/corner_detector.h"
#include "sim/render/renderer.h"
#include "tests/bench/bench_sections.h"
#include "tests/bench/bench_timer.h"
#include "tests/bench/colour_threshold.h"
#include "tests/bench/eye_in_hand_view.h"
#include "tests/bench/raw_gl_floor.h"
#include "tests/bench/scene_triangles.h"

namespace vsgrasp::bench {
namespace {

std::string size_name(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

// Renderer vs both floors at one size (interleaved repetitions of s.frames frames each).
std::vector<Figure> render_at(render::Renderer& renderer, RawGlFloor& floor, const EyeInHandView& view,
                              const BenchSettings& s) {
  const int w = view.camera.intrinsics.width, h = view.camera.intrinsics.height;
  const SubmittedTriangles submitted = submitted_triangles(renderer, view.scene, view.camera);
  floor.resize(w, h);
  const std::vector<std::size_t> order = front_to_back(view.scene, view.camera, submitted.primitives);
  floor.set_triangles(scene_triangles(view.scene, order, render::RendererOptions{}.cylinder_segments),
                      renderer_clip_T_world(view.camera));
  render::RenderResult image;
  const auto render_ms = [&](int frames) {
    return 1e-3 * us_per_call(frames, [&](int) {
             renderer.render_into(view.scene, view.camera, render::RenderOutputs::kRgb, image);
           });
  };
  using Mode = RawGlFloor::Mode;
  render_ms(5);  // warm-up: shader variants, framebuffer allocation
  floor.ms_per_frame(Mode::kClearRead, 5);
  floor.ms_per_frame(Mode::kSceneTriangles, 5);
  std::vector<double> ours, clear, triangles;
  for (int r = 0; r < s.repetitions; ++r) {
    ours.push_back(render_ms(s.frames));
    triangles.push_back(floor.ms_per_frame(Mode::kSceneTriangles, s.frames));
    clear.push_back(floor.ms_per_frame(Mode::kClearRead, s.frames));
  }
  const std::string size = size_name(w, h), frames = std::to_string(s.frames) + " frames";
  Figure scene = make_figure(
      {.key = "render_" + size,
       .name = "eye-in-hand render " + size,
       .unit = "ms",
       .repetition = frames,
       .floor_note =
           "floor: raw GL on the renderer's EGL path (render::EglContext, an FBO of the image size, "
           "RGBA8 + depth 32F) drawing the same triangles (the primitives the renderer submits, from "
           "its unit meshes, front to back) in one draw call, position-only shader and one constant "
           "colour, depth test and back-face culling, glReadPixels RGBA (raw_gl_floor.h)"},
      ours, triangles);
  scene.extra["triangles_renderer"] = submitted.total;
  scene.extra["triangles_floor"] = floor.triangles();
  scene.extra["primitives_drawn"] = submitted.primitives.size();
  scene.extra["primitives_in_scene"] = view.scene.primitives.size();
  Figure bare = make_figure({.key = "render_clear_readback_" + size,
                             .name = "eye-in-hand render vs clear+read " + size,
                             .unit = "ms",
                             .repetition = frames,
                             .floor_note = "floor: clear + glReadPixels RGBA of the same FBO, nothing drawn"},
                            ours, clear);
  return {scene, bare};
}

// Corner detection vs one inRange pass over the face's region of the frame the renderer just drew.
Figure corners_at(render::Renderer& renderer, const EyeInHandView& view, const BenchSettings& s) {
  const render::RenderResult image = renderer.render(view.scene, view.camera, render::RenderOutputs::kRgb);
  const perception::RgbImageView rgb{image.rgb.data(), image.width, image.height, 0};
  perception::CornerDetectorOptions options;
  options.face_rgb = view.face_rgb;  // as runs::CameraRig configures it
  perception::CornerDetector detector(options);
  perception::CornerDetection detection = detector.detect(rgb);
  const cv::Rect face = cv::boundingRect(detector.last_mask());  // the face's pixels, full resolution
  const cv::Rect frame(0, 0, image.width, image.height);
  if (face.empty()) throw std::runtime_error("bench_all: no face pixel in the eye-in-hand frame");
  cv::Mat mask;
  const int calls = std::max(1, s.frames * 2);
  std::vector<double> ours, floor, whole;
  for (int r = 0; r < s.repetitions; ++r) {
    ours.push_back(1e-3 * us_per_call(calls, [&](int) { detection = detector.detect(rgb); }));
    floor.push_back(1e-3 *
                    us_per_call(calls, [&](int) { colour_threshold(rgb, face, view.face_rgb, mask); }));
    whole.push_back(1e-3 *
                    us_per_call(calls, [&](int) { colour_threshold(rgb, frame, view.face_rgb, mask); }));
  }
  const std::string size = size_name(image.width, image.height);
  Figure f = make_figure(
      {.key = "corner_extraction_" + size,
       .name = "corner extraction " + size,
       .unit = "ms",
       .repetition = std::to_string(calls) + " detections of one frame",
       .floor_note =
           "floor: one cv::inRange pass (a box about the face colour) over the face's bounding box at "
           "full resolution, the least a sub-pixel edge fit must classify (colour_threshold.h); the "
           "same pass over the whole frame is given as inrange_whole_frame_ms"},
      ours, floor);
  f.extra["status"] = std::string(perception::to_string(detection.status));
  f.extra["face_region_px"] = {face.width, face.height};
  f.extra["inrange_whole_frame_ms"] = median(whole);
  return f;
}

}  // namespace

std::vector<Figure> render_figures(const BenchSettings& settings, nlohmann::ordered_json& machine) {
  render::RendererOptions options;  // the defaults the episodes use; its device line goes to the report
  options.log = [](const std::string&) {};
  std::unique_ptr<render::Renderer> renderer = render::Renderer::create(options);
  RawGlFloor floor;
  const render::EglInfo& info = renderer->info();
  machine["egl_display"] = info.display;
  machine["egl_vendor"] = info.egl_vendor;
  machine["gl_vendor"] = info.gl_vendor;
  machine["gl_renderer"] = info.gl_renderer;
  machine["gl_version"] = info.gl_version;
  machine["floor_gl_renderer"] = floor.info().gl_renderer;
  std::vector<Figure> out;
  for (auto [w, h] : {std::pair{320, 240}, std::pair{640, 480}}) {
    const EyeInHandView view = eye_in_hand_view(w, h);
    for (Figure& f : render_at(*renderer, floor, view, settings)) out.push_back(std::move(f));
    out.push_back(corners_at(*renderer, view, settings));
  }
  return out;
}

}  // namespace vsgrasp::bench
