#include "learning/trainer.h"

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "io/clock.h"

namespace crawlerlab {

namespace {
// The run's only generator: Q initialisation and exploration, in the order they happen.
constexpr std::uint64_t kTrainStream = 0;
}  // namespace

Trainer::Trainer(const TrainParams& p)
    : p_(p), crawler_(p.crawler), rng_(derive_seed(p.seed, kTrainStream)) {
  arch_ = make_architecture(p.spec());
  learner_ = std::make_unique<QLearner>(*arch_, p.gamma);
  learner_->set_memory_limit(p.max_table_gb * 1e9);
  epsilon_ = p.schedule.epsilon();
  alpha_ = p.schedule.alpha();
  steps_per_episode_ = p.steps_per_episode;
  start_attempt();
}

Trainer::~Trainer() = default;

void Trainer::start_attempt(bool new_tables) {
  learner_->unfreeze_all();
  if (new_tables) learner_->randomize(rng_, p_.init);
  episode_ = 0;
  g_.assign(arch_->tables().size(), {});
}

void Trainer::start_exploration() {
  phase_ = TrainPhase::exploration;
  episode_ = 0;
  policies_.add(greedy_policy(*learner_), 0);
  // Every agent explores again, frozen or not; the crawler restarts once (docs/model.md,
  // "Training protocol").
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
  const double seconds = now_seconds() - t0;
  learning_steps_ += steps;
  learning_seconds_ += seconds;
  if (phase_ == TrainPhase::exploration) {
    exploration_steps_ += steps;
    exploration_seconds_ += seconds;
  }
}

long long Trainer::peak_rss_bytes() const {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  return std::max(stored_peak_rss_, static_cast<long long>(u.ru_maxrss) * 1024);  // Linux: in KiB
}

bool Trainer::play_episode(long long total, const std::function<bool()>& pause) {
  // About 10 ms of training at the engine's speed: a stop request waits no longer than that.
  constexpr long long kChunk = 256LL * Cpg::kResync;
  while (episode_done_ < total) {
    long long n = total - episode_done_;
    if (pause) {
      // The chunk ends on a step count where the CPG has just re-synchronised: checkpointable.
      const long long at = crawler_.step_count();
      n = std::min(n, (at + kChunk) / Cpg::kResync * Cpg::kResync - at);
    }
    train_steps(n);
    episode_done_ += n;
    if (pause && episode_done_ < total && pause()) return false;
  }
  episode_done_ = 0;
  return true;
}

EpisodeReport Trainer::advance(const std::function<bool()>& pause) {
  EpisodeReport report;
  const int tables = static_cast<int>(arch_->tables().size());
  report.tables = tables;
  if (phase_ == TrainPhase::training) {
    const int e = episode_ + 1;
    const double eps = epsilon_.at(e), alpha = alpha_.at(e);
    learner_->set_rates(alpha, eps);
    if (!play_episode(steps_per_episode_, pause)) {
      for (int k = 0; k < tables; ++k) report.frozen_tables += learner_->frozen(k);
      report.paused = true;
      return report;
    }
    episode_ = e;
    curve_.push_back(episode_row(eps, alpha, steps_per_episode_));
    for (int k = 0; k < tables; ++k) g_[static_cast<size_t>(k)].push_back(curve_.back().g[static_cast<size_t>(k)]);

    bool converged = true;
    if (p_.arch == ArchKind::distributed) {
      // Each agent alone (docs/model.md, "Training protocol"): a converged agent stops learning and plays the next
      // episode greedily, then the floor epsilon (an agent frozen before has had its greedy
      // episode); done when every agent's test passes in this episode, frozen ones included.
      for (int k = 0; k < tables; ++k) {
        const bool pass = at_plateau(g_[static_cast<size_t>(k)], p_.plateau);
        if (learner_->frozen(k)) learner_->freeze(k, p_.schedule.epsilon_end);
        else if (pass) learner_->freeze(k, 0.0);
        converged = converged && pass;
      }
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
        start_attempt(!p_.retry_keeps_tables);
      } else {
        start_exploration();  // no plateau in any attempt: explore the last one anyway
      }
    }
  } else if (phase_ == TrainPhase::exploration) {
    learner_->set_rates(p_.exploration_alpha, p_.exploration_epsilon);
    if (!play_episode(p_.exploration_steps, pause)) {
      report.paused = true;
      return report;
    }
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
  w.put<long long>(exploration_steps_);
  w.put<double>(exploration_seconds_);
  w.put<long long>(peak_rss_bytes());
  w.put<long long>(episode_done_);
  for (int i = 0; i < 4; ++i) w.put<std::uint64_t>(rng_.state()[i]);
  w.put_vector(std::vector<double>(crawler_.positions().begin(), crawler_.positions().end()));
  w.put_vector(std::vector<double>(crawler_.velocities().begin(), crawler_.velocities().end()));
  w.put_vector(std::vector<std::uint8_t>(crawler_.spring_bits().begin(), crawler_.spring_bits().end()));
  w.put<double>(crawler_.time());
  w.put<long long>(crawler_.step_count());
  // Per table: 0 learning, 1 frozen at the floor epsilon, 2 frozen and greedy (its first episode).
  std::vector<std::uint8_t> frozen;
  for (int k = 0; k < static_cast<int>(learner_->tables().size()); ++k)
    frozen.push_back(!learner_->frozen(k) ? 0 : learner_->frozen_epsilon(k) == 0 ? 2 : 1);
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
  // Per table: whether it is keyed and, if so, its key, the rows it holds and which are live.
  // Then the Q values last, the bulk of the bytes, streamed by the writer rather than copied
  // here: all of a dense table, the live rows of a keyed one.
  std::vector<std::span<const double>> tables;
  for (const auto& t : learner_->tables()) {
    w.put<std::uint8_t>(t.keyed() ? 1 : 0);
    if (!t.keyed()) continue;
    w.put<std::uint64_t>(t.key());
    const auto rows = t.resident_rows();
    std::vector<std::uint8_t> live;
    for (auto s : rows) live.push_back(t.live(s) ? 1 : 0);
    w.put_vector(rows);
    w.put_vector(live);
  }
  for (const auto& t : learner_->tables()) {
    if (!t.keyed()) {
      tables.push_back(t.values());
      continue;
    }
    for (auto s : t.resident_rows())
      if (t.live(s)) tables.push_back(t.row_values(s));
  }
  return tables;
}

// Every field of a checkpoint is checked against the parameters and against the others: a
// damaged file must be refused, never resumed into a garbage run or a crash.
void Trainer::load_counters(BinaryReader& r) {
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
  exploration_steps_ = r.get<long long>();
  exploration_seconds_ = r.get<double>();
  stored_peak_rss_ = r.get<long long>();
  episode_done_ = r.get<long long>();
  const bool training = phase_ == TrainPhase::training;
  const int episodes = training ? p_.max_episodes : p_.exploration_episodes;
  if (attempt_ < 1 || attempt_ > p_.max_attempts) r.fail("corrupt checkpoint (attempt " + std::to_string(attempt_) + ")");
  // An episode counter at its limit would have ended the attempt or the exploration.
  if (episode_ < 0 || (episode_ >= episodes && episode_ > 0)) r.fail("corrupt checkpoint (episode " + std::to_string(episode_) + ")");
  if (converged_episode_ != -1 && (training || converged_episode_ < 1 || converged_episode_ > p_.max_episodes))
    r.fail("corrupt checkpoint (converged episode " + std::to_string(converged_episode_) + ")");
  // The episode length is the parameters' own: the first attempt's plus one increment per retry.
  if (steps_per_episode_ != p_.steps_per_episode + static_cast<long long>(attempt_ - 1) * p_.retry_extra_steps)
    r.fail("corrupt checkpoint (steps per episode " + std::to_string(steps_per_episode_) + ")");
  const long long episode_steps = training ? steps_per_episode_ : p_.exploration_steps;
  if (episode_done_ < 0 || episode_done_ >= episode_steps)
    r.fail("corrupt checkpoint (steps into the episode " + std::to_string(episode_done_) + ")");
  if (learning_steps_ < 0 || !std::isfinite(learning_seconds_) || learning_seconds_ < 0)
    r.fail("corrupt checkpoint (learning steps or seconds)");
  // Exploration's share: none while training; its seconds are a subset of the same sums, in
  // another order, so they may exceed the total by rounding only.
  if (exploration_steps_ < 0 || exploration_steps_ > learning_steps_ || (training && exploration_steps_ != 0) ||
      !std::isfinite(exploration_seconds_) || exploration_seconds_ < 0 ||
      exploration_seconds_ > learning_seconds_ * (1 + 1e-9) + 1e-9 || stored_peak_rss_ < 0)
    r.fail("corrupt checkpoint (exploration steps or seconds, or peak memory)");
  std::uint64_t s[4];
  bool nonzero = false;
  for (auto& v : s) nonzero |= (v = r.get<std::uint64_t>()) != 0;
  if (!nonzero) r.fail("corrupt checkpoint (random generator state is zero)");
  rng_.set_state(s);
  const auto x = r.get_vector<double>();
  const auto v = r.get_vector<double>();
  const auto bits = r.get_vector<std::uint8_t>();
  const double t = r.get<double>();
  const long long steps = r.get<long long>();
  if (x.size() != static_cast<size_t>(crawler_.suckers()) || v.size() != x.size() ||
      bits.size() != static_cast<size_t>(crawler_.springs()))
    r.fail("crawler state of the wrong size");
  for (size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]) || !std::isfinite(v[i])) r.fail("corrupt checkpoint (a sucker position is not finite)");
  for (auto b : bits)
    if (b > 1) r.fail("corrupt checkpoint (a spring bit is not 0 or 1)");
  // Restored elsewhere than on a re-synchronisation of the CPG, the run would not continue bit for bit.
  if (steps < 0 || steps > learning_steps_ || steps % Cpg::kResync != 0)
    r.fail("corrupt checkpoint (crawler step " + std::to_string(steps) + ")");
  const double expected_t = static_cast<double>(steps) * p_.crawler.dt;
  if (!std::isfinite(t) || std::abs(t - expected_t) > 1e-6 * std::max(1.0, expected_t))
    r.fail("corrupt checkpoint (crawler time)");
  crawler_.restore(x, v, bits, t, steps);
  const auto frozen = r.get_vector<std::uint8_t>();
  if (frozen.size() != learner_->tables().size()) r.fail("wrong number of tables");
  learner_->unfreeze_all();
  for (size_t k = 0; k < frozen.size(); ++k) {
    // 0 learning, 1 frozen at the floor epsilon, 2 frozen and greedy (its first episode). Only
    // a distributed agent freezes, and only in training: exploration unfreezes every agent.
    if (frozen[k] > 2 || (frozen[k] && (!training || p_.arch != ArchKind::distributed)))
      r.fail("corrupt checkpoint (freeze state " + std::to_string(frozen[k]) + ")");
    if (frozen[k]) learner_->freeze(static_cast<int>(k), frozen[k] == 2 ? 0.0 : p_.schedule.epsilon_end);
  }
  // Checked before the resize: a corrupt count must not allocate (the fuzzer's 2^27 curves took 3 GB).
  if (r.get<std::uint64_t>() != learner_->tables().size()) r.fail("wrong number of G curves");
  g_.resize(learner_->tables().size());
  for (auto& g : g_) {
    g = r.get_vector<double>();
    if (g.size() > static_cast<size_t>(p_.max_episodes) || (training && g.size() != static_cast<size_t>(episode_)))
      r.fail("corrupt checkpoint (G curve of " + std::to_string(g.size()) + " episodes)");
    for (double value : g)
      if (!std::isfinite(value)) r.fail("corrupt checkpoint (a G value is not finite)");
  }
}

void Trainer::load_curve_and_policies(BinaryReader& r) {
  const auto rows = r.get<std::uint64_t>();
  if (rows > r.remaining()) r.fail("truncated checkpoint");
  curve_.resize(rows);
  long long steps = episode_done_;
  long long exploring = phase_ == TrainPhase::exploration ? episode_done_ : 0;
  for (auto& row : curve_) {
    const int phase = r.get<int>();
    if (phase != static_cast<int>(TrainPhase::training) && phase != static_cast<int>(TrainPhase::exploration))
      r.fail("corrupt checkpoint (a learning-curve row's phase)");
    row.phase = static_cast<TrainPhase>(phase);
    row.attempt = r.get<int>();
    row.episode = r.get<int>();
    row.steps = r.get<long long>();
    row.epsilon = r.get<double>();
    row.alpha = r.get<double>();
    row.g = r.get_vector<double>();
    if (row.attempt < 1 || row.attempt > attempt_ || row.episode < 1 || row.steps < 1 || row.g.size() != g_.size() ||
        !(row.epsilon >= 0 && row.epsilon <= 1) || !(row.alpha >= 0 && row.alpha <= 1))
      r.fail("corrupt checkpoint (learning-curve row " + std::to_string(&row - curve_.data() + 1) + ")");
    for (double value : row.g)
      if (!std::isfinite(value)) r.fail("corrupt checkpoint (a G value is not finite)");
    if (row.steps > std::numeric_limits<long long>::max() - steps) r.fail("corrupt checkpoint (step counts)");
    steps += row.steps;
    if (row.phase == TrainPhase::exploration) exploring += row.steps;
  }
  // Every learning step belongs to a row of the curve or to the episode in progress.
  if (steps != learning_steps_ || exploring != exploration_steps_)
    r.fail("corrupt checkpoint (learning steps do not add up)");
  const auto n = r.get<std::uint64_t>();
  if (n > r.remaining()) r.fail("truncated checkpoint");
  long long stored = 0;
  for (std::uint64_t i = 0; i < n; ++i) {
    StoredPolicy sp;
    sp.multiplicity = r.get<int>();
    sp.first_episode = r.get<int>();
    sp.velocity = r.get<double>();
    if (sp.multiplicity < 1 || sp.first_episode < 0 || sp.first_episode > p_.exploration_episodes ||
        !std::isfinite(sp.velocity))
      r.fail("corrupt checkpoint (stored policy " + std::to_string(i) + ")");
    stored += sp.multiplicity;
    try {
      sp.policy = unflatten(arch_->spec(), r.get_vector<std::int32_t>());
    } catch (const std::invalid_argument& e) {
      r.fail(e.what());
    }
    policies_.add_stored(sp);
  }
  // Exploration stores the trained policy, then one per episode; training stores none.
  const long long expected = phase_ == TrainPhase::exploration ? episode_ + 1LL : 0LL;
  if (stored != expected)
    r.fail("corrupt checkpoint (" + std::to_string(stored) + " stored policies, expected " + std::to_string(expected) + ")");
}

void Trainer::load(BinaryReader& r) {
  load_counters(r);
  load_curve_and_policies(r);
  load_tables(r);
  r.expect_end();
}

void Trainer::load_tables(BinaryReader& r) {
  struct Keyed {
    std::uint64_t key = 0;
    std::vector<std::uint32_t> resident, live;
  };
  auto& tables = learner_->tables();
  std::vector<Keyed> keyed(tables.size());
  for (size_t k = 0; k < tables.size(); ++k) {
    const auto flag = r.get<std::uint8_t>();
    // Whether a table is keyed follows from its shape (more than two actions).
    if (flag != (tables[k].actions() > 2 ? 1 : 0)) r.fail("corrupt checkpoint (kind of table " + std::to_string(k) + ")");
    if (!flag) continue;
    keyed[k].key = r.get<std::uint64_t>();
    keyed[k].resident = r.get_vector<std::uint32_t>();
    const auto live = r.get_vector<std::uint8_t>();
    if (live.size() != keyed[k].resident.size()) r.fail("corrupt checkpoint (rows of table " + std::to_string(k) + ")");
    for (size_t i = 0; i < live.size(); ++i) {
      const std::uint32_t s = keyed[k].resident[i];
      if (s >= tables[k].states() || (i > 0 && s <= keyed[k].resident[i - 1]) || live[i] > 1)
        r.fail("corrupt checkpoint (rows of table " + std::to_string(k) + ")");
      if (live[i]) keyed[k].live.push_back(s);
    }
  }
  for (size_t k = 0; k < tables.size(); ++k) {
    QTable& table = tables[k];
    const size_t rows = table.actions() > 2 ? keyed[k].live.size() : table.states();
    // Checked before the vector is sized: a corrupt row list must not allocate.
    if (static_cast<double>(rows) * table.actions() * sizeof(double) > static_cast<double>(r.remaining()))
      r.fail("truncated checkpoint");
    std::vector<double> q(rows * table.actions());
    r.get_raw(q.data(), q.size() * sizeof(double));
    for (double value : q)
      if (!std::isfinite(value)) r.fail("corrupt checkpoint (a Q value is not finite)");
    if (table.actions() > 2) table.restore(keyed[k].key, keyed[k].resident, keyed[k].live, q);
    else table.assign(q);
  }
}

}  // namespace crawlerlab
