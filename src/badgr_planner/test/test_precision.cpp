// The precision the learned model runs at, chosen from the CPU's features (simulated CPUs).
#include "badgr_planner/precision.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace bp = badgr_planner;

TEST(Precision, ParsesTheOfferedNamesAndRefusesOthers) {
  EXPECT_EQ(bp::precisionFromString("auto"), bp::Precision::kAuto);
  EXPECT_EQ(bp::precisionFromString("fp32"), bp::Precision::kFp32);
  EXPECT_EQ(bp::precisionFromString("bf16"), bp::Precision::kBf16);
  EXPECT_THROW(bp::precisionFromString("fp16"), std::invalid_argument);
  EXPECT_THROW(bp::precisionFromString("BF16"), std::invalid_argument);
  try {
    bp::precisionFromString("int8");
    FAIL() << "int8 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("slower than fp32"), std::string::npos) << e.what();
  }
  for (const auto p : {bp::Precision::kAuto, bp::Precision::kFp32, bp::Precision::kBf16})
    EXPECT_EQ(bp::precisionFromString(bp::toString(p)), p);
}

TEST(Precision, AutoFallsBackToFp32WithoutNativeBf16AndSaysWhy) {
  const bp::CpuCapabilities plain;  // e.g. AVX-512 F/BW/VL only, or AVX2
  const auto c = bp::choosePrecision(bp::Precision::kAuto, plain);
  EXPECT_EQ(c.precision, bp::Precision::kFp32);
  EXPECT_TRUE(c.native);
  EXPECT_NE(c.reason.find("falling back"), std::string::npos) << c.reason;
  EXPECT_NE(c.reason.find("no AMX-BF16, no AVX512-BF16"), std::string::npos) << c.reason;
}

TEST(Precision, AutoPicksBf16OnEitherNativePath) {
  bp::CpuCapabilities amx;
  amx.amx_bf16 = true;
  bp::CpuCapabilities avx;
  avx.avx512_bf16 = true;
  for (const auto& caps : {amx, avx}) {
    const auto c = bp::choosePrecision(bp::Precision::kAuto, caps);
    EXPECT_EQ(c.precision, bp::Precision::kBf16) << caps.describe();
    EXPECT_TRUE(c.native);
    EXPECT_NE(c.reason.find("auto"), std::string::npos);
  }
}

TEST(Precision, ForcedChoicesAreKeptAndAnEmulatedBf16IsFlagged) {
  bp::CpuCapabilities amx;
  amx.amx_bf16 = true;
  EXPECT_EQ(bp::choosePrecision(bp::Precision::kFp32, amx).precision, bp::Precision::kFp32);
  const auto emulated = bp::choosePrecision(bp::Precision::kBf16, bp::CpuCapabilities());
  EXPECT_EQ(emulated.precision, bp::Precision::kBf16);
  EXPECT_FALSE(emulated.native);
  EXPECT_NE(emulated.reason.find("emulated"), std::string::npos) << emulated.reason;
  EXPECT_TRUE(bp::choosePrecision(bp::Precision::kBf16, amx).native);
}
