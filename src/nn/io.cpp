#include "finerl/nn/io.hpp"

#include <ATen/CPUGeneratorImpl.h>

#include <sstream>

#include "finerl/core/error.hpp"

namespace finerl::nn {
namespace {
std::string to_bytes(const std::function<void(torch::serialize::OutputArchive&)>& fill) {
  torch::serialize::OutputArchive out;
  fill(out);
  std::ostringstream ss;
  out.save_to(ss);
  return ss.str();
}
}  // namespace

// Flat format: every parameter and buffer under its full dotted name. (torch::nn::Module::load silently
// accepts tensors of a different shape in LibTorch 1.13, so loading checks names and shapes itself.)
void save_module(Archive& ar, const std::string& key, const torch::nn::Module& m) {
  ar.put_bytes(key, to_bytes([&](torch::serialize::OutputArchive& out) {
                 for (const auto& p : m.named_parameters()) out.write("p." + p.key(), p.value());
                 for (const auto& b : m.named_buffers())
                   out.write("b." + b.key(), b.value(), /*is_buffer=*/true);
               }));
}

void load_module(const Archive& ar, const std::string& key, torch::nn::Module& m) {
  std::istringstream ss(ar.get_bytes(key));
  torch::serialize::InputArchive in;
  try {
    in.load_from(ss);
  } catch (const c10::Error& e) {
    throw CheckpointError("cannot read network '" + key + "': " + std::string(e.what_without_backtrace()));
  }
  torch::NoGradGuard no_grad;
  auto copy_checked = [&](const std::string& name, torch::Tensor dst, bool is_buffer) {
    torch::Tensor src;
    if (!in.try_read(name, src, is_buffer))
      throw CheckpointError("network '" + key + "' in checkpoint has no tensor '" + name.substr(2) +
                            "' (architecture mismatch)");
    if (src.sizes() != dst.sizes())
      throw CheckpointError("network '" + key + "': tensor '" + name.substr(2) + "' has shape " +
                            c10::str(src.sizes()) + " in the checkpoint but " + c10::str(dst.sizes()) +
                            " in this model (architecture mismatch)");
    dst.copy_(src);
  };
  for (auto& p : m.named_parameters()) copy_checked("p." + p.key(), p.value(), false);
  for (auto& b : m.named_buffers()) copy_checked("b." + b.key(), b.value(), true);
}

void save_optimizer(Archive& ar, const std::string& key, const torch::optim::Optimizer& opt) {
  ar.put_bytes(key, to_bytes([&](torch::serialize::OutputArchive& out) { opt.save(out); }));
}

void load_optimizer(const Archive& ar, const std::string& key, torch::optim::Optimizer& opt) {
  std::istringstream ss(ar.get_bytes(key));
  torch::serialize::InputArchive in;
  try {
    in.load_from(ss);
    opt.load(in);
  } catch (const c10::Error& e) {
    throw CheckpointError("cannot load optimiser '" + key +
                          "' from checkpoint: " + std::string(e.what_without_backtrace()));
  }
}

void save_tensor(Archive& ar, const std::string& key, const torch::Tensor& t) {
  ar.put_bytes(key, to_bytes([&](torch::serialize::OutputArchive& out) { out.write("t", t); }));
}

torch::Tensor load_tensor(const Archive& ar, const std::string& key) {
  std::istringstream ss(ar.get_bytes(key));
  torch::serialize::InputArchive in;
  torch::Tensor t;
  try {
    in.load_from(ss);
    in.read("t", t);
  } catch (const c10::Error& e) {
    throw CheckpointError("cannot load tensor '" + key + "': " + std::string(e.what_without_backtrace()));
  }
  return t;
}

void save_generator(Archive& ar, const std::string& key, const at::Generator& gen) {
  at::Generator g = gen;  // shares the impl; get_state() is non-const in LibTorch 1.13
  std::lock_guard<std::mutex> lock(g.mutex());
  save_tensor(ar, key, g.get_state());
}

void load_generator(const Archive& ar, const std::string& key, at::Generator& gen) {
  const auto state = load_tensor(ar, key);
  std::lock_guard<std::mutex> lock(gen.mutex());
  gen.set_state(state);
}

at::Generator make_generator(uint64_t seed) {
  return at::make_generator<at::CPUGeneratorImpl>(seed);
}

void export_module(const torch::nn::Module& m, const std::string& path) {
  torch::serialize::OutputArchive out;
  m.save(out);  // torch's own layout, loadable with torch::load / torch.jit.load in Python
  try {
    out.save_to(path);
  } catch (const c10::Error& e) {
    throw IoError("cannot write policy '" + path + "': " + std::string(e.what_without_backtrace()));
  }
}

}  // namespace finerl::nn
