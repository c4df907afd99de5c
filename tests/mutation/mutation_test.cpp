// Mutation fuzzing of the shipped inputs through their loaders (not whole episodes): seeded mutants of
// assets/rvm2/rvm2.urdf, assets/scenarios/*.yaml and assets/critic/firl_critic.fll — a number replaced by
// nan / inf / 1e308 / -1 / 0 / garbage, or (scenarios) a line duplicated. Each loader must either refuse
// the mutant with its own error type, or return a model that keeps every element of the original (nothing
// dropped) with only finite numbers. Any other exception, a crash or a hang fails the test.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

#include "learning/fuzzy_critic.h"
#include "runs/scenario/scenario.h"
#include "sim/urdf_model.h"
#include "tests/support/cli_runner.h"

namespace vsgrasp::tests {
namespace {
namespace fs = std::filesystem;

const std::vector<std::string> kBadNumbers = {"nan",    "inf",     "-inf",   "1e308", "-1e308",
                                              "-1",     "0",       "abc",    "1e",    "",
                                              "3.4e39", "-0.0001", "1e-300", "0x1p3", "+-1"};

/// `text` with one number (chosen by rng) replaced by one of kBadNumbers; `what` says which.
std::string mutate_number(const std::string& text, std::mt19937_64& rng, std::string& what) {
  static const std::regex number(R"(-?\d+\.?\d*(?:[eE][-+]?\d+)?)");
  std::vector<std::pair<std::size_t, std::size_t>> spans;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), number); it != std::sregex_iterator(); ++it)
    spans.push_back({static_cast<std::size_t>(it->position()), static_cast<std::size_t>(it->length())});
  const auto [at, len] = spans[rng() % spans.size()];
  const std::string& bad = kBadNumbers[rng() % kBadNumbers.size()];
  what = "number ";
  what += text.substr(at, len);
  what += " at offset ";
  what += std::to_string(at);
  what += " -> ";
  what += bad.empty() ? std::string("(empty)") : bad;
  return text.substr(0, at) + bad + text.substr(at + len);
}

bool finite(const Eigen::Isometry3d& t) { return t.matrix().allFinite(); }

TEST(Mutation, UrdfMutantsAreRefusedOrKeepEveryElementWithFiniteValues) {
  const std::string original = read_file(sim::default_urdf_path());
  const sim::RobotModel base = sim::parse_urdf_string(original, "rvm2");
  std::mt19937_64 rng(20261215);
  int refused = 0, accepted = 0;
  for (int m = 0; m < 250; ++m) {
    std::string what;
    const std::string mutant = mutate_number(original, rng, what);
    try {
      const sim::RobotModel got = sim::parse_urdf_string(mutant, "mutant");
      ++accepted;
      ASSERT_EQ(got.links.size(), base.links.size()) << what;
      for (std::size_t i = 0; i < got.links.size(); ++i) {
        const auto& a = got.links[i];
        const auto& b = base.links[i];
        EXPECT_EQ(a.collisions.size(), b.collisions.size())
            << "link " << a.name << " lost a collision: " << what;
        EXPECT_EQ(a.visuals.size(), b.visuals.size()) << "link " << a.name << " lost a visual: " << what;
        EXPECT_EQ(a.inertial.has_value(), b.inertial.has_value()) << a.name << ": " << what;
        EXPECT_TRUE(finite(a.joint.parent_T_joint)) << what;
        for (const auto& c : a.collisions)
          EXPECT_TRUE(c.geometry.size_m.allFinite() && finite(c.link_T_shape)) << what;
        if (a.inertial) {
          EXPECT_TRUE(std::isfinite(a.inertial->mass_kg) && a.inertial->inertia_kgm2.allFinite()) << what;
        }
        for (double v : {a.joint.lower, a.joint.upper, a.joint.velocity, a.joint.effort, a.joint.damping,
                         a.joint.friction})
          EXPECT_TRUE(std::isfinite(v)) << a.name << ": " << what;
      }
    } catch (const sim::UrdfError&) {
      ++refused;
    }
  }
  EXPECT_GT(refused, 0);
  std::cerr << "URDF mutants: " << refused << " refused, " << accepted
            << " accepted (all elements kept, finite)\n";
}

/// Every number of a scenario, for the finiteness check.
std::vector<double> numbers_of(const runs::Scenario& s) {
  std::vector<double> v = s.cube.size_m;
  const auto add_iv = [&](const runs::Interval& i) {
    v.push_back(i.min);
    v.push_back(i.max);
  };
  v.insert(v.end(), {s.episode_timeout_s,
                     s.cube.mass_kg,
                     s.cube.friction,
                     s.motion.accel_mps2,
                     s.motion.circle_radius_m,
                     s.workspace.reach_azimuth_deg,
                     s.workspace.path_check_s,
                     s.camera.fov_y_deg,
                     s.camera.rate_hz,
                     s.camera.pixel_noise_std,
                     s.camera.exposure_s,
                     s.camera.gain_e_per_dn,
                     s.camera.read_noise_e,
                     s.scene.ambient,
                     s.scene.diffuse,
                     s.scene.specular,
                     s.scene.shininess,
                     s.grasp.approach_height_m,
                     s.grasp.descend_speed_mps,
                     s.grasp.lift_m,
                     s.grasp.hold_s,
                     s.grasp.close_force_n,
                     s.grasp.close_time_s,
                     s.judge.min_finger_force_n,
                     s.judge.opposing_dot,
                     s.judge.lift_tolerance_m,
                     s.judge.max_slip_m,
                     s.controller.gain_per_s,
                     s.controller.speed_fraction,
                     s.controller.align_err_px,
                     s.controller.coarse_to_track_px,
                     s.controller.visual_min_height_m,
                     s.controller.target_lost_s,
                     s.controller.lead_s,
                     s.controller.kalman_process_std_pxps2,
                     s.controller.kalman_measurement_std_px,
                     s.controller.firl.learning_rate,
                     s.controller.firl.input_scale_px});
  for (const auto* i :
       {&s.cube.yaw_deg, &s.motion.speed_mps, &s.motion.direction_deg, &s.workspace.start_radius_m,
        &s.workspace.start_azimuth_deg, &s.workspace.reach_radius_m, &s.scene.light_elevation_deg,
        &s.scene.light_azimuth_deg, &s.scene.light_intensity})
    add_iv(*i);
  for (const auto* list : {&s.camera.distortion, &s.scene.cube_rgb, &s.scene.cube_top_rgb, &s.scene.tray_rgb,
                           &s.scene.table_rgb})
    v.insert(v.end(), list->begin(), list->end());
  return v;
}

TEST(Mutation, ScenarioMutantsAreRefusedOrFiniteAndDuplicateKeysRefused) {
  const fs::path dir = fs::temp_directory_path() / "vsgrasp_mutation_scenarios";
  fs::create_directories(dir);
  std::mt19937_64 rng(77);
  int refused = 0, accepted = 0, duplicates = 0;
  for (const char* name : {"paper.yaml", "fast.yaml", "accel.yaml", "circle.yaml", "realistic.yaml"}) {
    const std::string original = read_file(fs::path(VSGRASP_ASSETS_DIR) / "scenarios" / name);
    for (int m = 0; m < 50; ++m) {
      std::string what, mutant;
      bool duplicated_key = false;
      if (m % 5 == 4) {  // duplicate one line
        std::vector<std::string> lines;
        std::stringstream ss(original);
        for (std::string l; std::getline(ss, l);) lines.push_back(l);
        const std::size_t k = rng() % lines.size();
        duplicated_key = std::regex_search(lines[k], std::regex(R"(^\s*[A-Za-z_]+:)"));
        what = "line " + std::to_string(k + 1) + " duplicated";
        for (std::size_t i = 0; i < lines.size(); ++i) {
          mutant += lines[i] + "\n";
          if (i == k) mutant += lines[i] + "\n";
        }
      } else {
        mutant = mutate_number(original, rng, what);
      }
      const fs::path file = dir / (std::string("m_") + name);
      write_file(file, mutant);
      try {
        const runs::Scenario s = runs::load_scenario(file.string());
        ++accepted;
        EXPECT_FALSE(duplicated_key) << name << ": a duplicated key was accepted (" << what << ")";
        for (double v : numbers_of(s)) EXPECT_TRUE(std::isfinite(v)) << name << ": " << what;
      } catch (const runs::ScenarioError&) {
        ++refused;
        duplicates += duplicated_key;
      }
    }
  }
  fs::remove_all(dir);
  EXPECT_GT(duplicates, 0);
  std::cerr << "scenario mutants: " << refused << " refused (" << duplicates << " duplicate keys), "
            << accepted << " accepted\n";
}

TEST(Mutation, RuleBaseMutantsAreRefusedOrEvaluateFinite) {
  const std::string original = read_file(fs::path(VSGRASP_ASSETS_DIR) / "critic" / "firl_critic.fll");
  std::mt19937_64 rng(5);
  int refused = 0, accepted = 0;
  for (int m = 0; m < 200; ++m) {
    std::string what;
    const std::string mutant = mutate_number(original, rng, what);
    try {
      learning::FuzzyCritic critic = learning::FuzzyCritic::from_string(mutant, "mutant.fll");
      ++accepted;
      for (double e = 0; e <= 48; e += 6)
        for (double de = -4; de <= 4; de += 1) EXPECT_TRUE(std::isfinite(critic.evaluate(e, de))) << what;
    } catch (const learning::FllError&) {
      ++refused;
    }
  }
  EXPECT_GT(refused, 0);
  std::cerr << "rule-base mutants: " << refused << " refused, " << accepted
            << " accepted (finite everywhere)\n";
}

}  // namespace
}  // namespace vsgrasp::tests
