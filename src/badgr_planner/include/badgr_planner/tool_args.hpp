// Shared by the C++ tools: minimal "--key value" argument parsing, binary inputs, percentiles, and the
// model contract they plan with.
#ifndef SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_TOOL_ARGS_HPP_
#define SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_TOOL_ARGS_HPP_

#include "badgr_planner/model_metadata.hpp"
#include "badgr_planner/optimizer.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace badgr_planner {

/// The tools plan for the model they are given: H, dt and the action limits of its contract (model.json).
inline void applyContract(const ModelExpectation& model, OptimizerSettings* os) {
  os->horizon = model.horizon;
  os->dt_s = model.dt_s;
  for (int d = 0; d < kActionDim; ++d) {
    os->action_low[d] = model.action_low[d];
    os->action_high[d] = model.action_high[d];
  }
}

class ToolArgs {
 public:
  ToolArgs(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
      const std::string k = argv[i];
      if (k.rfind("--", 0) != 0 || i + 1 >= argc)
        throw std::invalid_argument("arguments are --key value pairs: " + k);
      values_[k.substr(2)] = argv[++i];
    }
  }
  std::string str(const std::string& k, const std::string& def = "") const {
    auto it = values_.find(k);
    if (it != values_.end()) return it->second;
    if (def.empty()) throw std::invalid_argument("missing --" + k);
    return def;
  }
  double num(const std::string& k, double def) const {
    auto it = values_.find(k);
    return it == values_.end() ? def : std::stod(it->second);
  }

 private:
  std::map<std::string, std::string> values_;
};

/// The q-quantile (0..1) of v, linearly interpolated between order statistics; v must not be empty.
inline double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const size_t i = static_cast<size_t>(pos);
  const double f = pos - i;
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

template <typename T>
std::vector<T> readBinary(const std::string& path, size_t count) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::vector<T> v(count);
  in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(count * sizeof(T)));
  if (static_cast<size_t>(in.gcount()) != count * sizeof(T))
    throw std::runtime_error(path + " holds fewer than " + std::to_string(count) + " values");
  return v;
}

}  // namespace badgr_planner

#endif  // SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_TOOL_ARGS_HPP_
