/**
 * @brief Numeric precision of the learned model's forward pass, and the choice of it from the CPU's features.
 * ROS-free and LibTorch-free (the detection itself lives in torch_model.cpp), so the choice is gtested with
 * simulated CPUs.
 */
#ifndef SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_PRECISION_HPP_
#define SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_PRECISION_HPP_

#include <string>

namespace badgr_planner {

enum class Precision {
  kAuto,  ///< bf16 where the CPU computes it natively (AVX512-BF16 or AMX-BF16), else fp32
  kFp32,  ///< the model as exported
  kBf16,  ///< bf16 matmuls and convolutions (LibTorch CPU autocast), fp32 accumulation and outputs
};

/// "auto" | "fp32" | "bf16". Throws std::invalid_argument naming the choices otherwise; "int8" is refused
/// with the reason (measured slower than fp32 on the CPUs tried, bench/precision.py).
Precision precisionFromString(const std::string& name);
std::string toString(Precision p);

/// The CPU features the choice depends on.
struct CpuCapabilities {
  bool avx512_bf16 = false;  ///< AVX512-BF16 (Cooper Lake, Zen 4 and later)
  bool amx_bf16 = false;     ///< AMX-BF16 tiles (Sapphire Rapids and later)
  bool nativeBf16() const { return avx512_bf16 || amx_bf16; }
  /// e.g. "AMX-BF16, AVX512-BF16" or "no AVX512-BF16, no AMX-BF16".
  std::string describe() const;
};

struct PrecisionChoice {
  Precision precision = Precision::kFp32;  ///< kFp32 or kBf16, never kAuto
  bool native = true;  ///< false: bf16 forced on a CPU that emulates it (slower than fp32)
  std::string reason;                      ///< one line for the log
};

/// What runs for the requested precision on a CPU with caps: auto picks bf16 only with native support, and
/// says why fp32 otherwise; a forced bf16 runs (emulated by oneDNN where the CPU lacks it) with native false.
PrecisionChoice choosePrecision(Precision requested, const CpuCapabilities& caps);

}  // namespace badgr_planner

#endif  // SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_PRECISION_HPP_
