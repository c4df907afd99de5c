// trajectory.csv's columns: the one table that its writer (runs/episode/episode_runner.cpp) and its readers
// (runs/report/episode_plot.cpp, tests) use, so a renamed or moved column fails to compile rather than to
// read.
#pragma once

#include <string>
#include <vector>

namespace vsgrasp::runs::trajectory {

// the columns readers look up by name (the rest are generated in trajectory_columns())
inline constexpr const char* kTime = "time_s";
inline constexpr const char* kPhase = "phase";
inline constexpr const char* kCubeX = "cube_x_m";
inline constexpr const char* kCubeY = "cube_y_m";
inline constexpr const char* kCubeZ = "cube_z_m";
inline constexpr const char* kTcpX = "tcp_x_m";
inline constexpr const char* kTcpY = "tcp_y_m";
inline constexpr const char* kTcpZ = "tcp_z_m";
inline constexpr const char* kFaceStatus = "face_status";
inline constexpr const char* kDetectionErrorPx = "det_err_px";
inline constexpr const char* kImageErrorPx = "image_err_px";
// the controller's planned meeting with the cube (interception; NaN when none)
inline constexpr const char* kMeetX = "meet_x_m";
inline constexpr const char* kMeetY = "meet_y_m";
inline constexpr const char* kMeetT = "meet_t_s";
inline constexpr const char* kMeetSigma = "meet_sigma_m";

/// Every column in file order: time, phase, q1..q5 [rad], qd1..qd5 [rad/s], cmd1..cmd5, opening, cube
/// position and quaternion, TCP position, finger forces, face status, then per corner i = 0..3 the
/// detected (det_u/v), true (true_u/v), predicted (pred_u/v) and reference (ref_u/v) pixels, the
/// detection error and the image error (eq. 14).
std::vector<std::string> trajectory_columns();

}  // namespace vsgrasp::runs::trajectory
