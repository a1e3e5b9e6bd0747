#pragma once
// The example frames of docs/protocol.md: each ```hex block's raw and wire bytes and the
// "decodes as:" line below it, with the block's line number. Read by the host's and the
// firmware core's tests alike.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "visgrasp_paths.h"

namespace visgrasp::test {

using Bytes = std::vector<std::uint8_t>;

struct DocExample {
  Bytes raw, wire;
  std::string decodes_as;
  int line;
};

inline std::string readProtocolDoc() {
  const std::string path = std::string(VISGRASP_RESOURCE_DIR) + "/../docs/protocol.md";
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot open " << path;
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline Bytes parseHex(const std::string& text) {
  Bytes out;
  std::istringstream in(text);
  std::string tok;
  while (in >> tok) {
    EXPECT_EQ(tok.size(), 2u) << "bad hex byte '" << tok << "'";
    out.push_back(std::uint8_t(std::stoul(tok, nullptr, 16)));
  }
  return out;
}

inline std::vector<DocExample> docExamples(const std::string& doc) {
  std::vector<DocExample> out;
  std::istringstream in(doc);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line != "```hex") continue;
    DocExample e;
    e.line = n;
    while (std::getline(in, line) && line != "```") {
      ++n;
      if (line.rfind("raw:", 0) == 0) e.raw = parseHex(line.substr(4));
      if (line.rfind("wire:", 0) == 0) e.wire = parseHex(line.substr(5));
    }
    ++n;
    while (std::getline(in, line) && line.empty()) ++n;
    ++n;
    const std::string prefix = "decodes as: `";
    if (line.rfind(prefix, 0) == 0 && line.back() == '`') {
      e.decodes_as = line.substr(prefix.size(), line.size() - prefix.size() - 1);
    }
    out.push_back(e);
  }
  return out;
}

}  // namespace visgrasp::test
