#pragma once
// CURVE keys for authenticated runs (DESIGN §13; libzmq's CURVE, Z85-encoded keys). A key
// file holds one participant's (or the coupler's) pair and is readable only by its owner:
//
//   <name>.key   "public = <40 chars>" and "secret = <40 chars>", mode 0600
//   <name>.pub   the public key alone, for the other side
//
// An authorized-keys file has one line per participant allowed to join: "<name> <public key>"
// ('#' starts a comment). hydrofrac-keygen writes key files; the coupler's ZAP handler accepts
// only listed public keys. Every error names the file and what to do.
#include <map>
#include <string>

namespace hydrofrac::protocol {

struct CurveKeyPair {
  std::string public_z85, secret_z85;
};

CurveKeyPair generate_curve_key_pair();
// Writes <dir>/<name>.key (0600, refuses to overwrite) and <dir>/<name>.pub.
void write_curve_key_files(const std::string& dir, const std::string& name);
// Reads a .key file; throws TransportError if it is readable by group or others.
CurveKeyPair read_curve_key_file(const std::string& path);
// A public key: the contents of a .pub (or .key) file, or a 40-character Z85 key itself.
std::string read_curve_public_key(const std::string& path_or_key);
// name -> public key.
std::map<std::string, std::string> read_authorized_keys(const std::string& path);

}  // namespace hydrofrac::protocol
