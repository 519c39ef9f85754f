#pragma once
// The columns of a run's log (docs/log-format.md): their names, and one LogRow's values in that
// order. The CSV writer (csv_log_writer.hpp) and the Python module's arrays both use them.

#include <string>
#include <vector>

#include "runtime/log_row.hpp"

namespace aerowrench::runtime {

struct LogLayout {
  int rotor_count = 0;                   // columns rotor_cmd_<i>_radps, rotor_applied_<i>_radps
  std::vector<std::string> joint_names;  // columns q_<joint>, tau_<joint>, servo_target_<joint>
  bool tool_columns = false;             // p_tool_{x,y,z}_W_m
  // f_<source>_{x,y,z}_W_N, tau_<source>_{x,y,z}_W_Nm per LogRow::physical_W source, last.
  bool physical_wrench_columns = false;
};

// The column names, in order (t_s first, then up to the energy balance's, the physical wrench's).
std::vector<std::string> log_column_names(const LogLayout& layout);
// Appends the row's values in the order of log_column_names: NaN for rotors a row has none of
// and for a missing tool point; mixer_saturated as 0 or 1.
void append_log_values(const LogRow& row, const LogLayout& layout, std::vector<double>& values);

}  // namespace aerowrench::runtime
