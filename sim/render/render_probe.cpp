// render_probe: creates a renderer, draws one box, prints the EGL/GL device report; exits 1 with the
// EglError message when EGL cannot start. Used by the no-EGL test and to diagnose a machine.
#include <cstdio>
#include <exception>

#include "sim/render/renderer.h"

int main() {
  using namespace vsgrasp::render;
  try {
    RendererOptions options;
    options.log = [](const std::string& line) { std::printf("%s\n", line.c_str()); };
    auto renderer = Renderer::create(options);
    Scene scene;
    Primitive box;
    box.size_m = Eigen::Vector3d(0.1, 0.1, 0.1);
    box.world_T_shape.translation() = Eigen::Vector3d(0, 0, 0.5);
    scene.primitives.push_back(box);
    Camera camera;
    camera.intrinsics = Intrinsics::from_vertical_fov(64, 48, 0.8);
    const RenderResult r = renderer->render(scene, camera);
    std::printf("render_probe: ok, rendered %dx%d, centre depth %.4f m\n", r.width, r.height,
                r.depth_m[24 * 64 + 32]);
    return 0;
  } catch (const EglError& e) {
    std::fprintf(stderr, "render_probe: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_probe: unexpected error: %s\n", e.what());
    return 2;
  }
}
