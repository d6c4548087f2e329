// model.json parsing and the planner's refusal of mismatching models.
#include "badgr_planner/model_metadata.hpp"

#include <gtest/gtest.h>

#include <stdlib.h>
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

/// What kGood was trained for, spelled out (ModelExpectation has no defaults of its own).
bp::ModelExpectation goodWant() {
  bp::ModelExpectation want;
  want.image_height = 96;
  want.image_width = 128;
  want.horizon = 8;
  want.dt_s = 0.25;
  want.action_low = {0.75, -1.0};
  want.action_high = {1.25, 1.0};
  return want;
}

std::string errorOf(const std::string& text, const bp::ModelExpectation& want = goodWant()) {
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
  bp::ModelExpectation want = goodWant();
  want.horizon = 10;
  EXPECT_NE(errorOf(kGood, want).find("planner 10"), std::string::npos);
}

TEST(ModelMetadata, MissingFile) {
  EXPECT_THROW(bp::ModelMetadata::load(::testing::TempDir() + "no/such/model.json"), std::runtime_error);
}

TEST(ModelMetadata, BesideTheModelFile) {
  // model.json is the file beside model.pt, whatever the .pt is called; a bare name is in ".".
  EXPECT_EQ(bp::ModelMetadata::pathFor("models/run3/best.pt"), "models/run3/model.json");
  EXPECT_EQ(bp::ModelMetadata::pathFor("model.pt"), "./model.json");
  std::string dir = ::testing::TempDir() + "badgr_planner_XXXXXX";  // its own: /tmp is shared
  ASSERT_NE(::mkdtemp(&dir[0]), nullptr);
  const std::string pt = dir + "/best.pt", json = dir + "/model.json";
  std::ofstream(pt) << "not TorchScript";
  std::ofstream(json) << kGood;
  EXPECT_EQ(bp::ModelMetadata::pathFor(pt), json);
  EXPECT_EQ(bp::ModelMetadata::forModel(pt).horizon, 8);
  std::remove(json.c_str());
  std::remove(pt.c_str());
  ::rmdir(dir.c_str());
}

TEST(ModelMetadata, ForModelNamesWhatIsMissing) {
  auto errorFor = [](const std::string& pt) {
    try {
      bp::ModelMetadata::forModel(pt);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(errorFor("").find("no model path given"), std::string::npos);
  EXPECT_NE(errorFor(::testing::TempDir() + "no/such/model.pt").find("does not exist"), std::string::npos);
}

TEST(ModelExpectation, OfAModelIsItsContract) {
  const auto want = bp::ModelExpectation::of(bp::ModelMetadata::load(write("of.json", kGood)));
  EXPECT_EQ(want.image_height, 96);
  EXPECT_EQ(want.image_width, 128);
  EXPECT_EQ(want.horizon, 8);
  EXPECT_DOUBLE_EQ(want.dt_s, 0.25);
  EXPECT_DOUBLE_EQ(want.action_low[1], -1.0);
  EXPECT_DOUBLE_EQ(want.action_high[0], 1.25);
}

TEST(ModelMetadata, CameraDefaultsToPinholeAndIsParsed) {
  const auto plain = bp::ModelMetadata::load(write("cam0.json", kGood));
  EXPECT_EQ(plain.camera_model, "pinhole");  // no "camera": every model made before it was recorded
  EXPECT_EQ(plain.camera_fov_deg, 0.0);
  const auto fish = bp::ModelMetadata::load(
      write("cam1.json", replace(kGood, "\"dt\": 0.25,", "\"dt\": 0.25, \"camera\": {\"model\": \"fisheye\", "
                                                         "\"fov_deg\": 170},")));
  EXPECT_EQ(fish.camera_model, "fisheye");
  EXPECT_DOUBLE_EQ(fish.camera_fov_deg, 170.0);
  const auto null = bp::ModelMetadata::load(
      write("cam2.json", replace(kGood, "\"dt\": 0.25,", "\"dt\": 0.25, \"camera\": null,")));
  EXPECT_EQ(null.camera_model, "pinhole");
  const std::string bad =
      replace(kGood, "\"dt\": 0.25,", "\"dt\": 0.25, \"camera\": {\"model\": \"spherical\"},");
  const std::string why = errorOf(bad);
  EXPECT_NE(why.find("camera model is 'spherical', expected 'pinhole' or 'fisheye'"), std::string::npos)
      << why;
}

TEST(ModelMetadata, TheShippedDefaultModelIsPinhole) {
  // models/default/model.json has no camera: it was trained on the pinhole sim
  std::string here = __FILE__;
  here = here.substr(0, here.find_last_of('/'));
  const auto m = bp::ModelMetadata::load(here + "/../models/default/model.json");
  EXPECT_EQ(m.camera_model, "pinhole");
}

TEST(CameraMismatch, NamesBothCamerasOrPasses) {
  EXPECT_EQ(bp::cameraOfDistortionModel("equidistant"), "fisheye");
  EXPECT_EQ(bp::cameraOfDistortionModel("plumb_bob"), "pinhole");
  EXPECT_EQ(bp::cameraOfDistortionModel("rational_polynomial"), "pinhole");
  EXPECT_EQ(bp::cameraOfDistortionModel(""), "");
  bp::ModelMetadata fish;
  fish.camera_model = "fisheye";
  fish.camera_fov_deg = 170.0;
  bp::ModelMetadata pin;  // pinhole: the default
  EXPECT_EQ(bp::cameraMismatch(fish, "m/model.json", "equidistant"), "");
  EXPECT_EQ(bp::cameraMismatch(pin, "m/model.json", "plumb_bob"), "");
  EXPECT_EQ(bp::cameraMismatch(fish, "m/model.json", ""), "");  // says nothing about the lens: not refused
  const std::string a = bp::cameraMismatch(fish, "m/model.json", "plumb_bob");
  EXPECT_NE(a.find("trained on a fisheye camera (170 deg) (m/model.json)"), std::string::npos) << a;
  EXPECT_NE(a.find("distortion_model 'plumb_bob' (pinhole)"), std::string::npos) << a;
  const std::string b = bp::cameraMismatch(pin, "m/model.json", "equidistant");
  EXPECT_NE(b.find("trained on a pinhole camera (m/model.json)"), std::string::npos) << b;
  EXPECT_NE(b.find("'equidistant' (fisheye)"), std::string::npos) << b;
}
