#pragma once
// Archive: a named collection of binary blobs, the unit of checkpointing. Every component writes its whole
// mutable state under its own key prefix ("agent/actor", "replay/obs", "rng/explore" ...). Files are written
// atomically (temp file + fsync + rename) with a magic, a format version, the payload length and a checksum,
// so a truncated or corrupted file is detected on read and a crash never leaves a half-written checkpoint
// under the real name.
#include <cstdint>
#include <cstring>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "finerl/core/error.hpp"
#include "finerl/core/rng.hpp"

namespace finerl {

class Archive {
 public:
  static constexpr uint32_t kFormatVersion = 1;

  void put_bytes(const std::string& key, std::string bytes) { blobs_[key] = std::move(bytes); }
  const std::string& get_bytes(const std::string& key) const;
  bool has(const std::string& key) const { return blobs_.count(key) != 0; }
  std::vector<std::string> keys() const;

  template <class T>
  void put(const std::string& key, const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put_bytes(key, std::string(reinterpret_cast<const char*>(&v), sizeof(T)));
  }
  template <class T>
  T get(const std::string& key) const {
    static_assert(std::is_trivially_copyable_v<T>);
    const std::string& b = get_bytes(key);
    if (b.size() != sizeof(T)) size_error(key, b.size(), sizeof(T));
    T v;
    std::memcpy(&v, b.data(), sizeof(T));
    return v;
  }
  template <class T>
  void put_span(const std::string& key, std::span<const T> v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put_bytes(key, std::string(reinterpret_cast<const char*>(v.data()), v.size_bytes()));
  }
  template <class T>
  void put_vector(const std::string& key, const std::vector<T>& v) {
    put_span<T>(key, std::span<const T>(v));
  }
  template <class T>
  std::vector<T> get_vector(const std::string& key) const {
    const std::string& b = get_bytes(key);
    if (b.size() % sizeof(T) != 0) size_error(key, b.size(), sizeof(T));
    std::vector<T> v(b.size() / sizeof(T));
    if (!v.empty()) std::memcpy(v.data(), b.data(), b.size());
    return v;
  }
  // Copies into an existing buffer of exactly the stored size (no reallocation of preallocated storage).
  template <class T>
  void get_into(const std::string& key, std::span<T> out) const {
    const std::string& b = get_bytes(key);
    if (b.size() != out.size_bytes()) size_error(key, b.size(), out.size_bytes());
    if (!out.empty()) std::memcpy(out.data(), b.data(), b.size());
  }
  void put_string(const std::string& key, std::string_view s) { put_bytes(key, std::string(s)); }
  std::string get_string(const std::string& key) const { return get_bytes(key); }

  void put_rng(const std::string& key, const Rng& rng) { put(key, rng.state()); }
  // CheckpointError naming the entry unless it is a state a stream can have: the spare flag 0 or 1, a finite
  // spare value when it is set, and not the all-zero generator state (seeding never makes it, and from it the
  // generator returns only 0, so normal() and geometric() would never return).
  void get_rng(const std::string& key, Rng& rng) const;

  // Serialisation. write_file is atomic: it writes `path + ".tmp"`, fsyncs, then renames over `path`.
  std::string serialize() const;
  static Archive deserialize(std::string_view data, const std::string& what = "archive");
  void write_file(const std::string& path) const;
  static Archive read_file(const std::string& path);

 private:
  [[noreturn]] static void size_error(const std::string& key, size_t got, size_t want);
  std::map<std::string, std::string> blobs_;
};

// Writes `content` to `path` atomically (temp file in the same directory + fsync + rename).
void write_file_atomic(const std::string& path, std::string_view content);

}  // namespace finerl
