#include "ui/lab/lab_link.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>

#include "io/errors.h"
#include "learning/architecture.h"
#include "learning/fixed_policies.h"

namespace crawlerlab::lab {

namespace {

// Most suckers and steps a link may ask for: what the lab's panel offers, and simulate's bound.
constexpr int kMaxSuckers = 64;
constexpr long long kMaxSteps = 1000000000;

std::string decoded(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '+') {
      out += ' ';
    } else if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) && std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
      out += static_cast<char>(std::strtol(std::string(s.substr(i + 1, 2)).c_str(), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

[[noreturn]] void bad(const std::string& name, const std::string& value, const std::string& why) {
  throw InputError(name + "=" + value + ": " + why);
}

long long integer(const std::string& name, const std::string& value, long long lo, long long hi) {
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(value.c_str(), &end, 10);
  if (value.empty() || *end != '\0' || errno == ERANGE || v < lo || v > hi)
    bad(name, value, "must be a whole number in " + std::to_string(lo) + ".." + std::to_string(hi));
  return v;
}

double number(const std::string& name, const std::string& value, double lo, double hi) {
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0' || !std::isfinite(v) || v < lo || v > hi)
    bad(name, value, "must be a number in " + std::to_string(static_cast<long long>(lo)) + ".." +
                         std::to_string(static_cast<long long>(hi)));
  return v;
}

}  // namespace

const char* lab_link_parameters() {
  return "policy=NAME (a fixed policy), suckers=N (2..64), train=ARCH (distributed, hive, cc, cc-hive, "
         "central), centers=K (cc, cc-hive), rate=R (episodes per second, 0 = fastest), fail=F "
         "(random failing suckers), steps=S (simulate's protocol: equilibration, then S steps; "
         "reports the velocity), seed=K";
}

LabLink parse_lab_link(std::string_view query) {
  if (!query.empty() && query.front() == '?') query.remove_prefix(1);
  LabLink link;
  std::set<std::string> seen;
  std::string policy, train;
  bool fail_given = false;
  while (!query.empty()) {
    const std::size_t amp = query.find('&');
    const std::string_view item = query.substr(0, amp);
    query = amp == std::string_view::npos ? std::string_view{} : query.substr(amp + 1);
    if (item.empty()) continue;
    const std::size_t eq = item.find('=');
    const std::string name = decoded(item.substr(0, eq));
    const std::string value = eq == std::string_view::npos ? "" : decoded(item.substr(eq + 1));
    if (!seen.insert(name).second) bad(name, value, "given twice");
    if (name == "policy") {
      policy = value;
    } else if (name == "suckers") {
      link.settings.suckers = static_cast<int>(integer(name, value, 2, kMaxSuckers));
    } else if (name == "train") {
      train = value;
    } else if (name == "centers") {
      link.settings.centers = static_cast<int>(integer(name, value, 1, kMaxSuckers));
    } else if (name == "rate") {
      link.rate = number(name, value, 0, 1000);
    } else if (name == "fail") {
      link.fail = static_cast<int>(integer(name, value, 0, kMaxSuckers));
      fail_given = true;
    } else if (name == "steps") {
      link.steps = integer(name, value, 1, kMaxSteps);
    } else if (name == "seed") {
      link.settings.seed = static_cast<std::uint64_t>(integer(name, value, 0, (1LL << 53)));
    } else {
      throw InputError(name + ": not a parameter of the lab's link (it takes " + lab_link_parameters() + ")");
    }
  }
  if (!policy.empty() && !train.empty()) throw InputError("policy=" + policy + ": give policy or train, not both");
  if (!policy.empty()) {
    bool known = false;
    std::string names;
    for (auto n : fixed_policy_names()) {
      known = known || n == policy;
      names += (names.empty() ? "" : ", ") + std::string(n);
    }
    if (!known) bad("policy", policy, "not a fixed policy (" + names + ")");
    link.settings.controller = ControllerKind::fixed;
    link.settings.fixed_policy = policy;
  }
  if (!train.empty()) {
    const auto arch = arch_from_name(train);
    if (!arch) bad("train", train, "not an architecture (" + joined_arch_names() + ")");
    link.settings.controller = ControllerKind::train;
    link.settings.arch = *arch;
    link.train = true;
  }
  if (fail_given && link.fail > link.settings.suckers)
    bad("fail", std::to_string(link.fail), "more than the " + std::to_string(link.settings.suckers) + " suckers");
  if (link.steps > 0 && link.train) bad("steps", std::to_string(link.steps), "plays a policy: not with train");
  return link;
}

}  // namespace crawlerlab::lab
