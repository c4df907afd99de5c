#include "runs/episode/servo_record.h"

#include <stdexcept>

namespace vsgrasp::runs {
namespace {

using Json = nlohmann::ordered_json;

Json corners(const control::Corners2d& px) {
  Json a = Json::array();
  for (const auto& p : px) a.push_back({p.x(), p.y()});
  return a;
}

template <typename Matrix>
Json rows(const Matrix& m) {
  Json a = Json::array();
  for (int r = 0; r < m.rows(); ++r) {
    Json row = Json::array();
    for (int c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    a.push_back(row);
  }
  return a;
}

template <typename Vector>
Json values(const Vector& v) {
  Json a = Json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

const char* kind_name(control::ServoCommand::Kind kind) {
  switch (kind) {
    case control::ServoCommand::Kind::kCommand:
      return "command";
    case control::ServoCommand::Kind::kFallback:
      return "fallback";
    case control::ServoCommand::Kind::kDiverged:
      return "diverged";
  }
  return "command";
}

}  // namespace

Json servo_frame_json(const control::IbvsOutput& o, double t_s, const control::ServoCommand& command) {
  Json j;
  j["t_s"] = t_s;
  j["features_px"] = corners(o.features_px);
  j["reference_px"] = corners(o.reference_px);
  j["feature_velocity_pxps"] = corners(o.feature_velocity_pxps);
  j["reference_velocity_pxps"] = corners(o.reference_velocity_pxps);
  j["used"] = Json::array({o.used[0], o.used[1], o.used[2], o.used[3]});
  j["corner_depth_m"] =
      Json::array({o.corner_depth_m[0], o.corner_depth_m[1], o.corner_depth_m[2], o.corner_depth_m[3]});
  j["err_px"] = o.err_px;
  j["q_rad"] = values(o.q_rad);
  j["camera_jacobian"] = rows(o.camera_jacobian);
  j["image_jacobian_px"] = rows(o.image_jacobian_px);
  j["ibvs_qdot_radps"] = values(o.qdot_radps);
  j["action"] = values(command.qdot_radps);
  j["command"] = kind_name(command.kind);
  return j;
}

ServoFrameWriter::ServoFrameWriter(const std::filesystem::path& path) : out_(path) {
  if (!out_) throw std::runtime_error("cannot write " + path.string());
}

void ServoFrameWriter::operator()(const control::IbvsOutput& ibvs, double t_s,
                                  const control::ServoCommand& command) {
  out_ << servo_frame_json(ibvs, t_s, command).dump() << '\n';
  if (!out_) throw std::runtime_error("writing servo_frames.jsonl failed (disk full?)");
}

}  // namespace vsgrasp::runs
