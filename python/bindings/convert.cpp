#include "python/bindings/convert.h"

#include <sstream>

#include "runs/controllers/episode_controller.h"

namespace vsgrasp::python {

py::array_t<double> to_array(const Eigen::MatrixXd& m, bool vector) {
  const auto rows = static_cast<py::ssize_t>(m.rows()), cols = static_cast<py::ssize_t>(m.cols());
  py::array_t<double> a = vector ? py::array_t<double>(rows * cols) : py::array_t<double>({rows, cols});
  double* out = a.mutable_data();
  for (py::ssize_t r = 0; r < rows; ++r)
    for (py::ssize_t c = 0; c < cols; ++c) out[r * cols + c] = m(r, c);  // row-major
  return a;
}

py::array_t<double> corners_array(const std::array<Eigen::Vector2d, 4>& px) {
  py::array_t<double> a({py::ssize_t{4}, py::ssize_t{2}});
  double* out = a.mutable_data();
  for (int i = 0; i < 4; ++i) {
    out[2 * i] = px[i].x();
    out[2 * i + 1] = px[i].y();
  }
  return a;
}

namespace {

py::array_t<bool> flags_array(const std::array<bool, 4>& flags) {
  py::array_t<bool> a(4);
  for (int i = 0; i < 4; ++i) a.mutable_data()[i] = flags[i];
  return a;
}

}  // namespace

py::dict servo_frame(const control::IbvsOutput& o, double t_s) {
  py::dict d;
  d["t_s"] = t_s;
  d["features_px"] = corners_array(o.features_px);
  d["reference_px"] = corners_array(o.reference_px);
  d["feature_velocity_pxps"] = corners_array(o.feature_velocity_pxps);
  d["reference_velocity_pxps"] = corners_array(o.reference_velocity_pxps);
  d["used"] = flags_array(o.used);
  d["corner_depth_m"] = to_array(
      Eigen::Vector4d(o.corner_depth_m[0], o.corner_depth_m[1], o.corner_depth_m[2], o.corner_depth_m[3]),
      true);
  d["err_px"] = o.err_px;
  d["q_rad"] = to_array(o.q_rad, true);
  d["camera_jacobian"] = to_array(o.camera_jacobian);
  d["image_jacobian_px"] = to_array(o.image_jacobian_px);
  d["ibvs_qdot_radps"] = to_array(o.qdot_radps, true);
  return d;
}

py::dict controller_observation(const control::ControllerInput& in) {
  py::dict d;
  d["time_s"] = in.joints.time_s;
  std::array<Eigen::Vector2d, 4> px;
  for (int i = 0; i < 4; ++i) px[i] = in.corners.visible[i] ? in.corners.px[i] : Eigen::Vector2d(-1, -1);
  d["corners_px"] = corners_array(px);
  d["corners_visible"] = flags_array(in.corners.visible);
  d["q_rad"] = to_array(in.joints.q_rad, true);
  d["qdot_radps"] = to_array(in.joints.qdot_radps, true);
  return d;
}

py::dict episode_info(const runs::ControllerContext& c) {
  py::dict d;
  d["seed"] = c.episode_seed;
  d["scenario"] = c.scenario.name;
  py::dict k;
  k["fx"] = c.intrinsics.fx;
  k["fy"] = c.intrinsics.fy;
  k["cx"] = c.intrinsics.cx;
  k["cy"] = c.intrinsics.cy;
  k["width"] = c.intrinsics.width;
  k["height"] = c.intrinsics.height;
  d["intrinsics"] = k;
  d["frame_period_s"] = runs::camera_frame_period_s(c.scenario.camera);
  d["max_speed_radps"] = to_array(c.arm.max_speed_radps(), true);
  d["joint_lower_rad"] = to_array(c.arm.lower_rad(), true);
  d["joint_upper_rad"] = to_array(c.arm.upper_rad(), true);
  return d;
}

Eigen::VectorXd checked_vector(const py::handle& value, int n, const std::string& what) {
  const py::array a = py::array::ensure(value);
  const auto type_name = [&] { return std::string(py::str(py::type::of(value).attr("__name__"))); };
  if (!a)
    throw runs::ControllerError(what + " returned a " + type_name() + ", not an array of " +
                                std::to_string(n) + " numbers");
  const char kind = a.dtype().kind();
  std::ostringstream shape;
  shape << "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) shape << (i ? ", " : "") << a.shape(i);
  shape << (a.ndim() == 1 ? ",)" : ")");
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw runs::ControllerError(what + " returned dtype " + std::string(py::str(a.dtype())) + " (shape " +
                                shape.str() + "); expected real numbers (float or int), shape (" +
                                std::to_string(n) + ",)");
  if (a.ndim() != 1 || a.shape(0) != n)
    throw runs::ControllerError(what + " returned shape " + shape.str() + "; expected (" + std::to_string(n) +
                                ",)");
  const py::array_t<double, py::array::forcecast> d(a);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v(i) = d.at(i);
  return v;
}

std::string describe_python_error(const py::error_already_set& e, const std::string& what) {
  std::string where;
  if (e.trace()) {  // the innermost frame of the traceback
    py::handle tb = e.trace();
    while (py::hasattr(tb, "tb_next") && !tb.attr("tb_next").is_none()) tb = tb.attr("tb_next");
    const py::object code = tb.attr("tb_frame").attr("f_code");
    where = " (" + std::string(py::str(code.attr("co_filename"))) + ":" +
            std::string(py::str(tb.attr("tb_lineno"))) + " in " + std::string(py::str(code.attr("co_name"))) +
            ")";
  }
  const std::string type = py::str(e.type().attr("__name__"));
  return what + " raised " + type + ": " + std::string(py::str(e.value())) + where;
}

py::object json_to_python(const nlohmann::ordered_json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

}  // namespace vsgrasp::python
