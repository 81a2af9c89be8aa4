#include "hydrofrac/messages/state_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <variant>

#include "hydrofrac/messages/codec.hpp"

namespace hydrofrac::protocol {

namespace {

constexpr char kMagic[4] = {'H', 'F', 'R', 'S'};
constexpr std::uint32_t kVersion = 1;
enum Kind : std::uint8_t { kDoubles = 1, kIntegers = 2, kText = 3, kInterface = 4 };

const char* kind_name(std::uint8_t k) {
  switch (k) {
    case kDoubles: return "numbers";
    case kIntegers: return "integers";
    case kText: return "text";
    case kInterface: return "interface data";
  }
  return "unknown";
}

std::uint64_t fnv1a(const std::uint8_t* p, std::size_t n) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

template <class T>
void append(std::vector<std::uint8_t>& out, const T& v) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
  out.insert(out.end(), p, p + sizeof(T));
}

}  // namespace

void StateWriter::put_bytes(const std::string& key, std::uint8_t kind, const void* data, std::size_t size) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  records_[key] = Record{kind, std::vector<std::uint8_t>(p, p + size)};
}

void StateWriter::put(const std::string& key, std::span<const double> values) {
  put_bytes(key, kDoubles, values.data(), values.size_bytes());
}

void StateWriter::put_integers(const std::string& key, std::span<const std::int64_t> values) {
  put_bytes(key, kIntegers, values.data(), values.size_bytes());
}

void StateWriter::put_text(const std::string& key, const std::string& text) {
  put_bytes(key, kText, text.data(), text.size());
}

void StateWriter::put_interface(const std::string& key, const InterfaceData& data) {
  Ack ack;
  ack.output = data;
  const std::vector<std::uint8_t> bytes = encode(Message{0, ack});
  put_bytes(key, kInterface, bytes.data(), bytes.size());
}

void StateWriter::write(const std::string& path) const {
  std::vector<std::uint8_t> out(std::begin(kMagic), std::end(kMagic));
  append(out, kVersion);
  append(out, static_cast<std::uint64_t>(records_.size()));
  for (const auto& [key, r] : records_) {
    append(out, static_cast<std::uint32_t>(key.size()));
    out.insert(out.end(), key.begin(), key.end());
    append(out, r.kind);
    append(out, static_cast<std::uint64_t>(r.bytes.size()));
    out.insert(out.end(), r.bytes.begin(), r.bytes.end());
  }
  append(out, fnv1a(out.data(), out.size()));

  // A participant on another machine writes where it runs: the folder may not exist there yet.
  std::error_code ec;
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  // Written and synced under a temporary name, then renamed: a crash at any moment leaves
  // either the previous complete file or the new one.
  const std::string tmp = path + ".tmp";
  auto fail = [&](const std::string& what) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot " + what + " the state file '" + path + "': " + why);
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  if (fd < 0) fail("create");
  std::size_t done = 0;
  while (done < out.size()) {
    const ssize_t n = ::write(fd, out.data() + done, out.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;  // close() may overwrite it
      ::close(fd);
      errno = err;
      fail("write");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    errno = err;
    fail("sync");
  }
  ::close(fd);
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail("rename the temporary file to");
}

StateReader::StateReader(const std::string& path) : path_(path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open the state file '" + path + "'");
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  parse(bytes);
}

StateReader::StateReader(std::span<const std::uint8_t> bytes, const std::string& name) : path_(name) { parse(bytes); }

void StateReader::parse(std::span<const std::uint8_t> bytes) {
  auto bad = [&](const std::string& why) {
    return std::runtime_error("'" + path_ + "' is not a complete hydrofrac state file: " + why);
  };
  if (bytes.size() < 4 + 4 + 8 + 8 || std::memcmp(bytes.data(), kMagic, 4) != 0)
    throw bad("it does not start with \"HFRS\"");
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
  if (stored != fnv1a(bytes.data(), bytes.size() - 8)) throw bad("its checksum does not match (truncated or altered)");
  std::size_t at = 4;
  const std::size_t end = bytes.size() - 8;  // the checksum follows the records
  auto take = [&](void* dst, std::size_t n) {
    if (n > end - at) throw bad("a record runs past the end");
    if (n > 0) std::memcpy(dst, bytes.data() + at, n);  // an empty record's vector has no data()
    at += n;
  };
  std::uint32_t version = 0;
  take(&version, 4);
  if (version != kVersion)
    throw bad("format version " + std::to_string(version) + ", this build reads version " + std::to_string(kVersion));
  std::uint64_t count = 0;
  take(&count, 8);
  for (std::uint64_t i = 0; i < count; ++i) {
    std::uint32_t key_size = 0;
    take(&key_size, 4);
    if (key_size > end - at) throw bad("a key runs past the end");
    std::string key(key_size, '\0');
    take(key.data(), key_size);
    Record r{};
    take(&r.kind, 1);
    std::uint64_t size = 0;
    take(&size, 8);
    if (size > end - at) throw bad("record '" + key + "' claims " + std::to_string(size) + " bytes");
    r.bytes.resize(size);
    take(r.bytes.data(), size);
    records_[key] = std::move(r);
  }
  if (at != end) throw bad(std::to_string(end - at) + " bytes after the last record");
}

void StateReader::whole_values(const std::string& key, std::size_t bytes) const {
  if (bytes % 8 != 0)
    throw std::runtime_error("the state file '" + path_ + "': entry '" + key + "' holds " + std::to_string(bytes) +
                             " bytes, not a whole number of 8-byte values");
}

std::uint64_t state_file_checksum(std::span<const std::uint8_t> bytes) { return fnv1a(bytes.data(), bytes.size()); }

const StateReader::Record& StateReader::record(const std::string& key, std::uint8_t kind) const {
  auto it = records_.find(key);
  if (it == records_.end()) throw std::runtime_error("the state file '" + path_ + "' has no entry '" + key + "'");
  if (it->second.kind != kind)
    throw std::runtime_error("the state file '" + path_ + "': entry '" + key + "' holds " + kind_name(it->second.kind) +
                             ", not " + kind_name(kind));
  return it->second;
}

std::vector<double> StateReader::doubles(const std::string& key) const {
  const Record& r = record(key, kDoubles);
  whole_values(key, r.bytes.size());
  std::vector<double> v(r.bytes.size() / sizeof(double));
  if (!v.empty()) std::memcpy(v.data(), r.bytes.data(), v.size() * sizeof(double));
  return v;
}

double StateReader::scalar(const std::string& key) const {
  const std::vector<double> v = doubles(key);
  if (v.size() != 1)
    throw std::runtime_error("the state file '" + path_ + "': entry '" + key + "' holds " + std::to_string(v.size()) +
                             " numbers, not one");
  return v[0];
}

Eigen::VectorXd StateReader::vector(const std::string& key) const {
  const std::vector<double> v = doubles(key);
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

std::vector<std::int64_t> StateReader::integers(const std::string& key) const {
  const Record& r = record(key, kIntegers);
  whole_values(key, r.bytes.size());
  std::vector<std::int64_t> v(r.bytes.size() / sizeof(std::int64_t));
  if (!v.empty()) std::memcpy(v.data(), r.bytes.data(), v.size() * sizeof(std::int64_t));
  return v;
}

std::int64_t StateReader::integer(const std::string& key) const {
  const std::vector<std::int64_t> v = integers(key);
  if (v.size() != 1)
    throw std::runtime_error("the state file '" + path_ + "': entry '" + key + "' holds " + std::to_string(v.size()) +
                             " integers, not one");
  return v[0];
}

std::string StateReader::text(const std::string& key) const {
  const Record& r = record(key, kText);
  return std::string(r.bytes.begin(), r.bytes.end());
}

InterfaceData StateReader::interface_data(const std::string& key) const {
  const Record& r = record(key, kInterface);
  Message m;
  try {
    m = decode(r.bytes);
  } catch (const std::exception& e) {
    throw std::runtime_error("the state file '" + path_ + "': entry '" + key + "' is not valid interface data: " + e.what());
  }
  auto* ack = std::get_if<Ack>(&m.body);
  if (!ack) throw std::runtime_error("the state file '" + path_ + "': entry '" + key + "' is not interface data");
  return std::move(ack->output);
}

}  // namespace hydrofrac::protocol
