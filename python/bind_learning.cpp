// Policies, simulate() and train() from Python: the command line's composition of learning/
// and store/ (the same policy names, files and run folders as --policy, the same evaluation
// as `simulate`, the same run folder as `train`).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "engine/crawler.h"
#include "engine/random.h"
#include "io/errors.h"
#include "learning/architecture.h"
#include "learning/controller.h"
#include "learning/evaluation.h"
#include "learning/fixed_policies.h"
#include "learning/q_learner.h"
#include "learning/trainer.h"
#include "python/bindings.h"
#include "python/params.h"
#include "store/audience.h"
#include "store/policy_arg.h"
#include "store/run_folder.h"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace crawlerlab::python {

namespace {

// A controller for crawlers of one set of parameters, with the random generator it draws from.
class Policy {
 public:
  Policy(const std::string& source, const CrawlerParams& p, std::uint64_t seed)
      : p_(p),
        controller_(make_policy_arg(source, p, "policy", Audience::python)),
        rng_(seed),
        adhesion_(static_cast<size_t>(p.suckers)) {}
  // The adhesions this policy chooses for the crawler's current observation.
  py::array_t<std::uint8_t> act(const Crawler& c) {
    if (c.suckers() != p_.suckers)
      throw py::value_error("crawler: has " + std::to_string(c.suckers()) + " suckers, the policy was made for " +
                            std::to_string(p_.suckers));
    controller_->act(c, rng_, adhesion_);
    py::array_t<std::uint8_t> out(static_cast<py::ssize_t>(adhesion_.size()));
    std::copy(adhesion_.begin(), adhesion_.end(), out.mutable_data());
    return out;
  }
  void reseed(std::uint64_t seed) { rng_.reseed(seed); }
  std::string name() const { return controller_->name(); }
  Controller& controller() { return *controller_; }
  const CrawlerParams& params() const { return p_; }

 private:
  CrawlerParams p_;
  std::unique_ptr<Controller> controller_;
  Rng rng_;
  std::vector<std::uint8_t> adhesion_;
};

// The numbers `crawlerlab simulate --json` prints, for the same options (--fail, --fail-sucker:
// fail, fail_suckers).
py::dict simulate(const std::string& policy, int suckers, long long steps, std::uint64_t seed, int fail,
                  const std::vector<int>& fail_suckers, const py::kwargs& kw) {
  const CrawlerParams p = crawler_params(suckers, kw);
  if (steps < 1) throw py::value_error("steps: must be >= 1");
  const FailureSpec failures = failure_spec(fail, fail_suckers, p.suckers);
  Policy pol(policy, p, seed);
  EvalOptions eo;
  eo.steps = steps;
  eo.seed = seed;
  eo.failures = failures;
  EvalResult r;
  {
    py::gil_scoped_release release;
    r = evaluate(p, pol.controller(), eo);
  }
  py::dict d;
  d["suckers"] = p.suckers;
  d["wavelength"] = wavelength_of(p);
  d["policy"] = pol.name();
  d["steps"] = r.steps;
  d["equilibration_steps"] = p.equilibration_steps;
  d["seed"] = seed;
  d["dynamics"] = p.periodic ? "periodic" : (p.mass > 0 ? "damped" : "overdamped");
  d["velocity"] = r.velocity;
  d["cm_start"] = r.cm_start;
  d["cm_end"] = r.cm_end;
  d["steps_per_second"] = r.seconds > 0 ? static_cast<double>(r.steps) / r.seconds : 0.0;
  d["failing_random"] = failures.random_count;
  d["failing_suckers"] = failures.persistent;
  return d;
}

const char* phase_name(TrainPhase ph) {
  switch (ph) {
    case TrainPhase::training: return "training";
    case TrainPhase::exploration: return "exploration";
    default: return "done";
  }
}

// Trains into run folder `dir`: a new run there (the folder must hold none, or one stopped before
// its first checkpoint), or with `resume` the checkpointed run of configuration `p` there, as
// `crawlerlab train --resume` does. `progress(dict)` after each episode. Ctrl-C checkpoints the
// run and raises KeyboardInterrupt. Refusals name Python's arguments (out, resume), not options.
void train_into(const TrainParams& p, const std::string& dir, const py::object& progress, bool resume) {
  const HeldRun held = HeldRun::hold(dir, &p, resume ? RunUse::resume : RunUse::start, "out", false, Audience::python);
  const RunFolder& folder = held.folder();
  const bool fresh = held.state() != RunState::resumable;
  const std::unique_ptr<Trainer> t = held.trainer();  // a damaged checkpoint: OSError, the file kept
  TrainHooks hooks;
  std::optional<py::error_already_set> error;
  if (!progress.is_none()) {
    hooks.on_episode = [&](const EpisodeInfo& e) {
      py::gil_scoped_acquire gil;
      if (error || !e.report || !e.report->row) return;
      const CurveRow& row = *e.report->row;
      py::dict d;
      d["phase"] = phase_name(row.phase);
      d["attempt"] = row.attempt;
      d["episode"] = row.episode;
      d["steps"] = row.steps;
      d["epsilon"] = row.epsilon;
      d["alpha"] = row.alpha;
      d["g"] = row.g;
      d["frozen_tables"] = e.report->frozen_tables;
      d["steps_per_second"] = e.steps_per_second;
      try {
        progress(d);
      } catch (py::error_already_set& err) {
        error = std::move(err);  // raised once the run has stopped with a checkpoint
      }
    };
  }
  hooks.should_stop = [&] {
    py::gil_scoped_acquire gil;
    if (error) return true;
    if (PyErr_CheckSignals() != 0) {
      error = py::error_already_set();
      return true;
    }
    return false;
  };
  // What is left behind when training fails is the command line's choice too: a run that would
  // fail the same way on every resume goes, one with a checkpoint stays to be resumed.
  try {
    py::gil_scoped_release release;
    folder.train(*t, hooks);
  } catch (const NumericalInstability&) {
    if (fresh) held.discard();
    throw;
  } catch (const TableMemoryError& e) {
    if (fresh) held.discard();
    throw std::runtime_error(e.fact() + " (pass a larger max_table_gb=)");
  } catch (...) {
    if (fresh && !folder.has_checkpoint()) held.discard();
    throw;
  }
  if (error) throw std::move(*error);
}

py::list policies_of(const std::string& dir) {
  const RunFolder folder = RunFolder::open(dir, "run");
  const PolicySet set = folder.read_policies();
  py::list out;
  for (const auto& s : set.policies()) {
    py::dict d;
    d["velocity"] = s.velocity;
    d["multiplicity"] = s.multiplicity;
    d["first_episode"] = s.first_episode;
    out.append(d);
  }
  return out;
}

}  // namespace

void bind_learning(py::module_& m) {
  // Bad input is ValueError (the field named), files that cannot be read or written OSError.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const FileError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });

  m.def(
      "local_states",
      [](const Crawler& c) {
        // The distributed architecture's rows: each sucker's own table (tail and head 0..1,
        // inner 0..3), the observation the learners use (learning/architecture.h).
        const int ns = c.suckers();
        std::vector<std::uint32_t> states(static_cast<size_t>(ns));
        sucker_states(c.spring_bits().data(), ns, sucker_row(ArchKind::distributed, ns, 0, kTailPush),
                      sucker_row(ArchKind::distributed, ns, ns - 1, kHeadPush), states.data());
        return states;
      },
      py::arg("crawler"),
      "Each sucker's local state (tail and head 0..1, inner suckers 0..3: left spring bit * 2 + right spring bit), "
      "as the distributed learners observe it");
  m.def("fixed_policies", [] {
    std::vector<std::string> names;
    for (auto n : fixed_policy_names()) names.emplace_back(n);
    return names;
  }, "Names of the built-in policies (reference-hive, pulse, random, ...)");

  py::class_<Policy>(m, "Policy", "A policy for crawlers of given parameters: act(crawler) -> adhesions")
      .def(py::init([](const std::string& source, int suckers, std::uint64_t seed, const py::kwargs& kw) {
             return std::make_unique<Policy>(source, crawler_params(suckers, kw), seed);
           }),
           py::arg("source"), py::arg("suckers") = 12, py::arg("seed") = 1,
           "Policy(source, suckers=12, seed=1, **params): a built-in name, a policy JSON file or a train run folder")
      .def("act", &Policy::act, py::arg("crawler"), "The adhesions (uint8, one per sucker) for the crawler's observation now")
      .def("reseed", &Policy::reseed, py::arg("seed"), "Restarts the random stream (random policies)")
      .def_property_readonly("name", &Policy::name)
      .def_property_readonly("suckers", [](const Policy& p) { return p.params().suckers; });

  m.def("simulate", &simulate, py::arg("policy") = "reference-hive", py::arg("suckers") = 12, py::arg("steps") = 20000,
        py::arg("seed") = 1, py::arg("fail") = 0, py::arg("fail_suckers") = std::vector<int>{},
        "simulate(policy='reference-hive', suckers=12, steps=20000, seed=1, fail=0, fail_suckers=(), **params) -> the "
        "numbers of `crawlerlab simulate --json`: equilibration, then `steps` steps of the policy; velocity is vbar. "
        "fail: that many random suckers fail each step, or fail_suckers: these always (a failing sucker adheres at "
        "random)");

  m.def("_train_into",
        [](const std::string& arch, int suckers, std::uint64_t seed, const std::string& dir, const py::object& progress,
           bool resume, const py::kwargs& kw) { train_into(train_params(arch, suckers, seed, kw), dir, progress, resume); },
        py::arg("arch"), py::arg("suckers"), py::arg("seed"), py::arg("dir"), py::arg("progress"), py::arg("resume") = false);
  m.def("_policies_of", &policies_of, py::arg("dir"));
  m.def("_check_train_params",
        [](const std::string& arch, int suckers, std::uint64_t seed, const py::kwargs& kw) { train_params(arch, suckers, seed, kw); },
        py::arg("arch"), py::arg("suckers"), py::arg("seed"));
}

}  // namespace crawlerlab::python
