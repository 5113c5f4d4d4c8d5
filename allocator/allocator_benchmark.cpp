// allocator_benchmark — time per ThrusterAllocator::allocate() call (the allocator runs at
// 200 Hz, so the budget is far above these figures; the target is well under 50 µs).
//
// Paper layout (8 thrusters, rank 6, nullity 2: the closed-form polygon search):
//   Reachable            pseudo-inverse inside the limits (the common case in closed loop)
//   ReachableSaturating  reachable, but B⁺τ breaks a limit (least-norm polygon search)
//   OutOfReach           random wrenches 2–5× beyond reach (56 facets + polygon at α)
//   PureSurge20kN        the DESIGN.md example, 20000 N surge
//   FailedThruster       thruster 1 failed, random wrenches up to 2× beyond reach
//   SetEfficiency        set_thruster_efficiency() (SVDs and precomputation; not per step)
// Sixteen thrusters (rank 6, nullity 10, asymmetric limits: 4368 facets + LDP/NNLS):
//   Sixteen/Reachable, Sixteen/ReachableSaturating, Sixteen/OutOfReach, Sixteen/FailedThruster,
//   Sixteen/SetEfficiency
#include <array>
#include <cmath>
#include <random>

#include <benchmark/benchmark.h>

#include "allocator/thruster_allocator.h"
#include "tests/support/sixteen_thrusters.h"

namespace {

using rovsim::AllocationResult;
using rovsim::kDof;
using rovsim::ThrusterAllocator;
using rovsim::ThrusterLayout;
using rovsim::sixteen_thruster_layout;
using rovsim::ThrustVector;
using rovsim::Vector3d;
using rovsim::Vector6d;

constexpr int kWrenchCount = 256;

// Random wrench directions of norm `low`…`high` (forces and moments of comparable size).
std::array<Vector6d, kWrenchCount> random_wrenches(unsigned seed, double low, double high) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> magnitude(low, high);
  std::array<Vector6d, kWrenchCount> wrenches;
  for (Vector6d& tau : wrenches) {
    for (int i = 0; i < kDof; ++i) tau[i] = normal(rng);
    tau = magnitude(rng) * tau.normalized();
  }
  return wrenches;
}

// Keeps only wrenches for which `keep(result)` holds, refilling from further random draws.
template <typename Keep>
std::array<Vector6d, kWrenchCount> select_wrenches(const ThrusterAllocator& allocator, double low,
                                                   double high, Keep keep) {
  std::array<Vector6d, kWrenchCount> selected;
  int count = 0;
  for (unsigned seed = 1; count < kWrenchCount; ++seed) {
    for (const Vector6d& tau : random_wrenches(seed, low, high)) {
      if (count < kWrenchCount && keep(tau, allocator.allocate(tau))) selected[count++] = tau;
    }
  }
  return selected;
}

void run(benchmark::State& state, const ThrusterAllocator& allocator,
         const std::array<Vector6d, kWrenchCount>& wrenches) {
  std::size_t n = 0;
  for (auto _ : state) {
    AllocationResult result = allocator.allocate(wrenches[n++ % kWrenchCount]);
    benchmark::DoNotOptimize(result);
  }
  state.SetItemsProcessed(state.iterations());
}

const ThrusterAllocator& nominal() {
  static const ThrusterAllocator allocator(ThrusterLayout::paper_default());
  return allocator;
}

const ThrusterAllocator& sixteen() {
  static const ThrusterAllocator allocator(sixteen_thruster_layout());
  return allocator;
}

// The thrust B⁺τ would command, for selecting wrenches whose least-norm step is not z = 0.
ThrustVector pseudo_inverse_thrust(const ThrusterAllocator& allocator, const Vector6d& tau) {
  const Eigen::MatrixXd b = allocator.effective_configuration();
  return b.completeOrthogonalDecomposition().pseudoInverse() * tau;
}

bool reachable_unsaturated(const ThrusterAllocator& allocator, const AllocationResult& r) {
  return r.reachable && !r.saturated.any() && allocator.thruster_count() > 0;
}

void reachable(benchmark::State& state, const ThrusterAllocator& allocator) {
  const auto wrenches =
      select_wrenches(allocator, 0.0, 8000.0, [&](const Vector6d&, const AllocationResult& r) {
        return reachable_unsaturated(allocator, r);
      });
  run(state, allocator, wrenches);
}

void reachable_saturating(benchmark::State& state, const ThrusterAllocator& allocator,
                          const ThrusterLayout& layout, double high) {
  const auto wrenches =
      select_wrenches(allocator, 5000.0, high, [&](const Vector6d& tau, const AllocationResult& r) {
        const ThrustVector f0 = pseudo_inverse_thrust(allocator, tau);
        return r.reachable && ((f0.array() > layout.max_forward().array()).any() ||
                               (-f0.array() > layout.max_reverse().array()).any());
      });
  run(state, allocator, wrenches);
}

void out_of_reach(benchmark::State& state, const ThrusterAllocator& allocator) {
  const auto wrenches = select_wrenches(
      allocator, 10000.0, 200000.0,
      [](const Vector6d&, const AllocationResult& r) { return r.scale > 0.2 && r.scale < 0.5; });
  run(state, allocator, wrenches);
}

void failed_thruster(benchmark::State& state, const ThrusterLayout& layout, double high) {
  ThrusterAllocator allocator(layout);
  ThrustVector efficiency = ThrustVector::Ones(layout.count());
  efficiency[0] = 0.0;
  allocator.set_thruster_efficiency(efficiency);
  run(state, allocator, random_wrenches(7, 0.0, high));
}

void set_efficiency(benchmark::State& state, const ThrusterLayout& layout) {
  ThrusterAllocator allocator(layout);
  ThrustVector efficiency = ThrustVector::Ones(layout.count());
  int n = 0;
  for (auto _ : state) {
    efficiency[n % layout.count()] = (n % 3) * 0.5;
    ++n;
    allocator.set_thruster_efficiency(efficiency);
    benchmark::DoNotOptimize(allocator);
  }
}

void BM_Reachable(benchmark::State& state) {
  reachable(state, nominal());
}
BENCHMARK(BM_Reachable);

void BM_ReachableSaturating(benchmark::State& state) {
  reachable_saturating(state, nominal(), ThrusterLayout::paper_default(), 30000.0);
}
BENCHMARK(BM_ReachableSaturating);

void BM_OutOfReach(benchmark::State& state) {
  out_of_reach(state, nominal());
}
BENCHMARK(BM_OutOfReach);

void BM_PureSurge20kN(benchmark::State& state) {
  std::array<Vector6d, kWrenchCount> wrenches;
  for (Vector6d& tau : wrenches) tau << 20000.0, 0.0, 0.0, 0.0, 0.0, 0.0;
  run(state, nominal(), wrenches);
}
BENCHMARK(BM_PureSurge20kN);

void BM_FailedThruster(benchmark::State& state) {
  failed_thruster(state, ThrusterLayout::paper_default(), 30000.0);
}
BENCHMARK(BM_FailedThruster);

void BM_SetEfficiency(benchmark::State& state) {
  set_efficiency(state, ThrusterLayout::paper_default());
}
BENCHMARK(BM_SetEfficiency);

void BM_Sixteen_Reachable(benchmark::State& state) {
  reachable(state, sixteen());
}
BENCHMARK(BM_Sixteen_Reachable);

void BM_Sixteen_ReachableSaturating(benchmark::State& state) {
  reachable_saturating(state, sixteen(), sixteen_thruster_layout(), 60000.0);
}
BENCHMARK(BM_Sixteen_ReachableSaturating);

void BM_Sixteen_OutOfReach(benchmark::State& state) {
  out_of_reach(state, sixteen());
}
BENCHMARK(BM_Sixteen_OutOfReach);

void BM_Sixteen_FailedThruster(benchmark::State& state) {
  failed_thruster(state, sixteen_thruster_layout(), 60000.0);
}
BENCHMARK(BM_Sixteen_FailedThruster);

void BM_Sixteen_SetEfficiency(benchmark::State& state) {
  set_efficiency(state, sixteen_thruster_layout());
}
BENCHMARK(BM_Sixteen_SetEfficiency)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
