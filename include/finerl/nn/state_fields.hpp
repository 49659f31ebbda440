#pragma once
// One list of an agent's mutable state, used by both save and load, so that a field cannot be saved but not
// loaded (or loaded under another name). Each entry is a checkpoint key and a reference to the member:
//
//   fields_.module("agent/actor", *actor_).optimizer("agent/opt/actor", *actor_opt_)
//          .rng("agent/rng/explore", explore_).object("agent/replay", replay_).value("agent/steps", steps_);
//
// Kinds: network (parameters and buffers, shape-checked), tensor (copied in place, so optimisers keep their
// handle), optimiser state (torch's or a flat-buffer DenseAdam's, in one format), finerl Rng stream, torch generator, any object with save(ar, prefix) /
// load(ar, prefix) (replay buffer, noise processes, normalisers), trivially copyable value, flag (one byte),
// vector (fixed size by default: a checkpoint of another size is an error). The referenced members must
// outlive the list (agents build it once in their constructor). Keys must be unique.
//
// Old checkpoints: renamed_from(old_key) on the last entry reads `old_key` when the entry's key is missing
// (docs/algorithms.md, "Checkpoints").
#include <torch/torch.h>

#include <functional>
#include <string>
#include <type_traits>
#include <vector>

#include "finerl/core/archive.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/nn/dense_mlp.hpp"

namespace finerl::nn {

class StateFields {
 public:
  StateFields() = default;
  // The entries refer to the owner's members: a copy or move of the list (or of its owner) would dangle.
  StateFields(const StateFields&) = delete;
  StateFields& operator=(const StateFields&) = delete;

  StateFields& module(const std::string& key, torch::nn::Module& m);
  StateFields& tensor(const std::string& key, torch::Tensor& t);
  StateFields& optimizer(const std::string& key, torch::optim::Optimizer& opt);
  // A flat-buffer Adam over the (flattened) parameters of `m`, stored in torch::optim::Adam's format
  // (nn/flat_params.hpp), so the key holds the same kind of record whichever engine trains the module.
  StateFields& adam(const std::string& key, torch::nn::Module& m, DenseAdam& opt);
  StateFields& adam(const std::string& key, torch::Tensor& param, DenseAdam& opt);
  StateFields& adam(const std::string& key, std::vector<torch::Tensor> params, DenseAdam& opt);
  StateFields& rng(const std::string& key, Rng& r);
  StateFields& generator(const std::string& key, at::Generator& g);
  StateFields& flag(const std::string& key, bool& b);

  template <class T>
  StateFields& object(const std::string& key, T& obj) {
    return add(
        key, [&obj](Archive& ar, const std::string& k) { obj.save(ar, k); },
        [&obj](const Archive& ar, const std::string& k) { obj.load(ar, k); });
  }
  template <class T>
  StateFields& value(const std::string& key, T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    return add(
        key, [&v](Archive& ar, const std::string& k) { ar.put(k, v); },
        [&v](const Archive& ar, const std::string& k) { v = ar.get<T>(k); });
  }
  enum class Size { Fixed, Any };
  template <class T>
  StateFields& vector(const std::string& key, std::vector<T>& v, Size size = Size::Fixed) {
    return add(
        key, [&v](Archive& ar, const std::string& k) { ar.put_vector(k, v); },
        [&v, size](const Archive& ar, const std::string& k) {
          if (size == Size::Fixed)
            ar.get_into(k, std::span<T>(v));
          else {
            const auto stored = ar.get_vector<T>(k);
            v.assign(stored.begin(), stored.end());  // keeps v's reserved capacity (no reallocation later)
          }
        });
  }

  // The last entry was stored under `old_key` by older versions: load reads it when the new key is missing.
  StateFields& renamed_from(const std::string& old_key);

  void save(Archive& ar) const;
  void load(const Archive& ar) const;
  std::vector<std::string> keys() const;

 private:
  using SaveFn = std::function<void(Archive&, const std::string&)>;
  using LoadFn = std::function<void(const Archive&, const std::string&)>;
  struct Entry {
    std::string key, old_key;
    SaveFn save;
    LoadFn load;
  };
  StateFields& add(const std::string& key, SaveFn save, LoadFn load);
  std::vector<Entry> entries_;
};

}  // namespace finerl::nn
