// Latency of full planning steps (sampling + model + reward + update) with the learned model.
// Usage: badgr_planner_bench --model model.pt [--iters 200] [--warmup 20] [--samples 4096] [--threads 2]
//        [--profiling 0] [--image img.u8 (uint8 [h, w, 3],
//        model.json's image size; default random pixels)] [--goal_x 20]
//        [--goal_y 5] [--gamma 50] [--horizon_reduction mean|sum] [--horizon H (default: model.json's)]
//        [--precision auto|fp32|bf16 (default auto)] [--bound_every 10] [--retain_heap 1]
//        [--aten_threads 1 (ATen's threads beside model.pt's operator)]
//        [--goal_angle_form linear|sigmoid] [--goal_sigmoid_center 0.4] [--goal_sigmoid_scale 100].
//        Prints one JSON object, with the effective sample size (sum w)^2 / sum w^2 of the updates (p50, min,
//        max), the fp32 matmul rate (1024^3 products through LibTorch on --threads threads, one after every
//        bound_every-th step, so the FLOP bound's rate is measured beside the steps under the same load: max
//        and p50), the kernel badgr::action_lstm runs on this CPU (avx2_fma or scalar; model.pt's
//        operator), ATen's threads and whether the model calls the operator (fused).
#include "badgr_planner/mppi_planner.hpp"
#include "badgr_planner/ops.hpp"
#include "badgr_planner/torch_model.hpp"
#include "badgr_planner/tool_args.hpp"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <random>
#include <vector>

namespace bp = badgr_planner;

int main(int argc, char** argv) {
  try {
    const bp::ToolArgs args(argc, argv);
    bp::TorchModelSettings ts;
    ts.model_path = args.str("model");
    ts.num_threads = static_cast<int>(args.num("threads", 2));
    ts.aten_threads = static_cast<int>(args.num("aten_threads", ts.aten_threads));
    ts.profiling_executor = args.num("profiling", 0) != 0;
    ts.optimize_for_inference = args.num("optimize", 1) != 0;
    ts.retain_heap = args.num("retain_heap", 1) != 0;
    ts.precision = bp::precisionFromString(args.str("precision", "auto"));
    bp::OptimizerSettings os;
    os.num_samples = static_cast<int>(args.num("samples", 4096));
    os.gamma = args.num("gamma", os.gamma);
    ts.warmup_samples = os.num_samples;
    const int iters = static_cast<int>(args.num("iters", 200));
    const int warmup = static_cast<int>(args.num("warmup", 20));
    const int bound_every = std::max(1, static_cast<int>(args.num("bound_every", 10)));
    // The model's contract (model.json): image size, dt, action limits; H: --horizon, else the model's.
    bp::ModelExpectation want = bp::ModelExpectation::of(bp::ModelMetadata::forModel(ts.model_path));
    want.horizon = static_cast<int>(args.num("horizon", want.horizon));
    bp::applyContract(want, &os);
    auto model = std::make_unique<bp::TorchModel>(ts, want);
    const bp::PrecisionChoice precision = model->precision();
    const bool fused = model->fused();
    bp::MppiPlanner planner(os, std::move(model), bp::RewardFunction::paper(1.0, 1.0));
    const std::string reduction = args.str("horizon_reduction", "mean");
    planner.reward().setHorizonReduction(bp::horizonReductionFromString(reduction));
    bp::GoalAngleShape goal_shape;
    goal_shape.form = bp::goalAngleFormFromString(args.str("goal_angle_form", "linear"));
    goal_shape.sigmoid_center = args.num("goal_sigmoid_center", goal_shape.sigmoid_center);
    goal_shape.sigmoid_scale = args.num("goal_sigmoid_scale", goal_shape.sigmoid_scale);
    planner.reward().goalAngle()->setShape(goal_shape);  // validated
    planner.optimizer().seed(3);
    std::vector<std::uint8_t> image(static_cast<size_t>(want.image_height) * want.image_width * 3);
    const std::string image_path = args.str("image", "-");
    if (image_path != "-") {
      image = bp::readBinary<std::uint8_t>(image_path, image.size());
    } else {
      std::mt19937 rng(5);
      for (auto& b : image) b = static_cast<std::uint8_t>(rng() & 0xff);
    }
    const Eigen::Vector2f goal(static_cast<float>(args.num("goal_x", 20.0)),
                               static_cast<float>(args.num("goal_y", 5.0)));
    bp::Observation obs;
    obs.image = image.data();
    obs.image_height = want.image_height;
    obs.image_width = want.image_width;
    std::vector<double> total, model_ms, rest, ess, gflops;
    for (int i = 0; i < warmup + iters; ++i) {
      const auto r = planner.step(obs, goal);
      if (i < warmup) continue;
      ess.push_back(r.ess);
      total.push_back(r.total_ms);
      model_ms.push_back(r.model_ms);
      rest.push_back(r.total_ms - r.model_ms);
      if ((i - warmup) % bound_every == 0)
        gflops.push_back(bp::TorchModel::matmulGflops(1024, 1, ts.num_threads));
    }
    std::printf(
        "{\"cpp_ms_p50\": %.3f, \"cpp_ms_p99\": %.3f, \"cpp_ms_mean\": %.3f, \"cpp_model_ms_p50\": %.3f, "
        "\"cpp_non_model_ms_p50\": %.3f, \"samples\": %d, \"horizon\": %d, \"iters\": %d, \"threads\": %d, "
        "\"profiling\": %d, \"optimize_for_inference\": %d, \"horizon_reduction\": \"%s\", \"gamma\": %.3f, "
        "\"ess_p50\": %.2f, \"ess_min\": %.2f, \"ess_max\": %.2f, \"precision\": \"%s\", \"native\": %s, "
        "\"precision_reason\": \"%s\", \"sgemm_gflops_max\": %.2f, \"sgemm_gflops_p50\": %.2f, "
        "\"sgemm_samples\": %zu, \"retain_heap\": %d, \"action_lstm_kernel\": \"%s\", \"aten_threads\": %d, "
        "\"fused\": %s, \"goal_angle_form\": \"%s\"}\n",
        bp::percentile(total, 0.5), bp::percentile(total, 0.99),
        std::accumulate(total.begin(), total.end(), 0.0) / total.size(), bp::percentile(model_ms, 0.5),
        bp::percentile(rest, 0.5), os.num_samples, os.horizon, iters, ts.num_threads,
        ts.profiling_executor ? 1 : 0,
        ts.optimize_for_inference ? 1 : 0, reduction.c_str(), os.gamma, bp::percentile(ess, 0.5),
        *std::min_element(ess.begin(), ess.end()), *std::max_element(ess.begin(), ess.end()),
        bp::toString(precision.precision).c_str(), precision.native ? "true" : "false",
        precision.reason.c_str(), *std::max_element(gflops.begin(), gflops.end()),
        bp::percentile(gflops, 0.5), gflops.size(), ts.retain_heap ? 1 : 0,
        bp::ops::actionLstmKernel().c_str(), fused ? ts.aten_threads : ts.num_threads,
        fused ? "true" : "false", bp::toString(goal_shape.form).c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "badgr_planner_bench: %s\n", e.what());
    return 1;
  }
}
