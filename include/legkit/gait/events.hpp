// The walker's events (thesis §7: the footstep interface emits a
// step-completed event to every registered listener) and a fixed-capacity
// listener list that never allocates.
#pragma once

#include "legkit/chain/geometry.hpp"
#include "legkit/gait/footstep.hpp"
#include "legkit/gait/step_plan.hpp"
#include "legkit/sensors/fall_detector.hpp"

#include <array>
#include <cstdint>

namespace legkit::gait {

enum class WalkerEventKind : std::uint8_t {
  started,         ///< the first step of a walk begins (slow start)
  step_completed,  ///< a step ended; `side` is the leg that swung, `plan` the next step
  touchdown,       ///< a foot became loaded (foot contact), `time_s` interpolated
  lift_off,        ///< a foot became unloaded
  stopped,         ///< the walker stands in double support after a stop request
  fall,            ///< the fall detector fired; the walker stopped and takes no more steps
};

constexpr const char* to_string(WalkerEventKind k) noexcept {
  switch (k) {
    case WalkerEventKind::started: return "started";
    case WalkerEventKind::step_completed: return "step completed";
    case WalkerEventKind::touchdown: return "touchdown";
    case WalkerEventKind::lift_off: return "lift-off";
    case WalkerEventKind::stopped: return "stopped";
    case WalkerEventKind::fall: return "fall";
  }
  return "?";
}

/// How the swing foot's impact came relative to the end of its step (thesis §6.2).
enum class ImpactTiming : std::uint8_t {
  none,     ///< no impact measured (no sensing, or not a step end)
  on_time,  ///< inside the window before the end: the next step started at the impact
  early,    ///< before the window: the step ran to its end (the early leg is extended)
  late,     ///< after the end: the walker waited for it
  missed,   ///< none within the longest wait: the next step started anyway
};

template <class Scalar_> struct WalkerEvent {
  WalkerEventKind kind = WalkerEventKind::started;
  double time_s = 0.0;
  Side side = Side::left;
  std::uint32_t step = 0;          ///< index of the step (completed one, or the one running)
  StepPlan<Scalar_> plan{};        ///< step_completed: the plan of the step that starts now
  ImpactTiming timing = ImpactTiming::none;
  Scalar_ impact_error_s = Scalar_(0);  ///< step_completed: impact time − planned end (< 0 early, > 0 late)
  FallDirection direction = FallDirection::none;  ///< fall
  /// step_completed: where the completed step's plan came from, and its
  /// placement (the swing foot's landing pose relative to the support foot
  /// minus the neutral spacing, from the plan: footstep.hpp).
  StepSource source = StepSource::command;
  Footstep<Scalar_> placement{};
  std::uint32_t footstep_id = 0;  ///< step_completed of a queued step: its id (0 otherwise)
};

/// Up to Capacity listeners, each a function pointer and a context; no heap.
/// add(obj) registers any object with `void on_event(const WalkerEvent<S>&) noexcept`.
template <class Scalar_, std::size_t Capacity = 8> class EventListeners {
 public:
  using Event = WalkerEvent<Scalar_>;
  using Function = void (*)(void* context, const Event&) noexcept;

  /// Returns false (nothing registered) when full or fn is null.
  bool add(Function fn, void* context) noexcept {
    if (fn == nullptr || size_ == Capacity) return false;
    entries_[size_++] = {fn, context};
    return true;
  }
  template <class L> bool add(L& listener) noexcept {
    return add([](void* c, const Event& e) noexcept { static_cast<L*>(c)->on_event(e); }, &listener);
  }
  /// Removes every registration with this context; returns how many.
  std::size_t remove(const void* context) noexcept {
    std::size_t kept = 0, removed = 0;
    for (std::size_t i = 0; i < size_; ++i) {
      if (entries_[i].context == context) {
        ++removed;
      } else {
        entries_[kept++] = entries_[i];
      }
    }
    size_ = kept;
    return removed;
  }
  void notify(const Event& e) const noexcept {
    for (std::size_t i = 0; i < size_; ++i) entries_[i].fn(entries_[i].context, e);
  }
  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  static constexpr std::size_t capacity() noexcept { return Capacity; }

 private:
  struct Entry {
    Function fn = nullptr;
    void* context = nullptr;
  };
  std::array<Entry, Capacity> entries_{};
  std::size_t size_ = 0;
};

}  // namespace legkit::gait
