#include "experiment/manipulation_table.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "sim/objects/object_mass_properties.hpp"

namespace aerowrench::experiment {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string fixed(double value, int digits) {
  if (!std::isfinite(value)) return "n/a";
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}
std::string newtons(double value) { return std::isfinite(value) ? fixed(value, 3) + " N" : "n/a"; }
std::string millijoules(double joules) {
  return std::isfinite(joules) ? fixed(1000.0 * joules, 2) + " mJ" : "n/a";
}
std::string percent(double share) {
  return std::isfinite(share) ? fixed(100.0 * share, 1) + " %" : "n/a";
}
std::string cm(double metres) {
  return std::isfinite(metres) ? fixed(100.0 * metres, 1) + " cm" : "n/a";
}

// A number of a summary (null, a missing key or a non-number: NaN).
double number(const nlohmann::json& j, const std::string& key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : kNaN;
}

Eigen::Vector3d vector3(const nlohmann::json& j, const std::string& key) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_array() || it->size() != 3) return Eigen::Vector3d::Constant(kNaN);
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v[i] = (*it)[i].is_number() ? (*it)[i].get<double>() : kNaN;
  return v;
}

const nlohmann::json& task(const nlohmann::json& summary, const std::string& name) {
  static const nlohmann::json kNone = nlohmann::json::object();
  const auto it = summary.find("tasks");
  if (it == summary.end() || !it->is_array()) return kNone;
  for (const nlohmann::json& t : *it) {
    if (t.value("name", "") == name) return t;
  }
  return kNone;
}

std::string status_of(const nlohmann::json& summary) { return summary.value("status", "missing"); }

// f̂_z(loaded) − f̂_z(before_grasp) [N], means over the holds' settled halves.
double weight_change_N(const nlohmann::json& summary) {
  return vector3(task(summary, "loaded"), "mean_f_hat_W_N").z() -
         vector3(task(summary, "before_grasp"), "mean_f_hat_W_N").z();
}

double place_error_m(const ManipulationCase& c, const nlohmann::json& summary) {
  if (!c.targets.place_goal_W_m) return kNaN;
  return (vector3(summary, "object_final_position_m") - *c.targets.place_goal_W_m).norm();
}

// "ok", or the first task that did not end ok, with its status and message.
std::string tasks_outcome(const nlohmann::json& summary) {
  const auto it = summary.find("tasks");
  if (it == summary.end() || !it->is_array()) return "no tasks";
  for (const nlohmann::json& t : *it) {
    const std::string status = t.value("status", "");
    if (status != "ok") {
      std::string text = "`" + t.value("name", "?") + "` " + status;
      const std::string message = t.value("message", "");
      return message.empty() ? text : text + " (" + message + ")";
    }
  }
  return "all ok";
}

void add(std::vector<ManipulationCheck>& checks, const std::string& e, std::string what,
         std::string required, double value, bool met) {
  checks.push_back({e, std::move(what), std::move(required), value, met && std::isfinite(value)});
}

}  // namespace

ManipulationTargets manipulation_targets(const Scenario& scenario) {
  ManipulationTargets t;
  const auto& sim = scenario.sim;
  t.stiffness_z_N_per_m = sim.controller.controller.position.stiffness_N_per_m.z();
  const double g = sim.world.gravity_W.norm();
  std::optional<Eigen::Vector3d> first_goal, last_carry;
  for (const runtime::TaskSpec& task : sim.tasks) {
    if (task.kind == runtime::TaskKind::go_to && !first_goal) first_goal = task.position_m;
    if (task.kind == runtime::TaskKind::carry) last_carry = task.position_m;
  }
  for (const sim::SceneObjectSpec& o : sim.objects) {
    if (o.name != sim.grasp_object) continue;
    if (o.is_free()) {
      t.object_weight_N =
          sim::object_mass_properties(o.geometry, o.mass_kg, o.density_kg_m3).mass_kg * g;
    }
    if (first_goal && last_carry) {
      t.place_goal_W_m = o.X_WO.translation() + (*last_carry - *first_goal);
    }
  }
  return t;
}

ManipulationCase read_manipulation_case(const std::string& name, const std::filesystem::path& dir,
                                        const ManipulationTargets& targets) {
  ManipulationCase c;
  c.name = name;
  c.targets = targets;
  for (const bool with : {true, false}) {
    const std::filesystem::path path = dir / (with ? "with" : "without") / "summary.json";
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path.string() + ": cannot open the run's summary");
    try {
      (with ? c.with : c.without) = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(path.string() + ": not a JSON summary: " + e.what());
    }
  }
  return c;
}

std::vector<ManipulationCheck> check_manipulation_targets(
    const std::vector<ManipulationCase>& cases) {
  std::vector<ManipulationCheck> checks;
  for (const ManipulationCase& c : cases) {
    const nlohmann::json &on = c.with, &off = c.without;
    const std::string& e = c.name;
    const bool complete = status_of(on) == "ok" && status_of(off) == "ok";
    add(checks, e, "both runs complete", "status ok", complete ? 1.0 : 0.0, complete);
    if (e == "arm_swing") {
      const double ratio =
          number(on, "mean_position_error_m") / number(off, "mean_position_error_m");
      add(checks, e, "mean ‖e_p‖ with / without", "≤ 0.5", ratio, ratio <= 0.5);
    } else if (e == "pick_and_place") {
      const bool ok = on.value("tasks_ok", false);
      add(checks, e, "with: every task ok", "yes", ok ? 1.0 : 0.0, ok);
      const double drift = number(on, "max_grasp_drift_m");
      add(checks, e, "with: box drift in the palm through the carry [m]", "≤ 0.01", drift,
          drift <= 0.01);
      const double place = place_error_m(c, on);
      add(checks, e, "with: box final position − place goal [m]", "≤ 0.03", place, place <= 0.03);
      const double dfz = weight_change_N(on);
      const double weight = c.targets.object_weight_N;
      const double rel = std::abs(dfz + weight) / weight;
      add(checks, e, "with: abs(Δf̂_z + m g) / m g (before_grasp → loaded)", "≤ 0.1", rel,
          rel <= 0.1);
      // Remark 9: without compensation the lift ends short by f_z / K_p,z.
      const nlohmann::json& lift = task(off, "lift");
      const double sag = -vector3(lift, "mean_position_offset_W_m").z();
      const double predicted =
          -vector3(lift, "mean_f_true_W_N").z() / c.targets.stiffness_z_N_per_m;
      const double sag_ratio = sag / predicted;
      add(checks, e, "without: lift sag −(p − p_d)_z / (−f_z / K_p,z) (Remark 9)", "0.8 … 1.2",
          sag_ratio, sag_ratio >= 0.8 && sag_ratio <= 1.2);
    } else if (e == "payload_drop") {
      const double after = number(task(on, "after_drop"), "max_position_error_m");
      add(checks, e, "with: max ‖p − p_hover‖ after the drop [m]", "≤ 0.1", after, after <= 0.1);
    }
  }
  return checks;
}

std::string manipulation_table_markdown(const std::vector<ManipulationCase>& cases) {
  std::ostringstream md;
  md << "# Manipulation experiments (issue 5)\n\n"
     << "experiments/manipulation/*.yaml, each with and without compensation of the estimated "
        "wrench. The controller's nominal model is the bare vehicle: the arm, its motion and "
        "the payload are unknown to it, so without compensation the position loop carries "
        "their weight as a steady offset e_p = f / K_p (Remark 9). Every figure is read from "
        "the runs' summary.json; per-task means are over each task's second half.\n\n"
     << "| experiment | quantity | target (with) | without | with |\n|---|---|---|---|---|\n";
  for (const ManipulationCase& c : cases) {
    const nlohmann::json &on = c.with, &off = c.without;
    const std::string& e = c.name;
    auto row = [&](const std::string& what, const std::string& target, const std::string& a,
                   const std::string& b) {
      md << "| " << e << " | " << what << " | " << target << " | " << a << " | " << b << " |\n";
    };
    row("status", "ok", status_of(off), status_of(on));
    row("tasks", "all ok", tasks_outcome(off), tasks_outcome(on));
    row("mean ‖e_p‖", e == "arm_swing" ? "with ≤ 0.5 × without" : "—",
        cm(number(off, "mean_position_error_m")), cm(number(on, "mean_position_error_m")));
    row("max ‖e_p‖", "—", cm(number(off, "max_position_error_m")),
        cm(number(on, "max_position_error_m")));
    if (e == "pick_and_place") {
      row("box drift in the palm", "≤ 1 cm", cm(number(off, "max_grasp_drift_m")),
          cm(number(on, "max_grasp_drift_m")));
      row("box final position − place goal", "≤ 3 cm", cm(place_error_m(c, off)),
          cm(place_error_m(c, on)));
      row("Δf̂_z before_grasp → loaded (−m g = " + fixed(-c.targets.object_weight_N, 3) + " N)",
          "within 10 %", newtons(weight_change_N(off)), newtons(weight_change_N(on)));
      const nlohmann::json &lift_off = task(off, "lift"), &lift_on = task(on, "lift");
      row("lift: mean ‖e_p‖ (settled half)", "tolerance 3 cm",
          cm(number(lift_off, "mean_position_error_m")),
          cm(number(lift_on, "mean_position_error_m")));
      row("lift: sag −(p − p_d)_z (settled half)", "—",
          cm(-vector3(lift_off, "mean_position_offset_W_m").z()),
          cm(-vector3(lift_on, "mean_position_offset_W_m").z()));
      row("lift: −f_z / K_p,z (K_p,z = " + fixed(c.targets.stiffness_z_N_per_m, 0) + " N/m)", "—",
          cm(-vector3(lift_off, "mean_f_true_W_N").z() / c.targets.stiffness_z_N_per_m),
          cm(-vector3(lift_on, "mean_f_true_W_N").z() / c.targets.stiffness_z_N_per_m));
    }
    if (e == "payload_drop") {
      row("max ‖p − p_hover‖ after the drop", "≤ 10 cm",
          cm(number(task(off, "after_drop"), "max_position_error_m")),
          cm(number(task(on, "after_drop"), "max_position_error_m")));
    }
    const double wrench_off = number(off, "passivity_wrench_energy_J");
    const double wrench_on = number(on, "passivity_wrench_energy_J");
    row("energy the unknown wrench injected, ∫ max(0, ė_pᵀf̃ + v_ηᵀτ̃) dt", "—",
        millijoules(wrench_off), millijoules(wrench_on));
    row("share of it compensation removed, 1 − with/without", "—", "—",
        percent(1.0 - wrench_on / wrench_off));
    row("estimator fidelity (rel. rms)", "—", fixed(number(off, "estimator_fidelity_rel_rms"), 4),
        fixed(number(on, "estimator_fidelity_rel_rms"), 4));
    row("real-time factor", "—", fixed(number(off, "real_time_factor"), 0) + "×",
        fixed(number(on, "real_time_factor"), 0) + "×");
  }
  md << "\n## Targets\n\n| experiment | check | required | ours | met |\n|---|---|---|---|---|\n";
  for (const ManipulationCheck& c : check_manipulation_targets(cases)) {
    md << "| " << c.experiment << " | " << c.what << " | " << c.required << " | "
       << fixed(c.value, 4) << " | " << (c.met ? "yes" : "**no**") << " |\n";
  }
  md << "\nWithout compensation pick_and_place and payload_drop are expected to fail their "
        "`lift` (and to skip the tasks after it, so their grasp, place and drop figures are "
        "n/a): the unknown weight of arm and box leaves the vehicle −f_z / K_p,z below its "
        "goal (Remark 9), more than the task's 3 cm tolerance. That is the physical result of "
        "flying without compensation, not tuned away; the check above holds the measured sag "
        "of pick_and_place to that prediction instead of holding the run to the targets.\n";
  return md.str();
}

}  // namespace aerowrench::experiment
