#include "python/bindings/py_env.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <memory>

#include "common/user_input_error.h"
#include "python/bindings/convert.h"
#include "runs/api/env.h"
#include "runs/scenario/scenario_yaml.h"
#include "sim/world_config.h"

namespace vsgrasp::python {
namespace {

using runs::Env;

std::unique_ptr<Env> make_env(const std::string& scenario, const std::vector<std::string>& sets,
                              const std::string& urdf, bool camera_image, bool servo_actions) {
  try {
    return std::make_unique<Env>(runs::EnvConfig{scenario, sets, urdf, camera_image, servo_actions});
  } catch (const UserInputError& e) {
    throw py::value_error(e.message());
  }
}

// H x W x 3 uint8, read-only, viewing the frame buffer; the array keeps the episode's buffers alive
py::array image_view(const Env& env) {
  auto* owner = new std::shared_ptr<const void>(env.frame_owner());
  const py::capsule base(owner, [](void* p) { delete static_cast<std::shared_ptr<const void>*>(p); });
  const py::ssize_t h = env.image_height(), w = env.image_width();
  py::array a(py::dtype::of<std::uint8_t>(), {h, w, py::ssize_t{3}}, {w * 3, py::ssize_t{3}, py::ssize_t{1}},
              env.image_rgb(), base);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

py::dict truth_dict(const runs::EpisodeTruth& t) {
  py::dict d;
  d["time_s"] = t.time_s;
  d["cube_position_m"] = to_array(t.cube_pose.translation(), true);
  const Eigen::Quaterniond q(t.cube_pose.linear());
  d["cube_quaternion_wxyz"] = to_array(Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()), true);
  d["cube_velocity_mps"] = to_array(t.cube_velocity_mps, true);
  d["tcp_position_m"] = to_array(t.tcp_pose.translation(), true);
  d["finger_forces_n"] = to_array(Eigen::Vector2d(t.left_force_n, t.right_force_n), true);
  d["gripper_opening_m"] = t.gripper_opening_m;
  std::array<Eigen::Vector2d, 4> px;
  for (int i = 0; i < 4; ++i) px[i] = t.true_px[i].value_or(Eigen::Vector2d::Constant(std::nan("")));
  d["true_corners_px"] = corners_array(px);
  return d;
}

py::object result_or_none(const std::optional<runs::EpisodeResult>& r) {
  return r ? json_to_python(runs::to_json(*r)) : py::none();
}

// the environment's fixed figures (sizes, rates, bounds, the scenario's hash)
void add_env_properties(py::class_<Env>& env) {
  env.def_property_readonly("episode", &Env::episode)
      .def_property_readonly("base_seed", &Env::base_seed)
      .def_property_readonly("width", &Env::image_width)
      .def_property_readonly("height", &Env::image_height)
      .def_property_readonly("frame_period_s", &Env::frame_period_s)
      .def_property_readonly("timeout_s", [](const Env& e) { return e.scenario().episode_timeout_s; })
      .def_property_readonly("scenario_hash", [](const Env& e) { return runs::scenario_hash(e.scenario()); })
      .def_property_readonly("reference_corners_px",
                             [](const Env& e) { return corners_array(e.reference_corners_px()); })
      .def_property_readonly("lift_m", [](const Env& e) { return e.scenario().grasp.lift_m; })
      .def_property_readonly("scenario_name", [](const Env& e) { return e.scenario().name; })
      .def_property_readonly("max_speed_radps",
                             [](const Env& e) { return to_array(e.arm().max_speed_radps(), true); })
      .def_property_readonly("joint_speed_bound_radps",
                             [](const Env& e) {
                               return to_array((1 + sim::kSpeedStopMargin) * e.arm().max_speed_radps(), true);
                             })
      .def_property_readonly("joint_lower_rad",
                             [](const Env& e) { return to_array(e.arm().lower_rad(), true); })
      .def_property_readonly("joint_upper_rad",
                             [](const Env& e) { return to_array(e.arm().upper_rad(), true); });
}

}  // namespace

void bind_env(py::module_& m) {
  py::class_<Env> env(m, "EnvCore", "the C++ stepping environment under vsgrasp.Env (use vsgrasp.Env)");
  env.def(py::init(&make_env), py::arg("scenario"), py::arg("sets"), py::arg("urdf"),
          py::arg("camera_image") = true, py::arg("servo_actions") = false)
      .def(
          "reset",
          [](Env& e, std::optional<std::uint64_t> seed, int episode) {
            try {
              return result_or_none(e.reset(seed, episode));
            } catch (const std::invalid_argument& x) {
              throw py::value_error(x.what());
            }
          },
          py::arg("seed") = py::none(), py::arg("episode") = 0)
      .def("step",
           [](Env& e, const Eigen::VectorXd& qdot, bool close) {
             if (qdot.size() != 5) throw py::value_error("action: 5 joint speeds expected");
             runs::Action a;
             a.qdot_radps = qdot.head<5>();
             a.close_gripper = close;
             runs::EnvStep s;
             try {
               s = e.step(a);
             } catch (const std::invalid_argument& x) {
               throw py::value_error(x.what());
             }
             return py::make_tuple(s.reward, s.terminated, s.truncated, result_or_none(s.result));
           })
      .def("step_servo",
           [](Env& e, const Eigen::VectorXd& qdot) {
             if (qdot.size() != 5) throw py::value_error("action: 5 joint speeds expected");
             runs::EnvStep s;
             try {
               s = e.step_servo(qdot.head<5>());
             } catch (const std::invalid_argument& x) {
               throw py::value_error(x.what());
             }
             return py::make_tuple(s.reward, s.terminated, s.truncated, result_or_none(s.result));
           })
      .def("servo_input", [](const Env& e) { return servo_frame(e.servo_input(), e.servo_time_s()); })
      .def_property_readonly("servo_actions", [](const Env& e) { return e.servo_actions(); })
      .def("close", &Env::close)
      .def_property_readonly("closed", &Env::closed)
      .def_property_readonly("camera_image", [](const Env& e) { return e.camera_image(); })
      .def_property_readonly("running", &Env::running)
      .def("image", &image_view)
      .def("observation",
           [](const Env& e) {
             py::dict d = controller_observation(e.input());
             d["face_status"] = e.face_status();
             return d;
           })
      .def("truth", [](const Env& e) { return truth_dict(e.truth()); })
      .def("phase", [](const Env& e) { return control::to_string(e.phase()); });
  add_env_properties(env);
}

}  // namespace vsgrasp::python
