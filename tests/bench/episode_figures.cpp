// bench_all's whole-loop figures from the real program: the closed-loop camera frame against the sum of
// its parts' floors, and the real-time factor of paper.yaml ibvs episodes at 320×240 and 640×480. The
// floors are measured again before every episode, so that a load swing on the shared machine hits the
// episodes and their floors alike.
#include <cstring>
#include <map>
#include <string>

#include "tests/bench/bench_sections.h"
#include "tests/bench/bench_timer.h"
#include "tests/bench/episode_runs.h"

namespace vsgrasp::bench {
namespace {

constexpr const char* kParts[] = {"physics_s", "render_s",       "perception_s", "control_s",
                                  "logging_s", "ground_truth_s", "other_s"};

// One episode and the floors measured just before it [ms per camera frame].
struct Sample {
  double frame_ms = 0, steps_per_frame = 0, rtf = 0, run_rtf = 0;
  std::map<std::string, double> parts_ms, floors_ms;
  double floor_sum() const {
    double sum = 0;
    for (const auto& [name, ms] : floors_ms) sum += ms;
    return sum;
  }
};

Sample sample(const EpisodeRun& run, const std::string& size, const std::vector<Figure>& floors) {
  const nlohmann::json& e = run.episode;
  const double frames = e.at("camera_frames").get<double>();
  Sample s;
  s.frame_ms = 1e3 * e.at("wall_s").get<double>() / frames;
  s.steps_per_frame = e.at("physics_steps").get<double>() / frames;
  s.rtf = e.at("real_time_factor").get<double>();
  s.run_rtf = run.run.at("real_time_factor").get<double>();
  for (const char* k : kParts)
    s.parts_ms[std::string(k, std::strlen(k) - 2)] = 1e3 * e.at(k).get<double>() / frames;
  // floors of the parts; prediction + control have none and count at their measured time
  s.floors_ms["physics"] = s.steps_per_frame * 1e-3 * *find_figure(floors, "physics_step").floor;
  s.floors_ms["render"] = *find_figure(floors, "render_" + size).floor;
  s.floors_ms["perception"] = *find_figure(floors, "corner_extraction_" + size).floor;
  s.floors_ms["prediction_control_measured"] = s.parts_ms["control"];
  return s;
}

// one quantity of every sample
template <class F>
std::vector<double> values_of(const std::vector<Sample>& samples, F&& get) {
  std::vector<double> v;
  for (const Sample& s : samples) v.push_back(get(s));
  return v;
}

Figure closed_loop_frame(const std::vector<Sample>& samples, const std::string& size) {
  const FigureLabel label{
      .key = "closed_loop_frame_" + size,
      .name = "closed-loop camera frame " + size,
      .unit = "ms",
      .repetition = "one paper.yaml ibvs episode (seed 1, --first-episode i) and the floors before it",
      .floor_note =
          "time: episode wall time / camera frames (timing.json of `vsgrasp run`: everything an episode "
          "does, "
          "physics, render, perception, prediction + control, logging, ground truth); floor: steps per frame "
          "x the raw Bullet step + the raw-GL render floor + the inRange floor + prediction and control at "
          "their measured time (no floor; timing.json holds them together as control_s), floors measured "
          "again before each episode"};
  Figure f = make_figure(label, values_of(samples, [](const Sample& s) { return s.frame_ms; }),
                         values_of(samples, [](const Sample& s) { return s.floor_sum(); }));
  nlohmann::ordered_json parts, floors;                // medians over the episodes
  for (const auto& part : samples.front().parts_ms) {  // clang 14 cannot capture a structured binding
    const std::string& name = part.first;
    parts[name] = median(values_of(samples, [&](const Sample& s) { return s.parts_ms.at(name); }));
  }
  for (const auto& floor : samples.front().floors_ms) {
    const std::string& name = floor.first;
    floors[name] = median(values_of(samples, [&](const Sample& s) { return s.floors_ms.at(name); }));
  }
  f.extra["parts_ms"] = parts;
  f.extra["floors_ms"] = floors;
  f.extra["physics_steps_per_frame"] =
      median(values_of(samples, [](const Sample& s) { return s.steps_per_frame; }));
  return f;
}

Figure real_time_factor(const std::vector<Sample>& samples, const std::string& size,
                        const std::string& command) {
  const FigureLabel label{.key = "rtf_" + size,
                          .name = "real-time factor, ibvs " + size,
                          .unit = "x",  // a factor, higher is better
                          .repetition = "one paper.yaml ibvs episode, seed 1",
                          .floor_note =
                              "no floor: simulated time / wall time of each episode, one core "
                              "(taskset, LP_NUM_THREADS=1); goal >= 15 at 640x480"};
  Figure f = make_figure(label, values_of(samples, [](const Sample& s) { return s.rtf; }));
  // the whole run's factor (its wall time also holds the episode's plot and outputs)
  f.extra["run_real_time_factor"] = median(values_of(samples, [](const Sample& s) { return s.run_rtf; }));
  f.extra["command"] = command;
  return f;
}

}  // namespace

std::vector<Figure> episode_figures(const BenchSettings& settings,
                                    const std::function<std::vector<Figure>()>& measure_floors) {
  std::vector<Figure> out;
  for (auto [w, h] : {std::pair{320, 240}, std::pair{640, 480}}) {
    const std::string size = std::to_string(w) + "x" + std::to_string(h);
    std::vector<Sample> samples;
    std::string command;
    for (int episode = 0; episode < settings.episodes; ++episode) {
      const std::vector<Figure> floors = measure_floors();
      const EpisodeRun run = run_paper_ibvs(settings.vsgrasp, settings.scratch, w, h, episode, settings.cpu);
      if (episode == 0) command = run.command;
      samples.push_back(sample(run, size, floors));
    }
    out.push_back(closed_loop_frame(samples, size));
    out.push_back(real_time_factor(samples, size, command));
  }
  return out;
}

}  // namespace vsgrasp::bench
