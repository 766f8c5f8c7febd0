#pragma once
// The sampled-data simulator every study's runs use. At each sampling instant the controller samples
// the plant and its output is held over the interval (zero-order hold); the plant is integrated over
// the interval with explicit Euler (as in the thesis) or classical RK4; the scenario's events (a
// waypoint reached, a payload picked up, an obstacle's move, a run's end) happen between intervals.
//
// Generic in the state: anything with `x + y` and `double * x` (Eigen vectors, plants::RobotState, a
// batch of lanes). A run is a configuration of run_sampled(): the plant's field under a held input,
// the controller's sample, the monitors and the events.
#include <cstdint>
#include <limits>

namespace smcv::analysis {

// How the plant is integrated over one sampling interval with the input held.
enum class Integration : std::uint8_t { kEuler, kRk4 };

inline const char* to_string(Integration m) { return m == Integration::kRk4 ? "rk4" : "euler"; }

// One interval with the input held, from x and its rate f(x) (the sample evaluated it, and its
// monitors used it). Euler: x + dt f(x).
template <class State>
State euler_step(const State& x, const State& rate, double dt) {
  return x + dt * rate;
}
// RK4: x + dt/6 (k1 + 2 k2 + 2 k3 + k4), `field(y)` the field at y under the same input (k2 ... k4).
template <class State, class Field>
State rk4_step(const State& x, const State& rate, double dt, Field&& field) {
  const State& k1 = rate;
  const State k2 = field(x + 0.5 * dt * k1);
  const State k3 = field(x + 0.5 * dt * k2);
  const State k4 = field(x + dt * k3);
  return x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
}
template <class State, class Field>
State hold_step(const State& x, const State& rate, double dt, Integration m, Field&& field) {
  return m == Integration::kEuler ? euler_step(x, rate, dt) : rk4_step(x, rate, dt, field);
}

// What the controller gives at a sampling instant: the input it holds over the interval and the
// plant's rate under that input at the sample (the monitors read it; Euler and RK4's first stage use it).
template <class Input, class State>
struct Sample {
  Input input;
  State rate;
};

// The monitors of a run whose claims are read at its events only.
inline constexpr auto no_monitor = [](long, double, const auto&, const auto&) {};

// The timing of a run: the sampling interval, the integration rule and the most intervals it takes
// (unbounded: the events end the run).
struct SampledLoop {
  double dt = 0;
  Integration integration = Integration::kEuler;
  long horizon = std::numeric_limits<long>::max();
};

// How a run_sampled() ended: after `intervals` intervals, by an event or at the horizon.
struct LoopEnd {
  long intervals = 0;
  bool by_event = false;
};

// The loop, from the state x at time t (both advanced in place). At instant k:
//   s = control(k, t, x)     the controller samples the plant: a Sample (held input, rate at x);
//   observe(k, t, x, s)      the monitors, assumption checks and traces see the sample;
// and, unless k is the horizon (its instant is sampled and observed, not integrated):
//   x <- hold_step(x, s.rate, dt, integration, field(., s.input)),  t += dt (accumulated);
//   event(k + 1, t, x)       the scenario's events at the new instant; true ends the run there.
// The loop is not flattened (that would inline Eigen into every check: 2.5 min to compile Chapter 2's);
// a hot caller is (simulate_safety: its monitors kept out of line cost 9 % of the step).
template <class State, class Control, class Field, class Observe, class Event>
LoopEnd run_sampled(State& x, double& t, const SampledLoop& loop, Control&& control, Field&& field,
                    Observe&& observe, Event&& event) {
  for (long k = 0;; ++k) {
    const auto s = control(k, t, x);
    observe(k, t, x, s);
    if (k == loop.horizon) return {k, false};
    x = hold_step(x, s.rate, loop.dt, loop.integration, [&](const State& y) { return field(y, s.input); });
    t += loop.dt;
    if (event(k + 1, t, x)) return {k + 1, true};
  }
}

}  // namespace smcv::analysis
