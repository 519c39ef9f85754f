// Tests of the manipulation table (experiment/manipulation_table.hpp): the place goal and weight
// come from the scenario (box start + the vehicle's carry displacement, m g); every figure in
// the Markdown is the one of the summary.json it was read from (summaries written here with
// chosen numbers, so the expected text follows from them by hand), and the checks hold the
// numbers to the targets. Last, `aerowrench manipulation` end to end: it writes the six
// runs and a table equal to the one rebuilt from the summaries it left in the directory.

#include "experiment/manipulation_table.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "support/temp_files.hpp"

namespace aerowrench::experiment {
namespace {

using test_support::read_text;

std::filesystem::path fresh_dir(const std::string& name) {
  return test_support::fresh_dir("manipulation_test", name);
}

const std::filesystem::path kExperiments =
    std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "experiments" / "manipulation";

void write_summary(const std::filesystem::path& dir, const nlohmann::json& j) {
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "summary.json") << j.dump(2);
}

nlohmann::json task(const std::string& name, const std::string& status, double fz, double mean_e_m,
                    double max_e_m, double fz_true) {
  return {{"name", name},
          {"status", status},
          {"message", status == "ok" ? "" : "not done after 8 s"},
          {"mean_f_hat_W_N", {0.0, 0.0, fz}},
          {"mean_f_true_W_N", {0.0, 0.0, fz_true}},
          {"mean_position_error_m", mean_e_m},
          {"mean_position_offset_W_m", {0.0, 0.0, -mean_e_m}},
          {"max_position_error_m", max_e_m}};
}

const ManipulationCheck& check(const std::vector<ManipulationCheck>& checks,
                               const std::string& experiment, const std::string& prefix) {
  for (const auto& c : checks) {
    if (c.experiment == experiment && c.what.rfind(prefix, 0) == 0) return c;
  }
  throw std::runtime_error("no check " + experiment + ": " + prefix);
}

TEST(ManipulationTable, TargetsComeFromTheScenario) {
  const ManipulationTargets t =
      manipulation_targets(load_scenario(kExperiments / "pick_and_place.yaml"));
  // Box at (0.10, 0, 0.72); first go_to (0, 0, 1), last carry (`lower`) (1, 0, 1).
  ASSERT_TRUE(t.place_goal_W_m);
  EXPECT_NEAR((*t.place_goal_W_m - Eigen::Vector3d(1.10, 0.0, 0.72)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(t.object_weight_N, 0.2 * 9.80665, 1e-9);
  EXPECT_GT(t.stiffness_z_N_per_m, 0.0);
}

TEST(ManipulationTable, FiguresAreReadFromTheSummariesAndChecked) {
  const auto dir = fresh_dir("table");
  write_summary(dir / "arm_swing" / "with", {{"status", "ok"},
                                             {"mean_position_error_m", 0.0123},
                                             {"passivity_wrench_energy_J", 0.05},
                                             {"tasks", nlohmann::json::array()}});
  write_summary(dir / "arm_swing" / "without", {{"status", "ok"},
                                                {"mean_position_error_m", 0.0410},
                                                {"passivity_wrench_energy_J", 0.8},
                                                {"tasks", nlohmann::json::array()}});
  const double weight = 2.0;  // m g [N]
  write_summary(dir / "pick_and_place" / "with",
                {{"status", "ok"},
                 {"tasks_ok", true},
                 {"max_grasp_drift_m", 0.0042},
                 {"object_final_position_m", {1.12, 0.0, 0.72}},
                 {"tasks",
                  {task("before_grasp", "ok", -3.0, 0.001, 0.002, -3.0),
                   task("lift", "ok", -5.1, 0.004, 0.03, -5.0),
                   task("loaded", "ok", -4.9, 0.002, 0.004, -5.0)}}});
  write_summary(dir / "pick_and_place" / "without",
                {{"status", "ok"},
                 {"tasks_ok", false},
                 {"max_grasp_drift_m", 0.003},
                 {"object_final_position_m", {0.1, 0.0, 0.8}},
                 {"tasks",
                  {task("before_grasp", "ok", -3.0, 0.03, 0.04, -3.0),
                   task("lift", "timeout", -5.0, 0.0524, 0.2, -5.0),
                   {{"name", "loaded"}, {"status", "skipped"}}}}});
  write_summary(dir / "payload_drop" / "with",
                {{"status", "ok"}, {"tasks", {task("after_drop", "ok", 0.0, 0.01, 0.0731, 0.0)}}});
  write_summary(dir / "payload_drop" / "without",
                {{"status", "ok"}, {"tasks", {task("after_drop", "ok", 0.0, 0.05, 0.2468, 0.0)}}});

  ManipulationTargets pick;
  pick.place_goal_W_m = Eigen::Vector3d(1.10, 0.0, 0.72);
  pick.object_weight_N = weight;
  pick.stiffness_z_N_per_m = 100.0;
  const std::vector<ManipulationCase> cases = {
      read_manipulation_case("arm_swing", dir / "arm_swing", {}),
      read_manipulation_case("pick_and_place", dir / "pick_and_place", pick),
      read_manipulation_case("payload_drop", dir / "payload_drop", {})};
  const std::string md = manipulation_table_markdown(cases);
  for (const char* expected :
       {"| arm_swing | mean ‖e_p‖ | with ≤ 0.5 × without | 4.1 cm | 1.2 cm |",
        "| pick_and_place | box drift in the palm | ≤ 1 cm | 0.3 cm | 0.4 cm |",
        "| pick_and_place | box final position − place goal | ≤ 3 cm |",
        "| 2.0 cm |",  // |(1.12, 0, 0.72) − goal|
        "-1.900 N",    // −4.9 − (−3.0)
        "| 24.7 cm | 7.3 cm |", "`lift` timeout (not done after 8 s)",
        "| pick_and_place | lift: −f_z / K_p,z (K_p,z = 100 N/m) | — | 5.0 cm | 5.0 cm |",
        "| pick_and_place | lift: sag −(p − p_d)_z (settled half) | — | 5.2 cm | 0.4 cm |",
        // 0.8 J without, 0.05 J with: 1 − 0.05/0.8 = 93.75 % removed.
        "| arm_swing | energy the unknown wrench injected, ∫ max(0, ė_pᵀf̃ + v_ηᵀτ̃) dt | — | "
        "800.00 mJ | 50.00 mJ |",
        "| arm_swing | share of it compensation removed, 1 − with/without | — | — | 93.8 % |",
        // pick_and_place has no passivity keys (older summaries): n/a.
        "| pick_and_place | share of it compensation removed, 1 − with/without | — | — | n/a |"}) {
    EXPECT_NE(md.find(expected), std::string::npos) << "missing '" << expected << "' in\n" << md;
  }
  const auto checks = check_manipulation_targets(cases);
  EXPECT_NEAR(check(checks, "arm_swing", "mean ‖e_p‖ with / without").value, 0.0123 / 0.0410,
              1e-12);
  EXPECT_TRUE(check(checks, "arm_swing", "mean ‖e_p‖ with / without").met);
  EXPECT_NEAR(check(checks, "pick_and_place", "with: abs(Δf̂_z").value, 0.1 / weight, 1e-12);
  EXPECT_TRUE(check(checks, "pick_and_place", "with: abs(Δf̂_z").met);
  EXPECT_NEAR(check(checks, "pick_and_place", "with: box final").value, 0.02, 1e-12);
  EXPECT_NEAR(check(checks, "pick_and_place", "without: lift sag").value, 0.0524 / 0.05, 1e-12);
  EXPECT_TRUE(check(checks, "pick_and_place", "without: lift sag").met);
  EXPECT_NEAR(check(checks, "payload_drop", "with: max").value, 0.0731, 1e-12);
  EXPECT_TRUE(check(checks, "payload_drop", "with: max").met);

  // A summary that misses its targets is reported as such.
  write_summary(dir / "payload_drop" / "with",
                {{"status", "ok"}, {"tasks", {task("after_drop", "ok", 0.0, 0.01, 0.15, 0.0)}}});
  const auto missed = check_manipulation_targets(
      {read_manipulation_case("payload_drop", dir / "payload_drop", {})});
  EXPECT_FALSE(check(missed, "payload_drop", "with: max").met);
  EXPECT_THROW(read_manipulation_case("nothing", dir / "nothing", {}), std::runtime_error);
  std::filesystem::remove_all(dir);
}

TEST(ManipulationTable, CommandWritesTheTableOfItsSummaries) {
  const auto dir = fresh_dir("cli");
  const std::string command = std::string(AEROWRENCH_BINARY) + " manipulation --no-plots --out '" +
                              dir.string() + "' > '" + (dir / "output.txt").string() + "' 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status)) << read_text(dir / "output.txt");
  EXPECT_EQ(WEXITSTATUS(status), 0) << read_text(dir / "output.txt");
  std::vector<ManipulationCase> cases;
  for (const std::string name : {"arm_swing", "pick_and_place", "payload_drop"}) {
    for (const char* run : {"with", "without"}) {
      EXPECT_TRUE(std::filesystem::exists(dir / name / run / "log.csv")) << name << "/" << run;
    }
    cases.push_back(read_manipulation_case(
        name, dir / name, manipulation_targets(load_scenario(kExperiments / (name + ".yaml")))));
  }
  EXPECT_EQ(read_text(dir / "manipulation_table.md"), manipulation_table_markdown(cases));
  // The compensated arm swing's mean error as the summary has it.
  const double e = cases[0].with.at("mean_position_error_m").get<double>();
  std::ostringstream cm;
  cm << std::fixed << std::setprecision(1) << 100.0 * e << " cm |\n";
  EXPECT_NE(read_text(dir / "manipulation_table.md").find(cm.str()), std::string::npos);
  const std::string header = read_text(dir / "pick_and_place" / "with" / "log.csv").substr(0, 4000);
  // The tool point after the joints, then the energy balance's columns (docs/log-format.md).
  EXPECT_NE(header.find(",p_tool_x_W_m,p_tool_y_W_m,p_tool_z_W_m,storage_translational_J,"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace aerowrench::experiment
