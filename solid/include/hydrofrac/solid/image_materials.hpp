#pragma once
// Materials from a picture (paper 5.4, granite): a PNG whose pixel colours name materials is
// laid over the mesh, and each triangle takes the colour that covers the majority of its area.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "hydrofrac/solid/mesh.hpp"

namespace hydrofrac::solid {

struct MaterialImage {
  int width = 0, height = 0;
  std::vector<std::array<std::uint8_t, 3>> rgb;  // row-major, row 0 at the top

  // Reads a PNG (or any format stb_image knows). Throws std::runtime_error naming the file.
  static MaterialImage load(const std::string& path);
};

struct ImagePlacement {
  Vec2 lower_left{0, 0};   // where the image's bottom-left corner sits, m
  double pixel_size_m = 1e-3;
};

// Sets mesh.material from the image: the colour covering most of each triangle's area
// (sampled on a barycentric grid of `samples_per_side`^2 points). Colours must all be in
// `colour_to_material`; a pixel of another colour, or a triangle outside the image, is an error
// naming the triangle, the pixel and the colour.
void map_image_materials(Mesh& mesh, const MaterialImage& image, const ImagePlacement& placement,
                         const std::map<std::array<std::uint8_t, 3>, int>& colour_to_material,
                         int samples_per_side = 8);

}  // namespace hydrofrac::solid
