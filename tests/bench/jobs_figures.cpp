// bench_all's --jobs figure: the throughput of one paper.yaml ibvs run of many episodes (`vsgrasp run
// --quiet`) in three set-ups: (A) one job pinned to one core with one llvmpipe thread, (B) one job on every
// core with llvmpipe's default thread count, (C) two jobs on every core (vsgrasp gives each worker
// LP_NUM_THREADS = max(1, cores / 2)). The set-ups run interleaved, A B C A B C ..., so that a load swing
// on the shared machine hits all three alike; each set-up's figure is the median of its runs, and C/A and
// C/B are set against the goal of 1.7 (a parallel efficiency of 85 % on two cores). Every run must write
// the same results.jsonl and summary.json.
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "tests/bench/bench_sections.h"
#include "tests/bench/bench_timer.h"
#include "tests/bench/episode_runs.h"
#include "tests/bench/machine_info.h"

namespace vsgrasp::bench {
namespace {

namespace fs = std::filesystem;

constexpr double kGoal = 1.7;
constexpr const char* kCompared[] = {"results.jsonl", "summary.json"};

// One way to run the same `vsgrasp run` command.
struct Setup {
  std::string key;             // bench.json key
  std::string prefix;          // affinity and environment before the vsgrasp command
  std::string cpus;            // the CPUs it may run on (taskset list)
  std::string lp_num_threads;  // the child's LP_NUM_THREADS, in words
  int jobs = 1;
};

// One run of a set-up.
struct Sample {
  double wall_s = 0;         // measured here, around the subprocess
  double timing_wall_s = 0;  // timing.json wall_s
  double rtf = 0;            // timing.json real_time_factor
  double sim_s = 0;          // timing.json episodes_total.sim_time_s
};

// A, B, C. bench_all itself runs pinned with LP_NUM_THREADS=1, so B and C widen the affinity again and
// remove the variable from the child's environment.
std::vector<Setup> setups(const BenchSettings& settings) {
  const std::string one = std::to_string(settings.cpu);
  const std::string all = settings.all_cpus;
  return {
      {"pinned_one_job", "taskset -c " + one + " env LP_NUM_THREADS=1 ", one, "1", 1},
      {"unpinned_one_job", "taskset -c " + all + " env -u LP_NUM_THREADS ", all,
       "unset (llvmpipe's default: one thread per core)", 1},
      {"two_jobs", "taskset -c " + all + " env -u LP_NUM_THREADS ", all,
       "unset (vsgrasp sets max(1, cores / 2) per worker)", 2},
  };
}

std::string command(const Setup& setup, const BenchSettings& settings, const fs::path& out) {
  const fs::path scenario = fs::path(VSGRASP_ASSETS_DIR) / "scenarios" / "paper.yaml";
  return setup.prefix + shell_quoted(settings.vsgrasp) + " run --controller ibvs --scenario " +
         shell_quoted(scenario) + " --episodes " + std::to_string(settings.jobs_episodes) +
         " --seed 1 --quiet --jobs " + std::to_string(setup.jobs) + " --out " + shell_quoted(out);
}

Sample run_once(const std::string& cmd, const fs::path& out) {
  const double t0 = now_us();
  run_or_throw(cmd, out.string() + ".log");
  Sample s;
  s.wall_s = (now_us() - t0) * 1e-6;
  const nlohmann::json timing = read_json(out / "timing.json");
  s.timing_wall_s = timing.at("wall_s").get<double>();
  s.rtf = timing.at("real_time_factor").get<double>();
  s.sim_s = timing.at("episodes_total").at("sim_time_s").get<double>();
  return s;
}

// The compared files of one run's output folder, in kCompared's order.
std::vector<std::string> outputs(const fs::path& out) {
  std::vector<std::string> texts;
  for (const char* name : kCompared) texts.push_back(read_text(out / name));
  return texts;
}

// one quantity of every sample
template <class F>
std::vector<double> values_of(const std::vector<Sample>& samples, F&& get) {
  std::vector<double> v;
  for (const Sample& s : samples) v.push_back(get(s));
  return v;
}

nlohmann::ordered_json setup_json(const Setup& setup, const std::string& cmd, const std::vector<Sample>& runs,
                                  int episodes) {
  nlohmann::ordered_json j;
  j["command"] = cmd;
  j["jobs"] = setup.jobs;
  j["cpus"] = setup.cpus;
  j["LP_NUM_THREADS"] = setup.lp_num_threads;
  j["episodes_per_s"] = median(values_of(runs, [&](const Sample& s) { return episodes / s.wall_s; }));
  j["wall_s"] = median(values_of(runs, [](const Sample& s) { return s.wall_s; }));
  j["timing_wall_s"] = median(values_of(runs, [](const Sample& s) { return s.timing_wall_s; }));
  j["timing_episodes_per_s"] =
      median(values_of(runs, [&](const Sample& s) { return episodes / s.timing_wall_s; }));
  j["real_time_factor"] = median(values_of(runs, [](const Sample& s) { return s.rtf; }));
  j["real_time_factor_measured_wall"] =
      median(values_of(runs, [](const Sample& s) { return s.sim_s / s.wall_s; }));
  j["wall_s_runs"] = values_of(runs, [](const Sample& s) { return s.wall_s; });
  return j;
}

// two_jobs' median over another set-up's, for one throughput key
double ratio(const nlohmann::ordered_json& j, const char* other, const char* key) {
  return j["two_jobs"][key].get<double>() / j[other][key].get<double>();
}

// C's throughput over A's and B's within each round
std::vector<double> per_round(const std::vector<std::vector<Sample>>& runs, std::size_t other) {
  std::vector<double> r;
  for (std::size_t i = 0; i < runs[2].size(); ++i) r.push_back(runs[other][i].wall_s / runs[2][i].wall_s);
  return r;
}

}  // namespace

nlohmann::ordered_json jobs_figure(const BenchSettings& settings) {
  const std::vector<Setup> all = setups(settings);
  std::vector<std::vector<Sample>> runs(all.size());
  std::vector<std::string> commands(all.size()), reference;
  bool identical = true;
  nlohmann::json gl;
  nlohmann::ordered_json j;
  j["load_average_start"] = load_average();
  // the rounds: A B C, A B C, ...; each run's outputs against the first run's, then removed
  for (int round = 0; round < settings.jobs_repetitions; ++round) {
    for (std::size_t k = 0; k < all.size(); ++k) {
      const fs::path out = settings.scratch / ("jobs_" + all[k].key + "_" + std::to_string(round));
      commands[k] = command(all[k], settings, out);
      runs[k].push_back(run_once(commands[k], out));
      if (reference.empty()) {
        reference = outputs(out);
        gl = read_json(out / "manifest.json").value("gl", nlohmann::json());
      }
      identical = identical && outputs(out) == reference;
      fs::remove_all(out);
    }
  }
  j["load_average_end"] = load_average();
  j["episodes"] = settings.jobs_episodes;
  j["repetitions"] = settings.jobs_repetitions;
  j["order"] = "interleaved: pinned_one_job, unpinned_one_job, two_jobs, then again; medians of each";
  for (std::size_t k = 0; k < all.size(); ++k)
    j[all[k].key] = setup_json(all[k], commands[k], runs[k], settings.jobs_episodes);
  j["ratio_two_jobs_vs_pinned"] = ratio(j, "pinned_one_job", "episodes_per_s");
  j["ratio_two_jobs_vs_unpinned"] = ratio(j, "unpinned_one_job", "episodes_per_s");
  j["goal"] = kGoal;
  j["goal_met"] = j["ratio_two_jobs_vs_pinned"].get<double>() >= kGoal &&
                  j["ratio_two_jobs_vs_unpinned"].get<double>() >= kGoal;
  j["ratio_note"] =
      "episodes per second from the wall time measured around each subprocess (medians); the timing_ ratios "
      "use timing.json's wall_s instead, the per_round ones pair the runs of one round";
  j["timing_ratio_two_jobs_vs_pinned"] = ratio(j, "pinned_one_job", "timing_episodes_per_s");
  j["timing_ratio_two_jobs_vs_unpinned"] = ratio(j, "unpinned_one_job", "timing_episodes_per_s");
  j["per_round_ratio_two_jobs_vs_pinned"] = per_round(runs, 0);
  j["per_round_ratio_two_jobs_vs_unpinned"] = per_round(runs, 1);
  j["identical_results"] = identical;
  j["compared"] = kCompared;
  j["gl"] = gl;
  return j;
}

void print_jobs_figure(std::ostream& out, const nlohmann::ordered_json& j) {
  char line[256];
  std::snprintf(line, sizeof(line),
                "--jobs: paper.yaml ibvs, %d episodes a run, median of %d interleaved rounds (load average "
                "%s at start, %s at end)\n",
                j["episodes"].get<int>(), j["repetitions"].get<int>(),
                j["load_average_start"].get<std::string>().c_str(),
                j["load_average_end"].get<std::string>().c_str());
  out << line;
  for (const char* key : {"pinned_one_job", "unpinned_one_job", "two_jobs"}) {
    const nlohmann::ordered_json& s = j[key];
    std::snprintf(line, sizeof(line),
                  "  %-16s --jobs %d, CPUs %s: %.3f episodes/s (wall %.2f s), timing.json wall %.2f s, "
                  "real-time factor %.2f\n",
                  key, s["jobs"].get<int>(), s["cpus"].get<std::string>().c_str(),
                  s["episodes_per_s"].get<double>(), s["wall_s"].get<double>(),
                  s["timing_wall_s"].get<double>(), s["real_time_factor"].get<double>());
    out << line;
  }
  std::snprintf(line, sizeof(line),
                "  two jobs vs pinned %.2f, vs unpinned %.2f (goal >= %.1f: %s; from timing.json %.2f, "
                "%.2f); results identical: %s\n",
                j["ratio_two_jobs_vs_pinned"].get<double>(), j["ratio_two_jobs_vs_unpinned"].get<double>(),
                j["goal"].get<double>(), j["goal_met"].get<bool>() ? "met" : "missed",
                j["timing_ratio_two_jobs_vs_pinned"].get<double>(),
                j["timing_ratio_two_jobs_vs_unpinned"].get<double>(),
                j["identical_results"].get<bool>() ? "yes" : "NO");
  out << line;
}

}  // namespace vsgrasp::bench
