// One planning step from files, for checking the Python reference against the C++ core.
// Usage: badgr_planner_replay --model model.pt --image img.u8 --eps eps.f32 --mean mean.f32 --out out.f32
//   [--samples N] [--horizon H (default: the model's)]
//   [--sigma s] [--beta b] [--gamma g] [--alpha_pos a] [--alpha_bumpy a]
//   [--goal_x m] [--goal_y m] [--plan_linear 0|1] [--filter_init zero|previous]
//   [--horizon_reduction mean|sum] [--constant_samples K]
//   [--goal_angle_form linear|sigmoid] [--goal_sigmoid_center c] [--goal_sigmoid_scale s]
//   [--precision fp32|auto|bf16 (default fp32: the Python reference's arithmetic; auto picks bf16 on a CPU
//   with AVX512-BF16 or AMX-BF16, whose rewards differ from fp32's by about 0.1 %)]
//   [--elapsed s (time since the last step: the warm-start shift is elapsed / dt steps; default the
//   model's dt)]
// Inputs are raw little-endian arrays: image uint8 [h, w, 3] (model.json's image size),
// eps float32 [N, H, 2] (standard normal),
// mean float32 [H, 2] (the running estimate before the step). Output float32: the updated mean [H, 2],
// then the rewards [N], then the sampled actions [N, H, 2].
#include "badgr_planner/mppi_planner.hpp"
#include "badgr_planner/torch_model.hpp"
#include "badgr_planner/tool_args.hpp"

#include <cstdio>
#include <fstream>

namespace bp = badgr_planner;

int main(int argc, char** argv) {
  try {
    const bp::ToolArgs args(argc, argv);
    bp::OptimizerSettings os;
    os.num_samples = static_cast<int>(args.num("samples", 4096));
    os.sigma = args.num("sigma", os.sigma);
    os.beta = args.num("beta", os.beta);
    os.gamma = args.num("gamma", os.gamma);
    os.planned[bp::kLinear] = args.num("plan_linear", 0) != 0;
    os.filter_init = bp::filterInitFromString(args.str("filter_init", "zero"));
    os.constant_samples = static_cast<int>(args.num("constant_samples", 0));
    bp::TorchModelSettings ts;
    ts.model_path = args.str("model");
    // The model's contract (model.json): image size, dt, action limits; H: --horizon, else the model's.
    bp::ModelExpectation want = bp::ModelExpectation::of(bp::ModelMetadata::forModel(ts.model_path));
    want.horizon = static_cast<int>(args.num("horizon", want.horizon));
    bp::applyContract(want, &os);
    const int N = os.num_samples, H = os.horizon;
    ts.warmup_iterations = 1;
    ts.warmup_samples = 8;
    ts.num_threads = static_cast<int>(args.num("threads", 2));
    ts.precision = bp::precisionFromString(args.str("precision", "fp32"));
    auto model = std::make_unique<bp::TorchModel>(ts, want);
    bp::RewardSettings rs;  // the planner's defaults, validated as the node validates them
    rs.alpha_pos = args.num("alpha_pos", rs.alpha_pos);
    rs.alpha_bumpy = args.num("alpha_bumpy", rs.alpha_bumpy);
    rs.action_magnitude_weight = args.num("action_magnitude_weight", rs.action_magnitude_weight);
    rs.action_smoothness_weight = args.num("action_smoothness_weight", rs.action_smoothness_weight);
    rs.horizon_reduction = bp::horizonReductionFromString(args.str("horizon_reduction", "mean"));
    rs.goal_angle.form = bp::goalAngleFormFromString(args.str("goal_angle_form", "linear"));
    rs.goal_angle.sigmoid_center = args.num("goal_sigmoid_center", rs.goal_angle.sigmoid_center);
    rs.goal_angle.sigmoid_scale = args.num("goal_sigmoid_scale", rs.goal_angle.sigmoid_scale);
    // The yaw-rate terms' units as paper()'s defaults (the reference's limits -1..1 rad/s).
    bp::MppiPlanner planner(os, std::move(model), bp::RewardFunction::fromSettings(rs, 1.0, 2.0));
    const auto image = bp::readBinary<std::uint8_t>(
        args.str("image"), static_cast<size_t>(want.image_height) * want.image_width * 3);
    const auto eps_v = bp::readBinary<float>(args.str("eps"), static_cast<size_t>(N) * H * 2);
    const auto mean_v = bp::readBinary<float>(args.str("mean"), static_cast<size_t>(H) * 2);
    const bp::RowMatrixXf eps = Eigen::Map<const bp::RowMatrixXf>(eps_v.data(), N, 2 * H);
    planner.optimizer().setMean(Eigen::Map<const bp::ActionSequence>(mean_v.data(), H, 2));
    planner.optimizer().setElapsed(args.num("elapsed", os.dt_s));
    bp::Observation obs;
    obs.image = image.data();
    obs.image_height = want.image_height;
    obs.image_width = want.image_width;
    planner.stepWithNoise(obs, Eigen::Vector2f(args.num("goal_x", 10.0), args.num("goal_y", 0.0)), eps);
    std::ofstream out(args.str("out"), std::ios::binary);
    const auto& m = planner.optimizer().mean();
    out.write(reinterpret_cast<const char*>(m.data()), sizeof(float) * m.size());
    out.write(reinterpret_cast<const char*>(planner.rewards().data()),
              sizeof(float) * planner.rewards().size());
    out.write(reinterpret_cast<const char*>(planner.actions().data()),
              sizeof(float) * planner.actions().size());
    if (!out) throw std::runtime_error("cannot write the output file");
    std::printf("first action %.6f %.6f\n", m(0, 0), m(0, 1));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "badgr_planner_replay: %s\n", e.what());
    return 1;
  }
}
