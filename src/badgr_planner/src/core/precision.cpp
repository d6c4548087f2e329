#include "badgr_planner/precision.hpp"

#include <stdexcept>

namespace badgr_planner {

Precision precisionFromString(const std::string& name) {
  if (name == "auto") return Precision::kAuto;
  if (name == "fp32") return Precision::kFp32;
  if (name == "bf16") return Precision::kBf16;
  if (name == "int8")
    throw std::invalid_argument(
        "precision 'int8' is not offered: dynamic int8 quantisation of the model measured 1.9x slower than "
        "fp32 (bench/precision.py); use auto, fp32 or bf16");
  throw std::invalid_argument("precision must be auto, fp32 or bf16, not '" + name + "'");
}

std::string toString(Precision p) {
  switch (p) {
    case Precision::kAuto:
      return "auto";
    case Precision::kFp32:
      return "fp32";
    case Precision::kBf16:
      return "bf16";
  }
  return "?";
}

std::string CpuCapabilities::describe() const {
  std::string s = amx_bf16 ? "AMX-BF16" : "no AMX-BF16";
  s += avx512_bf16 ? ", AVX512-BF16" : ", no AVX512-BF16";
  return s;
}

PrecisionChoice choosePrecision(Precision requested, const CpuCapabilities& caps) {
  PrecisionChoice c;
  switch (requested) {
    case Precision::kFp32:
      c.precision = Precision::kFp32;
      c.reason = "fp32 (requested)";
      break;
    case Precision::kBf16:
      c.precision = Precision::kBf16;
      c.native = caps.nativeBf16();
      c.reason = c.native ? "bf16 (requested; CPU: " + caps.describe() + ")"
                          : "bf16 (requested) on a CPU without native bf16 (" + caps.describe() +
                                "): emulated, slower than fp32";
      break;
    case Precision::kAuto:
      if (caps.nativeBf16()) {
        c.precision = Precision::kBf16;
        c.reason = "bf16 (auto: CPU has " + caps.describe() + ")";
      } else {
        c.precision = Precision::kFp32;
        c.reason = "fp32 (auto: falling back, the CPU has " + caps.describe() + ")";
      }
      break;
  }
  return c;
}

}  // namespace badgr_planner
