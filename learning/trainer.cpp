#include "learning/trainer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "io/clock.h"
#include "io/peak_memory.h"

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

double Trainer::exploration_velocity(int e) const {
  const auto& seq = policies_.sequence();
  if (e < 1 || e >= static_cast<int>(seq.size()) || seq[static_cast<size_t>(e)] < 0)
    return std::numeric_limits<double>::quiet_NaN();
  return policies_.policies()[static_cast<size_t>(seq[static_cast<size_t>(e)])].velocity;
}

int Trainer::collapse_episode() const {
  const StoredPolicy* trained = training_policy();
  if (!trained) return -1;
  for (int e = 1; e < static_cast<int>(policies_.sequence().size()); ++e)
    if (exploration_velocity(e) < 0.5 * trained->velocity) return e;
  return -1;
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

void Trainer::account(long long steps, double seconds) {
  learning_steps_ += steps;
  learning_seconds_ += seconds;
  if (phase_ == TrainPhase::exploration) {
    exploration_steps_ += steps;
    exploration_seconds_ += seconds;
  }
}

void Trainer::train_steps(long long steps) {
  const double t0 = now_seconds();
  learner_->train(crawler_, rng_, steps);
  account(steps, now_seconds() - t0);
}

long long Trainer::peak_rss_bytes() const {
  return std::max(stored_peak_rss_, peak_memory_bytes());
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

long long Trainer::begin_episode() {
  if (phase_ == TrainPhase::training) {
    const int e = episode_ + 1;
    learner_->set_rates(alpha_.at(e), epsilon_.at(e));
    return steps_per_episode_;
  }
  learner_->set_rates(p_.exploration_alpha, p_.exploration_epsilon);
  return p_.exploration_steps;
}

EpisodeReport Trainer::paused_report() const {
  EpisodeReport report;
  report.tables = static_cast<int>(arch_->tables().size());
  if (phase_ == TrainPhase::training)
    for (int k = 0; k < report.tables; ++k) report.frozen_tables += learner_->frozen(k);
  report.paused = true;
  return report;
}

EpisodeReport Trainer::advance(const std::function<bool()>& pause) {
  if (phase_ == TrainPhase::done) {  // nothing left to play
    EpisodeReport report;
    report.tables = static_cast<int>(arch_->tables().size());
    return report;
  }
  if (!play_episode(begin_episode(), pause)) return paused_report();
  return end_episode();
}

EpisodeReport Trainer::end_episode() {
  EpisodeReport report;
  const int tables = static_cast<int>(arch_->tables().size());
  report.tables = tables;
  if (phase_ == TrainPhase::training) {
    const int e = episode_ + 1;
    const double eps = epsilon_.at(e), alpha = alpha_.at(e);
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
  } else {
    ++episode_;
    curve_.push_back(episode_row(p_.exploration_epsilon, p_.exploration_alpha, p_.exploration_steps));
    policies_.add(greedy_policy(*learner_), episode_);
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

namespace {

// Saving: each field is appended to the writer as it is walked; the Q values, the bulk of the
// bytes, are collected as spans that the caller streams after the rest rather than copied.
class CheckpointOut {
 public:
  static constexpr bool loading = false;
  CheckpointOut(BinaryWriter& w, int format) : w_(w), format_(format) {}
  // The version being written (Trainer::kStateFormat, or an older one).
  int format() const { return format_; }
  template <class T>
  void operator()(const T& v) { w_.put<T>(v); }
  template <class T>
  void operator()(const std::vector<T>& v) { w_.put_vector(v); }
  void bulk(std::span<const double> q) { bulk_.push_back(q); }
  std::vector<std::span<const double>> take_bulk() { return std::move(bulk_); }

 private:
  BinaryWriter& w_;
  int format_;
  std::vector<std::span<const double>> bulk_;
};

// Loading: each field is read as it is walked, and checked by the walk before the next.
class CheckpointIn {
 public:
  static constexpr bool loading = true;
  CheckpointIn(BinaryReader& r, int format) : r_(r), format_(format) {}
  // The version of the checkpoint being read (Trainer::kStateFormat or older).
  int format() const { return format_; }
  template <class T>
  void operator()(T& v) { v = r_.get<T>(); }
  template <class T>
  void operator()(std::vector<T>& v) { v = r_.get_vector<T>(); }
  void bulk(std::vector<double>& q) { r_.get_raw(q.data(), q.size() * sizeof(double)); }
  std::uint64_t remaining() const { return r_.remaining(); }
  [[noreturn]] void fail(const std::string& why) const { r_.fail(why); }
  const BinaryReader& reader() const { return r_; }

 private:
  BinaryReader& r_;
  int format_;
};

bool is_phase(int phase) {
  return phase == static_cast<int>(TrainPhase::training) || phase == static_cast<int>(TrainPhase::exploration);
}

}  // namespace

std::vector<std::span<const double>> Trainer::save(BinaryWriter& w, int format) const {
  CheckpointOut out(w, format);
  visit(*this, out);
  return out.take_bulk();
}

void Trainer::load(BinaryReader& r, int format) {
  CheckpointIn in(r, format);
  visit(*this, in);
  r.expect_end();
}

// The checkpoint's fields, in file order, each once: save() walks them with a writer (t const),
// load() with a reader. A field that is not a member as it is stored (the phase as an int, the
// crawler's state, the freeze states) goes through a local that the writer fills first and the
// reader applies after. Every field read is checked against the parameters and against those
// before it, before the next is read: a damaged file must be refused, never resumed into a
// garbage run or a crash, and a corrupt count must not allocate.
template <class Self, class Archive>
void Trainer::visit(Self& t, Archive& a) {
  constexpr bool in = Archive::loading;
  auto& tables = t.learner_->tables();

  // Counters.
  int phase = static_cast<int>(t.phase_);
  a(phase);
  if constexpr (in) {
    if (!is_phase(phase)) a.fail("corrupt checkpoint (phase " + std::to_string(phase) + ")");
    t.phase_ = static_cast<TrainPhase>(phase);
  }
  a(t.attempt_);
  a(t.episode_);
  a(t.converged_episode_);
  a(t.steps_per_episode_);
  a(t.learning_steps_);
  a(t.learning_seconds_);
  a(t.exploration_steps_);
  a(t.exploration_seconds_);
  long long peak_rss = 0;  // this session's too when saved; the sessions' before when loaded
  if constexpr (!in) peak_rss = t.peak_rss_bytes();
  a(peak_rss);
  a(t.episode_done_);
  if constexpr (in) {
    t.stored_peak_rss_ = peak_rss;
    t.check_counters(a.reader());
  }

  // The generator.
  std::uint64_t rng[4] = {};
  if constexpr (!in) std::copy(t.rng_.state(), t.rng_.state() + 4, rng);
  for (auto& v : rng) a(v);
  if constexpr (in) {
    if (std::all_of(rng, rng + 4, [](std::uint64_t v) { return v == 0; }))
      a.fail("corrupt checkpoint (random generator state is zero)");
    t.rng_.set_state(rng);
  }

  // The crawler.
  std::vector<double> x, v;
  std::vector<std::uint8_t> bits;
  double time = 0;
  long long steps = 0;
  if constexpr (!in) {
    x.assign(t.crawler_.positions().begin(), t.crawler_.positions().end());
    v.assign(t.crawler_.velocities().begin(), t.crawler_.velocities().end());
    bits.assign(t.crawler_.spring_bits().begin(), t.crawler_.spring_bits().end());
    time = t.crawler_.time();
    steps = t.crawler_.step_count();
  }
  a(x);
  a(v);
  a(bits);
  a(time);
  a(steps);
  if constexpr (in) t.restore_crawler(a.reader(), x, v, bits, time, steps);

  // Per table: 0 learning, 1 frozen at the floor epsilon, 2 frozen and greedy (its first episode).
  std::vector<std::uint8_t> frozen;
  if constexpr (!in)
    for (int k = 0; k < static_cast<int>(tables.size()); ++k)
      frozen.push_back(!t.learner_->frozen(k) ? 0 : t.learner_->frozen_epsilon(k) == 0 ? 2 : 1);
  a(frozen);
  if constexpr (in) t.restore_freezes(a.reader(), frozen);

  // This attempt's G curve of every table.
  std::uint64_t curves = t.g_.size();
  a(curves);
  if constexpr (in) {
    // Checked before the resize: a corrupt count must not allocate (the fuzzer's 2^27 curves took 3 GB).
    if (curves != tables.size()) a.fail("wrong number of G curves");
    t.g_.resize(tables.size());
  }
  for (auto& g : t.g_) {
    a(g);
    if constexpr (in) t.check_g_curve(a.reader(), g);
  }

  // The learning curve.
  std::uint64_t rows = t.curve_.size();
  a(rows);
  if constexpr (in) {
    if (rows > a.remaining()) a.fail("truncated checkpoint");
    t.curve_.resize(rows);
  }
  [[maybe_unused]] CurveSteps sums{t.episode_done_, t.phase_ == TrainPhase::exploration ? t.episode_done_ : 0};
  for (auto& row : t.curve_) {
    int row_phase = static_cast<int>(row.phase);
    a(row_phase);
    if constexpr (in) {
      if (!is_phase(row_phase)) a.fail("corrupt checkpoint (a learning-curve row's phase)");
      row.phase = static_cast<TrainPhase>(row_phase);
    }
    a(row.attempt);
    a(row.episode);
    a(row.steps);
    a(row.epsilon);
    a(row.alpha);
    a(row.g);
    if constexpr (in) t.check_curve_row(a.reader(), row, static_cast<size_t>(&row - t.curve_.data()), sums);
  }
  if constexpr (in) {
    // Every learning step belongs to a row of the curve or to the episode in progress.
    if (sums.steps != t.learning_steps_ || sums.exploring != t.exploration_steps_)
      a.fail("corrupt checkpoint (learning steps do not add up)");
  }

  // The stored policies.
  std::uint64_t policies = t.policies_.policies().size();
  a(policies);
  if constexpr (in) {
    if (policies > a.remaining()) a.fail("truncated checkpoint");
  }
  [[maybe_unused]] long long stored = 0;
  for (std::uint64_t i = 0; i < policies; ++i) {
    StoredPolicy loaded;  // what a reader fills; a writer walks the stored one
    auto& sp = [&]() -> auto& {
      if constexpr (in) return loaded;
      else return t.policies_.policies()[i];
    }();
    a(sp.multiplicity);
    a(sp.first_episode);
    a(sp.velocity);
    if constexpr (in) {
      if (sp.multiplicity < 1 || sp.first_episode < 0 || sp.first_episode > t.p_.exploration_episodes ||
          !std::isfinite(sp.velocity))
        a.fail("corrupt checkpoint (stored policy " + std::to_string(i) + ")");
      stored += sp.multiplicity;
    }
    std::vector<std::int32_t> flat;
    if constexpr (!in) flat = flatten(sp.policy);
    a(flat);
    if constexpr (in) {
      try {
        sp.policy = unflatten(t.arch_->spec(), flat);
      } catch (const std::invalid_argument& e) {
        a.fail(e.what());
      }
      t.policies_.add_stored(sp);
    }
  }
  if constexpr (in) {
    // Exploration stores the trained policy, then one per episode; training stores none.
    const long long expected = t.phase_ == TrainPhase::exploration ? t.episode_ + 1LL : 0LL;
    if (stored != expected)
      a.fail("corrupt checkpoint (" + std::to_string(stored) + " stored policies, expected " + std::to_string(expected) + ")");
  }
  // Which unique policy each stored one is, in order (unknown in format 5).
  std::vector<std::int32_t> sequence;
  if constexpr (!in) sequence.assign(t.policies_.sequence().begin(), t.policies_.sequence().end());
  if (a.format() >= 6) a(sequence);
  if constexpr (in) {
    if (a.format() < 6) sequence.assign(static_cast<size_t>(stored), -1);
    if (sequence.size() != static_cast<size_t>(stored)) a.fail("corrupt checkpoint (policy sequence)");
    for (auto i : sequence)
      if (i < -1 || i >= static_cast<std::int32_t>(policies)) a.fail("corrupt checkpoint (policy sequence)");
    t.policies_.set_sequence(std::vector<int>(sequence.begin(), sequence.end()));
  }

  // Per table: whether it is keyed and, if so, its key, the rows it holds and which are live.
  struct Keyed {
    std::uint64_t key = 0;
    std::vector<std::uint32_t> resident, live;
  };
  std::vector<Keyed> keyed(tables.size());
  for (size_t k = 0; k < tables.size(); ++k) {
    std::uint8_t flag = 0;
    if constexpr (!in) flag = tables[k].keyed() ? 1 : 0;
    a(flag);
    // Whether a table is keyed follows from its shape.
    if constexpr (in) {
      if (flag != (keyed_table(tables[k].actions()) ? 1 : 0))
        a.fail("corrupt checkpoint (kind of table " + std::to_string(k) + ")");
    }
    if (!flag) continue;
    std::vector<std::uint8_t> live;
    if constexpr (!in) {
      keyed[k].key = tables[k].key();
      keyed[k].resident = tables[k].resident_rows();
      for (auto s : keyed[k].resident) live.push_back(tables[k].live(s) ? 1 : 0);
    }
    a(keyed[k].key);
    a(keyed[k].resident);
    a(live);
    if constexpr (in) t.check_rows(a.reader(), k, keyed[k].resident, live, keyed[k].live);
  }

  // Then the Q values last: all of a dense table, the live rows of a keyed one.
  for (size_t k = 0; k < tables.size(); ++k) {
    auto& table = tables[k];
    if constexpr (in) {
      const bool is_keyed = keyed_table(table.actions());
      const size_t n = is_keyed ? keyed[k].live.size() : table.states();
      // Checked before the vector is sized: a corrupt row list must not allocate.
      if (static_cast<double>(n) * table.actions() * sizeof(double) > static_cast<double>(a.remaining()))
        a.fail("truncated checkpoint");
      std::vector<double> q(n * table.actions());
      a.bulk(q);
      for (double value : q)
        if (!std::isfinite(value)) a.fail("corrupt checkpoint (a Q value is not finite)");
      if (is_keyed) table.restore(keyed[k].key, keyed[k].resident, keyed[k].live, q);
      else table.assign(q);
    } else if (!table.keyed()) {
      a.bulk(table.values());
    } else {
      for (auto s : keyed[k].resident)
        if (table.live(s)) a.bulk(table.row_values(s));
    }
  }
}

// The checks of what the walk reads (visit), each where its fields have been read.

void Trainer::check_counters(const BinaryReader& r) const {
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
}

void Trainer::restore_crawler(const BinaryReader& r, const std::vector<double>& x, const std::vector<double>& v,
                              const std::vector<std::uint8_t>& bits, double time, long long steps) {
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
  if (!std::isfinite(time) || std::abs(time - expected_t) > 1e-6 * std::max(1.0, expected_t))
    r.fail("corrupt checkpoint (crawler time)");
  crawler_.restore(x, v, bits, time, steps);
}

void Trainer::restore_freezes(const BinaryReader& r, const std::vector<std::uint8_t>& frozen) {
  if (frozen.size() != learner_->tables().size()) r.fail("wrong number of tables");
  const bool training = phase_ == TrainPhase::training;
  learner_->unfreeze_all();
  for (size_t k = 0; k < frozen.size(); ++k) {
    // Only a distributed agent freezes, and only in training: exploration unfreezes every agent.
    if (frozen[k] > 2 || (frozen[k] && (!training || p_.arch != ArchKind::distributed)))
      r.fail("corrupt checkpoint (freeze state " + std::to_string(frozen[k]) + ")");
    if (frozen[k]) learner_->freeze(static_cast<int>(k), frozen[k] == 2 ? 0.0 : p_.schedule.epsilon_end);
  }
}

void Trainer::check_g_curve(const BinaryReader& r, const std::vector<double>& g) const {
  if (g.size() > static_cast<size_t>(p_.max_episodes) ||
      (phase_ == TrainPhase::training && g.size() != static_cast<size_t>(episode_)))
    r.fail("corrupt checkpoint (G curve of " + std::to_string(g.size()) + " episodes)");
  for (double value : g)
    if (!std::isfinite(value)) r.fail("corrupt checkpoint (a G value is not finite)");
}

void Trainer::check_curve_row(const BinaryReader& r, const CurveRow& row, size_t index, CurveSteps& sums) const {
  if (row.attempt < 1 || row.attempt > attempt_ || row.episode < 1 || row.steps < 1 || row.g.size() != g_.size() ||
      !(row.epsilon >= 0 && row.epsilon <= 1) || !(row.alpha >= 0 && row.alpha <= 1))
    r.fail("corrupt checkpoint (learning-curve row " + std::to_string(index + 1) + ")");
  for (double value : row.g)
    if (!std::isfinite(value)) r.fail("corrupt checkpoint (a G value is not finite)");
  if (row.steps > std::numeric_limits<long long>::max() - sums.steps) r.fail("corrupt checkpoint (step counts)");
  sums.steps += row.steps;
  if (row.phase == TrainPhase::exploration) sums.exploring += row.steps;
}

void Trainer::check_rows(const BinaryReader& r, size_t k, const std::vector<std::uint32_t>& resident,
                         const std::vector<std::uint8_t>& live, std::vector<std::uint32_t>& live_rows) const {
  const QTable& table = learner_->tables()[k];
  if (live.size() != resident.size()) r.fail("corrupt checkpoint (rows of table " + std::to_string(k) + ")");
  for (size_t i = 0; i < live.size(); ++i) {
    const std::uint32_t s = resident[i];
    if (s >= table.states() || (i > 0 && s <= resident[i - 1]) || live[i] > 1)
      r.fail("corrupt checkpoint (rows of table " + std::to_string(k) + ")");
    if (live[i]) live_rows.push_back(s);
  }
}

}  // namespace crawlerlab
