// Conversions between the library's types and Python's: Eigen vectors and matrices to numpy arrays, a
// servo frame (control::IbvsOutput) and a controller's input to dicts, and a user's returned array back to
// a checked fixed-size vector.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <string>

#include "control/ibvs_controller.h"
#include "runs/controllers/controller_registry.h"
#include "runs/episode/episode_result.h"

namespace vsgrasp::python {

namespace py = pybind11;

/// A new float64 array of the matrix's shape (rows x cols; a vector: 1-D).
py::array_t<double> to_array(const Eigen::MatrixXd& m, bool vector = false);
/// Four image points (u, v) as a (4, 2) array.
py::array_t<double> corners_array(const std::array<Eigen::Vector2d, 4>& px);

/// One servo frame as the Python servo law's command() gets it (docs/api.md lists the keys).
py::dict servo_frame(const control::IbvsOutput& ibvs, double t_s);
/// A controller's input (detected corners and joint readings) as the Python controller's update() gets it.
py::dict controller_observation(const control::ControllerInput& input);
/// What reset(info) gets at the start of each episode.
py::dict episode_info(const runs::ControllerContext& context);

/// `value` as N real numbers; throws runs::ControllerError naming `what`, the shape and dtype it had and
/// what was expected.
Eigen::VectorXd checked_vector(const py::handle& value, int n, const std::string& what);

/// A Python exception raised in a user's callback as the text of the episode's controller_error
/// ("<what> raised ValueError: ... (file.py:12 in command)").
std::string describe_python_error(const py::error_already_set& e, const std::string& what);

/// One results.jsonl object as a Python dict.
py::object json_to_python(const nlohmann::ordered_json& j);

}  // namespace vsgrasp::python
