// The grasp stage's settings that a scenario sets: the grasp's motion (scenario grasp.*) and the stage's
// switching thresholds (scenario controller.*). The scenario's sections hold these structs and the stage's
// config is made of them, so a scenario's values reach the stage in one copy each.
#pragma once

namespace vsgrasp::control {

struct GraspMotion {
  double approach_height_m = 0.10;  // TCP above the top face at the pre-grasp (s* height)
  double descend_speed_mps = 0.05;
  double lift_m = 0.05;
  double hold_s = 2.0;
  double close_time_s = 1.0;  // jaws closing before the lift
};

struct StageThresholds {
  double align_err_px = 3.0;           // track -> descend when eq. (14) stays below this ...
  int align_frames = 10;               // ... for this many frames in a row
  double coarse_to_track_px = 40.0;    // coarse -> track when eq. (14) falls below this
  bool servo_from_first_view = false;  // search -> track at the first full view (below coarse_to_track_px)
  double visual_min_height_m = 0.02;   // IBVS descent down to this TCP height above the face
  double target_lost_s = 1.0;          // no face this long before the descent: target_lost
  double search_timeout_s = 15.0;      // no face found this long: target_lost
  double lead_s = 0.06;                // position targets look this far ahead on the estimated motion
  // interception (docs/closed_loop.md): a cube estimated faster than intercept_min_speed_mps is met by a
  // position-based descent over its predicted path instead of the image-based track and descent
  bool intercept = true;
  double intercept_min_speed_mps = 0.075;
  double intercept_descend_speed_mps = 0.15;  // the descent of the interception
  double intercept_max_sigma_m = 0.01;        // a meeting point less certain than this: track instead
};

}  // namespace vsgrasp::control
