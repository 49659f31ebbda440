#include "finerl/core/archive.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>

namespace finerl {
namespace {
constexpr char kMagic[8] = {'F', 'I', 'N', 'E', 'R', 'L', 'A', 'R'};

constexpr uint64_t kFnvOffset = 0xcbf29ce484222325ULL;
uint64_t fnv1a(std::string_view data, uint64_t h = kFnvOffset) {
  for (unsigned char c : data) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}
std::string_view u64_view(const uint64_t& v) {
  return {reinterpret_cast<const char*>(&v), 8};
}

// Writes all of `data` to fd, retrying on EINTR; throws IoError naming `path`.
void write_all(int fd, std::string_view data, const std::string& path) {
  size_t off = 0;
  while (off < data.size()) {
    const ssize_t n = ::write(fd, data.data() + off, data.size() - off);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      ::close(fd);
      throw IoError("write to '" + path + "' failed: " + std::strerror(e));
    }
    off += static_cast<size_t>(n);
  }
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

namespace {
// temp file + fsync + rename; `fill` writes the content to the open descriptor.
void write_atomic_with(const std::string& path,
                       const std::function<void(int fd, const std::string& tmp)>& fill) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw IoError("cannot write '" + tmp + "': " + std::strerror(errno));
  fill(fd, tmp);
  if (::fsync(fd) != 0 || ::close(fd) != 0)
    throw IoError("cannot flush '" + tmp + "': " + std::strerror(errno));
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw IoError("cannot rename '" + tmp + "' to '" + path + "': " + std::strerror(errno));
}
}  // namespace

void write_file_atomic(const std::string& path, std::string_view content) {
  write_atomic_with(path, [&](int fd, const std::string& tmp) { write_all(fd, content, tmp); });
}

// Streams the same bytes serialize() would produce, without building them in memory: a checkpoint of a large
// replay buffer then needs no second and third copy of it.
void Archive::write_file(const std::string& path) const {
  uint64_t len = 0, sum = kFnvOffset;
  for (const auto& [k, v] : blobs_) {
    const uint64_t kl = k.size(), vl = v.size();
    sum = fnv1a(v, fnv1a(u64_view(vl), fnv1a(k, fnv1a(u64_view(kl), sum))));
    len += 16 + kl + vl;
  }
  write_atomic_with(path, [&](int fd, const std::string& tmp) {
    std::string header(kMagic, 8);
    append_u32(header, kFormatVersion);
    append_u64(header, blobs_.size());
    append_u64(header, len);
    append_u64(header, sum);
    write_all(fd, header, tmp);
    for (const auto& [k, v] : blobs_) {
      const uint64_t kl = k.size(), vl = v.size();
      write_all(fd, u64_view(kl), tmp);
      write_all(fd, k, tmp);
      write_all(fd, u64_view(vl), tmp);
      write_all(fd, v, tmp);
    }
  });
}

// Reads the file into one buffer of its exact size (a stringstream would hold it twice, then copy it a third
// time), so loading a large replay buffer peaks at the file plus the archive's blobs.
Archive Archive::read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw CheckpointError("cannot open checkpoint '" + path + "'");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw CheckpointError("checkpoint '" + path + "' is not a regular file");
  const std::streamoff size = in.tellg();
  if (size < 0) throw CheckpointError("cannot read checkpoint '" + path + "' (size unknown)");
  std::string data(static_cast<size_t>(size), '\0');
  in.seekg(0);
  if (size > 0 && !in.read(data.data(), size))
    throw CheckpointError("cannot read checkpoint '" + path + "' (read failed after " +
                          std::to_string(in.gcount()) + " of " + std::to_string(size) + " bytes)");
  return deserialize(data, "checkpoint '" + path + "'");
}

}  // namespace finerl
