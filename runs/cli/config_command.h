// `vsgrasp config [FILE] [--set KEY=VALUE]...`: prints the resolved scenario (every key, defaults filled
// in) as YAML on stdout; the text loads back to the same scenario and is what manifest.json records.
#pragma once

namespace CLI {
class App;
}

namespace vsgrasp::runs {

void add_config_command(CLI::App& app);

}  // namespace vsgrasp::runs
