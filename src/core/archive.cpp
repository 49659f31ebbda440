#include "finerl/core/archive.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstddef>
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

// Byte sources for the parser: a memory view, or a file read entry by entry (so loading never holds the whole
// file and the archive at once). Both know how many bytes are left, so a length field is checked against the
// data before anything is allocated for it.
struct MemorySource {
  std::string_view data;
  size_t pos = 0;
  uint64_t remaining() const { return data.size() - pos; }
  void read(char* out, size_t n) {
    std::memcpy(out, data.data() + pos, n);
    pos += n;
  }
};
struct FileSource {
  std::ifstream& in;
  uint64_t left;
  const std::string& what;
  uint64_t remaining() const { return left; }
  void read(char* out, size_t n) {
    if (n > 0 && !in.read(out, static_cast<std::streamsize>(n)))
      throw CheckpointError(what + ": read failed (" + std::to_string(in.gcount()) + " of " +
                            std::to_string(n) + " bytes of an entry)");
    left -= n;
  }
};

template <class Source>
struct Parser {
  Source& src;
  const std::string& what;
  uint64_t sum = kFnvOffset;  // running checksum of the payload bytes read so far
  void need(uint64_t n) const {
    if (n > src.remaining()) throw CheckpointError(what + ": truncated (unexpected end of data)");
  }
  uint64_t u64_raw() {
    need(8);
    uint64_t v;
    src.read(reinterpret_cast<char*>(&v), 8);
    return v;
  }
  uint32_t u32_raw() {
    need(4);
    uint32_t v;
    src.read(reinterpret_cast<char*>(&v), 4);
    return v;
  }
  // A payload field: checksummed, and a length larger than what is left means a corrupt length field.
  std::string entry_bytes() {
    const uint64_t n = u64_raw();
    sum = fnv1a(u64_view(n), sum);
    if (n > src.remaining())
      throw CheckpointError(what + ": corrupt file (an entry of " + std::to_string(n) + " bytes, " +
                            std::to_string(src.remaining()) + " payload bytes left)");
    std::string s(static_cast<size_t>(n), '\0');
    src.read(s.data(), s.size());
    sum = fnv1a(s, sum);
    return s;
  }
};

// Layout as serialize() writes it; every check names `what`.
template <class Source>
std::map<std::string, std::string> parse(Source& src, const std::string& what, uint32_t version_wanted) {
  Parser<Source> p{src, what};
  char magic[8];
  if (src.remaining() < 8) throw CheckpointError(what + ": not a finerl archive (bad magic)");
  src.read(magic, 8);
  if (std::memcmp(magic, kMagic, 8) != 0) throw CheckpointError(what + ": not a finerl archive (bad magic)");
  const uint32_t version = p.u32_raw();
  if (version != version_wanted)
    throw CheckpointError(what + ": format version " + std::to_string(version) +
                          ", this build reads version " + std::to_string(version_wanted));
  const uint64_t count = p.u64_raw();
  const uint64_t len = p.u64_raw();
  const uint64_t sum = p.u64_raw();
  if (src.remaining() != len)
    throw CheckpointError(what + ": truncated or padded (" + std::to_string(src.remaining()) +
                          " payload bytes, header says " + std::to_string(len) + ")");
  std::map<std::string, std::string> blobs;
  for (uint64_t i = 0; i < count; ++i) {
    std::string key = p.entry_bytes();
    blobs[std::move(key)] = p.entry_bytes();
  }
  if (src.remaining() != 0 || p.sum != sum)
    throw CheckpointError(what + ": checksum mismatch (corrupt file)");
  return blobs;
}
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

void Archive::get_rng(const std::string& key, Rng& rng) const {
  const std::string& b = get_bytes(key);
  if (b.size() != sizeof(RngState)) size_error(key, b.size(), sizeof(RngState));
  // The flag byte is checked before the bytes become a RngState: a bool object must hold 0 or 1.
  const auto flag = static_cast<unsigned char>(b[offsetof(RngState, has_spare)]);
  if (flag > 1)
    throw CheckpointError("archive entry '" + key + "' is not a random-stream state (spare flag byte " +
                          std::to_string(flag) + ", expected 0 or 1; corrupt checkpoint)");
  RngState st;
  std::memcpy(&st, b.data(), sizeof(RngState));
  if (st.s == std::array<uint64_t, 4>{})
    throw CheckpointError("archive entry '" + key +
                          "' is not a random-stream state (all-zero generator state; corrupt checkpoint)");
  if (st.has_spare && !std::isfinite(st.spare_normal))
    throw CheckpointError(
        "archive entry '" + key +
        "' is not a random-stream state (non-finite spare normal value; corrupt checkpoint)");
  rng.set_state(st);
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
  MemorySource src{data};
  Archive a;
  a.blobs_ = parse(src, what, kFormatVersion);
  return a;
}

namespace {
// temp file + fsync + rename; `fill` writes the content to the open descriptor.
void write_atomic_with(const std::string& path,
                       const std::function<void(int fd, const std::string& tmp)>& fill) {
  const std::string tmp = path + ".tmp";
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw IoError("cannot write '" + tmp + "': " + std::strerror(errno));
  try {
    fill(fd, tmp);
    const bool synced = ::fsync(fd) == 0;
    const int closed = ::close(fd);
    fd = -1;
    if (!synced || closed != 0) throw IoError("cannot flush '" + tmp + "': " + std::strerror(errno));
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
      throw IoError("cannot rename '" + tmp + "' to '" + path + "': " + std::strerror(errno));
  } catch (...) {
    // A failed write (full disk, I/O error) leaves neither a partial temp file nor a changed `path`.
    if (fd >= 0) ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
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

// Parses the file entry by entry straight into the archive's blobs: loading a large replay buffer peaks at the
// archive plus the buffer's own arrays, never a third copy for the whole file. The checksum is verified at the
// end, before any component reads a blob.
Archive Archive::read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw CheckpointError("cannot open checkpoint '" + path + "'");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw CheckpointError("checkpoint '" + path + "' is not a regular file");
  const std::streamoff size = in.tellg();
  if (size < 0) throw CheckpointError("cannot read checkpoint '" + path + "' (size unknown)");
  in.seekg(0);
  const std::string what = "checkpoint '" + path + "'";
  FileSource src{in, static_cast<uint64_t>(size), what};
  Archive a;
  a.blobs_ = parse(src, what, kFormatVersion);
  return a;
}

}  // namespace finerl
