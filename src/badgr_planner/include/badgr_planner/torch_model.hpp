/**
 * @brief The learned BADGR model (model.pt, TorchScript) behind the EventModel interface.
 * The LibTorch headers stay inside torch_model.cpp (they cost ~20 s and ~1 GB per translation unit).
 */
#ifndef SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_TORCH_MODEL_HPP_
#define SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_TORCH_MODEL_HPP_

#include "badgr_planner/event_model.hpp"
#include "badgr_planner/model_metadata.hpp"
#include "badgr_planner/precision.hpp"

#include <memory>
#include <optional>
#include <string>

namespace badgr_planner {

struct TorchModelSettings {
  std::string model_path;           ///< model.pt; model.json must sit beside it
  int num_threads = 2;              ///< intra-op threads [-]; no inter-op pool (1)
  /// ATen's intra-op threads when model.pt calls badgr::action_lstm [-]: the operator, nearly all of the
  /// work, runs on num_threads; the rest of the forward (the CNN on one image, a few small ops) on these.
  /// 1: none of those ~15 small parallel ops waits for a second thread to wake, which on a CPU shared with
  /// other work cost up to a scheduler time slice each (measured: 170 against 40 ms a forward). A model
  /// without the operator runs wholly on num_threads.
  int aten_threads = 1;
  bool profiling_executor = false;  ///< TorchScript profiling executor (false measured faster here)
  /// Run torch::jit::optimize_for_inference (freeze + MKLDNN conversion) after loading. A module that
  /// went through optimize_for_inference in Python cannot be saved and loaded again (its MKLDNN
  /// constants are not serialised), so the shipped model.pt is frozen only and optimised here.
  bool optimize_for_inference = true;
  int warmup_iterations = 3;  ///< forward passes at load time [-]
  int warmup_samples = 4096;  ///< N of the warm-up passes [-]
  /// Keep freed memory in the heap (glibc mallopt: no mmap below 32 MB, no trimming): each forward
  /// allocates the same ~30 MB of buffers, and memory given back to the kernel returns as page faults.
  /// glibc's adaptive threshold keeps most of it already; this keeps all of it from the first step
  /// (measured: 0-47 page faults per step against 0-229 without). Process-wide; the memory stays.
  bool retain_heap = true;
  /// Forward precision: auto = bf16 where the CPU has it natively, else fp32 (choosePrecision). The model
  /// file is unchanged: bf16 runs the fp32 TorchScript graph under LibTorch's CPU autocast.
  Precision precision = Precision::kAuto;
  /// The CPU features to decide on; unset: detected (cpuinfo, through ATen). Set by tests to simulate a CPU.
  std::optional<CpuCapabilities> capabilities;
};

class TorchModel : public EventModel {
 public:
  /**
   * @brief Loads model.pt and model.json, checks the metadata against want, warms up.
   * Throws std::runtime_error with a clear message on a missing file, bad metadata or a failed forward.
   */
  TorchModel(const TorchModelSettings& settings, const ModelExpectation& want);
  ~TorchModel() override;
  std::string name() const override { return "badgr"; }
  bool needsImage() const override { return true; }
  bool needsScan() const override { return false; }
  void predict(const Observation& obs, const ActionBatch& actions, Predictions& out) override;
  const ModelMetadata& metadata() const { return meta_; }
  /// The precision the forward runs at, and why (for the log).
  const PrecisionChoice& precision() const { return precision_; }
  /// This CPU's features, as LibTorch's cpuinfo reports them.
  static CpuCapabilities detectCpu();
  /// The best fp32 matrix-product rate of `reps` n x n x n products through LibTorch, now, on this
  /// machine on `threads` intra-op threads (0: the current setting, restored after) [GFLOP/s]: the FLOP
  /// bound's rate, timed beside the step.
  static double matmulGflops(int n = 1024, int reps = 3, int threads = 0);
  /// Whether the loaded model.pt calls badgr::action_lstm (then ATen runs on aten_threads).
  bool fused() const { return fused_; }
  /// The LibTorch version this binary was built with.
  static std::string torchVersion();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  ModelMetadata meta_;
  ModelExpectation want_;
  PrecisionChoice precision_;
  bool fused_ = false;
};

}  // namespace badgr_planner

#endif  // SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_TORCH_MODEL_HPP_
