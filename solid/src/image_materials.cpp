#include "hydrofrac/solid/image_materials.hpp"

#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb/stb_image.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hydrofrac::solid {

MaterialImage MaterialImage::load(const std::string& path) {
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 3);
  if (data == nullptr)
    throw std::runtime_error("cannot read material image '" + path + "': " + stbi_failure_reason());
  MaterialImage img;
  img.width = w;
  img.height = h;
  img.rgb.resize(static_cast<std::size_t>(w) * h);
  for (std::size_t i = 0; i < img.rgb.size(); ++i) img.rgb[i] = {data[3 * i], data[3 * i + 1], data[3 * i + 2]};
  stbi_image_free(data);
  return img;
}

void map_image_materials(Mesh& mesh, const MaterialImage& image, const ImagePlacement& placement,
                         const std::map<std::array<std::uint8_t, 3>, int>& colour_to_material, int samples_per_side) {
  mesh.material.resize(mesh.triangles.size());
  const int n = std::max(1, samples_per_side);
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const Vec2 &a = mesh.nodes[mesh.triangles[t][0]], &b = mesh.nodes[mesh.triangles[t][1]],
               &c = mesh.nodes[mesh.triangles[t][2]];
    std::map<int, int> votes;
    // Centroids of the n^2 congruent sub-triangles: equal-area samples.
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n - i; ++j) {
        for (int up = 0; up < (j < n - i - 1 ? 2 : 1); ++up) {
          const double l1 = (up == 0 ? i + 1.0 / 3 : i + 2.0 / 3) / n;
          const double l2 = (up == 0 ? j + 1.0 / 3 : j + 2.0 / 3) / n;
          const Vec2 p = a + l1 * (b - a) + l2 * (c - a);
          const int px = static_cast<int>(std::floor((p.x() - placement.lower_left.x()) / placement.pixel_size_m));
          const int row_from_bottom = static_cast<int>(std::floor((p.y() - placement.lower_left.y()) / placement.pixel_size_m));
          const int py = image.height - 1 - row_from_bottom;
          if (px < 0 || px >= image.width || py < 0 || py >= image.height) {
            std::ostringstream os;
            os << "mesh triangle " << t << " reaches (" << p.x() << ", " << p.y() << ") m, outside the material image ("
               << image.width << " x " << image.height << " pixels of " << placement.pixel_size_m << " m)";
            throw std::invalid_argument(os.str());
          }
          const auto& colour = image.rgb[static_cast<std::size_t>(py) * image.width + px];
          auto it = colour_to_material.find(colour);
          if (it == colour_to_material.end()) {
            std::ostringstream os;
            os << "material image pixel (" << px << ", " << py << ") under mesh triangle " << t << " has colour #"
               << std::hex;
            for (auto ch : colour) os << (ch < 16 ? "0" : "") << static_cast<int>(ch);
            os << ", which names no material";
            throw std::invalid_argument(os.str());
          }
          ++votes[it->second];
        }
      }
    }
    int best = -1, most = -1;
    for (auto [m, count] : votes)
      if (count > most) best = m, most = count;
    mesh.material[t] = best;
  }
}

}  // namespace hydrofrac::solid
