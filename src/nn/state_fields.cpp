#include "finerl/nn/state_fields.hpp"

#include <stdexcept>

#include "finerl/nn/flat_params.hpp"
#include "finerl/nn/io.hpp"

namespace finerl::nn {

StateFields& StateFields::add(const std::string& key, SaveFn save, LoadFn load) {
  for (const auto& e : entries_)
    if (e.key == key) throw std::logic_error("state field '" + key + "' listed twice");
  entries_.push_back({key, "", std::move(save), std::move(load)});
  return *this;
}

StateFields& StateFields::module(const std::string& key, torch::nn::Module& m) {
  return add(
      key, [&m](Archive& ar, const std::string& k) { save_module(ar, k, m); },
      [&m](const Archive& ar, const std::string& k) { load_module(ar, k, m); });
}

StateFields& StateFields::tensor(const std::string& key, torch::Tensor& t) {
  return add(
      key, [&t](Archive& ar, const std::string& k) { save_tensor(ar, k, t); },
      [&t](const Archive& ar, const std::string& k) {
        const auto src = load_tensor(ar, k);
        if (src.sizes() != t.sizes())
          throw CheckpointError("tensor '" + k + "' has shape " + c10::str(src.sizes()) +
                                " in the checkpoint but " + c10::str(t.sizes()) + " in this agent");
        torch::NoGradGuard no_grad;
        t.copy_(src);  // same tensor: an optimiser over it keeps its handle
      });
}

StateFields& StateFields::optimizer(const std::string& key, torch::optim::Optimizer& opt) {
  return add(
      key, [&opt](Archive& ar, const std::string& k) { save_optimizer(ar, k, opt); },
      [&opt](const Archive& ar, const std::string& k) { load_optimizer(ar, k, opt); });
}

StateFields& StateFields::adam(const std::string& key, torch::nn::Module& m, DenseAdam& opt) {
  return add(
      key, [&m, &opt](Archive& ar, const std::string& k) { save_dense_adam(ar, k, m.parameters(), opt); },
      [&m, &opt](const Archive& ar, const std::string& k) { load_dense_adam(ar, k, m.parameters(), opt); });
}

StateFields& StateFields::adam(const std::string& key, torch::Tensor& param, DenseAdam& opt) {
  return add(
      key, [&param, &opt](Archive& ar, const std::string& k) { save_dense_adam(ar, k, {param}, opt); },
      [&param, &opt](const Archive& ar, const std::string& k) { load_dense_adam(ar, k, {param}, opt); });
}

StateFields& StateFields::adam(const std::string& key, std::vector<torch::Tensor> params, DenseAdam& opt) {
  return add(
      key, [params, &opt](Archive& ar, const std::string& k) { save_dense_adam(ar, k, params, opt); },
      [params, &opt](const Archive& ar, const std::string& k) { load_dense_adam(ar, k, params, opt); });
}

StateFields& StateFields::rng(const std::string& key, Rng& r) {
  return add(
      key, [&r](Archive& ar, const std::string& k) { ar.put_rng(k, r); },
      [&r](const Archive& ar, const std::string& k) { ar.get_rng(k, r); });
}

StateFields& StateFields::generator(const std::string& key, at::Generator& g) {
  return add(
      key, [&g](Archive& ar, const std::string& k) { save_generator(ar, k, g); },
      [&g](const Archive& ar, const std::string& k) { load_generator(ar, k, g); });
}

StateFields& StateFields::flag(const std::string& key, bool& b) {
  return add(
      key, [&b](Archive& ar, const std::string& k) { ar.put<uint8_t>(k, b ? 1 : 0); },
      [&b](const Archive& ar, const std::string& k) { b = ar.get<uint8_t>(k) != 0; });
}

StateFields& StateFields::renamed_from(const std::string& old_key) {
  if (entries_.empty()) throw std::logic_error("renamed_from('" + old_key + "') before any state field");
  entries_.back().old_key = old_key;
  return *this;
}

void StateFields::save(Archive& ar) const {
  for (const auto& e : entries_) e.save(ar, e.key);
}

void StateFields::load(const Archive& ar) const {
  for (const auto& e : entries_) {
    const bool old = !e.old_key.empty() && !ar.has(e.key) && ar.has(e.old_key);
    e.load(ar, old ? e.old_key : e.key);
  }
}

std::vector<std::string> StateFields::keys() const {
  std::vector<std::string> k;
  for (const auto& e : entries_) k.push_back(e.key);
  return k;
}

}  // namespace finerl::nn
