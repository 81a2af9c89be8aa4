// hydrofrac-keygen: writes CURVE key pairs for authenticated runs (DESIGN §13).
//
//   hydrofrac-keygen DIR coupler solid fluid > DIR/authorized_keys.txt   (then remove the coupler's line)
//
// For each NAME: DIR/NAME.key (both keys, readable only by its owner) and DIR/NAME.pub; on
// stdout "NAME <public key>", the authorized-keys line of that participant.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>

#include "hydrofrac/messages/curve_keys.hpp"

int main(int argc, char** argv) {
  CLI::App app("hydrofrac-keygen: CURVE key pairs for the coupler and the participants");
  std::string dir;
  std::vector<std::string> names;
  app.add_option("dir", dir, "folder for the key files (created if missing)")->required();
  app.add_option("names", names, "one key pair per name (e.g. coupler solid fluid)")->required();
  CLI11_PARSE(app, argc, argv);
  try {
    std::filesystem::create_directories(dir);
    for (const std::string& name : names) {
      hydrofrac::protocol::write_curve_key_files(dir, name);
      std::printf("%s %s\n", name.c_str(), hydrofrac::protocol::read_curve_public_key(dir + "/" + name + ".pub").c_str());
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hydrofrac-keygen: error: %s\n", e.what());
    return 1;
  }
}
