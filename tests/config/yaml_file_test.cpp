// The one YAML reader of parameters, scenarios and profiles (issue 17): ordinary YAML without
// OpenCV's "%YAML:1.0" line, syntax errors as "file:line: what", every wrong value listed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "config/params.h"
#include "config/yaml_file.h"

namespace visgrasp {
namespace {

std::string writeFile(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("visgrasp_yaml_" + name);
  std::ofstream(path) << text;
  return path.string();
}

std::string loadError(const std::string& path) {
  ParamSet p;
  try {
    p.loadFile(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return {};
}

TEST(YamlFile, OrdinaryYamlWithoutTheOpenCvHeaderLoads) {
  const std::string path = writeFile("plain.yaml", "# gains\nfar:\n  k_v: 0.7\n");
  ParamSet p;
  p.loadFile(path);
  EXPECT_DOUBLE_EQ(p.get("far.k_v"), 0.7);
  const std::string with = writeFile("header.yaml", "%YAML:1.0\n---\nfar:\n  k_v: 0.6\n");
  p.loadFile(with);
  EXPECT_DOUBLE_EQ(p.get("far.k_v"), 0.6);
}

TEST(YamlFile, ASyntaxErrorIsReportedWithItsFileAndLine) {
  // Line 4 lacks its colon; without the header the line numbers are still the file's own.
  const std::string path = writeFile("broken.yaml", "far:\n  k_v: 0.3\n\n  k_w 0.2\n");
  const std::string e = loadError(path);
  EXPECT_EQ(e.rfind(path + ":4: ", 0), 0u) << e;
  EXPECT_EQ(e.find("OpenCV"), std::string::npos) << e;
  const std::string hdr = writeFile("broken2.yaml", "%YAML:1.0\nfar:\n  k_v: 0.3\n  k_w 0.2\n");
  EXPECT_EQ(loadError(hdr).rfind(hdr + ":4: ", 0), 0u) << loadError(hdr);
  EXPECT_EQ(loadError("/no/such/file.yaml").rfind("/no/such/file.yaml: cannot open", 0), 0u);
}

TEST(YamlFile, EveryWrongValueIsListedWithItsLine) {
  const std::string path =
      writeFile("wrong.yaml", "far:\n  k_v: 99\n  k_nonsense: 1\nnear:\n  law: sideways\n");
  const std::string e = loadError(path);
  EXPECT_NE(e.find(path + ":2: far.k_v"), std::string::npos) << e;
  EXPECT_NE(e.find(path + ":3: unknown key 'far.k_nonsense'"), std::string::npos) << e;
  EXPECT_NE(e.find(path + ":5: near.law"), std::string::npos) << e;
  EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 2) << e;  // three lines
}

TEST(YamlFile, KeyLinesFollowTheNesting) {
  const std::string text = "near:\n  k_v: 1\nfar:\n  # k_v: 3\n  k_w: 2\n  k_v: 3\n";
  EXPECT_EQ(yamlKeyLine(text, "far.k_v"), 6);
  EXPECT_EQ(yamlKeyLine(text, "near.k_v"), 2);
  EXPECT_EQ(yamlKeyLine(text, "far.k_theta1"), 0);
}

}  // namespace
}  // namespace visgrasp
