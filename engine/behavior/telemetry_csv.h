#pragma once
// telemetry.csv: one TickRecord per row, a header with units, every row flushed as written so a
// run cut short keeps each row it wrote; and the reader that replays or plots such a file.
#include <fstream>
#include <string>
#include <vector>

#include "behavior/tick_record.h"

namespace visgrasp {

// The header row: "time[s],frame,behavior,status,...".
const std::string& telemetryHeader();

class TelemetryWriter {
 public:
  // Opens (truncates) the file and writes the header; throws ConfigError when it cannot.
  explicit TelemetryWriter(const std::string& path);
  void write(const TickRecord& r);  // one row, flushed
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ofstream out_;
};

std::string telemetryRow(const TickRecord& r);

// Reads a telemetry file. A last row cut short (no newline, or fewer fields) is skipped and
// counted in `truncated`; any other malformed row throws ConfigError naming the file and line.
std::vector<TickRecord> readTelemetry(const std::string& path, int* truncated = nullptr);

}  // namespace visgrasp
