// ndacatch_run: timed catching trials without Python.
//
//   ndacatch_run --scenario paper.toml --urdf nda_hand.urdf [--trials N] [--seed S] [--mode M] [--json]
//                [--vision-every-tick] [--whole-frames]
//
// Plans the catching grasps once, runs N trials with seeds S, S+1, ..., and
// prints the outcomes, the per-tick timing of each stage (mean, median and
// p99), the cost of each controller phase (ticks, mean per stage, share of
// the time) and the real-time factor (simulated time / wall time, plan
// excluded), or one JSON object with the same (`real_time_factor` among its
// keys). The real-time factor follows the means, not the medians.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "ndacatch/control/phase_controller.hpp"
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
  TrialOptions trial;  // the sensing levers (TrialOptions), on unless switched off
};

[[noreturn]] void usage(const std::string& why) {
  std::fprintf(stderr,
               "ndacatch_run: %s\nusage: ndacatch_run --scenario FILE --urdf FILE [--arm-urdf FILE] [--trials N] [--seed S] [--mode M] [--json]\n"
               "                    [--vision-every-tick] [--whole-frames]\n"
               "  --vision-every-tick: the cameras run also once the controller reads them no more\n"
               "  --whole-frames: render whole frames, not only the tracker's window\n",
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
    else if (k == "--vision-every-tick") a.trial.skip_unread_vision = false;
    else if (k == "--whole-frames") a.trial.window_render = false;
    else if (k == "-h" || k == "--help") usage("help");
    else usage("unknown argument " + k);
  }
  if (a.scenario.empty() || a.urdf.empty()) usage("--scenario and --urdf are required");
  return a;
}

struct Stat {
  double mean = 0, median = 0, p99 = 0;
};
Stat stat(std::vector<double> v) {
  Stat s;
  if (v.empty()) return s;
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  std::sort(v.begin(), v.end());
  s.median = v[v.size() / 2];
  s.p99 = v[std::min(v.size() - 1, static_cast<std::size_t>(0.99 * v.size()))];
  return s;
}


constexpr const char* kStages[] = {"physics", "render", "track", "control", "total"};

// The stages' per-tick times (and their sum) of the ticks whose phase is
// `phase` (-1: every tick).
std::array<std::vector<double>, 5> stage_columns(const StageTimes& t, int phase) {
  std::array<std::vector<double>, 5> c;
  for (std::size_t i = 0; i < t.physics.size(); ++i) {
    if (phase >= 0 && t.phase[i] != phase) continue;
    const double v[4] = {t.physics[i], t.render[i], t.track[i], t.control[i]};
    for (int k = 0; k < 4; ++k) c[k].push_back(v[k]);
    c[4].push_back(v[0] + v[1] + v[2] + v[3]);
  }
  return c;
}

struct PhaseCost {
  std::size_t ticks = 0;
  double share_ticks = 0, share_time = 0;  // of all ticks, of all timed microseconds
  std::array<Stat, 5> stages;
};

std::array<PhaseCost, kPhaseCount> phase_costs(const StageTimes& t, double total_us) {
  std::array<PhaseCost, kPhaseCount> out;
  for (int p = 0; p < kPhaseCount; ++p) {
    const auto c = stage_columns(t, p);
    PhaseCost& pc = out[p];
    pc.ticks = c[4].size();
    pc.share_ticks = t.physics.empty() ? 0 : static_cast<double>(pc.ticks) / static_cast<double>(t.physics.size());
    pc.share_time = total_us > 0 ? std::accumulate(c[4].begin(), c[4].end(), 0.0) / total_us : 0;
    for (int k = 0; k < 5; ++k) pc.stages[k] = stat(c[k]);
  }
  return out;
}

// Seconds: the plan, the trials' simulated time, their wall time and their
// CPU time (the wall time minus what other processes took of the cores).
struct Totals {
  double plan = 0, plan_cpu = 0, sim = 0, wall = 0, cpu = 0;
};

void print_json(const Args& a, const std::string& name, const Totals& t, const std::map<std::string, int>& outcomes, const std::array<Stat, 5>& st,
                const std::array<PhaseCost, kPhaseCount>& ph) {
  std::printf("{\"scenario\": \"%s\", \"trials\": %d, \"seed\": %llu, \"plan_s\": %.4f, \"plan_cpu_s\": %.4f, \"simulated_s\": %.4f, "
              "\"wall_s\": %.4f, \"cpu_s\": %.4f, \"real_time_factor\": %.3f, \"real_time_factor_cpu\": %.3f, "
              "\"outcomes\": {",
              name.c_str(), a.trials, a.seed, t.plan, t.plan_cpu, t.sim, t.wall, t.cpu, t.sim / t.wall, t.sim / t.cpu);
  bool first = true;
  for (const auto& [k, v] : outcomes) {
    std::printf("%s\"%s\": %d", first ? "" : ", ", k.c_str(), v);
    first = false;
  }
  const auto stages = [](const std::array<Stat, 5>& s) {
    for (int k = 0; k < 5; ++k)
      std::printf("%s\"%s\": {\"mean\": %.3f, \"median\": %.3f, \"p99\": %.3f}", k ? ", " : "", kStages[k], s[k].mean,
                  s[k].median, s[k].p99);
  };
  std::printf("}, \"tick_us\": {");
  stages(st);
  std::printf("}, \"phases\": {");
  for (int p = 0; p < kPhaseCount; ++p) {
    std::printf("%s\"%s\": {\"ticks\": %zu, \"share_ticks\": %.4f, \"share_time\": %.4f, \"tick_us\": {", p ? ", " : "",
                to_string(static_cast<Phase>(p)), ph[p].ticks, ph[p].share_ticks, ph[p].share_time);
    stages(ph[p].stages);
    std::printf("}}");
  }
  std::printf("}}\n");
}

void print_report(const Args& a, const std::string& name, const Totals& t, const std::map<std::string, int>& outcomes,
                  const StageTimes& times) {
  const auto c = stage_columns(times, -1);
  std::array<Stat, 5> st;
  for (int k = 0; k < 5; ++k) st[k] = stat(c[k]);
  const auto ph = phase_costs(times, std::accumulate(c[4].begin(), c[4].end(), 0.0));
  if (a.json) return print_json(a, name, t, outcomes, st, ph);
  std::printf("scenario %s: %d trials from seed %llu (plan %.3f s, once)\n", name.c_str(), a.trials, a.seed, t.plan);
  std::printf("outcomes:");
  for (const auto& [k, v] : outcomes) std::printf(" %s %d", k.c_str(), v);
  std::printf("\n\nper tick (us)     mean    median       p99\n");
  for (int k = 0; k < 5; ++k) std::printf("%-12s %9.2f %9.2f %9.2f\n", kStages[k], st[k].mean, st[k].median, st[k].p99);
  std::printf("\nper phase (mean us per tick)  ticks  time   physics  render   track control   total\n");
  for (int p = 0; p < kPhaseCount; ++p) {
    const auto& s = ph[p].stages;
    std::printf("%-12s %15.1f %% %4.0f %% %8.2f %7.2f %7.2f %7.2f %7.2f\n", to_string(static_cast<Phase>(p)), 100 * ph[p].share_ticks,
                100 * ph[p].share_time, s[0].mean, s[1].mean, s[2].mean, s[3].mean, s[4].mean);
  }
  std::printf("\nsimulated %.2f s in %.2f s: real-time factor %.1fx (%.1fx of CPU time: %.2f s)\n", t.sim, t.wall,
              t.sim / t.wall, t.sim / t.cpu, t.cpu);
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
    const std::clock_t pc0 = std::clock();
    const CatchPlan plan = plan_catch_grasps(hand, planner_options(sc));
    const double plan_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - p0).count();

    std::map<std::string, int> outcomes;  // by name: printed in name order
    StageTimes all;
    Totals tot;
    tot.plan = plan_s;
    tot.plan_cpu = static_cast<double>(std::clock() - pc0) / CLOCKS_PER_SEC;
    TrialOptions opt = a.trial;
    opt.log = false;
    opt.time_stages = true;
    for (int i = 0; i < a.trials; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      const std::clock_t c0 = std::clock();
      const TrialResult r = run_trial(sc, hand, plan, a.seed + static_cast<unsigned long long>(i), opt);
      tot.wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      tot.cpu += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
      tot.sim += r.duration;
      ++outcomes[to_string(r.outcome)];
      for (auto [dst, src] : {std::pair{&all.physics, &r.times.physics}, {&all.render, &r.times.render},
                              {&all.track, &r.times.track}, {&all.control, &r.times.control}})
        dst->insert(dst->end(), src->begin(), src->end());
      all.phase.insert(all.phase.end(), r.times.phase.begin(), r.times.phase.end());
    }
    print_report(a, sc.name, tot, outcomes, all);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ndacatch_run: %s\n", e.what());
    return 1;
  }
  return 0;
}
