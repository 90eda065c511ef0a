// N trials of one scenario stepped together by a pool of threads, each on
// its own seed: the C++ half of a vectorised environment. One step() is one
// tick of every trial, with the caller's targets in place of the phase
// controller's (Trial::end_tick), the observations written into the caller's
// array (observation_vector.hpp) and no Python in between.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "ndacatch/trial/trial.hpp"
#include "ndacatch/util/worker_pool.hpp"

namespace ndacatch {

using RowMatrixXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using VectorXb = Eigen::Matrix<bool, Eigen::Dynamic, 1>;
using VectorXu64 = Eigen::Matrix<std::uint64_t, Eigen::Dynamic, 1>;

class TrialBatch {
 public:
  // `size` trials, none started; `threads` in all (the calling thread among
  // them), each trial run with `options` (its logs are never kept). The
  // scenario, hand and plan must outlive the batch (as for Trial).
  TrialBatch(const Scenario& scenario, const HandModel& hand, const CatchPlan& plan, int size, int threads,
             const TrialOptions& options = policy_options());

  // What a policy needs: no logs, and the cameras on every tick.
  static TrialOptions policy_options();

  int size() const { return static_cast<int>(trials_.size()); }
  int threads() const { return pool_.threads(); }
  int observation_size() const;
  int action_size() const;  // n_joints hand targets, then n_arm arm targets

  // For each row i: restart[i] starts trial i anew on seeds[i] and runs
  // the first half of its first tick (its action is ignored); otherwise its
  // action row ends the running tick and, unless that ended the trial, the
  // next tick's first half runs. A row that is neither started nor running
  // (ended, or never started) is an error. Writes each trial's observation
  // into its row of `observations` and -1 (running) or its Outcome into
  // `outcomes`. Every row of actions must be finite.
  void step(const Eigen::Ref<const RowMatrixXd>& actions, const Eigen::Ref<const VectorXb>& restart,
            const Eigen::Ref<const VectorXu64>& seeds, Eigen::Ref<RowMatrixXd> observations,
            Eigen::Ref<Eigen::VectorXi> outcomes);

  // Trial i (null before its first start).
  const Trial* trial(int i) const { return trials_.at(i).get(); }
  Trial* trial(int i) { return trials_.at(i).get(); }

 private:
  void step_one(int i, const Eigen::Ref<const RowMatrixXd>& actions, bool restart, std::uint64_t seed,
                Eigen::Ref<RowMatrixXd> observations, Eigen::Ref<Eigen::VectorXi> outcomes);

  const Scenario& scenario_;
  const HandModel& hand_;
  const CatchPlan& plan_;
  TrialOptions options_;
  std::vector<std::unique_ptr<Trial>> trials_;
  std::vector<int> order_;  // the rows in the order a step hands them out
  WorkerPool pool_;
};

}  // namespace ndacatch
