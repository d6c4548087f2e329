// The decisions of a reduced-precision planner against fp32's on recorded planner inputs, and the step
// latency of both in one process.
// Usage: badgr_planner_agreement --model model.pt --inputs DIR --steps T [--precision bf16|auto]
//        [--samples 4096] [--threads 2] [--seed 3] [--gamma 50] [--alpha_pos 1] [--alpha_bumpy 1]
//        [--tolerance 0.02]
// DIR holds raw little-endian arrays written by `rosrun badgr_planner planner_inputs` from an episode bag:
// images.u8 [T, h, w, 3] (model.json's image size),
// means.f32 [T, H, 2] (the running estimate before each step: the previous plan),
// goals.f32 [T, 2] (the goal in base_link [m]), elapsed.f32 [T] (time since the previous step [s]); H is
// model.json's. Both planners get the same mean and the same noise at every step, so they differ only by the
// model's precision. Prints one JSON object: agreement (fraction of steps whose executed angular command is
// within the tolerance of fp32's), the collision probabilities of all N x H samples against fp32's, and the
// full-step latency of each precision.
#include "badgr_planner/mppi_planner.hpp"
#include "badgr_planner/tool_args.hpp"
#include "badgr_planner/torch_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

namespace bp = badgr_planner;

namespace {
std::unique_ptr<bp::MppiPlanner> makePlanner(const bp::ToolArgs& args, bp::Precision precision,
                                             const bp::OptimizerSettings& os,
                                             const bp::ModelExpectation& want) {
  bp::TorchModelSettings ts;
  ts.model_path = args.str("model");
  ts.num_threads = static_cast<int>(args.num("threads", 2));
  ts.warmup_samples = os.num_samples;
  ts.precision = precision;
  auto model = std::make_unique<bp::TorchModel>(ts, want);
  auto planner = std::make_unique<bp::MppiPlanner>(
      os, std::move(model),
      bp::RewardFunction::paper(args.num("alpha_pos", 1.0), args.num("alpha_bumpy", 1.0)));
  planner->optimizer().seed(static_cast<std::uint64_t>(args.num("seed", 3)));
  return planner;
}
}  // namespace

int main(int argc, char** argv) {
  try {
    const bp::ToolArgs args(argc, argv);
    const std::string model_path = args.str("model"), dir = args.str("inputs");
    const int T = static_cast<int>(args.num("steps", 0));
    if (T < 1) throw std::invalid_argument("--steps must be >= 1");
    bp::OptimizerSettings os;
    os.num_samples = static_cast<int>(args.num("samples", 4096));
    os.gamma = args.num("gamma", os.gamma);
    // The model's contract (model.json): image size, H, dt, action limits.
    const bp::ModelExpectation want = bp::ModelExpectation::of(bp::ModelMetadata::forModel(model_path));
    bp::applyContract(want, &os);
    const int N = os.num_samples, H = os.horizon;
    const double tol = args.num("tolerance", 0.02);
    const auto requested = bp::precisionFromString(args.str("precision", "bf16"));
    auto ref = makePlanner(args, bp::Precision::kFp32, os, want);
    auto red = makePlanner(args, requested, os, want);
    const bp::PrecisionChoice& red_precision = static_cast<const bp::TorchModel&>(red->model()).precision();

    const size_t image_size = static_cast<size_t>(want.image_height) * want.image_width * 3;
    const auto images = bp::readBinary<std::uint8_t>(dir + "/images.u8", image_size * T);
    const auto means = bp::readBinary<float>(dir + "/means.f32", static_cast<size_t>(T) * H * 2);
    const auto goals = bp::readBinary<float>(dir + "/goals.f32", static_cast<size_t>(T) * 2);
    const auto elapsed = bp::readBinary<float>(dir + "/elapsed.f32", static_cast<size_t>(T));

    bp::RowMatrixXf eps(N, 2 * H);
    std::vector<double> ref_ms, red_ms, angular_diff;
    double coll_max_diff = 0.0;
    int64_t coll_within = 0;
    int agree = 0;
    for (int t = 0; t < T; ++t) {
      bp::Observation obs;
      obs.image = images.data() + image_size * t;
      obs.image_height = want.image_height;
      obs.image_width = want.image_width;
      const bp::ActionSequence mean = Eigen::Map<const bp::ActionSequence>(means.data() + t * H * 2, H, 2);
      const Eigen::Vector2f goal(goals[2 * t], goals[2 * t + 1]);
      ref->optimizer().drawNoise(eps);
      bp::PlanResult r[2];
      bp::MppiPlanner* planners[2] = {ref.get(), red.get()};
      for (int k = 0; k < 2; ++k) {
        planners[k]->optimizer().setMean(mean);
        planners[k]->optimizer().setElapsed(elapsed[t]);
        r[k] = planners[k]->stepWithNoise(obs, goal, eps);
      }
      ref_ms.push_back(r[0].total_ms);
      red_ms.push_back(r[1].total_ms);
      const double d = std::fabs(r[0].action(bp::kAngular) - r[1].action(bp::kAngular));
      angular_diff.push_back(d);
      if (d <= tol) ++agree;
      const auto diff = (ref->predictions().collision - red->predictions().collision).cwiseAbs();
      coll_max_diff = std::max(coll_max_diff, static_cast<double>(diff.maxCoeff()));
      coll_within += (diff.array() <= static_cast<float>(tol)).count();
    }
    std::printf(
        "{\"steps\": %d, \"samples\": %d, \"horizon\": %d, \"precision\": \"%s\", \"native\": %s, "
        "\"precision_reason\": \"%s\", \"tolerance\": %.4f, \"agreement\": %.4f, \"angular_diff_p50\": %.5f, "
        "\"angular_diff_max\": %.5f, \"collision_diff_max\": %.5f, \"collision_within_tolerance\": %.5f, "
        "\"fp32_ms_p50\": %.3f, \"fp32_ms_p99\": %.3f, \"reduced_ms_p50\": %.3f, \"reduced_ms_p99\": %.3f}\n",
        T, N, H, bp::toString(red_precision.precision).c_str(), red_precision.native ? "true" : "false",
        red_precision.reason.c_str(), tol,
        static_cast<double>(agree) / T, bp::percentile(angular_diff, 0.5),
        *std::max_element(angular_diff.begin(), angular_diff.end()), coll_max_diff,
        static_cast<double>(coll_within) / (static_cast<double>(T) * N * H), bp::percentile(ref_ms, 0.5),
        bp::percentile(ref_ms, 0.99), bp::percentile(red_ms, 0.5), bp::percentile(red_ms, 0.99));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "badgr_planner_agreement: %s\n", e.what());
    return 1;
  }
}
