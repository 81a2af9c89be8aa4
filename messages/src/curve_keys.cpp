#include "hydrofrac/messages/curve_keys.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zmq.h>

#include <fstream>
#include <sstream>

#include "hydrofrac/messages/errors.hpp"

namespace hydrofrac::protocol {

namespace {

constexpr std::size_t kZ85KeyLength = 40;

bool is_key(const std::string& k) { return k.size() == kZ85KeyLength && k.find_first_of(" \t\r\n") == std::string::npos; }

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r\n");
  return s.substr(a, b - a + 1);
}

// "key = value" lines of a key file.
std::map<std::string, std::string> fields(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw TransportError("cannot read CURVE key file '" + path + "'");
  std::map<std::string, std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    line = trim(line);
    if (line.empty() || line[0] == '#') continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    out[trim(line.substr(0, eq))] = trim(line.substr(eq + 1));
  }
  return out;
}

}  // namespace

CurveKeyPair generate_curve_key_pair() {
  char pub[41], sec[41];
  if (zmq_curve_keypair(pub, sec) != 0)
    throw TransportError("this libzmq cannot make CURVE keys (built without libsodium?): zmq_has(\"curve\") = " +
                         std::to_string(zmq_has("curve")));
  return {pub, sec};
}

void write_curve_key_files(const std::string& dir, const std::string& name) {
  const CurveKeyPair k = generate_curve_key_pair();
  const std::string key_path = dir + "/" + name + ".key", pub_path = dir + "/" + name + ".pub";
  // O_EXCL: a key is never overwritten by accident; 0600 from the start, never readable by others.
  const int fd = ::open(key_path.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0)
    throw TransportError("cannot create '" + key_path + "' (it may exist already: keys are not overwritten; " +
                         "remove it first to make a new pair)");
  const std::string text = "# hydrofrac CURVE key pair of '" + name + "': keep it secret\npublic = " + k.public_z85 +
                           "\nsecret = " + k.secret_z85 + "\n";
  const bool ok = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  ::close(fd);
  if (!ok) throw TransportError("cannot write '" + key_path + "'");
  std::ofstream(pub_path) << "public = " << k.public_z85 << "\n";
}

CurveKeyPair read_curve_key_file(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw TransportError("cannot read CURVE key file '" + path + "'");
  if (st.st_mode & 077) {
    std::ostringstream mode;
    mode << std::oct << (st.st_mode & 0777);
    throw TransportError("CURVE key file '" + path + "' is readable by others (mode 0" + mode.str() +
                         "): its secret key is not secret; chmod 600 '" + path + "'");
  }
  const auto f = fields(path);
  auto get = [&](const char* key) {
    auto it = f.find(key);
    if (it == f.end() || !is_key(it->second))
      throw TransportError("CURVE key file '" + path + "' has no valid '" + key + " = <40-character Z85 key>' line");
    return it->second;
  };
  return {get("public"), get("secret")};
}

std::string read_curve_public_key(const std::string& path_or_key) {
  if (is_key(path_or_key) && ::access(path_or_key.c_str(), F_OK) != 0) return path_or_key;
  const auto f = fields(path_or_key);
  auto it = f.find("public");
  if (it == f.end() || !is_key(it->second))
    throw TransportError("'" + path_or_key + "' is neither a 40-character Z85 public key nor a file with a " +
                         "'public = <key>' line");
  return it->second;
}

std::map<std::string, std::string> read_authorized_keys(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw TransportError("cannot read the authorized-keys file '" + path + "'");
  std::map<std::string, std::string> out;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    line = trim(line);
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string name, key;
    words >> name >> key;
    if (name.empty() || !is_key(key))
      throw TransportError("authorized-keys file '" + path + "', line " + std::to_string(number) +
                           ": expected '<name> <40-character Z85 public key>', got '" + line + "'");
    out[name] = key;
  }
  if (out.empty()) throw TransportError("authorized-keys file '" + path + "' lists no key: nobody could join");
  return out;
}

}  // namespace hydrofrac::protocol
