#include "runs/controllers/outcome.h"

namespace vsgrasp::runs {

std::string to_string(EpisodeOutcome outcome) {
  switch (outcome) {
    case EpisodeOutcome::kSuccess:
      return "success";
    case EpisodeOutcome::kTimeout:
      return "timeout";
    case EpisodeOutcome::kTargetLost:
      return "target_lost";
    case EpisodeOutcome::kUnreachable:
      return "unreachable";
    case EpisodeOutcome::kMissed:
      return "missed";
    case EpisodeOutcome::kDropped:
      return "dropped";
    case EpisodeOutcome::kSlipped:
      return "slipped";
    case EpisodeOutcome::kCollision:
      return "collision";
    case EpisodeOutcome::kJointLimit:
      return "joint_limit";
    case EpisodeOutcome::kPhysicsDiverged:
      return "physics_diverged";
    case EpisodeOutcome::kLearnerDiverged:
      return "learner_diverged";
    case EpisodeOutcome::kRenderFailed:
      return "render_failed";
    case EpisodeOutcome::kControllerError:
      return "controller_error";
  }
  return "unknown";
}

}  // namespace vsgrasp::runs
