// The push test of thesis §8.3 with the walker's stabilisers
// (legkit/stabilize/): the FUmanoid walking in place and forward is hit by
// the 1.5 m, 250 g pendulum at the thesis' energies (1.0, 1.5, 2.5, 3.5 J)
// and beyond (4.5, 5.5 J), from the left and the right (alternating), the
// impact phase uniform over the gait cycle (seeded: run k uses seed 7000 + k,
// the same pushes for every configuration); survival = no fall within 3 s.
//
//   push_experiments [--runs N] [--quick] [--frontback] [--readme FILE]
//                    [--energy E]... [--config PREFIX] [--verbose] [--csv PREFIX] [--set NAME=VALUE]...
//
// --runs: pushes per cell (default 20); --quick: 4 pushes, energies 2.5 and
// 3.5 J only; --frontback: also pushes from the front and the back;
// --frontback-only: only those (README block push_experiments_frontback);
// --plot DIR: instead, the plot of one 3.5 J push without and with the
// recommended stabilisers (DIR/push_3p5J.{csv,gp,png}); --render DIR: the
// same push recorded, stabilisers off and on (DIR/push_none.*, push_stabilised.*,
// side by side in DIR/push_side_by_side.mp4; the two animations copied to
// docs/img/push_none.webp, push_stabilised.webp);
// --tilt-arms: instead, tilt reduction against a 1.5° hip roll offset and
// counter arm swing against yaw drift, on vs off, --runs walks each over 6 m
// (README block push_experiments_tilt_arms);
// --phases: instead, the 3.5 J sideways test on 2 × --runs pushes (default
// 100; seeds 7000 + k and 9000 + k) for none, the thesis' pair and the best,
// each push classed by where it found the gait (toward the swing or the
// stance foot, early or late in the step; README block push_experiments_phases);
// --readme: replace the block between <!-- push_experiments:begin --> and
// <!-- push_experiments:end --> in FILE with the tables (only at >= 20 runs);
// --energy, --config (name prefix), --verbose (each push on stderr), --csv
// PREFIX (each run's harness CSV), --set NAME=VALUE (a stabiliser parameter,
// see apply_overrides), --seed-base S (push k: seed S + k; tune on other
// seeds than the table's 7000): for tuning.
#include "push_test.hpp"
#include "report.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace sim = legkit::sim;
using sim::Report;
using sim::replace_block;

namespace {

struct Config {
  const char* name;
  std::optional<sim::StabilizerSetup> stabilizer;
};

/// The configurations compared; "best" is the recommended default of the README.
/// --set NAME=VALUE overrides (for tuning; the README table uses the defaults).
std::vector<std::pair<std::string, double>> g_overrides;

void apply_overrides(sim::StabilizerSetup& s) {
  for (const auto& [k, v] : g_overrides) {
    if (k == "kp") s.ankle_params.pd.kp = s.hip_params.pd.kp = v;
    else if (k == "kd") s.ankle_params.pd.kd = s.hip_params.pd.kd = v;
    else if (k == "dead_band") s.ankle_params.pd.dead_band = s.hip_params.pd.dead_band = v;
    else if (k == "nominal_rate") s.ankle_params.pd.nominal_rate = s.hip_params.pd.nominal_rate = v;
    else if (k == "threshold") s.ankle_params.threshold_rad = s.hip_params.threshold_rad = v;
    else if (k == "ratio") s.hip_params.ratio = v;
    else if (k == "ankle_tau") s.ankle_params.output_tau_s = v;
    else if (k == "max_hip") s.hip_params.max_hip_rad = v;
    else if (k == "hold") s.hip_params.hold_step = v != 0.0;
    else if (k == "cap_gain") s.capture_params.step_gain = v;
    else if (k == "cap_db") s.capture_params.dead_band_m = v;
    else if (k == "cap_max") s.capture_params.max_step_m = v;
    else if (k == "cap_rate") s.capture_params.max_rate_m_s = v;
    else if (k == "cap_tau") s.capture_params.return_tau_s = v;
    else if (k == "cap_cop") s.capture_params.cop_weight = v;
    else if (k == "cap_inward") s.capture_params.max_inward_m = v;
    else if (k == "sag_kp") s.sagittal_params.pd.kp = v;
    else if (k == "sag_db") s.sagittal_params.pd.dead_band = v;
    else if (k == "sag_threshold") s.sagittal_params.threshold_rad = v;
    else if (k == "v") s.v_feet = v != 0.0;
    else if (k == "spread") s.v_params.spread_rad = v;
    else if (k == "tilt_ki") s.tilt_params.ki_m_per_s = v;
    else if (k == "tilt_max") s.tilt_params.max_shift_m = v;
    else if (k == "tilt_err") s.tilt_params.max_error_s = v;
    else if (k.rfind("gyro_", 0) == 0) {
      s.gyro = true;
      if (k == "gyro_hr") s.gyro_params.hip_roll_per_rad_s = v;
      else if (k == "gyro_ar") s.gyro_params.ankle_roll_per_rad_s = v;
      else if (k == "gyro_hp") s.gyro_params.hip_pitch_per_rad_s = v;
      else if (k == "gyro_ap") s.gyro_params.ankle_pitch_per_rad_s = v;
      else if (k == "gyro_max") s.gyro_params.max_rad = v;
      else if (k == "gyro_legs") s.gyro_params.legs = static_cast<legkit::stabilize::LegSet>(int(v));
      else std::fprintf(stderr, "push_experiments: unknown --set %s\n", k.c_str());
    }
    else std::fprintf(stderr, "push_experiments: unknown --set %s\n", k.c_str());
  }
}

std::vector<Config> configs() {
  sim::StabilizerSetup ankle = sim::ankle_stabilizer();
  sim::StabilizerSetup thesis = sim::thesis_stabilizer();
  sim::StabilizerSetup best = sim::recommended_stabilizer();
  sim::StabilizerSetup sagittal = sim::sagittal_stabilizer();
  apply_overrides(ankle);
  apply_overrides(thesis);
  apply_overrides(best);
  apply_overrides(sagittal);
  return {{"none", std::nullopt},
          {"ankle", ankle},
          {"ankle + hip (thesis)", thesis},
          {"best: ankle + capture point", best},
          {"best + sagittal ankle", sagittal}};
}

/// The sagittal ankle strategy only where it has something to do: pushes from the front and the back.
bool for_direction(const Config& c, sim::PushFrom from) {
  return c.stabilizer && c.stabilizer->sagittal_ankle ? from == sim::PushFrom::front : true;
}

/// Push k of seed set `base`: its impact phase (uniform over the gait cycle,
/// seed base + k) and side (the pair's first for even k).
std::pair<double, sim::PushFrom> push_k(unsigned base, int k, const std::pair<sim::PushFrom, sim::PushFrom>& dir) {
  std::mt19937 rng(base + static_cast<unsigned>(k));
  const double phase = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
  return {phase, k % 2 == 0 ? dir.first : dir.second};
}

std::string pct(int ok, int n) {
  char b[64];
  std::snprintf(b, sizeof b, "%d %% (%d/%d)", n ? (100 * ok + n / 2) / n : 0, ok, n);
  return b;
}

/// Tilt reduction (a hip roll servo's zero off by `offset_deg`) and counter
/// arm swing (yaw drift), each on vs off: the FUmanoid walks the 6 m field
/// straight at 0.15 m/s, `runs` perturbed runs each (seed 11000 + run).
void tilt_and_arms(Report& rep, int runs, double offset_deg) {
  const auto walk = [&](bool tilt, bool arms, bool offset, int r) {
    sim::WalkSetup s;
    s.behaviour = sim::constant_walk({0.15, 0.0, 0.0});
    s.duration_s = 60.0;
    s.start_x_m = -3.0;
    s.finish_x_m = 3.0;
    s.perturb.enabled = true;
    s.perturb.seed = 11000U + static_cast<std::uint32_t>(r);
    s.perturb.yaw_deg = 0.0;
    if (offset) {
      s.perturb.offset_joints = {1};  // the left HIP_ROLL (sim::fumanoid_joint_names())
      s.perturb.fixed_offset_rad = offset_deg * 3.14159265358979323846 / 180.0;
    }
    sim::StabilizerSetup st;
    st.tilt = tilt;
    st.arms = arms;
    apply_overrides(st);
    s.stabilizer = st;
    return sim::run_walk(s);
  };
  char b[256];
  rep.line();
  std::snprintf(b, sizeof b,
                "**Tilt reduction**: the left hip roll servo's zero %.1f° off, 6 m straight at 0.15 m/s, %d runs (seeds 11000 + run, "
                "servo zeros ±1 tick, friction ±10 %%):", offset_deg, runs);
  rep.line(b);
  rep.line();
  rep.line("| hip roll offset | tilt reduction | reached 6 m | mean abs. impact error | mean impact error, left / right foot | late impacts per step | mean abs. lateral drift |");
  rep.line("|---|---|---|---|---|---|---|");
  // The first row, without the offset, is the walk's own timing: what the
  // tilt reduction can at best bring the offset robot back to.
  for (const auto& [offset, tilt] : {std::pair{false, false}, std::pair{true, false}, std::pair{true, true}}) {
    int fin = 0;
    double err = 0, late = 0, drift = 0, left = 0, right = 0;
    for (int r = 0; r < runs; ++r) {
      const sim::WalkResult w = walk(tilt, false, offset, r);
      fin += w.finished ? 1 : 0;
      err += w.impact_error_mean_abs_s / runs;
      left += w.impact_error_mean_s[0] / runs;
      right += w.impact_error_mean_s[1] / runs;
      late += (w.steps ? double(w.timing[static_cast<std::size_t>(legkit::gait::ImpactTiming::late)]) / w.steps : 0.0) / runs;
      drift += std::abs(w.lateral_drift_m) / runs;
    }
    char off[32] = "none";
    if (offset) std::snprintf(off, sizeof off, "%.1f°", offset_deg);
    std::snprintf(b, sizeof b, "| %s | %s | %d/%d | %.1f ms | %+.1f / %+.1f ms | %.2f | %.2f m |", off,
                  tilt ? "on" : "off", fin, runs, 1e3 * err, 1e3 * left, 1e3 * right, late, drift);
    rep.line(b);
  }
  rep.line();
  std::snprintf(b, sizeof b, "**Counter arm swing**: 6 m straight at 0.15 m/s, no offset, %d runs (seeds 11000 + run):", runs);
  rep.line(b);
  rep.line();
  rep.line("| arm swing | reached 6 m | mean abs. yaw drift | mean abs. lateral drift |");
  rep.line("|---|---|---|---|");
  for (const bool arms : {false, true}) {
    int fin = 0;
    double yaw = 0, drift = 0;
    for (int r = 0; r < runs; ++r) {
      const sim::WalkResult w = walk(false, arms, false, r);
      fin += w.finished ? 1 : 0;
      yaw += std::abs(w.yaw_drift_rad) * 180.0 / 3.14159265358979323846 / runs;
      drift += std::abs(w.lateral_drift_m) / runs;
    }
    std::snprintf(b, sizeof b, "| %s | %d/%d | %.1f° | %.2f m |", arms ? "on" : "off", fin, runs, yaw, drift);
    rep.line(b);
  }
}

/// Torso roll, the support foot's CoP and the stabilisers' outputs around
/// one 3.5 J push from the left (in place, push 0 of the table: seed 7000),
/// without and with the recommended stabilisers: CSV, gnuplot script, PNG in dir.
int render(const std::string& dir) {
  // The plot's push: push 0 of the table (seed 7000, from the left), 3.5 J, in place.
  const double phase = push_k(7000, 0, {sim::PushFrom::left, sim::PushFrom::right}).first;
  std::array<sim::WalkResult, 2> res;
  const char* names[2] = {"push_none", "push_stabilised"};
  const char* captions[2] = {"3.5 J push, no stabiliser", "3.5 J push, ankle + capture point"};
  for (int c = 0; c < 2; ++c) {
    const sim::PushTest t(sim::PushGait::in_place, c == 0 ? std::nullopt : std::optional(sim::recommended_stabilizer()));
    sim::RenderOptions ro;
    ro.dir = dir;
    ro.name = names[c];
    ro.caption = captions[c];
    const sim::PushOutcome o = t.push(3.5, sim::PushFrom::left, phase, &res[static_cast<std::size_t>(c)], {}, &ro);
    std::printf("%s: %.2f J, %s\n%s", names[c], o.energy_J, o.survived ? "survived" : "fell",
                sim::summary(res[static_cast<std::size_t>(c)].render).c_str());
    if (res[static_cast<std::size_t>(c)].render.status != sim::RenderStatus::ok) return 1;
    const std::string& anim = res[static_cast<std::size_t>(c)].render.animation;
    if (!anim.empty()) {
      std::error_code ec;
      std::filesystem::create_directories("docs/img", ec);
      const std::string to = std::string("docs/img/") + names[c] + std::filesystem::path(anim).extension().string();
      std::filesystem::copy_file(anim, to, std::filesystem::copy_options::overwrite_existing, ec);
      std::printf("  animation: %s%s\n", to.c_str(), ec ? (" NOT copied: " + ec.message()).c_str() : "");
    }
  }
  std::string message;
  const std::string mp4 = dir + "/push_side_by_side.mp4";
  const bool ok = sim::encode_side_by_side(res[0].render, res[1].render, mp4, 25.0, message);
  std::printf("side by side: %s%s\n", ok ? mp4.c_str() : "not written", message.empty() ? "" : (" (" + message + ")").c_str());
  return 0;
}

int plot(const std::string& dir) {
  const double phase = push_k(7000, 0, {sim::PushFrom::left, sim::PushFrom::right}).first;
  const std::string csv = dir + "/push_3p5J.csv", gp = dir + "/push_3p5J.gp", png = dir + "/push_3p5J.png";
  std::array<sim::WalkResult, 2> res;
  std::array<sim::PushOutcome, 2> out;
  for (int c = 0; c < 2; ++c) {
    const sim::PushTest t(sim::PushGait::in_place, c == 0 ? std::nullopt : std::optional(sim::recommended_stabilizer()));
    out[c] = t.push(3.5, sim::PushFrom::left, phase, &res[c]);
  }
  std::FILE* f = std::fopen(csv.c_str(), "w");
  if (!f) return 1;
  std::fprintf(f, "# t_from_impact_s roll_off_deg roll_on_deg cop_off_mm cop_on_mm l_foot_roll_on_deg r_foot_roll_on_deg l_sole_y_on_mm r_sole_y_on_mm\n");
  const auto roll_deg = [](const sim::WalkLogRow& r) { return std::atan2(r.torso_R(2, 1), r.torso_R(2, 2)) * 180.0 / 3.14159265358979323846; };
  const auto cop_mm = [](const sim::WalkLogRow& r) {  // the more loaded foot's CoP, y relative to the torso
    const std::size_t k = r.load_N[0] >= r.load_N[1] ? 0 : 1;
    return r.cop_world[k] ? 1e3 * (r.cop_world[k]->y() - r.torso.y()) : std::nan("");
  };
  const std::size_t n = std::max(res[0].log.size(), res[1].log.size());
  const double t0 = out[1].impact_s;
  const double nan = std::nan("");
  for (std::size_t i = 0; i < n && i < res[1].log.size(); ++i) {  // the run that fell first ends early: NaN
    const bool have_a = i < res[0].log.size();
    const sim::WalkLogRow& b = res[1].log[i];
    const double t = b.t - t0;
    if (t < -0.5 || t > 2.5) continue;
    const double ra = have_a ? roll_deg(res[0].log[i]) : nan, ca = have_a ? cop_mm(res[0].log[i]) : nan;
    std::fprintf(f, "%.3f %.3f %.3f %.2f %.2f %.3f %.3f %.2f %.2f\n", t, ra, roll_deg(b), ca, cop_mm(b),
                 b.q_target[6] * 180.0 / 3.14159265358979323846, b.q_target[13] * 180.0 / 3.14159265358979323846,
                 1e3 * (b.sole[0].y() - b.torso.y()), 1e3 * (b.sole[1].y() - b.torso.y()));
  }
  std::fclose(f);
  std::FILE* g = std::fopen(gp.c_str(), "w");
  if (!g) return 1;
  std::fprintf(g,
               "set terminal pngcairo size 900,900 font ',10'\nset output '%s'\nset multiplot layout 3,1 title "
               "'FUmanoid stepping in place, 3.5 J push from the left at t = 0 (none: %s; ankle + capture point: %s)'\n"
               "set grid\nset xrange [-0.5:2.5]\nset key outside right\n"
               "set ylabel 'torso roll (deg)'\nplot '%s' u 1:2 w l t 'none', '' u 1:3 w l t 'stabilised'\n"
               "set ylabel 'support CoP y - torso y (mm)'\nplot '%s' u 1:4 w l t 'none', '' u 1:5 w l t 'stabilised'\n"
               "set ylabel 'stabilised run'\nset xlabel 'time from impact (s)'\n"
               "plot '%s' u 1:6 w l t 'l foot roll target (deg)', '' u 1:7 w l t 'r foot roll target (deg)', "
               "'' u 1:($8/10) w l t 'l sole y - torso y (cm)', '' u 1:($9/10) w l t 'r sole y - torso y (cm)'\n"
               "unset multiplot\n",
               png.c_str(), out[0].survived ? "survived" : "fell", out[1].survived ? "survived" : "fell", csv.c_str(), csv.c_str(),
               csv.c_str());
  std::fclose(g);
  std::printf("wrote %s and %s\n", csv.c_str(), gp.c_str());
  return std::system(("gnuplot '" + gp + "'").c_str()) == 0 ? 0 : 1;
}

/// Survival of sideways pushes by where they found the gait: pushed toward
/// the swinging foot's side or the supporting one's, in the first or second
/// half of the step (from the undisturbed walk's log at the impact time).
/// `runs` pushes per seed set (7000 + k and 9000 + k), left and right alternating.
void phases(Report& rep, int runs, double energy_J, const std::string& only_config, bool verbose) {
  std::vector<Config> cs = configs();
  std::erase_if(cs, [&](const Config& c) {
    const std::string n = c.name;
    return n.find(only_config) != 0 || (n != "none" && n != "ankle + hip (thesis)" && n != "best: ankle + capture point");
  });
  const unsigned seed_sets[2] = {7000, 9000};
  char b[512];
  std::snprintf(b, sizeof b,
                "Regenerated by `build/release/examples/mujoco/push_experiments --phases --readme README.md`; "
                "%.1f J from the left and the right (alternating), %d pushes per row (push k of seed set S: seed S + k, "
                "S = 7000 and 9000, k < %d; the impact phase uniform over the gait cycle); survival = no fall within 3 s. "
                "Each push is classed by the gait at its impact in the undisturbed walk: pushed toward the side of the "
                "swinging foot or of the supporting one, in the first or the second half of the step.",
                energy_J, 2 * runs, runs);
  rep.line(b);
  rep.line();
  rep.line("| walking | configuration | all | toward the swing foot, 1st half | toward the swing foot, 2nd half | "
           "toward the stance foot, 1st half | toward the stance foot, 2nd half |");
  rep.line("|---|---|---|---|---|---|---|");
  for (const sim::PushGait g : {sim::PushGait::in_place, sim::PushGait::forward}) {
    for (const Config& c : cs) {
      const sim::PushTest test(g, c.stabilizer);
      if (!test.baseline_walks()) std::fprintf(stderr, "push_experiments: %s does not walk %s without a push\n", c.name, sim::to_string(g));
      std::array<int, 4> ok{}, n{};
      int all_ok = 0, all_n = 0;
      for (const unsigned base : seed_sets) {
        for (int k = 0; k < runs; ++k) {
          const auto [phase, from] = push_k(base, k, {sim::PushFrom::left, sim::PushFrom::right});
          const sim::PushOutcome o = test.push(energy_J, from, phase);
          const auto [swing, progress] = test.gait_at(o.hit ? o.impact_s : o.planned_s);
          // A push from the left drives the robot to the right: toward the right foot's side.
          const bool toward_swing = (from == sim::PushFrom::left) == (swing == 1);
          const int cell = (toward_swing ? 0 : 2) + (progress < 0.5 ? 0 : 1);
          n[static_cast<std::size_t>(cell)] += 1;
          ok[static_cast<std::size_t>(cell)] += o.survived ? 1 : 0;
          all_n += 1;
          all_ok += o.survived ? 1 : 0;
          if (verbose)
            std::fprintf(stderr, "%s %s from %s: swing %d progress %.2f, %s\n", c.name, sim::to_string(g),
                         sim::to_string(from), swing, progress, o.survived ? "survived" : "FELL");
        }
      }
      std::string row = std::string("| ") + sim::to_string(g) + " | " + c.name + " | " + pct(all_ok, all_n) + " |";
      for (std::size_t i = 0; i < 4; ++i) row += " " + pct(ok[i], n[i]) + " |";
      rep.line(row);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 20;
  bool quick = false, frontback = false, frontback_only = false, verbose = false, tilt_arms = false, by_phase = false;
  bool runs_given = false;
  std::vector<double> only_energies;
  std::string only_config, csv;
  unsigned seed_base = 7000;
  std::string readme;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--runs") == 0 && i + 1 < argc) {
      runs = std::atoi(argv[++i]);
      runs_given = true;
    }
    else if (std::strcmp(argv[i], "--phases") == 0) by_phase = true;
    else if (std::strcmp(argv[i], "--quick") == 0) quick = true;
    else if (std::strcmp(argv[i], "--frontback") == 0) frontback = true;
    else if (std::strcmp(argv[i], "--frontback-only") == 0) frontback = frontback_only = true;
    else if (std::strcmp(argv[i], "--verbose") == 0) verbose = true;
    else if (std::strcmp(argv[i], "--tilt-arms") == 0) tilt_arms = true;
    else if (std::strcmp(argv[i], "--plot") == 0 && i + 1 < argc) return plot(argv[++i]);
    else if (std::strcmp(argv[i], "--render") == 0 && i + 1 < argc) return render(argv[++i]);
    else if (std::strcmp(argv[i], "--seed-base") == 0 && i + 1 < argc) seed_base = static_cast<unsigned>(std::atoi(argv[++i]));
    else if (std::strcmp(argv[i], "--csv") == 0 && i + 1 < argc) csv = argv[++i];
    else if (std::strcmp(argv[i], "--set") == 0 && i + 1 < argc) {
      const std::string kv = argv[++i];
      const auto eq = kv.find('=');
      if (eq == std::string::npos) return 2;
      g_overrides.emplace_back(kv.substr(0, eq), std::atof(kv.c_str() + eq + 1));
    }
    else if (std::strcmp(argv[i], "--energy") == 0 && i + 1 < argc) only_energies.push_back(std::atof(argv[++i]));
    else if (std::strcmp(argv[i], "--config") == 0 && i + 1 < argc) only_config = argv[++i];
    else if (std::strcmp(argv[i], "--readme") == 0 && i + 1 < argc) readme = argv[++i];
    else {
      std::fprintf(stderr, "usage: %s [--runs N] [--quick] [--frontback] [--readme FILE]\n", argv[0]);
      return 2;
    }
  }
  if (quick) runs = 4;
  if (by_phase) {
    if (!runs_given && !quick) runs = 100;
    Report rep;
    const auto t0 = std::chrono::steady_clock::now();
    phases(rep, runs, only_energies.empty() ? 3.5 : only_energies.front(), only_config, verbose);
    char b[96];
    std::snprintf(b, sizeof b, "Took %.0f s wall clock on this machine.",
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    rep.line();
    rep.line(b);
    if (!readme.empty()) {
      if (runs == 100 && only_energies.empty() && only_config.empty() && g_overrides.empty())
        replace_block(readme, rep.md.str(), "push_experiments_phases");
      else std::fprintf(stderr, "push_experiments: --phases --readme needs the defaults (100 runs, 3.5 J, every configuration); not rewritten\n");
    }
    return 0;
  }
  if (tilt_arms) {
    Report rep;
    const auto t0 = std::chrono::steady_clock::now();
    tilt_and_arms(rep, runs, 1.5);
    char b[96];
    std::snprintf(b, sizeof b, "Took %.0f s wall clock on this machine.",
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    rep.line();
    rep.line(b);
    if (!readme.empty()) {
      if (g_overrides.empty()) replace_block(readme, rep.md.str(), "push_experiments_tilt_arms");
      else std::fprintf(stderr, "push_experiments: --tilt-arms --readme needs the defaults (no --set); not rewritten\n");
    }
    return 0;
  }
  std::vector<double> energies = quick ? std::vector<double>{2.5, 3.5} : std::vector<double>{1.0, 1.5, 2.5, 3.5, 4.5, 5.5};
  if (!only_energies.empty()) energies = only_energies;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<Config> cs = configs();
  if (!only_config.empty()) std::erase_if(cs, [&](const Config& c) { return std::string(c.name).find(only_config) != 0; });
  Report rep;
  rep.line("Regenerated by `build/release/examples/mujoco/push_experiments" +
           std::string(frontback_only ? " --frontback-only" : (frontback ? " --frontback" : "")) +
           " --readme README.md`; " + std::to_string(runs) +
           " pushes per cell, alternately from either side (left/right, front/back), the impact phase uniform over the gait cycle "
           "(push k: seed " + std::to_string(seed_base) + " + k, the same pushes for every configuration); survival = no fall within 3 s after the impact. "
           "Energies measured at impact in the simulation (mean over the cell's pushes).");
  std::vector<std::pair<sim::PushFrom, sim::PushFrom>> directions{{sim::PushFrom::left, sim::PushFrom::right}};
  if (frontback_only) directions.clear();
  if (frontback) directions.push_back({sim::PushFrom::front, sim::PushFrom::back});
  const std::vector<Config> all_configs = cs;
  for (const auto& dir : directions) {
    cs = all_configs;
    std::erase_if(cs, [&](const Config& c) { return !for_direction(c, dir.first); });
    for (const sim::PushGait g : {sim::PushGait::in_place, sim::PushGait::forward}) {
      rep.line();
      rep.line(std::string("**Pushes from the ") + sim::to_string(dir.first) + " and the " + sim::to_string(dir.second) +
               ", walking " + sim::to_string(g) +
               (g == sim::PushGait::forward ? " (0.12 m/s, 30 mm steps at 4 steps/s)" : "") + "**");
      rep.line();
      std::string head = "| energy (thesis) | measured |", sep = "|---|---|";
      for (const Config& c : cs) {
        head += std::string(" ") + c.name + " |";
        sep += "---|";
      }
      if (dir.first == sim::PushFrom::left) {
        head += " thesis (10 pushes, half with the hip strategy) |";
        sep += "---|";
      }
      rep.line(head);
      rep.line(sep);
      std::vector<sim::PushTest> tests;
      for (const Config& c : cs) {
        tests.emplace_back(g, c.stabilizer);
        if (!tests.back().baseline_walks()) std::fprintf(stderr, "push_experiments: %s does not walk %s without a push\n", c.name, sim::to_string(g));
      }
      for (const double E : energies) {
        std::string row;
        double e_sum = 0.0;
        int e_n = 0;
        for (std::size_t ci = 0; ci < cs.size(); ++ci) {
          int ok = 0, n = 0;
          for (int k = 0; k < runs; ++k) {
            const auto [phase, from] = push_k(seed_base, k, dir);
            const std::string path = csv.empty() ? std::string() : csv + "_" + std::to_string(ci) + "_" + std::to_string(k) + ".csv";
            const sim::PushOutcome o = tests[ci].push(E, from, phase, nullptr, path);
            if (verbose)
              std::fprintf(stderr, "%s %s %.1f J from %s phase %.2f: hit %d E %.2f J at %.2f s, %s (fall %.2f s)\n", cs[ci].name,
                           sim::to_string(g), E, sim::to_string(from), o.phase, int(o.hit), o.energy_J, o.impact_s,
                           o.survived ? "survived" : "FELL", o.fall_s);
            ++n;
            ok += o.survived ? 1 : 0;
            if (o.hit) {
              e_sum += o.energy_J;
              ++e_n;
            }
          }
          row += " " + pct(ok, n) + " |";
        }
        char lead[96];
        std::snprintf(lead, sizeof lead, "| %.1f J | %.2f J |", E, e_n ? e_sum / e_n : 0.0);
        std::string thesis;
        if (dir.first == sim::PushFrom::left)
          thesis = E == 3.5 ? " 10 % without, 60 % with the hip strategy |" : " — |";
        rep.line(lead + row + thesis);
      }
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rep.line();
  char b[160];
  std::snprintf(b, sizeof b, "Took %.0f s wall clock on this machine.", wall);
  rep.line(b);
  if (!readme.empty()) {
    if (runs >= 20 && !quick && only_energies.empty() && only_config.empty() && g_overrides.empty() && seed_base == 7000)
      replace_block(readme, rep.md.str(), frontback_only ? "push_experiments_frontback" : "push_experiments");
    else std::fprintf(stderr, "push_experiments: --readme needs >= 20 runs and no --quick; not rewritten\n");
  }
  return 0;
}
