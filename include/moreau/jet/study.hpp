// SPDX-License-Identifier: MIT
// Study points and studies for any world Config (MODEL.md §7: "ensembles of independent
// samples"): a point is one jet_parameters run with N seeds, each analysed, then pooled; a study
// is a list of points, such as the paper's (paper_study_points). Seeds of a point and points of
// a study run on `jobs` threads. Every run is independent and deterministic in its seed, and the
// results are kept in seed and point order, so the figures are the same for any thread count.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include <moreau/core/error.hpp>
#include <moreau/jet/abrasive_jet.hpp>
#include <moreau/jet/analysis.hpp>
#include <moreau/jet/erosion.hpp>
#include <moreau/jet/exit_statistics.hpp>
#include <moreau/jet/impact_diagnostics.hpp>
#include <moreau/jet/jet_run.hpp>
#include <moreau/jet/run_store.hpp>
#include <moreau/post/double_gaussian_fit.hpp>
#include <moreau/scene/observers.hpp>

namespace moreau::jet {

/// Which footprint fits a point reports: eq. 4 alone (the paper's), or also the double Gaussian
/// (post/double_gaussian_fit.hpp) of the same seed-averaged rings.
enum class footprint_fit { single, double_gaussian };

/// One point of a study: its runs (sensor data kept for the ring profiles), analysed and pooled.
struct study_point {
  double h_mm = 0, cv_percent = 0;
  ensemble_result ensemble;
  std::vector<jet_run> runs;                       ///< one per seed, in seed order
  std::vector<impact_summary> impact;              ///< per seed, with diagnostics
  std::vector<impact_diagnostics> diagnostics;     ///< per seed, with diagnostics
  std::optional<post::double_gaussian_fit_result> double_fit;  ///< of the pooled rings, with footprint_fit::double_gaussian
  std::optional<exit_statistics> exit;             ///< the seeds' exit crossings, with a launch by the stream
  std::optional<erosion_result> erosion;           ///< with point_options::erosion
  double wall_s = 0;                               ///< wall time of the point [s]
  std::size_t stored_runs = 0;                     ///< runs taken from point_options::run_store, not flown [-]
};

/// How a point is run.
struct point_options {
  int seeds = 1;             ///< seeds p.seed, p.seed + 1, … [-]
  unsigned jobs = 1;         ///< threads over the seeds (1 with a user observer: it sees one run at a time) [-]
  bool diagnostics = false;  ///< sample the impact (impact_diagnostics) during each flight
  footprint_fit fit = footprint_fit::single;  ///< also fit the double Gaussian to the pooled rings
  erosion_options erosion{};  ///< with a model: record the target impacts and compute the erosion
  /// Folder of finished runs (run_store.hpp): each run is written there as it finishes, and a run
  /// already there is read instead of flown, so a study killed half-way resumes. Empty: none.
  std::filesystem::path run_store{};
};

[[nodiscard]] inline impact_diagnostics_parameters diagnostics_parameters(const jet_parameters& p) {
  return {.standoff = p.standoff, .canon_radius = p.canon_diameter / 2, .exit_velocity = p.launch_velocity(),
          .mean_diameter = 0.5 * (p.bead_diameter_min + p.bead_diameter_max)};
}

namespace detail {
// Observer of one flight: the user's and, with diagnostics, the impact sampler.
template <class Observer> struct flight_observer {
  Observer& user;
  impact_diagnostics* impact;
  template <class World> void operator()(const World& w, const step_report& r) {
    user(w, r);
    if (impact) (*impact)(w, r);
  }
};

// Runs task(k) for k = 0 .. count−1 on up to `jobs` threads (in this thread when jobs is 1).
template <class Task> void for_each_index(std::size_t count, unsigned jobs, Task&& task) {
  const std::size_t threads = std::min<std::size_t>(std::max(1u, jobs), count);
  if (threads <= 1) {
    for (std::size_t k = 0; k < count; ++k) task(k);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_lock;
  const auto worker = [&] {
    for (std::size_t k = next++; k < count; k = next++) {
      try {
        task(k);
      } catch (...) {
        const std::lock_guard lock(failure_lock);
        if (!failure) failure = std::current_exception();
        next = count;
      }
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t j = 0; j < threads; ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

// A point from its runs in seed order (and their impact samplers, with diagnostics): each run
// analysed, then the seeds pooled, fitted as `fit` asks, their erosion computed as `erosion`
// asks. `out` holds the point's h and Cv.
inline study_point analyze_point(study_point out, std::vector<jet_run> runs,
                                 std::vector<std::optional<impact_diagnostics>>& impact, double wall_s,
                                 footprint_fit fit = footprint_fit::single, const erosion_options& erosion = {}) {
  std::vector<jet_result> results;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    out.runs.push_back(std::move(runs[k]));
    results.push_back(analyze(out.runs.back()));
    if (k < impact.size() && impact[k]) {
      out.impact.push_back(impact[k]->summarize(results.back().profile.window_begin, results.back().profile.window_end));
      out.diagnostics.push_back(std::move(*impact[k]));
    }
  }
  if (erosion.model != erosion_model::none) out.erosion = analyze_erosion(out.runs, results, erosion);
  out.ensemble = summarize_ensemble(std::move(results));
  if (fit == footprint_fit::double_gaussian) out.double_fit = post::fit_double_gaussian(out.ensemble.pooled.profile);
  if (!out.runs.empty() && out.runs.front().exit)
    out.exit = summarize_exit(out.runs, out.runs.front().parameters.canon_flow.exit_rings);
  out.wall_s = wall_s;
  return out;
}
}  // namespace detail

/// Runs point `p` with o.seeds seeds from p.seed. `progress(fraction)` is called as the flights
/// advance (from one thread at a time); `observer(world, report)` after every flight step, and
/// then the seeds run one after the other whatever o.jobs.
template <class Config = jet_config, class Progress = no_progress, class Observer = null_observer>
[[nodiscard]] study_point run_point(jet_parameters p, const point_options& o, Progress&& progress = {},
                                    Observer&& observer = {}) {
  require(o.seeds >= 1, "moreau::jet::run_point", "needs at least one seed; seeds", o.seeds);
  o.erosion.validate("moreau::jet::run_point");
  require(o.seeds == 1 || (p.checkpoint_every == 0 && p.restart_file.empty()), "moreau::jet::run_point",
          "a checkpoint file belongs to one run: checkpoint or restart with one seed; seeds", o.seeds);
  study_point out;
  out.h_mm = p.standoff * 1e3;
  out.cv_percent = p.abrasive_volume_ratio * 100;
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t n = std::size_t(o.seeds);
  constexpr bool user_observer = !std::is_same_v<std::remove_cvref_t<Observer>, null_observer>;
  std::optional<run_store> store;
  if (!o.run_store.empty()) {
    require(!user_observer && !o.diagnostics && p.checkpoint_every == 0 && p.restart_file.empty(),
            "moreau::jet::run_point",
            "a store of finished runs keeps the runs, not what an observer, the diagnostics or a checkpoint saw; "
            "run_store",
            o.run_store.string());
    store.emplace(run_store_for<Config>(o.run_store));
  }
  std::atomic<std::size_t> stored{0};
  const unsigned jobs = user_observer ? 1u : o.jobs;
  std::vector<std::optional<jet_run>> runs(n);
  std::vector<std::optional<impact_diagnostics>> impact(n);
  std::vector<double> fraction(n, 0.0);
  std::mutex progress_lock;
  detail::for_each_index(n, jobs, [&](std::size_t k) {
    jet_parameters q = p;
    q.seed = p.seed + std::uint64_t(k);
    q.record_impacts = q.record_impacts || o.erosion.model != erosion_model::none;
    if (o.diagnostics) impact[k].emplace(diagnostics_parameters(q));
    if (store)
      if (auto kept = store->load(q)) {
        runs[k].emplace(std::move(*kept));
        ++stored;
        return;
      }
    detail::flight_observer<std::remove_reference_t<Observer>> both{observer, impact[k] ? &*impact[k] : nullptr};
    runs[k].emplace(run_jet<Config>(
        q,
        [&](double f) {
          const std::lock_guard lock(progress_lock);
          fraction[k] = f;
          double sum = 0;
          for (const double x : fraction) sum += x;
          progress(sum / double(n));
        },
        both));
    if (store) store->save(*runs[k]);
  });
  std::vector<jet_run> done;
  for (auto& run : runs) done.push_back(std::move(*run));
  out.stored_runs = stored;
  return detail::analyze_point(std::move(out), std::move(done), impact,
                               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), o.fit,
                               o.erosion);
}

/// The paper's study (Laniel et al. 2017, Fig. 7–9; MODEL.md §7) from the base parameters `p`:
/// Cv = 0 at h = 0, 3, 4, …, 10 mm, then h = 10 mm at Cv = 1, 1.5, …, 5 %.
[[nodiscard]] inline std::vector<jet_parameters> paper_study_points(const jet_parameters& p) {
  std::vector<jet_parameters> points;
  for (const double h : {0.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0}) {
    points.push_back(p);
    points.back().standoff = 1e-3 * h;
    points.back().abrasive_volume_ratio = 0;
  }
  for (const double cv : {1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0}) {
    points.push_back(p);
    points.back().standoff = 10e-3;
    points.back().abrasive_volume_ratio = 1e-2 * cv;
  }
  return points;
}

/// Runs every point with o.seeds seeds, the points on o.jobs threads (the seeds of a point one
/// after the other). `done(point, finished, total)` is called as each point finishes, one call at
/// a time. Returns the points in the order given.
template <class Config = jet_config, class Done>
[[nodiscard]] std::vector<study_point> run_study(const std::vector<jet_parameters>& points, const point_options& o,
                                                 Done&& done) {
  for (const auto& p : points)
    require(p.checkpoint_every == 0 && p.restart_file.empty(), "moreau::jet::run_study",
            "a study does not checkpoint its points (one file per run); checkpoint_every", p.checkpoint_every);
  std::vector<study_point> results(points.size());
  std::mutex lock;
  std::size_t finished = 0;
  point_options each = o;
  each.jobs = 1;
  detail::for_each_index(points.size(), o.jobs, [&](std::size_t k) {
    results[k] = run_point<Config>(points[k], each);
    const std::lock_guard guard(lock);
    done(std::as_const(results[k]), ++finished, points.size());
  });
  return results;
}

}  // namespace moreau::jet
