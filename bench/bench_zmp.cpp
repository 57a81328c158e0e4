// ZMP preview control: ns per step (one axis) for N = 100 (0.5 s) and N = 320 (1.6 s),
// double and float, and the one-off gain computation (DARE + G_p). Inputs: a sampled
// 10-step ZMP reference, cycled; results through benchmark::DoNotOptimize.
#include <cmath>
#include <vector>

#include <benchmark/benchmark.h>

#include "legkit/zmp/preview_controller.hpp"
#include "legkit/zmp/zmp_reference.hpp"

namespace {
// FUmanoid CoM height 0.35 m (digest §1); dt = 5 ms (Kajita 2003).
constexpr double kComHeight_m = 0.35;

template <class T>
Eigen::Matrix<T, Eigen::Dynamic, 1> reference_x() {
  std::vector<legkit::zmp::Footstep<T>> steps;
  for (int i = 0; i < 12; ++i) {
    legkit::zmp::Footstep<T> f;
    f.p_W_foot_m << T(0.05 * i), T(i % 2 == 0 ? -0.05 : 0.05);
    f.single_support_s = T(0.3);
    f.double_support_s = T(0.1);
    steps.push_back(f);
  }
  const auto ref = legkit::zmp::sample_zmp_reference(steps, T(0.005), T(2.0));
  return ref->col(1);  // the lateral axis: the larger ZMP swings
}

// The benchmark's argument is the horizon N in samples of 5 ms.
template <class T>
legkit::zmp::PreviewConfig<T> config(const benchmark::State& state) {
  legkit::zmp::PreviewConfig<T> cfg;
  cfg.com_height_m = T(kComHeight_m);
  cfg.preview_s = T(0.005 * double(state.range(0)));
  return cfg;
}

template <class T>
void BM_ZmpPreviewStep(benchmark::State& state) {
  const auto c = *legkit::zmp::PreviewController<T>::create(config<T>(state));
  const auto ref = reference_x<T>();
  const Eigen::Index span = ref.size() - c.horizon() - 1;
  legkit::zmp::PreviewAxisState<T> s;
  s.reset(ref(0));
  Eigen::Index k = 0;
  for (auto _ : state) {
    const auto r = c.step(ref.segment(k, c.horizon() + 1), s);
    benchmark::DoNotOptimize(r);
    if (++k == span) {
      k = 0;
      s.reset(ref(0));
    }
  }
  state.counters["N"] = double(c.horizon());
}

template <class T>
void BM_ZmpGainComputation(benchmark::State& state) {
  const legkit::zmp::PreviewConfig<T> cfg = config<T>(state);
  for (auto _ : state) {
    auto c = legkit::zmp::PreviewController<T>::create(cfg);
    benchmark::DoNotOptimize(c);
  }
}
}  // namespace

BENCHMARK(BM_ZmpPreviewStep<double>)->Name("ZmpPreviewStep/double")->Arg(100)->Arg(320);
BENCHMARK(BM_ZmpPreviewStep<float>)->Name("ZmpPreviewStep/float")->Arg(100)->Arg(320);
BENCHMARK(BM_ZmpGainComputation<double>)->Name("ZmpGainComputation/double")->Arg(100)->Arg(320)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ZmpGainComputation<float>)->Name("ZmpGainComputation/float")->Arg(320)
    ->Unit(benchmark::kMicrosecond);
