#include "experiment/paper_table.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace aerowrench::experiment {
namespace {

std::string fixed(double value, int digits) {
  if (!std::isfinite(value)) return "n/a";
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

std::string sci(double value) {
  if (!std::isfinite(value)) return "n/a";
  std::ostringstream out;
  out << std::scientific << std::setprecision(1) << value;
  return out.str();
}

std::string cm(double metres) { return fixed(100.0 * metres, 1) + " cm"; }
std::string deg(double degrees) { return fixed(degrees, 1) + "°"; }
std::string millijoules(double joules) {
  return std::isfinite(joules) ? fixed(1000.0 * joules, 2) + " mJ" : "n/a";
}
std::string percent(double share) {
  return std::isfinite(share) ? fixed(100.0 * share, 1) + " %" : "n/a";
}

double ratio(double a, double b) { return b > 0 ? a / b : std::nan(""); }

// Within a factor of 2 of the paper's figure.
bool within_factor_two(double ours, double paper) {
  return std::isfinite(ours) && ours >= 0.5 * paper && ours <= 2.0 * paper;
}

void add(std::vector<PaperCheck>& checks, const std::string& c, std::string what,
         std::string required, double value, bool met) {
  checks.push_back({c, std::move(what), std::move(required), value, met && std::isfinite(value)});
}

double min_damping_ratio(const RunOutcome& outcome) {
  const nlohmann::json& check = outcome.summary.value("gain_check", nlohmann::json::object());
  return check.value("min_damping_ratio", std::nan(""));
}

// The shipped runs beside the variant's, case by case.
std::string variant_section(const std::vector<PaperCaseRuns>& runs,
                            const std::vector<PaperCaseRuns>& variant_runs,
                            const PaperVariant& variant) {
  std::ostringstream md;
  md << "\n## The reality gap: " << variant.name << "\n\nThe same cases with";
  for (std::size_t i = 0; i < variant.overrides.size(); ++i) {
    md << (i == 0 ? " " : ", ") << "`" << variant.overrides[i] << "`";
  }
  md << " (experiments/paper/variants/" << variant.name
     << ".yaml, where each setting's source is given). The targets above are held by the "
        "shipped runs only.\n\n"
     << "| case | quantity | shipped, without | " << variant.name << ", without | shipped, with | "
     << variant.name << ", with |\n|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < runs.size() && i < variant_runs.size(); ++i) {
    const PaperCaseRuns &a = runs[i], &b = variant_runs[i];
    const std::string name = a.case_name + " (" + a.scenario + ")";
    const auto row = [&](const std::string& quantity, auto format, auto value) {
      md << "| " << name << " | " << quantity << " | " << format(value(a.uncompensated)) << " | "
         << format(value(b.uncompensated)) << " | " << format(value(a.compensated)) << " | "
         << format(value(b.compensated)) << " |\n";
    };
    row(
        "status", [](const std::string& s) { return s; },
        [](const RunOutcome& o) { return o.status.status; });
    row("mean ‖e_p‖", cm, [](const RunOutcome& o) { return o.metrics.mean_position_error_m; });
    row("mean ‖e_η‖", deg, [](const RunOutcome& o) { return o.metrics.mean_attitude_error_deg; });
    row(
        "estimator error, rms ‖f̂ − f‖ [N]", [](double v) { return fixed(v, 3); },
        [](const RunOutcome& o) { return o.metrics.estimator_force_rms_error_N; });
    row(
        "estimator error, rms ‖τ̂ − τ‖ [N m]", [](double v) { return fixed(v, 4); },
        [](const RunOutcome& o) { return o.metrics.estimator_moment_rms_error_Nm; });
    row(
        "gain check: least damping ratio", [](double v) { return fixed(v, 3); }, min_damping_ratio);
  }
  return md.str();
}

}  // namespace

std::vector<PaperCheck> check_paper_targets(const std::vector<PaperCaseRuns>& runs) {
  std::vector<PaperCheck> checks;
  for (const PaperCaseRuns& r : runs) {
    const RunMetrics &on = r.compensated.metrics, &off = r.uncompensated.metrics;
    const std::string& c = r.case_name;
    const bool ok = r.compensated.status.status == "ok" && r.uncompensated.status.status == "ok";
    add(checks, c, "both runs complete", "status ok", ok ? 1.0 : 0.0, ok);
    const double p_ratio = ratio(on.mean_position_error_m, off.mean_position_error_m);
    if (c == "A") {
      add(checks, c, "compensated mean ‖e_p‖ [m]", "≤ 0.02", on.mean_position_error_m,
          on.mean_position_error_m <= 0.02);
      add(checks, c, "compensated / uncompensated mean ‖e_p‖", "≤ 0.4", p_ratio, p_ratio <= 0.4);
      add(checks, c, "uncompensated mean ‖e_p‖ [m] (paper ≈ 0.05)", "0.025 … 0.1",
          off.mean_position_error_m, within_factor_two(off.mean_position_error_m, 0.05));
    } else if (c == "B") {
      const double a_ratio = ratio(on.mean_attitude_error_deg, off.mean_attitude_error_deg);
      add(checks, c, "compensated / uncompensated mean ‖e_p‖", "≤ 0.5", p_ratio, p_ratio <= 0.5);
      add(checks, c, "compensated / uncompensated mean ‖e_η‖", "≤ 0.5", a_ratio, a_ratio <= 0.5);
      add(checks, c, "uncompensated mean ‖e_p‖ [m] (paper ≈ 0.09)", "0.045 … 0.18",
          off.mean_position_error_m, within_factor_two(off.mean_position_error_m, 0.09));
      add(checks, c, "uncompensated mean ‖e_η‖ [deg] (paper ≈ 10)", "5 … 20",
          off.mean_attitude_error_deg, within_factor_two(off.mean_attitude_error_deg, 10.0));
    } else if (c == "C") {
      add(checks, c, "compensated / uncompensated mean ‖e_p‖", "≤ 0.5", p_ratio, p_ratio <= 0.5);
      if (r.compensated.hold_mean_f_hat_W_N) {
        const double f_hat = r.compensated.hold_mean_f_hat_W_N->x();
        const double f_true = r.compensated.hold_mean_f_true_W_N->x();
        const double error = std::abs(f_hat - f_true) / std::abs(f_true);
        add(checks, c, "hold: |f̂_x − f_x| / |f_x|", "≤ 0.2", error, error <= 0.2);
        add(checks, c, "hold: f̂_x [N] (paper ≈ 0.8)", "0.4 … 1.6", f_hat,
            within_factor_two(f_hat, 0.8));
      }
    }
    for (const auto* outcome : {&r.compensated, &r.uncompensated}) {
      const double fidelity = outcome->metrics.estimator_fidelity_rel_rms;
      add(checks, c,
          std::string("estimator fidelity, relative rms (") +
              (outcome == &r.compensated ? "compensated" : "uncompensated") + ")",
          "≤ 0.05", fidelity, fidelity <= 0.05);
    }
  }
  return checks;
}

namespace {

// The physical wrench rows of one case (physical_wrench_metrics.hpp), without and with
// compensation.
std::string physical_wrench_rows(const std::string& name, const PhysicalWrenchMetrics& off,
                                 const PhysicalWrenchMetrics& on) {
  std::ostringstream md;
  std::string parts_off, parts_on;
  for (std::size_t i = 0; i < runtime::kWrenchSourceCount; ++i) {
    const std::string sep = i == 0 ? "" : " / ";
    parts_off += sep + fixed(off.sources[i].force_rms_N, 3);
    parts_on += sep + fixed(on.sources[i].force_rms_N, 3);
  }
  md << "| " << name << " | unknown force by source, rms ‖f‖ [N]: joints / aero / contacts / "
     << "actuator / mismatch | — | " << parts_off << " | — | " << parts_on << " |\n";
  md << "| " << name << " | physical external force (joints + aero + contacts), rms | — | "
     << fixed(off.external.force_rms_N, 3) << " N | — | " << fixed(on.external.force_rms_N, 3)
     << " N |\n";
  md << "| " << name << " | estimator error against it, rms ‖f̂ − f_ext‖ | — | "
     << fixed(off.estimator_force_rms_error_vs_external_N, 3) << " N | — | "
     << fixed(on.estimator_force_rms_error_vs_external_N, 3) << " N |\n";
  md << "| " << name << " | estimator error against it, rms ‖τ̂ − τ_ext‖ | — | "
     << fixed(off.estimator_moment_rms_error_vs_external_Nm, 4) << " N m | — | "
     << fixed(on.estimator_moment_rms_error_vs_external_Nm, 4) << " N m |\n";
  md << "| " << name << " | sources against the unknown wrench, max ‖f − Σ‖ (‖τ − Σ‖) | — | "
     << sci(off.balance_force_max_N) << " N (" << sci(off.balance_moment_max_Nm) << " N m) | — | "
     << sci(on.balance_force_max_N) << " N (" << sci(on.balance_moment_max_Nm) << " N m) |\n";
  return md.str();
}

}  // namespace

std::string paper_table_markdown(const std::vector<PaperCaseRuns>& runs,
                                 const std::vector<PaperCaseRuns>& variant_runs,
                                 const PaperVariant& variant) {
  std::ostringstream md;
  md << "# The paper's case studies, reproduced\n\n"
     << "Ruggiero et al., Section 7.2. Means over each scenario's metrics window (the paper "
        "leaves out take-off, landing and reaching the first point). Paper figures are read from "
        "its text. The energy rows are the balance of (20) with the true unknown wrench "
        "(docs/passivity.md): what the unknown wrench's estimation error f̃, τ̃ pushed into the "
        "tracking error, and the energy the implementation added against what the controller "
        "dissipated. The source rows split the unknown wrench by what the simulator physically "
        "applies to the base (docs/log-format.md): the estimate is built to find all of it, so "
        "its error against the physical external wrench (joints + aero + contacts) is what it "
        "attributes to the rotors and the model.\n\n"
     << "| case | quantity | paper, without | ours, without | paper, with | ours, with |\n"
     << "|---|---|---|---|---|---|\n";
  for (const PaperCaseRuns& r : runs) {
    const RunMetrics &on = r.compensated.metrics, &off = r.uncompensated.metrics;
    const std::string name = r.case_name + " (" + r.scenario + ")";
    const char* paper_p_off = r.case_name == "A" ? "≈ 5 cm" : r.case_name == "B" ? "≈ 9 cm" : "—";
    const char* paper_p_on = r.case_name == "A" ? "< 2 cm" : "better";
    const char* paper_eta_off = r.case_name == "B" ? "≈ 10°" : "—";
    md << "| " << name << " | mean ‖e_p‖ | " << paper_p_off << " | "
       << cm(off.mean_position_error_m) << " | " << paper_p_on << " | "
       << cm(on.mean_position_error_m) << " |\n";
    md << "| " << name << " | mean ‖e_η‖ | " << paper_eta_off << " | "
       << deg(off.mean_attitude_error_deg) << " | " << (r.case_name == "B" ? "better" : "—")
       << " | " << deg(on.mean_attitude_error_deg) << " |\n";
    md << "| " << name << " | max ‖e_p‖ | — | " << cm(off.max_position_error_m) << " | — | "
       << cm(on.max_position_error_m) << " |\n";
    if (r.compensated.hold_mean_f_hat_W_N) {
      md << "| " << name << " | hold: f̂_x (true f_x) | — | "
         << fixed(r.uncompensated.hold_mean_f_hat_W_N->x(), 3) << " N ("
         << fixed(r.uncompensated.hold_mean_f_true_W_N->x(), 3) << " N) | ≈ 0.8 N | "
         << fixed(r.compensated.hold_mean_f_hat_W_N->x(), 3) << " N ("
         << fixed(r.compensated.hold_mean_f_true_W_N->x(), 3) << " N) |\n";
    }
    md << "| " << name << " | estimator error, rms ‖f̂ − f‖ | — | "
       << fixed(off.estimator_force_rms_error_N, 3) << " N | — | "
       << fixed(on.estimator_force_rms_error_N, 3) << " N |\n";
    md << "| " << name << " | estimator error, rms ‖τ̂ − τ‖ | — | "
       << fixed(off.estimator_moment_rms_error_Nm, 4) << " N m | — | "
       << fixed(on.estimator_moment_rms_error_Nm, 4) << " N m |\n";
    md << "| " << name << " | estimator fidelity (rel. rms) | — | "
       << fixed(off.estimator_fidelity_rel_rms, 4) << " | — | "
       << fixed(on.estimator_fidelity_rel_rms, 4) << " |\n";
    if (r.compensated.physical_wrench && r.uncompensated.physical_wrench) {
      md << physical_wrench_rows(name, *r.uncompensated.physical_wrench,
                                 *r.compensated.physical_wrench);
    }
    const double wrench_off = r.uncompensated.passivity.wrench_energy_J;
    const double wrench_on = r.compensated.passivity.wrench_energy_J;
    md << "| " << name << " | energy the unknown wrench injected, ∫ max(0, ė_pᵀf̃ + v_ηᵀτ̃) dt | — | "
       << millijoules(wrench_off) << " | — | " << millijoules(wrench_on) << " |\n";
    md << "| " << name << " | share of it compensation removed, 1 − with/without | — | — | — | "
       << percent(1.0 - ratio(wrench_on, wrench_off)) << " |\n";
    md << "| " << name << " | balance residual / dissipation (energy) | — | "
       << fixed(r.uncompensated.passivity.residual_ratio, 3) << " | — | "
       << fixed(r.compensated.passivity.residual_ratio, 3) << " |\n";
    md << "| " << name << " | real-time factor | — | "
       << fixed(r.uncompensated.summary.value("real_time_factor", 0.0), 0) << "× | — | "
       << fixed(r.compensated.summary.value("real_time_factor", 0.0), 0) << "× |\n";
  }
  md << "\n## Targets\n\n| case | check | required | ours | met |\n|---|---|---|---|---|\n";
  for (const PaperCheck& c : check_paper_targets(runs)) {
    md << "| " << c.case_name << " | " << c.what << " | " << c.required << " | "
       << fixed(c.value, 4) << " | " << (c.met ? "yes" : "**no**") << " |\n";
  }
  if (!variant_runs.empty()) md << variant_section(runs, variant_runs, variant);
  return md.str();
}

}  // namespace aerowrench::experiment
