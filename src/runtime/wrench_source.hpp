#pragma once
// The sources of the physical wrench on the base (physical_wrench.hpp), in log and summary order.

#include <array>
#include <cstddef>
#include <string_view>

#include "control/types.hpp"

namespace aerowrench::runtime {

enum class WrenchSource { joints, aero, contacts, actuator, mismatch };
inline constexpr std::size_t kWrenchSourceCount = 5;
inline constexpr std::array<std::string_view, kWrenchSourceCount> kWrenchSourceNames = {
    "joints", "aero", "contacts", "actuator", "mismatch"};

constexpr std::size_t source_index(WrenchSource s) { return static_cast<std::size_t>(s); }

// One wrench per source, in the estimator's coordinates (force Σi [N]; moment, Euler coordinates
// [N m], as LogRow::truth_paper), indexed by WrenchSource.
using WrenchSplit = std::array<control::Vec6, kWrenchSourceCount>;

}  // namespace aerowrench::runtime
