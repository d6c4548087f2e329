// model.json parsing and the planner's refusal of mismatching models.
#include "badgr_planner/model_metadata.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

namespace bp = badgr_planner;

namespace {
const char* kGood = R"({"format": "badgr-model", "version": 1, "image_height": 96, "image_width": 128,
 "image_channels": 3, "image_encoding": "rgb8", "horizon": 8, "dt": 0.25, "action_names": ["linear", "angular"],
 "action_low": [0.75, -1.0], "action_high": [1.25, 1.0], "outputs": ["collision_prob", "bumpy_prob", "position"],
 "dataset_manifest_sha256": null, "torch_version": "2.13.0", "created": "x", "config": {"lr": 1e-4}})";

std::string write(const std::string& name, const std::string& text) {
  // Unique per process: /tmp is shared with other test runs.
  const std::string path = ::testing::TempDir() + "badgr_planner_" + std::to_string(::getpid()) + "_" + name;
  std::ofstream(path) << text;
  return path;
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  s.replace(s.find(from), from.size(), to);
  return s;
}

std::string errorOf(const std::string& text, const bp::ModelExpectation& want = {}) {
  try {
    const std::string p = write("meta.json", text);
    bp::checkMetadata(bp::ModelMetadata::load(p), want, p);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ModelMetadata, ParsesTheContract) {
  const auto m = bp::ModelMetadata::load(write("good.json", kGood));
  EXPECT_EQ(m.image_height, 96);
  EXPECT_EQ(m.image_width, 128);
  EXPECT_EQ(m.horizon, 8);
  EXPECT_DOUBLE_EQ(m.dt_s, 0.25);
  EXPECT_DOUBLE_EQ(m.action_low[0], 0.75);
  EXPECT_DOUBLE_EQ(m.action_high[1], 1.0);
  EXPECT_EQ(m.dataset_manifest_sha256, "");
  EXPECT_EQ(errorOf(kGood), "");
}

TEST(ModelMetadata, RefusesMismatches) {
  EXPECT_NE(errorOf(replace(kGood, "\"horizon\": 8", "\"horizon\": 10")).find("horizon 10"),
            std::string::npos);
  EXPECT_NE(errorOf(replace(kGood, "\"dt\": 0.25", "\"dt\": 0.1")).find("dt"), std::string::npos);
  EXPECT_NE(errorOf(replace(kGood, "\"image_width\": 128", "\"image_width\": 160")).find("image"),
            std::string::npos);
  EXPECT_NE(errorOf(replace(kGood, "[0.75, -1.0]", "[0.5, -1.0]")).find("linear limits"), std::string::npos);
  EXPECT_NE(errorOf(replace(kGood, "badgr-model", "other")).find("format"), std::string::npos);
  EXPECT_NE(errorOf(replace(kGood, "\"version\": 1", "\"version\": 2")).find("version"), std::string::npos);
  EXPECT_NE(errorOf(replace(kGood, "\"rgb8\"", "\"bgr8\"")).find("rgb8"), std::string::npos);
  EXPECT_NE(errorOf(replace(kGood, "\"horizon\": 8,", "")).find("'horizon'"), std::string::npos);
  EXPECT_NE(errorOf("{not json").find("not valid JSON"), std::string::npos);
  bp::ModelExpectation want;
  want.horizon = 10;
  EXPECT_NE(errorOf(kGood, want).find("planner 10"), std::string::npos);
}

TEST(ModelMetadata, MissingFile) {
  EXPECT_THROW(bp::ModelMetadata::load(::testing::TempDir() + "no/such/model.json"), std::runtime_error);
}
