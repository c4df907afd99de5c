// The paper's learner in the closed loop (`vsgrasp run --controller firl`): the same perception -> Kalman
// (eq. 1-6, predicted corners) -> grasp stage path as `ibvs`, with the FIRL-DRNN
// (runs/controllers/firl_servo.h) in place of the image-Jacobian law in track and visual descent. It gets
// control::ControllerInput only.
//
// Where the weights come from (FirlResources): `vsgrasp run` starts every episode from the same weights
// (the --weights file) and learns on-line within the episode, so episodes stay independent of each other
// and of how a run is split; `vsgrasp train` passes one learner through all its episodes.
#pragma once

#include <memory>
#include <vector>

#include "learning/firl_learner.h"
#include "learning/weights_file.h"
#include "runs/controllers/firl_servo.h"
#include "runs/controllers/ibvs_episode_controller.h"

namespace vsgrasp::runs {

struct FirlResources {
  learning::FirlWeights initial;                 // run: every episode's starting weights
  learning::FirlLearner* shared = nullptr;       // train: the learner that persists across episodes
  std::vector<LearningSample>* curve = nullptr;  // train: every learning step is appended here
};

class FirlEpisodeController : public EpisodeController {
 public:
  FirlEpisodeController(const Scenario& scenario, const RunOptions& options,
                        const control::ArmKinematics& arm, const render::Intrinsics& intrinsics,
                        const FirlResources& firl, std::uint64_t episode_seed);
  ~FirlEpisodeController() override;

  ControlCommand update(const control::ControllerInput& input) override;
  GraspPhase phase() const override { return inner_.phase(); }
  void set_servo_observer(control::ServoObserver observer) override {
    inner_.set_servo_observer(std::move(observer));
  }
  double grasp_time_s() const override { return inner_.grasp_time_s(); }
  /// ibvs's figures plus the net's: net_frames / servo_frames / net_share, learning steps, mean r, rule.
  nlohmann::ordered_json metrics() const override;

 private:
  std::unique_ptr<learning::FirlLearner> own_;  // run: this episode's copy
  learning::FirlLearner* learner_;
  std::unique_ptr<FirlServo> servo_;
  IbvsEpisodeController inner_;
  std::vector<LearningSample>* curve_;
  std::string rule_;
  bool frozen_;
};

}  // namespace vsgrasp::runs
