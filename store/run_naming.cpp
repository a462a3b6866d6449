#include "store/run_naming.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <type_traits>

#include "engine/fields.h"
#include "engine/random.h"

namespace crawlerlab {

namespace {

std::string number_text(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  // Shortest text that reads back as the same double: 0.1 stays "0.1" in names and keys.
#if defined(__cpp_lib_to_chars)
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
#else
  // libc++ 14 (the browser build's) has no floating-point to_chars: the fewest %g digits that
  // read back; the browser lab names no runs, so its names need not match the native ones.
  for (int digits = 1;; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (digits >= 17 || std::strtod(buf, nullptr) == v) return buf;
  }
#endif
}

// The CPG periodicity as names and seeds see it: 0 for N = Ns, the default crawler.
int periodicity(const TrainParams& p) {
  return p.crawler.wavelength == p.crawler.suckers ? 0 : p.crawler.wavelength;
}

// The varied fields beyond the four every point has, once each, by name.
std::vector<std::string> other_fields(const std::vector<std::string>& varied) {
  std::vector<std::string> f;
  for (const auto& v : varied)
    if (v != "arch" && v != "suckers" && v != "centers" && v != "wavelength") f.push_back(v);
  std::sort(f.begin(), f.end());
  f.erase(std::unique(f.begin(), f.end()), f.end());
  return f;
}

}  // namespace

std::optional<ConstFieldRef> train_field_ref(const TrainParams& p, std::string_view field) {
  if (const auto* f = find_field(crawler_fields(), field)) return f->ref(p.crawler);
  if (const auto* t = find_field(train_fields(), field)) return t->ref(p);
  return std::nullopt;
}

std::string sweep_value_text(const TrainParams& p, std::string_view field) {
  const std::optional<ConstFieldRef> r = train_field_ref(p, field);
  if (!r) return "";
  return std::visit(
      [](auto m) -> std::string {
        if constexpr (std::is_same_v<decltype(m), ChoiceView>) {
          return std::string(m.name());
        } else {
          using T = std::remove_const_t<std::remove_pointer_t<decltype(m)>>;
          if constexpr (std::is_same_v<T, bool>) return *m ? "true" : "false";
          else if constexpr (std::is_same_v<T, double>) return number_text(*m);
          else return std::to_string(*m);
        }
      },
      *r);
}

std::uint64_t run_seed(std::uint64_t base_seed, const TrainParams& p, const std::vector<std::string>& varied,
                       int seed_index) {
  // The point's key: decimal digits of N, arch, Ns and K.
  const auto n = static_cast<std::uint64_t>(periodicity(p));
  const auto ns = static_cast<std::uint64_t>(p.crawler.suckers);
  const auto k = static_cast<std::uint64_t>(has_centers(p.arch) ? p.centers : 1);
  const std::uint64_t key = n * 1000000000u + static_cast<std::uint64_t>(static_cast<int>(p.arch)) * 1000000u +
                            ns * 1000u + k;
  std::uint64_t seed = derive_seed(base_seed, key);
  // Three digits hold no larger Ns or K: such points fold them in once more, so none shares a key's seed.
  if (ns >= 1000 || k >= 1000)
    seed = derive_seed(seed, fnv1a64("suckers=" + std::to_string(ns) + ",centers=" + std::to_string(k)));
  for (const auto& f : other_fields(varied)) seed = derive_seed(seed, fnv1a64(f + "=" + sweep_value_text(p, f)));
  // Index 0 is the point's own seed, so that more seeds only add runs.
  if (seed_index > 0) seed = derive_seed(seed, static_cast<std::uint64_t>(seed_index));
  return seed;
}

std::string run_name(const TrainParams& p, const std::vector<std::string>& varied, std::string_view tag) {
  // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "-x" + std::string.
  std::string name(arch_name(p.arch));
  name.append("-ns").append(std::to_string(p.crawler.suckers));
  if (takes_centers(p.arch)) name.append("-k").append(std::to_string(p.centers));
  if (const int n = periodicity(p); n != 0) name.append("-wavelength").append(std::to_string(n));
  for (const auto& f : other_fields(varied)) name.append("-").append(f).append(sweep_value_text(p, f));
  name.append("-seed").append(std::to_string(p.seed));
  if (!tag.empty()) name.append("-").append(tag);
  return name;
}

}  // namespace crawlerlab
