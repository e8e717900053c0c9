#pragma once
// The flight budget per stage in instructions on the board (DESIGN.md, "Budgets"): a 100 MHz
// radiation-hardened Cortex-M7 class CPU runs about 100 M instructions per second, and one
// navigation iteration should take well under a second of it while the tick work runs.
#include <cstdint>

namespace rovernav::config {

constexpr std::uint64_t kBudgetRangeMapLevel4 = 20'000'000;   //!< 0.2 s: a map per stop
constexpr std::uint64_t kBudgetRangeMapLevel1 = 150'000'000;  //!< 1.5 s: the densest map
constexpr std::uint64_t kBudgetIcp1000 = 5'000'000;           //!< ICP of 1,000 points
constexpr std::uint64_t kBudgetIcp12000 = 60'000'000;         //!< ICP of 12,000 points
constexpr std::uint64_t kBudgetFilterPropagate = 1'000;       //!< one tick's propagation
constexpr std::uint64_t kBudgetFilterUpdate = 2'000;          //!< one vision update
constexpr std::uint64_t kBudgetPlanner32 = 50'000;            //!< a planning step, 32 obstacles
constexpr std::uint64_t kBudgetPlanner32Guard = 150'000;      //!< the same while the guard searches
constexpr std::uint64_t kBudgetIterationLevel4 = 40'000'000;  //!< acquire to move command

}  // namespace rovernav::config
