#include "runs/controllers/outcome.h"

namespace vsgrasp::runs {

std::string to_string(EpisodeOutcome outcome) { return to_name(kEpisodeOutcomeNames, outcome); }

}  // namespace vsgrasp::runs
