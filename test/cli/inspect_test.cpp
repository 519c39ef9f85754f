// `aerowrench inspect --nominal` through the real CLI: the block it prints for the paper's
// Pelican has the paper's numbers (Section 7.1: m = 1.2 kg, I_b = diag(3.4, 3.4, 4.7)·10⁻³ kg m²,
// ρ_u = 1.8·10⁻⁵ N s², c = 8·10⁻⁷ N m s²), read back as YAML; without a vehicle file it is
// refused (exit 2).

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace {

const std::filesystem::path kSource(AEROWRENCH_SOURCE_DIR);

// stdout of `command`, and its exit code.
std::string output_of(const std::string& command, int& exit_code) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  const int status = ::pclose(pipe);
  exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

TEST(InspectNominal, PelicanBlockHasThePapersNumbers) {
  int code = -1;
  const std::string text = output_of(std::string("'") + AEROWRENCH_BINARY + "' inspect '" +
                                         (kSource / "urdf/pelican.urdf").string() + "' --nominal",
                                     code);
  ASSERT_EQ(code, 0) << text;
  const YAML::Node nominal = YAML::Load(text)["nominal"];
  ASSERT_TRUE(nominal.IsMap()) << text;
  EXPECT_NEAR(nominal["mass_kg"].as<double>(), 1.2, 1e-8);
  const double inertia[3] = {3.4e-3, 3.4e-3, 4.7e-3};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(nominal["inertia_diagonal_kgm2"][i].as<double>(), inertia[i], 1e-11) << i;
  }
  EXPECT_NEAR(nominal["thrust_coeff_Ns2"].as<double>(), 1.8e-5, 1e-14);
  EXPECT_NEAR(nominal["drag_coeff_Nms2"].as<double>(), 8e-7, 1e-15);
}

TEST(InspectNominal, NeedsAVehicleFile) {
  const auto dir = std::filesystem::temp_directory_path() / "aerowrench_inspect_nominal";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(kSource / "urdf/pelican.urdf", dir / "alone.urdf",
                             std::filesystem::copy_options::overwrite_existing);
  int code = -1;
  output_of(std::string("'") + AEROWRENCH_BINARY + "' inspect '" + (dir / "alone.urdf").string() +
                "' --nominal 2>/dev/null",
            code);
  EXPECT_EQ(code, 2);
}

}  // namespace
