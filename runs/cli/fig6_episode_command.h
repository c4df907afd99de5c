// `vsgrasp fig6-episode`: the paper's Fig. 6 as the paper draws it, one servo run. One episode with
// learning on, the net servoing from the first full view of the cube (no coarse approach, no fall-back),
// e (eq. 14) per learning step at the camera's sampling time, with Fig. 7's initial and final image below.
#pragma once

#include <CLI/CLI.hpp>

namespace vsgrasp::runs {

void add_fig6_episode_command(CLI::App& app);

}  // namespace vsgrasp::runs
