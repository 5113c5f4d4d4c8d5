// allocator_benchmark — time per ThrusterAllocator::allocate() call (the allocator runs at
// 200 Hz, so the budget is far above these figures; the target is well under 50 µs).
//
//   Reachable         pseudo-inverse inside the limits (the common case in closed loop)
//   ReachableSaturating  reachable, but B⁺τ breaks a limit (least-norm polygon search)
//   OutOfReach        random wrenches 2–5× beyond reach (scale LP + polygon at α)
//   PureSurge20kN     the DESIGN.md example, 20000 N surge
//   FailedThruster    thruster 1 failed, random wrenches up to 2× beyond reach
//   SetEfficiency     set_thruster_efficiency() (SVDs and precomputation; not per step)
#include <array>
#include <random>

#include <benchmark/benchmark.h>

#include "allocator/thruster_allocator.h"

namespace {

using rovsim::AllocationResult;
using rovsim::kDof;
using rovsim::ThrusterAllocator;
using rovsim::ThrusterLayout;
using rovsim::ThrustVector;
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

void BM_Reachable(benchmark::State& state) {
  const ThrusterAllocator& allocator = nominal();
  const auto wrenches = select_wrenches(allocator, 0.0, 8000.0, [](const Vector6d&, const auto& r) {
    return r.reachable && !(r.thrust.array().abs() >= 4999.0).any();
  });
  run(state, allocator, wrenches);
}
BENCHMARK(BM_Reachable);

void BM_ReachableSaturating(benchmark::State& state) {
  const ThrusterAllocator& allocator = nominal();
  const auto b_pinv = rovsim::ConfigurationMatrix(allocator.effective_configuration())
                          .completeOrthogonalDecomposition()
                          .pseudoInverse();
  const auto wrenches =
      select_wrenches(allocator, 5000.0, 30000.0, [&](const Vector6d& tau, const auto& r) {
        const ThrustVector f0 = b_pinv * tau;
        return r.reachable && f0.cwiseAbs().maxCoeff() > 5000.0;
      });
  run(state, allocator, wrenches);
}
BENCHMARK(BM_ReachableSaturating);

void BM_OutOfReach(benchmark::State& state) {
  const ThrusterAllocator& allocator = nominal();
  const auto wrenches = select_wrenches(
      allocator, 10000.0, 100000.0,
      [](const Vector6d&, const auto& r) { return r.scale > 0.2 && r.scale < 0.5; });
  run(state, allocator, wrenches);
}
BENCHMARK(BM_OutOfReach);

void BM_PureSurge20kN(benchmark::State& state) {
  const ThrusterAllocator& allocator = nominal();
  std::array<Vector6d, kWrenchCount> wrenches;
  for (Vector6d& tau : wrenches) tau << 20000.0, 0.0, 0.0, 0.0, 0.0, 0.0;
  run(state, allocator, wrenches);
}
BENCHMARK(BM_PureSurge20kN);

void BM_FailedThruster(benchmark::State& state) {
  ThrusterAllocator allocator(ThrusterLayout::paper_default());
  ThrustVector efficiency = ThrustVector::Ones();
  efficiency[0] = 0.0;
  allocator.set_thruster_efficiency(efficiency);
  run(state, allocator, random_wrenches(7, 0.0, 30000.0));
}
BENCHMARK(BM_FailedThruster);

void BM_SetEfficiency(benchmark::State& state) {
  ThrusterAllocator allocator(ThrusterLayout::paper_default());
  ThrustVector efficiency = ThrustVector::Ones();
  int n = 0;
  for (auto _ : state) {
    efficiency[n % rovsim::kThrusterCount] = (n % 3) * 0.5;
    ++n;
    allocator.set_thruster_efficiency(efficiency);
    benchmark::DoNotOptimize(allocator);
  }
}
BENCHMARK(BM_SetEfficiency);

}  // namespace

BENCHMARK_MAIN();
