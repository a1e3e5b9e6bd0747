#pragma once
// Opening the project's YAML files (parameters, scenarios, profiles): one reader for the CLI and
// the window. Ordinary YAML is accepted (OpenCV's "%YAML:1.0" first line is optional), and a
// malformed file is reported as "file:line: what is wrong".
#include <opencv2/core.hpp>
#include <string>

namespace visgrasp {

// The file opened for reading; throws ConfigError "path: cannot open ..." or "path:line: ...".
// XML and JSON files (OpenCV calibration files) are read as they are.
cv::FileStorage openYamlFile(const std::string& path);

// The line (1-based) of a dotted key ("far.k_v": the "k_v:" line inside "far:") in a YAML
// file's text, 0 when not found: for messages about a value rather than the syntax.
int yamlKeyLine(const std::string& text, const std::string& dotted_key);

// The file's text ("" when unreadable).
std::string readTextFile(const std::string& path);

}  // namespace visgrasp
