#include "learning/q_learner.h"
#include "learning/q_update.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "engine/local_state.h"
#include "engine/params.h"

namespace crawlerlab {

QLearner::QLearner(const Architecture& arch, double gamma) : arch_(arch), gamma_(gamma) {
  for (const auto& t : arch.tables()) tables_.emplace_back(t.states, t.actions);
  alpha_.assign(tables_.size(), 0.0);
  frozen_.assign(tables_.size(), 0);
  frozen_epsilon_.assign(tables_.size(), 0.0);
  epsilon_.assign(static_cast<size_t>(arch.agents()), 0.0);
  state_.assign(static_cast<size_t>(arch.agents()), 0);
  next_ = action_ = state_;
  threshold_.assign(static_cast<size_t>(arch.agents()), 0);
  // Padded: centre_adhesion_words writes whole words.
  adhesion_.assign(static_cast<size_t>(padded_lanes(arch.spec().suckers)), 0);
}

std::span<const std::string_view> q_init_names() {
  static constexpr std::string_view names[] = {"shared", "independent"};
  return names;
}

void QLearner::randomize(Rng& rng, QInit init) {
  for (size_t t = 0; t < tables_.size(); ++t) {
    const int source = init == QInit::shared ? shared_init_source(arch_.spec(), static_cast<int>(t)) : static_cast<int>(t);
    // Sources come first in table order, so a copy reads values already drawn.
    // Control centres' and central's tables are keyed (their rows written when first visited):
    // one key per drawn table, a copy takes its source's key.
    if (keyed_table(tables_[t].actions()))
      tables_[t].randomize_keyed(source == static_cast<int>(t) ? rng.next() : tables_[static_cast<size_t>(source)].key());
    else if (source == static_cast<int>(t)) tables_[t].randomize(rng);
    else tables_[t].assign(tables_[static_cast<size_t>(source)].values());
  }
}

double QLearner::table_bytes_held() const {
  double bytes = 0;
  for (const auto& t : tables_) bytes += t.bytes_held();
  return bytes;
}

void QLearner::check_memory() const {
  const double held = table_bytes_held();
  if (held <= memory_limit_) return;
  std::uint64_t rows = 0;
  for (const auto& t : tables_)
    if (t.keyed()) rows += t.resident_row_count();
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "max_table_gb: the Q tables hold %.3g GB after %llu visited rows, above the limit of %.3g GB: stopped",
                held / 1e9, static_cast<unsigned long long>(rows), memory_limit_ / 1e9);
  throw TableMemoryError(buf, "(raise --max-table-gb)");
}

void QLearner::set_rates(double alpha, double epsilon) {
  alpha_all_ = alpha;
  epsilon_all_ = epsilon;
  for (size_t t = 0; t < tables_.size(); ++t) alpha_[t] = frozen_[t] ? 0.0 : alpha;
  for (int g = 0; g < arch_.agents(); ++g) {
    const size_t t = static_cast<size_t>(arch_.table_of(g));
    epsilon_[static_cast<size_t>(g)] = frozen_[t] ? frozen_epsilon_[t] : epsilon;
  }
  set_thresholds();
}

void QLearner::freeze(int t, double epsilon) {
  frozen_[static_cast<size_t>(t)] = 1;
  frozen_epsilon_[static_cast<size_t>(t)] = epsilon;
  set_rates(alpha_all_, epsilon_all_);
}

void QLearner::unfreeze_all() { std::fill(frozen_.begin(), frozen_.end(), 0); }

namespace {
// An agent explores when its draw's decisive bits (q_update.h) are below this.
inline std::uint64_t explore_threshold(double epsilon, int bits) {
  return static_cast<std::uint64_t>(epsilon * std::ldexp(1.0, bits));
}
}  // namespace

void QLearner::set_thresholds() {
  bool binary = true;
  for (const auto& t : tables_) binary = binary && t.actions() == 2;
  for (size_t g = 0; g < epsilon_.size(); ++g)
    threshold_[g] = explore_threshold(epsilon_[g], binary ? kHalfExploreBits : kWideExploreBits);
}

void QLearner::train(Crawler& c, Rng& rng, long long steps) {
  bool binary = true;
  for (const auto& t : tables_) binary = binary && t.actions() == 2;
  const ArchKind kind = arch_.spec().kind;
#ifdef CRAWLERLAB_SIMD
  // The AVX-512 loops, where the crawler runs the AVX-512 step (not compiled without CRAWLERLAB_SIMD).
  if (distributed_vector_available(c)) return train_distributed_avx512(c, rng, steps);
  if (hive_vector_available(c)) return train_hive_avx512(c, rng, steps);
#endif
  if (kind == ArchKind::hive || kind == ArchKind::distributed) train_loop<true, true>(c, rng, steps);
  else if (binary) train_loop<false, true>(c, rng, steps);
  else train_loop<false, false>(c, rng, steps);
}

template <bool kSuckers, bool kBinary>
void QLearner::train_loop(Crawler& c, Rng& rng_out, long long steps) {
  const int agents = arch_.agents();
  const int* table_of = arch_.tables_of_agents().data();
  QTable* tables = tables_.data();
  // Per agent: its table's values and learning rate (0 when frozen: the update is then an
  // exact no-op, v + 0 * finite = v, so the hot loop needs no branch for it).
  std::vector<double*> base(static_cast<size_t>(agents));
  std::vector<double> alpha(static_cast<size_t>(agents));
  for (int g = 0; g < agents; ++g) {
    base[static_cast<size_t>(g)] = tables_[static_cast<size_t>(table_of[g])].data();
    alpha[static_cast<size_t>(g)] = alpha_[static_cast<size_t>(table_of[g])];
  }
  // A local generator whose address is never taken: through a reference its state would be
  // stored and reloaded around every byte store (which might alias it), a chain of memory round
  // trips in the hot loop. Written back below, also when the crawler throws.
  Rng rng = rng_out;
  const std::uint64_t* thr = threshold_.data();
  const double gamma = gamma_;
  std::uint32_t* s = state_.data();
  std::uint32_t* s2 = next_.data();
  std::uint32_t* a = action_.data();
  std::uint8_t* adhesion = adhesion_.data();
  const int ns = c.suckers();
  std::uint32_t tail_row = 0, head_row = 0;
  if constexpr (kSuckers) {
    tail_row = sucker_row(arch_.spec().kind, ns, 0, kTailPush);
    head_row = sucker_row(arch_.spec().kind, ns, ns - 1, kHeadPush);
  }
  // Every architecture that is not one of sucker agents has control centres (and central is
  // one centre): both observations inline, not through the architecture's virtual functions.
  const int per_centre = kSuckers ? 1 : ns / agents;
  // The states are a function of the crawler's bits, so a checkpoint needs no learner state.
  auto observe = [&](std::uint32_t* states) {
    if constexpr (kSuckers) sucker_states(c.spring_bits().data(), ns, tail_row, head_row, states);
    else if constexpr (kBinary) centre_states(c.spring_bits().data(), agents, per_centre, states);
    else centre_states_words(c.spring_bit_words(), agents, per_centre, states);
  };
  // Two-action agents: half a 64-bit draw each, agents 2j and 2j+1 sharing draw j.
  auto binary_action = [&](int g, std::uint64_t& r) {
    if ((g & 1) == 0) r = rng.next();
    const std::uint32_t half = static_cast<std::uint32_t>(r >> (32 * (g & 1)));
    const double* q = base[g] + 2 * s[g];
    const std::uint32_t greedy = greedy_is_one(q[0], q[1]) ? 1u : 0u;
    const std::uint32_t explore = 0u - static_cast<std::uint32_t>((half >> 1) < thr[g]);
    return epsilon_greedy<std::uint32_t>(explore, half & 1u, greedy);
  };
  // A keyed table writes a row when its state is first observed; what it then holds is
  // checked against the memory limit.
  auto touch = [&](const std::uint32_t* states) {
    if constexpr (!kBinary) {
      bool grew = false;
      for (int g = 0; g < agents; ++g) grew = tables[table_of[g]].touch(states[g]) || grew;
      if (grew) check_memory();
    }
  };
  observe(s);
  touch(s);
  try {
    for (long long step = 0; step < steps; ++step) {
      // Drawn for every agent, exploring or not, so the stream does not depend on Q.
      std::uint64_t r = 0;
      if constexpr (kSuckers) {
        // Agent i is sucker i: each action is chosen inside the crawler's physics loop.
        c.step_choosing([&](int i) { return a[i] = binary_action(i, r); });
      } else {
        for (int g = 0; g < agents; ++g) {
          if constexpr (kBinary) {
            a[g] = binary_action(g, r);
          } else {
            const QTable& q = tables[table_of[g]];
            r = rng.next();
            const std::uint32_t random = static_cast<std::uint32_t>(r & (q.actions() - 1));
            a[g] = (r >> (64 - kWideExploreBits)) < thr[g] ? random : q.greedy_live(s[g]);
            // A random action's value is seldom in cache (central's visited rows, 32 KB each,
            // outgrow the core's L2); the step's physics hides the fetch.
            q.prefetch(s[g], a[g]);
          }
        }
        if constexpr (kBinary) centre_adhesion(a, agents, per_centre, adhesion);
        else centre_adhesion_words(a, agents, per_centre, adhesion);
        // Every action is chosen before the step: the crawler's vector pass where it has one
        // (the same bits as the scalar pass).
        c.step(std::span<const std::uint8_t>(adhesion, static_cast<size_t>(ns)));
      }
      const double reward = c.reward();
      observe(s2);
      touch(s2);
      // In agent order: with a shared table, later agents see earlier agents' updates.
      for (int g = 0; g < agents; ++g) {
        if constexpr (kBinary) {
          double* q = base[g];
          const double next_max = row_max(q[2 * s2[g]], q[2 * s2[g] + 1]);
          double& v = q[2 * s[g] + a[g]];
          v = q_updated(v, alpha[g], q_target(reward, gamma, next_max));
        } else {
          QTable& q = tables[table_of[g]];
          if (alpha[g] != 0) q.update(s[g], a[g], alpha[g], q_target(reward, gamma, q.max_live(s2[g])));
        }
      }
      std::swap(s, s2);
    }
  } catch (...) {
    rng_out = rng;
    throw;
  }
  rng_out = rng;
}

template void QLearner::train_loop<true, true>(Crawler&, Rng&, long long);
template void QLearner::train_loop<false, true>(Crawler&, Rng&, long long);
template void QLearner::train_loop<false, false>(Crawler&, Rng&, long long);

}  // namespace crawlerlab
