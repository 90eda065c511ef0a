#include "ndacatch/control/manipulation_task.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "ndacatch/util/check.hpp"

namespace ndacatch {
namespace {

constexpr const char* kGrasps[] = {"planned", "primary", "poorest"};

// "+x" -> translation along x; "-rz" -> rotation about -z.
ObjectMotion parse_step(const std::string& task, const std::string& step, double translation, double rotation) {
  const auto bad = [&](const std::string& why) {
    throw std::invalid_argument("manipulation.tasks: task \"" + task + "\": step \"" + step + "\" " + why +
                                " (write a sign and an axis: +x, -y, +z, +rx, -ry, +rz)");
  };
  if (step.size() < 2 || (step[0] != '+' && step[0] != '-')) bad("has no sign");
  const double sign = step[0] == '+' ? 1.0 : -1.0;
  const bool rotate = step[1] == 'r';
  const std::string axis = step.substr(rotate ? 2 : 1);
  if (axis.size() != 1 || axis[0] < 'x' || axis[0] > 'z') bad("has no axis x, y or z");
  ObjectMotion m;
  (rotate ? m.rotation : m.translation)(axis[0] - 'x') = sign * (rotate ? rotation : translation);
  return m;
}

}  // namespace

ManipulationTask parse_task(const std::string& spec, double translation, double rotation_rad) {
  ManipulationTask t;
  t.name = spec;
  std::istringstream in(spec);
  std::string step;
  while (in >> step) t.steps.push_back(parse_step(spec, step, translation, rotation_rad));
  if (t.steps.empty()) throw std::invalid_argument("manipulation.tasks: a task is empty (\"" + spec + "\")");
  if (t.steps.size() > 20) throw std::invalid_argument("manipulation.tasks: task \"" + spec + "\" has more than 20 steps");
  return t;
}

std::vector<ManipulationTask> parse_tasks(const ManipulationSettings& s) {
  std::vector<ManipulationTask> out;
  for (const auto& spec : s.tasks) out.push_back(parse_task(spec, s.translation, s.rotation_deg * M_PI / 180.0));
  return out;
}

void validate(const ManipulationSettings& s) {
  if (s.tasks.empty()) throw std::invalid_argument("manipulation.tasks: needs at least one task");
  if (s.tasks.size() > 100) throw std::invalid_argument("manipulation.tasks: at most 100 tasks");
  parse_tasks(s);
  check::in_open_closed(s.translation, 0.0, 0.05, "manipulation.translation");
  check::in_open_closed(s.rotation_deg, 0.0, 90.0, "manipulation.rotation_deg");
  check::in_open_closed(s.budget, 0.0, 10.0, "manipulation.budget");
  check::in_open_closed(s.tolerance, 0.0, 0.05, "manipulation.tolerance");
  check::in_open_closed(s.tolerance_deg, 0.0, 90.0, "manipulation.tolerance_deg");
  check::in_open_closed(s.speed_fraction, 0.0, 1.0, "manipulation.speed_fraction");
  check::in_open_closed(s.feedback_hz, 0.0, 100.0, "manipulation.feedback_hz");
  check::in_closed(s.squeeze_deg, 0.0, 45.0, "manipulation.squeeze_deg");
  check::in_closed(s.grip_force, 0.0, 100.0, "manipulation.grip_force");
  check::in_closed(s.settle, 0.0, 10.0, "manipulation.settle");
  if (s.sensing != "kinematic" && s.sensing != "true")
    throw std::invalid_argument("manipulation.sensing: unknown sensing \"" + s.sensing +
                                "\" (use \"kinematic\" or \"true\")");
  if (s.grasps.empty()) throw std::invalid_argument("manipulation.grasps: needs at least one grasp");
  for (const auto& g : s.grasps) {
    bool known = false;
    for (const char* k : kGrasps) known |= g == k;
    if (!known)
      throw std::invalid_argument("manipulation.grasps: unknown grasp \"" + g +
                                  "\" (use \"planned\", \"primary\" or \"poorest\")");
  }
}

}  // namespace ndacatch
