#include "ndacatch/trial/trial_batch.hpp"

#include <stdexcept>
#include <string>

#include "ndacatch/sim/world.hpp"
#include "ndacatch/trial/observation_vector.hpp"

namespace ndacatch {

namespace {

int checked_size(int size) {
  if (size < 1) throw std::invalid_argument("size must be >= 1, got " + std::to_string(size));
  return size;
}

void check_rows(const char* name, Eigen::Index rows, Eigen::Index cols, Eigen::Index want_rows,
                Eigen::Index want_cols) {
  if (rows != want_rows || cols != want_cols)
    throw std::invalid_argument(std::string(name) + " must be " + std::to_string(want_rows) + " x " +
                                std::to_string(want_cols) + ", got " + std::to_string(rows) + " x " +
                                std::to_string(cols));
}

}  // namespace

TrialBatch::TrialBatch(const Scenario& sc, const HandModel& hand, const CatchPlan& plan, int size, int threads,
                       const TrialOptions& options)
    : scenario_(sc), hand_(hand), plan_(plan), options_(options), trials_(checked_size(size)), pool_(threads) {
  validate(sc);
  options_.log = false;
}

TrialOptions TrialBatch::policy_options() {
  TrialOptions o;
  o.skip_unread_vision = false;  // a policy sees the ball on every tick, whatever the built-in controller reads
  return o;
}

int TrialBatch::observation_size() const { return ndacatch::observation_size(hand_.n_joints(), hand_.n_arm_joints()); }
int TrialBatch::action_size() const { return hand_.n_joints() + hand_.n_arm_joints(); }

void TrialBatch::step(const Eigen::Ref<const RowMatrixXd>& actions, const Eigen::Ref<const VectorXb>& restart,
                      const Eigen::Ref<const VectorXu64>& seeds, Eigen::Ref<RowMatrixXd> observations,
                      Eigen::Ref<Eigen::VectorXi> outcomes) {
  const int n = size();
  check_rows("actions", actions.rows(), actions.cols(), n, action_size());
  check_rows("observations", observations.rows(), observations.cols(), n, observation_size());
  check_rows("outcomes", outcomes.rows(), 1, n, 1);
  if (restart.size() != n || seeds.size() != n)
    throw std::invalid_argument("restart and seeds must have " + std::to_string(n) + " values each, got " +
                                std::to_string(restart.size()) + " and " + std::to_string(seeds.size()));
  for (int i = 0; i < n; ++i) {
    if (restart(i)) continue;
    if (!trials_[i] || trials_[i]->done())
      throw std::invalid_argument("trial " + std::to_string(i) + " is not running: restart it");
    if (!actions.row(i).allFinite()) throw std::invalid_argument("actions row " + std::to_string(i) + " is not finite");
  }
  // Restarts first: a trial's first tick (a new world, the cameras' first
  // whole frames) costs ~20 ordinary ones, and the pool's threads wait for
  // the last task of a step.
  order_.clear();
  for (int pass = 0; pass < 2; ++pass)
    for (int i = 0; i < n; ++i)
      if (restart(i) == (pass == 0)) order_.push_back(i);
  pool_.run(n, [&](int k) {
    const int i = order_[k];
    step_one(i, actions, restart(i), seeds(i), observations, outcomes);
  });
}

void TrialBatch::step_one(int i, const Eigen::Ref<const RowMatrixXd>& actions, bool restart, std::uint64_t seed,
                          Eigen::Ref<RowMatrixXd> observations, Eigen::Ref<Eigen::VectorXi> outcomes) {
  std::unique_ptr<Trial>& trial = trials_[i];
  bool running = true;
  if (restart) {
    trial = std::make_unique<Trial>(scenario_, hand_, plan_, seed, options_);
  } else {
    const int n = hand_.n_joints();
    running = trial->end_tick(actions.row(i).head(n).transpose(), actions.row(i).tail(hand_.n_arm_joints()).transpose());
  }
  if (running) trial->begin_tick();
  auto row = observations.row(i).transpose();  // contiguous: written in place
  write_observation(trial->observation(), trial->world(), row);
  outcomes(i) = running ? -1 : static_cast<int>(trial->result().outcome);
}

}  // namespace ndacatch
