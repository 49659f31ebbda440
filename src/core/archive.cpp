#include "finerl/core/archive.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace finerl {
namespace {
constexpr char kMagic[8] = {'F', 'I', 'N', 'E', 'R', 'L', 'A', 'R'};

uint64_t fnv1a(std::string_view data) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : data) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}
void append_u64(std::string& out, uint64_t v) {
  out.append(reinterpret_cast<const char*>(&v), 8);
}
void append_u32(std::string& out, uint32_t v) {
  out.append(reinterpret_cast<const char*>(&v), 4);
}

struct Reader {
  std::string_view data;
  size_t pos = 0;
  const std::string& what;
  void need(size_t n) const {
    if (pos + n > data.size()) throw CheckpointError(what + ": truncated (unexpected end of data)");
  }
  uint64_t u64() {
    need(8);
    uint64_t v;
    std::memcpy(&v, data.data() + pos, 8);
    pos += 8;
    return v;
  }
  uint32_t u32() {
    need(4);
    uint32_t v;
    std::memcpy(&v, data.data() + pos, 4);
    pos += 4;
    return v;
  }
  std::string bytes(size_t n) {
    need(n);
    std::string s(data.substr(pos, n));
    pos += n;
    return s;
  }
};
}  // namespace

const std::string& Archive::get_bytes(const std::string& key) const {
  auto it = blobs_.find(key);
  if (it == blobs_.end())
    throw CheckpointError("archive has no entry '" + key + "' (incompatible or incomplete checkpoint)");
  return it->second;
}

std::vector<std::string> Archive::keys() const {
  std::vector<std::string> k;
  k.reserve(blobs_.size());
  for (const auto& [name, _] : blobs_) k.push_back(name);
  return k;
}

void Archive::size_error(const std::string& key, size_t got, size_t want) {
  throw CheckpointError("archive entry '" + key + "' has " + std::to_string(got) + " bytes, expected " +
                        std::to_string(want) + " (mismatched checkpoint)");
}

// Layout: magic[8] | version u32 | count u64 | payload_len u64 | checksum u64 | payload
// payload = count x (key_len u64 | key | value_len u64 | value)
std::string Archive::serialize() const {
  std::string payload;
  size_t total = 0;
  for (const auto& [k, v] : blobs_) total += 16 + k.size() + v.size();
  payload.reserve(total);
  for (const auto& [k, v] : blobs_) {
    append_u64(payload, k.size());
    payload += k;
    append_u64(payload, v.size());
    payload += v;
  }
  std::string out(kMagic, 8);
  append_u32(out, kFormatVersion);
  append_u64(out, blobs_.size());
  append_u64(out, payload.size());
  append_u64(out, fnv1a(payload));
  out += payload;
  return out;
}

Archive Archive::deserialize(std::string_view data, const std::string& what) {
  if (data.size() < 8 || std::memcmp(data.data(), kMagic, 8) != 0)
    throw CheckpointError(what + ": not a finerl archive (bad magic)");
  Reader r{data, 8, what};
  const uint32_t version = r.u32();
  if (version != kFormatVersion)
    throw CheckpointError(what + ": format version " + std::to_string(version) +
                          ", this build reads version " + std::to_string(kFormatVersion));
  const uint64_t count = r.u64();
  const uint64_t len = r.u64();
  const uint64_t sum = r.u64();
  if (data.size() - r.pos != len)
    throw CheckpointError(what + ": truncated or padded (" + std::to_string(data.size() - r.pos) +
                          " payload bytes, header says " + std::to_string(len) + ")");
  if (fnv1a(data.substr(r.pos)) != sum) throw CheckpointError(what + ": checksum mismatch (corrupt file)");
  Archive a;
  for (uint64_t i = 0; i < count; ++i) {
    const std::string key = r.bytes(r.u64());
    a.blobs_[key] = r.bytes(r.u64());
  }
  return a;
}

void write_file_atomic(const std::string& path, std::string_view content) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw IoError("cannot write '" + tmp + "': " + std::strerror(errno));
  size_t off = 0;
  while (off < content.size()) {
    const ssize_t n = ::write(fd, content.data() + off, content.size() - off);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      ::close(fd);
      throw IoError("write to '" + tmp + "' failed: " + std::strerror(e));
    }
    off += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0)
    throw IoError("cannot flush '" + tmp + "': " + std::strerror(errno));
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw IoError("cannot rename '" + tmp + "' to '" + path + "': " + std::strerror(errno));
}

void Archive::write_file(const std::string& path) const {
  write_file_atomic(path, serialize());
}

Archive Archive::read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError("cannot open checkpoint '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return deserialize(ss.str(), "checkpoint '" + path + "'");
}

}  // namespace finerl
