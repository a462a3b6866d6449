#include "learning/trainer.h"

#include <chrono>
#include <cmath>

namespace crawlerlab {

namespace {
double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
// The run's only generator: Q initialisation and exploration, in the order they happen.
constexpr std::uint64_t kTrainStream = 0;
}  // namespace

Trainer::Trainer(const TrainParams& p)
    : p_(p), crawler_(p.crawler), rng_(derive_seed(p.seed, kTrainStream)) {
  arch_ = make_architecture(p.spec());
  learner_ = std::make_unique<QLearner>(*arch_, p.gamma);
  epsilon_ = p.schedule.epsilon();
  alpha_ = p.schedule.alpha();
  steps_per_episode_ = p.steps_per_episode;
  start_attempt();
}

Trainer::~Trainer() = default;

void Trainer::start_attempt() {
  learner_->unfreeze_all();
  learner_->randomize(rng_);
  episode_ = 0;
  g_.assign(arch_->tables().size(), {});
}

void Trainer::start_exploration() {
  phase_ = TrainPhase::exploration;
  episode_ = 0;
  policies_.add(greedy_policy(*learner_), 0);
  // Every agent explores again, frozen or not; the crawler restarts once (MODEL.md 6).
  learner_->unfreeze_all();
  crawler_.reset();
}

CurveRow Trainer::episode_row(double epsilon, double alpha, long long steps) const {
  CurveRow r;
  r.phase = phase_;
  r.attempt = attempt_;
  r.episode = episode_;
  r.steps = steps;
  r.epsilon = epsilon;
  r.alpha = alpha;
  for (const auto& t : learner_->tables()) r.g.push_back(t.mean_max());
  return r;
}

bool Trainer::checkpointable() const { return crawler_.step_count() % Cpg::kResync == 0; }

double Trainer::steps_left_at_best() const {
  double left = 0;
  if (phase_ == TrainPhase::training)
    left += static_cast<double>(std::max(0, p_.plateau.start - episode_)) * static_cast<double>(steps_per_episode_);
  const int expl_left = phase_ == TrainPhase::training ? p_.exploration_episodes
                      : phase_ == TrainPhase::exploration ? p_.exploration_episodes - episode_
                                                          : 0;
  return left + static_cast<double>(expl_left) * static_cast<double>(p_.exploration_steps);
}

void Trainer::train_steps(long long steps) {
  const double t0 = now_seconds();
  learner_->train(crawler_, rng_, steps);
  learning_steps_ += steps;
  learning_seconds_ += now_seconds() - t0;
}

EpisodeReport Trainer::advance() {
  EpisodeReport report;
  const int tables = static_cast<int>(arch_->tables().size());
  report.tables = tables;
  if (phase_ == TrainPhase::training) {
    const int e = episode_ + 1;
    const double eps = epsilon_.at(e), alpha = alpha_.at(e);
    learner_->set_rates(alpha, eps);
    train_steps(steps_per_episode_);
    episode_ = e;
    curve_.push_back(episode_row(eps, alpha, steps_per_episode_));
    for (int k = 0; k < tables; ++k) g_[static_cast<size_t>(k)].push_back(curve_.back().g[static_cast<size_t>(k)]);

    bool converged = true;
    if (p_.arch == ArchKind::distributed) {
      // Each agent alone: a converged agent stops learning; done when all have.
      for (int k = 0; k < tables; ++k)
        if (!learner_->frozen(k) && at_plateau(g_[static_cast<size_t>(k)], p_.plateau)) learner_->freeze(k);
      for (int k = 0; k < tables; ++k) converged = converged && learner_->frozen(k);
    } else {
      // One plateau for the whole architecture: every table at once.
      for (int k = 0; k < tables; ++k) converged = converged && at_plateau(g_[static_cast<size_t>(k)], p_.plateau);
    }
    // As the episode ended, before a new attempt or exploration unfreezes.
    for (int k = 0; k < tables; ++k) report.frozen_tables += learner_->frozen(k);
    if (converged) {
      converged_episode_ = e;
      start_exploration();
    } else if (e >= p_.max_episodes) {
      if (attempt_ < p_.max_attempts) {
        ++attempt_;
        steps_per_episode_ += p_.retry_extra_steps;
        start_attempt();
      } else {
        start_exploration();  // no plateau in any attempt: explore the last one anyway
      }
    }
  } else if (phase_ == TrainPhase::exploration) {
    learner_->set_rates(p_.exploration_alpha, p_.exploration_epsilon);
    train_steps(p_.exploration_steps);
    ++episode_;
    curve_.push_back(episode_row(p_.exploration_epsilon, p_.exploration_alpha, p_.exploration_steps));
    policies_.add(greedy_policy(*learner_), episode_);
  } else {
    return report;  // done: nothing left to play
  }
  report.row = &curve_.back();
  if (phase_ == TrainPhase::exploration && episode_ >= p_.exploration_episodes) {
    const double t0 = now_seconds();
    EvalOptions eo;
    eo.steps = p_.eval_steps;
    policies_.evaluate_all(p_.crawler, eo);
    eval_seconds_ = now_seconds() - t0;
    phase_ = TrainPhase::done;
    report.finished = true;
  }
  return report;
}

// State ------------------------------------------------------------------------------------

std::vector<std::span<const double>> Trainer::save(BinaryWriter& w) const {
  w.put<int>(static_cast<int>(phase_));
  w.put<int>(attempt_);
  w.put<int>(episode_);
  w.put<int>(converged_episode_);
  w.put<long long>(steps_per_episode_);
  w.put<long long>(learning_steps_);
  w.put<double>(learning_seconds_);
  for (int i = 0; i < 4; ++i) w.put<std::uint64_t>(rng_.state()[i]);
  w.put_vector(std::vector<double>(crawler_.positions().begin(), crawler_.positions().end()));
  w.put_vector(std::vector<double>(crawler_.velocities().begin(), crawler_.velocities().end()));
  w.put_vector(std::vector<std::uint8_t>(crawler_.spring_bits().begin(), crawler_.spring_bits().end()));
  w.put<double>(crawler_.time());
  w.put<long long>(crawler_.step_count());
  std::vector<std::uint8_t> frozen;
  for (size_t k = 0; k < learner_->tables().size(); ++k) frozen.push_back(learner_->frozen(static_cast<int>(k)));
  w.put_vector(frozen);
  w.put<std::uint64_t>(g_.size());
  for (const auto& g : g_) w.put_vector(g);
  w.put<std::uint64_t>(curve_.size());
  for (const auto& r : curve_) {
    w.put<int>(static_cast<int>(r.phase));
    w.put<int>(r.attempt);
    w.put<int>(r.episode);
    w.put<long long>(r.steps);
    w.put<double>(r.epsilon);
    w.put<double>(r.alpha);
    w.put_vector(r.g);
  }
  w.put<std::uint64_t>(policies_.policies().size());
  for (const auto& s : policies_.policies()) {
    w.put<int>(s.multiplicity);
    w.put<int>(s.first_episode);
    w.put<double>(s.velocity);
    w.put_vector(flatten(s.policy));
  }
  // Q tables last: the bulk of the bytes, streamed by the writer rather than copied here.
  std::vector<std::span<const double>> tables;
  for (const auto& t : learner_->tables()) tables.push_back(t.values());
  return tables;
}

void Trainer::load(BinaryReader& r) {
  const int phase = r.get<int>();
  if (phase != static_cast<int>(TrainPhase::training) && phase != static_cast<int>(TrainPhase::exploration))
    r.fail("corrupt checkpoint (phase " + std::to_string(phase) + ")");
  phase_ = static_cast<TrainPhase>(phase);
  attempt_ = r.get<int>();
  episode_ = r.get<int>();
  converged_episode_ = r.get<int>();
  steps_per_episode_ = r.get<long long>();
  learning_steps_ = r.get<long long>();
  learning_seconds_ = r.get<double>();
  if (attempt_ < 1 || attempt_ > p_.max_attempts || episode_ < 0 ||
      episode_ > (phase_ == TrainPhase::training ? p_.max_episodes : p_.exploration_episodes) ||
      steps_per_episode_ < 1 || learning_steps_ < 0 ||
      steps_per_episode_ != p_.steps_per_episode + (attempt_ - 1) * p_.retry_extra_steps)  // else a retry overflows
    r.fail("corrupt checkpoint (counters out of range)");
  std::uint64_t s[4];
  for (auto& v : s) v = r.get<std::uint64_t>();
  rng_.set_state(s);
  const auto x = r.get_vector<double>();
  const auto v = r.get_vector<double>();
  const auto bits = r.get_vector<std::uint8_t>();
  const double t = r.get<double>();
  const long long steps = r.get<long long>();
  if (x.size() != static_cast<size_t>(crawler_.suckers()) || v.size() != x.size() ||
      bits.size() != static_cast<size_t>(crawler_.springs()))
    r.fail("crawler state of the wrong size");
  crawler_.restore(x, v, bits, t, steps);
  const auto frozen = r.get_vector<std::uint8_t>();
  if (frozen.size() != learner_->tables().size()) r.fail("wrong number of tables");
  learner_->unfreeze_all();
  for (size_t k = 0; k < frozen.size(); ++k)
    if (frozen[k]) learner_->freeze(static_cast<int>(k));
  g_.resize(r.get<std::uint64_t>());
  if (g_.size() != learner_->tables().size()) r.fail("wrong number of G curves");
  for (auto& g : g_) g = r.get_vector<double>();
  const auto rows = r.get<std::uint64_t>();
  if (rows > r.remaining()) r.fail("truncated checkpoint");
  curve_.resize(rows);
  for (auto& row : curve_) {
    row.phase = static_cast<TrainPhase>(r.get<int>());
    row.attempt = r.get<int>();
    row.episode = r.get<int>();
    row.steps = r.get<long long>();
    row.epsilon = r.get<double>();
    row.alpha = r.get<double>();
    row.g = r.get_vector<double>();
  }
  const auto n = r.get<std::uint64_t>();
  if (n > r.remaining()) r.fail("truncated checkpoint");
  for (std::uint64_t i = 0; i < n; ++i) {
    StoredPolicy sp;
    sp.multiplicity = r.get<int>();
    sp.first_episode = r.get<int>();
    sp.velocity = r.get<double>();
    try {
      sp.policy = unflatten(arch_->spec(), r.get_vector<std::int32_t>());
    } catch (const std::invalid_argument& e) {
      r.fail(e.what());
    }
    policies_.add_stored(sp);
  }
  if (phase_ == TrainPhase::exploration && policies_.policies().empty()) r.fail("corrupt checkpoint (no policies)");
  for (auto& table : learner_->tables()) {
    std::vector<double> q(static_cast<size_t>(table.states()) * table.actions());
    r.get_raw(q.data(), q.size() * sizeof(double));
    for (double value : q)
      if (!std::isfinite(value)) r.fail("corrupt checkpoint (a Q value is not finite)");
    table.assign(q);
  }
  r.expect_end();
}

}  // namespace crawlerlab
