// SPDX-License-Identifier: MIT
// The target-plane sensor of the AWJ model (MODEL.md §5, steps 1–3), an observer: after each
// step it bins the normal impulses p_n of the contacts with the target into concentric rings
// [iΔr, (i+1)Δr) around the jet axis (contact point = bead centre projected on the plane) and
// records the total force F(t_n) = Σ p_n/Δt. Ring sums per step are kept so that any averaging
// window can be applied afterwards (window sensitivity, MODEL.md §8.2 item 6).
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include <moreau/core/error.hpp>
#include <moreau/core/math.hpp>
#include <moreau/report/step_report.hpp>
#include <moreau/scene/world.hpp>

namespace moreau::jet {

struct ring_layout {
  double ring_width = 0.1e-3;   ///< Δr [m]
  double max_radius = 2e-3;     ///< rings out to this radius [m]
  [[nodiscard]] std::size_t ring_count() const noexcept {
    return static_cast<std::size_t>(std::llround(max_radius / ring_width));
  }
  void validate(const char* where) const {
    require_positive(ring_width, where, "ring_width");
    require_positive(max_radius, where, "ring max_radius");
    require(max_radius >= ring_width, where, "ring max_radius must be >= ring_width", max_radius);
  }
};

class target_sensor {
 public:
  target_sensor(wall_handle target, vec3<double> axis_point, ring_layout rings)
      : target_(target), axis_point_(axis_point), rings_(rings) {
    rings_.validate("moreau::jet::target_sensor");
  }

  template <class World> void operator()(const World& w, const step_report&) {
    const std::size_t n_rings = rings_.ring_count();
    const std::size_t offset = ring_impulse_.size();
    ring_impulse_.resize(offset + n_rings, 0.0);
    double total = 0;
    const auto contacts = w.contacts();
    for (std::size_t k = 0; k < contacts.size(); ++k) {
      if (!w.touches(k, target_)) continue;
      double p_n;
      if constexpr (World::is_compliant)
        p_n = double(contacts[k].force.dot(contacts[k].normal)) * w.last_dt();
      else if constexpr (World::record_type::has_tangent)
        p_n = double(contacts[k].impulse[0]);
      else
        p_n = double(contacts[k].impulse);
      total += p_n;
      const vec3<double> x = w.bodies().position[contacts[k].a].template cast<double>() - axis_point_;
      const double r = std::hypot(x.x(), x.y());
      const auto ring = static_cast<std::size_t>(r / rings_.ring_width);
      if (ring < n_rings) ring_impulse_[offset + ring] += p_n;
      else outside_impulse_ += p_n;
    }
    time_.push_back(w.time());
    dt_.push_back(w.last_dt());
    force_.push_back(total / w.last_dt());
  }

  [[nodiscard]] const std::vector<double>& times() const noexcept { return time_; }      ///< t_n at step end [s]
  [[nodiscard]] const std::vector<double>& forces() const noexcept { return force_; }    ///< F(t_n) [N]
  [[nodiscard]] const ring_layout& rings() const noexcept { return rings_; }
  /// Σ p_n in ring i at step n [N s].
  [[nodiscard]] double ring_impulse(std::size_t step, std::size_t ring) const noexcept {
    return ring_impulse_[step * rings_.ring_count() + ring];
  }
  /// Impulse that landed beyond the last ring over the whole run [N s].
  [[nodiscard]] double outside_impulse() const noexcept { return outside_impulse_; }

  /// Time-averaged ring pressures P̄_i = Σ_{n∈window} Σ_ring p_n / ((t_b − t_a) A_i) over steps
  /// [first, last), and F̄ = Σ p_n/(t_b − t_a) (all of the target) [Pa], [N].
  void average(std::size_t first, std::size_t last, std::vector<double>& pressure, double& mean_force) const {
    const std::size_t n_rings = rings_.ring_count();
    pressure.assign(n_rings, 0.0);
    double duration = 0, impulse = 0;
    for (std::size_t s = first; s < last; ++s) {
      duration += dt_[s];
      impulse += force_[s] * dt_[s];
      for (std::size_t i = 0; i < n_rings; ++i) pressure[i] += ring_impulse(s, i);
    }
    for (std::size_t i = 0; i < n_rings; ++i) {
      const double r0 = double(i) * rings_.ring_width, r1 = r0 + rings_.ring_width;
      pressure[i] /= duration * math::pi<double> * (r1 * r1 - r0 * r0);
    }
    mean_force = duration > 0 ? impulse / duration : 0.0;
  }

 private:
  wall_handle target_;
  vec3<double> axis_point_;
  ring_layout rings_;
  std::vector<double> time_, dt_, force_, ring_impulse_;
  double outside_impulse_ = 0;
};

}  // namespace moreau::jet
