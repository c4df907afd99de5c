#include "runs/report/trajectory_schema.h"

#include "common/arm_joint_count.h"

namespace vsgrasp::runs::trajectory {
namespace {

// prefix + index + suffix (appending, not `"q" + std::to_string(j)`: GCC 12 -Wrestrict false positive)
std::string indexed(const char* prefix, int index, const char* suffix = "") {
  std::string name(prefix);
  name += std::to_string(index);
  name += suffix;
  return name;
}

}  // namespace

std::vector<std::string> trajectory_columns() {
  std::vector<std::string> cols = {kTime, kPhase};
  for (int j = 1; j <= kNumArmJoints; ++j) cols.push_back(indexed("q", j, "_rad"));
  for (int j = 1; j <= kNumArmJoints; ++j) cols.push_back(indexed("qd", j, "_radps"));
  for (int j = 1; j <= kNumArmJoints; ++j) cols.push_back(indexed("cmd", j));
  for (const char* c : {"opening_m", kCubeX, kCubeY, kCubeZ, "cube_qw", "cube_qx", "cube_qy", "cube_qz",
                        kTcpX, kTcpY, kTcpZ, "left_force_n", "right_force_n", kFaceStatus}) {
    cols.push_back(c);
  }
  for (const char* prefix : {"det", "true", "pred", "ref"}) {
    for (int i = 0; i < 4; ++i) {
      cols.push_back(indexed((std::string(prefix) + "_u").c_str(), i));
      cols.push_back(indexed((std::string(prefix) + "_v").c_str(), i));
    }
  }
  cols.push_back(kDetectionErrorPx);
  cols.push_back(kImageErrorPx);
  for (const char* c : {kMeetX, kMeetY, kMeetT, kMeetSigma}) cols.push_back(c);
  return cols;
}

}  // namespace vsgrasp::runs::trajectory
