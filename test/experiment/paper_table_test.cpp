// Tests of experiment/paper_table: the energy rows of the balance of (20) (docs/passivity.md)
// show the runs' numbers, and the share compensation removed is 1 − with/without of them (runs
// built here with chosen numbers, so the expected text follows by hand).

#include "experiment/paper_table.hpp"

#include <gtest/gtest.h>

#include <string>

namespace aerowrench::experiment {
namespace {

RunOutcome outcome(double wrench_energy_J, double residual_ratio) {
  RunOutcome o;
  o.status.status = "ok";
  o.summary = {{"real_time_factor", 90.0}};
  o.passivity.wrench_energy_J = wrench_energy_J;
  o.passivity.residual_ratio = residual_ratio;
  return o;
}

TEST(PaperTable, EnergyRowsShowTheInjectedEnergyAndTheShareCompensationRemoved) {
  const std::vector<PaperCaseRuns> runs = {
      {"B", "case_b_pendulum", outcome(0.04, 0.056), outcome(1.25, 0.009)}};
  const std::string md = paper_table_markdown(runs);
  for (const char* expected :
       {"| B (case_b_pendulum) | energy the unknown wrench injected, ∫ max(0, ė_pᵀf̃ + v_ηᵀτ̃) dt "
        "| — | 1250.00 mJ | — | 40.00 mJ |",
        // 1 − 0.04/1.25 = 96.8 %.
        "| B (case_b_pendulum) | share of it compensation removed, 1 − with/without | — | — | — | "
        "96.8 % |",
        "| B (case_b_pendulum) | balance residual / dissipation (energy) | — | 0.009 | — | 0.056 "
        "|"}) {
    EXPECT_NE(md.find(expected), std::string::npos) << "missing '" << expected << "' in\n" << md;
  }
}

// The variant's section puts each case's variant runs beside its shipped ones, column by column
// (without, variant without, with, variant with), and names the overrides.
TEST(PaperTable, VariantSectionPutsTheVariantBesideTheShippedRuns) {
  const auto with_error = [](double e_p_m, double damping) {
    RunOutcome o = outcome(0.0, 0.0);
    o.metrics.mean_position_error_m = e_p_m;
    o.summary["gain_check"] = {{"min_damping_ratio", damping}};
    return o;
  };
  const std::vector<PaperCaseRuns> shipped = {
      {"A", "case_a_circle", with_error(0.0056, 0.338), with_error(0.0465, 0.346)}};
  const std::vector<PaperCaseRuns> variant_runs = {
      {"A", "case_a_circle_realistic", with_error(0.0146, 0.160), with_error(0.0475, 0.227)}};
  const PaperVariant variant{"realistic", {"sensors.motion_capture.latency_s=0.02"}};
  const std::string md = paper_table_markdown(shipped, variant_runs, variant);
  for (const char* expected :
       {"## The reality gap: realistic",
        "The same cases with `sensors.motion_capture.latency_s=0.02`",
        "| A (case_a_circle) | mean ‖e_p‖ | 4.7 cm | 4.8 cm | 0.6 cm | 1.5 cm |",
        "| A (case_a_circle) | gain check: least damping ratio | 0.346 | 0.227 | 0.338 | 0.160 "
        "|"}) {
    EXPECT_NE(md.find(expected), std::string::npos) << "missing '" << expected << "' in\n" << md;
  }
  EXPECT_EQ(paper_table_markdown(shipped).find("reality gap"), std::string::npos);
}

TEST(PaperTable, NoInjectedEnergyWithoutCompensationGivesNoShare) {
  const std::string md =
      paper_table_markdown({{"A", "case_a_circle", outcome(0.01, 0.1), outcome(0.0, 0.0)}});
  EXPECT_NE(md.find("| A (case_a_circle) | share of it compensation removed, 1 − with/without | — "
                    "| — | — | n/a |"),
            std::string::npos)
      << md;
}

}  // namespace
}  // namespace aerowrench::experiment
