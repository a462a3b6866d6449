// How a run is seeded and named: the one scheme of `train` (its default folder), `sweep` and
// `reproduce`. A study (a sweep's grid, reproduce's figures) places each run at a point, the
// architecture, Ns, K, the CPG periodicity N and whatever other fields it varies, and gives
// each point seeds 0, 1, ...; the seed and the name depend on that point and index alone, so
// adding points or seeds changes no other run.
//
//   seed  = derive_seed(base_seed, N' * 10^9 + arch * 10^6 + Ns * 10^3 + K')
//           (N' = 0 where N = Ns; K' = K for cc, cc-hive and central, 1 for sucker agents;
//           arch is ArchKind's number; Ns or K' >= 1000 also folds in "suckers=Ns,centers=K'")
//   seed  = derive_seed(seed, fnv1a64("FIELD=VALUE"))  for each other varied field, by name
//   seed  = derive_seed(seed, I)                        for seed index I > 0
//   name  = ARCH-nsNs[-kK][-wavelengthN][-FIELDVALUE...]-seedSEED[-TAG]
//           (-kK for cc and cc-hive, -wavelengthN where N != Ns, the other varied fields by name)
//
// Seeds are 64-bit: config.toml writes those >= 2^63 as decimal strings, JSON as integers.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "learning/train_params.h"

namespace crawlerlab {

// The seed of seed `seed_index` of the run at `p`'s point, `varied` naming the fields its study
// varies beyond arch, suckers, centers and wavelength (those four always count; duplicates and
// order do not matter). Reads p's fields, never p.seed.
std::uint64_t run_seed(std::uint64_t base_seed, const TrainParams& p, const std::vector<std::string>& varied,
                       int seed_index);
// The folder name of the run `p` (its seed included), e.g. "cc-ns12-k2-seed7",
// "hive-ns6-mass0.5-seed42", "hive-ns12-seed9-quick" with `tag` "quick".
std::string run_name(const TrainParams& p, const std::vector<std::string>& varied = {}, std::string_view tag = "");
// The member of crawler or training field `field` of p (its type and value), if it names one.
std::optional<ConstFieldRef> train_field_ref(const TrainParams& p, std::string_view field);
// A field's value as names, seeds and sweep summaries write it ("0.5", "inf", "cc-hive", "true");
// "" for a field no table has.
std::string sweep_value_text(const TrainParams& p, std::string_view field);

}  // namespace crawlerlab
