// The results reader (harness/ResultsFile.h): what it accepts is safe to read back, and what it
// refuses is named by file and field.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "harness/ResultsFile.h"
#include "tests/TestData.h"

using namespace velobench;
using namespace velobench::test;
using nlohmann::json;

namespace {
json committedMatrix() {
  std::ifstream in(std::string(VELOBENCH_SOURCE_DIR) + "/tests/analysis/data/small-matrix.json");
  std::stringstream text;
  text << in.rdbuf();
  return json::parse(text.str());
}
std::string refusal(const json& j) {
  return errorOf([&] { parseResults(j.dump(), "r.json"); });
}
}  // namespace

TEST(ResultsFile, AcceptsWhatTheHarnessWrites) {
  const json m = committedMatrix();
  EXPECT_EQ(refusal(m), "");
  EXPECT_EQ(parseResults(m.dump(), "r.json")["cells"].size(), m["cells"].size());
}

TEST(ResultsFile, RefusesWrongTypesNamingTheField) {
  const json good = committedMatrix();
  ASSERT_FALSE(good["cells"][1]["repetitions"].empty());
  const auto refusedAt = [&](const std::function<void(json&)>& damage, const std::string& field) {
    json j = good;
    damage(j);
    const std::string msg = refusal(j);
    EXPECT_NE(msg.find("r.json: " + field), std::string::npos) << field << ": " << msg;
  };
  refusedAt([](json& j) { j["cells"][1]["repetitions"][0]["round"] = "zero"; }, "cells[1].repetitions[0].round");
  refusedAt([](json& j) { j["cells"][1]["repetitions"][0]["events_per_s"] = -3.0; }, "cells[1].repetitions[0].events_per_s");
  refusedAt([](json& j) { j["cells"][1]["repetitions"][0]["frequency"]["before"]["median_ghz"]["scalar"] = "fast"; },
            "cells[1].repetitions[0].frequency.before.median_ghz.scalar");
  refusedAt([](json& j) { j["cells"][0]["config"]["threads"] = 0; }, "cells[0].config.threads");
  refusedAt([](json& j) { j["cells"][0]["tracks"] = -1; }, "cells[0].tracks");
  refusedAt([](json& j) { j["cells"][0].erase("id"); }, "cells[0].id: missing");
  refusedAt([](json& j) { j["cells"] = 3; }, "cells: expected an array");
  refusedAt([](json& j) { j.erase("matrix"); }, "matrix: missing");
  refusedAt([](json& j) { j["matrix"]["seed"] = -5; }, "matrix.seed");
  refusedAt([](json& j) { j.erase("kind"); }, "kind: missing");
  json j = good;
  j["schema_version"] = 2;
  EXPECT_NE(refusal(j).find("results schema version 2"), std::string::npos);
  j.erase("schema_version");
  EXPECT_NE(refusal(j).find("results schema version missing"), std::string::npos);
  EXPECT_NE(errorOf([] { parseResults("[1, 2]", "a.json"); }).find("a.json: not a JSON object"), std::string::npos);
}
