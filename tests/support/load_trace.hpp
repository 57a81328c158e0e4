// Synthetic load-cell traces of a walking (or carried) robot for the foot
// contact tests: alternating feet at 4 steps/s (thesis §8), flat-foot landing
// (the parallelogram legs keep the sole parallel, digest §1), noise, offsets,
// optionally a long stance on one foot in the middle of the walk.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "legkit/sensors/readings.hpp"

namespace legkit::test {

enum class DeadCell { none, stuck_zero, stuck_saturated };

/// The model, per foot f and frame time t (all values documented defaults):
///  * touchdown k at t_k = t_first + k·T + jitter_k (jitter uniform ±timing_jitter_s),
///    k even: left foot, k odd: right foot; the other foot lifts off at t_k + T_ds;
///    with hold_after_step = K ≥ 0 every touchdown after K comes hold_s later, so
///    the foot of step K stands alone for hold_s + T − T_ds (standing on one foot);
///  * total load W = weight_N; after its touchdown a foot takes the share
///    ramp(t − t_k)·(0.6 + 0.4·(t − t_k)/T_ds) in double support (ramp: 0 → 1 over
///    impact_rise_s, the impact), 1 in single support, and 1 minus the other
///    foot's share in its own final double support; 0 in swing;
///  * within a foot the centre of pressure moves from 45% to 65% front over the
///    stance and 0.08 inwards/outwards laterally; cell load = W·share·weight;
///  * reading = cell load + offset_c + N(0, noise_sd_N), clamped to [0, saturation_N];
///    offsets uniform in [offset_min_N, offset_max_N] per cell (fixed per trace);
///  * a dead cell reads exactly 0 or exactly saturation_N;
///  * carried: both shares 0 (only offsets, noise and ±carried_jiggle_N per foot).
struct LoadTraceConfig {
  double frame_dt_s = 0.01;          // 100 frames/s (assumed; thesis §6.1.3: ≥ 80)
  double step_period_s = 0.25;       // 4 steps/s (thesis §8)
  double double_support_s = 0.04;    // assumed
  double impact_rise_s = 0.005;      // assumed
  double timing_jitter_s = 0.01;     // assumed
  double weight_N = 4.8 * 9.81;      // FUmanoid (digest §1)
  double noise_sd_N = 0.3;           // assumed, per cell
  double offset_min_N = -1.0;        // cell-specific offsets (thesis §4.2.1), assumed range
  double offset_max_N = 3.0;
  double saturation_N = 49.0;        // 5 kg cells (thesis §4.2.1)
  double carried_jiggle_N = 0.5;     // swinging legs of a carried robot, assumed
  int steps = 10000;
  int hold_after_step = -1;          // no long stance
  double hold_s = 0.0;
  double t_first_s = 0.5;
  std::array<DeadCell, 2> dead{DeadCell::none, DeadCell::none};
  std::array<std::size_t, 2> dead_cell{0, 0};
};

struct LoadFrame {
  double t_s = 0.0;
  FootLoadCells<double> left, right;
};

class LoadTrace {
 public:
  LoadTrace(const LoadTraceConfig& cfg, unsigned seed) : cfg_(cfg), rng_(seed) {
    std::uniform_real_distribution<double> offset(cfg.offset_min_N, cfg.offset_max_N);
    for (auto& foot_offsets : offset_N)
      for (double& o : foot_offsets) o = offset(rng_);
    std::uniform_real_distribution<double> jitter(-cfg.timing_jitter_s, cfg.timing_jitter_s);
    for (int k = -2; k < cfg.steps; ++k) {
      const double hold = cfg.hold_after_step >= 0 && k > cfg.hold_after_step ? cfg.hold_s : 0.0;
      touchdown_s.push_back(cfg.t_first_s + k * cfg.step_period_s + hold + jitter(rng_));
    }
  }

  /// The foot's load sum lifted and carrying the whole robot (noise-free), as
  /// calibrated before a match.
  [[nodiscard]] double calibrated_lifted_N(std::size_t f) const {
    double offsets = 0.0;
    for (double o : offset_N[f]) offsets += o;
    return offsets;
  }
  [[nodiscard]] double calibrated_loaded_N(std::size_t f) const { return calibrated_lifted_N(f) + cfg_.weight_N; }
  [[nodiscard]] double end_s() const { return touchdown_s.back() + cfg_.step_period_s; }

  /// The frame at time t; carried = robot held in the air.
  LoadFrame frame(double t, bool carried = false) {
    LoadFrame out;
    out.t_s = t;
    for (std::size_t f = 0; f < 2; ++f) {
      std::array<double, 4> w{};
      const double load = carried ? 0.0 : cfg_.weight_N * share(f, t, w);
      std::normal_distribution<double> noise(0.0, cfg_.noise_sd_N);
      std::uniform_real_distribution<double> jiggle(-cfg_.carried_jiggle_N, cfg_.carried_jiggle_N);
      const double extra = carried ? jiggle(rng_) / 4.0 : 0.0;
      auto& cells = f == 0 ? out.left : out.right;
      for (std::size_t c = 0; c < 4; ++c) {
        double r = load * w[c] + offset_N[f][c] + noise(rng_) + extra;
        r = std::clamp(r, 0.0, cfg_.saturation_N);
        if (cfg_.dead[f] != DeadCell::none && cfg_.dead_cell[f] == c)
          r = cfg_.dead[f] == DeadCell::stuck_zero ? 0.0 : cfg_.saturation_N;
        cells.load_N[c] = r;
      }
    }
    return out;
  }

  /// Foot of touchdown index i (index into touchdown_s; i = 0 is step −2).
  [[nodiscard]] static std::size_t foot_of(std::size_t i) { return i % 2; }

  std::array<std::array<double, 4>, 2> offset_N{};
  std::vector<double> touchdown_s;  ///< true touchdown times; entry i is step i − 2

 private:
  /// Share of the weight on foot f at t, and the per-cell weights w (sum 1).
  double share(std::size_t f, double t, std::array<double, 4>& w) const {
    // Latest touchdown of foot f at or before t.
    // touchdown_s is increasing (jitter < T/2): start at the last entry <= t.
    std::ptrdiff_t i = std::upper_bound(touchdown_s.begin(), touchdown_s.end(), t) - touchdown_s.begin() - 1;
    while (i >= 0 && (foot_of(static_cast<std::size_t>(i)) != f || touchdown_s[static_cast<std::size_t>(i)] > t)) --i;
    if (i < 0) return 0.0;
    const double td = touchdown_s[static_cast<std::size_t>(i)];
    const std::size_t next = static_cast<std::size_t>(i) + 1;
    const double next_td = next < touchdown_s.size() ? touchdown_s[next] : 1e300;
    const double lift = next_td + cfg_.double_support_s;
    if (t >= lift) return 0.0;
    const auto landing = [&](double since) {
      const double ramp = std::min(1.0, since / cfg_.impact_rise_s);
      return ramp * (0.6 + 0.4 * std::min(1.0, since / cfg_.double_support_s));
    };
    double s = 1.0;
    if (t < td + cfg_.double_support_s) s = landing(t - td);
    if (t >= next_td) s = 1.0 - landing(t - next_td);
    const double phase = (t - td) / (lift - td);
    const double front = 0.45 + 0.2 * phase;
    const double left = 0.5 + (f == 0 ? -0.08 : 0.08) * (2.0 * phase - 1.0);
    w = {(1 - front) * left, (1 - front) * (1 - left), front * left, front * (1 - left)};
    return s;
  }

  LoadTraceConfig cfg_;
  std::mt19937 rng_;
};

}  // namespace legkit::test
