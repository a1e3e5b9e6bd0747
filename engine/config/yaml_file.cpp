#include "config/yaml_file.h"

#include <fstream>
#include <regex>
#include <sstream>

#include "config/params.h"

namespace visgrasp {

namespace {

// OpenCV's parser reports "NAME(LINE): what" in the exception's function field.
std::string describeParseError(const cv::Exception& e, const std::string& path, int line_offset) {
  static const std::regex where(R"(\((\d+)\):\s*(.*)$)");
  std::smatch m;
  const std::string func = e.func;
  if (std::regex_search(func, m, where)) {
    const int line = std::max(1, std::stoi(m[1].str()) - line_offset);
    return path + ":" + std::to_string(line) + ": " + m[2].str();
  }
  return path + ": not a valid YAML file (" + e.err + ")";
}

}  // namespace

std::string readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

cv::FileStorage openYamlFile(const std::string& path) {
  std::ifstream probe(path, std::ios::binary);
  if (!probe) throw ConfigError(path + ": cannot open (missing or unreadable file)");
  const std::string text = readTextFile(path);
  const auto first = text.find_first_not_of(" \t\r\n");
  cv::FileStorage fs;
  int offset = 0;
  try {
    if (first != std::string::npos && (text[first] == '<' || text[first] == '{')) {
      fs.open(path, cv::FileStorage::READ | cv::FileStorage::FORMAT_AUTO);
    } else if (text.compare(0, 5, "%YAML") == 0) {
      fs.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
    } else {
      // Ordinary YAML: OpenCV wants its directive on the first line.
      offset = 1;
      fs.open("%YAML:1.0\n" + text,
              cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
    }
  } catch (const cv::Exception& e) {
    throw ConfigError(describeParseError(e, path, offset));
  }
  if (!fs.isOpened()) throw ConfigError(path + ": not a YAML file");
  return fs;
}

int yamlKeyLine(const std::string& text, const std::string& dotted_key) {
  std::vector<std::string> parts;
  std::stringstream ks(dotted_key);
  for (std::string p; std::getline(ks, p, '.');) parts.push_back(p);
  std::istringstream in(text);
  std::string line;
  size_t part = 0;
  int n = 0;
  while (part < parts.size() && std::getline(in, line)) {
    ++n;
    const auto b = line.find_first_not_of(" \t");
    if (b == std::string::npos || line[b] == '#') continue;
    const std::string& key = parts[part];
    if (line.compare(b, key.size(), key) == 0) {
      const auto c = line.find_first_not_of(" \t", b + key.size());
      if (c != std::string::npos && line[c] == ':') {
        if (++part == parts.size()) return n;
      }
    }
  }
  return 0;
}

}  // namespace visgrasp
