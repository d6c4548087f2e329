/**
 * @brief The planner's TorchScript operators (libbadgr_planner_ops), registered when the library loads:
 * linked by badgr_planner_torch (the C++ planner), loaded from Python with torch.ops.load_library
 * (badgr_learning.planning_module.load_ops). No LibTorch headers here.
 *
 * badgr::action_lstm(x, in1_w, in1_b, in2_w, in2_b, h0, c0, w_ih, w_hh, b_ih, b_hh, out1_w, out1_b,
 *                    out2_w, out2_b) -> y
 * For N sequences of H steps, x [N, H, Din], with one initial state for all of them (h0, c0 [1, U]):
 * per step t, z_t = in2(relu(in1(x_t))), (h_t, c_t) = LSTMCell(z_t, (h_(t-1), c_(t-1))) with PyTorch's
 * gate order i, f, g, o and weights, y_t = out2(relu(out1(h_t))); returns y [N, H, O]. Linear layers are
 * (weight [out, in], bias [out]), as torch.nn.Linear. Computed in float32 (inputs of another floating
 * type are converted: under bf16 autocast it still runs fp32); y is float32. The same result as those ATen
 * ops up to rounding, computed block by block of sequences (all H steps of a few sequences at a time, with
 * the state in the L1 cache: one pass, no [N, 4U] gate buffers) on all intra-op threads.
 */
#ifndef SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_OPS_HPP_
#define SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_OPS_HPP_

#include <string>

namespace badgr_planner {
namespace ops {

/// "badgr::action_lstm". Calling it also keeps the library linked (its registration is a static initialiser).
std::string actionLstmName();

/// Which kernel action_lstm runs on this CPU: "avx2_fma" or "scalar".
std::string actionLstmKernel();

/// The threads action_lstm runs on, process-wide (Python: torch.ops.badgr.set_action_lstm_threads): n >= 1,
/// or 0 (the default) for ATen's intra-op setting (at::get_num_threads()). Independent of ATen's, so that
/// the rest of a forward can run on one thread (TorchModel does: no small op waiting for a second thread
/// to wake on a shared CPU) while the operator, nearly all of the work, runs on several.
void setActionLstmThreads(int n);
int actionLstmThreads();

}  // namespace ops
}  // namespace badgr_planner

#endif  // SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_OPS_HPP_
