// ndacatch_run: timed catching trials without Python.
//
//   ndacatch_run --scenario paper.toml --urdf nda_hand.urdf [--trials N] [--seed S] [--mode M] [--json]
//
// Plans the catching grasps once, runs N trials with seeds S, S+1, ..., and
// prints the outcomes, the per-tick timing of each stage (median and p99) and
// the real-time factor (simulated time / wall time, plan excluded), or one
// JSON object with the same (`real_time_factor` among its keys).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "ndacatch/planning/catch_planner.hpp"
#include "ndacatch/parsers/scenario_toml.hpp"
#include "ndacatch/kinematics/hand_model.hpp"
#include "ndacatch/trial/scenario.hpp"
#include "ndacatch/trial/trial.hpp"
#include "ndacatch/parsers/urdf.hpp"

using namespace ndacatch;

namespace {

struct Args {
  std::string scenario, urdf, arm_urdf;  // arm_urdf: for mode "arm"
  int trials = 10;
  unsigned long long seed = 0;
  bool json = false;
  std::string mode;  // empty: the scenario's
};

[[noreturn]] void usage(const std::string& why) {
  std::fprintf(stderr,
               "ndacatch_run: %s\nusage: ndacatch_run --scenario FILE --urdf FILE [--arm-urdf FILE] [--trials N] [--seed S] [--mode M] [--json]\n",
               why.c_str());
  std::exit(2);
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage("missing value after " + k);
      return argv[++i];
    };
    if (k == "--scenario") a.scenario = value();
    else if (k == "--urdf") a.urdf = value();
    else if (k == "--arm-urdf") a.arm_urdf = value();
    else if (k == "--mode") a.mode = value();
    else if (k == "--trials") {
      const std::string v = value();
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (*end || n < 1 || n > 1000000) usage("--trials must be a positive integer, got " + v);
      a.trials = static_cast<int>(n);
    } else if (k == "--seed") {
      const std::string v = value();
      char* end = nullptr;
      a.seed = std::strtoull(v.c_str(), &end, 10);
      if (*end || v.empty() || v[0] == '-') usage("--seed must be a non-negative integer, got " + v);
    } else if (k == "--json") a.json = true;
    else if (k == "-h" || k == "--help") usage("help");
    else usage("unknown argument " + k);
  }
  if (a.scenario.empty() || a.urdf.empty()) usage("--scenario and --urdf are required");
  return a;
}

struct Stat {
  double median = 0, p99 = 0;
};
Stat stat(std::vector<double> v) {
  Stat s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.median = v[v.size() / 2];
  s.p99 = v[std::min(v.size() - 1, static_cast<std::size_t>(0.99 * v.size()))];
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const Args a = parse(argc, argv);
  try {
    Scenario sc = load_scenario_file(a.scenario);
    if (!a.mode.empty()) sc.mode = mode_from_string(a.mode);
    const std::string hand_path = sc.hand_urdf.empty() ? a.urdf : sc.hand_urdf;
    const std::string arm_path = sc.arm_urdf.empty() ? a.arm_urdf : sc.arm_urdf;
    if (sc.mode == Mode::Arm && arm_path.empty()) usage("mode \"arm\" needs --arm-urdf (or the scenario's arm_urdf)");
    const HandModel hand = sc.mode == Mode::Arm ? load_arm_hand_urdf_files(arm_path, hand_path)
                                            : load_hand_urdf_file(hand_path);
    const auto p0 = std::chrono::steady_clock::now();
    const CatchPlan plan = plan_catch_grasps(hand, planner_options(sc));
    const double plan_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - p0).count();

    std::map<std::string, int> outcomes;  // by name: printed in name order
    StageTimes all;
    double sim = 0, wall = 0;
    TrialOptions opt;
    opt.log = false;
    opt.time_stages = true;
    for (int i = 0; i < a.trials; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      const TrialResult r = run_trial(sc, hand, plan, a.seed + static_cast<unsigned long long>(i), opt);
      wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      sim += r.duration;
      ++outcomes[to_string(r.outcome)];
      for (auto [dst, src] : {std::pair{&all.physics, &r.times.physics}, {&all.render, &r.times.render},
                              {&all.track, &r.times.track}, {&all.control, &r.times.control}})
        dst->insert(dst->end(), src->begin(), src->end());
    }
    const double rtf = sim / wall;
    const Stat ph = stat(all.physics), re = stat(all.render), tr = stat(all.track), co = stat(all.control);
    std::vector<double> tick(all.physics.size());
    for (std::size_t i = 0; i < tick.size(); ++i)
      tick[i] = all.physics[i] + all.render[i] + all.track[i] + all.control[i];
    const Stat tk = stat(tick);
    if (a.json) {
      std::printf("{\"scenario\": \"%s\", \"trials\": %d, \"seed\": %llu, \"plan_s\": %.4f, \"simulated_s\": %.4f, "
                  "\"wall_s\": %.4f, \"real_time_factor\": %.3f, \"outcomes\": {",
                  sc.name.c_str(), a.trials, a.seed, plan_s, sim, wall, rtf);
      bool first = true;
      for (const auto& [k, v] : outcomes) {
        std::printf("%s\"%s\": %d", first ? "" : ", ", k.c_str(), v);
        first = false;
      }
      std::printf("}, \"tick_us\": {");
      const std::pair<const char*, Stat> rows[] = {{"physics", ph}, {"render", re}, {"track", tr}, {"control", co}, {"total", tk}};
      for (std::size_t i = 0; i < 5; ++i)
        std::printf("%s\"%s\": {\"median\": %.3f, \"p99\": %.3f}", i ? ", " : "", rows[i].first, rows[i].second.median,
                    rows[i].second.p99);
      std::printf("}}\n");
    } else {
      std::printf("scenario %s: %d trials from seed %llu (plan %.3f s, once)\n", sc.name.c_str(), a.trials, a.seed, plan_s);
      std::printf("outcomes:");
      for (const auto& [k, v] : outcomes) std::printf(" %s %d", k.c_str(), v);
      std::printf("\n\nper tick (us)   median      p99\n");
      const std::pair<const char*, Stat> rows[] = {{"physics", ph}, {"render", re}, {"track", tr}, {"control", co}, {"total", tk}};
      for (const auto& [name, s] : rows) std::printf("%-12s %9.2f %9.2f\n", name, s.median, s.p99);
      std::printf("\nsimulated %.2f s in %.2f s: real-time factor %.1fx\n", sim, wall, rtf);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ndacatch_run: %s\n", e.what());
    return 1;
  }
  return 0;
}
