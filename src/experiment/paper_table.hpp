#pragma once
// The paper's case studies (Section 7.2) beside ours: the Markdown table of `aerowrench paper`,
// with the figures the paper prints and the targets our runs are held to.

#include <string>
#include <vector>

#include "experiment/paper_variant.hpp"
#include "experiment/runner.hpp"

namespace aerowrench::experiment {

struct PaperCaseRuns {
  std::string case_name;  // "A", "B" or "C"
  std::string scenario;   // e.g. "case_a_circle"
  RunOutcome compensated;
  RunOutcome uncompensated;
};

// One checked target: what is required, what we got, whether it holds.
struct PaperCheck {
  std::string case_name;
  std::string what;
  std::string required;
  double value = 0.0;
  bool met = false;
};

// The targets of the paper reproduction, evaluated on the runs (A, B and C in any order).
std::vector<PaperCheck> check_paper_targets(const std::vector<PaperCaseRuns>& runs);

// The Markdown document: our figures beside the paper's, then the checks; with `variant_runs`
// (the same cases in the same order, flown with `variant`'s overrides), a section with the
// variant beside the shipped runs. The targets are checked on the shipped runs only.
std::string paper_table_markdown(const std::vector<PaperCaseRuns>& runs,
                                 const std::vector<PaperCaseRuns>& variant_runs = {},
                                 const PaperVariant& variant = {});

}  // namespace aerowrench::experiment
