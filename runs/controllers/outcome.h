// Episode outcomes: every failure has a named reason (docs/design.md §10).
#pragma once

#include <string>

#include "common/enum_names.h"

namespace vsgrasp::runs {

enum class EpisodeOutcome {
  kSuccess,
  kTimeout,          // the grasp did not complete within the episode time
  kTargetLost,       // perception lost the cube for too long
  kUnreachable,      // the cube left the arm's reach (inverse kinematics failed)
  kMissed,           // closed without holding the cube, or the lift did not raise it
  kDropped,          // the cube fell out of the hand or touched the support during the hold
  kSlipped,          // the cube moved relative to the hand by more than allowed during the hold
  kCollision,        // the arm hit the table/tray/cube before the grasp
  kJointLimit,       // a command needed a joint beyond its range
  kPhysicsDiverged,  // NaN/Inf or exploding state in the simulator
  kLearnerDiverged,  // the learner reported divergence
  kRenderFailed,     // the renderer failed mid-episode
  kControllerError,  // a user's controller threw, or gave a command that is not finite or beyond Table 1
};

inline constexpr EnumNames<EpisodeOutcome, 13> kEpisodeOutcomeNames{
    "episode outcome",
    {{{EpisodeOutcome::kSuccess, "success"},
      {EpisodeOutcome::kTimeout, "timeout"},
      {EpisodeOutcome::kTargetLost, "target_lost"},
      {EpisodeOutcome::kUnreachable, "unreachable"},
      {EpisodeOutcome::kMissed, "missed"},
      {EpisodeOutcome::kDropped, "dropped"},
      {EpisodeOutcome::kSlipped, "slipped"},
      {EpisodeOutcome::kCollision, "collision"},
      {EpisodeOutcome::kJointLimit, "joint_limit"},
      {EpisodeOutcome::kPhysicsDiverged, "physics_diverged"},
      {EpisodeOutcome::kLearnerDiverged, "learner_diverged"},
      {EpisodeOutcome::kRenderFailed, "render_failed"},
      {EpisodeOutcome::kControllerError, "controller_error"}}}};

/// Lower-case snake-case name used in results.jsonl (e.g. "success", "target_lost").
std::string to_string(EpisodeOutcome outcome);

}  // namespace vsgrasp::runs
