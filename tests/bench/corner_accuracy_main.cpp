// corner_accuracy: the table of corner accuracy against the ground-truth projection. Rows: look
// (flat + top colour; lit + shadows with top colour; a one-colour cube, lit with and without shadows, with
// the shading and the model detectors; the light drawn as SceneSpec's defaults) × read noise σ ∈ {0, 2, 5,
// 10} grey levels × blur {off, on}; or, with --scenario, that scenario's look and sensor with and without
// blur. Prints a Markdown table and writes it as JSON (--json).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "common/atomic_file.h"
#include "common/user_input_error.h"
#include "sim/render/egl_context.h"
#include "tests/bench/corner_accuracy.h"

namespace {

using vsgrasp::bench::AccuracyCase;
using vsgrasp::runs::Scenario;

// one_colour_method: empty = the green top and the top-colour detector; else a one-colour cube and this
// perception.method
Scenario look(const std::string& lighting, const std::string& one_colour_method, bool shadows = true) {
  Scenario s;
  s.scene = vsgrasp::runs::published_look();  // the green top and the top-colour detector
  s.perception.method = "top_colour";
  s.scene.lighting = lighting;
  s.scene.shadows = shadows;
  if (!one_colour_method.empty()) {
    s.scene.cube_top_rgb.clear();
    s.perception.method = one_colour_method;
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"corner accuracy against the ground-truth projection"};
  int poses = 200;
  std::uint64_t seed = 9;
  double blur_px = 2.0;
  std::string scenario_file, json_file;
  app.add_option("--poses", poses, "views per row (default 200)")->check(CLI::Range(1, 100000));
  app.add_option("--seed", seed, "seed of the poses, lights and noise (default 9)");
  app.add_option("--blur-px", blur_px, "mean blur length of the 'blur on' rows [px] (default 2)")
      ->check(CLI::Range(0.1, 50.0));
  app.add_option("--scenario", scenario_file, "measure this scenario's look and sensor instead of the grid")
      ->check(CLI::ExistingFile);
  app.add_option("--json", json_file, "also write the table here");
  std::string dump_dir;
  app.add_option("--dump", dump_dir, "write the first 20 views of each row as PNGs under this folder");
  std::string only;
  app.add_option("--only", only, "measure only the grid rows whose look contains this text (e.g. model)");
  CLI11_PARSE(app, argc, argv);
  try {
    std::vector<AccuracyCase> cases;
    if (!scenario_file.empty()) {
      const Scenario s = vsgrasp::runs::load_scenario(scenario_file);
      cases.push_back({s.name + " | its sensor | off", s, 0.0, poses, seed, ""});
      cases.push_back({s.name + " | its sensor | on", s, blur_px, poses, seed, ""});
    } else {
      const std::vector<std::pair<std::string, Scenario>> looks = {
          {"flat, top colour", look("flat", "")},
          {"lit + shadows, top colour", look("lit", "")},
          {"lit + shadows, shading, one-colour cube", look("lit", "shading")},
          {"lit, no shadows, shading, one-colour cube", look("lit", "shading", false)},
          {"lit + shadows, model, one-colour cube", look("lit", "model")},
          {"lit, no shadows, model, one-colour cube", look("lit", "model", false)}};
      for (const auto& [name, base] : looks)
        if (only.empty() || name.find(only) != std::string::npos)
          for (double sigma : {0.0, 2.0, 5.0, 10.0})
            for (bool blur : {false, true}) {
              Scenario s = base;
              s.camera.read_noise_e = sigma * s.camera.gain_e_per_dn;
              char label[160];
              std::snprintf(label, sizeof(label), "%s | %g | %s", name.c_str(), sigma, blur ? "on" : "off");
              cases.push_back({label, s, blur ? blur_px : 0.0, poses, seed, ""});
            }
    }
    for (std::size_t i = 0; i < cases.size() && !dump_dir.empty(); ++i)
      cases[i].dump_dir = dump_dir + "/row_" + std::to_string(i);
    auto renderer = vsgrasp::render::Renderer::create();
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    std::printf(
        "| look | σ_read [grey] | blur | views | unoccluded | found | RMS [px] | max [px] | refused | "
        "accepted occluded | ms/frame |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const AccuracyCase& c : cases) {
      const auto r = vsgrasp::bench::measure_corner_accuracy(*renderer, c);
      std::printf("| %s | %d | %d | %d (%.1f %%) | %.3f | %.3f | %.1f %% | %d | %.2f |\n", c.label.c_str(),
                  r.poses, r.unoccluded, r.found, 100.0 * r.found_share(), r.rms_px, r.max_px,
                  100.0 * (1.0 - r.found_share()), r.found_occluded, r.ms_per_frame);
      std::fflush(stdout);
      rows.push_back({{"case", c.label},
                      {"views", r.poses},
                      {"unoccluded", r.unoccluded},
                      {"found", r.found},
                      {"found_share", r.found_share()},
                      {"rms_px", r.rms_px},
                      {"max_px", r.max_px},
                      {"accepted_occluded", r.found_occluded},
                      {"accepted_occluded_max_px", r.occluded_max_px},
                      {"ms_per_frame", r.ms_per_frame},
                      {"image_changed", r.image_changed}});
    }
    if (!json_file.empty()) vsgrasp::write_file_atomically(json_file, rows.dump(2) + "\n");
  } catch (const vsgrasp::UserInputError& e) {
    std::cerr << "corner_accuracy: " << e.message() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "corner_accuracy: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
