#pragma once
// Fast approximate anti-aliasing (FXAA, after T. Lottes, "FXAA", NVIDIA white paper 2009, and
// FXAA 3.11's PC quality path) on an RGB8 image, on the CPU.
//
// Why not multisampling: llvmpipe (OSMesa) rasterizes every sample, so 2x or 4x MSAA costs 2.2x
// the frame time (README "Speed"); FXAA smooths the same staircase edges for a few ms per 720p
// frame. It finds pixels on a luma edge, searches along the edge for its ends, and blends each
// pixel with its neighbour across the edge by how far it sits from the edge's midpoint; a
// sub-pixel term softens features thinner than a pixel.
#include <cstdint>
#include <vector>

namespace gs::render {

class Fxaa {
 public:
  // in and out: width*height*3 bytes, any row order (the filter is symmetric); not aliased.
  void apply(const uint8_t* in, uint8_t* out, int width, int height);

 private:
  std::vector<float> luma_;  // reused between frames
};

}  // namespace gs::render
