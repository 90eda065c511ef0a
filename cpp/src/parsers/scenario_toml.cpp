#include "ndacatch/parsers/scenario_toml.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <stdexcept>

namespace ndacatch {
namespace {

[[noreturn]] void fail(const std::string& key, const std::string& what) {
  throw std::invalid_argument("scenario: " + key + ": " + what);
}

// Reads a table, remembering which keys were used so the rest are errors.
class Reader {
 public:
  Reader(const toml::table* t, std::string prefix) : t_(t), prefix_(std::move(prefix)) {}

  Reader sub(const std::string& key) {
    used_.insert(key);
    if (!t_) return Reader(nullptr, path(key));
    const toml::node* n = t_->get(key);
    if (!n) return Reader(nullptr, path(key));
    if (!n->is_table()) fail(path(key), "must be a table");
    return Reader(n->as_table(), path(key));
  }
  void number(const std::string& key, double& out) {
    if (const toml::node* n = find(key)) {
      if (n->is_integer()) out = static_cast<double>(n->as_integer()->get());
      else if (n->is_floating_point()) out = n->as_floating_point()->get();
      else fail(path(key), "must be a number");
      if (!std::isfinite(out)) fail(path(key), "must be finite");
    }
  }
  void integer(const std::string& key, int& out) {
    if (const toml::node* n = find(key)) {
      if (!n->is_integer()) fail(path(key), "must be an integer");
      const std::int64_t v = n->as_integer()->get();
      // Checked before narrowing: 4294967552 would otherwise wrap to 256.
      if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
        fail(path(key), "integer out of range");
      out = static_cast<int>(v);
    }
  }
  void flag(const std::string& key, bool& out) {
    if (const toml::node* n = find(key)) {
      if (!n->is_boolean()) fail(path(key), "must be true or false");
      out = n->as_boolean()->get();
    }
  }
  void text(const std::string& key, std::string& out) {
    if (const toml::node* n = find(key)) {
      if (!n->is_string()) fail(path(key), "must be a string");
      out = n->as_string()->get();
    }
  }
  void vec3(const std::string& key, Eigen::Vector3d& out) {
    if (const toml::node* n = find(key)) {
      const toml::array* a = n->as_array();
      if (!a || a->size() != 3) fail(path(key), "must be an array of 3 numbers");
      for (std::size_t i = 0; i < 3; ++i) {
        const auto v = (*a)[i].value<double>();
        if (!v || !std::isfinite(*v)) fail(path(key), "must be an array of 3 finite numbers");
        out(static_cast<Eigen::Index>(i)) = *v;
      }
    }
  }
  void texts(const std::string& key, std::vector<std::string>& out) {
    if (const toml::node* n = find(key)) {
      const toml::array* a = n->as_array();
      if (!a) fail(path(key), "must be an array of strings");
      out.clear();
      for (std::size_t i = 0; i < a->size(); ++i) {
        const auto v = (*a)[i].value<std::string>();
        if (!v) fail(path(key), "must be an array of strings");
        out.push_back(*v);
      }
    }
  }
  // An array of tables, e.g. [[camera.occluders]].
  std::vector<Reader> tables(const std::string& key) {
    std::vector<Reader> out;
    const toml::node* n = find(key);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) fail(path(key), "must be an array of tables ([[" + path(key) + "]])");
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::table* t = (*a)[i].as_table();
      if (!t) fail(path(key), "must be an array of tables");
      out.emplace_back(t, path(key) + "[" + std::to_string(i) + "]");
    }
    return out;
  }
  // Every key of this table must have been read.
  void finish() const {
    if (!t_) return;
    for (const auto& [k, v] : *t_)
      if (!used_.count(std::string(k.str()))) fail(path(std::string(k.str())), "unknown key");
  }

 private:
  std::string path(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }
  const toml::node* find(const std::string& key) {
    used_.insert(key);
    return t_ ? t_->get(key) : nullptr;
  }
  const toml::table* t_;
  std::string prefix_;
  std::set<std::string> used_;
};

void read_world(Reader& r, WorldOptions& w) {
  Reader ball = r.sub("ball");
  BallParams& b = w.ball;
  ball.number("radius", b.radius);
  ball.number("mass", b.mass);
  ball.number("restitution", b.restitution);
  ball.number("friction", b.friction);
  ball.number("rolling_friction", b.rolling_friction);
  ball.number("spinning_friction", b.spinning_friction);
  ball.number("inertia_factor", b.inertia_factor);
  ball.finish();

  Reader contact = r.sub("contact");
  contact.number("fingertip_restitution", w.contact.fingertip.restitution);
  contact.number("fingertip_friction", w.contact.fingertip.friction);
  contact.number("link_restitution", w.contact.link.restitution);
  contact.number("link_friction", w.contact.link.friction);
  contact.flag("rolling_friction", w.contact.fingertip.rolling_friction);  // one switch for both surfaces
  w.contact.link.rolling_friction = w.contact.fingertip.rolling_friction;
  contact.finish();

  Reader air = r.sub("air");
  air.number("density", w.air.density);
  air.number("drag_coefficient", w.air.drag_coefficient);
  air.number("lift_slope", w.air.lift_slope);
  air.number("lift_max", w.air.lift_max);
  air.finish();

  Reader table = r.sub("table");
  TableParams& t = w.table;
  table.number("top_z", t.top_z);
  table.number("x_min", t.x_min);
  table.number("x_max", t.x_max);
  table.number("y_half", t.y_half);
  table.number("restitution", t.restitution);
  table.number("friction", t.friction);
  table.number("backdrop_y", t.backdrop_y);
  table.finish();

  Reader rel = r.sub("release");
  rel.vec3("position", w.release.position);
  rel.vec3("velocity", w.release.velocity);
  rel.vec3("spin", w.release.spin);
  rel.finish();
}

// [motor]: the drives behind the joints, one table per joint group; [arm]:
// the stages' masses as built and their structural mode. Both off unless enabled = true.
void read_actuators(Reader& r, WorldOptions& w) {
  Reader motor = r.sub("motor");
  motor.flag("enabled", w.motor.enabled);
  motor.number("velocity_loop_hz", w.motor.velocity_loop_hz);
  MotorOptions& m = w.motor;
  for (auto [name, p] : {std::pair<const char*, MotorParams*>{"joint1", &m.joint1}, {"joint2", &m.joint2},
                         {"joint3", &m.joint3}, {"arm_y", &m.arm_y}, {"arm_z", &m.arm_z}, {"arm_roll", &m.arm_roll}}) {
    Reader g = motor.sub(name);
    g.number("stall_torque", p->stall_torque);
    g.number("no_load_speed", p->no_load_speed);
    g.number("peak_torque", p->peak_torque);
    g.number("viscous_friction", p->viscous_friction);
    g.number("coulomb_friction", p->coulomb_friction);
    g.finish();
  }
  motor.finish();

  Reader arm = r.sub("arm");
  arm.flag("enabled", w.arm.enabled);
  arm.number("y_added_mass", w.arm.y_added_mass);
  arm.number("z_added_mass", w.arm.z_added_mass);
  arm.number("mode_hz", w.arm.mode_hz);
  arm.number("mode_damping", w.arm.mode_damping);
  arm.flag("input_shaping", w.arm.input_shaping);
  arm.finish();
}

void read_camera(Reader& r, CameraSettings& c) {
  Reader cam = r.sub("camera");
  cam.integer("width", c.width);
  cam.integer("height", c.height);
  cam.number("rate_hz", c.rate_hz);
  cam.number("noise_std", c.noise_std);
  std::string model = c.noise_model == NoiseModel::Independent ? "independent" : "fixed_field";
  cam.text("noise_model", model);
  if (model == "independent") c.noise_model = NoiseModel::Independent;
  else if (model == "fixed_field") c.noise_model = NoiseModel::FixedField;
  else fail("camera.noise_model", "must be \"independent\" or \"fixed_field\", got \"" + model + "\"");
  cam.number("exposure", c.exposure);
  cam.integer("subframes", c.subframes);
  cam.flag("pixel_area", c.pixel_area);
  Reader cal = cam.sub("calibration");
  cal.integer("seed", c.calibration_seed);
  cal.number("focal_std", c.calibration.focal);
  cal.number("principal_point_std", c.calibration.principal_point);
  cal.number("rotation_std", c.calibration.rotation);
  cal.number("translation_std", c.calibration.translation);
  cal.number("k1_std", c.calibration.k1);
  cal.flag("hand_eye", c.hand_eye);
  cal.finish();
  cam.vec3("stereo_eye", c.stereo_eye);
  cam.vec3("stereo_target", c.stereo_target);
  cam.number("stereo_fov_deg", c.stereo_fov_deg);
  for (Reader& o : cam.tables("occluders")) {
    Occluder occ;
    o.vec3("center", occ.center);
    o.vec3("size", occ.size);
    o.number("gray", occ.gray);
    o.finish();
    if ((occ.size.array() <= 0).any()) fail("camera.occluders", "size must be positive");
    c.occluders.push_back(occ);
  }
  cam.finish();
}

// [lines] and [control] (the servo bandwidth is the world's).
void read_control(Reader& r, Scenario& s) {
  Reader lines = r.sub("lines");
  lines.number("x1", s.control.x1);
  lines.number("x2", s.control.x2);
  lines.number("x3", s.planner.x_c);
  lines.finish();

  Reader ctl = r.sub("control");
  ctl.number("rate_hz", s.control.rate_hz);
  ctl.integer("latency_ticks", s.control.latency_ticks);
  ctl.number("preshape_open_deg", s.control.preshape_open_deg);
  ctl.number("close_lead", s.control.close_lead);
  ctl.number("squeeze_deg", s.control.squeeze_deg);
  ctl.number("squeeze_delay", s.control.squeeze_delay);
  ctl.number("hold_time", s.control.hold_time);
  ctl.number("reach_tolerance", s.control.reach_tolerance);
  ctl.number("servo_bandwidth_hz", s.world.servo.bandwidth_hz);
  ctl.number("close_sigma", s.control.close_sigma);
  ctl.flag("replan_while_closing", s.control.replan_while_closing);
  ctl.number("grasp_margin", s.control.grasp_margin);
  ctl.number("catch_bandwidth_hz", s.control.catch_bandwidth_hz);
  ctl.number("catch_damping_ratio", s.control.catch_damping_ratio);
  ctl.number("catch_impedance_delay", s.control.catch_impedance_delay);
  ctl.number("catch_squeeze_deg", s.control.catch_squeeze_deg);
  ctl.number("arm_aim_offset_y", s.control.arm_aim_offset_y);
  ctl.number("arm_aim_offset_z", s.control.arm_aim_offset_z);
  ctl.flag("catch_impedance_in_predictive", s.control.catch_impedance_in_predictive);
  ctl.finish();
}

void read_perturbations(Reader& r, Perturbations& P) {
  Reader pt = r.sub("perturbations");
  pt.number("lateral_velocity_std", P.lateral_velocity_std);
  pt.number("lateral_velocity_max", P.lateral_velocity_max);
  pt.number("release_position_std", P.release_position_std);
  pt.number("release_speed_std", P.release_speed_std);
  pt.number("release_spin_std", P.release_spin_std);
  pt.number("restitution_std", P.restitution_std);
  pt.number("friction_std", P.friction_std);
  pt.number("hand_restitution_std", P.hand_restitution_std);
  pt.number("hand_friction_std", P.hand_friction_std);
  pt.number("drag_coefficient_std", P.drag_coefficient_std);
  pt.number("lift_std", P.lift_std);
  pt.number("camera_noise_std", P.camera_noise_std);
  pt.number("dropped_frames", P.dropped_frames);
  pt.integer("extra_latency_max", P.extra_latency_max);
  pt.finish();
}

// [planner]: the candidate heights z_c and the lateral rows from their ranges.
void read_planner(Reader& r, Scenario& s) {
  Reader pl = r.sub("planner");
  double z_min = -0.02, z_max = 0.02, z_step = 0.002;
  pl.number("z_min", z_min);
  pl.number("z_max", z_max);
  pl.number("z_step", z_step);
  double y_min = 0.0, y_max = 0.0, y_step = 0.01;  // lateral rows (predictive mode); default only y = 0
  pl.number("y_min", y_min);
  pl.number("y_max", y_max);
  pl.number("y_step", y_step);
  pl.number("offset_limit_deg", s.planner.offset_limit_deg);
  pl.number("standby_open_deg", s.planner.standby_open_deg);
  pl.number("ball_speed_x", s.planner.ball_speed_x);
  pl.finish();
  if (!(z_step > 0) || !(z_max >= z_min)) fail("planner", "needs z_step > 0 and z_max >= z_min");
  // Counts are bounded as doubles before any int conversion: a tiny step
  // would overflow the cast for z and never end the loop for y.
  const double nz = std::floor((z_max - z_min) / z_step + 1e-9) + 1;
  if (!(nz <= 1000)) fail("planner", "more than 1000 candidates");
  s.planner.z_c.clear();
  for (int i = 0; i < static_cast<int>(nz); ++i) s.planner.z_c.push_back(z_min + i * z_step);
  if (!(y_step > 0) || !(y_max >= y_min) || y_min > 0 || y_max < 0)
    fail("planner", "needs y_step > 0 and y_min <= 0 <= y_max");
  const double ny = std::floor((y_max - y_min) / y_step + 1e-9) + 1;
  if (!(ny <= 51)) fail("planner", "more than 50 lateral rows");
  s.lateral_rows.clear();
  for (int k = 0; k < static_cast<int>(ny); ++k) {
    const double y = y_min + k * y_step;
    if (std::abs(y) > 1e-9) s.lateral_rows.push_back(y);
  }
  if (s.lateral_rows.size() > 50) fail("planner", "more than 50 lateral rows");
}

void read_manipulation(Reader& r, ManipulationSettings& m) {
  Reader mp = r.sub("manipulation");
  mp.texts("tasks", m.tasks);
  mp.number("translation", m.translation);
  mp.number("rotation_deg", m.rotation_deg);
  mp.number("budget", m.budget);
  mp.number("tolerance", m.tolerance);
  mp.number("tolerance_deg", m.tolerance_deg);
  mp.number("speed_fraction", m.speed_fraction);
  mp.number("feedback_hz", m.feedback_hz);
  mp.number("squeeze_deg", m.squeeze_deg);
  mp.number("grip_force", m.grip_force);
  mp.number("settle", m.settle);
  mp.texts("grasps", m.grasps);
  mp.flag("one_task_per_trial", m.one_task_per_trial);
  mp.text("sensing", m.sensing);
  mp.finish();
}

Scenario from_table(const toml::table& root) {
  Scenario s;
  Reader r(&root, "");
  r.text("name", s.name);
  std::string mode = to_string(s.mode);
  r.text("mode", mode);
  r.text("hand_urdf", s.hand_urdf);
  r.text("arm_urdf", s.arm_urdf);
  r.number("duration", s.duration);
  read_world(r, s.world);
  read_actuators(r, s.world);
  read_camera(r, s.camera);
  read_control(r, s);
  read_perturbations(r, s.perturbations);
  read_planner(r, s);
  read_manipulation(r, s.manipulation);
  s.planner.ball_radius = s.world.ball.radius;
  s.planner.x2 = s.control.x2;
  r.finish();
  try {
    s.mode = mode_from_string(mode);  // after the keys: an unknown key or a wrong type is reported first
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("scenario: ") + e.what());
  }
  validate(s);
  return s;
}

// A TOML syntax error as invalid_argument naming the source, line and column.
template <class Parse>
Scenario parse_reporting_position(Parse&& parse, const std::string& source) {
  toml::table root;
  try {
    root = parse();
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    throw std::invalid_argument("scenario: " + source + ":" + std::to_string(where.line) + ":" +
                                std::to_string(where.column) + ": " + std::string(e.description()));
  }
  return from_table(root);
}
}  // namespace

Scenario load_scenario_string(const std::string& text, const std::string& source) {
  return parse_reporting_position([&] { return toml::parse(text, source); }, source);
}

Scenario load_scenario_file(const std::string& path) {
  return parse_reporting_position([&] { return toml::parse_file(path); }, path);
}

}  // namespace ndacatch
