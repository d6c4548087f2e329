#include "badgr_planner/torch_model.hpp"

#include "badgr_planner/ops.hpp"

#include <ATen/Parallel.h>
#include <ATen/autocast_mode.h>
#include <ATen/core/dispatch/Dispatcher.h>
#include <ATen/cpu/Utils.h>
#include <torch/script.h>
#include <torch/version.h>

#include <malloc.h>

#include <chrono>
#include <cstring>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

namespace badgr_planner {

struct TorchModel::Impl {
  torch::jit::Module module;
};

std::string TorchModel::torchVersion() {
  return TORCH_VERSION;
}

double TorchModel::matmulGflops(int n, int reps, int threads) {
  c10::InferenceMode guard;
  const int was = at::get_num_threads();
  if (threads > 0) at::set_num_threads(threads);
  struct Restore {
    int threads;
    ~Restore() { at::set_num_threads(threads); }
  } restore{was};
  const at::Tensor a = torch::randn({n, n}), b = torch::randn({n, n});
  at::Tensor c = torch::mm(a, b);  // warm: the output buffer and the BLAS threads
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < std::max(1, reps); ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    at::mm_out(c, a, b);
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return 2.0 * n * n * static_cast<double>(n) / best / 1e9;
}

namespace {
/// One inter-op thread: the planner runs one forward at a time, and TorchScript's inter-op pool only
/// competes with the intra-op threads. Settable once per process, before any inter-op work.
void singleInteropThread() {
  static const bool once = [] {
    try {
      at::set_num_interop_threads(1);
    } catch (const c10::Error&) {
      // the pool was started (or sized) by someone else in this process: keep theirs
    }
    return true;
  }();
  (void)once;
}

/// model.pt's PlanningModule calls badgr::action_lstm, registered by libbadgr_planner_ops when it loads
/// (this library links it: naming the operator through it keeps the link).
void requireOps() {
  const std::string name = ops::actionLstmName();
  if (!c10::Dispatcher::singleton().findSchema({name, ""}))
    throw std::runtime_error("the TorchScript operator " + name +
                             " is not registered: libbadgr_planner_ops (badgr_planner) was not loaded");
}

/// glibc: allocations up to 32 MB (its largest mmap threshold) from the heap, and the heap never
/// trimmed, so the forward's buffers reuse pages already faulted in (see retain_heap).
void retainHeap() {
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
}
}  // namespace

CpuCapabilities TorchModel::detectCpu() {
  CpuCapabilities caps;
  const auto features = at::cpu::get_cpu_capabilities();
  const auto flag = [&](const char* key) {
    const auto it = features.find(key);
    return it != features.end() && it->second.isBool() && it->second.toBool();
  };
  caps.avx512_bf16 = flag("avx512_bf16");
  caps.amx_bf16 = flag("amx_bf16");
  if (caps.amx_bf16 && !at::cpu::init_amx()) caps.amx_bf16 = false;  // the kernel refused the AMX state
  return caps;
}

namespace {
/// LibTorch's CPU autocast to bf16 for one forward (thread-local state, restored on exit).
class Bf16Autocast {
 public:
  Bf16Autocast()
      : was_enabled_(at::autocast::is_autocast_enabled(at::kCPU)),
        was_dtype_(at::autocast::get_autocast_dtype(at::kCPU)) {
    at::autocast::set_autocast_enabled(at::kCPU, true);
    at::autocast::set_autocast_dtype(at::kCPU, at::kBFloat16);
    at::autocast::increment_nesting();
  }
  ~Bf16Autocast() {
    if (at::autocast::decrement_nesting() == 0) at::autocast::clear_cache();
    at::autocast::set_autocast_enabled(at::kCPU, was_enabled_);
    at::autocast::set_autocast_dtype(at::kCPU, was_dtype_);
  }
  Bf16Autocast(const Bf16Autocast&) = delete;
  Bf16Autocast& operator=(const Bf16Autocast&) = delete;

 private:
  bool was_enabled_;
  at::ScalarType was_dtype_;
};
}  // namespace

TorchModel::TorchModel(const TorchModelSettings& settings, const ModelExpectation& want)
    : impl_(std::make_unique<Impl>()), want_(want) {
  meta_ = ModelMetadata::forModel(settings.model_path);
  checkMetadata(meta_, want_, ModelMetadata::pathFor(settings.model_path));
  if (settings.num_threads < 1) throw std::runtime_error("num_threads must be >= 1");
  if (settings.aten_threads < 1) throw std::runtime_error("aten_threads must be >= 1");
  at::set_num_threads(settings.num_threads);
  singleInteropThread();
  if (settings.retain_heap) retainHeap();
  const CpuCapabilities caps = settings.capabilities ? *settings.capabilities : detectCpu();
  precision_ = choosePrecision(settings.precision, caps);
  torch::jit::getProfilingMode() = settings.profiling_executor;
  requireOps();
  try {
    impl_->module = torch::jit::load(settings.model_path, torch::kCPU);
  } catch (const c10::Error& e) {
    std::string what = e.what_without_backtrace();
    if (what.find("badgr::") != std::string::npos)
      what += " (a badgr:: operator this build's libbadgr_planner_ops does not register: a model.pt exported "
              "by another version of badgr_learning's PlanningModule?)";
    throw std::runtime_error("cannot load TorchScript model " + settings.model_path + ": " + what);
  }
  impl_->module.eval();
  if (settings.optimize_for_inference) {
    try {
      impl_->module = torch::jit::optimize_for_inference(impl_->module);
    } catch (const c10::Error& e) {
      throw std::runtime_error("optimize_for_inference failed on " + settings.model_path + ": " +
                               e.what_without_backtrace());
    }
  }
  // The operator on num_threads, the rest of the forward on aten_threads (see TorchModelSettings).
  fused_ = impl_->module.get_method("forward").graph()->toString().find(ops::actionLstmName()) !=
           std::string::npos;
  if (fused_) {
    ops::setActionLstmThreads(settings.num_threads);
    at::set_num_threads(settings.aten_threads);
  }
  // Warm up at the planner's N: the first passes of a TorchScript graph compile and allocate.
  std::vector<std::uint8_t> image(static_cast<size_t>(want_.image_height) * want_.image_width * 3, 127);
  Observation obs;
  obs.image = image.data();
  obs.image_height = want_.image_height;
  obs.image_width = want_.image_width;
  ActionBatch actions(std::max(1, settings.warmup_samples), kActionDim * want_.horizon);
  for (int h = 0; h < want_.horizon; ++h) {
    actions.col(kActionDim * h + kLinear)
        .setConstant(static_cast<float>(0.5 * (want_.action_low[0] + want_.action_high[0])));
    actions.col(kActionDim * h + kAngular).setConstant(0.0f);
  }
  Predictions pred;
  try {
    for (int i = 0; i < std::max(1, settings.warmup_iterations); ++i) predict(obs, actions, pred);
  } catch (const std::runtime_error& e) {
    // oneDNN's bf16 LSTM needs AVX512 (or AVX-NE-CONVERT): on an AVX2-only CPU a forced bf16 fails in the
    // first forward; say so at load, in the planner's words, not oneDNN's "primitive descriptor".
    if (precision_.precision != Precision::kBf16) throw;
    std::string cause = e.what();  // the TorchScript traceback's last line is oneDNN's own
    while (!cause.empty() && (cause.back() == '\n' || cause.back() == ' ')) cause.pop_back();
    const auto last_newline = cause.find_last_of('\n');
    if (last_newline != std::string::npos) cause.erase(0, last_newline + 1);
    throw std::runtime_error("precision bf16: this CPU (" + caps.describe() +
                             ") cannot run the model in bf16, not even emulated (oneDNN's bf16 LSTM needs "
                             "AVX512 or AVX-NE-CONVERT): " + cause + "; use precision auto or fp32");
  }
}

TorchModel::~TorchModel() = default;

namespace {
void copyOut(const at::Tensor& t, const std::vector<int64_t>& shape, const char* what, RowMatrixXf& dst) {
  if (t.sizes().vec() != shape)
    throw std::runtime_error(std::string("model output '") + what + "' has shape " + c10::str(t.sizes()) +
                             ", expected " + c10::str(c10::IntArrayRef(shape)));
  const at::Tensor c = t.to(torch::kFloat32).contiguous();
  std::memcpy(dst.data(), c.data_ptr<float>(), sizeof(float) * static_cast<size_t>(c.numel()));
}
}  // namespace

void TorchModel::predict(const Observation& obs, const ActionBatch& actions, Predictions& out) {
  const int N = static_cast<int>(actions.rows()), H = want_.horizon;
  if (actions.cols() != kActionDim * H) throw std::runtime_error("actions must be N x 2H");
  if (obs.image == nullptr || obs.image_height != want_.image_height || obs.image_width != want_.image_width)
    throw std::runtime_error("the learned model needs an rgb8 image of " +
                             std::to_string(want_.image_height) + "x" + std::to_string(want_.image_width));
  out.resize(N, H);
  try {
    c10::InferenceMode guard;
    std::optional<Bf16Autocast> autocast;
    if (precision_.precision == Precision::kBf16) autocast.emplace();
    // from_blob: no copies of the inputs; the model converts and normalises inside.
    at::Tensor image = torch::from_blob(const_cast<std::uint8_t*>(obs.image),
                                        {1, want_.image_height, want_.image_width, 3}, torch::kUInt8);
    at::Tensor act =
        torch::from_blob(const_cast<float*>(actions.data()), {N, H, kActionDim}, torch::kFloat32);
    const auto result = impl_->module.forward({image, act});
    if (!result.isTuple()) throw std::runtime_error("model forward did not return a tuple");
    const auto& elems = result.toTupleRef().elements();
    if (elems.size() != 3) throw std::runtime_error("model forward must return 3 outputs");
    copyOut(elems[0].toTensor(), {N, H}, "collision_prob", out.collision);
    copyOut(elems[1].toTensor(), {N, H}, "bumpy_prob", out.bumpy);
    copyOut(elems[2].toTensor(), {N, H, 2}, "position", out.position);
  } catch (const c10::Error& e) {
    throw std::runtime_error(std::string("model forward failed: ") + e.what_without_backtrace());
  }
  if (!out.collision.allFinite() || !out.bumpy.allFinite() || !out.position.allFinite())
    throw std::runtime_error("model produced non-finite outputs");
}

}  // namespace badgr_planner
