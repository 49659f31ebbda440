#include "finerl/nn/flat_params.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "finerl/core/error.hpp"
#include "finerl/nn/io.hpp"

namespace finerl::nn {
namespace {

std::string sizes_text(const std::vector<int64_t>& s) {
  std::string r = "[";
  for (size_t i = 0; i < s.size(); ++i) r += (i ? ", " : "") + std::to_string(s[i]);
  return r + "]";
}

torch::optim::AdamOptions adam_options(const DenseAdamSpec& s) {
  torch::optim::AdamOptions o(s.lr);
  o.betas({s.beta1, s.beta2});
  o.eps(s.eps);
  return o;
}

size_t total_size(const std::vector<torch::Tensor>& params) {
  size_t n = 0;
  for (const auto& p : params) n += static_cast<size_t>(p.numel());
  return n;
}

}  // namespace

FlatParams::FlatParams(torch::nn::Module& m, const std::vector<std::vector<int64_t>>& layout)
    : FlatParams(m.parameters(), layout) {}

FlatParams::FlatParams(std::vector<torch::Tensor> params, const std::vector<std::vector<int64_t>>& layout) {
  if (params.size() != layout.size())
    throw std::logic_error("FlatParams: " + std::to_string(params.size()) + " parameter tensors, " +
                           "the engine's layout " + std::to_string(layout.size()));
  int64_t total = 0;
  for (size_t i = 0; i < params.size(); ++i) {
    if (params[i].sizes().vec() != layout[i] || params[i].scalar_type() != torch::kFloat32)
      throw std::logic_error("FlatParams: parameter " + std::to_string(i) + " has shape " +
                             c10::str(params[i].sizes()) + ", the engine expects " + sizes_text(layout[i]));
    total += params[i].numel();
  }
  torch::NoGradGuard no_grad;
  values_ = torch::empty({total});
  int64_t off = 0;
  for (auto& p : params) {
    const int64_t n = p.numel();
    auto view = values_.narrow(0, off, n).view(p.sizes());
    view.copy_(p);
    p.set_data(view);
    off += n;
  }
}

torch::Tensor attach_flat_grads(torch::nn::Module& m) {
  return attach_flat_grads(m.parameters());
}

torch::Tensor attach_flat_grads(std::vector<torch::Tensor> params) {
  int64_t total = 0;
  for (const auto& p : params) total += p.numel();
  auto grads = torch::zeros({total});
  int64_t off = 0;
  for (auto& p : params) {
    p.mutable_grad() = grads.narrow(0, off, p.numel()).view(p.sizes());
    off += p.numel();
  }
  return grads;
}

std::vector<std::vector<int64_t>> repeat_layout(const std::vector<std::vector<int64_t>>& layout, int times) {
  std::vector<std::vector<int64_t>> r;
  for (int t = 0; t < times; ++t) r.insert(r.end(), layout.begin(), layout.end());
  return r;
}

void save_dense_adam(Archive& ar, const std::string& key, const std::vector<torch::Tensor>& params,
                     const DenseAdam& opt) {
  if (total_size(params) != opt.m.size())
    throw std::logic_error("save_dense_adam: '" + key + "' has " + std::to_string(opt.m.size()) +
                           " moments for " + std::to_string(total_size(params)) + " parameters");
  torch::optim::Adam adam(params, adam_options(opt.spec));
  if (opt.steps > 0) {
    int64_t off = 0;
    for (const auto& p : params) {
      auto state = std::make_unique<torch::optim::AdamParamState>();
      state->step(opt.steps);
      const auto n = p.numel();
      state->exp_avg(torch::from_blob(const_cast<float*>(opt.m.data()) + off, p.sizes()).clone());
      state->exp_avg_sq(torch::from_blob(const_cast<float*>(opt.v.data()) + off, p.sizes()).clone());
      adam.state()[c10::guts::to_string(p.unsafeGetTensorImpl())] = std::move(state);
      off += n;
    }
  }
  save_optimizer(ar, key, adam);
}

void load_dense_adam(const Archive& ar, const std::string& key, const std::vector<torch::Tensor>& params,
                     DenseAdam& opt) {
  const size_t total = total_size(params);
  if (opt.m.size() != total || opt.v.size() != total)
    throw std::logic_error("load_dense_adam: '" + key + "' has " + std::to_string(opt.m.size()) +
                           " moments for " + std::to_string(total) + " parameters");
  torch::optim::Adam adam(params, adam_options(opt.spec));
  load_optimizer(ar, key, adam);
  std::vector<float> m(total, 0.0f), v(total, 0.0f);
  int64_t steps = -1, off = 0;
  for (const auto& p : params) {
    const auto it = adam.state().find(c10::guts::to_string(p.unsafeGetTensorImpl()));
    const auto n = p.numel();
    if (it == adam.state().end()) {
      if (steps > 0) throw CheckpointError("optimiser '" + key + "' has state for some tensors only");
      steps = 0;
    } else {
      const auto& s = static_cast<const torch::optim::AdamParamState&>(*it->second);
      if (steps == 0 || (steps > 0 && s.step() != steps))
        throw CheckpointError("optimiser '" + key + "' has tensors at different step counts");
      steps = s.step();
      if (s.exp_avg().numel() != n || s.exp_avg_sq().numel() != n)
        throw CheckpointError("optimiser '" + key + "' has moments of another shape (architecture mismatch)");
      std::memcpy(m.data() + off, s.exp_avg().contiguous().data_ptr<float>(), sizeof(float) * n);
      std::memcpy(v.data() + off, s.exp_avg_sq().contiguous().data_ptr<float>(), sizeof(float) * n);
    }
    off += n;
  }
  opt.m = std::move(m);
  opt.v = std::move(v);
  opt.steps = std::max<int64_t>(steps, 0);
}

}  // namespace finerl::nn
