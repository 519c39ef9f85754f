// The bad-input corpus (test/bad_input/expected_messages.tsv) through the real CLI: every
// malformed URDF, scenario or sweep gives exit code 2 and a message naming the file and what is
// wrong — never a crash, a hang or a silently wrong run. Files in a meshes/ folder are not cases:
// they are the bad meshes that URDF cases refer to; nor are the vehicle files of vehicle/ (each
// case there is a URDF that `inspect` reads with the vehicle file beside it).

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

const std::filesystem::path kCorpus =
    std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "test" / "bad_input";

struct Case {
  std::string file;      // relative to kCorpus
  std::string fragment;  // must appear in stderr
};

std::vector<Case> read_manifest() {
  std::vector<Case> cases;
  std::ifstream in(kCorpus / "expected_messages.tsv");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto tab = line.find('\t');
    cases.push_back({line.substr(0, tab), tab == std::string::npos ? "" : line.substr(tab + 1)});
  }
  return cases;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class BadInput : public testing::TestWithParam<Case> {};

TEST_P(BadInput, ExitsWithTwoAndSaysWhatIsWrong) {
  const Case& c = GetParam();
  const std::filesystem::path file = kCorpus / c.file;
  ASSERT_TRUE(std::filesystem::exists(file)) << file;
  const auto scratch = std::filesystem::temp_directory_path() / "aerowrench_bad_input";
  std::filesystem::create_directories(scratch);
  const std::string stem = file.stem().string() + "_" + file.parent_path().filename().string();
  const auto err = scratch / (stem + ".err");
  std::string command = std::string("'") + AEROWRENCH_BINARY + "' ";
  if (file.extension() == ".urdf" || file.extension() == ".xacro") {
    command += "inspect '" + file.string() + "'";
  } else if (file.parent_path().filename() == "sweep") {
    command += "batch '" + file.string() + "' --out '" + (scratch / stem).string() + "'";
  } else {
    command += "run '" + file.string() + "' --out '" + (scratch / stem).string() + "'";
  }
  const int status = std::system((command + " >/dev/null 2>'" + err.string() + "'").c_str());
  ASSERT_TRUE(WIFEXITED(status)) << "killed by a signal: " << command;
  EXPECT_EQ(WEXITSTATUS(status), 2) << command;
  const std::string message = read_text(err);
  EXPECT_NE(message.find(file.filename().string()), std::string::npos) << message;
  EXPECT_NE(message.find(c.fragment), std::string::npos) << message;
  // Bad input writes no results.
  EXPECT_FALSE(std::filesystem::exists(scratch / stem / "summary.json"));
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, testing::ValuesIn(read_manifest()),
                         [](const testing::TestParamInfo<Case>& info) {
                           std::string name = info.param.file;
                           for (char& ch : name) {
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           }
                           return name;
                         });

TEST(BadInputCorpus, HasAtLeastThirtyCasesAndEveryFileIsListed) {
  const std::vector<Case> cases = read_manifest();
  EXPECT_GE(cases.size(), 30u);
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kCorpus)) {
    const bool vehicle_file_of_a_case =
        entry.path().parent_path().filename() == "vehicle" && entry.path().extension() == ".yaml";
    if (entry.is_regular_file() && entry.path().filename() != "expected_messages.tsv" &&
        entry.path().parent_path().filename() != "meshes" && !vehicle_file_of_a_case) {
      ++files;
    }
  }
  EXPECT_EQ(files, cases.size());
}

}  // namespace
