#include "learning/trainer.h"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "io/npy.h"
#include "io/csv.h"
#include "learning/checkpoint_io.h"

namespace crawlerlab {

namespace fs = std::filesystem;

namespace {
double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
// The run's only generator: Q initialisation and exploration, in the order they happen.
constexpr std::uint64_t kTrainStream = 0;
}  // namespace

Trainer::Trainer(const TrainParams& p, fs::path dir, bool fresh)
    : p_(p), dir_(std::move(dir)), crawler_(p.crawler), rng_(derive_seed(p.seed, kTrainStream)) {
  ArchSpec spec = p.arch;
  spec.suckers = p.crawler.suckers;
  arch_ = make_architecture(spec);
  learner_ = std::make_unique<QLearner>(*arch_, p.gamma);
  plateau_ = {p.plateau_start, p.plateau_window, p.plateau_threshold, p.plateau_decimals};
  epsilon_ = {p.epsilon_start, p.epsilon_end, p.schedule_episodes};
  alpha_ = {p.alpha_start, p.alpha_end, p.schedule_episodes};
  steps_per_episode_ = p.steps_per_episode;
  if (fresh) start_attempt();
}

Trainer::Trainer(const TrainParams& p, fs::path dir) : Trainer(p, std::move(dir), true) {}

Trainer::~Trainer() = default;

std::unique_ptr<Trainer> Trainer::resume(const TrainParams& p, fs::path dir) {
  std::unique_ptr<Trainer> t(new Trainer(p, std::move(dir), false));
  t->read_checkpoint();
  return t;
}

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

bool Trainer::checkpointable() const {
  // The engine's CPG re-synchronises its rotation from the exact time every kResync steps;
  // restoring anywhere else would not give the same bits.
  return crawler_.step_count() % Cpg::kResync == 0;
}

TrainStatus Trainer::run(const TrainHooks& hooks) {
  const double session_start = now_seconds();
  double last_checkpoint = session_start;
  long long session_steps = 0;
  const int tables = static_cast<int>(arch_->tables().size());
  const bool per_agent = p_.arch.kind == ArchKind::distributed;

  auto eta = [&](double sps) {
    if (sps <= 0) return 0.0;
    double left = 0;
    if (phase_ == TrainPhase::training)
      left += static_cast<double>(std::max(0, p_.plateau_start - episode_)) * static_cast<double>(steps_per_episode_);
    const int expl_left = phase_ == TrainPhase::training ? p_.exploration_episodes : p_.exploration_episodes - episode_;
    left += static_cast<double>(expl_left) * static_cast<double>(p_.exploration_steps);
    return left / sps;
  };
  // After an episode: report, and checkpoint when asked to stop or when it is time.
  auto boundary = [&](int frozen) -> bool {
    const double t = now_seconds();
    const double sps = t > session_start ? static_cast<double>(session_steps) / (t - session_start) : 0.0;
    if (hooks.on_episode) {
      EpisodeInfo info;
      info.row = &curve_.back();
      info.tables = tables;
      info.frozen_tables = frozen;
      info.steps_per_second = sps;
      info.eta_seconds = eta(sps);
      hooks.on_episode(info);
    }
    if (!checkpointable()) return false;
    const bool stop = hooks.should_stop && hooks.should_stop();
    if (stop || t - last_checkpoint >= p_.checkpoint_seconds) {
      learning_seconds_ += t - last_checkpoint;  // a resumed run's summary counts every session
      last_checkpoint = t;
      write_checkpoint();
    }
    return stop;
  };
  auto timed_train = [&](long long steps) {
    learner_->train(crawler_, rng_, steps);
    learning_steps_ += steps;
    session_steps += steps;
  };

  while (phase_ == TrainPhase::training) {
    const int e = episode_ + 1;
    const double eps = epsilon_.at(e), alpha = alpha_.at(e);
    learner_->set_rates(alpha, eps);
    timed_train(steps_per_episode_);
    episode_ = e;
    curve_.push_back(episode_row(eps, alpha, steps_per_episode_));
    for (int k = 0; k < tables; ++k) g_[static_cast<size_t>(k)].push_back(curve_.back().g[static_cast<size_t>(k)]);

    bool converged;
    if (per_agent) {
      // Each agent alone: a converged agent stops learning; done when all have.
      for (int k = 0; k < tables; ++k)
        if (!learner_->frozen(k) && at_plateau(g_[static_cast<size_t>(k)], plateau_)) learner_->freeze(k);
      converged = true;
      for (int k = 0; k < tables; ++k) converged = converged && learner_->frozen(k);
    } else {
      // One plateau for the whole architecture: every table at once.
      converged = true;
      for (int k = 0; k < tables; ++k) converged = converged && at_plateau(g_[static_cast<size_t>(k)], plateau_);
    }
    int frozen = 0;  // as the episode ended, before a new attempt or exploration unfreezes
    for (int k = 0; k < tables; ++k) frozen += learner_->frozen(k);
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
    if (boundary(frozen)) return TrainStatus::interrupted;
  }

  while (phase_ == TrainPhase::exploration && episode_ < p_.exploration_episodes) {
    learner_->set_rates(p_.exploration_alpha, p_.exploration_epsilon);
    timed_train(p_.exploration_steps);
    ++episode_;
    curve_.push_back(episode_row(p_.exploration_epsilon, p_.exploration_alpha, p_.exploration_steps));
    policies_.add(greedy_policy(*learner_), episode_);
    if (boundary(0)) return TrainStatus::interrupted;
  }

  learning_seconds_ += now_seconds() - last_checkpoint;
  EvalOptions eo;
  eo.steps = p_.eval_steps;
  policies_.evaluate_all(p_.crawler, eo);
  phase_ = TrainPhase::done;
  write_curve();
  write_results();
  std::error_code ec;
  fs::remove(dir_ / "checkpoint.bin", ec);
  return TrainStatus::done;
}

void Trainer::write_curve() const {
  std::ostringstream ss;
  ss << "phase,attempt,episode,steps,epsilon,alpha";
  for (size_t k = 0; k < arch_->tables().size(); ++k) ss << ",G_" << k;
  ss << "\n";
  for (const auto& r : curve_) {
    ss << (r.phase == TrainPhase::training ? "training" : "exploration") << ',' << r.attempt << ',' << r.episode << ','
       << r.steps << ',' << format_exact(r.epsilon) << ',' << format_exact(r.alpha);
    for (double g : r.g) ss << ',' << format_exact(g);
    ss << "\n";
  }
  write_file_atomic(dir_ / "learning_curve.csv", ss.str());
}

void Trainer::write_results() const {
  std::ostringstream ss;
  ss << "id,multiplicity,velocity,first_episode\n";
  const auto& ps = policies_.policies();
  std::vector<std::int32_t> flat;
  for (size_t i = 0; i < ps.size(); ++i) {
    ss << i << ',' << ps[i].multiplicity << ',' << format_exact(ps[i].velocity) << ',' << ps[i].first_episode << "\n";
    const auto row = flatten(ps[i].policy);
    flat.insert(flat.end(), row.begin(), row.end());
  }
  write_file_atomic(dir_ / "policies.csv", ss.str());
  const size_t cols = ps.empty() ? 0 : flat.size() / ps.size();
  write_npy<std::int32_t>(dir_ / "policies.npy", flat, {ps.size(), cols});
  const auto& t = learner_->tables();
  for (size_t k = 0; k < t.size(); ++k)
    write_npy<double>(dir_ / ("q_table_" + std::to_string(k) + ".npy"), t[k].values(), {t[k].states(), t[k].actions()});
}

// Checkpoint ---------------------------------------------------------------------------------

namespace {
constexpr char kMagic[8] = {'C', 'R', 'L', 'B', 'C', 'K', '0', '1'};

// A digest of the parameters, so that a checkpoint is only resumed by the run that wrote it.
std::uint64_t params_digest(const TrainParams& p) {
  CheckpointWriter w;
  w.put<int>(static_cast<int>(p.arch.kind));
  w.put<int>(p.arch.centers);
  w.put<std::uint64_t>(p.seed);
  const CrawlerParams& c = p.crawler;
  for (double v : {c.omega, c.amplitude_fraction, c.kappa, c.zeta0, c.dt, c.mass, c.adhesion_eps, p.gamma,
                   p.epsilon_start, p.epsilon_end, p.alpha_start, p.alpha_end, p.plateau_threshold,
                   p.exploration_alpha, p.exploration_epsilon})
    w.put<double>(v);
  for (long long v : {static_cast<long long>(c.suckers), static_cast<long long>(wavelength_of(c)),
                      static_cast<long long>(c.equilibration_steps), static_cast<long long>(c.periodic),
                      static_cast<long long>(p.schedule_episodes), static_cast<long long>(p.max_episodes),
                      static_cast<long long>(p.max_attempts), p.steps_per_episode, p.retry_extra_steps,
                      static_cast<long long>(p.plateau_start), static_cast<long long>(p.plateau_window),
                      static_cast<long long>(p.plateau_decimals), static_cast<long long>(p.exploration_episodes),
                      p.exploration_steps, p.eval_steps, static_cast<long long>(p.best_count)})
    w.put<long long>(v);
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char ch : w.bytes()) h = (h ^ ch) * 0x100000001B3ull;
  return h;
}
}  // namespace

void Trainer::write_checkpoint() const {
  write_curve();
  CheckpointWriter w;
  w.put_raw(kMagic, sizeof kMagic);
  w.put<std::uint64_t>(params_digest(p_));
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
  // Q tables last: the bulk of the bytes, streamed rather than copied into the buffer.
  std::vector<std::span<const double>> tables;
  for (const auto& t : learner_->tables()) tables.push_back(t.values());
  write_checkpoint_file(dir_ / "checkpoint.bin", w.bytes(), tables);
}

void Trainer::read_checkpoint() {
  const fs::path path = dir_ / "checkpoint.bin";
  CheckpointReader r(path);
  char magic[8];
  r.get_raw(magic, sizeof magic);
  if (std::memcmp(magic, kMagic, sizeof magic) != 0) throw FileError(path.string() + ": not a CrawlerLab checkpoint");
  if (r.get<std::uint64_t>() != params_digest(p_))
    throw FileError(path.string() + ": the checkpoint was written with other parameters than " + (dir_ / "config.toml").string());
  phase_ = static_cast<TrainPhase>(r.get<int>());
  attempt_ = r.get<int>();
  episode_ = r.get<int>();
  converged_episode_ = r.get<int>();
  steps_per_episode_ = r.get<long long>();
  learning_steps_ = r.get<long long>();
  learning_seconds_ = r.get<double>();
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
    throw FileError(path.string() + ": crawler state of the wrong size");
  crawler_.restore(x, v, bits, t, steps);
  const auto frozen = r.get_vector<std::uint8_t>();
  if (frozen.size() != learner_->tables().size()) throw FileError(path.string() + ": wrong number of tables");
  learner_->unfreeze_all();
  for (size_t k = 0; k < frozen.size(); ++k)
    if (frozen[k]) learner_->freeze(static_cast<int>(k));
  g_.resize(r.get<std::uint64_t>());
  for (auto& g : g_) g = r.get_vector<double>();
  curve_.resize(r.get<std::uint64_t>());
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
  for (std::uint64_t i = 0; i < n; ++i) {
    StoredPolicy sp;
    sp.multiplicity = r.get<int>();
    sp.first_episode = r.get<int>();
    sp.velocity = r.get<double>();
    try {
      sp.policy = unflatten(arch_->spec(), r.get_vector<std::int32_t>());
    } catch (const std::invalid_argument& e) {
      throw FileError(path.string() + ": " + e.what());
    }
    policies_.add_stored(sp);
  }
  for (auto& table : learner_->tables()) {
    std::vector<double> q(static_cast<size_t>(table.states()) * table.actions());
    r.get_raw(q.data(), q.size() * sizeof(double));
    table.assign(q);
  }
  r.expect_end();
}

}  // namespace crawlerlab
