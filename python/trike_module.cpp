// trike._trike: the Python extension behind `import trike` (python/trike/).
//
// It calls the same library code as the trike command: a scene goes through
// the scene loader, Scene.set through the sweeps' dotted-key code and the
// loader again, a run through make_plant / run_closed_loop, its trajectory
// and summary through the recorders' in-memory forms (trajectory_table,
// summary_json). Bad input raises trike.InputError (a ValueError) carrying
// the loader's "file:line:col: key: what was expected" message. The GIL is
// released while a plant runs or steps.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <toml++/toml.h>
#include <vector>

#include "batch/scene_key.hpp"
#include "runner/compare.hpp"
#include "model/kinematics.hpp"
#include "model/numerical_fault.hpp"
#include "model/thesis_dynamics.hpp"
#include "recording/run_dir.hpp"
#include "recording/scene_toml.hpp"
#include "recording/run_dir.hpp"
#include "recording/summary_json.hpp"
#include "recording/trajectory_table.hpp"
#include "runner/outcome.hpp"
#include "runner/plant_factory.hpp"
#include "runner/runner.hpp"
#include "scene/input_error.hpp"
#include "scene/scene_loader.hpp"

namespace py = pybind11;

namespace trike::python {

namespace {

// ---------------------------------------------------------------------------
// Conversions.

py::object json_to_py(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(j.get<long long>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<unsigned long long>());
    case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
    case nlohmann::json::value_t::string: return py::str(j.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list out;
      for (const auto& e : j) out.append(json_to_py(e));
      return out;
    }
    case nlohmann::json::value_t::object: {
      py::dict out;
      for (const auto& [k, v] : j.items()) out[py::str(k)] = json_to_py(v);
      return out;
    }
    default: return py::none();
  }
}

py::object toml_to_py(const toml::node& n) {
  if (auto v = n.as_boolean()) return py::bool_(v->get());
  if (auto v = n.as_integer()) return py::int_(v->get());
  if (auto v = n.as_floating_point()) return py::float_(v->get());
  if (auto v = n.as_string()) return py::str(v->get());
  if (auto a = n.as_array()) {
    py::list out;
    for (const auto& e : *a) out.append(toml_to_py(e));
    return out;
  }
  if (auto t = n.as_table()) {
    py::dict out;
    for (const auto& [k, v] : *t) out[py::str(std::string(k.str()))] = toml_to_py(v);
    return out;
  }
  return py::none();
}

// Appends the TOML form of a Python value to `out`: bool, int, float, str,
// sequences (arrays) and dicts (tables); NumPy scalars by their Python value.
void push_toml(py::handle v, toml::array& out) {
  if (py::isinstance<py::bool_>(v)) {
    out.push_back(v.cast<bool>());
  } else if (py::isinstance<py::int_>(v)) {
    out.push_back(static_cast<std::int64_t>(v.cast<long long>()));
  } else if (py::isinstance<py::float_>(v)) {
    out.push_back(v.cast<double>());
  } else if (py::isinstance<py::str>(v)) {
    out.push_back(v.cast<std::string>());
  } else if (py::isinstance<py::dict>(v)) {
    toml::table t;
    for (auto [k, e] : v.cast<py::dict>()) {
      toml::array holder;
      push_toml(e, holder);
      const std::string key = py::str(k).cast<std::string>();
      holder.get(0)->visit([&](auto& concrete) { t.insert_or_assign(key, std::move(concrete)); });
    }
    out.push_back(std::move(t));
  } else if (py::hasattr(v, "__len__") && py::hasattr(v, "__getitem__") && !py::isinstance<py::bytes>(v) &&
             !(py::hasattr(v, "ndim") && v.attr("ndim").cast<int>() == 0)) {
    toml::array a;
    for (auto e : v) push_toml(e, a);
    out.push_back(std::move(a));
  } else if (PyIndex_Check(v.ptr())) {
    out.push_back(static_cast<std::int64_t>(py::int_(py::reinterpret_borrow<py::object>(v)).cast<long long>()));
  } else if (py::hasattr(v, "__float__")) {
    out.push_back(py::float_(py::reinterpret_borrow<py::object>(v)).cast<double>());
  } else {
    throw py::type_error("cannot write a " + std::string(py::str(v.get_type().attr("__name__"))) +
                         " into a scene (expected a bool, int, float, str, list or dict)");
  }
}

py::array_t<double> to_array(const std::vector<double>& v) { return py::array_t<double>(v.size(), v.data()); }

// ---------------------------------------------------------------------------
// Scenes.

constexpr const char* kSetSource = "<Scene.set>";

// A scene and the TOML table it was loaded from: Scene.set applies its key to
// the table and reloads it, as a sweep applies an axis to its base scene.
struct PyScene {
  Scene scene;
  toml::table table;
};

toml::table parse_for_overrides(const std::string& text) {
  try {
    return toml::parse(text);
  } catch (const toml::parse_error&) {
    // Not reached: the loader has parsed the same text already.
    throw InputError("scene: cannot parse the scene's TOML again");
  }
}

PyScene load(const std::string& path) {
  PyScene s{load_scene(path), {}};
  try {
    s.table = toml::parse_file(path);
  } catch (const toml::parse_error&) {
    throw InputError(path + ": cannot parse the scene file again");
  }
  return s;
}

PyScene from_toml(const std::string& text, const std::string& source) {
  return PyScene{load_scene_from_string(text, source), parse_for_overrides(text)};
}

std::string scene_label(const Scene& s) { return s.source_path.empty() ? std::string("scene") : s.source_path; }

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

void set_key(PyScene& s, const std::string& key, py::handle value) {
  toml::array holder;
  push_toml(value, holder);
  toml::table table = s.table;
  const std::string where = scene_label(s.scene);
  try {
    batch::set_scene_key(table, key, *holder.get(0));
  } catch (const std::invalid_argument& e) {
    throw InputError(where + ": " + key + ": cannot set this key: " + e.what());
  }
  std::ostringstream text;
  text << table << "\n";
  Scene updated;
  try {
    updated = load_scene_from_string(text.str(), kSetSource);
  } catch (const InputError& e) {
    // The loader's "<Scene.set>:L:C: " names a line of text that exists only
    // in memory: the message names the scene and the key instead.
    std::string message = e.what();
    if (message.rfind(kSetSource, 0) == 0) {
      const auto colon_space = message.find(": ");
      message.erase(0, colon_space == std::string::npos ? message.size() : colon_space + 2);
    }
    throw InputError(where + ": " + replace_all(message, kSetSource, where));
  }
  updated.source_path = s.scene.source_path;
  s.scene = std::move(updated);
  s.table = std::move(table);
}

py::object get_key(const PyScene& s, const std::string& key) {
  const toml::table resolved = toml::parse(scene_to_toml(s.scene));
  const toml::node_view<const toml::node> node = toml::at_path(resolved, key);
  if (!node) {
    // Inertias left derived have no value in the resolved scene: derive them.
    const std::string robot = "robot.";
    if (key.rfind(robot, 0) == 0) {
      TricycleParams p = s.scene.robot;
      const std::string name = key.substr(robot.size());
      if (name == "frame_yaw_inertia_kgm2") return py::float_(p.I_cm());
      if (name == "front_wheel_spin_inertia_kgm2") return py::float_(p.I_w1());
      if (name == "rear_wheel_spin_inertia_kgm2") return py::float_(p.I_w2());
      if (name == "front_wheel_steer_inertia_kgm2") return py::float_(p.J_w1());
      // An actuator without a limit has no key in the resolved scene.
      if (name == "max_drive_torque_Nm" || name == "max_steer_torque_Nm" || name == "max_steer_rate_radps")
        return py::float_(ActuatorLimits::kUnlimited);
    }
    throw InputError(scene_label(s.scene) + ": " + key + ": not a key of the scene (keys: scenes/README.md)");
  }
  return toml_to_py(*node.node());
}

// ---------------------------------------------------------------------------
// Runs.

struct PyRun {
  Scene scene;
  std::string plant;
  RunResult result;
  nlohmann::json settings;
  py::object trajectory_cache;

  nlohmann::json summary() const {
    return summary_json(scene, result.summary, settings, check_expectations(scene.expect, result.summary));
  }
};

std::shared_ptr<PyRun> run(const PyScene& s, const std::string& plant_name) {
  auto out = std::make_shared<PyRun>();
  out->scene = s.scene;  // a copy: the caller's Scene may change while the run goes on
  out->plant = plant_name;
  {
    py::gil_scoped_release release;
    std::unique_ptr<Plant> plant = make_plant(plant_name, out->scene);
    std::unique_ptr<ObstacleSensor> sensor = make_sensor(out->scene);
    ThesisController controller = make_controller(out->scene);
    out->result = run_closed_loop(out->scene, *plant, *sensor, controller);
    out->settings = plant_settings_json(plant_name, out->scene);
  }
  return out;
}

py::dict trajectory(PyRun& r) {
  if (!r.trajectory_cache) {
    const TrajectoryTable table = trajectory_table(r.result.rows);
    py::dict d;
    for (std::size_t c = 0; c < table.columns.size(); ++c) d[py::str(table.columns[c])] = to_array(table.values[c]);
    r.trajectory_cache = d;
  }
  return r.trajectory_cache.cast<py::dict>();
}

// compare.json for one scene's runs on several plants, as `trike compare`.
py::object compare(const PyScene& s, const std::vector<std::string>& plants) {
  if (plants.empty()) throw InputError("plants: no plant given");
  for (std::size_t i = 0; i < plants.size(); ++i) {
    const auto& valid = plant_names();
    if (std::find(valid.begin(), valid.end(), plants[i]) == valid.end()) (void)make_plant(plants[i], s.scene);
    for (std::size_t k = 0; k < i; ++k)
      if (plants[k] == plants[i]) throw InputError("plants: '" + plants[i] + "' listed twice");
  }
  const Scene scene = s.scene;
  nlohmann::json j;
  {
    py::gil_scoped_release release;
    std::map<std::string, RunResult> results;
    for (const auto& name : plants) {
      std::unique_ptr<Plant> plant = make_plant(name, scene);
      std::unique_ptr<ObstacleSensor> sensor = make_sensor(scene);
      ThesisController controller = make_controller(scene);
      results.emplace(name, run_closed_loop(scene, *plant, *sensor, controller));
    }
    j = compare_json(scene.name, plants, results);
  }
  return json_to_py(j);
}

// ---------------------------------------------------------------------------
// Stepping a plant from Python.

struct PyPlant {
  Scene scene;
  std::unique_ptr<Plant> plant;
  std::unique_ptr<ObstacleSensor> sensor;
  double t_s = 0.0;
  int steps = 0;

  PyPlant(const PyScene& s, const std::string& name) : scene(s.scene) {
    py::gil_scoped_release release;
    plant = make_plant(name, scene);
    sensor = make_sensor(scene);
  }

  StepReport advance(const ControlOutput& control, std::optional<double> dt_s) {
    const double dt = dt_s.value_or(scene.control_period_s);
    if (!(dt > 0.0)) throw InputError("advance: dt_s: expected a time step > 0");
    StepReport report;
    {
      py::gil_scoped_release release;
      report = control.open_loop ? plant->advance(control.actuation, dt)
                                 : plant->advance(control.actuation, dt, control.resolved());
    }
    t_s += dt;
    ++steps;
    return report;
  }
};

ControlOutput open_loop(double drive_torque_Nm, double steer_cmd_rad) {
  ControlOutput u;
  u.actuation.drive_torque_Nm = drive_torque_Nm;
  u.actuation.steer_cmd_rad = steer_cmd_rad;
  u.open_loop = true;
  return u;
}

// ---------------------------------------------------------------------------
// Blocks A-D over arrays of states (1-D, equal lengths; the Python layer
// broadcasts and reshapes).

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::size_t common_size(std::initializer_list<const Array*> arrays) {
  const std::size_t n = static_cast<std::size_t>((*arrays.begin())->size());
  for (const Array* a : arrays)
    if (static_cast<std::size_t>(a->size()) != n) throw py::value_error("arrays of different lengths");
  return n;
}

const char* const kForceNames[12] = {"Fx1_N", "Fy1_N", "Fx2_N", "Fy2_N", "Fx3_N", "Fy3_N",
                                     "Gx1_N", "Gy1_N", "Gx2_N", "Gy2_N", "Gx3_N", "Gy3_N"};

void put_forces(const WheelForces& f, std::vector<std::vector<double>>& cols, std::size_t k) {
  for (int w = 0; w < 3; ++w) {
    cols[static_cast<std::size_t>(2 * w)][k] = f.reaction_N[static_cast<std::size_t>(w)].x();
    cols[static_cast<std::size_t>(2 * w + 1)][k] = f.reaction_N[static_cast<std::size_t>(w)].y();
    cols[static_cast<std::size_t>(6 + 2 * w)][k] = f.friction_N[static_cast<std::size_t>(w)].x();
    cols[static_cast<std::size_t>(6 + 2 * w + 1)][k] = f.friction_N[static_cast<std::size_t>(w)].y();
  }
}

py::dict block_a_many(const TricycleParams& p, const Array& v_x, const Array& v_y) {
  const std::size_t n = common_size({&v_x, &v_y});
  std::vector<std::vector<double>> c(5, std::vector<double>(n));
  for (std::size_t k = 0; k < n; ++k) {
    const WheelKinematics w = inverse_kinematics(p, Vec2(v_x.data()[k], v_y.data()[k]));
    c[0][k] = w.omega1_radps;
    c[1][k] = w.omega2_radps;
    c[2][k] = w.omega3_radps;
    c[3][k] = w.yaw_rate_radps;
    c[4][k] = w.steer_rad;
  }
  py::dict d;
  const char* names[5] = {"omega1_radps", "omega2_radps", "omega3_radps", "yaw_rate_radps", "steer_rad"};
  for (int i = 0; i < 5; ++i) d[names[i]] = to_array(c[static_cast<std::size_t>(i)]);
  return d;
}

py::dict block_b_many(const TricycleParams& p, const Array& a_x, const Array& a_y, const Array& omega2,
                      const Array& yaw_rate, const Array& steer, const Array& f_ext, const Array& alpha) {
  const std::size_t n = common_size({&a_x, &a_y, &omega2, &yaw_rate, &steer, &f_ext, &alpha});
  std::vector<std::vector<double>> forces(12, std::vector<double>(n));
  std::vector<double> tau(n);
  py::array_t<bool> solved(static_cast<py::ssize_t>(n));
  auto solved_out = solved.mutable_unchecked<1>();
  {
    py::gil_scoped_release release;
    for (std::size_t k = 0; k < n; ++k) {
      const ThesisInverseDynamicsInput in{Vec2(a_x.data()[k], a_y.data()[k]), omega2.data()[k], yaw_rate.data()[k],
                                          steer.data()[k]};
      const ThesisInverseDynamicsOutput out =
          thesis_inverse_dynamics(p, in, ExternalForce{f_ext.data()[k], alpha.data()[k]});
      tau[k] = out.drive_torque_Nm;
      put_forces(out.forces, forces, k);
      solved_out(static_cast<py::ssize_t>(k)) = out.solved;
    }
  }
  py::dict d;
  d["drive_torque_Nm"] = to_array(tau);
  for (int i = 0; i < 12; ++i) d[kForceNames[i]] = to_array(forces[static_cast<std::size_t>(i)]);
  d["solved"] = solved;
  return d;
}

py::dict block_c_many(const TricycleParams& p, const Array& tau, const py::dict& forces, const Array& steer,
                      const Array& f_ext, const Array& alpha) {
  std::vector<Array> f;
  for (const char* name : kForceNames) {
    if (!forces.contains(name)) throw py::key_error(std::string("forces: missing '") + name + "'");
    f.push_back(forces[name].cast<Array>());
  }
  const std::size_t n = common_size({&tau, &steer, &f_ext, &alpha});
  for (const Array& a : f)
    if (static_cast<std::size_t>(a.size()) != n) throw py::value_error("arrays of different lengths");
  std::vector<std::vector<double>> c(6, std::vector<double>(n));
  for (std::size_t k = 0; k < n; ++k) {
    WheelForces w;
    for (std::size_t i = 0; i < 3; ++i) {
      w.reaction_N[i] = Vec2(f[2 * i].data()[k], f[2 * i + 1].data()[k]);
      w.friction_N[i] = Vec2(f[6 + 2 * i].data()[k], f[6 + 2 * i + 1].data()[k]);
    }
    const ThesisAccelerations a =
        thesis_forward_dynamics(p, tau.data()[k], w, steer.data()[k], ExternalForce{f_ext.data()[k], alpha.data()[k]});
    c[0][k] = a.accel_body_mps2.x();
    c[1][k] = a.accel_body_mps2.y();
    c[2][k] = a.yaw_accel_radps2;
    for (std::size_t i = 0; i < 3; ++i) c[3 + i][k] = a.wheel_accel_radps2[i];
  }
  py::dict d;
  const char* names[6] = {"accel_x_mps2", "accel_y_mps2", "yaw_accel_radps2",
                          "omega1_dot_radps2", "omega2_dot_radps2", "omega3_dot_radps2"};
  for (int i = 0; i < 6; ++i) d[names[i]] = to_array(c[static_cast<std::size_t>(i)]);
  return d;
}

py::dict block_d_many(const TricycleParams& p, const Array& omega1, const Array& omega2, const Array& omega3,
                      const Array& steer) {
  const std::size_t n = common_size({&omega1, &omega2, &omega3, &steer});
  std::vector<std::vector<double>> c(3, std::vector<double>(n));
  for (std::size_t k = 0; k < n; ++k) {
    const BodyTwist t =
        forward_kinematics_block_d(p, omega1.data()[k], omega2.data()[k], omega3.data()[k], steer.data()[k]);
    c[0][k] = t.velocity_mps.x();
    c[1][k] = t.velocity_mps.y();
    c[2][k] = t.yaw_rate_radps;
  }
  py::dict d;
  d["v_x_mps"] = to_array(c[0]);
  d["v_y_mps"] = to_array(c[1]);
  d["yaw_rate_radps"] = to_array(c[2]);
  return d;
}

}  // namespace

}  // namespace trike::python

PYBIND11_MODULE(_trike, m) {
  using namespace trike;
  using namespace trike::python;
  m.doc() = "trike's C++ core: scenes, runs on the thesis, exact and Bullet plants, the model blocks A-D.";

  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<NumericalFault> numerical_fault(m, "NumericalFault", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      input_error(e.what());
    } catch (const NumericalFault& e) {
      numerical_fault(e.what());
    }
  });

  // The robot.
  py::class_<TricycleParams> robot(m, "Robot", "The tricycle's parameters (a scene's [robot] table), SI units.");
  robot.def(py::init<>());
  robot.def_readwrite("track_width_m", &TricycleParams::track_width_m, "l: rear track")
      .def_readwrite("wheelbase_m", &TricycleParams::wheelbase_m, "b: rear axle to front wheel")
      .def_readwrite("rear_axle_to_cm_m", &TricycleParams::rear_axle_to_cm_m, "c: rear axle to CM")
      .def_readwrite("front_wheel_radius_m", &TricycleParams::front_wheel_radius_m, "r_w1")
      .def_readwrite("rear_wheel_radius_m", &TricycleParams::rear_wheel_radius_m, "r_w2 = r_w3")
      .def_readwrite("frame_mass_kg", &TricycleParams::frame_mass_kg, "m")
      .def_readwrite("front_wheel_mass_kg", &TricycleParams::front_wheel_mass_kg, "m_w1")
      .def_readwrite("rear_wheel_mass_kg", &TricycleParams::rear_wheel_mass_kg, "m_w2 = m_w3")
      .def_readwrite("frame_yaw_inertia_kgm2", &TricycleParams::frame_yaw_inertia_kgm2, "I_cm; negative: derived")
      .def_readwrite("front_wheel_spin_inertia_kgm2", &TricycleParams::front_wheel_spin_inertia_kgm2,
                     "I_w1; negative: derived")
      .def_readwrite("rear_wheel_spin_inertia_kgm2", &TricycleParams::rear_wheel_spin_inertia_kgm2,
                     "I_w2 = I_w3; negative: derived")
      .def_readwrite("front_wheel_steer_inertia_kgm2", &TricycleParams::front_wheel_steer_inertia_kgm2,
                     "J_w1; negative: derived")
      .def("I_cm", &TricycleParams::I_cm, "frame yaw inertia, kg m^2 (derived as Appendix D when not given)")
      .def("I_w1", &TricycleParams::I_w1, "front wheel spin inertia, kg m^2")
      .def("I_w2", &TricycleParams::I_w2, "rear wheel spin inertia, kg m^2")
      .def("J_w1", &TricycleParams::J_w1, "front wheel steering inertia, kg m^2")
      .def("total_mass_kg", &TricycleParams::total_mass_kg, "frame and three wheels, kg")
      .def("validate", &TricycleParams::validate, "one message per invalid field; empty when valid");

  // States, inputs, outputs.
  py::class_<PlanarState>(m, "State", "A plant's state at the start of a control period (world frame T, Q).")
      .def(py::init<>())
      .def_readwrite("position_m", &PlanarState::position_m, "CM position (T, Q), m")
      .def_readwrite("heading_rad", &PlanarState::heading_rad, "theta: body x axis from the world T axis")
      .def_readwrite("velocity_mps", &PlanarState::velocity_mps, "CM velocity (V_T, V_Q), m/s")
      .def_readwrite("yaw_rate_radps", &PlanarState::yaw_rate_radps, "theta-dot, rad/s")
      .def_readwrite("steer_rad", &PlanarState::steer_rad, "delta: front wheel from the body x axis")
      .def_readwrite("steer_rate_radps", &PlanarState::steer_rate_radps, "delta-dot, rad/s")
      .def_readwrite("wheel_rate_radps", &PlanarState::wheel_rate_radps, "omega_1 (front), omega_2, omega_3 (rear)")
      .def("body_velocity_mps", &PlanarState::body_velocity_mps, "CM velocity in the body frame (v_x, v_y), m/s")
      .def("__repr__", [](const PlanarState& s) {
        std::ostringstream o;
        o.precision(17);
        o << "State(position_m=[" << s.position_m.x() << ", " << s.position_m.y() << "], heading_rad=" << s.heading_rad
          << ", steer_rad=" << s.steer_rad << ")";
        return o.str();
      });

  py::class_<WheelForces>(m, "WheelForces",
                          "F (wheel on frame at its axle) and G (ground on wheel), index 0 front (wheel frame), "
                          "1 and 2 rear (body frame), N.")
      .def(py::init<>())
      .def_readwrite("reaction_N", &WheelForces::reaction_N)
      .def_readwrite("friction_N", &WheelForces::friction_N);

  py::class_<SensedPoint>(m, "SensedPoint", "A sensed obstacle surface point.")
      .def(py::init<>())
      .def_readwrite("point_m", &SensedPoint::point_m, "world frame, m")
      .def_readwrite("range_m", &SensedPoint::range_m, "distance from the CM, m")
      .def_readwrite("obstacle_index", &SensedPoint::obstacle_index, "scene obstacle, -1 if unknown");

  py::class_<WheelKinematics>(m, "WheelKinematics", "Block A's output (eqs. 3.34-3.38).")
      .def_readonly("omega1_radps", &WheelKinematics::omega1_radps)
      .def_readonly("omega2_radps", &WheelKinematics::omega2_radps)
      .def_readonly("omega3_radps", &WheelKinematics::omega3_radps)
      .def_readonly("yaw_rate_radps", &WheelKinematics::yaw_rate_radps)
      .def_readonly("steer_rad", &WheelKinematics::steer_rad);

  py::class_<BodyTwist>(m, "BodyTwist", "Block D's output: body-frame CM velocity and yaw rate.")
      .def_readonly("velocity_mps", &BodyTwist::velocity_mps)
      .def_readonly("yaw_rate_radps", &BodyTwist::yaw_rate_radps);

  py::class_<ThesisInverseDynamicsOutput>(m, "BlockBResult", "Block B's output (eqs. 3.56-3.58).")
      .def_readonly("drive_torque_Nm", &ThesisInverseDynamicsOutput::drive_torque_Nm, "tau_1, eq. 3.57")
      .def_readonly("forces", &ThesisInverseDynamicsOutput::forces, "F (eq. 3.56) and G (eq. 3.58)")
      .def_readonly("solved", &ThesisInverseDynamicsOutput::solved, "False when eq. 3.56 is singular");

  py::class_<ThesisAccelerations>(m, "BlockCResult", "Block C's output (eqs. 3.46-3.54).")
      .def_readonly("accel_body_mps2", &ThesisAccelerations::accel_body_mps2, "a_x, a_y")
      .def_readonly("yaw_accel_radps2", &ThesisAccelerations::yaw_accel_radps2, "theta-double-dot, eq. 3.48")
      .def_readonly("wheel_accel_radps2", &ThesisAccelerations::wheel_accel_radps2, "omega-dot_1..3");

  py::class_<Actuation>(m, "Actuation", "The two actuator inputs.")
      .def(py::init<>())
      .def_readwrite("drive_torque_Nm", &Actuation::drive_torque_Nm, "tau_1 on the front axle")
      .def_readwrite("steer_cmd_rad", &Actuation::steer_cmd_rad, "delta_r, the steering servo's set point");

  py::class_<ControlOutput>(m, "ControlOutput",
                            "What a controller hands a plant for one period: the actuation and, from trike's "
                            "controller, its intermediate quantities.")
      .def(py::init<>())
      .def_readwrite("actuation", &ControlOutput::actuation)
      .def_readwrite("open_loop", &ControlOutput::open_loop,
                     "True when only the actuation is meaningful (as a command file replays)")
      .def_readonly("attraction_accel_world_mps2", &ControlOutput::attraction_accel_world_mps2, "eq. 4.1 term")
      .def_readonly("repulsion_accel_world_mps2", &ControlOutput::repulsion_accel_world_mps2, "F_r / M")
      .def_readonly("accel_cmd_world_mps2", &ControlOutput::accel_cmd_world_mps2, "A_T, A_Q")
      .def_readonly("accel_cmd_body_mps2", &ControlOutput::accel_cmd_body_mps2, "a_x, a_y")
      .def_readonly("block_a", &ControlOutput::block_a)
      .def_readonly("block_b", &ControlOutput::block_b)
      .def_readonly("has_obstacle", &ControlOutput::has_obstacle)
      .def_readonly("nearest_obstacle", &ControlOutput::nearest_obstacle);

  py::class_<ContactOutputs>(m, "ContactOutputs", "Wheel-ground contact of a plant that simulates it (Bullet).")
      .def_readonly("normal_force_N", &ContactOutputs::normal_force_N, "ground normal force per wheel, period average")
      .def_readonly("slip_mps", &ContactOutputs::slip_mps, "contact slip per wheel (longitudinal, lateral), m/s")
      .def_readonly("wheel_angle_rad", &ContactOutputs::wheel_angle_rad, "wheel spin angles")
      .def_readonly("accel_realized_world_mps2", &ContactOutputs::accel_realized_world_mps2,
                    "CM acceleration realised over the period, world frame")
      .def_readonly("cm_height_m", &ContactOutputs::cm_height_m)
      .def_readonly("roll_rad", &ContactOutputs::roll_rad)
      .def_readonly("pitch_rad", &ContactOutputs::pitch_rad);

  py::class_<EnergyAudit>(m, "EnergyAudit", "The energy audit of a plant that integrates one (exact).")
      .def_readonly("kinetic_energy_J", &EnergyAudit::kinetic_energy_J)
      .def_readonly("steer_torque_Nm", &EnergyAudit::steer_torque_Nm, "tau_s at the end of the period")
      .def_readonly("drive_work_J", &EnergyAudit::drive_work_J, "integral of tau_1 omega_1 since the start")
      .def_readonly("steer_work_J", &EnergyAudit::steer_work_J, "integral of tau_s delta-dot since the start");

  py::class_<StepReport>(m, "StepReport", "What happened during one control period.")
      .def_readonly("applied_drive_torque_Nm", &StepReport::applied_drive_torque_Nm, "tau_1 the plant applied")
      .def_readonly("forces", &StepReport::forces, "the plant's own F, G, when it models them (else None)")
      .def_readonly("contact", &StepReport::contact, "contact forces and slip, when the plant simulates contact")
      .def_readonly("energy", &StepReport::energy, "the energy audit, when the plant integrates one");

  // Scenes.
  py::class_<PyScene>(m, "Scene", "A scene: everything one run needs (keys in scenes/README.md).")
      .def_static("load", &load, py::arg("path"),
                  "Loads and checks a scene file; bad input raises InputError naming file:line:col and key.")
      .def_static("from_toml", &from_toml, py::arg("text"), py::arg("source") = "<string>",
                  "Loads a scene from TOML text; `source` names it in messages.")
      .def("set", &set_key, py::arg("key"), py::arg("value"),
           "Sets a key by its dotted path, as a sweep axis names it (\"controller.stiffness_N_per_m\", "
           "\"obstacles[0].radius_m\"); the scene is checked again by the loader.")
      .def("get", &get_key, py::arg("key"), "The resolved value of a key by its dotted path.")
      .def("copy", [](const PyScene& s) { return s; }, "An independent copy.")
      .def("__copy__", [](const PyScene& s) { return s; })
      .def("__deepcopy__", [](const PyScene& s, py::dict) { return s; }, py::arg("memo"))
      .def(py::pickle(
          // The scene's own TOML (with the keys set on it) and its source: a
          // process pool gets the scene back as the loader resolves it.
          [](const PyScene& s) {
            std::ostringstream text;
            text << s.table << "\n";
            return py::make_tuple(text.str(), s.scene.source_path);
          },
          [](const py::tuple& t) {
            if (t.size() != 2) throw py::value_error("Scene: bad pickled state");
            PyScene s = from_toml(t[0].cast<std::string>(), t[1].cast<std::string>());
            s.scene.source_path = t[1].cast<std::string>();
            return s;
          }))
      .def("to_toml", [](const PyScene& s) { return scene_to_toml(s.scene); },
           "The resolved scene as TOML (what a run writes as scene.toml).")
      .def_property_readonly("name", [](const PyScene& s) { return s.scene.name; })
      .def_property_readonly("source_path", [](const PyScene& s) { return s.scene.source_path; })
      .def_property_readonly("robot", [](const PyScene& s) { return s.scene.robot; }, "a copy of the [robot] parameters")
      .def_property_readonly("control_period_s", [](const PyScene& s) { return s.scene.control_period_s; })
      .def_property_readonly("duration_s", [](const PyScene& s) { return s.scene.duration_s; })
      .def("__repr__", [](const PyScene& s) {
        return "<trike.Scene '" + s.scene.name + "' from " + scene_label(s.scene) + ">";
      });

  py::class_<PyRun, std::shared_ptr<PyRun>>(m, "Run", "One closed-loop run's results.")
      .def_property_readonly("trajectory", &trajectory,
                             "dict: trajectory.csv's column name -> NumPy array (NaN where the CSV cell is empty)")
      .def_property_readonly("summary", [](const PyRun& r) { return json_to_py(r.summary()); },
                             "dict: what summary.json holds")
      .def_property_readonly("plant", [](const PyRun& r) { return r.plant; })
      .def_property_readonly("outcome", [](const PyRun& r) { return to_string(r.result.summary.outcome); })
      .def_property_readonly("scene", [](const PyRun& r) { return PyScene{r.scene, toml::parse(scene_to_toml(r.scene))}; })
      .def(
          "write", [](const PyRun& r, const std::string& dir) { write_run_dir(dir, r.scene, r.result, r.settings); },
          py::arg("dir"), "Writes DIR/trajectory.csv, summary.json and scene.toml, as `trike run` does.")
      .def("__len__", [](const PyRun& r) { return r.result.rows.size(); })
      .def("__repr__", [](const PyRun& r) {
        return "<trike.Run '" + r.scene.name + "' on " + r.plant + ": " + to_string(r.result.summary.outcome) + ", " +
               std::to_string(r.result.rows.size()) + " rows>";
      });

  m.def("run", &run, py::arg("scene"), py::arg("plant") = "thesis",
        "Runs the scene closed loop with the thesis controller on a plant (thesis, exact, bullet), as `trike run`; "
        "the GIL is released during the run.");
  m.def("plant_names", &plant_names, "Names of the plants.");
  m.def("compare", &compare, py::arg("scene"), py::arg("plants") = std::vector<std::string>{"thesis", "exact", "bullet"},
        "Runs the scene on each plant and returns what `trike compare` writes as compare.json (a dict).");

  // Stepping a plant from Python.
  py::class_<PyPlant>(m, "Plant", "A plant at the scene's start pose, stepped period by period from Python.")
      .def(py::init<const PyScene&, const std::string&>(), py::arg("scene"), py::arg("plant"))
      .def_property_readonly("name", [](const PyPlant& p) { return p.plant->name(); })
      .def_property_readonly("t_s", [](const PyPlant& p) { return p.t_s; }, "simulated time, s")
      .def_property_readonly("steps", [](const PyPlant& p) { return p.steps; }, "advance() calls")
      .def_property_readonly("control_period_s", [](const PyPlant& p) { return p.scene.control_period_s; })
      .def("state", [](const PyPlant& p) { return p.plant->state(); }, "The state at the start of the next period.")
      .def(
          "sense", [](PyPlant& p) { return p.sensor->sense(p.plant->state()); },
          "The scene's sensor on the current state: nearest surface point per obstacle in range.")
      .def(
          "advance",
          [](PyPlant& p, double drive_torque_Nm, double steer_cmd_rad, std::optional<double> dt_s) {
            return p.advance(open_loop(drive_torque_Nm, steer_cmd_rad), dt_s);
          },
          py::arg("drive_torque_Nm"), py::arg("steer_cmd_rad"), py::arg("dt_s") = py::none(),
          "Advances one control period (dt_s, default the scene's) under an actuation, as a command file "
          "drives a plant open loop. Raises NumericalFault when the state stops being finite.")
      .def(
          "advance", [](PyPlant& p, const ControlOutput& u, std::optional<double> dt_s) { return p.advance(u, dt_s); },
          py::arg("control"), py::arg("dt_s") = py::none(), "Advances one period under a ControlOutput.");

  py::class_<ThesisController>(m, "Controller", "The thesis controller configured from a scene.")
      .def(py::init([](const PyScene& s) { return make_controller(s.scene); }), py::arg("scene"))
      .def("reset", &ThesisController::reset, "Forgets the previous commanded acceleration.")
      .def("update", &ThesisController::update, py::arg("state"), py::arg("obstacle_points"),
           "One control period: measured state and sensed points in, ControlOutput out.");

  // Blocks A-D, single states.
  m.def(
      "_block_a", [](const TricycleParams& p, double v_x, double v_y) { return inverse_kinematics(p, Vec2(v_x, v_y)); },
      py::arg("robot"), py::arg("v_x_mps"), py::arg("v_y_mps"));
  m.def(
      "_block_b",
      [](const TricycleParams& p, double a_x, double a_y, double omega2, double yaw_rate, double steer, double f_ext,
         double alpha) {
        return thesis_inverse_dynamics(p, ThesisInverseDynamicsInput{Vec2(a_x, a_y), omega2, yaw_rate, steer},
                                       ExternalForce{f_ext, alpha});
      },
      py::arg("robot"), py::arg("accel_x_mps2"), py::arg("accel_y_mps2"), py::arg("omega2_radps"),
      py::arg("yaw_rate_radps"), py::arg("steer_rad"), py::arg("external_force_N"), py::arg("external_angle_rad"));
  m.def(
      "_block_c",
      [](const TricycleParams& p, double tau, const WheelForces& forces, double steer, double f_ext, double alpha) {
        return thesis_forward_dynamics(p, tau, forces, steer, ExternalForce{f_ext, alpha});
      },
      py::arg("robot"), py::arg("drive_torque_Nm"), py::arg("forces"), py::arg("steer_rad"),
      py::arg("external_force_N"), py::arg("external_angle_rad"));
  m.def("_block_d", &forward_kinematics_block_d, py::arg("robot"), py::arg("omega1_radps"), py::arg("omega2_radps"),
        py::arg("omega3_radps"), py::arg("steer_rad"));
  // Blocks A-D over 1-D arrays of equal length.
  m.def("_block_a_many", &block_a_many);
  m.def("_block_b_many", &block_b_many);
  m.def("_block_c_many", &block_c_many);
  m.def("_block_d_many", &block_d_many);
}
