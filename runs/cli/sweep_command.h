// `vsgrasp sweep`: one scenario key over a list of values (`--set motion.speed_mps=0.01,0.025,0.05`), for
// one or more controllers. Each point is a normal run folder OUT/<controller>/<key>=<value>/ (so it
// resumes, shards and merges like any run); OUT/sweep.csv and OUT/sweep.png (success rate with its Wilson
// 95 % interval against the value, one line per controller) are written once every point is complete.
// `--shard i/N` (or a Slurm array) distributes the points, not the episodes: each task runs whole points,
// and `vsgrasp sweep ... --resume` afterwards (or the last task to finish) writes sweep.csv and sweep.png.
#pragma once

namespace CLI {
class App;
}

namespace vsgrasp::runs {

void add_sweep_command(CLI::App& app);

}  // namespace vsgrasp::runs
